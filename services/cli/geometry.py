"""`sandgen` commands of the geometry area: synth, import, metrics, stats, bench geometry and resolution."""

from __future__ import annotations

from pathlib import Path

import typer

from services.cli.util import emit, fail, progress_enabled


def _size_line(s: dict) -> str:
    return "  ".join(f"{k} {s[k]:.4g}" for k in ("D10", "D30", "D60", "Cu", "Cc", "mean", "median", "std", "min", "max"))


def _shape_line(s: dict) -> str:
    return "  ".join(f"{k} {v:.3f}" for k, v in s.items())


def _descriptor_line(s: dict) -> str:
    from sandgen.geometry.stats import DESCRIPTOR_KEYS

    return "  ".join(f"{k} {s[f'{k}_median']:.3f}" for k in DESCRIPTOR_KEYS if f"{k}_median" in s) + " (medians)"


def _tables(result: dict) -> str:
    """The size, shape and (when measured) Sand Atlas descriptor lines of a summary."""
    text = f"size   {_size_line(result['size'])}\nshape  {_shape_line(result['shape'])}"
    if "descriptors" in result:
        text += f"\natlas  {_descriptor_line(result['descriptors'])}"
    return text


def synth(
    n: int = typer.Option(1542, "--n", min=1, help="Number of grains."),
    seed: int = typer.Option(0, "--seed", min=0, help="Random seed (same seed, same grains)."),
    out: Path = typer.Option(..., "--out", help="Output grain folder."),
    calibration: str = typer.Option("joint", "--calibration", help="Shape calibration: joint (paper table and real sand) or paper (the table alone)."),
    as_json: bool = typer.Option(False, "--json", help="Print one JSON document."),
) -> None:
    """Write N synthetic F50-like grains (600 vertices each, PLY in mm) and their manifest."""
    from sandgen.data.folder import manifest_descriptors, write_grain_folder
    from sandgen.data.synth import CALIBRATIONS, params_meta, synth_grains
    from sandgen.geometry.metrics import batch_metrics
    from sandgen.geometry.stats import summary

    if calibration not in CALIBRATIONS:
        fail(f"unknown calibration {calibration!r}: one of {', '.join(CALIBRATIONS)}")
    shape = CALIBRATIONS[calibration]
    verts, faces = synth_grains(n, seed, shape)
    meshes = [(v, faces) for v in verts]
    metrics = batch_metrics(meshes)
    names = [f"grain_{i:05d}" for i in range(n)]
    meta = {"kind": "synthetic", "generator": "sandgen.data.synth", "seed": seed, "calibration": calibration,
            **params_meta(shape)}
    try:
        write_grain_folder(out, names, meshes, meta, metrics=metrics, progress=progress_enabled())
    except OSError as exc:
        fail(f"cannot write {out}: {exc}")
    result = {"out": str(out), **summary(*([m[k] for m in metrics] for k in "DCFE"), descriptors=manifest_descriptors(metrics))}
    emit(result, as_json, f"wrote {n} grains to {out}\n{_tables(result)}")


def stats(
    directory: Path = typer.Argument(..., help="A grain folder."),
    d_min: float | None = typer.Option(None, "--d-min", help="Lower end of a D range (mm) for out_of_range."),
    d_max: float | None = typer.Option(None, "--d-max", help="Upper end of a D range (mm) for out_of_range."),
    as_json: bool = typer.Option(False, "--json", help="Print one JSON document."),
) -> None:
    """Gradation and shape statistics of a grain folder (from its manifest)."""
    from sandgen.data.folder import manifest_descriptors, read_manifest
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
    try:
        result = summary(*([r[k] for r in rows] for k in "DCFE"), d_range=d_range, descriptors=manifest_descriptors(rows))
    except (KeyError, TypeError, ValueError) as exc:
        fail(f"{directory}/manifest.csv is not a valid manifest ({type(exc).__name__}: {exc})")
    text = f"{result['count']} grains\n{_tables(result)}"
    if d_range:
        text += f"\noutside [{d_min}, {d_max}] mm: {result['size']['out_of_range']} ({result['size']['out_of_range_pct']:.2f} %)"
    emit(result, as_json, text)


def import_meshes(
    src: Path = typer.Argument(..., help="A folder of STL/OBJ/PLY grain meshes (searched recursively), a .zip of them, or one file."),
    out: Path = typer.Option(..., "--out", help="Output grain folder."),
    unit: str = typer.Option("mm", "--unit", help="Unit of the files: mm, um or voxel."),
    voxel_size: float | None = typer.Option(None, "--voxel-size", help="Voxel edge in mm (with --unit voxel)."),
    as_json: bool = typer.Option(False, "--json", help="Print one JSON document."),
) -> None:
    """Resample real grain meshes to the 600-vertex template form at their own D (metrics before and after).

    A Sand Atlas mesh download (a zip of STL files in µm, one grain per file) imports with --unit um."""
    from sandgen.data.importer import import_folder

    try:
        report = import_folder(src, out, unit=unit, voxel_size=voxel_size, progress=progress_enabled())
    except (ValueError, OSError) as exc:
        fail(str(exc))
    result = {"out": str(out), **report.summary()}
    lines = [f"imported {len(report.imported)}, skipped {len(report.errors)}, ignored {report.ignored} non-mesh files"]
    lines += [f"  skipped {e['file']}: {e['reason']}" for e in report.errors]
    lines += [f"  {n['file']}: {n['note']}" for n in report.notes]
    if report.imported:
        lines.append(f"wrote {out}")
    emit(result, as_json, "\n".join(lines))
    if not report.imported:
        raise typer.Exit(1)


