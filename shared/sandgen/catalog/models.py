"""SQLAlchemy 2 models of the catalog: grains, generation jobs and their batches, assemblies, API keys.

The database is the source of truth for all work: a job's batches are rows, so any worker (or a
restarted one) can tell which batches are unfinished without asking the broker.
"""

from __future__ import annotations

import re
import uuid
from datetime import datetime, timezone

from sqlalchemy import (
    JSON,
    BigInteger,
    Boolean,
    DateTime,
    Float,
    ForeignKey,
    Index,
    Integer,
    LargeBinary,
    SmallInteger,
    String,
    Text,
    UniqueConstraint,
)
from sqlalchemy.orm import DeclarativeBase, Mapped, mapped_column

JOB_STATUSES = ("queued", "running", "done", "failed", "cancelled")
BATCH_STATUSES = ("pending", "running", "done", "failed", "cancelled")
ASSEMBLY_STATUSES = ("queued", "waiting_for_grains", "running", "done", "failed", "cancelled")
#: Statuses after which a job, a batch or an assembly never changes again.
FINAL_STATUSES = ("done", "failed", "cancelled")


def new_id() -> str:
    """A fresh row id: a UUID4 as 36-character text."""
    return str(uuid.uuid4())


_ROW_ID = re.compile(r"[0-9a-f]{8}-[0-9a-f]{4}-[0-9a-f]{4}-[0-9a-f]{4}-[0-9a-f]{12}")


def is_row_id(text: object) -> bool:
    """True for text shaped like new_id() (lower-case hyphenated UUID): worth looking up."""
    return isinstance(text, str) and _ROW_ID.fullmatch(text) is not None


def utcnow() -> datetime:
    return datetime.now(timezone.utc)


class Base(DeclarativeBase):
    pass


class Job(Base):
    """A generation job: N grains of one model, split into batches of at most 128."""

    __tablename__ = "jobs"

    id: Mapped[str] = mapped_column(String(36), primary_key=True, default=new_id)
    kind: Mapped[str] = mapped_column(String(32), default="generation")
    status: Mapped[str] = mapped_column(String(16), default="queued", index=True)
    params: Mapped[dict] = mapped_column(JSON, default=dict)
    model_version: Mapped[str] = mapped_column(String(128))
    n_requested: Mapped[int] = mapped_column(Integer)
    n_done: Mapped[int] = mapped_column(Integer, default=0)
    n_batches: Mapped[int] = mapped_column(Integer)
    batches_done: Mapped[int] = mapped_column(Integer, default=0)
    batches_failed: Mapped[int] = mapped_column(Integer, default=0)
    progress: Mapped[float] = mapped_column(Float, default=0.0)
    error: Mapped[str | None] = mapped_column(Text, nullable=True)
    created_at: Mapped[datetime] = mapped_column(DateTime(timezone=True), default=utcnow)
    started_at: Mapped[datetime | None] = mapped_column(DateTime(timezone=True), nullable=True)
    finished_at: Mapped[datetime | None] = mapped_column(DateTime(timezone=True), nullable=True)


class JobBatch(Base):
    """One batch task of a job: its grains are inserted in one transaction, once."""

    __tablename__ = "job_batches"

    job_id: Mapped[str] = mapped_column(ForeignKey("jobs.id", ondelete="CASCADE"), primary_key=True)
    batch_index: Mapped[int] = mapped_column(Integer, primary_key=True)
    n: Mapped[int] = mapped_column(Integer)
    seed: Mapped[int] = mapped_column(BigInteger)
    status: Mapped[str] = mapped_column(String(16), default="pending")
    attempts: Mapped[int] = mapped_column(Integer, default=0)
    error: Mapped[str | None] = mapped_column(Text, nullable=True)
    worker: Mapped[str | None] = mapped_column(String(255), nullable=True)
    started_at: Mapped[datetime | None] = mapped_column(DateTime(timezone=True), nullable=True)
    finished_at: Mapped[datetime | None] = mapped_column(DateTime(timezone=True), nullable=True)
    #: Seconds the batch spent per stage (sample, decode, mesh, measure, encode, insert), set when done.
    timings: Mapped[dict | None] = mapped_column(JSON, nullable=True)
    #: A targeted batch (a box): grains sampled, and how many of them fell inside the box (None: untargeted).
    sampled: Mapped[int | None] = mapped_column(Integer, nullable=True)
    hits: Mapped[int | None] = mapped_column(Integer, nullable=True)

    __table_args__ = (Index("ix_job_batches_status", "status"),)


