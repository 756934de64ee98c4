"""Celery tasks of the generation queue (ids as arguments only; the catalog holds everything else)."""

from __future__ import annotations

from sqlalchemy.exc import OperationalError

from sandgen.config import Settings
from services.worker import dispatch, generation
from services.worker.celery_app import app


@app.task(name="sandgen.generate_batch", bind=True, acks_late=True)
def generate_batch(self, job_id: str, batch_index: int) -> int | None:
    """Generate, mesh, measure and insert one batch of a job (idempotent on (job, batch)).

    Retries with exponential backoff (SANDGEN_RETRY_BACKOFF_S * 2**retry, SANDGEN_TASK_RETRIES times);
    the last failure fails the batch and the job. When this batch finishes its job (done or failed),
    the assemblies waiting for the job's grains are sent to the deposition queue.
    """
    settings = Settings()
    try:
        inserted = generation.run_batch(settings, job_id, batch_index)
    except LookupError:
        return None  # the job was deleted: nothing to do
    except Exception as exc:
        final = self.request.retries >= settings.sandgen_task_retries
        try:
            generation.record_failure(settings, job_id, batch_index, exc, final)
        except OperationalError:  # the catalog is unreachable too: retried below, else re-sent by the reconciler
            pass
        if final:
            if generation.job_finished(settings, job_id):  # waiting assemblies fail with the reason
                dispatch.dispatcher_for(settings).release_waiting_assemblies(job_id)
            raise
        raise self.retry(exc=exc, countdown=settings.sandgen_retry_backoff_s * 2**self.request.retries,
                         max_retries=settings.sandgen_task_retries)
    if inserted is not None and generation.job_finished(settings, job_id):
        dispatch.dispatcher_for(settings).release_waiting_assemblies(job_id)
    return inserted
