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
    """Redis URL of the rate limiter (`SANDGEN_REDIS_URL`, else the broker's), None = counted in the API process."""
    url = settings.sandgen_redis_url or settings.celery_broker_url
    return url if url and url.startswith(("redis://", "rediss://", "unix://")) else None


def split_csv(value: str) -> list[str]:
    """`"a, b,,c"` -> `["a", "b", "c"]`."""
    return [part.strip() for part in (value or "").split(",") if part.strip()]


#: Host names a loopback-bound server accepts by default (a DNS-rebinding page's Host is none of them).
LOOPBACK_HOSTS = ("localhost", "127.0.0.1", "[::1]")


def allowed_hosts(settings: Settings) -> list[str] | None:
    """Host names the API accepts (None = any): `SANDGEN_ALLOWED_HOSTS`, else the loopback names.

    Off loopback with the setting empty there is no safe default: `startup_problem` says so and
    `sandgen serve` refuses to start; the app itself then accepts the loopback names only.
    """
    hosts = [h.lower() for h in split_csv(settings.sandgen_allowed_hosts)]
    if "*" in hosts:
        return None
    return hosts or list(LOOPBACK_HOSTS)


def startup_problem(settings: Settings) -> str | None:
    """Why the API must not start with these settings, or None."""
    if not split_csv(settings.sandgen_allowed_hosts) and not is_loopback(settings.sandgen_host):
        return (f"bound to {settings.sandgen_host}, off loopback: set SANDGEN_ALLOWED_HOSTS to the host names "
                "clients use (comma-separated, or * to accept any Host header)")
    return None


def trusted_proxies(settings: Settings) -> list:
    """Networks whose forwarded headers are believed (ValueError naming a bad entry)."""
    out = []
    for item in split_csv(settings.sandgen_trusted_proxies):
        try:
            out.append(ipaddress.ip_network(item, strict=False))
        except ValueError:
            raise ValueError(f"SANDGEN_TRUSTED_PROXIES: {item!r} is not an address or network") from None
    return out
