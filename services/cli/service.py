"""`sandgen` commands of the service area: serve, worker, bench catalog, bench pipeline."""

from __future__ import annotations

import typer

from services.cli.util import emit, fail, need


def register(app: typer.Typer, bench: typer.Typer) -> None:
    """Add this area's commands to the main app and the bench group."""
    app.command("serve")(serve)
    app.command("migrate")(migrate)
    app.command("worker")(worker)
    bench.command("catalog")(bench_catalog)
    bench.command("pipeline")(bench_pipeline)
    bench.command("assembly-deficit")(bench_assembly_deficit)


def serve(
    host: str = typer.Option(None, help="Bind address (default SANDGEN_HOST or 127.0.0.1)."),
    port: int = typer.Option(None, help="Port (default SANDGEN_PORT or 8000)."),
) -> None:
    """Start the HTTP API. Embedded default (SQLite + in-process worker) unless DATABASE_URL and
    CELERY_BROKER_URL are set."""
    from sandgen.config import Settings
    from services.api.server import serve as run

    settings = Settings()
    if not settings.embedded or not settings.catalog_url.startswith("sqlite") or settings.sandgen_redis_url:
        need("service", "a PostgreSQL catalog, a Celery broker or a Redis rate limiter")
    if bool(settings.database_url) != bool(settings.celery_broker_url):
        typer.echo("note: only one of DATABASE_URL / CELERY_BROKER_URL is set; "
                   + ("jobs run in the embedded worker" if settings.embedded else "the catalog is the SQLite file"),
                   err=True)
    typer.echo(f"sandgen serve: {describe_mode(settings)}", err=True)
    settings.sandgen_host = host or settings.sandgen_host  # the bind address decides if keys are required
    run(settings, settings.sandgen_host, port or settings.sandgen_port)


def migrate(as_json: bool = typer.Option(False, "--json", help="Print one JSON document.")) -> None:
    """Bring the catalog (DATABASE_URL, or the embedded SQLite file) to the newest schema."""
    from sqlalchemy.engine import make_url
    from sqlalchemy.exc import SQLAlchemyError

    from sandgen.catalog.db import head_revision, upgrade
    from sandgen.config import Settings

    settings = Settings()
    if not settings.catalog_url.startswith("sqlite"):
        need("service", "a PostgreSQL catalog")
    catalog = make_url(settings.catalog_url).render_as_string(hide_password=True)
    try:
        upgrade(settings.catalog_url)
    except SQLAlchemyError as exc:
        fail(f"cannot migrate {catalog}: {exc.__class__.__name__}: {str(exc).splitlines()[0]}")
    emit({"catalog": catalog, "revision": head_revision()}, as_json, f"{catalog} at revision {head_revision()}")


def describe_mode(settings) -> str:
    """One line naming the mode, the catalog and the broker (passwords hidden)."""
    from sqlalchemy.engine import make_url

    catalog = make_url(settings.catalog_url).render_as_string(hide_password=True)
    if settings.embedded:
        worker = "in-process worker" if settings.sandgen_embedded_worker else "no worker"
        return f"embedded mode, catalog {catalog}, {worker}"
    broker = make_url(settings.celery_broker_url).render_as_string(hide_password=True)
    return f"service mode, catalog {catalog}, broker {broker}"


def worker(
    queues: str = typer.Option("generation", help="Comma-separated queues: generation, deposition."),
    concurrency: int = typer.Option(1, min=1, help="Worker processes."),
    loglevel: str = typer.Option("INFO", help="Celery log level."),
) -> None:
    """Start a Celery worker (needs CELERY_BROKER_URL and DATABASE_URL)."""
    need("service", "worker")
    from sandgen.config import Settings

    settings = Settings()
    if settings.embedded:
        fail("CELERY_BROKER_URL is not set: `sandgen serve` runs an embedded worker without one")
    known = {settings.sandgen_generation_queue, settings.sandgen_deposition_queue}
    names = [q.strip() for q in queues.split(",") if q.strip()]
    unknown = [q for q in names if q not in known]
    if not names or unknown:
        fail(f"unknown queue(s) {', '.join(unknown) or queues!r}; expected {', '.join(sorted(known))}")
    import os

    # OpenMP pools (torch, PyMeshLab) of the worker's processes get SANDGEN_THREADS threads, not every core.
    os.environ.setdefault("OMP_NUM_THREADS", str(settings.sandgen_threads))
    from services.worker.celery_app import make_celery, node_name

    celery = make_celery(settings)
    celery.worker_main(["worker", "-Q", ",".join(names), "--concurrency", str(concurrency), "--pool", "prefork",
                        "--loglevel", loglevel, "-n", node_name(names), "--without-gossip",
                        "--without-mingle"])


