"""`sandgen settle BUNDLE`: run a bundle's LAMMPS deck in LAMMPS and report how the assembly settled."""

from __future__ import annotations

import tempfile
from pathlib import Path

import typer

from services.cli.util import emit, fail


def settle(
    bundle: Path = typer.Argument(..., help="Assembly bundle made with --export lammps."),
    relax: int = typer.Option(1500, "--relax", help="Damped steps that relax the pour's overlaps."),
    steps: int = typer.Option(2500, "--steps", help="Settling steps under gravity after them."),
    workdir: Path | None = typer.Option(None, "--workdir", help="Folder to run in (kept); default a temporary one."),
    as_json: bool = typer.Option(False, "--json", help="Print one JSON document."),
) -> None:
    """Settle the bundle's assembly in LAMMPS: spheres and grains kept, steps, wall seconds, largest
    speed, kinetic energy, porosity before (the pour's) and after, largest overlap between clumps."""
    from sandgen.dem.lammps_run import EngineMissing, settle_bundle

    if relax < 0 or steps < 1:
        fail("--relax must be at least 0 and --steps at least 1")
    if not bundle.is_file():
        fail(f"no bundle at {bundle}")
    tmp = None if workdir is not None else tempfile.TemporaryDirectory(prefix="sandgen-settle-")
    try:
        report = settle_bundle(bundle, workdir or Path(tmp.name), relax=relax, steps=steps)
    except EngineMissing as exc:
        fail(str(exc))
    except (ValueError, RuntimeError) as exc:
        fail(f"settling failed: {exc}")
    finally:
        if tmp is not None:
            tmp.cleanup()
    report.pop("thermo", None)
    emit(report, as_json, f"{report['steps']} steps in {report['wall_seconds']} s: {report['spheres_kept']} of "
                          f"{report['spheres']} spheres and {report.get('grains_kept')} of {report['grains']} grains kept, "
                          f"porosity {report['porosity_before']:.4f} -> {report.get('porosity_after', float('nan')):.4f}")
