"""What the settings mean for access control: when keys are required, where limits are counted."""

from __future__ import annotations

import ipaddress

from sandgen.config import Settings


def is_loopback(host: str) -> bool:
    """True for `localhost` and loopback addresses (127.0.0.0/8, ::1); False for anything else."""
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host.strip("[]")).is_loopback
    except ValueError:
        return False


def keys_required(settings: Settings) -> bool:
    """True when mutating routes need an API key.

    `SANDGEN_REQUIRE_KEYS` decides when set; unset, keys are required except for the embedded
    default (no broker) bound to a loopback address, which only the local user can reach.
    """
    if settings.sandgen_require_keys is not None:
        return settings.sandgen_require_keys
    return not (settings.embedded and is_loopback(settings.sandgen_host))


def reads_keyed(settings: Settings) -> bool:
    """True when GET routes need a key with the `read` scope."""
    return keys_required(settings) and settings.sandgen_keys_for_reads


def rate_limit_url(settings: Settings) -> str | None:
    """Redis URL of the rate limiter (`SANDGEN_REDIS_URL`, else the broker's), None = no rate limit."""
    url = settings.sandgen_redis_url or settings.celery_broker_url
    return url if url and url.startswith(("redis://", "rediss://", "unix://")) else None


def split_csv(value: str) -> list[str]:
    """`"a, b,,c"` -> `["a", "b", "c"]`."""
    return [part.strip() for part in (value or "").split(",") if part.strip()]
