"""A job that ends stops its work, on PostgreSQL + Redis + a Celery worker: a cancelled job's running
batch stops at its next sampling round and stores nothing after the cancel is acknowledged, and its
key's queued work is freed only once it has stopped; a targeted batch at its attempt cap fails its
job, and no further batch of that job starts."""

import time

import httpx
import pytest

from conftest import job_row, wait_for
from sandgen.catalog.db import session_scope
from sandgen.config import Settings
from sandgen.runtime.targeted import ATTEMPTS_PER_GRAIN
from sandgen.security.quota import queued_work, work_units
from sandgen.testing.reliability import record_fault

pytestmark = [pytest.mark.faults, pytest.mark.timeout(300)]
BATCH = 8  # the cluster's batch size
CAP = BATCH * ATTEMPTS_PER_GRAIN  # attempts of one targeted batch at most
RESERVE = work_units(BATCH, True)  # its work units while it runs


def _post(cluster, api, box, n: int, seed: int) -> dict:
    r = httpx.post(f"{api.url}/grains:generate", json={"n": n, "seed": seed, **box.as_params()},
                   headers=cluster.headers(), timeout=30)
    assert r.status_code == 202, r.text
    return r.json()


def _key_id(cluster) -> str:
    return cluster.sql("SELECT id FROM api_keys WHERE name = 'faults'")[0][0]


def _queued(cluster) -> int:
    with session_scope(Settings(database_url=cluster.direct_url)) as s:
        return queued_work(s, _key_id(cluster))


def _running(cluster, job_id) -> list:
    return cluster.sql("SELECT batch_index FROM job_batches WHERE job_id = :id AND status = 'running'", id=job_id)


def _running_and_queued(cluster, job_id) -> tuple[int, int]:
    """The job's running batches and its key's queued work, read from one snapshot of the database (the
    worker may stop between two separate reads)."""
    from sqlalchemy import text

    key = _key_id(cluster)
    with session_scope(Settings(database_url=cluster.direct_url)) as s:
        s.connection(execution_options={"isolation_level": "REPEATABLE READ"})
        running = s.execute(text("SELECT count(*) FROM job_batches WHERE job_id = :id AND status = 'running'"),
                            {"id": job_id}).scalar_one()
        return int(running), queued_work(s, key)


def test_cancel_stops_the_running_batch_and_frees_the_quota_when_it_stops(cluster, tiny_boxes):
    api = cluster.api()
    worker = cluster.worker("cancel")
    try:
        job = _post(cluster, api, tiny_boxes["narrow"], 2 * BATCH, seed=11)  # two batches of 160 attempts
        wait_for(lambda: _running(cluster, job["id"]), 60, "a batch to run", poll_s=0.05)
        time.sleep(0.2)  # into the batch, well before its 160 attempts end (on a fast worker in about a second)
        t0 = time.monotonic()
        ack = httpx.post(f"{api.url}/jobs/{job['id']}:cancel", headers=cluster.headers(), timeout=30)
        assert ack.status_code == 200, ack.text
        acked_at = cluster.sql("SELECT now()")[0][0]
        running_at_ack, queued_at_ack = _running_and_queued(cluster, job["id"])
        wait_for(lambda: not _running(cluster, job["id"]), 30, "the running batch to stop", poll_s=0.1)
        stopped_s = time.monotonic() - t0
        later = httpx.get(f"{api.url}/jobs/{job['id']}", headers=cluster.headers(), timeout=30).json()
        stored_after = cluster.sql("SELECT count(*) FROM grains WHERE job_id = :id AND created_at > :t",
                                   id=job["id"], t=acked_at)[0][0]
        batches = cluster.sql("SELECT status, sampled FROM job_batches WHERE job_id = :id ORDER BY batch_index",
                              id=job["id"])
        record_fault("cancel_running_batch", grains_expected=0, grains_found=stored_after,
                     expected={"stored_after_cancel": 0, "queued_after_stop": 0},
                     observed={"stored_after_cancel": stored_after, "queued_after_stop": _queued(cluster)},
                     seconds=round(stopped_s, 1),
                     detail={"running_at_cancel": running_at_ack, "queued_at_cancel": queued_at_ack,
                             "batches": [list(b) for b in batches]})
        assert running_at_ack == 1, "the batch finished before the cancel arrived: nothing was in flight"
        assert queued_at_ack == RESERVE  # still running: its reserve is still counted
        assert stored_after == 0
        for field in ("status", "n_done", "attempts", "hits", "batches"):
            assert later[field] == ack.json()[field], (field, later[field], ack.json()[field])
        assert [b.status for b in batches] == ["cancelled", "cancelled"]
        assert batches[0].sampled is not None and batches[0].sampled < CAP  # stopped between rounds
        assert _queued(cluster) == 0
    finally:
        worker.stop()


def test_a_batch_at_its_attempt_cap_fails_the_job_and_no_further_batch_starts(cluster, tiny_boxes):
    api = cluster.api()
    worker = cluster.worker("cap")
    try:
        job = _post(cluster, api, tiny_boxes["narrow"], 3 * BATCH, seed=12)
        wait_for(lambda: job_row(cluster, job["id"]).status in ("done", "failed", "cancelled"), 120,
                 "the job to end")
        time.sleep(2.0)  # the other batches' tasks are delivered to the worker meanwhile
        row = job_row(cluster, job["id"])
        batches = cluster.sql("SELECT status, attempts, sampled FROM job_batches WHERE job_id = :id "
                              "ORDER BY batch_index", id=job["id"])
        record_fault("attempt_cap_ends_job", grains_expected=0, grains_found=row.n_done,
                     expected={"status": "failed", "batches_started": 1},
                     observed={"status": row.status, "batches_started": sum(b.attempts > 0 for b in batches)},
                     detail={"batches": [list(b) for b in batches], "error": row.error})
        assert row.status == "failed" and "attempt cap reached" in row.error
        assert sorted(b.status for b in batches) == ["cancelled", "cancelled", "failed"]
        assert sum(b.attempts > 0 for b in batches) == 1  # the failed one alone ever started
        assert _queued(cluster) == 0
    finally:
        worker.stop()
