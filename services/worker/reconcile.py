"""Service-mode reconciler: re-send the work the catalog shows unfinished that nothing will run.

The catalog is the source of truth; the broker can lose work: a Redis restarted without persistence
drops its queues, and a worker killed outright leaves its message unacknowledged for the visibility
timeout (an hour). Every `SANDGEN_RECONCILE_S` seconds one worker of the cluster (a Redis lock)
compares the catalog's unfinished work (pending and running batches of unfinished jobs; assemblies
queued, released by their generation job, or lost mid-pour) with what the broker queues hold and
what the live workers hold (active, reserved, scheduled). Work found orphaned in two passes in a row
is sent again. Re-sending is safe: a batch's grains are inserted once (run_batch is idempotent) and
run_assembly skips an assembly that is done or being poured, so a late duplicate writes nothing.

Every Celery worker runs the loop in a thread started on `worker_ready` (this module is among the
Celery app's included modules).
"""

from __future__ import annotations

import base64
import json
import logging
import threading
from dataclasses import dataclass, field
from datetime import timedelta

from sqlalchemy import select

from sandgen.catalog.db import session_scope
from sandgen.catalog.models import FINAL_STATUSES, Job, JobBatch
from sandgen.config import Settings

log = logging.getLogger("sandgen.reconcile")

GENERATE = "sandgen.generate_batch"
DEPOSIT = "sandgen.deposit_assembly"
LOCK_KEY = "sandgen:reconcile:lock"
SUSPECTS_KEY = "sandgen:reconcile:suspects"
INSPECT_TIMEOUT_S = 1.0

#: A unit of work: ("sandgen.generate_batch", job_id, batch_index) or ("sandgen.deposit_assembly", assembly_id).
WorkKey = tuple


@dataclass
class PassResult:
    """One reconciler pass: work unfinished in the catalog, orphaned now, and re-sent."""

    unfinished: int = 0
    orphaned: list[WorkKey] = field(default_factory=list)
    resent: list[WorkKey] = field(default_factory=list)
    workers_answering: int = 0


def _work_of(task: str | None, args) -> WorkKey | None:
    """The work key of a task's name and arguments (a list, or Celery's argsrepr string)."""
    if isinstance(args, str):  # argsrepr "['job', 3]"
        try:
            args = json.loads(args.replace("'", '"'))
        except ValueError:
            return None
    if not isinstance(args, (list, tuple)):
        return None
    if task == GENERATE and len(args) == 2:
        return (GENERATE, str(args[0]), int(args[1]))
    if task == DEPOSIT and len(args) == 1:
        return (DEPOSIT, str(args[0]))
    return None


def queued_work(redis_client, queue: str) -> set[WorkKey]:
    """Work keys of the sandgen tasks waiting in a kombu Redis queue (a list of JSON messages)."""
    found: set[WorkKey] = set()
    for raw in redis_client.lrange(queue, 0, -1):
        try:
            message = json.loads(raw)
            body = message["body"]
            if message.get("properties", {}).get("body_encoding") == "base64":
                body = base64.b64decode(body)
            key = _work_of(message.get("headers", {}).get("task"), json.loads(body)[0])
        except (ValueError, KeyError, TypeError, IndexError):
            continue
        if key is not None:
            found.add(key)
    return found


def held_work(celery_app, timeout: float = INSPECT_TIMEOUT_S) -> tuple[set[WorkKey], int]:
    """Work the live workers hold (active, reserved, scheduled), and how many workers answered.

    A ping finds the live workers (it waits out the timeout); the three questions then end as soon as
    each of them has answered, so a pass costs about one timeout instead of three."""
    answering = len(celery_app.control.ping(timeout=timeout) or [])
    if not answering:
        return set(), 0
    inspect = celery_app.control.inspect(timeout=timeout, limit=answering)
    held: set[WorkKey] = set()
    workers: set[str] = set()
    for method in (inspect.active, inspect.reserved, inspect.scheduled):
        for worker, tasks in (method() or {}).items():
            workers.add(worker)
            for task in tasks or []:
                request = task.get("request", task)  # scheduled entries wrap the request
                key = _work_of(request.get("name"), request.get("args"))
                if key is not None:
                    held.add(key)
    return held, len(workers)


def unfinished_work(settings: Settings) -> set[WorkKey]:
    """From the catalog: pending and running batches of queued or running jobs; assemblies queued,
    waiting for a job that has finished, or running without an update for STALE_RUNNING_S (lost)."""
    from services.worker.assembly_job import STALE_RUNNING_S
    from sandgen.catalog.models import Assembly, utcnow

    with session_scope(settings) as s:
        batches = s.execute(
            select(JobBatch.job_id, JobBatch.batch_index).join(Job, Job.id == JobBatch.job_id)
            .where(JobBatch.status.in_(("pending", "running")), Job.status.in_(("queued", "running")))
        ).all()
        released = select(Assembly.id).join(Job, Job.id == Assembly.generation_job_id).where(
            Assembly.status == "waiting_for_grains", Job.status.in_(FINAL_STATUSES))
        lost = select(Assembly.id).where(Assembly.status == "running",
                                         Assembly.updated_at < utcnow() - timedelta(seconds=STALE_RUNNING_S))
        queued = select(Assembly.id).where(Assembly.status == "queued")
        assemblies = s.execute(queued.union(released, lost)).scalars().all()
    return {(GENERATE, r.job_id, r.batch_index) for r in batches} | {(DEPOSIT, a) for a in assemblies}


def reconcile_once(settings: Settings, celery_app, redis_client) -> PassResult:
    """One pass: find orphaned work, re-send what the previous pass already found orphaned.

    Suspects live in Redis (with a TTL of three intervals), so passes run by different workers agree.
    """
    result = PassResult()
    unfinished = unfinished_work(settings)
    result.unfinished = len(unfinished)
    held, result.workers_answering = held_work(celery_app)
    queues = {GENERATE: settings.sandgen_generation_queue, DEPOSIT: settings.sandgen_deposition_queue}
    queued = set().union(*(queued_work(redis_client, q) for q in set(queues.values())))
    orphaned = unfinished - held - queued
    result.orphaned = sorted(orphaned)
    previous = {tuple(json.loads(m)) for m in redis_client.smembers(SUSPECTS_KEY)}
    pipe = redis_client.pipeline()
    pipe.delete(SUSPECTS_KEY)
    if orphaned:
        pipe.sadd(SUSPECTS_KEY, *[json.dumps(list(k)) for k in orphaned])
        pipe.pexpire(SUSPECTS_KEY, int(3000 * settings.sandgen_reconcile_s) + 5000)
    pipe.execute()
    for key in sorted(orphaned & previous):
        celery_app.send_task(key[0], args=list(key[1:]), queue=queues[key[0]])
        result.resent.append(key)
    if result.resent:
        log.warning("re-sent %d orphaned tasks: %s", len(result.resent), result.resent[:10])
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
