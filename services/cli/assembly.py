"""`sandgen` commands of the assembly area: assemble, assembly-plan, settle, bench assembly, clumps and assembly-fidelity."""

from __future__ import annotations

import time
from pathlib import Path

import typer

from services.cli.util import emit, fail, need, progress_enabled

def _range(value: tuple[float, float] | None) -> tuple[float, float] | None:
    return None if value is None or value == (None, None) else (float(value[0]), float(value[1]))


def _wave_bar(total_mm: float, label: str):
    """A tqdm bar on stderr over the fill height, and the progress callback that drives it."""
    from tqdm import tqdm

    bar = tqdm(total=round(total_mm, 3), unit="mm", desc=label, disable=not progress_enabled(), leave=False)

    def update(event: dict) -> None:
        if event.get("stage") == "pour":
            bar.n = round(min(event["level_mm"], total_mm), 3)
            bar.set_postfix(wave=event["wave"], grains=event.get("added"))
            bar.refresh()
        else:
            bar.set_description(f"{label}: {event['stage']}")

    return bar, update


def _catalog_pool(filters, container, seed):
    """Pool from the catalog of the current settings; fails when too few grains match."""
    from sandgen.assembly.catalog_source import catalog_candidates, catalog_pool
    from sandgen.assembly.selection import choose, expected_count
    from sandgen.catalog.db import session_scope
    from sandgen.config import Settings

    settings = Settings()
    with session_scope(settings) as s:
        ids, volumes = catalog_candidates(s, filters)
        if len(ids) == 0:
            fail(f"no catalog grain matches the filters {filters.as_dict()} (generate grains first: sandgen generate)")
        expected = expected_count(container.volume_mm3, float(volumes.mean()))
        if len(ids) < expected:
            fail(f"only {len(ids)} catalog grains match the filters; about {expected} are needed "
                 f"(generate more, or POST /assemblies, which generates the deficit)")
        order, _ = choose(len(ids), volumes, container.volume_mm3, seed)
        return catalog_pool(s, [ids[i] for i in order]), len(ids)


def _assembly_order(source, fmt, collision, d_min, d_max, c, f, e, diameter, height, export, clump_accuracy):
    """`assemble`'s options checked (a clear failure naming the option otherwise): (mesh format name,
    Filters, Container, DEM codes)."""
    from sandgen.assembly.deposition import Container
    from sandgen.assembly.selection import Filters
    from sandgen.dem.clumps import check_accuracy
    from sandgen.dem.exports import parse_codes
    from sandgen.geometry.io import mesh_format

    if source not in ("catalog", "reference"):
        fail("--source must be catalog or reference")
    try:
        fmt = mesh_format(fmt).name
    except ValueError as exc:
        fail(f"--format: {exc}")
    if collision not in ("convex_hull", "mesh"):
        fail("--collision must be convex_hull or mesh")
    try:
        filters = Filters(d_min=d_min, d_max=d_max, c=_range(c), f=_range(f), e=_range(e))
        container = Container(diameter_mm=diameter, height_mm=height)
    except ValueError as exc:
        fail(str(exc))
    try:
        exports = parse_codes(export)
    except ValueError as exc:
        fail(f"--export: {exc}")
    if clump_accuracy is not None:
        try:
            check_accuracy(clump_accuracy)
        except ValueError as exc:
            fail(f"--clump-accuracy: {exc}")
    return fmt, filters, container, exports


def _assembly_pool(source, reference, filters, container, seed, exports, clump_accuracy):
    """The pool `assemble` pours from a grain folder or the catalog: (pool, matching grains, where they
    came from, the catalog's clumps for the exports or None)."""
    from sandgen.assembly.selection import reference_pool

    if source == "reference":
        if reference is None:
            fail("--source reference needs --reference DIR (a grain folder, e.g. from sandgen synth)")
        try:
            pool, _, matching = reference_pool(reference, filters, container.volume_mm3, seed)
        except (ValueError, OSError) as exc:
            fail(str(exc))
        return pool, matching, {"source": "reference", "reference": str(reference)}, None
    pool, matching = _catalog_pool(filters, container, seed)
    clumps_for = None
    if exports:
        from sandgen.config import Settings
        from services.worker.assembly_job import catalog_clumps_for

        clumps_for = catalog_clumps_for(Settings(), clump_accuracy)
    return pool, matching, {"source": "catalog"}, clumps_for