def metrics(
    meshes: list[Path] = typer.Argument(..., help="Mesh files (STL/OBJ/PLY, mm)."),
    as_json: bool = typer.Option(False, "--json", help="Print one JSON document."),
) -> None:
    """D, C, F, E, volume, area, watertightness, vertex count and the Sand Atlas descriptors of mesh files."""
    from sandgen.geometry.io import MeshReadError, read_mesh
    from sandgen.geometry.metrics import grain_metrics

    rows, errors = [], []
    for path in meshes:
        try:
            rows.append({"file": str(path), **grain_metrics(*read_mesh(path))})
        except MeshReadError as exc:
            errors.append({"file": str(path), "reason": str(exc)})
    lines = [
        f"{r['file']}: D {r['D']:.4g} mm  C {r['C']:.3f}  F {r['F']:.3f}  E {r['E']:.3f}  volume {r['volume']:.4g} mm3  "
        f"area {r['area']:.4g} mm2  watertight {r['watertight']}  vertices {r['n_vertices']}\n"
        f"  axes {r['axis_major']:.4g}/{r['axis_middle']:.4g}/{r['axis_minor']:.4g} mm  flatness {r['flatness']:.3f}  "
        f"elongation {r['elongation']:.3f}  sphericity {r['sphericity']:.3f}  convexity {r['convexity']:.3f}"
        for r in rows
    ] + [f"{e['file']}: error: {e['reason']}" for e in errors]
    emit({"grains": rows, "errors": errors}, as_json, "\n".join(lines))
    if errors:
        raise typer.Exit(1)


def bench_geometry(
    n: int = typer.Option(1542, "--n", min=1, help="Number of synthetic grains."),
    seed: int = typer.Option(0, "--seed", min=0),
    calibration: str = typer.Option("joint", "--calibration", help="Shape calibration of the grains: joint or paper."),
    as_json: bool = typer.Option(False, "--json", help="Print one JSON document."),
) -> None:
    """Grains per second of synth, metrics and meshing over n synthetic grains, and meshing outcome rates."""
    from sandgen.geometry.meshing import OUTCOMES
    from services.bench.geometry import bench_geometry as run

    try:
        result = run(n, seed, calibration, progress=progress_enabled())
    except ValueError as exc:
        fail(str(exc))
    outcomes = result["meshing"]["outcomes"]
    text = (
        f"{n} grains: synth {result['synth']['grains_per_s']}/s, metrics {result['metrics']['grains_per_s']}/s, "
        f"min sphere {result['min_sphere']['grains_per_s']}/s, meshing {result['meshing']['grains_per_s']}/s\n"
        "meshing outcomes: " + ", ".join(f"{k} {outcomes[k]} ({100 * outcomes[k] / n:.1f} %)" for k in OUTCOMES)
    )
    emit(result, as_json, text)


def bench_resolution(
    n: int = typer.Option(400, "--n", min=1, help="Number of synthetic grains."),
    seed: int = typer.Option(0, "--seed", min=0),
    fine: int = typer.Option(10242, "--fine", min=601, help="Vertices of the fine template."),
    as_json: bool = typer.Option(False, "--json", help="Print one JSON document."),
) -> None:
    """Resolution bias of the shape descriptors: the same synthetic grains at 600 vertices and on a
    finer template, beside the real sand's medians (The Sand Atlas, Ottawa, CC BY 4.0)."""
    from services.bench.resolution import bench_resolution as run

    res = run(n, seed, fine, progress=progress_enabled())
    lines = [f"{n} grains, seed {seed}: median at 600 and {fine} vertices, per-grain bias (fine - 600: median, 5-95 %)",
             f"{'':<12}{'600':>8}{fine:>8}{'bias':>9}{'5 %':>9}{'95 %':>9}{'Ottawa':>9}"]
    for k, d in res["descriptors"].items():
        real = res["real"]["medians"].get(k)
        lines.append(f"{k:<12}{d['median_600']:>8.3f}{d['median_fine']:>8.3f}{d['bias_median']:>+9.3f}{d['bias_p5']:>+9.3f}"
                     f"{d['bias_p95']:>+9.3f}" + (f"{real:>9.3f}" if real is not None else ""))
    emit(res, as_json, "\n".join(lines))


def register(app: typer.Typer, bench: typer.Typer) -> None:
    """Add this area's commands to the main app and the bench group."""
    app.command("synth")(synth)
    app.command("import")(import_meshes)
    app.command("metrics")(metrics)
    app.command("stats")(stats)
    bench.command("geometry")(bench_geometry)
    bench.command("resolution")(bench_resolution)