def bench_catalog(
    grains: int = typer.Option(50_000, min=1, help="Stand-in grains to store through the real insert path."),
    rows: int = typer.Option(None, min=1, help="Instead: synthetic rows to bulk-load with COPY (meshes shared)."),
    reference_grains: int = typer.Option(2048, min=2, help="With --rows: stand-in grains the rows are drawn from."),
    requests: int = typer.Option(200, min=1, help="Requests per query (a p95 wants at least 100)."),
    deep_page: int = typer.Option(100, min=2, help="With --rows: the page of the deep-page query."),
    database_url: str = typer.Option(None, help="PostgreSQL URL (default: a scratch database on 127.0.0.1)."),
    seed: int = typer.Option(0),
    as_json: bool = typer.Option(False, "--json", help="Print one JSON document."),
) -> None:
    """Insert rate and GET /grains, GET /stats latency over a synthetic catalog on PostgreSQL.

    With --rows, the catalog is N bulk-loaded rows of two models; the boxes match 0.1 % to 10 % of them,
    and every query is timed with and without `model=`, the deep page (--deep-page) included.
    """
    need("service", "bench catalog")
    from services.bench.catalog import run_catalog_bench, run_rows_bench

    try:
        if rows is not None:
            result = run_rows_bench(rows, requests, database_url, seed, reference_grains, deep_page)
        else:
            result = run_catalog_bench(grains, requests, database_url, seed)
    except RuntimeError as exc:
        fail(str(exc))
    latency = "\n".join(f"{k}: p50 {v['p50_ms']:.1f} ms, p95 {v['p95_ms']:.1f} ms (n = {v['requests']})"
                        for k, v in result["latency"].items())
    if rows is not None:
        text = (f"load: {result['load']['rows_per_s']:.0f} rows/s by COPY, indexes {result['load']['index_build_s']:.0f} s; "
                f"stored {result['rows_stored']} of {result['rows_expected']}\n" + latency)
    else:
        text = (f"insert: {result['insert']['grains_per_s']:.0f} grains/s "
                f"({result['insert']['bytes_per_grain']:.0f} B mesh per grain)\n" + latency)
    emit(result, as_json, text)
    if rows is not None and (result["lost"] or result["duplicated"]):
        raise typer.Exit(1)


def bench_pipeline(
    n: int = typer.Option(5_000, "--n", min=1, help="Grains to generate."),
    workers: int = typer.Option(1, min=1, help="`sandgen worker` processes (one task at a time each)."),
    threads: int = typer.Option(None, min=1, help="Compute threads per worker (default: cores / workers)."),
    steps: int = typer.Option(None, min=1, help="Sampling steps (default: the model's)."),
    sampler: str = typer.Option(None, help="Sampler (default: the model's)."),
    seed: int = typer.Option(0),
    as_json: bool = typer.Option(False, "--json", help="Print one JSON document."),
) -> None:
    """Grains end to end in service mode (PostgreSQL, Redis, workers and API started here): grains per
    second from POST to done, seconds per stage summed over the workers, CPU use, grains counted."""
    need("service", "bench pipeline")
    from services.bench.pipeline import run_pipeline_bench

    try:
        r = run_pipeline_bench(n, workers, threads, seed, steps, sampler)
    except RuntimeError as exc:
        fail(str(exc))
    stages = ", ".join(f"{k} {v:.1f} s" for k, v in r["stage_s"].items())
    text = (f"{r['grains']} grains, {r['workers']} worker(s) x {r['threads_per_worker']} thread(s): "
            f"{r['seconds']:.1f} s, {r['grains_per_s']:.2f} grains/s\n"
            f"stages (summed over workers): {stages}; queue wait mean {r['queue_wait_s']['mean']:.1f} s\n"
            f"worker CPU {r['cpu']['workers_s']:.0f} s ({r['cpu']['workers_cores_used']:.2f} cores); "
            f"stored {r['grains_stored']}, lost {r['lost']}, duplicated {r['duplicated']}")
    emit(r, as_json, text)
    if r["lost"] or r["duplicated"] or r["jobs_done"] != r["jobs"]:
        raise typer.Exit(1)


def bench_assembly_deficit(
    unconditional: str = typer.Option(..., "--unconditional", help="Model directory of an unconditional model."),
    conditional: str = typer.Option(..., "--conditional", help="Model directory of a conditional model."),
    range_name: str = typer.Option("C", "--range", help="The paper's assembly range, A to F."),
    diameter: float = typer.Option(1.4, "--diameter", help="Container inner diameter, mm."),
    height: float = typer.Option(2.5, "--height", help="Container height (fill height), mm."),
    seed: int = typer.Option(0, "--seed", help="Seed of the assembly request."),
    timeout_s: float = typer.Option(7200.0, "--timeout-s", min=1, help="Seconds each assembly may take."),
    order: str = typer.Option("unconditional-first", "--order", help="unconditional-first or conditional-first."),
    threads: int = typer.Option(None, "--threads", min=1,
                                help="Worker compute threads (default: SANDGEN_THREADS, else 1)."),
    out: str = typer.Option(None, "--out", help="Also write the JSON report to this file."),
    as_json: bool = typer.Option(False, "--json", help="Print one JSON document."),
) -> None:
    """POST /assemblies of one range on an empty catalog with an unconditional and a conditional default
    model, one after the other (`sandgen serve`, embedded worker, fresh SQLite catalog each): wall time
    from the POST to done, the deficit jobs' grains, the pour's metrics. Exits 1 when an assembly does not
    finish or the conditional run is not at least 3 times faster."""
    need("service", "bench assembly-deficit")
    need("deposition", "bench assembly-deficit")
    from pathlib import Path

    from sandgen.jsonio import to_json
    from services.bench.assembly_deficit import BenchError, run_assembly_deficit_bench, summary_table

    try:
        report = run_assembly_deficit_bench(
            Path(unconditional), Path(conditional), range_name.upper(),
            container={"diameter_mm": diameter, "height_mm": height}, seed=seed, timeout_s=timeout_s, order=order,
            threads=threads, progress=lambda line: typer.echo(line, err=True))
    except (BenchError, ValueError) as exc:
        fail(str(exc))
    if out:
        Path(out).write_text(to_json(report) + "\n")
    emit(report, as_json, summary_table(report))
    if not report["passed"]:
        typer.echo("not passed: " + "; ".join(report["reasons"]), err=True)
        raise typer.Exit(1)
