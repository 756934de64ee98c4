"""The one retry policy of generation batches (the Celery task and the embedded worker use it alike)."""

from sandgen.catalog import jobs
from sandgen.catalog.db import session_scope
from sandgen.catalog.models import Job, JobBatch
from services.worker.retry import RetryPolicy, handle_batch_failure


def test_policy_counts_tries_and_doubles_the_delay():
    policy = RetryPolicy(retries=2, backoff_s=1.5)
    assert [policy.is_final(k) for k in range(4)] == [False, False, True, True]
    assert [policy.delay_s(k) for k in range(3)] == [1.5, 3.0, 6.0]
    assert not policy.exhausted(2) and policy.exhausted(3)  # 3 started runs use up 1 try + 2 retries


def test_the_failure_after_the_last_retry_fails_the_batch_and_the_job(worker_settings):
    with session_scope(worker_settings) as s:
        job_id = jobs.create_generation_job(s, 4, {"n": 4}, "tiny", 8, [1]).id
    error = RuntimeError("decoder exploded")
    assert handle_batch_failure(worker_settings, job_id, 0, error, failures_before=0) is False  # retries = 1
    with session_scope(worker_settings) as s:
        assert (s.get(JobBatch, (job_id, 0)).status, s.get(Job, job_id).status) != ("failed", "failed")
    assert handle_batch_failure(worker_settings, job_id, 0, error, failures_before=1) is True
    with session_scope(worker_settings) as s:
        batch, job = s.get(JobBatch, (job_id, 0)), s.get(Job, job_id)
        assert batch.status == "failed" and "decoder exploded" in batch.error
        assert job.status == "failed"
