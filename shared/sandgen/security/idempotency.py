"""Idempotency keys: a request sent again with the same `Idempotency-Key` gets the first answer.

Keys are remembered per API key for TTL (24 h). The row is inserted in the transaction that creates
the job, before the job: a concurrent duplicate blocks on the primary key until the first commits,
then fails its insert and replays the first answer (PostgreSQL); a first request that fails leaves
no row, so the key can be used again.
"""

from __future__ import annotations

import hashlib
import json
from datetime import timedelta

from sqlalchemy import delete
from sqlalchemy.orm import Session

from sandgen.catalog.models import IdempotencyKey, utcnow

TTL = timedelta(hours=24)
ANONYMOUS = "-"


class IdempotencyConflict(Exception):
    """The key was used within TTL for another request (another body or another route)."""


def fingerprint(route: str, body: dict) -> str:
    """SHA-256 of a route and a request body as canonical JSON (key order and spacing do not count)."""
    text = json.dumps([route, body], sort_keys=True, separators=(",", ":"), ensure_ascii=True)
    return hashlib.sha256(text.encode()).hexdigest()


def lookup(session: Session, owner: str, key: str, print_: str) -> IdempotencyKey | None:
    """The remembered answer for (owner, key), or None; expired keys of the owner are forgotten first.

    Raises
    ------
    IdempotencyConflict when the key was used for a request with another fingerprint.
    """
    session.execute(delete(IdempotencyKey).where(IdempotencyKey.owner == owner,
                                                 IdempotencyKey.created_at < utcnow() - TTL))
    row = session.get(IdempotencyKey, (owner, key))
    if row is not None and row.fingerprint != print_:
        raise IdempotencyConflict(
            f"Idempotency-Key {key!r} was used within the last {int(TTL.total_seconds() // 3600)} h for another "
            "request; use a new key for a new request")
    return row


def claim(session: Session, owner: str, key: str, print_: str) -> IdempotencyKey:
    """Insert (owner, key) with an empty answer, flushed: raises IntegrityError when a concurrent request
    holds it (the caller rolls back and looks it up again). Fill `status_code` and `response` before commit."""
    row = IdempotencyKey(owner=owner, key=key, fingerprint=print_, status_code=0, response={})
    session.add(row)
    session.flush()
    return row
