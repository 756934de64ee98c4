"""The one retry policy of a generation batch, used by the Celery task and the embedded worker alike.

A batch that fails is retried `SANDGEN_TASK_RETRIES` times, after SANDGEN_RETRY_BACKOFF_S * 2**k
seconds before retry k + 1; the failure after the last retry fails the batch and so its job, and the
assemblies waiting for that job are released (they fail with its reason).
"""

from __future__ import annotations

from dataclasses import dataclass

from sqlalchemy.exc import OperationalError

from sandgen.config import Settings
from services.worker import dispatch, generation


@dataclass(frozen=True)
class RetryPolicy:
    retries: int
    backoff_s: float

    @classmethod
    def from_settings(cls, settings: Settings) -> RetryPolicy:
        return cls(retries=settings.sandgen_task_retries, backoff_s=settings.sandgen_retry_backoff_s)

    def is_final(self, failures_before: int) -> bool:
        """Is a failure after `failures_before` earlier failed attempts the last one allowed?"""
        return failures_before >= self.retries

    def exhausted(self, attempts: int) -> bool:
        """Have `attempts` started runs used up every try (runs that took their worker down with them)?"""
        return attempts > self.retries

    def delay_s(self, failures_before: int) -> float:
        """Seconds to wait before the next try."""
        return self.backoff_s * 2**failures_before


def handle_batch_failure(settings: Settings, job_id: str, batch_index: int, error: BaseException,
                         failures_before: int) -> bool:
    """Record a failed run of a batch in the catalog; returns True when no retry is left.

    An unreachable catalog is tolerated: the batch stays unfinished there and is retried (or re-sent
    by the reconciler). When the failure is final and ends the job, waiting assemblies are released.
    """
    final = RetryPolicy.from_settings(settings).is_final(failures_before)
    try:
        generation.record_failure(settings, job_id, batch_index, error, final)
    except OperationalError:
        return final
    if final and generation.job_finished(settings, job_id):
        dispatch.dispatcher_for(settings).release_waiting_assemblies(job_id)
    return final
