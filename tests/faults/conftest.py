"""Fault-injection harness: real PostgreSQL (scratch database behind a TCP proxy we can cut), a
redis-server of our own on a free loopback port (restartable; never the shared one on 6379), Celery
workers and the API as processes (services.api.server helpers). Everything binds 127.0.0.1.
"""

from __future__ import annotations

import os
import signal
import time
from dataclasses import dataclass, field
from pathlib import Path

import httpx
import pytest
from sqlalchemy import create_engine, text

from sandgen.catalog.db import session_scope, upgrade
from sandgen.testing.catalog import scratch_postgres
from sandgen.config import Settings
from sandgen.security.keystore import create_key
from sandgen.testing.servers import RedisServer, TcpProxy
from services.api.server import ApiServer, CeleryWorker

PG_PORT = 5432


@dataclass
class Cluster:
    """A service-mode deployment on loopback; `settings` go through the proxy, `direct_url` does not."""

    settings: Settings
    direct_url: str
    redis: RedisServer
    proxy: TcpProxy
    key: str
    logs: Path
    started: list = field(default_factory=list)  # every process started, stopped at teardown whatever happens
    _api: ApiServer | None = None

    def worker(self, name: str, queues: str = "generation") -> CeleryWorker:
        """Start a Celery worker process and wait until it answers a ping."""
        from services.worker.celery_app import make_celery

        w = CeleryWorker(self.settings, queues=queues, log_path=self.logs / f"worker-{name}.log")
        self.started.append(w)
        deadline = time.monotonic() + 90
        while time.monotonic() < deadline:
            if not w.alive():
                raise RuntimeError(f"worker {name} exited:\n{w.log_tail()}")
            app = make_celery(self.settings)
            try:
                if _answers(app, w):
                    return w
            except Exception:  # the broker was just restarted: ask again on a fresh connection
                pass
            finally:
                app.close()
            time.sleep(0.3)
        w.stop()
        raise RuntimeError(f"worker {name} not ready in 90 s:\n{w.log_tail()}")

    def api(self) -> ApiServer:
        """The module's API server: started on first use, kept for the module's tests (stopped at teardown)."""
        if self._api is None or not self._api.alive():
            self._api = ApiServer(self.settings, log_path=self.logs / "api.log")
            self.started.append(self._api)
        return self._api

    def headers(self) -> dict:
        return {"X-API-Key": self.key}

    def sql(self, query: str, **params):
        """Rows of a query on the catalog, bypassing the proxy."""
        engine = create_engine(self.direct_url)
        try:
            with engine.connect() as conn:
                return conn.execute(text(query), params).all()
        finally:
            engine.dispose()


def _answers(app, worker: CeleryWorker) -> bool:
    """True when the given worker process answers a ping addressed to its node name (the answer ends the
    wait: no timeout to sit out)."""
    from services.worker.celery_app import node_name

    return bool(app.control.ping(destination=[node_name(worker.queues.split(","), worker.pid)], timeout=1.0))


def kill_group(worker: CeleryWorker) -> None:
    """SIGKILL a worker's whole process group (main process and pool children) and reap it."""
    try:
        os.killpg(worker.pid, signal.SIGKILL)
    except ProcessLookupError:
        pass
    worker.proc.wait(timeout=15)
    worker.stop()


@pytest.fixture(scope="module")
def cluster(tmp_path_factory, tiny_model_dir):
    """A fresh service-mode deployment per test module: scratch database, own Redis, proxy, API key."""
    logs = tmp_path_factory.mktemp("faults")
    redis_server = RedisServer(logs / "redis.log")
    proxy = TcpProxy(PG_PORT)
    try:
        with scratch_postgres("test_faults") as direct_url:
            upgrade(direct_url)
            name = direct_url.rsplit("/", 1)[1]
            settings = Settings(
                database_url=f"postgresql+psycopg://postgres@127.0.0.1:{proxy.port}/{name}?connect_timeout=3",
                celery_broker_url=redis_server.url, sandgen_data_dir=logs, sandgen_model_dir=tiny_model_dir,
                sandgen_batch_size=8, sandgen_reconcile_s=1.0, sandgen_retry_backoff_s=0.5, sandgen_task_retries=3,
                sandgen_require_keys=True, sandgen_rate_limit_per_minute=100_000)
            with session_scope(Settings(database_url=direct_url)) as s:
                _, token = create_key(s, "faults", "generate,assemble,read", max_queued_grains=100_000)
            cluster = Cluster(settings, direct_url, redis_server, proxy, token, logs)
            try:
                yield cluster
            finally:
                for process in cluster.started:
                    process.stop(timeout=10)
    finally:
        proxy.close()
        redis_server.kill()


def post_job(base_url: str, headers: dict, n: int, seed: int) -> str:
    r = httpx.post(f"{base_url}/grains:generate", json={"n": n, "seed": seed}, headers=headers, timeout=30)
    assert r.status_code == 202, r.text
    return r.json()["id"]


def wait_for(predicate, timeout_s: float, what: str, poll_s: float = 0.3):
    """Poll predicate() until it returns a truthy value; AssertionError after timeout_s."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        value = predicate()
        if value:
            return value
        time.sleep(poll_s)
    raise AssertionError(f"timed out after {timeout_s} s waiting for {what}")


def job_row(cluster: Cluster, job_id: str):
    return cluster.sql("SELECT status, n_requested, n_done, batches_done, n_batches, error FROM jobs WHERE id = :id",
                       id=job_id)[0]


def audit(cluster: Cluster, job_id: str) -> dict:
    """Grains of a job as stored: total, distinct (batch, sample) slots, per-batch completeness."""
    total, distinct = cluster.sql(
        "SELECT count(*), count(DISTINCT (batch_index, sample_index)) FROM grains WHERE job_id = :id", id=job_id)[0]
    partial = cluster.sql(
        "SELECT b.batch_index FROM job_batches b LEFT JOIN grains g ON g.job_id = b.job_id AND "
        "g.batch_index = b.batch_index WHERE b.job_id = :id GROUP BY b.batch_index, b.n, b.status "
        "HAVING count(g.id) NOT IN (0, b.n) OR (b.status = 'done') <> (count(g.id) = b.n)", id=job_id)
    requested = job_row(cluster, job_id).n_requested
    return {"expected": requested, "found": total, "duplicated": total - distinct,
            "inconsistent_batches": [r[0] for r in partial]}
