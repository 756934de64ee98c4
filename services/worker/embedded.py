"""The embedded worker: one spawned child process of the API that runs jobs from the catalog.

With no broker configured, `sandgen serve` starts it. The child polls the catalog for pending batches
and runnable assemblies and runs them on its own main thread (PyMeshLab aborts on other threads and
would take the server with it), keeping the loaded model between batches. A watchdog thread in the
parent restarts the child if it dies; batches it held are found `running` in the catalog and requeued.
"""

from __future__ import annotations

import logging
import multiprocessing as mp
import os
import signal
import threading
import time

from sandgen.config import Settings

log = logging.getLogger("sandgen.embedded")


def _run_next_batch(settings: Settings) -> bool:
    """Run the oldest pending batch, if any; True when one was found."""
    from sandgen.catalog import jobs
    from sandgen.catalog.db import session_scope
    from sandgen.catalog.models import JobBatch
    from services.worker import generation
    from services.worker.retry import RetryPolicy, handle_batch_failure

    policy = RetryPolicy.from_settings(settings)
    with session_scope(settings) as s:
        nxt = jobs.next_pending_batch(s)
        if nxt is None:
            return False
        job_id, index = nxt
        attempts = s.get(JobBatch, nxt).attempts
    if policy.exhausted(attempts):  # it took the worker down every time
        handle_batch_failure(settings, job_id, index,
                             RuntimeError(f"gave up after {attempts} attempts (worker process died)"), attempts)
        return True
    try:
        generation.run_batch(settings, job_id, index)
    except LookupError:
        pass
    except Exception as exc:  # recorded in the catalog; retried from the next poll after a backoff
        log.warning("batch %s/%d failed (attempt %d): %s", job_id, index, attempts + 1, exc)
        if not handle_batch_failure(settings, job_id, index, exc, attempts):
            time.sleep(policy.delay_s(attempts))
    return True


def _run_ready_assemblies(settings: Settings) -> bool:
    """Run every assembly that is queued or whose grains are ready; True when one ran."""
    from sandgen.catalog import jobs
    from sandgen.catalog.db import session_scope
    from sandgen.catalog.models import FINAL_STATUSES, Assembly, utcnow

    with session_scope(settings) as s:
        ready = jobs.assemblies_ready(s)
    for assembly_id in ready:
        from services.worker.assembly_job import run_assembly

        try:
            run_assembly(assembly_id, settings)
        except Exception as exc:  # never leave it runnable, or it would loop forever
            log.warning("assembly %s failed: %s", assembly_id, exc)
            with session_scope(settings) as s:
                a = s.get(Assembly, assembly_id)
                if a is not None and a.status not in FINAL_STATUSES:
                    a.status, a.error, a.updated_at = "failed", f"{type(exc).__name__}: {exc}"[:4000], utcnow()
    return bool(ready)


def child_main(settings_data: dict, wake, stop) -> None:
    """Entry point of the child: requeue what a dead predecessor held, then poll until stopped."""
    # A signal sent to the whole process group (Ctrl-C, SIGTERM) must not cut a batch short:
    # SIGINT is the parent's business, SIGTERM means "exit after this batch".
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, lambda *_: stop.set())
    parent = os.getppid()
    os.environ.setdefault("OMP_NUM_THREADS", str(settings_data.get("sandgen_threads", 1)))
    settings = Settings(**settings_data)
    from sandgen.catalog import jobs
    from sandgen.catalog.db import session_scope

    try:
        import torch

        torch.set_num_threads(settings.sandgen_threads)
    except ImportError:
        pass
    with session_scope(settings) as s:
        requeued = jobs.requeue_stale(s)
    if requeued:
        log.warning("requeued %d unfinished batches", len(requeued))
    while not stop.is_set() and os.getppid() == parent:
        busy = _run_next_batch(settings) or _run_ready_assemblies(settings)
        if not busy:
            wake.wait(settings.sandgen_poll_s)
            wake.clear()


class EmbeddedWorker:
    """Owner of the child process: start, wake, stop, and restart it when it dies."""

    def __init__(self, settings: Settings):
        self.settings = settings
        self._ctx = mp.get_context("spawn")
        self._wake = self._ctx.Event()
        self._stop = self._ctx.Event()
        self._proc: mp.process.BaseProcess | None = None
        self._watchdog: threading.Thread | None = None
        self._stopping = threading.Event()
        self.restarts = 0

    def _spawn(self) -> None:
        self._proc = self._ctx.Process(target=child_main, name="sandgen-embedded-worker",
                                       args=(self.settings.model_dump(), self._wake, self._stop), daemon=True)
        self._proc.start()
        self._started = time.monotonic()

    def _watch(self) -> None:
        delay = 1.0  # doubles for each restart of a child that died within a minute, up to 60 s
        while not self._stopping.wait(delay):
            if self._proc is not None and not self._proc.is_alive():
                lived = time.monotonic() - self._started
                delay = 1.0 if lived > 60 else min(2 * delay, 60.0)
                log.warning("embedded worker exited with %s after %.0f s; restarting in %.0f s",
                            self._proc.exitcode, lived, delay)
                if self._stopping.wait(delay):
                    return
                self.restarts += 1
                self._spawn()
            else:
                delay = 1.0

    def start(self) -> "EmbeddedWorker":
        self._spawn()
        self._watchdog = threading.Thread(target=self._watch, name="sandgen-embedded-watchdog", daemon=True)
        self._watchdog.start()
        return self

    def wake(self) -> None:
        """Make the child poll now instead of at its next interval."""
        self._wake.set()

    def alive(self) -> bool:
        return self._proc is not None and self._proc.is_alive()

    @property
    def pid(self) -> int | None:
        return self._proc.pid if self._proc is not None else None

    def stop(self, timeout: float = 30.0) -> None:
        """Ask the child to finish its current batch and exit; kill it after `timeout` s."""
        self._stopping.set()
        self._stop.set()
        self._wake.set()
        if self._watchdog is not None:
            self._watchdog.join(timeout=5)
        if self._proc is not None:
            self._proc.join(timeout=timeout)
            if self._proc.is_alive():
                self._proc.kill()
                self._proc.join(timeout=5)
