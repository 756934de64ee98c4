"""`sandgen synth-sand`: synthetic sands of other kinds, written as STL mesh folders in µm."""

from __future__ import annotations

from pathlib import Path

import typer

from services.cli.util import emit, fail, progress_enabled

DESCRIPTORS = ("equivalent_diameter", "sphericity", "convexity", "flatness", "elongation")


def synth_sand(
    family: str = typer.Argument(..., help="Family name (standin, angular, flaky)."),
    n: int = typer.Option(1542, "--n", min=1, help="Number of grains."),
    seed: int = typer.Option(0, "--seed", min=0, help="Random seed (same seed, same grains)."),
    out: Path = typer.Option(..., "--out", help="Output folder of STL files."),
    as_json: bool = typer.Option(False, "--json", help="Print one JSON document."),
) -> None:
    """Write N grains of a family as DIR/grain_XXXXX.stl (binary STL in µm) and DIR/family.json.

    The folder imports like scans: `sandgen import DIR --out GRAINS --unit um`. Prints the Sand
    Atlas descriptors of the written meshes (median and 10-90 % range; equivalent diameter in µm)."""
    from sandgen.data.families import FAMILIES, generate_family, write_stl_folder
    from sandgen.data.families.common import descriptors, spread

    if family not in FAMILIES:
        fail(f"unknown family {family!r}: one of {', '.join(FAMILIES)}")
    if out.exists() and not out.is_dir():
        fail(f"{out} exists and is not a folder")
    verts, faces = generate_family(family, n, seed, progress=progress_enabled())
    try:
        meta = write_stl_folder(out, family, seed, verts, faces, progress=progress_enabled())
    except OSError as exc:
        fail(f"cannot write {out}: {exc}")
    measured = {k: spread(v) for k, v in descriptors(verts, faces).items()}
    result = {"out": str(out), "family": family, "seed": seed, "n": n, "unit": "um",
              "n_vertices": meta["n_vertices"], "descriptors": measured}
    lines = [f"wrote {n} {family} grains ({meta['n_vertices']} vertices each, STL in µm) to {out}"]
    lines += [f"  {k:<20} {measured[k]['median']:.4g} ({measured[k]['p10']:.4g}-{measured[k]['p90']:.4g})"
              for k in DESCRIPTORS]
    emit(result, as_json, "\n".join(lines))


def register(app: typer.Typer, bench: typer.Typer) -> None:
    """Add this area's commands to the main app."""
    app.command("synth-sand")(synth_sand)
