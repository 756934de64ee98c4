"""Handing work to workers: Celery tasks in service mode, the embedded worker otherwise.

The catalog rows come first (a job and its pending batches are committed before anything is sent),
so the broker only carries ids and a lost message can be re-sent from the database.
"""

from __future__ import annotations

import logging
from typing import Protocol

from sandgen.catalog import jobs
from sandgen.catalog.db import session_scope
from sandgen.config import Settings

log = logging.getLogger("sandgen.dispatch")


class Dispatcher(Protocol):
    def submit_generation(self, job_id: str) -> None: ...
    def submit_assembly(self, assembly_id: str) -> None: ...
    def release_waiting_assemblies(self, job_id: str) -> None: ...
    def ping(self) -> None: ...


class CeleryDispatcher:
    """Service mode: one `sandgen.generate_batch` task per pending batch, deposition on its own queue."""

    def __init__(self, settings: Settings):
        from services.worker.celery_app import make_celery

        self.settings = settings
        self.app = make_celery(settings)

    def submit_generation(self, job_id: str) -> None:
        """Send a task for each pending batch of the job."""
        with session_scope(self.settings) as s:
            pending = [b.batch_index for b in jobs.job_batches(s, job_id) if b.status == "pending"]
        from kombu.exceptions import OperationalError

        try:
            for index in pending:
                self.app.send_task("sandgen.generate_batch", args=[job_id, index],
                                   queue=self.settings.sandgen_generation_queue)
        except OperationalError as exc:  # broker down: the job is in the catalog, the reconciler sends it
            log.warning("broker unreachable, job %s left to the reconciler: %s", job_id, exc)

    def submit_assembly(self, assembly_id: str) -> None:
        self.app.send_task("sandgen.deposit_assembly", args=[assembly_id],
                           queue=self.settings.sandgen_deposition_queue)

    def release_waiting_assemblies(self, job_id: str) -> None:
        """Send the assemblies that waited for this (finished) job's grains."""
        with session_scope(self.settings) as s:
            waiting = jobs.assemblies_waiting_for(s, job_id)
        for assembly_id in waiting:
            self.submit_assembly(assembly_id)

    def ping(self) -> None:
        """Raise when the broker cannot be reached within a few seconds."""
        with self.app.connection_for_write() as conn:
            conn.ensure_connection(max_retries=1, timeout=3)


class EmbeddedDispatcher:
    """Embedded mode: the in-process worker polls the catalog, so submitting only wakes it up."""

    def __init__(self, settings: Settings, worker=None):
        self.settings = settings
        self.worker = worker  # services.worker.embedded.EmbeddedWorker or None (not started)

    def _wake(self) -> None:
        if self.worker is not None:
            self.worker.wake()

    def submit_generation(self, job_id: str) -> None:
        self._wake()

    def submit_assembly(self, assembly_id: str) -> None:
        self._wake()

    def release_waiting_assemblies(self, job_id: str) -> None:
        self._wake()

    def ping(self) -> None:
        """Raise when the embedded worker was not started or its process died."""
        if self.worker is None:
            raise RuntimeError("embedded worker not started (SANDGEN_EMBEDDED_WORKER is off)")
        if not self.worker.alive():
            raise RuntimeError("embedded worker process is not running")


def dispatcher_for(settings: Settings, worker=None) -> Dispatcher:
    """The dispatcher of the mode the settings select."""
    return EmbeddedDispatcher(settings, worker) if settings.embedded else CeleryDispatcher(settings)

