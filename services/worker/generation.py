"""One generation batch, start to finish: sample, mesh, measure, insert (plain functions).

Called by the Celery task `sandgen.generate_batch` and by the embedded worker; must run on the main
thread of its process (PyMeshLab meshing).
"""

from __future__ import annotations

import os
import socket
import time
from dataclasses import dataclass
from pathlib import Path

from sqlalchemy import select
from sqlalchemy.exc import IntegrityError

from sandgen.catalog import jobs
from sandgen.catalog.db import session_scope
from sandgen.catalog.models import FINAL_STATUSES, Job
from sandgen.catalog.queries import GrainFilter
from sandgen.config import Settings
from services.worker.model_cache import ModelCache

WORKER_NAME = f"{socket.gethostname()}:{os.getpid()}"


#: This process's loaded models (services.worker.model_cache), SANDGEN_MODEL_CACHE of them at most.
MODELS = ModelCache()


def _sampler(model_dir: str, backend: str, threads: int, size: int | None = None):
    """The loaded sampler of a model in this process (loaded on first use, kept between batches)."""
    return MODELS.get(Path(model_dir), backend, threads, size=size)


@dataclass(frozen=True)
class BatchSample:
    """The grains of one batch; for a targeted job also its grains sampled, the hits inside the box
    and, when the attempt cap left it short of its n grains, the error it ends with; the name of the
    model directory that generated them (stored with each grain)."""

    records: list[jobs.GrainRecord]
    sampled: int | None = None
    hits: int | None = None
    shortfall: str | None = None
    model_name: str | None = None


#: Seconds between two looks at whether a running batch's job has ended (cancelled, or failed).
STOP_CHECK_S = 0.5


def job_ended_check(settings: Settings, job_id: str, every_s: float = STOP_CHECK_S):
    """A callable saying whether the job has ended (sandgen.catalog.jobs.ENDED, or is gone): it reads
    the catalog at most once every `every_s` seconds, and is asked between sampling rounds."""
    last = [time.monotonic()]  # the batch was started just now, from a live job

    def ended() -> bool:
        now = time.monotonic()
        if now - last[0] < every_s:
            return False
        last[0] = now
        with session_scope(settings) as s:
            status = s.execute(select(Job.status).where(Job.id == job_id)).scalar_one_or_none()
        return status is None or status in jobs.ENDED

    return ended


def sample_batch(settings: Settings, params: dict, n: int, seed: int, timings: dict | None = None,
                 should_stop=None) -> BatchSample:
    """Generate, mesh and measure n grains of one batch; for a targeted job (params["box"]) only grains
    inside the box, up to the default attempt cap (sandgen.runtime.targeted.make_targeted_grains).

    Parameters
    ----------
    params : the job's stored request (model, backend, steps, sampler, box); seed : the batch seed;
    timings : dict to which the seconds per stage are added; should_stop : asked between sampling
    rounds (job_ended_check), None for never.

    Returns
    -------
    BatchSample with n GrainRecords (mesh in mm), sample_index 0..n-1; fewer for a targeted batch
    that reached its cap. Raises sandgen.runtime.pipeline.Stopped when should_stop says so.
    """
    from sandgen.runtime import pipeline, targeted

    model_dir = settings.resolve_model(params.get("model"))
    sampler = _sampler(str(model_dir), params.get("backend") or settings.sandgen_backend, settings.sandgen_threads,
                       settings.sandgen_model_cache)
    steps, sampler_name = params.get("steps"), params.get("sampler")
    if not params.get("box"):
        grains = pipeline.make_grains(sampler, n, seed, steps=steps, sampler_name=sampler_name, timings=timings,
                                      should_stop=should_stop)
        return BatchSample([jobs.GrainRecord(g.sample_index, g.vertices, g.faces, g.metrics) for g in grains],
                           model_name=model_dir.name)
    result = targeted.make_targeted_grains(sampler, GrainFilter(**params["box"]), n, seed, steps=steps,
                                           sampler_name=sampler_name, timings=timings, should_stop=should_stop)
    records = [jobs.GrainRecord(i, g.vertices, g.faces, g.metrics) for i, g in enumerate(result.grains)]
    return BatchSample(records, result.attempts, result.hits, result.shortfall(n), model_dir.name)


def run_batch(settings: Settings, job_id: str, batch_index: int) -> int | None:
    """Run one batch of a job; idempotent on (job, batch).

    A targeted batch that reaches its attempt cap stores the grains it found and fails for good with
    the yield reached, and its job with it (complete_batch's shortfall): a result, not an error, so
    nothing is raised. A batch whose job ends while it runs (cancelled, or failed) stops at its next
    sampling round and stores nothing (Stopped; complete_batch refuses it all the same).

    Returns
    -------
    Grains inserted, or None when the batch had already finished (a duplicate delivery) or stopped.

    Raises
    ------
    Whatever generation raised; the batch is then left `running` for the caller to fail or retry
    (see record_failure).
    """
    with session_scope(settings) as s:
        batch = jobs.start_batch(s, job_id, batch_index, WORKER_NAME)
        if batch is None:
            return None
        job = s.get(Job, job_id)
        params, n, seed = dict(job.params), batch.n, batch.seed
    from sandgen.runtime.pipeline import Stopped

    timings: dict = {}
    try:
        sample = sample_batch(settings, params, n, seed, timings, job_ended_check(settings, job_id))
    except Stopped as stop:
        with session_scope(settings) as s:
            targeted = bool(params.get("box"))  # `sampled` is a targeted batch's figure
            jobs.stop_running_batch(s, job_id, batch_index, stop.sampled if targeted else None, stop.hits)
        return None
    t0 = time.perf_counter()
    meshes = jobs.encode_meshes(sample.records)
    t1 = time.perf_counter()
    try:
        with session_scope(settings) as s:
            inserted = jobs.complete_batch(s, job_id, batch_index, sample.records, meshes, sampled=sample.sampled,
                                           hits=sample.hits, shortfall=sample.shortfall, model_name=sample.model_name)
    except IntegrityError as exc:  # a concurrent run of the same batch committed first
        if jobs.insert_is_duplicate(exc):
            return None
        raise
    if not inserted:
        return None
    timings |= {"encode": t1 - t0, "insert": time.perf_counter() - t1}
    with session_scope(settings) as s:
        jobs.record_timings(s, job_id, batch_index, timings)
    return len(sample.records)


def record_failure(settings: Settings, job_id: str, batch_index: int, error: BaseException, final: bool) -> None:
    """Write a batch error to the catalog; final = no retry left (the batch and so the job fail)."""
    with session_scope(settings) as s:
        jobs.fail_batch(s, job_id, batch_index, f"{type(error).__name__}: {error}", final)


def job_finished(settings: Settings, job_id: str) -> bool:
    """True when the job is done or failed."""
    with session_scope(settings) as s:
        job = s.get(Job, job_id)
        return job is not None and job.status in FINAL_STATUSES