#: Sample buckets of the grains: a grain's bucket comes from its random id, so the grains of buckets
#: 0..k-1 are a uniform random sample of k / SAMPLE_BUCKETS of any filtered set (queries.filtered_stats).
SAMPLE_BUCKETS = 1024


def sample_bucket(grain_id: str) -> int:
    """The sample bucket of a grain id (its first four hex digits, modulo SAMPLE_BUCKETS)."""
    return int(grain_id[:4], 16) % SAMPLE_BUCKETS


#: The measures GET /stats reads besides D (queries.measures, queries.exact_statement): the covering
#: indexes carry them, so that the statistics never read the table (a test keeps the two equal).
COVERED = ("c", "f", "e", "flatness", "elongation", "sphericity", "convexity")


class Grain(Base):
    """One catalogued grain: its measures and its mesh (sandgen.catalog.storage encodings, mm)."""

    __tablename__ = "grains"

    id: Mapped[str] = mapped_column(String(36), primary_key=True, default=new_id)
    model_version: Mapped[str] = mapped_column(String(128))
    #: The registry name of the model that made the grain (its directory's name, e.g. f50-cpu); null for
    #: grains stored before names were kept. Removing a model from the registry leaves its grains.
    model_name: Mapped[str | None] = mapped_column(String(128), nullable=True)
    job_id: Mapped[str | None] = mapped_column(ForeignKey("jobs.id", ondelete="SET NULL"), nullable=True)
    batch_index: Mapped[int] = mapped_column(Integer)
    sample_index: Mapped[int] = mapped_column(Integer)
    seed: Mapped[int] = mapped_column(BigInteger)
    d: Mapped[float] = mapped_column(Float)
    c: Mapped[float] = mapped_column(Float)
    f: Mapped[float] = mapped_column(Float)
    e: Mapped[float] = mapped_column(Float)
    volume: Mapped[float] = mapped_column(Float)
    area: Mapped[float] = mapped_column(Float)
    watertight: Mapped[bool] = mapped_column(Boolean)
    n_vertices: Mapped[int] = mapped_column(Integer)
    # Sand Atlas descriptors (sandgen.geometry.metrics); null for grains catalogued before they were
    # measured and where a degenerate mesh leaves them undefined.
    flatness: Mapped[float | None] = mapped_column(Float, nullable=True)
    elongation: Mapped[float | None] = mapped_column(Float, nullable=True)
    sphericity: Mapped[float | None] = mapped_column(Float, nullable=True)
    convexity: Mapped[float | None] = mapped_column(Float, nullable=True)
    mesh: Mapped[bytes] = mapped_column(LargeBinary, deferred=True)
    created_at: Mapped[datetime] = mapped_column(DateTime(timezone=True), default=utcnow)
    # from the id on every insert path (the ORM computes it when a row does not give it)
    sample_bucket: Mapped[int] = mapped_column(
        SmallInteger, default=lambda ctx: sample_bucket(ctx.get_current_parameters()["id"]), server_default="0")

    __table_args__ = (
        UniqueConstraint("job_id", "batch_index", "sample_index", name="uq_grains_job_batch_sample"),
        # D range + C/F/E region: an index on D carrying every column GET /stats reads (covering on
        # PostgreSQL: the statistics are index-only), with the id for keyset pagination in D order.
        Index("ix_grains_d", "d", "id", postgresql_include=list(COVERED)),
        Index("ix_grains_model_d", "model_version", "d", "id"),
        Index("ix_grains_c", "c"),
        Index("ix_grains_convexity", "convexity"),
        # Sampled statistics of large matches read buckets 0..k-1 of a D range without the heap.
        Index("ix_grains_sample_d", "sample_bucket", "d", postgresql_include=list(COVERED)),
        # The same two for the grains of one model (`model=`).
        Index("ix_grains_model_name_d", "model_name", "d", "id", postgresql_include=list(COVERED)),
        Index("ix_grains_model_name_sample_d", "model_name", "sample_bucket", "d", postgresql_include=list(COVERED)),
    )


