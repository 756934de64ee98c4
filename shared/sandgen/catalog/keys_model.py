"""Catalog tables of access control: API keys and the key that queued each generation job.

A key is shown once, at creation; the catalog keeps only its public prefix (for lookup and listing),
a per-key random salt and the HMAC-SHA256 of the key under that salt (see sandgen.security.tokens).
"""

from __future__ import annotations

from datetime import datetime

from sqlalchemy import JSON, DateTime, ForeignKey, Integer, String
from sqlalchemy.orm import Mapped, mapped_column

from sandgen.catalog.models import Base, new_id, utcnow


class ApiKey(Base):
    """An API key: name, scopes, optional per-key limits; revoked when revoked_at is set."""

    __tablename__ = "api_keys"

    id: Mapped[str] = mapped_column(String(36), primary_key=True, default=new_id)
    name: Mapped[str] = mapped_column(String(255))
    prefix: Mapped[str] = mapped_column(String(16), unique=True)
    salt: Mapped[str] = mapped_column(String(32))
    key_hash: Mapped[str] = mapped_column(String(64))
    scopes: Mapped[list] = mapped_column(JSON, default=list)
    #: Requests per minute; None = the setting `SANDGEN_RATE_LIMIT_PER_MINUTE`.
    rate_limit_per_minute: Mapped[int | None] = mapped_column(Integer, nullable=True)
    #: Grains queued (requested, not yet made) at once; None = the setting `SANDGEN_MAX_QUEUED_GRAINS`.
    max_queued_grains: Mapped[int | None] = mapped_column(Integer, nullable=True)
    created_at: Mapped[datetime] = mapped_column(DateTime(timezone=True), default=utcnow)
    revoked_at: Mapped[datetime | None] = mapped_column(DateTime(timezone=True), nullable=True)
    last_used_at: Mapped[datetime | None] = mapped_column(DateTime(timezone=True), nullable=True)


class JobOwner(Base):
    """Which key queued a generation job (its grains count against that key's queue cap)."""

    __tablename__ = "job_owners"

    job_id: Mapped[str] = mapped_column(ForeignKey("jobs.id", ondelete="CASCADE"), primary_key=True)
    api_key_id: Mapped[str] = mapped_column(ForeignKey("api_keys.id", ondelete="CASCADE"), index=True)
