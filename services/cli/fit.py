"""`sandgen fit`: one command from a folder of grain meshes to a model with its report card."""

from __future__ import annotations

import shlex
import sys
from pathlib import Path
from typing import Optional

import typer

from services.cli.util import emit, fail, need, progress_enabled


def fit_cmd(
    src: Path = typer.Argument(..., help="Folder or zip of grain meshes (STL/OBJ/PLY), or a grain folder."),
    out: Path = typer.Option(..., "--out", help="Model directory to write (usable by generate, serve and the worker)."),
    unit: str = typer.Option("mm", "--unit", help="Unit of the mesh files: mm, um or voxel."),
    voxel_size: Optional[float] = typer.Option(None, "--voxel-size", help="mm per voxel, with --unit voxel."),
    preset: str = typer.Option("cpu", "--preset", help="cpu, paper or tiny."),
    seeds: str = typer.Option("9101,9102,9103", "--seeds", help="The report card's evaluation seeds (the fit uses none of them)."),
    report_n: int = typer.Option(1536, "--report-n", help="Grains generated per evaluation seed for the report card."),
    threads: int = typer.Option(1, "--threads", help="Compute threads."),
    restart: bool = typer.Option(False, "--restart", help="Discard an earlier fit in --out and start again."),
    as_json: bool = typer.Option(False, "--json", help="Print one JSON document."),
) -> None:
    """Import the meshes, train the autoencoder and the denoiser, export to ONNX and write the report
    card (report.json, report.md, plots/). An interrupted fit resumes where it stopped when run again."""
    need("torch", "fit")
    from services.trainer.fit import FitError, fit

    try:
        seed_list = tuple(int(s) for s in seeds.split(",") if s.strip())
    except ValueError:
        fail(f"--seeds must be comma-separated integers, got {seeds!r}")
    if report_n < 10:
        fail("--report-n must be at least 10")
    command = "sandgen fit " + " ".join(shlex.quote(a) for a in sys.argv[2:])
    try:
        state = fit(src, out, unit=unit, voxel_size=voxel_size, preset=preset, seeds=seed_list, report_n=report_n,
                    threads=threads, restart=restart, command=command, progress=progress_enabled())
    except (FitError, ValueError, FileNotFoundError) as exc:
        fail(str(exc))
    report = state["done"]["report"]
    imported = state["done"]["import"]
    skipped = f", {imported['skipped']} files broken and skipped" if imported["skipped"] else ""
    emit(state, as_json, f"fitted {out} on {imported['grains']} grains{skipped} in {state['total_wall_s']:.0f} s; "
                         f"report card {'passes' if report['passed'] else 'fails: ' + ', '.join(report['failing'])} "
                         f"(C2ST {', '.join(f'{a:.3f}' for a in report['c2st'])}); see {out}/report.md")


def register(app: typer.Typer, bench: typer.Typer) -> None:
    app.command("fit")(fit_cmd)