class Assembly(Base):
    """A granular assembly request (deposition in Blender, owned by sandgen.assembly)."""

    __tablename__ = "assemblies"

    id: Mapped[str] = mapped_column(String(36), primary_key=True, default=new_id)
    status: Mapped[str] = mapped_column(String(24), default="queued", index=True)
    progress: Mapped[float] = mapped_column(Float, default=0.0)
    params: Mapped[dict] = mapped_column(JSON, default=dict)
    metrics: Mapped[dict | None] = mapped_column(JSON, nullable=True)
    bundle_path: Mapped[str | None] = mapped_column(String(1024), nullable=True)
    error: Mapped[str | None] = mapped_column(Text, nullable=True)
    generation_job_id: Mapped[str | None] = mapped_column(
        ForeignKey("jobs.id", ondelete="SET NULL"), nullable=True, index=True
    )
    attempts: Mapped[int] = mapped_column(Integer, default=0)
    created_at: Mapped[datetime] = mapped_column(DateTime(timezone=True), default=utcnow)
    updated_at: Mapped[datetime] = mapped_column(DateTime(timezone=True), default=utcnow, onupdate=utcnow)


# Access control: API keys, the key that queued each generation job or assembly, idempotency keys.
# A key is shown once, at creation; the catalog keeps only its public prefix (for lookup and listing),
# a per-key random salt and the HMAC-SHA256 of the key under that salt (see sandgen.security.tokens).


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


class AssemblyOwner(Base):
    """Which key queued an assembly (its deficit generation jobs are that key's too)."""

    __tablename__ = "assembly_owners"

    assembly_id: Mapped[str] = mapped_column(ForeignKey("assemblies.id", ondelete="CASCADE"), primary_key=True)
    api_key_id: Mapped[str] = mapped_column(ForeignKey("api_keys.id", ondelete="CASCADE"), index=True)


class IdempotencyKey(Base):
    """The first answer to a request sent with an `Idempotency-Key` header, per API key, for 24 h."""

    __tablename__ = "idempotency_keys"

    #: The API key's id, or "-" for requests made without keys (keys not required).
    owner: Mapped[str] = mapped_column(String(36), primary_key=True)
    key: Mapped[str] = mapped_column(String(255), primary_key=True)
    #: SHA-256 of the route and the request's canonical JSON: another body under the same key is refused.
    fingerprint: Mapped[str] = mapped_column(String(64))
    status_code: Mapped[int] = mapped_column(Integer)
    response: Mapped[dict] = mapped_column(JSON)
    created_at: Mapped[datetime] = mapped_column(DateTime(timezone=True), default=utcnow, index=True)


class GrainClump(Base):
    """A grain's multi-sphere clump at one accuracy and voxel resolution (sandgen.dem.clumps), kept
    beside its mesh so that every assembly reusing the grain reads it instead of computing it again.
    `spheres`: little-endian float64 rows x, y, z, r (mm, the frame of the stored mesh); `errors`:
    the clump's errors against the mesh (clump_errors)."""

    __tablename__ = "grain_clumps"

    grain_id: Mapped[str] = mapped_column(ForeignKey("grains.id", ondelete="CASCADE"), primary_key=True)
    #: accuracy x 1000, rounded (an exact key for a float setting)
    accuracy_milli: Mapped[int] = mapped_column(Integer, primary_key=True)
    resolution: Mapped[int] = mapped_column(Integer, primary_key=True)
    n_spheres: Mapped[int] = mapped_column(Integer)
    spheres: Mapped[bytes] = mapped_column(LargeBinary)
    errors: Mapped[dict] = mapped_column(JSON, default=dict)
    created_at: Mapped[datetime] = mapped_column(DateTime(timezone=True), default=utcnow)
