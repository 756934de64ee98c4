"""Celery tasks of the generation queue (ids as arguments only; the catalog holds everything else)."""

from __future__ import annotations

from sandgen.config import Settings
from services.worker import dispatch, generation
from services.worker.celery_app import app
from services.worker.retry import RetryPolicy, handle_batch_failure


@app.task(name="sandgen.generate_batch", bind=True, acks_late=True)
def generate_batch(self, job_id: str, batch_index: int) -> int | None:
    """Generate, mesh, measure and insert one batch of a job (idempotent on (job, batch)).

    Failures follow services.worker.retry's policy. When this batch finishes its job (done or
    failed), the assemblies waiting for the job's grains are sent to the deposition queue.
    """
    settings = Settings()
    try:
        inserted = generation.run_batch(settings, job_id, batch_index)
    except LookupError:
        return None  # the job was deleted: nothing to do
    except Exception as exc:
        if handle_batch_failure(settings, job_id, batch_index, exc, self.request.retries):
            raise
        policy = RetryPolicy.from_settings(settings)
        raise self.retry(exc=exc, countdown=policy.delay_s(self.request.retries), max_retries=policy.retries)
    if inserted is not None and generation.job_finished(settings, job_id):
        dispatch.dispatcher_for(settings).release_waiting_assemblies(job_id)
    return inserted
