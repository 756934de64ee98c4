"""Write side of generation work: jobs, their batches, and the one-transaction insert of a batch."""

from __future__ import annotations

import math
from dataclasses import dataclass
from datetime import timedelta

from sqlalchemy import func, insert, select, update
from sqlalchemy.exc import IntegrityError
from sqlalchemy.orm import Session

from sandgen.catalog.models import FINAL_STATUSES, Assembly, Grain, Job, JobBatch, new_id, sample_bucket, utcnow
from sandgen.catalog.storage import encode_mesh
from sandgen.geometry.stats import DESCRIPTOR_KEYS

#: Grain columns filled from a grain's metrics: column -> grain_metrics key (one entry per descriptor).
#: The Sand Atlas descriptors are nullable: NULL where a grain has none (a mesh with no defined hull).
METRIC_COLUMNS = {"d": "D", "c": "C", "f": "F", "e": "E", "volume": "volume", "area": "area",
                  "watertight": "watertight", "n_vertices": "n_vertices", **{k: k for k in DESCRIPTOR_KEYS}}
#: Statuses of a job that has ended before all its batches ran: none of its batches starts or stores
#: grains any more (a running one stops at its next check, services.worker.generation).
ENDED = ("cancelled", "failed")
#: Every column a stored grain row carries, in COPY order.
ROW_COLUMNS = ("id", "model_version", "job_id", "batch_index", "sample_index", "seed", *METRIC_COLUMNS,
               "mesh", "created_at", "sample_bucket", "model_name")


@dataclass(frozen=True)
class GrainRecord:
    """One measured grain ready for the catalog (mesh in mm)."""

    sample_index: int
    vertices: object  # (n, 3) float
    faces: object  # (m, 3) int
    metrics: dict  # grain_metrics keys: D C F E volume area watertight n_vertices and the Sand Atlas descriptors


def batch_sizes(n: int, batch_size: int) -> list[int]:
    """Split n grains into batches of at most batch_size: [128, 128, 44] for (300, 128)."""
    full, rest = divmod(n, batch_size)
    return [batch_size] * full + ([rest] if rest else [])


def create_generation_job(
    session: Session, n: int, params: dict, model_version: str, batch_size: int, batch_seeds: list[int]
) -> Job:
    """Insert a queued job and its pending batches (flushed, not committed).

    Parameters
    ----------
    n : grains; params : the request as stored (seed, steps, sampler, backend, model);
    batch_seeds : one seed per batch (len == number of batches).
    """
    sizes = batch_sizes(n, batch_size)
    if len(batch_seeds) != len(sizes):
        raise ValueError(f"{len(sizes)} batches but {len(batch_seeds)} seeds")
    job = Job(kind="generation", status="queued", params=params, model_version=model_version,
              n_requested=n, n_done=0, n_batches=len(sizes), batches_done=0, batches_failed=0, progress=0.0)
    session.add(job)
    session.flush()
    session.add_all(
        JobBatch(job_id=job.id, batch_index=i, n=size, seed=seed, status="pending", attempts=0)
        for i, (size, seed) in enumerate(zip(sizes, batch_seeds))
    )
    session.flush()
    return job


def _lock_job(session: Session, job_id: str) -> Job | None:
    """The job row, locked for update (serialises batch completions of one job on PostgreSQL)."""
    return session.execute(select(Job).where(Job.id == job_id).with_for_update()).scalar_one_or_none()


def start_batch(session: Session, job_id: str, batch_index: int, worker: str) -> JobBatch | None:
    """Mark a batch running (attempts + 1) and its job running; None when the batch has already
    finished (done, failed for good, or cancelled) or its job has ended (ENDED: the batch is cancelled).

    Raises
    ------
    LookupError when the job or batch does not exist.
    """
    job = _lock_job(session, job_id)
    batch = session.get(JobBatch, (job_id, batch_index))
    if job is None or batch is None:
        raise LookupError(f"no batch {batch_index} of job {job_id}")
    if batch.status in FINAL_STATUSES:
        return None
    if job.status in ENDED:  # a batch requeued or redelivered after its job was cancelled or failed
        batch.status, batch.finished_at = "cancelled", utcnow()
        return None
    now = utcnow()
    batch.status, batch.attempts, batch.worker, batch.started_at, batch.error = (
        "running", batch.attempts + 1, worker, now, None)
    if job.status == "queued":
        job.status, job.started_at = "running", now
    return batch


