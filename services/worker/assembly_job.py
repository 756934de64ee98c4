"""An assembly job of the catalog: select grains (or ask for more), pour, record the result.

`run_assembly(assembly_id, settings)` is what the Celery task `sandgen.deposit_assembly` and the
embedded worker call. It is idempotent: a done or failed assembly is left as it is.
"""

from __future__ import annotations

import json
import logging
import math
from datetime import UTC, datetime
from pathlib import Path

from sandgen.assembly.catalog_source import (
    catalog_candidates,
    catalog_pool,
    container_from_params,
    estimated_volume,
    filters_from_params,
    grain_filter,
)
from sandgen.assembly.deposition import DepositionError
from sandgen.assembly.selection import Filters, choose, expected_count
from sandgen.jsonio import to_json
from services.worker.dispatch import dispatcher_for
from services.worker.job_maker import create_model_generation_job

log = logging.getLogger(__name__)

MAX_GENERATION_ROUNDS = 3  # generation jobs one assembly may ask for before it gives up
MAX_ATTEMPTS = 3  # runs of one assembly (a worker killed mid-pour leaves it running)
STALE_RUNNING_S = 1800.0  # a running assembly not updated for this long was lost with its worker


def generation_size(deficit: int, match_fraction: float, limit: int) -> int:
    """Grains to generate so that about `deficit` of them match (generated grains are filtered)."""
    frac = min(1.0, max(match_fraction, 1e-3))
    return int(min(limit, max(deficit, math.ceil(1.2 * deficit / frac))))


def request_grains(session, settings, assembly, deficit: int, filters: Filters) -> tuple[str, int]:
    """Create a generation job for the deficit with the catalog's job API (flushed, not committed,
    not yet submitted). Returns (job id, grains asked for)."""
    from sandgen.catalog import queries
    from sandgen.catalog.models import Grain

    total = session.query(Grain).count()
    matching = queries.count_grains(session, grain_filter(filters))
    n = generation_size(deficit, matching / total if total else 0.05, settings.sandgen_max_generate)
    seed = int(assembly.params.get("seed", 0)) * 1000 + assembly.attempts + 17
    params = {"n": n, "seed": seed, "steps": None, "sampler": None, "backend": None, "model": None,
              "for_assembly": assembly.id}
    job = create_model_generation_job(session, n, params, seed, settings.resolve_model(None),
                                           settings.sandgen_batch_size)
    return job.id, n


def bundle_path(settings, assembly_id: str) -> Path:
    return Path(settings.bundles_dir) / f"{assembly_id}.zip"


def _age_s(when) -> float:
    """Seconds since a catalog timestamp (SQLite returns naive UTC, PostgreSQL aware)."""
    if when is None:
        return float("inf")
    if when.tzinfo is None:
        when = when.replace(tzinfo=UTC)
    return (datetime.now(UTC) - when).total_seconds()


