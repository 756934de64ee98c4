"""A job that has ended (cancelled, or failed at a batch's attempt cap) stores nothing more and starts
no further batch, on SQLite and PostgreSQL (the write side, sandgen.catalog.jobs)."""

from sqlalchemy import func, select

from sandgen.catalog import jobs
from sandgen.catalog.models import Grain, Job, JobBatch
from sandgen.testing.catalog import ellipsoid_grains


def _job(session_maker, n=4, batch_size=2) -> str:
    with session_maker.begin() as s:
        return jobs.create_generation_job(s, n, {"box": {"c_min": 0.5}}, "m1", batch_size, [1, 2]).id


def _grains(session_maker, job_id) -> int:
    with session_maker() as s:
        return s.execute(select(func.count()).select_from(Grain).where(Grain.job_id == job_id)).scalar_one()


def test_a_batch_finishing_after_the_cancel_stores_nothing(session_maker):
    job_id = _job(session_maker)
    with session_maker.begin() as s:
        assert jobs.start_batch(s, job_id, 0, "w1") is not None
    with session_maker.begin() as s:
        jobs.cancel_job(s, job_id, "cancelled on request")
    with session_maker.begin() as s:
        stored = jobs.complete_batch(s, job_id, 0, ellipsoid_grains(2), sampled=30, hits=2)
    assert stored is False and _grains(session_maker, job_id) == 0
    with session_maker() as s:
        job, batch = s.get(Job, job_id), s.get(JobBatch, (job_id, 0))
        assert (job.status, job.n_done, batch.status, batch.sampled) == ("cancelled", 0, "cancelled", 30)
        assert jobs.targeted_counts(s, job_id) == (0, 0)  # the job's figures froze at the cancel


def test_a_batch_at_its_attempt_cap_fails_the_job_and_cancels_the_rest(session_maker):
    job_id = _job(session_maker)
    with session_maker.begin() as s:
        jobs.start_batch(s, job_id, 0, "w1")
    with session_maker.begin() as s:
        assert jobs.complete_batch(s, job_id, 0, ellipsoid_grains(1), sampled=40, hits=1,
                                   shortfall="attempt cap reached: 1 of 2 grains inside the box after 40 attempts")
    with session_maker.begin() as s:
        assert jobs.start_batch(s, job_id, 1, "w2") is None  # the next batch never starts
    with session_maker() as s:
        job = s.get(Job, job_id)
        assert (job.status, job.n_done, job.batches_failed) == ("failed", 1, 1)
        assert job.finished_at is not None and "attempt cap reached" in job.error
        assert [(b.status, b.attempts) for b in jobs.job_batches(s, job_id)] == [("failed", 1), ("cancelled", 0)]