def _refresh_job(session: Session, job: Job) -> None:
    """Recompute a job's counts and status from its batches."""
    session.flush()
    rows = session.execute(
        select(JobBatch.status, func.count(), func.coalesce(func.sum(JobBatch.n), 0))
        .where(JobBatch.job_id == job.id).group_by(JobBatch.status)
    ).all()
    by = {status: (count, grains) for status, count, grains in rows}
    job.batches_done = by.get("done", (0, 0))[0]
    job.batches_failed = by.get("failed", (0, 0))[0]
    job.n_done = int(session.execute(select(func.count()).select_from(Grain).where(Grain.job_id == job.id)).scalar_one())
    job.progress = job.n_done / job.n_requested if job.n_requested else 1.0
    if job.status in ENDED:  # final: what its batches still do changes only the counts
        return
    if job.status == "queued" and job.batches_done + job.batches_failed > 0:
        job.status, job.started_at = "running", job.started_at or utcnow()
    if job.batches_done == job.n_batches:
        job.status, job.finished_at = "done", utcnow()
    elif job.batches_done + job.batches_failed == job.n_batches:
        job.status, job.finished_at = "failed", utcnow()


def encode_meshes(grains: list[GrainRecord]) -> list[bytes]:
    """The stored bytes of each grain's mesh (sandgen.catalog.storage.encode_mesh)."""
    return [encode_mesh(g.vertices, g.faces) for g in grains]


def metric_type(column: str) -> type:
    """The Python type of a METRIC_COLUMNS column (float, int or bool)."""
    return Grain.__table__.c[column].type.python_type


def metric_values(metrics: dict) -> tuple:
    """A grain's METRIC_COLUMNS values, typed as their columns (a missing or undefined descriptor is None)."""
    out = []
    for col, key in METRIC_COLUMNS.items():
        value = metrics.get(key)
        if col in DESCRIPTOR_KEYS:
            out.append(float(value) if value is not None and math.isfinite(value) else None)
        else:
            out.append(metric_type(col)(value))
    return tuple(out)


def grain_row(grain_id: str, model_version: str, job_id: str | None, batch_index: int, sample_index: int,
              seed: int, metrics: tuple, mesh: bytes, created_at, model_name: str | None = None) -> tuple:
    """One row in ROW_COLUMNS order (metrics: metric_values; model_name: the registry name of the model)."""
    return (grain_id, model_version, job_id, batch_index, sample_index, seed, *metrics, mesh, created_at,
            sample_bucket(grain_id), model_name)


def insert_rows(session: Session, rows: list[tuple]) -> None:
    """Insert grain rows (ROW_COLUMNS tuples) in the session's transaction: COPY on PostgreSQL,
    one multi-row INSERT elsewhere (nothing for no rows).

    Raises
    ------
    IntegrityError when a row breaks a constraint (the (job, batch, sample) uniqueness included).
    """
    if not rows:  # an empty executemany would insert one row of defaults
        return
    conn = session.connection()
    if conn.dialect.name != "postgresql":
        session.execute(insert(Grain), [dict(zip(ROW_COLUMNS, r)) for r in rows])
        return
    import psycopg

    sql = f"COPY grains ({', '.join(ROW_COLUMNS)}) FROM STDIN"
    try:
        with conn.connection.driver_connection.cursor() as cur, cur.copy(sql) as copy:
            for row in rows:
                copy.write_row(row)
    except psycopg.errors.IntegrityError as exc:  # raised by the driver: give it SQLAlchemy's type
        raise IntegrityError(sql, None, exc) from exc


def complete_batch(session: Session, job_id: str, batch_index: int, grains: list[GrainRecord],
                   meshes: list[bytes] | None = None, sampled: int | None = None, hits: int | None = None,
                   shortfall: str | None = None, model_name: str | None = None) -> bool:
    """Insert a batch's grains and mark it done, in the caller's transaction; idempotent.

    Parameters
    ----------
    meshes : the grains' stored mesh bytes when already encoded (encode_meshes), else encoded here;
    model_name : the registry name of the model that generated them (its directory's name), stored with
    each grain;
    sampled, hits : a targeted batch's grains sampled and grains inside its box;
    shortfall : why a targeted batch has fewer grains than asked (its attempt cap): its grains are
    stored all the same, the batch fails for good with this error (a deterministic outcome, no retry)
    and so does its job: its other batches are cancelled (end_job).

    Returns
    -------
    True when the grains were inserted, False when the batch was already done or failed for good, or
    its job has ended (cancelled or failed: nothing is stored after that, the batch is cancelled).
    """
    job = _lock_job(session, job_id)
    batch = session.get(JobBatch, (job_id, batch_index))
    if job is None or batch is None:
        raise LookupError(f"no batch {batch_index} of job {job_id}")
    if batch.status in FINAL_STATUSES:
        return False
    if job.status in ENDED:
        stop_batch(session, job, batch, sampled, hits)
        return False
    meshes = encode_meshes(grains) if meshes is None else meshes
    now = utcnow()
    insert_rows(session, [grain_row(new_id(), job.model_version, job_id, batch_index, g.sample_index, batch.seed,
                                    metric_values(g.metrics), mesh, now, model_name)
                          for g, mesh in zip(grains, meshes, strict=True)])
    batch.sampled, batch.hits, batch.finished_at = sampled, hits, now
    if shortfall is None:
        batch.status, batch.error = "done", None
    else:
        _fail_for_good(job, batch, shortfall)
        end_job(session, job, "failed", now)
    _refresh_job(session, job)
    return True


