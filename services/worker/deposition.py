"""Celery task of the deposition queue: `sandgen.deposit_assembly(assembly_id)`.

The catalog row holds the request; the task only carries the id. Blender runs in a child process of
the task (sandgen.assembly.deposition), so a crash or hang fails the assembly with its reason.
"""

from __future__ import annotations

from sandgen.config import Settings

from services.worker.celery_app import app


@app.task(name="sandgen.deposit_assembly", acks_late=True)
def deposit_assembly(assembly_id: str) -> str | None:
    """Run (or advance) one assembly; returns its status, None when the row no longer exists."""
    from services.worker.assembly_job import run_assembly

    try:
        return run_assembly(assembly_id, Settings())
    except LookupError:
        return None
