"""Generation survives a worker killed with SIGKILL, a Redis restart and a lost PostgreSQL: every job
ends with exactly its N grains, none duplicated, none lost, no batch half-written."""

import time

import httpx
import pytest

from conftest import audit, job_row, kill_group, post_job, wait_for
from sandgen.testing.reliability import record_bad_input, record_fault

N = 96  # 12 batches of 8
pytestmark = [pytest.mark.faults, pytest.mark.timeout(300)]


def _batches_done(cluster, job_id, at_least):
    return lambda: job_row(cluster, job_id).batches_done >= at_least


def _finished(cluster, job_id):
    return lambda: job_row(cluster, job_id).status in ("done", "failed")


def _check_and_record(cluster, job_id, name, t0, **detail):
    row = job_row(cluster, job_id)
    found = audit(cluster, job_id)
    detail["max_batch_attempts"] = cluster.sql("SELECT max(attempts) FROM job_batches WHERE job_id = :id",
                                               id=job_id)[0][0]
    record_fault(name, grains_expected=found["expected"], grains_found=found["found"],
                 grains_duplicated=found["duplicated"],
                 expected={"status": "done", "n_done": N, "inconsistent_batches": []},
                 observed={"status": row.status, "n_done": row.n_done,
                           "inconsistent_batches": found["inconsistent_batches"]},
                 seconds=round(time.monotonic() - t0, 1), detail=detail)
    assert row.status == "done", (row.status, row.error)
    assert found == {"expected": N, "found": N, "duplicated": 0, "inconsistent_batches": []}
    assert row.n_done == N


def test_worker_sigkilled_mid_job_then_replaced(cluster):
    api = cluster.api()
    first = cluster.worker("first")
    try:
        t0 = time.monotonic()
        job_id = post_job(api.url, cluster.headers(), N, seed=1)
        wait_for(_batches_done(cluster, job_id, 2), 120, "two batches done")
        running = cluster.sql("SELECT count(*) FROM job_batches WHERE job_id = :id AND status = 'running'",
                              id=job_id)[0][0]
        kill_group(first)
        row = job_row(cluster, job_id)
        assert row.status == "running" and row.batches_done < row.n_batches
        second = cluster.worker("second")
        try:
            wait_for(_finished(cluster, job_id), 180, "the job to finish on the new worker")
        finally:
            second.stop()
        _check_and_record(cluster, job_id, "worker_sigkill", t0, batches_done_at_kill=row.batches_done,
                          running_at_kill=running)
    finally:
        first.stop()


def test_redis_restarted_mid_job(cluster):
    api = cluster.api()
    worker = cluster.worker("redis")
    try:
        t0 = time.monotonic()
        job_id = post_job(api.url, cluster.headers(), N, seed=2)
        wait_for(_batches_done(cluster, job_id, 2), 120, "two batches done")
        before = job_row(cluster, job_id).batches_done
        cluster.redis.restart()  # every queued message is gone
        wait_for(_finished(cluster, job_id), 180, "the job to finish after the restart")
        assert worker.alive()
        _check_and_record(cluster, job_id, "redis_restart", t0, batches_done_at_restart=before)
    finally:
        worker.stop()


def test_postgres_unreachable_then_back(cluster):
    api = cluster.api()
    worker = cluster.worker("pg")
    try:
        t0 = time.monotonic()
        job_id = post_job(api.url, cluster.headers(), N, seed=3)
        wait_for(_batches_done(cluster, job_id, 1), 120, "a batch done")
        cluster.proxy.cut()
        try:
            started = time.monotonic()
            ready = httpx.get(f"{api.url}/readyz", timeout=30)
            assert ready.status_code == 503 and ready.json()["checks"]["database"] != "ok"
            assert ready.json()["checks"]["broker"] == "ok"
            listing = httpx.get(f"{api.url}/grains", timeout=30)
            job = httpx.get(f"{api.url}/jobs/{job_id}", headers=cluster.headers(), timeout=30)
            new = httpx.post(f"{api.url}/grains:generate", json={"n": 8}, headers=cluster.headers(), timeout=30)
            record_bad_input("requests_during_db_outage",
                             [r.status_code for r in (ready, listing, job, new)])
            assert [listing.status_code, job.status_code, new.status_code] == [503, 503, 503]
            assert listing.headers["Retry-After"] and "database is unavailable" in listing.json()["detail"]
            answered_s = time.monotonic() - started
            assert answered_s < 20  # four requests, each refused fast: no hang
            time.sleep(4)  # the worker meets the outage on its batches
        finally:
            cluster.proxy.restore()
        wait_for(_finished(cluster, job_id), 180, "the job to finish once the database is back")
        log = worker.log_path.read_text(errors="replace")
        retried = {"task_retries": log.count("retry: Retry in"), "reconciler_resends": log.count("re-sent ")}
        assert httpx.get(f"{api.url}/readyz", timeout=30).status_code == 200
        jobs = cluster.sql("SELECT count(*) FROM jobs")[0][0]
        _check_and_record(cluster, job_id, "postgres_unreachable", t0, refused_requests_s=round(answered_s, 2),
                          jobs_in_catalog=jobs, **retried)
        assert retried["task_retries"] + retried["reconciler_resends"] > 0  # the worker met the outage
    finally:
        worker.stop()


def test_broker_down_when_a_job_is_submitted(cluster):
    api = cluster.api()
    worker = cluster.worker("broker-down")
    try:
        t0 = time.monotonic()
        cluster.redis.kill()
        try:
            ready = httpx.get(f"{api.url}/readyz", timeout=30)
            assert ready.status_code == 503 and ready.json()["checks"]["broker"] != "ok"
            started = time.monotonic()
            r = httpx.post(f"{api.url}/grains:generate", json={"n": N, "seed": 4}, headers=cluster.headers(),
                           timeout=60)
            submit_s = time.monotonic() - started
            assert r.status_code == 202, r.text  # recorded in the catalog: the reconciler sends it
            job_id = r.json()["id"]
        finally:
            cluster.redis.start()
        wait_for(_finished(cluster, job_id), 180, "the job to finish once the broker is back")
        _check_and_record(cluster, job_id, "broker_down_at_submit", t0, submit_s=round(submit_s, 2))
    finally:
        worker.stop()
