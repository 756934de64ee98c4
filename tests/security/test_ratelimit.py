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


# The limits as the app applies them: in process without Redis, failed authentications throttled.

def _app(tmp_path, **over):
    from fastapi.testclient import TestClient

    from sandgen.catalog.db import upgrade
    from sandgen.config import Settings
    from services.api.app import create_app

    settings = Settings(**({"database_url": f"sqlite:///{tmp_path / 'catalog.sqlite'}", "celery_broker_url": None,
                            "sandgen_data_dir": tmp_path, "sandgen_embedded_worker": False,
                            "sandgen_model_dir": tmp_path / "none", "sandgen_require_keys": True,
                            "sandgen_auth_failures_per_minute": 5} | over))
    upgrade(settings.catalog_url)
    return settings, lambda **kw: TestClient(create_app(settings), **kw)


def _token(settings, **limits):
    from sandgen.catalog.db import session_scope
    from sandgen.security.keystore import create_key

    with session_scope(settings) as s:
        return create_key(s, "rl", "assemble", **limits)[1]


def test_embedded_mode_without_redis_limits_in_process(tmp_path):
    from sandgen.testing.reliability import record_bad_input

    settings, client_for = _app(tmp_path)
    token = _token(settings, rate_limit_per_minute=3)
    with client_for() as client:
        codes = [client.get("/assemblies/00000000-0000-4000-8000-000000000000", headers={"X-API-Key": token}).status_code
                 for _ in range(5)]
        ready = client.get("/readyz").json()["checks"]["rate_limiter"]
    record_bad_input("rate_limit_in_process", codes[3:])
    assert codes == [404, 404, 404, 429, 429] and ready == "ok"


@pytest.mark.parametrize("with_redis", [False, True], ids=["in-process", "redis"])
def test_failed_authentications_are_throttled_per_address_and_prefix(tmp_path, redis_url, with_redis):
    from sandgen.security.tokens import key_prefix
    from sandgen.testing.reliability import record_bad_input

    settings, client_for = _app(tmp_path, sandgen_redis_url=redis_url if with_redis else None,
                                sandgen_trusted_proxies="10.0.0.0/8")
    token = _token(settings)
    wrong = token[:-4] + ("aaaa" if not token.endswith("aaaa") else "bbbb")
    path = "/assemblies/00000000-0000-4000-8000-000000000000"
    with client_for(client=("203.0.113.7", 40000)) as client:  # one address, forged X-Forwarded-For ignored
        answers = [client.get(path, headers={"X-API-Key": f"sg_{i:08d}_nonsense", "X-Forwarded-For": f"6.6.6.{i}"})
                   for i in range(8)]
    codes = [r.status_code for r in answers]
    assert codes == [401] * 5 + [429] * 3 and 1 <= int(answers[-1].headers["Retry-After"]) <= 60
    with client_for(client=("10.0.0.1", 40000)) as proxy:  # many addresses behind a trusted proxy, one prefix
        by_prefix = [proxy.get(path, headers={"X-API-Key": wrong, "X-Forwarded-For": f"198.51.100.{i}"}).status_code
                     for i in range(7)]
        legit_elsewhere = proxy.get(path, headers={"X-API-Key": _token(settings), "X-Forwarded-For": "198.51.100.99"})
    record_bad_input("failed_auth_throttle", codes[5:] + by_prefix[5:])
    assert key_prefix(wrong) == key_prefix(token)
    assert by_prefix == [401] * 5 + [429] * 2
    assert legit_elsewhere.status_code == 404  # another key, another address: not throttled


# Throttling that cannot be turned against a key's owner: only failures are counted and refused.

PATH_OF_A_KEY = "/assemblies/00000000-0000-4000-8000-000000000000"  # any live key: 404 when authenticated


def _wrong(token: str) -> str:
    """The key with another secret (same public prefix)."""
    return token[:-4] + ("aaaa" if not token.endswith("aaaa") else "bbbb")


@pytest.mark.parametrize("with_redis", [False, True], ids=["in-process", "redis"])
def test_wrong_secrets_with_a_keys_prefix_do_not_lock_the_key_out(tmp_path, redis_url, with_redis):
    settings, client_for = _app(tmp_path, sandgen_redis_url=redis_url if with_redis else None,
                                sandgen_trusted_proxies="10.0.0.0/8")
    victim = _token(settings)
    with client_for(client=("10.0.0.1", 40000)) as proxy:
        flood = [proxy.get(PATH_OF_A_KEY, headers={"X-API-Key": _wrong(victim), "X-Forwarded-For": f"198.51.100.{i}"})
                 for i in range(12)]
        served = [proxy.get(PATH_OF_A_KEY, headers={"X-API-Key": victim, "X-Forwarded-For": f"198.51.100.{i}"})
                  for i in range(3)]
    assert [r.status_code for r in flood] == [401] * 5 + [429] * 7  # the prefix's failures are refused
    assert [r.status_code for r in served] == [404] * 3  # its valid key is served, from those addresses too


@pytest.mark.parametrize("with_redis", [False, True], ids=["in-process", "redis"])
def test_failures_from_an_address_do_not_lock_out_its_valid_keys(tmp_path, redis_url, with_redis):
    from sandgen.catalog.db import session_scope
    from sandgen.security.keystore import create_key

    settings, client_for = _app(tmp_path, sandgen_redis_url=redis_url if with_redis else None)
    token = _token(settings)
    with session_scope(settings) as s:
        admin = create_key(s, "admin", "admin")[1]
    with client_for(client=("203.0.113.9", 40000)) as client:  # one address behind a NAT
        wrong = [client.get(PATH_OF_A_KEY, headers={"X-API-Key": f"sgk_{i:012x}_nonsense"}).status_code
                 for i in range(8)]
        keyless = [client.get(PATH_OF_A_KEY).status_code for _ in range(8)]
        served = [client.get(PATH_OF_A_KEY, headers={"X-API-Key": k}).status_code for k in (token, admin, token)]
    assert wrong == [401] * 5 + [429] * 3 and keyless == [401] * 5 + [429] * 3
    assert served == [404, 404, 404]


@pytest.mark.parametrize("with_redis", [False, True], ids=["in-process", "redis"])
def test_keyless_requests_are_counted_apart_from_wrong_keys(tmp_path, redis_url, with_redis):
    settings, client_for = _app(tmp_path, sandgen_redis_url=redis_url if with_redis else None)
    token = _token(settings)
    with client_for(client=("203.0.113.10", 40000)) as client:  # a poller without a key, then one wrong key
        keyless = [client.get(PATH_OF_A_KEY) for _ in range(7)]
        wrong = client.get(PATH_OF_A_KEY, headers={"X-API-Key": _wrong(token)})
    assert [r.status_code for r in keyless] == [401] * 5 + [429] * 2
    assert "without an API key" in keyless[-1].json()["detail"]
    assert wrong.status_code == 401  # the wrong key's own count is untouched by the keyless ones


def test_in_process_windows_are_forgotten_least_recently_used_first():
    from sandgen.security.ratelimit import LocalWindow

    window = LocalWindow(max_buckets=3)
    for bucket in ("a", "b", "c"):
        window.check(bucket, 2)
    window.check("a", 2)  # a is full and the most recently used; b is now the least
    window.check("d", 2)  # one window too many: b goes, a stays
    assert not window.check("a", 2).allowed  # a still remembers its two requests
    assert window.check("b", 2).remaining == 1  # b started again (c went to make room)
    assert len(window) == 3