def assemble(
    d_min: float | None = typer.Option(None, "--d-min", help="Smallest grain size D, mm."),
    d_max: float | None = typer.Option(None, "--d-max", help="Largest grain size D, mm."),
    c: tuple[float, float] | None = typer.Option(None, "--c", help="Compactness range LO HI."),
    f: tuple[float, float] | None = typer.Option(None, "--f", help="Flatness range LO HI."),
    e: tuple[float, float] | None = typer.Option(None, "--e", help="Elongation range LO HI."),
    source: str = typer.Option("catalog", "--source", help="catalog | reference"),
    reference: Path | None = typer.Option(None, "--reference", help="Grain folder (with --source reference)."),
    diameter: float = typer.Option(1.4, "--diameter", help="Container inner diameter, mm."),
    height: float = typer.Option(2.5, "--height", help="Container height (fill height), mm."),
    seed: int = typer.Option(0, "--seed", help="Seed of the selection, drop positions and orientations."),
    fmt: str = typer.Option("stl", "--format", help="Mesh format of the bundle (any format sandgen writes)."),
    collision: str = typer.Option("convex_hull", "--collision", help="Collision shape: convex_hull | mesh."),
    out: Path = typer.Option(..., "--out", help="Bundle zip to write."),
    export: str = typer.Option("", "--export", help="DEM decks the bundle carries, comma-separated: "
                                                    "lammps, liggghts, yade, spheres."),
    clump_accuracy: float | None = typer.Option(None, "--clump-accuracy",
                                                help="Clump accuracy in [0.5, 0.99] (default 0.8): more spheres, closer fit."),
    as_json: bool = typer.Option(False, "--json", help="Print one JSON document."),
) -> None:
    """Pour grains of a targeted size and shape into a cylinder (Blender) and write the bundle zip."""
    need("deposition", "assemble")
    from sandgen.assembly.deposition import DepositionError, PourParams
    from sandgen.assembly.pipeline import build_assembly

    fmt, filters, container, exports = _assembly_order(source, fmt, collision, d_min, d_max, c, f, e, diameter,
                                                       height, export, clump_accuracy)
    t0 = time.time()
    pool, matching, where, clumps_for = _assembly_pool(source, reference, filters, container, seed, exports,
                                                       clump_accuracy)
    bar, update = _wave_bar(height, "pour")
    try:
        metrics = build_assembly(pool, container, seed, fmt, out, progress=update,
                                 params=PourParams(collision=collision),
                                 source={**where, "filters": filters.as_dict(), "matching_grains": matching},
                                 exports=exports, clump_accuracy=clump_accuracy, clumps_for=clumps_for)
    except (DepositionError, ValueError) as exc:
        bar.close()
        fail(f"assembly failed: {exc}")
    bar.close()
    result = {"out": str(out), "seconds": round(time.time() - t0, 2), **metrics}
    def fmt3(x):
        return "n/a" if x is None else f"{x:.3f}"

    emit(result, as_json,
         f"wrote {out}: {metrics['grains']} grains, porosity {fmt3(metrics['porosity'])} "
         f"(central {fmt3(metrics['porosity_central'])}), CN {metrics['CN']:.2f}, "
         f"transitivity {metrics['transitivity']:.3f}, local efficiency {metrics['local_efficiency']:.3f}"
         + (f"; DEM decks {', '.join(exports)}: {metrics['dem']['spheres']} spheres" if exports else ""))


