"""`sandgen bench auth-flood`: a valid key's answers while wrong keys flood the API, and the cost of one
check of the in-process rate limiter when it holds 100,000 windows.

The API is a real `sandgen serve` process (embedded catalog on SQLite, no worker, keys required) that
believes X-Forwarded-For from loopback, so the flood comes from many client addresses. The flood mixes
wrong secrets carrying the victim key's public prefix, unknown keys and requests without a key, from
random addresses and from the victim's own. The victim asks well under its own rate limit, so any 429
it gets is one its limit did not cause. Limits are counted in the API process, or in a Redis of the
bench's own.
"""

from __future__ import annotations

import secrets
import tempfile
import threading
import time
from collections import Counter
from pathlib import Path

import numpy as np

VICTIM_ADDRESS = "192.0.2.10"
#: A route any live key may call: 404 once authenticated (no such job), so it costs the catalog nothing.
PROBE_PATH = "/jobs/00000000-0000-4000-8000-000000000000"


def _flood_headers(rng: np.random.Generator, victim_prefix: str, kind: str) -> dict:
    """Headers of one flood request of `kind` (victim_prefix, unknown_key, keyless), from a random
    address (one in four from the victim's own)."""
    address = VICTIM_ADDRESS if rng.random() < 0.25 else f"10.{rng.integers(256)}.{rng.integers(256)}.{rng.integers(1, 255)}"
    headers = {"X-Forwarded-For": address}
    if kind == "victim_prefix":
        headers["X-API-Key"] = f"sgk_{victim_prefix}_{secrets.token_urlsafe(32)}"
    elif kind == "unknown_key":
        headers["X-API-Key"] = f"sgk_{secrets.token_hex(6)}_{secrets.token_urlsafe(32)}"
    return headers


def _flood(url: str, victim_prefix: str, per_minute: int, stop: threading.Event, seed: int, out: Counter) -> None:
    """Send `per_minute` wrong requests a minute, paced, until `stop`; count their answers in `out`."""
    import httpx

    rng = np.random.default_rng(seed)
    kinds = ("victim_prefix", "victim_prefix", "unknown_key", "keyless")
    gap = 60.0 / per_minute
    with httpx.Client(base_url=url, timeout=10) as client:
        next_at = time.monotonic()
        while not stop.is_set():
            kind = kinds[int(rng.integers(len(kinds)))]
            r = client.get(PROBE_PATH, headers=_flood_headers(rng, victim_prefix, kind))
            out[f"{kind}:{r.status_code}"] += 1
            next_at += gap
            time.sleep(max(0.0, next_at - time.monotonic()))


