"""`sandgen` commands of the geometry area: synth, import, metrics, stats, bench geometry."""

from __future__ import annotations

from pathlib import Path
from typing import List, Optional

import typer

from sandgen.cliutil import emit, fail, progress_enabled


def _size_line(s: dict) -> str:
    return "  ".join(f"{k} {s[k]:.4g}" for k in ("D10", "D30", "D60", "Cu", "Cc", "mean", "median", "std", "min", "max"))


def _shape_line(s: dict) -> str:
    return "  ".join(f"{k} {v:.3f}" for k, v in s.items())


def synth(
    n: int = typer.Option(1542, "--n", min=1, help="Number of grains."),
    seed: int = typer.Option(0, "--seed", help="Random seed (same seed, same grains)."),
    out: Path = typer.Option(..., "--out", help="Output grain folder."),
    as_json: bool = typer.Option(False, "--json", help="Print one JSON document."),
) -> None:
    """Write N synthetic F50-like grains (600 vertices each, PLY in mm) and their manifest."""
    from sandgen.data.synth import params_meta, synth_grains
    from sandgen.data.folder import write_grain_folder
    from sandgen.geometry.metrics import batch_metrics
    from sandgen.geometry.stats import summary

    verts, faces = synth_grains(n, seed)
    meshes = [(v, faces) for v in verts]
    metrics = batch_metrics(meshes)
    names = [f"grain_{i:05d}" for i in range(n)]
    meta = {"kind": "synthetic", "generator": "sandgen.data.synth", "seed": seed, **params_meta()}
    write_grain_folder(out, names, meshes, meta, metrics=metrics)
    result = {"out": str(out), **summary(*([m[k] for m in metrics] for k in "DCFE"))}
    emit(result, as_json, f"wrote {n} grains to {out}\nsize   {_size_line(result['size'])}\nshape  {_shape_line(result['shape'])}")


def stats(
    directory: Path = typer.Argument(..., help="A grain folder."),
    d_min: Optional[float] = typer.Option(None, "--d-min", help="Lower end of a D range (mm) for out_of_range."),
    d_max: Optional[float] = typer.Option(None, "--d-max", help="Upper end of a D range (mm) for out_of_range."),
    as_json: bool = typer.Option(False, "--json", help="Print one JSON document."),
) -> None:
    """Gradation and shape statistics of a grain folder (from its manifest)."""
    from sandgen.data.folder import read_manifest
    from sandgen.geometry.stats import summary

    if (d_min is None) != (d_max is None):
        fail("give both --d-min and --d-max, or neither")
    try:
        _, rows = read_manifest(directory)
    except (FileNotFoundError, ValueError) as exc:
        fail(str(exc))
    if not rows:
        fail(f"{directory} holds no grains")
    d_range = (d_min, d_max) if d_min is not None else None
    result = summary(*([r[k] for r in rows] for k in "DCFE"), d_range=d_range)
    text = f"{result['count']} grains\nsize   {_size_line(result['size'])}\nshape  {_shape_line(result['shape'])}"
    if d_range:
        text += f"\noutside [{d_min}, {d_max}] mm: {result['size']['out_of_range']} ({result['size']['out_of_range_pct']:.2f} %)"
    emit(result, as_json, text)


def register(app: typer.Typer, bench: typer.Typer) -> None:
    """Add this area's commands to the main app and the bench group."""
    app.command("synth")(synth)
    app.command("stats")(stats)
