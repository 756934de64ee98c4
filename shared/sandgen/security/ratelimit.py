"""Requests per key per minute (and failed authentications per address and key prefix), counted in
a sliding window: exact, in Redis (shared by all API processes) or in the API process itself.

Each counted request adds one member to a sorted set `sandgen:rl:<bucket>` scored by the Redis
server's clock (ms), so API processes on several machines agree. One Lua script trims, counts and
adds atomically. `check_rate` reports an unreachable Redis as `degraded`; `Limiter` then counts in
the process instead (never no limit), as it always does when no Redis is configured.
"""

from __future__ import annotations

import logging
import math
import threading
import time
import uuid
from collections import OrderedDict, deque
from dataclasses import dataclass
from functools import lru_cache

log = logging.getLogger("sandgen.security")

WINDOW_S = 60.0
KEY_PREFIX = "sandgen:rl:"

# A sliding window over a sorted set of request times. ARGV: limit, window (ms), a member for this
# request, and "1" to count it or "0" only to look whether the window is full.
_SCRIPT = """
local key = KEYS[1]
local limit = tonumber(ARGV[1])
local window_ms = tonumber(ARGV[2])
local t = redis.call('TIME')
local now = tonumber(t[1]) * 1000 + math.floor(tonumber(t[2]) / 1000)
redis.call('ZREMRANGEBYSCORE', key, '-inf', now - window_ms)
local count = redis.call('ZCARD', key)
if count < limit then
  if ARGV[4] == '1' then
    redis.call('ZADD', key, now, ARGV[3])
    redis.call('PEXPIRE', key, window_ms)
    return {1, limit - count - 1, 0}
  end
  return {1, limit - count, 0}
end
local oldest = redis.call('ZRANGE', key, 0, 0, 'WITHSCORES')
return {0, 0, tonumber(oldest[2]) + window_ms - now}
"""


@dataclass(frozen=True)
class RateDecision:
    """Outcome of one check: allowed, requests left in the window, seconds to wait when refused."""

    allowed: bool
    remaining: int
    retry_after_s: int
    limit: int
    degraded: bool = False  # True when Redis was unreachable and the request was let through


@lru_cache(maxsize=8)
def redis_client(url: str):
    """One Redis client per URL and process, with short timeouts (a down Redis never hangs a request)."""
    import redis

    return redis.Redis.from_url(url, socket_timeout=1.0, socket_connect_timeout=1.0, health_check_interval=30)


def check_rate(url: str, key_id: str, limit: int, window_s: float = WINDOW_S, count: bool = True) -> RateDecision:
    """Count one request of `key_id` (any bucket name) against `limit` requests per `window_s` seconds.

    Parameters
    ----------
    url : Redis URL; key_id : the API key's id; limit : requests allowed per window (>= 1);
    count : False to only look (is the window full?) without counting a request.

    Returns
    -------
    RateDecision; `retry_after_s` (whole seconds, >= 1) when refused.
    """
    import redis

    if limit < 1:
        raise ValueError("a rate limit is at least 1 request per window")
    client = redis_client(url)
    try:
        args = (1, KEY_PREFIX + key_id, int(limit), int(window_s * 1000))
        allowed, remaining, retry_ms = client.eval(_SCRIPT, *args, uuid.uuid4().hex, "1" if count else "0")
    except (redis.ConnectionError, redis.TimeoutError):
        return RateDecision(allowed=True, remaining=limit, retry_after_s=0, limit=limit, degraded=True)
    retry = max(1, math.ceil(int(retry_ms) / 1000)) if not allowed else 0
    return RateDecision(allowed=bool(allowed), remaining=int(remaining), retry_after_s=retry, limit=limit)


def reset_rate(url: str, key_id: str) -> None:
    """Forget a key's window (tests and `sandgen keys` administration)."""
    redis_client(url).delete(KEY_PREFIX + key_id)


class LocalWindow:
    """The same sliding window, in this process (thread-safe): for the embedded mode, or while Redis is down.

    At most `max_buckets` windows are kept, in order of last use: past that, the least recently used
    window is forgotten (a flood of new client addresses cannot exhaust memory). Every check costs the
    same whatever the number of windows (no scan: one dictionary lookup, a move to the end, at most one
    eviction, and dropping the request times that left the window).
    """

    def __init__(self, max_buckets: int = 100_000):
        self.max_buckets = max_buckets
        self._lock = threading.Lock()
        self._hits: OrderedDict[str, deque] = OrderedDict()

    def __len__(self) -> int:
        return len(self._hits)

    def check(self, bucket: str, limit: int, window_s: float = WINDOW_S, count: bool = True) -> RateDecision:
        if limit < 1:
            raise ValueError("a rate limit is at least 1 request per window")
        now = time.monotonic()
        with self._lock:
            hits = self._hits.get(bucket)
            if hits is None:
                if len(self._hits) >= self.max_buckets:
                    self._hits.popitem(last=False)
                hits = self._hits[bucket] = deque()
            else:
                self._hits.move_to_end(bucket)
            while hits and hits[0] <= now - window_s:
                hits.popleft()
            if len(hits) < limit:
                if count:
                    hits.append(now)
                return RateDecision(allowed=True, remaining=limit - len(hits), retry_after_s=0, limit=limit)
            retry = max(1, math.ceil(hits[0] + window_s - now))
            return RateDecision(allowed=False, remaining=0, retry_after_s=retry, limit=limit)


class Limiter:
    """Sliding windows in Redis when a URL is given, else in this process; in this process too while
    Redis is unreachable (logged once per outage), so limits always hold, per process at worst."""

    def __init__(self, url: str | None):
        self.url = url
        self.local = LocalWindow()
        self._degraded = False

    @property
    def where(self) -> str:
        return "redis" if self.url else "in-process"

    def check(self, bucket: str, limit: int, window_s: float = WINDOW_S, count: bool = True) -> RateDecision:
        if self.url is not None:
            decision = check_rate(self.url, bucket, limit, window_s, count)
            if not decision.degraded:
                if self._degraded:
                    log.warning("rate limiter: Redis reachable again, counting there")
                self._degraded = False
                return decision
            if not self._degraded:
                log.warning("rate limiter: Redis unreachable, counting in this API process until it is back")
            self._degraded = True
        return self.local.check(bucket, limit, window_s, count)

    def status(self) -> str:
        """'ok' when limits are counted where configured, else why not (for /readyz)."""
        if self.url is None:
            return "ok"
        import redis

        try:
            redis_client(self.url).ping()
            return "ok"
        except (redis.ConnectionError, redis.TimeoutError) as exc:
            return f"Redis of the rate limiter unreachable ({type(exc).__name__}): counting per API process"