def flood_run(where: str, seconds: float, flood_per_minute: int, victim_per_second: float,
              redis_url: str | None, logs: Path, seed: int = 0) -> dict:
    """One run against a fresh API whose limits are counted `where` (in-process, or redis at redis_url)."""
    import httpx

    from sandgen.catalog.db import session_scope, upgrade
    from sandgen.config import Settings
    from sandgen.security.keystore import create_key
    from sandgen.security.tokens import key_prefix
    from services.api.server import ApiServer

    settings = Settings(database_url=f"sqlite:///{logs / f'catalog-{where}.sqlite'}", celery_broker_url=None,
                        sandgen_data_dir=logs, sandgen_embedded_worker=False, sandgen_require_keys=True,
                        sandgen_trusted_proxies="127.0.0.1", sandgen_redis_url=redis_url)
    upgrade(settings.catalog_url)
    with session_scope(settings) as s:
        row, victim = create_key(s, "victim", "generate,read")
    limit = settings.sandgen_rate_limit_per_minute
    if victim_per_second * 60 >= limit:
        raise ValueError(f"the victim must ask under its own limit of {limit} a minute")
    server = ApiServer(settings, log_path=logs / f"api-{where}.log")
    try:
        stop, counts = threading.Event(), Counter()
        flooder = threading.Thread(target=_flood, args=(server.url, key_prefix(victim), flood_per_minute, stop,
                                                        seed, counts), daemon=True)
        flooder.start()
        latencies, statuses = [], Counter()
        with httpx.Client(base_url=server.url, timeout=10) as client:
            t_end = time.monotonic() + seconds
            next_at = time.monotonic()
            while time.monotonic() < t_end:
                t0 = time.perf_counter()
                r = client.get(PROBE_PATH, headers={"X-API-Key": victim, "X-Forwarded-For": VICTIM_ADDRESS})
                latencies.append((time.perf_counter() - t0) * 1000)
                statuses[r.status_code] += 1
                next_at += 1.0 / victim_per_second
                time.sleep(max(0.0, next_at - time.monotonic()))
        stop.set()
        flooder.join(timeout=15)
    finally:
        server.stop()
    sent = sum(counts.values())
    a = np.asarray(latencies)
    return {"limits_counted": where, "seconds": seconds,
            "flood": {"sent": sent, "per_minute": round(sent / seconds * 60, 1), "answers": dict(sorted(counts.items()))},
            "victim": {"requests": int(a.size), "per_minute": round(victim_per_second * 60, 1), "own_limit_per_minute": limit,
                       "answers": {str(k): v for k, v in sorted(statuses.items())},
                       "served": statuses.get(404, 0), "refused_429": statuses.get(429, 0),
                       "p50_ms": round(float(np.percentile(a, 50)), 2), "p95_ms": round(float(np.percentile(a, 95)), 2),
                       "max_ms": round(float(a.max()), 2)}}


def limiter_check_cost(buckets: int = 100_000, checks: int = 20_000) -> dict:
    """Microseconds per check of the in-process limiter (sandgen.security.ratelimit.LocalWindow) holding
    `buckets` windows, for a known window and for a new one (which makes one window go)."""
    from sandgen.security.ratelimit import LocalWindow

    window = LocalWindow(max_buckets=buckets)
    for i in range(buckets):
        window.check(f"fill:{i}", 10)
    out = {"buckets": buckets, "checks": checks}
    for name, bucket in (("known_bucket_us", lambda i: f"fill:{(i * 7919) % buckets}"),
                         ("new_bucket_us", lambda i: f"new:{i}")):
        t0 = time.perf_counter()
        for i in range(checks):
            window.check(bucket(i), 10)
        out[name] = round((time.perf_counter() - t0) / checks * 1e6, 2)
    return out


def run_auth_flood(seconds: float = 60.0, flood_per_minute: int = 1000, victim_per_second: float = 1.0,
                   modes: tuple[str, ...] = ("in-process", "redis"), seed: int = 0) -> dict:
    """The bench: one flood run per mode where limits are counted, and the limiter's check cost.

    Returns
    -------
    {"runs": [flood_run ...], "limiter": limiter_check_cost(), "victim_p95_ms_max", "victim_429_total"}
    """
    from sandgen.testing.servers import RedisServer

    runs = []
    with tempfile.TemporaryDirectory(prefix="sandgen-auth-flood-") as tmp:
        logs = Path(tmp)
        for where in modes:
            if where == "redis":
                redis_server = RedisServer(logs / "redis.log")
                try:
                    runs.append(flood_run(where, seconds, flood_per_minute, victim_per_second, redis_server.url,
                                          logs, seed))
                finally:
                    redis_server.kill()
            elif where == "in-process":
                runs.append(flood_run(where, seconds, flood_per_minute, victim_per_second, None, logs, seed))
            else:
                raise ValueError(f"unknown mode {where!r} (in-process or redis)")
    return {"runs": runs, "limiter": limiter_check_cost(),
            "victim_p95_ms_max": max(r["victim"]["p95_ms"] for r in runs),
            "victim_429_total": sum(r["victim"]["refused_429"] for r in runs)}
