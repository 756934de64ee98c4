"""The cap on grains queued per key (SQLite and PostgreSQL, concurrent claims on PostgreSQL)."""

from concurrent.futures import ThreadPoolExecutor

import pytest
from sqlalchemy import func, select

from sandgen.catalog.jobs import create_generation_job
from sandgen.catalog.models import JobOwner
from sandgen.catalog.models import Job
from sandgen.security.keystore import create_key
from sandgen.security.quota import QuotaError, claim_job, queued_grains


def _key(session_maker, **limits):
    with session_maker.begin() as s:
        return create_key(s, "q", "generate", **limits)[0]


def _queue(session_maker, key, n, cap=1000):
    """Create a job of n grains and claim it for key in one transaction; False when over the cap."""
    try:
        with session_maker.begin() as s:
            job = create_generation_job(s, n, {"seed": 0}, "m1", 128, list(range(-(-n // 128))))
            claim_job(s, key, job.id, n, default_cap=cap)
            return job.id
    except QuotaError:
        return None


def test_cap_refuses_and_rolls_back(session_maker):
    key = _key(session_maker)
    assert _queue(session_maker, key, 600) and _queue(session_maker, key, 400)
    with session_maker() as s:
        assert queued_grains(s, key.id) == 1000
    with session_maker.begin() as s:
        job = create_generation_job(s, 1, {}, "m1", 128, [0])
        with pytest.raises(QuotaError, match="1000 grains queued; 1 more would exceed its cap of 1000"):
            claim_job(s, key, job.id, 1, default_cap=1000)
        s.rollback()
    with session_maker() as s:
        assert s.execute(select(func.count()).select_from(Job)).scalar_one() == 2  # the refused job is gone


def test_finished_jobs_free_the_cap_and_progress_counts(session_maker):
    key = _key(session_maker, max_queued_grains=300)  # the key's own cap beats the default
    first = _queue(session_maker, key, 300)
    assert first and _queue(session_maker, key, 1) is None
    with session_maker.begin() as s:
        s.get(Job, first).n_done = 200  # 100 still to make
    with session_maker() as s:
        assert queued_grains(s, key.id) == 100
    assert _queue(session_maker, key, 200)
    with session_maker.begin() as s:
        for job in s.execute(select(Job)).scalars():
            job.status = "done"
    with session_maker() as s:
        assert queued_grains(s, key.id) == 0


def test_keys_are_capped_separately(session_maker):
    a, b = _key(session_maker), _key(session_maker)
    assert _queue(session_maker, a, 1000, cap=1000) and _queue(session_maker, b, 1000, cap=1000)
    assert _queue(session_maker, a, 1, cap=1000) is None


@pytest.mark.parametrize("catalog_url", ["postgresql"], indirect=True)
def test_concurrent_claims_respect_the_cap(session_maker):
    key = _key(session_maker)
    with ThreadPoolExecutor(max_workers=8) as pool:
        results = list(pool.map(lambda _: _queue(session_maker, key, 300, cap=1000), range(8)))
    assert sum(r is not None for r in results) == 3
    with session_maker() as s:
        assert queued_grains(s, key.id) == 900
        assert s.execute(select(func.count()).select_from(JobOwner)).scalar_one() == 3
        assert s.execute(select(func.count()).select_from(Job)).scalar_one() == 3