def stop_batch(session: Session, job: Job, batch: JobBatch, sampled: int | None, hits: int | None) -> None:
    """Record a batch of an ended job that stopped unfinished: cancelled, with the grains it sampled
    (its work counts against its key's hourly budget, sandgen.security.quota); nothing stored."""
    batch.status, batch.finished_at = "cancelled", utcnow()
    batch.sampled, batch.hits = sampled, hits
    _refresh_job(session, job)


def stop_running_batch(session: Session, job_id: str, batch_index: int, sampled: int | None,
                       hits: int | None) -> None:
    """stop_batch by ids, when the batch is still running (a worker saw its job end)."""
    job = _lock_job(session, job_id)
    batch = session.get(JobBatch, (job_id, batch_index))
    if job is not None and batch is not None and batch.status == "running":
        stop_batch(session, job, batch, sampled, hits)


def end_job(session: Session, job: Job, status: str, now=None) -> None:
    """End a job before all its batches ran (`cancelled` or `failed`): its pending batches are cancelled,
    and its running ones stop at their next check and store nothing (caller's transaction)."""
    if status not in ENDED:
        raise ValueError(f"a job ends {' or '.join(ENDED)}, not {status!r}")
    now = now or utcnow()
    session.execute(update(JobBatch).where(JobBatch.job_id == job.id, JobBatch.status == "pending")
                    .values(status="cancelled", finished_at=now))
    job.status, job.finished_at = status, now


def targeted_counts(session: Session, job_id: str) -> tuple[int, int]:
    """(grains sampled, grains inside the box) summed over a targeted job's finished batches (done or
    failed: a batch stopped by its job's end adds nothing to them)."""
    sampled, hits = session.execute(
        select(func.coalesce(func.sum(JobBatch.sampled), 0), func.coalesce(func.sum(JobBatch.hits), 0))
        .where(JobBatch.job_id == job_id, JobBatch.status.in_(("done", "failed")))).one()
    return int(sampled), int(hits)


def record_timings(session: Session, job_id: str, batch_index: int, timings: dict) -> None:
    """Store a finished batch's stage times (seconds by stage name)."""
    session.execute(update(JobBatch).where(JobBatch.job_id == job_id, JobBatch.batch_index == batch_index)
                    .values(timings={k: round(float(v), 6) for k, v in timings.items()}))


def fail_batch(session: Session, job_id: str, batch_index: int, error: str, final: bool) -> None:
    """Record a batch error; `final` marks it failed for good (no retry left), else pending again."""
    job = _lock_job(session, job_id)
    batch = session.get(JobBatch, (job_id, batch_index))
    if job is None or batch is None or batch.status in FINAL_STATUSES:
        return
    if job.status in ENDED:
        batch.status, batch.error, batch.finished_at = "cancelled", error[:4000], utcnow()
        _refresh_job(session, job)
        return
    if final:
        _fail_for_good(job, batch, error)
    else:
        batch.status, batch.error = "pending", error[:4000]
    _refresh_job(session, job)


def _fail_for_good(job: Job, batch: JobBatch, error: str) -> None:
    """Mark a batch failed (never run again) and give its job the error (a cancelled job keeps its own)."""
    batch.status, batch.error = "failed", error[:4000]
    if job.status != "cancelled":
        job.error = f"batch {batch.batch_index}: {error}"[:4000]


def insert_is_duplicate(exc: IntegrityError) -> bool:
    """True when an IntegrityError is the (job, batch, sample) uniqueness: the batch is already stored."""
    text = str(getattr(exc, "orig", exc))
    return "uq_grains_job_batch_sample" in text or "UNIQUE constraint failed: grains.job_id" in text


