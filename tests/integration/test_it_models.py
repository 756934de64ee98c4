"""Service mode with two models fitted from different sands: one `sandgen serve`, two real Celery worker
processes, PostgreSQL and Redis. Every batch is sampled from its job's model, whichever worker runs it:
the grains ordered from each model are stored under its name and version, and re-measured they agree
with their own model's report card, not the other's."""

import time

import pytest
from sqlalchemy import func, select

from sandgen.catalog.db import engine_for, session_scope, upgrade
from sandgen.catalog.models import Grain, JobBatch
from sandgen.config import Settings
from sandgen.security.keystore import create_key
from sandgen.testing.catalog import scratch_postgres
from sandgen.testing.sands import check_two_sands, order_from_each
from services.api.server import ApiServer, CeleryWorker
from services.worker.dispatch import CeleryDispatcher

pytestmark = pytest.mark.integration

REDIS_URL = "redis://127.0.0.1:6379/11"
SANDS = ["angular", "standin"]  # two_sand_models


def _wait_workers(dispatcher, count, timeout=90.0):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if len(dispatcher.app.control.ping(timeout=1.0)) >= count:
            return
    raise AssertionError(f"fewer than {count} Celery workers answer")


def test_two_workers_serve_two_sands(tmp_path, two_sand_models):
    import redis

    redis.Redis.from_url(REDIS_URL).flushdb()
    with scratch_postgres("sandgen_it") as url:
        settings = Settings(database_url=url, celery_broker_url=REDIS_URL, sandgen_data_dir=tmp_path,
                            sandgen_model_dir=two_sand_models / "standin", sandgen_models_dir=two_sand_models,
                            sandgen_batch_size=2, sandgen_model_cache=2)
        upgrade(settings.catalog_url)
        with session_scope(settings) as s:
            _, token = create_key(s, "two sands", ["generate", "read"])
        with CeleryWorker(settings, "generation", log_path=tmp_path / "worker-1.log") as w1, \
                CeleryWorker(settings, "generation", log_path=tmp_path / "worker-2.log") as w2, \
                ApiServer(settings, log_path=tmp_path / "api.log") as api:
            _wait_workers(CeleryDispatcher(settings), 2)
            grains = order_from_each(api.url, SANDS, 10, seed=5, folder=tmp_path / "meshes",
                                     headers={"X-API-Key": token})
            assert w1.alive() and w2.alive(), (w1.log_tail(), w2.log_tail())
        check_two_sands(grains, two_sand_models, 10)
        with session_scope(settings) as s:
            workers = set(s.execute(select(JobBatch.worker)).scalars())
            stored = dict(s.execute(select(Grain.model_name, func.count()).group_by(Grain.model_name)).all())
        assert stored == {"angular": 10, "standin": 10}
        assert len(workers) == 2, workers  # both processes ran batches, of both models
        engine_for(settings.catalog_url).dispose()
    redis.Redis.from_url(REDIS_URL).flushdb()