def _prepare(s, settings, assembly_id: str) -> dict:
    """First step of a run, in one transaction: validate, check the grains, mark running or waiting.

    Returns {"status": ..., and for a pour: "params", "filters", "container", "ids"/"volumes"}.
    """
    from sandgen.catalog.models import Assembly, Job, utcnow

    a = s.get(Assembly, assembly_id)
    if a is None:
        raise LookupError(f"no assembly {assembly_id}")
    if a.status in ("done", "failed"):
        return {"status": a.status}

    def fail(reason: str) -> dict:
        a.status, a.error, a.updated_at = "failed", reason[:4000], utcnow()
        return {"status": "failed"}

    if a.status == "running" and _age_s(a.updated_at) < STALE_RUNNING_S:
        return {"status": "running", "busy": True}  # another worker pours it (e.g. a redelivered task)
    params = dict(a.params or {})
    if a.attempts >= MAX_ATTEMPTS:
        return fail(f"gave up after {a.attempts} attempts (worker lost mid-pour?)")
    try:
        filters = filters_from_params(params)
        container = container_from_params(params)
    except (ValueError, TypeError) as exc:
        return fail(f"invalid request: {exc}")
    if a.status == "waiting_for_grains" and a.generation_job_id is not None:
        job = s.get(Job, a.generation_job_id)
        if job is not None and job.status == "failed":
            return fail(f"generation job {job.id} failed: {job.error}")
        if job is not None and job.status != "done":
            return {"status": a.status}
    out = {"params": params, "filters": filters, "container": container}
    if params.get("source", "catalog") == "reference":
        if not getattr(settings, "sandgen_reference_dir", None):
            return fail("source 'reference' needs SANDGEN_REFERENCE_DIR on the server")
    else:
        ids, volumes = catalog_candidates(s, filters)
        # As many as the container is expected to take (the pool draws up to pool_size of them).
        mean_volume = float(volumes.mean()) if len(ids) else estimated_volume(s, filters)
        needed = expected_count(container.volume_mm3, mean_volume)
        if len(ids) < needed:
            rounds = int(params.get("generation_rounds", 0))
            if rounds >= MAX_GENERATION_ROUNDS:
                return fail(f"only {len(ids)} catalog grains match the filters after {rounds} generation "
                            f"rounds; about {needed} are needed")
            try:
                job_id, n = request_grains(s, settings, a, needed - len(ids), filters)
            except ValueError as exc:  # no model to generate with
                return fail(f"only {len(ids)} catalog grains match the filters (about {needed} needed) "
                            f"and no grains can be generated: {exc}")
            a.generation_job_id = job_id
            a.params = {**params, "generation_rounds": rounds + 1}
            a.status, a.progress, a.updated_at = "waiting_for_grains", 0.0, utcnow()
            log.info("assembly %s waits for %d grains (job %s)", assembly_id, n, job_id)
            return {"status": "waiting_for_grains", "job_id": job_id}
        out.update(ids=ids, volumes=volumes)
    a.status, a.attempts, a.progress, a.error, a.updated_at = "running", a.attempts + 1, 0.0, None, utcnow()
    return {**out, "status": "running"}


def run_assembly(assembly_id: str, settings) -> str:
    """Advance one assembly: pour it, or ask for the grains it lacks.

    Returns
    -------
    The assembly's status afterwards (done, failed, waiting_for_grains; unchanged when it was
    already finished or still waits). A failed pour is recorded as failed with its reason, not raised.
    """
    from sandgen.assembly.pipeline import build_assembly
    from sandgen.assembly.selection import reference_pool
    from sandgen.catalog.db import session_scope
    from sandgen.catalog.models import Assembly, utcnow

    with session_scope(settings) as s:
        step = _prepare(s, settings, assembly_id)
    if step["status"] == "waiting_for_grains" and "job_id" in step:
        dispatcher_for(settings).submit_generation(step["job_id"])
    if step["status"] != "running" or step.get("busy"):
        return step["status"]
    params, filters, container = step["params"], step["filters"], step["container"]
    seed = int(params.get("seed", 0))
    source = params.get("source", "catalog")

    def record(status: str, error: str | None = None, metrics: dict | None = None, path: Path | None = None):
        with session_scope(settings) as s:
            a = s.get(Assembly, assembly_id)
            a.status, a.error, a.metrics, a.updated_at = status, error, metrics, utcnow()
            if status == "done":
                a.progress, a.bundle_path = 1.0, str(path)
        return status

    try:
        if source == "reference":
            pool, _, _ = reference_pool(settings.sandgen_reference_dir, filters, container.volume_mm3, seed)
        else:
            order, _ = choose(len(step["ids"]), step["volumes"], container.volume_mm3, seed)
            with session_scope(settings) as s:
                pool = catalog_pool(s, [step["ids"][i] for i in order])
    except (ValueError, OSError) as exc:
        return record("failed", f"grain selection failed: {exc}")

    def progress(event: dict) -> None:
        if event.get("stage") == "pour" and "level_mm" in event:
            with session_scope(settings) as s:
                row = s.get(Assembly, assembly_id)
                row.progress = float(min(0.9, 0.9 * event["level_mm"] / container.height_mm))
                row.updated_at = utcnow()

    out = bundle_path(settings, assembly_id)
    try:
        metrics = build_assembly(pool, container, seed, params.get("format", "stl"), out, progress=progress,
                                 source={"source": source, "filters": filters.as_dict()})
    except (DepositionError, ValueError) as exc:
        return record("failed", str(exc))
    return record("done", metrics=json.loads(to_json(metrics)), path=out)