def bench_assembly(
    reference: Path | None = typer.Option(None, "--reference",
                                             help="Grain folder to draw from (default: synthesise one)."),
    synth_n: int = typer.Option(40000, "--synth-n", help="Grains to synthesise when no --reference is given."),
    small: int = typer.Option(250, "--small", help="Grains of the first pour (random reference grains)."),
    large: int = typer.Option(1600, "--large", help="Grains of the range-A pour (D in [0.1225, 0.14] mm)."),
    skip_large: bool = typer.Option(False, "--skip-large", help="Only the small pour."),
    seed: int = typer.Option(0, "--seed"),
    as_json: bool = typer.Option(False, "--json", help="Print one JSON document."),
) -> None:
    """Wall time and grains per second of a ~250-grain pour and of a range-A pour (~1,600 grains).

    Both pours use a 1.4 mm cylinder whose height is chosen so that container volume x 0.5 (the
    measured solid fraction) / mean grain volume of the selection is the asked count; the report
    gives the height, the selection's expected count and the grains poured.
    """
    need("deposition", "bench assembly")
    from services.bench.assembly import bench_assembly as run

    try:
        report = run(reference, synth_n, small, large, skip_large, seed, bar_for=_wave_bar)
    except ValueError as exc:
        fail(str(exc))
    lines = [f"{k}: {v['grains_poured']} grains in {v['wall_seconds']} s ({v['grains_per_second']} grains/s)"
             if "wall_seconds" in v else f"{k}: {v}" for k, v in report.items() if isinstance(v, dict)]
    emit(report, as_json, "\n".join(lines))
    failed = [k for k, v in report.items() if isinstance(v, dict) and "error" in v]
    if failed:
        fail(f"pour failed: {', '.join(failed)}", code=1)


def bench_clumps(
    grains: Path | None = typer.Option(None, "--grains", help="Grain folder (default: synthesise --n stand-in grains)."),
    n: int = typer.Option(500, "--n", help="Grains to synthesise (sandgen synth --seed 0) without --grains."),
    accuracy: float | None = typer.Option(None, "--accuracy", help="Clump accuracy (default: the default setting)."),
    as_json: bool = typer.Option(False, "--json", help="Print one JSON document."),
) -> None:
    """Clump every grain at one accuracy: median and 95th percentile of the volume error, the inertia
    error (largest over the principal moments) and the surface distances; spheres per grain."""
    from services.bench.clumps import bench_clumps as run

    try:
        report = run(grains, n, accuracy, progress=progress_enabled())
    except ValueError as exc:
        fail(str(exc))
    v, i, s = report["volume_error_abs"], report["inertia_error"], report["spheres_per_grain"]
    emit(report, as_json, f"{report['grains'] - report['failed']} grains at accuracy {report['accuracy']:g}: "
                          f"volume error median {v['median']:.2%} (p95 {v['p95']:.2%}), inertia error median "
                          f"{i['median']:.2%} (p95 {i['p95']:.2%}), spheres per grain median {s['median']:.0f} "
                          f"(p95 {s['p95']:.0f})")


