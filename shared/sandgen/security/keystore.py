"""API keys in the catalog: create (the key is returned once), list, revoke, authenticate.

Scopes: `generate` (POST /grains:generate), `assemble` (POST /assemblies), `read` (GET routes when
reads are keyed), `admin` (delete and admin routes; implies every other scope).
"""

from __future__ import annotations

from datetime import datetime, timedelta, timezone

from sqlalchemy import or_, select
from sqlalchemy.orm import Session

from sandgen.catalog.models import ApiKey
from sandgen.catalog.models import utcnow
from sandgen.security.tokens import DUMMY_HASH, DUMMY_SALT, key_prefix, new_key, verify_key

SCOPES = ("generate", "assemble", "read", "admin")
MAX_NAME_LENGTH = 255
#: last_used_at is written at most this often per key (no write per request).
LAST_USED_RESOLUTION = timedelta(seconds=60)


class AuthError(Exception):
    """A request refused for its key: status 401 (no or unknown key) or 403 (revoked, lacks the scope)."""

    def __init__(self, status: int, message: str):
        super().__init__(message)
        self.status = status
        self.message = message


def parse_scopes(scopes: str | list[str] | tuple[str, ...]) -> list[str]:
    """Scopes from `"generate,assemble"` or a list: stripped, deduplicated, in SCOPES order.

    Raises
    ------
    ValueError naming the unknown scope, or when none is given.
    """
    items = scopes.split(",") if isinstance(scopes, str) else list(scopes)
    items = [s.strip().lower() for s in items if s and s.strip()]
    unknown = sorted(set(items) - set(SCOPES))
    if unknown:
        raise ValueError(f"unknown scope(s) {', '.join(unknown)}; known: {', '.join(SCOPES)}")
    if not items:
        raise ValueError(f"give at least one scope of {', '.join(SCOPES)}")
    return [s for s in SCOPES if s in items]


def _positive_or_none(value: int | None, what: str) -> int | None:
    if value is not None and (not isinstance(value, int) or value < 1):
        raise ValueError(f"{what} must be a positive integer, got {value!r}")
    return value


def create_key(session: Session, name: str, scopes: str | list[str],
               rate_limit_per_minute: int | None = None, max_queued_grains: int | None = None) -> tuple[ApiKey, str]:
    """Insert a new key (flushed in the caller's transaction).

    Parameters
    ----------
    name : label shown in listings (1..255 characters); scopes : see SCOPES;
    rate_limit_per_minute, max_queued_grains : per-key limits (None = the settings' defaults).

    Returns
    -------
    (row, token): the token is the key itself; it is not stored and cannot be shown again.
    """
    name = (name or "").strip()
    if not name or len(name) > MAX_NAME_LENGTH:
        raise ValueError(f"a key name has 1 to {MAX_NAME_LENGTH} characters")
    made = new_key()
    row = ApiKey(name=name, prefix=made.prefix, salt=made.salt, key_hash=made.key_hash,
                 scopes=parse_scopes(scopes),
                 rate_limit_per_minute=_positive_or_none(rate_limit_per_minute, "rate limit per minute"),
                 max_queued_grains=_positive_or_none(max_queued_grains, "max queued grains"))
    session.add(row)
    session.flush()
    return row, made.token


def list_keys(session: Session, include_revoked: bool = True) -> list[ApiKey]:
    """Keys in creation order (revoked ones too unless asked otherwise)."""
    stmt = select(ApiKey).order_by(ApiKey.created_at, ApiKey.id)
    if not include_revoked:
        stmt = stmt.where(ApiKey.revoked_at.is_(None))
    return list(session.execute(stmt).scalars().all())


def find_key(session: Session, ident: str) -> ApiKey:
    """A key by id, public prefix or the whole key string.

    Raises
    ------
    LookupError when no key matches.
    """
    ident = (ident or "").strip()
    prefix = key_prefix(ident) or ident
    row = session.execute(select(ApiKey).where(or_(ApiKey.id == ident, ApiKey.prefix == prefix))).scalars().first()
    if row is None:
        raise LookupError(f"no API key {ident!r} (give its id or prefix, see `sandgen keys list`)")
    return row


def revoke_key(session: Session, ident: str) -> ApiKey:
    """Revoke a key now (idempotent: a revoked key keeps its first revocation time)."""
    row = find_key(session, ident)
    if row.revoked_at is None:
        row.revoked_at = utcnow()
    session.flush()
    return row


def has_scope(row: ApiKey, scope: str) -> bool:
    """True when a key grants `scope` (`admin` grants all)."""
    return scope in row.scopes or "admin" in row.scopes


def authenticate(session: Session, token: str | None, scope: str | None) -> ApiKey:
    """The live key behind `token`, allowed `scope` (None: any live key, e.g. the owner of a job).

    Raises
    ------
    AuthError 401 when the key is missing, malformed or unknown; 403 when revoked or lacking the scope.
    """
    if scope is not None and scope not in SCOPES:
        raise ValueError(f"unknown scope {scope!r}")
    if not token:
        raise AuthError(401, "an API key is required: send it in the X-API-Key header")
    prefix = key_prefix(token)
    row = session.execute(select(ApiKey).where(ApiKey.prefix == prefix)).scalars().first() if prefix else None
    if row is None:
        verify_key(token if isinstance(token, str) else "", DUMMY_SALT, DUMMY_HASH)  # same cost as a real check
        raise AuthError(401, "invalid API key")
    if not verify_key(token, row.salt, row.key_hash):
        raise AuthError(401, "invalid API key")
    if row.revoked_at is not None:
        raise AuthError(403, "this API key has been revoked")
    if scope is not None and not has_scope(row, scope):
        raise AuthError(403, f"this API key lacks the '{scope}' scope (it has: {', '.join(row.scopes)})")
    now = utcnow()
    last = _aware(row.last_used_at)
    if last is None or now - last > LAST_USED_RESOLUTION:
        row.last_used_at = now
    return row


def _aware(dt: datetime | None) -> datetime | None:
    """A catalog time as UTC-aware (SQLite hands back naive datetimes)."""
    return dt.replace(tzinfo=timezone.utc) if dt is not None and dt.tzinfo is None else dt


def key_summary(row: ApiKey) -> dict:
    """A key as shown by `sandgen keys list` (never its hash or salt)."""
    return {
        "id": row.id, "name": row.name, "prefix": row.prefix, "scopes": list(row.scopes),
        "rate_limit_per_minute": row.rate_limit_per_minute, "max_queued_grains": row.max_queued_grains,
        **{f: (_aware(getattr(row, f)).isoformat() if getattr(row, f) else None)
           for f in ("created_at", "revoked_at", "last_used_at")},
        "revoked": row.revoked_at is not None,
    }
