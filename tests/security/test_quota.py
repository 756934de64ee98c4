"""What a key may make the workers do, in work units: the queued-work cap and the hourly budget
(SQLite and PostgreSQL, concurrent claims on PostgreSQL). A targeted job reserves its attempt cap."""

from concurrent.futures import ThreadPoolExecutor
from datetime import timedelta

import pytest
from sqlalchemy import func, select, update

from sandgen.catalog.jobs import cancel_job, create_generation_job
from sandgen.catalog.models import Job, JobBatch, JobOwner, utcnow
from sandgen.runtime.targeted import ATTEMPTS_PER_GRAIN
from sandgen.security.keystore import create_key
from sandgen.security.quota import TARGETED_COST, QuotaError, claim_job, hourly_work, queued_work, work_units

BOX = {"c_min": 0.5, "c_max": 0.5}


def _key(session_maker, **limits):
    with session_maker.begin() as s:
        return create_key(s, "q", "generate", **limits)[0]


def _queue(session_maker, key, n, cap=1000, box=None, per_hour=None):
    """Create a job of n grains and claim it for key in one transaction; None when over the cap."""
    params = {"seed": 0} | ({"box": box} if box else {})
    try:
        with session_maker.begin() as s:
            job = create_generation_job(s, n, params, "m1", 128, list(range(-(-n // 128))))
            claim_job(s, key, job.id, n, default_cap=cap, targeted=box is not None, per_hour=per_hour)
            return job.id
    except QuotaError:
        return None


def _set_batches(session_maker, job_id, **values):
    with session_maker.begin() as s:
        s.execute(update(JobBatch).where(JobBatch.job_id == job_id).values(**values))


def test_cap_refuses_and_rolls_back(session_maker):
    key = _key(session_maker)
    assert _queue(session_maker, key, 600) and _queue(session_maker, key, 400)
    with session_maker() as s:
        assert queued_work(s, key.id) == 1000
    with session_maker.begin() as s:
        job = create_generation_job(s, 1, {}, "m1", 128, [0])
        with pytest.raises(QuotaError, match="may cost 1000 units, and 1 more would exceed its cap of 1000"):
            claim_job(s, key, job.id, 1, default_cap=1000)
        s.rollback()
    with session_maker() as s:
        assert s.execute(select(func.count()).select_from(Job)).scalar_one() == 2  # the refused job is gone


def test_finished_batches_free_the_cap(session_maker):
    key = _key(session_maker, max_queued_grains=300)  # the key's own cap beats the default
    first = _queue(session_maker, key, 300)  # batches of 128, 128, 44
    assert first and _queue(session_maker, key, 1) is None
    with session_maker.begin() as s:
        s.execute(update(JobBatch).where(JobBatch.job_id == first, JobBatch.batch_index < 2).values(status="done"))
    with session_maker() as s:
        assert queued_work(s, key.id) == 44
    assert _queue(session_maker, key, 200)
    _set_batches(session_maker, first, status="done")
    with session_maker() as s:
        assert queued_work(s, key.id) == 200


def test_keys_are_capped_separately(session_maker):
    a, b = _key(session_maker), _key(session_maker)
    assert _queue(session_maker, a, 1000, cap=1000) and _queue(session_maker, b, 1000, cap=1000)
    assert _queue(session_maker, a, 1, cap=1000) is None


def test_a_targeted_job_reserves_its_attempt_cap_up_front(session_maker):
    """A box costs up to ATTEMPTS_PER_GRAIN grains sampled per grain asked for, TARGETED_COST units each:
    it is counted so when queued, refused with that figure when it does not fit, and freed to what it
    sampled once finished."""
    key = _key(session_maker)
    cap = work_units(50, True)
    assert cap == 50 * ATTEMPTS_PER_GRAIN * TARGETED_COST
    with session_maker.begin() as s:
        job = create_generation_job(s, 51, {"box": BOX}, "m1", 128, [0])
        with pytest.raises(QuotaError, match=f"reserves up to {work_units(51, True)} work units "
                                             f"\\(51 grains inside a box, at up to {ATTEMPTS_PER_GRAIN} attempts"):
            claim_job(s, key, job.id, 51, default_cap=cap, targeted=True)
        s.rollback()
    targeted = _queue(session_maker, key, 50, cap=cap, box=BOX)
    assert targeted and _queue(session_maker, key, 1, cap=cap) is None  # the reserve fills the cap
    with session_maker() as s:
        assert queued_work(s, key.id) == cap
    _set_batches(session_maker, targeted, status="done", sampled=120, hits=50, started_at=utcnow())
    with session_maker() as s:
        assert queued_work(s, key.id) == 0 and hourly_work(s, key.id) == 120 * TARGETED_COST  # what it sampled


def test_the_hourly_budget_counts_what_the_last_hours_jobs_sampled(session_maker):
    key = _key(session_maker)
    per_hour = work_units(100, True) + 1000
    first = _queue(session_maker, key, 100, box=BOX, cap=100_000, per_hour=per_hour)
    assert first and _queue(session_maker, key, 100, box=BOX, cap=100_000, per_hour=per_hour) is None
    _set_batches(session_maker, first, status="failed", sampled=2000, hits=3, started_at=utcnow())
    with session_maker() as s:  # finished, still spent: what it sampled
        assert queued_work(s, key.id) == 0 and hourly_work(s, key.id) == 2000 * TARGETED_COST
    room = per_hour - 2000 * TARGETED_COST
    assert _queue(session_maker, key, room, cap=100_000, per_hour=per_hour)  # fits exactly
    assert _queue(session_maker, key, 1, cap=100_000, per_hour=per_hour) is None
    with session_maker.begin() as s:  # an hour later those jobs are forgotten
        s.execute(update(Job).values(created_at=utcnow() - timedelta(hours=1, seconds=1)))
    with session_maker.begin() as s:
        s.execute(update(JobBatch).values(status="done"))
    assert _queue(session_maker, key, 100, box=BOX, cap=100_000, per_hour=per_hour)


def test_a_cancelled_job_counts_until_its_running_batch_stops(session_maker):
    key = _key(session_maker)
    job_id = _queue(session_maker, key, 200, box=BOX, cap=100_000)  # batches of 128 and 72
    with session_maker.begin() as s:
        s.execute(update(JobBatch).where(JobBatch.job_id == job_id, JobBatch.batch_index == 0)
                  .values(status="running", started_at=utcnow()))
        cancel_job(s, job_id, "cancelled by its owner")
    with session_maker() as s:  # the pending batch is dropped; the running one may still sample
        assert queued_work(s, key.id) == work_units(128, True)
    with session_maker.begin() as s:
        s.execute(update(JobBatch).where(JobBatch.job_id == job_id, JobBatch.batch_index == 0)
                  .values(status="cancelled", sampled=40))
    with session_maker() as s:
        assert queued_work(s, key.id) == 0 and hourly_work(s, key.id) == 40 * TARGETED_COST


@pytest.mark.parametrize("catalog_url", ["postgresql"], indirect=True)
def test_concurrent_claims_respect_the_cap(session_maker):
    key = _key(session_maker)
    with ThreadPoolExecutor(max_workers=8) as pool:
        results = list(pool.map(lambda _: _queue(session_maker, key, 300, cap=1000), range(8)))
    assert sum(r is not None for r in results) == 3
    with session_maker() as s:
        assert queued_work(s, key.id) == 900
        assert s.execute(select(func.count()).select_from(JobOwner)).scalar_one() == 3
        assert s.execute(select(func.count()).select_from(Job)).scalar_one() == 3
