"""Service-mode reconciler: re-send the batches the catalog shows unfinished that nothing will run.

The catalog is the source of truth; the broker can lose work: a Redis restarted without persistence
drops its queues, and a worker killed outright leaves its message unacknowledged for the visibility
timeout (an hour). Every `SANDGEN_RECONCILE_S` seconds one worker of the cluster (a Redis lock)
compares the catalog's pending and running batches of unfinished jobs with what the broker queue
holds and what the live workers hold (active, reserved, scheduled). A batch found orphaned in two
passes in a row is sent again. Re-sending is safe: a batch's grains are inserted once
(services.worker.generation.run_batch is idempotent), so a late duplicate delivery writes nothing.

Every Celery worker runs the loop in a thread started on `worker_ready` (this module is among the
Celery app's included modules).
"""

from __future__ import annotations

import base64
import json
import logging
import threading
from dataclasses import dataclass, field

from sqlalchemy import select

from sandgen.catalog.db import session_scope
from sandgen.catalog.models import Job, JobBatch
from sandgen.config import Settings

log = logging.getLogger("sandgen.reconcile")

TASK = "sandgen.generate_batch"
LOCK_KEY = "sandgen:reconcile:lock"
SUSPECTS_KEY = "sandgen:reconcile:suspects"
INSPECT_TIMEOUT_S = 1.0

BatchKey = tuple[str, int]


@dataclass
class PassResult:
    """One reconciler pass: batches unfinished in the catalog, orphaned now, and re-sent."""

    unfinished: int = 0
    orphaned: list[BatchKey] = field(default_factory=list)
    resent: list[BatchKey] = field(default_factory=list)
    workers_answering: int = 0


def _batch_of(args) -> BatchKey | None:
    if isinstance(args, str):  # argsrepr "['job', 3]"
        try:
            args = json.loads(args.replace("'", '"'))
        except ValueError:
            return None
    if isinstance(args, (list, tuple)) and len(args) == 2:
        return str(args[0]), int(args[1])
    return None


def queued_batches(redis_client, queue: str) -> set[BatchKey]:
    """(job_id, batch_index) of the generation tasks waiting in a kombu Redis queue (a list of JSON messages)."""
    found: set[BatchKey] = set()
    for raw in redis_client.lrange(queue, 0, -1):
        try:
            message = json.loads(raw)
            if message.get("headers", {}).get("task") != TASK:
                continue
            body = message["body"]
            if message.get("properties", {}).get("body_encoding") == "base64":
                body = base64.b64decode(body)
            key = _batch_of(json.loads(body)[0])
        except (ValueError, KeyError, TypeError, IndexError):
            continue
        if key is not None:
            found.add(key)
    return found


def held_batches(celery_app, timeout: float = INSPECT_TIMEOUT_S) -> tuple[set[BatchKey], int]:
    """Batches the live workers hold (active, reserved, scheduled), and how many workers answered."""
    inspect = celery_app.control.inspect(timeout=timeout)
    held: set[BatchKey] = set()
    workers: set[str] = set()
    for method in (inspect.active, inspect.reserved, inspect.scheduled):
        for worker, tasks in (method() or {}).items():
            workers.add(worker)
            for task in tasks or []:
                request = task.get("request", task)  # scheduled entries wrap the request
                if request.get("name") == TASK:
                    key = _batch_of(request.get("args"))
                    if key is not None:
                        held.add(key)
    return held, len(workers)


def unfinished_batches(settings: Settings) -> set[BatchKey]:
    """Pending and running batches of queued or running jobs, from the catalog."""
    with session_scope(settings) as s:
        rows = s.execute(
            select(JobBatch.job_id, JobBatch.batch_index).join(Job, Job.id == JobBatch.job_id)
            .where(JobBatch.status.in_(("pending", "running")), Job.status.in_(("queued", "running")))
        ).all()
    return {(r.job_id, r.batch_index) for r in rows}


def reconcile_once(settings: Settings, celery_app, redis_client) -> PassResult:
    """One pass: find orphaned batches, re-send those already suspected by the previous pass.

    Suspects live in Redis (with a TTL of three intervals), so passes run by different workers agree.
    """
    result = PassResult()
    unfinished = unfinished_batches(settings)
    result.unfinished = len(unfinished)
    held, result.workers_answering = held_batches(celery_app)
    queued = queued_batches(redis_client, settings.sandgen_generation_queue)
    orphaned = unfinished - held - queued
    result.orphaned = sorted(orphaned)
    previous = {_batch_of(json.loads(m)) for m in redis_client.smembers(SUSPECTS_KEY)}
    pipe = redis_client.pipeline()
    pipe.delete(SUSPECTS_KEY)
    if orphaned:
        pipe.sadd(SUSPECTS_KEY, *[json.dumps(list(k)) for k in orphaned])
        pipe.pexpire(SUSPECTS_KEY, int(3000 * settings.sandgen_reconcile_s) + 5000)
    pipe.execute()
    for job_id, index in sorted(orphaned & previous):
        celery_app.send_task(TASK, args=[job_id, index], queue=settings.sandgen_generation_queue)
        result.resent.append((job_id, index))
    if result.resent:
        log.warning("re-sent %d orphaned batches: %s", len(result.resent), result.resent[:10])
    return result


class Reconciler:
    """The loop of one worker process: a pass every interval when this worker wins the cluster lock."""

    def __init__(self, settings: Settings, celery_app):
        import redis

        self.settings, self.app = settings, celery_app
        self.redis = redis.Redis.from_url(settings.celery_broker_url, socket_timeout=5, socket_connect_timeout=5)
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self.passes = 0

    def _turn(self) -> bool:
        """True when this worker takes the lock for the current interval."""
        ms = int(self.settings.sandgen_reconcile_s * 1000 * 0.9)
        return bool(self.redis.set(LOCK_KEY, "1", nx=True, px=max(ms, 100)))

    def run(self) -> None:
        while not self._stop.wait(self.settings.sandgen_reconcile_s):
            try:
                if self._turn():
                    reconcile_once(self.settings, self.app, self.redis)
                    self.passes += 1
            except Exception as exc:  # broker or catalog away: try again next interval
                log.warning("reconciler pass skipped: %s: %s", type(exc).__name__, exc)

    def start(self) -> "Reconciler":
        self._thread = threading.Thread(target=self.run, name="sandgen-reconciler", daemon=True)
        self._thread.start()
        return self

    def stop(self) -> None:
        self._stop.set()


def _start_on_worker_ready(sender=None, **_) -> None:
    settings = Settings()
    if settings.embedded:
        return
    app = getattr(sender, "app", None)
    if app is None:
        from services.worker.celery_app import app
    Reconciler(settings, app).start()


def connect_signals() -> None:
    """Start a reconciler in every Celery worker once it is ready."""
    from celery.signals import worker_ready

    worker_ready.connect(_start_on_worker_ready, weak=False, dispatch_uid="sandgen-reconciler")


connect_signals()
