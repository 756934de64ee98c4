"""Service mode with a real Celery worker: a batch that keeps failing is retried with backoff, then
fails its job with the reason; a batch delivered twice stores its grains once; a finished job sends
the assemblies waiting for its grains to the deposition queue."""

import json
import time

import pytest
from sandgen_client.api.jobs import get_job
from sqlalchemy import func, select

from sandgen.catalog import jobs
from sandgen.catalog.db import session_scope
from sandgen.catalog.models import Assembly, Grain, JobBatch, JobOwner
from sandgen.runtime.seeding import batch_seed
from services.worker.dispatch import CeleryDispatcher

pytestmark = pytest.mark.integration


def _job(deployment, n, model=None) -> str:
    """A job made in the catalog, owned by the deployment's key (only its owner sees it through the API)."""
    settings = deployment.settings
    sizes = jobs.batch_sizes(n, settings.sandgen_batch_size)
    with session_scope(settings) as s:
        job_id = jobs.create_generation_job(s, n, {"n": n, "seed": 3, "model": model}, "tiny",
                                            settings.sandgen_batch_size,
                                            [batch_seed(3, i) for i in range(len(sizes))]).id
        if deployment.key_id is not None:
            s.add(JobOwner(job_id=job_id, api_key_id=deployment.key_id))
        return job_id


def _wait(client, job_id, timeout=180.0):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        job = get_job.sync(job_id, client=client)
        if job.status in ("done", "failed"):
            return job
        time.sleep(0.3)
    raise AssertionError(f"job {job_id} not finished")


def _wait_broker_drained(settings, timeout=60.0):
    """Until the generation queue and the transport's unacknowledged set are both empty."""
    import redis

    r = redis.Redis.from_url(settings.celery_broker_url)
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if r.llen(settings.sandgen_generation_queue) == 0 and r.hlen("unacked") == 0:
            return
        time.sleep(0.2)
    raise AssertionError("broker still holds generation tasks")


@pytest.mark.parametrize("deployment", ["service"], indirect=True)
def test_retries_then_failure_and_duplicate_delivery(deployment):
    settings, client = deployment.settings, deployment.client
    dispatcher = CeleryDispatcher(settings)

    broken = _job(deployment, 5, model="vanished-model")  # accepted once, its model gone since
    assembly_id = _waiting_assembly(settings, broken)
    dispatcher.submit_generation(broken)
    job = _wait(client, broken)
    assert job.status == "failed" and "unknown model" in job.error
    with session_scope(settings) as s:
        batch = s.get(JobBatch, (broken, 0))
        assert (batch.status, batch.attempts) == ("failed", settings.sandgen_task_retries + 1)
    assert _deposition_messages(settings) == [("sandgen.deposit_assembly", repr([assembly_id]))]

    twice = _job(deployment, 6)
    dispatcher.submit_generation(twice)
    dispatcher.app.send_task("sandgen.generate_batch", args=[twice, 0], queue=settings.sandgen_generation_queue)
    job = _wait(client, twice)
    assert (job.status, job.n_done) == ("done", 6)
    _wait_broker_drained(settings)  # the duplicate delivery has run (and been acknowledged) too
    with session_scope(settings) as s:
        assert s.execute(select(func.count()).select_from(Grain).where(Grain.job_id == twice)).scalar_one() == 6


@pytest.mark.parametrize("deployment", ["service"], indirect=True)
def test_finished_job_releases_the_assemblies_waiting_for_it(deployment):
    """The batch that finishes a job sends `sandgen.deposit_assembly` to the deposition queue."""
    settings, client = deployment.settings, deployment.client
    job_id = _job(deployment, 3)
    assembly_id = _waiting_assembly(settings, job_id)
    CeleryDispatcher(settings).submit_generation(job_id)
    assert _wait(client, job_id).status == "done"
    assert _deposition_messages(settings) == [("sandgen.deposit_assembly", repr([assembly_id]))]


def _waiting_assembly(settings, job_id) -> str:
    with session_scope(settings) as s:
        waiting = Assembly(status="waiting_for_grains", params={}, generation_job_id=job_id)
        s.add(waiting)
        s.flush()
        return waiting.id


def _deposition_messages(settings, timeout=30.0) -> list[tuple[str, str]]:
    """(task, argsrepr) of the messages on the deposition queue (no deposition worker runs here)."""
    import redis

    r = redis.Redis.from_url(settings.celery_broker_url)
    deadline = time.monotonic() + timeout
    while r.llen(settings.sandgen_deposition_queue) == 0 and time.monotonic() < deadline:
        time.sleep(0.2)
    messages = [json.loads(m) for m in r.lrange(settings.sandgen_deposition_queue, 0, -1)]
    return [(m["headers"]["task"], m["headers"]["argsrepr"]) for m in messages]
