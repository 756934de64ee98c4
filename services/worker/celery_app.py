"""The Celery application: Redis broker, generation and deposition queues.

Start a worker with `sandgen worker --queues generation` (or `deposition`), or
`celery -A services.worker.celery_app worker -Q generation`. Results live in the catalog, not in a
result backend: tasks ignore their results.
"""

from __future__ import annotations

import os
import socket

from celery import Celery

from sandgen.config import Settings

TASK_MODULES = ["services.worker.tasks", "services.worker.deposition", "services.worker.reconcile"]


def node_name(queues: list[str], pid: int | None = None) -> str:
    """The Celery node name of `sandgen worker` on these queues in process `pid` (default: this one):
    one per worker process, so that control replies of two workers on one host are told apart."""
    return f"{'+'.join(queues)}-{pid or os.getpid()}@{socket.gethostname()}"


def make_celery(settings: Settings | None = None) -> Celery:
    """A Celery app configured from settings (broker = CELERY_BROKER_URL)."""
    settings = settings or Settings()
    app = Celery("sandgen", broker=settings.celery_broker_url or "memory://", include=TASK_MODULES)
    app.conf.update(
        task_acks_late=True,  # a batch is acknowledged once its grains are committed
        task_reject_on_worker_lost=True,  # a killed worker's batch goes back to the queue
        worker_prefetch_multiplier=1,
        task_ignore_result=True,
        task_serializer="json",
        accept_content=["json"],
        task_default_queue=settings.sandgen_generation_queue,
        task_routes={
            "sandgen.generate_batch": {"queue": settings.sandgen_generation_queue},
            "sandgen.deposit_assembly": {"queue": settings.sandgen_deposition_queue},
        },
        broker_connection_retry_on_startup=True,
        broker_transport_options={"visibility_timeout": 3600},
        worker_hijack_root_logger=False,
    )
    return app


app = make_celery()
