"""Generation batches with the tiny model: stored once, measured right; the embedded worker process."""

import os
import signal
import time

import numpy as np
import pytest
from sqlalchemy import func, select
from sqlalchemy.orm import undefer

from sandgen.catalog import jobs
from sandgen.catalog.db import session_scope
from sandgen.catalog.models import Grain, Job
from sandgen.catalog.storage import decode_mesh
from sandgen.geometry.metrics import grain_metrics
from sandgen.runtime.seeding import batch_seed
from services.worker import generation
from services.worker.embedded import EmbeddedWorker


def _job(settings, n, model=None, seed=5) -> str:
    sizes = jobs.batch_sizes(n, settings.sandgen_batch_size)
    with session_scope(settings) as s:
        return jobs.create_generation_job(s, n, {"n": n, "seed": seed, "model": model}, "tiny",
                                          settings.sandgen_batch_size,
                                          [batch_seed(seed, i) for i in range(len(sizes))]).id


def _wait(settings, job_id, timeout=240.0) -> Job:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        with session_scope(settings) as s:
            job = s.get(Job, job_id)
            if job.status in ("done", "failed"):
                return job
        time.sleep(0.2)
    raise AssertionError(f"job {job_id} not finished after {timeout} s")


def _grains(settings, job_id) -> list[Grain]:
    with session_scope(settings) as s:
        return list(s.execute(select(Grain).where(Grain.job_id == job_id).options(undefer(Grain.mesh))).scalars())


def test_batches_store_measured_grains_once(worker_settings):
    job_id = _job(worker_settings, 12)  # batches of 8 and 4
    assert generation.run_batch(worker_settings, job_id, 1) == 4
    assert generation.run_batch(worker_settings, job_id, 1) is None  # delivered twice: stored once
    assert generation.run_batch(worker_settings, job_id, 0) == 8
    grains = _grains(worker_settings, job_id)
    assert len(grains) == 12
    assert sorted((g.batch_index, g.sample_index) for g in grains) == [(0, i) for i in range(8)] + [(1, i) for i in range(4)]
    for g in grains[:4]:
        m = grain_metrics(*decode_mesh(g.mesh))
        np.testing.assert_allclose([m["D"], m["C"], m["F"], m["E"]], [g.d, g.c, g.f, g.e], atol=1e-5)
        np.testing.assert_allclose([m[k] for k in ("flatness", "elongation", "sphericity", "convexity")],
                                   [g.flatness, g.elongation, g.sphericity, g.convexity], atol=1e-5)
        assert g.model_version == "tiny" and g.n_vertices == m["n_vertices"]
        assert g.model_name == worker_settings.sandgen_model_dir.name  # the default model's directory
    with session_scope(worker_settings) as s:
        job = s.get(Job, job_id)
        assert (job.status, job.n_done, job.progress) == ("done", 12, 1.0)


def test_same_seed_same_grains(worker_settings):
    a, b = _job(worker_settings, 4, seed=11), _job(worker_settings, 4, seed=11)
    for job_id in (a, b):
        generation.run_batch(worker_settings, job_id, 0)
    da = sorted(g.d for g in _grains(worker_settings, a))
    db = sorted(g.d for g in _grains(worker_settings, b))
    np.testing.assert_allclose(da, db, rtol=1e-6)


def test_embedded_worker_runs_jobs_and_survives_being_killed(worker_settings):
    """A real child process: runs a job; killed mid-job, it is restarted and the job ends with exactly N."""
    bad = _job(worker_settings, 3, model="no-such-model")
    good = _job(worker_settings, 40)
    worker = EmbeddedWorker(worker_settings).start()
    try:
        failed = _wait(worker_settings, bad, 60)
        assert failed.status == "failed" and "unknown model" in failed.error
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline:
            with session_scope(worker_settings) as s:
                if s.get(Job, good).batches_done >= 1:
                    break
            time.sleep(0.05)
        first_pid = worker.pid
        os.kill(first_pid, signal.SIGKILL)
        job = _wait(worker_settings, good)
        assert worker.restarts >= 1 and worker.pid != first_pid
    finally:
        worker.stop()
    assert not worker.alive()
    assert (job.status, job.n_done) == ("done", 40)
    with session_scope(worker_settings) as s:
        n = s.execute(select(func.count()).select_from(Grain).where(Grain.job_id == good)).scalar_one()
    assert n == 40


@pytest.mark.parametrize("backend", ["torch"])
def test_torch_backend_on_request(worker_settings, backend):
    with session_scope(worker_settings) as s:
        job_id = jobs.create_generation_job(s, 3, {"n": 3, "seed": 2, "backend": backend}, "tiny", 8,
                                            [batch_seed(2, 0)]).id
    assert generation.run_batch(worker_settings, job_id, 0) == 3
