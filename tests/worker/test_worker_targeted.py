"""Targeted batches (a box) with the tiny conditional model: only grains inside the box are stored,
once; a batch at its attempt cap fails for good with its yield, the same in both workers."""

import re

import numpy as np
from sqlalchemy import select

from sandgen.catalog import jobs
from sandgen.catalog.db import session_scope
from sandgen.catalog.models import Grain, Job, JobBatch
from sandgen.model.condition import inside
from sandgen.runtime.seeding import batch_seed
from services.worker import generation
from services.worker.embedded import _run_next_batch

CAP_ERROR = re.compile(r"attempt cap reached: 0 of 2 grains inside the box after 40 attempts \(yield 0\.0 %\)")


def _targeted_job(settings, n, box, seed=5) -> str:
    sizes = jobs.batch_sizes(n, settings.sandgen_batch_size)
    with session_scope(settings) as s:
        return jobs.create_generation_job(s, n, {"n": n, "seed": seed, "box": box.as_params()}, "tiny",
                                          settings.sandgen_batch_size,
                                          [batch_seed(seed, i) for i in range(len(sizes))]).id


def _stored(settings, job_id) -> list[Grain]:
    with session_scope(settings) as s:
        return list(s.execute(select(Grain).where(Grain.job_id == job_id)).scalars())


def test_targeted_batches_store_only_grains_inside_the_box_once(worker_settings, tiny_boxes):
    box = tiny_boxes["wide"]
    job_id = _targeted_job(worker_settings, 10, box)  # batches of 8 and 2
    assert generation.run_batch(worker_settings, job_id, 1) == 2
    assert generation.run_batch(worker_settings, job_id, 1) is None  # delivered twice: stored once
    assert generation.run_batch(worker_settings, job_id, 0) == 8
    grains = _stored(worker_settings, job_id)
    assert sorted((g.batch_index, g.sample_index) for g in grains) == [(0, i) for i in range(8)] + [(1, 0), (1, 1)]
    assert inside(np.array([[g.d, g.c, g.f, g.e, g.convexity] for g in grains]), box).all()
    with session_scope(worker_settings) as s:
        assert (s.get(Job, job_id).status, s.get(Job, job_id).n_done) == ("done", 10)
        batches = jobs.job_batches(s, job_id)
        assert all(b.sampled >= b.n and b.n <= b.hits <= b.sampled for b in batches)


def test_a_batch_at_its_attempt_cap_fails_without_retry_in_both_workers(worker_settings, tiny_boxes, monkeypatch):
    """The embedded worker and the Celery task alike: one run, the batch and the job failed with the
    yield reached, nothing retried (the settings allow one retry)."""
    from services.worker.tasks import generate_batch

    monkeypatch.setenv("SANDGEN_DATA_DIR", str(worker_settings.sandgen_data_dir))
    monkeypatch.setenv("SANDGEN_MODEL_DIR", str(worker_settings.sandgen_model_dir))
    monkeypatch.setenv("SANDGEN_BATCH_SIZE", str(worker_settings.sandgen_batch_size))
    for name in ("DATABASE_URL", "CELERY_BROKER_URL"):
        monkeypatch.delenv(name, raising=False)
    embedded = _targeted_job(worker_settings, 2, tiny_boxes["narrow"])
    assert _run_next_batch(worker_settings) is True
    assert _run_next_batch(worker_settings) is False  # nothing left pending: no retry
    celery = _targeted_job(worker_settings, 2, tiny_boxes["narrow"])
    assert generate_batch.run(celery, 0) == 0
    assert generate_batch.run(celery, 0) is None  # a redelivered task: nothing runs again
    for job_id in (embedded, celery):
        with session_scope(worker_settings) as s:
            job, batch = s.get(Job, job_id), s.get(JobBatch, (job_id, 0))
            assert (job.status, job.n_done, batch.status, batch.attempts) == ("failed", 0, "failed", 1)
            assert (batch.sampled, batch.hits) == (40, 0)
            assert CAP_ERROR.fullmatch(batch.error) and job.error == f"batch 0: {batch.error}"
