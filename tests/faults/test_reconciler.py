"""The reconciler's pass on a real catalog and a private Redis broker (no worker): what it finds, what
it re-sends, and that it waits for a second sighting before re-sending."""

import pytest
import redis

from sandgen.catalog.db import engine_for, session_scope, upgrade
from sandgen.catalog.jobs import create_generation_job
from sandgen.catalog.models import Assembly, Job, JobBatch
from sandgen.config import Settings
from sandgen.testing.servers import RedisServer
from services.worker.celery_app import make_celery
from services.worker.reconcile import DEPOSIT, GENERATE, SUSPECTS_KEY, queued_work, reconcile_once

@pytest.fixture
def setup(tmp_path):
    broker = RedisServer(tmp_path / "redis.log")  # private: its control channel reaches no other worker
    try:
        settings = Settings(database_url=f"sqlite:///{tmp_path / 'c.sqlite'}", celery_broker_url=broker.url,
                            sandgen_data_dir=tmp_path, sandgen_reconcile_s=1.0)
        upgrade(settings.catalog_url)
        client = redis.Redis.from_url(broker.url)
        app = make_celery(settings)
        yield settings, app, client
        app.close()
        client.close()
        engine_for(settings.catalog_url).dispose()
    finally:
        broker.kill()


def _job(settings, statuses, job_status="running"):
    with session_scope(settings) as s:
        job = create_generation_job(s, 8 * len(statuses), {}, "m", 8, list(range(len(statuses))))
        job.status = job_status
        for i, status in enumerate(statuses):
            s.get(JobBatch, (job.id, i)).status = status
        return job.id


def test_orphans_are_resent_on_the_second_pass_only(setup):
    settings, app, client = setup
    job = _job(settings, ["done", "pending", "running", "pending"])
    app.send_task("sandgen.generate_batch", args=[job, 1], queue="generation")  # batch 1 is queued
    app.send_task("sandgen.other_task", args=[job, 3], queue="generation")  # not a generation task
    assert queued_work(client, "generation") == {(GENERATE, job, 1)}

    first = reconcile_once(settings, app, client)
    assert first.unfinished == 3 and first.orphaned == [(GENERATE, job, 2), (GENERATE, job, 3)]
    assert first.resent == [] and client.scard(SUSPECTS_KEY) == 2

    second = reconcile_once(settings, app, client)
    assert second.resent == [(GENERATE, job, 2), (GENERATE, job, 3)]
    assert queued_work(client, "generation") == {(GENERATE, job, i) for i in (1, 2, 3)}

    third = reconcile_once(settings, app, client)
    assert third.orphaned == [] and third.resent == [] and client.scard(SUSPECTS_KEY) == 0


def test_batches_of_finished_jobs_and_fresh_orphans_are_left_alone(setup):
    settings, app, client = setup
    _job(settings, ["running", "pending"], job_status="failed")
    live = _job(settings, ["pending"])
    assert reconcile_once(settings, app, client).orphaned == [(GENERATE, live, 0)]
    with session_scope(settings) as s:  # a worker picked it up meanwhile and finished it
        s.get(JobBatch, (live, 0)).status = "done"
        s.get(Job, live).status = "done"
    result = reconcile_once(settings, app, client)
    assert result.unfinished == 0 and result.resent == []
    assert queued_work(client, "generation") == set()


def test_lost_assemblies_are_resent_to_the_deposition_queue(setup):
    settings, app, client = setup
    job = _job(settings, ["done"], job_status="done")
    with session_scope(settings) as s:
        rows = {status: Assembly(status=status, params={}) for status in ("queued", "waiting_for_grains", "done")}
        rows["waiting_for_grains"].generation_job_id = job
        fresh = Assembly(status="running", params={})  # being poured right now: left alone
        s.add_all([*rows.values(), fresh])
        s.flush()
        ids = {k: v.id for k, v in rows.items()}
    expected = sorted([(DEPOSIT, ids["queued"]), (DEPOSIT, ids["waiting_for_grains"])])
    assert reconcile_once(settings, app, client).orphaned == expected
    assert reconcile_once(settings, app, client).resent == expected
    assert queued_work(client, "deposition") == set(expected)
    assert reconcile_once(settings, app, client).orphaned == []