def bench_assembly_fidelity(
    training: Path = typer.Option(..., "--training", help="Grain folder of training grains (sandgen synth ...)."),
    generated: Path = typer.Option(..., "--generated", help="Grain folder of generated grains (sandgen generate ...)."),
    pours: int = typer.Option(3, "--pours", help="Pours of each kind (at least 3), seeds --seed, --seed + 1, ..."),
    seed: int = typer.Option(0, "--seed", help="First seed."),
    diameter: float = typer.Option(1.4, "--diameter", help="Container diameter, mm (the paper's)."),
    height: float = typer.Option(2.5, "--height", help="Container height, mm (the paper's)."),
    as_json: bool = typer.Option(False, "--json", help="Print one JSON document."),
) -> None:
    """Pour the paper's range C (D 0.35-0.3535 mm) into its container several times with training
    grains and with generated grains (different seeds); the generated pours' mean porosity and mean
    coordination number must lie within the spread (min to max) of the training pours. Exits 1
    when they do not, or when a pour fails."""
    need("deposition", "bench assembly-fidelity")
    from services.bench.assembly_fidelity import bench_assembly_fidelity as run

    try:
        report = run(training, generated, pours, seed, diameter, height, progress=progress_enabled())
    except ValueError as exc:
        fail(str(exc))
    if "failed" in report:
        emit(report, as_json, "\n".join(report["failed"]))
        fail(f"{len(report['failed'])} pours failed", code=1)
    lines = [f"{k}: training {v['training_band'][0]:.4g}..{v['training_band'][1]:.4g}, generated mean "
             f"{v['generated_mean']:.4g} ({'within' if v['holds'] else 'outside'} the band)"
             for k, v in report["verdict"].items()]
    emit(report, as_json, "\n".join(lines))
    if not report["holds"]:
        raise typer.Exit(1)


def assembly_plan(
    d_min: float | None = typer.Option(None, "--d-min", help="Smallest grain size D, mm."),
    d_max: float | None = typer.Option(None, "--d-max", help="Largest grain size D, mm."),
    c: tuple[float, float] | None = typer.Option(None, "--c", help="Compactness range LO HI."),
    f: tuple[float, float] | None = typer.Option(None, "--f", help="Flatness range LO HI."),
    e: tuple[float, float] | None = typer.Option(None, "--e", help="Elongation range LO HI."),
    diameter: float = typer.Option(1.4, "--diameter", help="Container inner diameter, mm."),
    height: float = typer.Option(2.5, "--height", help="Container height (fill height), mm."),
    as_json: bool = typer.Option(False, "--json", help="Print one JSON document."),
) -> None:
    """What POST /assemblies would generate for these ranges on the current catalog and default model:
    grains matching now, about needed, the expected match fraction of new grains, grains one job makes."""
    from sandgen.assembly.deposition import Container
    from sandgen.assembly.selection import Filters
    from sandgen.catalog.db import session_scope, upgrade
    from sandgen.config import Settings
    from sandgen.model.condition import UnreachableBox
    from services.worker.assembly_job import MAX_GENERATION_ROUNDS, plan_deficit

    settings = Settings()
    try:
        filters = Filters(d_min=d_min, d_max=d_max, c=_range(c), f=_range(f), e=_range(e))
        container = Container(diameter_mm=diameter, height_mm=height)
    except ValueError as exc:
        fail(str(exc))
    if settings.embedded:
        upgrade(settings.catalog_url)
    with session_scope(settings) as s:
        try:
            plan = plan_deficit(s, settings, filters, container)
        except UnreachableBox as exc:
            fail(f"refused (422): the catalog lacks grains of these ranges and the model cannot generate them: {exc}")
    refused = plan.impossible or plan.fraction * plan.n_generate * MAX_GENERATION_ROUNDS < plan.deficit
    out = {"have": plan.have, "needed": plan.needed, "deficit": plan.deficit, "match_fraction": plan.fraction,
           "judged_from": plan.basis, "generate": plan.n_generate, "refused_422": refused}
    emit(out, as_json, f"{plan.have} grains match, about {plan.needed} needed: "
                       + ("refused (422)" if refused else f"generate {plan.n_generate} "
                          f"(expected match fraction {plan.fraction:.3g}, from {plan.basis})"))


def register(app: typer.Typer, bench: typer.Typer) -> None:
    """Add this area's commands to the main app and the bench group."""
    app.command("assemble")(assemble)
    app.command("assembly-plan")(assembly_plan)
    from services.cli.dem_settle import settle

    app.command("settle")(settle)
    bench.command("assembly")(bench_assembly)
    bench.command("clumps")(bench_clumps)
    bench.command("assembly-fidelity")(bench_assembly_fidelity)
