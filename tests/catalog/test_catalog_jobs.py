"""Jobs and batches: splitting, idempotent batch inserts, progress, failure, recovery of stale batches."""

import threading

import pytest
from sqlalchemy import func, select
from sqlalchemy.exc import IntegrityError

from sandgen.catalog import jobs
from sandgen.catalog.db import session_scope
from sandgen.catalog.models import Grain, Job, JobBatch


def test_batch_sizes():
    assert jobs.batch_sizes(300, 128) == [128, 128, 44]
    assert jobs.batch_sizes(256, 128) == [128, 128]
    assert jobs.batch_sizes(1, 128) == [1]


def _job(settings, n=10, batch_size=4) -> str:
    with session_scope(settings) as s:
        sizes = jobs.batch_sizes(n, batch_size)
        return jobs.create_generation_job(s, n, {"seed": 1}, "v-test", batch_size, list(range(len(sizes)))).id


def _records(grains, n):
    return [jobs.GrainRecord(i, g.vertices, g.faces, g.metrics) for i, g in enumerate(grains[:n])]


def _grain_count(settings, job_id) -> int:
    with session_scope(settings) as s:
        return s.execute(select(func.count()).select_from(Grain).where(Grain.job_id == job_id)).scalar_one()


def test_batches_are_idempotent_and_progress_follows(catalog_settings, catalog_grains):
    job_id = _job(catalog_settings)  # batches of 4, 4, 2
    with session_scope(catalog_settings) as s:
        assert [b.n for b in jobs.job_batches(s, job_id)] == [4, 4, 2]
        assert jobs.start_batch(s, job_id, 0, "w") is not None
    with session_scope(catalog_settings) as s:
        assert jobs.complete_batch(s, job_id, 0, _records(catalog_grains, 4)) is True
    with session_scope(catalog_settings) as s:  # the same batch delivered again stores nothing
        assert jobs.start_batch(s, job_id, 0, "w") is None
        assert jobs.complete_batch(s, job_id, 0, _records(catalog_grains, 4)) is False
        job = s.get(Job, job_id)
        assert (job.status, job.n_done, job.batches_done, job.progress) == ("running", 4, 1, pytest.approx(0.4))
    assert _grain_count(catalog_settings, job_id) == 4
    for index, n in ((1, 4), (2, 2)):
        with session_scope(catalog_settings) as s:
            jobs.complete_batch(s, job_id, index, _records(catalog_grains, n))
    with session_scope(catalog_settings) as s:
        job = s.get(Job, job_id)
        assert (job.status, job.n_done, job.progress) == ("done", 10, 1.0)
        assert job.finished_at is not None


