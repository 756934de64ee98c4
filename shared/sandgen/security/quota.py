"""The cap on grains queued per API key: grains asked for by its unfinished jobs and not yet made."""

from __future__ import annotations

from sqlalchemy import func, select
from sqlalchemy.orm import Session

from sandgen.catalog.models import ApiKey, JobOwner
from sandgen.catalog.models import Job

UNFINISHED = ("queued", "running")


class QuotaError(Exception):
    """A request that would put a key over its queued-grain cap (the message gives the figures)."""


def queued_grains(session: Session, key_id: str) -> int:
    """Grains requested and not yet made by the key's queued or running jobs."""
    total = session.execute(
        select(func.coalesce(func.sum(Job.n_requested - Job.n_done), 0))
        .join(JobOwner, JobOwner.job_id == Job.id)
        .where(JobOwner.api_key_id == key_id, Job.status.in_(UNFINISHED))
    ).scalar_one()
    return int(total)


def room_left(session: Session, key: ApiKey, default_cap: int, lock: bool = False) -> tuple[int, int]:
    """(grains queued by the key now, its cap); `lock` locks the key's row first (PostgreSQL)."""
    if lock:
        session.execute(select(ApiKey.id).where(ApiKey.id == key.id).with_for_update()).scalar_one()
    return queued_grains(session, key.id), key.max_queued_grains or default_cap


def check_room(session: Session, key: ApiKey, n: int, default_cap: int, lock: bool = True) -> int:
    """Raise QuotaError when n more grains would put the key over its cap; returns grains queued now."""
    queued, cap = room_left(session, key, default_cap, lock)
    if queued + n > cap:
        raise QuotaError(
            f"this API key has {queued} grains queued; {n} more would exceed its cap of {cap} "
            f"queued grains: wait for its jobs to finish or ask for fewer")
    return queued


def claim_job(session: Session, key: ApiKey, job_id: str, n: int, default_cap: int) -> int:
    """Record that `key` queued job `job_id` of `n` grains, within its cap (caller's transaction).

    The key's row is locked first (PostgreSQL), so concurrent requests of one key are counted one
    after the other. Call it in the transaction that creates the job: when it raises, roll back.

    Parameters
    ----------
    key : the authenticated key; n : grains of the new job; default_cap : the cap when the key has none.

    Returns
    -------
    Grains now queued by the key, this job included.

    Raises
    ------
    QuotaError when the key's queued grains plus n would exceed its cap.
    """
    queued = check_room(session, key, n, default_cap)
    session.add(JobOwner(job_id=job_id, api_key_id=key.id))
    session.flush()
    return queued + n
