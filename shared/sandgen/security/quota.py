"""What one API key may make the workers do, counted in work units of what is sampled, not in grains
asked for. One unit is one grain sampled without a box; a grain sampled for a box (a targeted job)
costs TARGETED_COST units (guidance doubles the network's work, and the fine band is decoded and
measured for several directions), and a grain asked for in a box may take up to
sandgen.runtime.targeted.ATTEMPTS_PER_GRAIN of them, its attempt cap. So a batch reserves its worst
case (`work_units`) when it is queued, and a finished one counts what it really sampled.

- Queued work: the reserves of the key's pending and running batches, whatever their job's status:
  a batch still running after its job was cancelled counts until its worker has stopped it. At most
  the key's `max_queued_grains` (`SANDGEN_MAX_QUEUED_GRAINS`).
- Hourly work: over the key's jobs made in the last hour, the units its batches sampled (their
  reserve while unfinished, nothing for one cancelled before it ran). At most
  `SANDGEN_MAX_SAMPLED_PER_HOUR`.

In any hour a key thus makes the workers sample at most its hourly budget plus its queued cap, in
units: `sandgen bench cost` measures the worker CPU that is, with no box and with the narrowest box.

A request over either is refused (429) with the figures, before anything is queued.
"""

from __future__ import annotations

from datetime import timedelta

from sqlalchemy import select
from sqlalchemy.orm import Session

from sandgen.catalog.models import ApiKey, Job, JobBatch, JobOwner, utcnow

UNFINISHED = ("pending", "running")
#: Work units of one grain sampled for a box: `sandgen bench cost` measures a targeted grain sampled
#: at 2.1 to 2.7 times the worker CPU of one sampled without a box (README, "Cost of a request").
TARGETED_COST = 3
HOUR = timedelta(hours=1)


class QuotaError(Exception):
    """A request that would put a key over its queued-work cap or its hourly budget (the message gives
    the figures)."""


def attempts_per_grain(targeted: bool) -> int:
    """Grains sampled, at worst, per grain asked for: the attempt cap of a targeted job, else 1
    (a failed meshing's redraw is not counted)."""
    if not targeted:
        return 1
    from sandgen.runtime.targeted import ATTEMPTS_PER_GRAIN

    return ATTEMPTS_PER_GRAIN


def unit_cost(targeted: bool) -> int:
    """Work units of one grain sampled."""
    return TARGETED_COST if targeted else 1


def work_units(n: int, targeted: bool) -> int:
    """The worst-case work units of n grains asked for (a job's or a batch's reserve)."""
    return n * attempts_per_grain(targeted) * unit_cost(targeted)


def _batch_rows(session: Session, key_id: str, *where):
    """(targeted, status, n, sampled, started) of the key's batches matching `where`."""
    rows = session.execute(
        select(Job.id, Job.params, JobBatch.status, JobBatch.n, JobBatch.sampled, JobBatch.started_at)
        .join(JobOwner, JobOwner.job_id == Job.id).join(JobBatch, JobBatch.job_id == Job.id)
        .where(JobOwner.api_key_id == key_id, *where)).all()
    return [(bool((params or {}).get("box")), status, n, sampled, started)
            for _, params, status, n, sampled, started in rows]


def queued_work(session: Session, key_id: str) -> int:
    """Work units the key's pending and running batches may still cost (their reserves)."""
    return sum(work_units(n, targeted) for targeted, _, n, _, _ in
               _batch_rows(session, key_id, JobBatch.status.in_(UNFINISHED)))


def spent(targeted: bool, status: str, n: int, sampled: int | None, started) -> int:
    """Work units one batch costs: its reserve while unfinished, what it sampled once finished (n
    grains for an untargeted one), nothing when it never ran."""
    if status in UNFINISHED:
        return work_units(n, targeted)
    if sampled is not None:
        return int(sampled) * unit_cost(targeted)
    return 0 if started is None else n * unit_cost(targeted)


def hourly_work(session: Session, key_id: str) -> int:
    """Work units sampled (or reserved) by the batches of the key's jobs made in the last hour."""
    return sum(spent(*row) for row in _batch_rows(session, key_id, Job.created_at >= utcnow() - HOUR))


def _lock(session: Session, key: ApiKey) -> None:
    """Lock the key's row (PostgreSQL), so that concurrent requests of one key are counted one after the other."""
    session.execute(select(ApiKey.id).where(ApiKey.id == key.id).with_for_update()).scalar_one()


def room_left(session: Session, key: ApiKey, default_cap: int, lock: bool = False) -> tuple[int, int]:
    """(work units the key's queued work may cost now, its cap); `lock` locks the key's row first."""
    if lock:
        _lock(session, key)
    return queued_work(session, key.id), key.max_queued_grains or default_cap


def check_room(session: Session, key: ApiKey, units: int, default_cap: int, per_hour: int | None = None,
               lock: bool = True, what: str | None = None) -> int:
    """Raise QuotaError when `units` more work units (work_units) would put the key over its queued
    cap or, given `per_hour`, over its hourly budget; returns the queued work now.

    `what` says in the message what reserves the units (default: "this request").
    """
    queued, cap = room_left(session, key, default_cap, lock)
    what = what or f"this request reserves up to {units} work units"
    if queued + units > cap:
        raise QuotaError(f"{what}; this API key's queued work may cost {queued} units, and {units} more "
                         f"would exceed its cap of {cap}: wait for its jobs to finish or ask for fewer")
    if per_hour is not None:
        used = hourly_work(session, key.id)
        if used + units > per_hour:
            raise QuotaError(f"{what}; this API key's jobs of the last hour have sampled or reserved {used} "
                             f"units, and {units} more would exceed its budget of {per_hour} an hour: "
                             "wait, or ask for fewer")
    return queued


def describe(n: int, targeted: bool) -> str:
    """What a request of n grains reserves, in words (the start of a QuotaError message)."""
    units = work_units(n, targeted)
    if not targeted:
        return f"this request reserves up to {units} work units ({n} grains, one unit each)"
    return (f"this request reserves up to {units} work units ({n} grains inside a box, at up to "
            f"{attempts_per_grain(True)} attempts of {unit_cost(True)} units each)")


def claim_job(session: Session, key: ApiKey, job_id: str, n: int, default_cap: int, targeted: bool = False,
              per_hour: int | None = None) -> int:
    """Record that `key` queued job `job_id` of `n` grains, within its cap and budget (caller's transaction).

    The key's row is locked first (PostgreSQL), so concurrent requests of one key are counted one
    after the other. Call it in the transaction that creates the job: when it raises, roll back.

    Parameters
    ----------
    key : the authenticated key; n : grains of the new job; default_cap : the queued-work cap when the
    key has none; targeted : the job has a box (it reserves its attempt cap); per_hour : the hourly
    budget (None: none).

    Returns
    -------
    Work units the key's queued work may now cost, this job included.

    Raises
    ------
    QuotaError when the key's queued work plus this job's reserve would exceed its cap or its budget.
    """
    units = work_units(n, targeted)
    queued = check_room(session, key, units, default_cap, per_hour, what=describe(n, targeted))
    session.add(JobOwner(job_id=job_id, api_key_id=key.id))
    session.flush()
    return queued + units