def test_concurrent_runs_of_one_batch_store_it_once(catalog_settings, catalog_grains):
    job_id = _job(catalog_settings, n=8, batch_size=8)
    results, errors = [], []

    def run():
        try:
            with session_scope(catalog_settings) as s:
                results.append(jobs.complete_batch(s, job_id, 0, _records(catalog_grains, 8)))
        except Exception as exc:  # a duplicate that lost the race at the unique constraint
            errors.append(exc)

    threads = [threading.Thread(target=run) for _ in range(3)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert results.count(True) == 1
    assert all(isinstance(e, IntegrityError) and jobs.insert_is_duplicate(e) for e in errors), errors
    assert _grain_count(catalog_settings, job_id) == 8


def test_final_failure_fails_the_job_with_the_error(catalog_settings, catalog_grains):
    job_id = _job(catalog_settings, n=8, batch_size=4)
    with session_scope(catalog_settings) as s:
        jobs.complete_batch(s, job_id, 0, _records(catalog_grains, 4))
    with session_scope(catalog_settings) as s:
        jobs.fail_batch(s, job_id, 1, "RuntimeError: boom", final=False)
        assert s.get(JobBatch, (job_id, 1)).status == "pending"
        assert s.get(Job, job_id).status == "running"
    with session_scope(catalog_settings) as s:
        jobs.fail_batch(s, job_id, 1, "RuntimeError: boom", final=True)
    with session_scope(catalog_settings) as s:
        job = s.get(Job, job_id)
        assert (job.status, job.n_done, job.batches_failed) == ("failed", 4, 1)
        assert "boom" in job.error


def test_stale_running_batches_are_requeued(catalog_settings):
    job_id = _job(catalog_settings, n=8, batch_size=4)
    with session_scope(catalog_settings) as s:
        jobs.start_batch(s, job_id, 1, "dead-worker")
    with session_scope(catalog_settings) as s:
        assert jobs.requeue_stale(s, older_than_s=3600) == []
        assert jobs.next_pending_batch(s) == (job_id, 0)
        assert jobs.requeue_stale(s) == [(job_id, 1)]
        assert s.get(JobBatch, (job_id, 1)).status == "pending"


def test_assemblies_ready_to_run(catalog_settings):
    from sandgen.catalog.models import Assembly

    done_job, failed_job, running_job = (_job(catalog_settings, n=4, batch_size=4) for _ in range(3))
    with session_scope(catalog_settings) as s:
        s.get(Job, done_job).status = "done"
        s.get(Job, failed_job).status = "failed"
        s.get(Job, running_job).status = "running"
        rows = {
            "queued": Assembly(status="queued", params={}),
            "after_done": Assembly(status="waiting_for_grains", params={}, generation_job_id=done_job),
            "after_failed": Assembly(status="waiting_for_grains", params={}, generation_job_id=failed_job),
            "still_waiting": Assembly(status="waiting_for_grains", params={}, generation_job_id=running_job),
            "running": Assembly(status="running", params={}),
            "finished": Assembly(status="done", params={}),
        }
        s.add_all(rows.values())
        s.flush()
        ids = {name: a.id for name, a in rows.items()}
    with session_scope(catalog_settings) as s:
        assert set(jobs.assemblies_ready(s)) == {ids["queued"], ids["after_done"], ids["after_failed"]}
        assert jobs.assemblies_waiting_for(s, running_job) == [ids["still_waiting"]]
        assert jobs.assemblies_waiting_for(s, done_job) == [ids["after_done"]]


def test_batch_rows_go_in_at_once_and_a_second_copy_is_refused(catalog_settings, catalog_grains):
    """complete_batch writes the batch with one COPY (PostgreSQL) or multi-row INSERT (SQLite); the
    (job, batch, sample) key turns a second write of the same grains into IntegrityError."""
    from sandgen.catalog.models import sample_bucket, utcnow

    job_id = _job(catalog_settings, n=4)
    records = _records(catalog_grains, 4)
    with session_scope(catalog_settings) as s:
        assert jobs.complete_batch(s, job_id, 0, records, jobs.encode_meshes(records))
    with session_scope(catalog_settings) as s:
        rows = s.execute(select(Grain.id, Grain.sample_bucket, Grain.d).where(Grain.job_id == job_id)
                         .order_by(Grain.sample_index)).all()
    assert [r.sample_bucket for r in rows] == [sample_bucket(r.id) for r in rows]
    assert [r.d for r in rows] == [float(g.metrics["D"]) for g in records]
    again = [jobs.grain_row(jobs.new_id(), "v-test", job_id, 0, g.sample_index, 0, jobs.metric_values(g.metrics),
                            b"mesh", utcnow()) for g in records]
    with pytest.raises(IntegrityError) as err:
        with session_scope(catalog_settings) as s:
            jobs.insert_rows(s, again)
    assert jobs.insert_is_duplicate(err.value)
    assert _grain_count(catalog_settings, job_id) == 4


def test_a_short_targeted_batch_stores_its_grains_and_fails_for_good(catalog_settings, catalog_grains):
    """A targeted batch that reached its attempt cap: its grains stay, it and its job fail with the
    shortfall, and it never runs or stores again; no other batch of the job runs or stores after it."""
    job_id = _job(catalog_settings, n=8, batch_size=4)
    with session_scope(catalog_settings) as s:
        jobs.start_batch(s, job_id, 0, "w")
        assert jobs.complete_batch(s, job_id, 0, _records(catalog_grains, 3), sampled=80, hits=3,
                                   shortfall="attempt cap reached: 3 of 4") is True
    with session_scope(catalog_settings) as s:
        batch = s.get(JobBatch, (job_id, 0))
        assert (batch.status, batch.sampled, batch.hits, batch.error) == ("failed", 80, 3, "attempt cap reached: 3 of 4")
        assert jobs.start_batch(s, job_id, 0, "w") is None  # a duplicate delivery: nothing runs
        assert jobs.complete_batch(s, job_id, 0, _records(catalog_grains, 3)) is False
        jobs.fail_batch(s, job_id, 0, "late crash", final=False)  # a concurrent run that crashed: no retry
    with session_scope(catalog_settings) as s:
        assert s.get(JobBatch, (job_id, 0)).status == "failed"
        assert s.get(JobBatch, (job_id, 1)).status == "cancelled"  # dropped when the job failed
        assert jobs.start_batch(s, job_id, 1, "w") is None
        assert jobs.complete_batch(s, job_id, 1, _records(catalog_grains, 4), sampled=4, hits=4) is False
        job = s.get(Job, job_id)
        assert (job.status, job.n_done, job.batches_done, job.batches_failed) == ("failed", 3, 0, 1)
        assert job.error == "batch 0: attempt cap reached: 3 of 4"
        assert jobs.targeted_counts(s, job_id) == (80, 3)
    assert _grain_count(catalog_settings, job_id) == 3


def test_a_targeted_batch_that_found_nothing_inserts_nothing(catalog_settings):
    job_id = _job(catalog_settings, n=2, batch_size=2)
    with session_scope(catalog_settings) as s:
        assert jobs.complete_batch(s, job_id, 0, [], sampled=40, hits=0, shortfall="attempt cap reached: 0 of 2")
    assert _grain_count(catalog_settings, job_id) == 0
    with session_scope(catalog_settings) as s:
        assert (s.get(Job, job_id).status, s.get(Job, job_id).n_done) == ("failed", 0)
