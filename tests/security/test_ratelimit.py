"""The Redis sliding-window rate limiter, on the real local Redis (database 13)."""

import time
import uuid
from concurrent.futures import ThreadPoolExecutor

import pytest

from sandgen.security.ratelimit import check_rate, reset_rate


def test_limit_refuses_over_the_window_with_retry_after(redis_url):
    key = uuid.uuid4().hex
    decisions = [check_rate(redis_url, key, limit=3) for _ in range(5)]
    assert [d.allowed for d in decisions] == [True, True, True, False, False]
    assert [d.remaining for d in decisions[:3]] == [2, 1, 0]
    assert all(1 <= d.retry_after_s <= 60 for d in decisions[3:])
    assert not any(d.degraded for d in decisions)
    assert check_rate(redis_url, uuid.uuid4().hex, limit=3).allowed  # other keys are independent


def test_window_slides(redis_url):
    key = uuid.uuid4().hex
    assert check_rate(redis_url, key, limit=2, window_s=1.0).allowed
    assert check_rate(redis_url, key, limit=2, window_s=1.0).allowed
    refused = check_rate(redis_url, key, limit=2, window_s=1.0)
    assert not refused.allowed and refused.retry_after_s == 1
    time.sleep(1.1)
    assert check_rate(redis_url, key, limit=2, window_s=1.0).allowed


def test_refused_requests_do_not_extend_the_window(redis_url):
    key = uuid.uuid4().hex
    assert check_rate(redis_url, key, limit=1, window_s=1.0).allowed
    for _ in range(20):
        assert not check_rate(redis_url, key, limit=1, window_s=1.0).allowed
    time.sleep(1.1)
    assert check_rate(redis_url, key, limit=1, window_s=1.0).allowed


def test_concurrent_requests_are_counted_exactly(redis_url):
    key = uuid.uuid4().hex
    with ThreadPoolExecutor(max_workers=8) as pool:
        results = list(pool.map(lambda _: check_rate(redis_url, key, limit=25).allowed, range(100)))
    assert sum(results) == 25


def test_reset_forgets_the_window(redis_url):
    key = uuid.uuid4().hex
    check_rate(redis_url, key, limit=1)
    assert not check_rate(redis_url, key, limit=1).allowed
    reset_rate(redis_url, key)
    assert check_rate(redis_url, key, limit=1).allowed


def test_unreachable_redis_lets_requests_through_and_says_so():
    t0 = time.monotonic()
    decision = check_rate("redis://127.0.0.1:1/0", "k", limit=1)  # nothing listens on port 1
    assert decision.allowed and decision.degraded
    assert time.monotonic() - t0 < 5  # short timeouts: never hangs a request


def test_limit_must_be_positive(redis_url):
    with pytest.raises(ValueError):
        check_rate(redis_url, "k", limit=0)