def next_pending_batch(session: Session) -> tuple[str, int] | None:
    """(job_id, batch_index) of the oldest pending batch (claim it with start_batch), or None."""
    row = session.execute(
        select(JobBatch.job_id, JobBatch.batch_index).join(Job, Job.id == JobBatch.job_id)
        .where(JobBatch.status == "pending").order_by(Job.created_at, JobBatch.batch_index).limit(1)
    ).first()
    return (row.job_id, row.batch_index) if row else None


def requeue_stale(session: Session, older_than_s: float | None = None) -> list[tuple[str, int]]:
    """Put running batches back to pending (all of them, or those started more than older_than_s ago).

    Used when a worker died holding them: the database, not the broker, knows what is unfinished.
    Returns the (job_id, batch_index) pairs requeued.
    """
    stmt = select(JobBatch).where(JobBatch.status == "running")
    if older_than_s is not None:
        stmt = stmt.where(JobBatch.started_at < utcnow() - timedelta(seconds=older_than_s))
    batches = session.execute(stmt).scalars().all()
    for b in batches:
        b.status = "pending"
    return [(b.job_id, b.batch_index) for b in batches]


def assemblies_ready(session: Session) -> list[str]:
    """Ids of assemblies to run: queued ones, and those waiting for a generation job that has finished
    (done: pour; failed or cancelled: the assembly fails with the job's reason)."""
    queued = select(Assembly.id).where(Assembly.status == "queued")
    waiting = (select(Assembly.id).join(Job, Job.id == Assembly.generation_job_id)
               .where(Assembly.status == "waiting_for_grains", Job.status.in_(FINAL_STATUSES)))
    return list(session.execute(queued.union(waiting)).scalars().all())


def assemblies_waiting_for(session: Session, job_id: str) -> list[str]:
    """Ids of assemblies waiting for the grains of one generation job."""
    return list(session.execute(select(Assembly.id).where(
        Assembly.status == "waiting_for_grains", Assembly.generation_job_id == job_id)).scalars().all())


def job_batches(session: Session, job_id: str) -> list[JobBatch]:
    """A job's batches in index order."""
    return list(session.execute(select(JobBatch).where(JobBatch.job_id == job_id)
                                .order_by(JobBatch.batch_index)).scalars().all())


def mark_job_failed(session: Session, job_id: str, error: str) -> None:
    """Fail a job and its unfinished batches (e.g. its model vanished)."""
    session.execute(update(JobBatch).where(JobBatch.job_id == job_id, JobBatch.status != "done")
                    .values(status="failed", error=error[:4000]))
    job = _lock_job(session, job_id)
    if job is not None:
        job.error = error[:4000]
        _refresh_job(session, job)


class NotCancellable(Exception):
    """A job or assembly that has already finished (done, failed or cancelled)."""


def cancel_job(session: Session, job_id: str, reason: str) -> Job:
    """Cancel an unfinished job: its pending batches are dropped and a running batch stops at its
    worker's next check, storing nothing (complete_batch refuses grains of an ended job); its work
    counts as queued until its worker has stopped it (sandgen.security.quota). In the caller's transaction.

    Raises
    ------
    LookupError when there is no such job; NotCancellable when it has finished.
    """
    job = _lock_job(session, job_id)
    if job is None:
        raise LookupError(f"no job {job_id}")
    if job.status in FINAL_STATUSES:
        raise NotCancellable(f"job {job_id} is {job.status}")
    end_job(session, job, "cancelled")
    job.error = reason[:4000]
    _refresh_job(session, job)
    return job


def cancel_assembly(session: Session, assembly_id: str, reason: str) -> Assembly:
    """Cancel an unfinished assembly and the unfinished generation job it waits for (caller's transaction).

    A pour already running finishes, but its result is not recorded (the assembly stays cancelled).

    Raises
    ------
    LookupError when there is no such assembly; NotCancellable when it has finished.
    """
    a = session.execute(select(Assembly).where(Assembly.id == assembly_id).with_for_update()).scalar_one_or_none()
    if a is None:
        raise LookupError(f"no assembly {assembly_id}")
    if a.status in FINAL_STATUSES:
        raise NotCancellable(f"assembly {assembly_id} is {a.status}")
    if a.generation_job_id is not None:
        try:
            cancel_job(session, a.generation_job_id, f"its assembly {assembly_id} was cancelled")
        except (LookupError, NotCancellable):
            pass
    a.status, a.error, a.updated_at = "cancelled", reason[:4000], utcnow()
    return a
