"""Requests per key per minute, counted in Redis (a sliding window: exact, shared by all API processes).

Each allowed request adds one member to a sorted set `sandgen:rl:<key id>` scored by the Redis
server's clock (ms), so API processes on several machines agree. One Lua script trims, counts and
adds atomically. When Redis cannot be reached the limiter lets the request through (availability of
the catalog over strict limiting) and says so in its result.
"""

from __future__ import annotations

import math
import uuid
from dataclasses import dataclass
from functools import lru_cache

WINDOW_S = 60.0
KEY_PREFIX = "sandgen:rl:"

_SCRIPT = """
local key = KEYS[1]
local limit = tonumber(ARGV[1])
local window_ms = tonumber(ARGV[2])
local t = redis.call('TIME')
local now = tonumber(t[1]) * 1000 + math.floor(tonumber(t[2]) / 1000)
redis.call('ZREMRANGEBYSCORE', key, '-inf', now - window_ms)
local count = redis.call('ZCARD', key)
if count < limit then
  redis.call('ZADD', key, now, ARGV[3])
  redis.call('PEXPIRE', key, window_ms)
  return {1, limit - count - 1, 0}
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


def check_rate(url: str, key_id: str, limit: int, window_s: float = WINDOW_S) -> RateDecision:
    """Count one request of `key_id` against `limit` requests per `window_s` seconds.

    Parameters
    ----------
    url : Redis URL; key_id : the API key's id; limit : requests allowed per window (>= 1).

    Returns
    -------
    RateDecision; `retry_after_s` (whole seconds, >= 1) when refused.
    """
    import redis

    if limit < 1:
        raise ValueError("a rate limit is at least 1 request per window")
    client = redis_client(url)
    try:
        allowed, remaining, retry_ms = client.eval(
            _SCRIPT, 1, KEY_PREFIX + key_id, int(limit), int(window_s * 1000), uuid.uuid4().hex)
    except (redis.ConnectionError, redis.TimeoutError):
        return RateDecision(allowed=True, remaining=limit, retry_after_s=0, limit=limit, degraded=True)
    retry = max(1, math.ceil(int(retry_ms) / 1000)) if not allowed else 0
    return RateDecision(allowed=bool(allowed), remaining=int(remaining), retry_after_s=retry, limit=limit)


def reset_rate(url: str, key_id: str) -> None:
    """Forget a key's window (tests and `sandgen keys` administration)."""
    redis_client(url).delete(KEY_PREFIX + key_id)
