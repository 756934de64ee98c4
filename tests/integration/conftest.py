"""Deployments for the acceptance tests: real processes, real databases, the generated client.

service  : PostgreSQL (scratch database) + Redis (DB 11) + `sandgen serve` + `sandgen worker` (Celery)
embedded : `sandgen serve` alone (SQLite file, in-process worker)
"""

from dataclasses import dataclass

import pytest

from sandgen.catalog.db import engine_for, session_scope, upgrade
from sandgen.testing.catalog import scratch_postgres
from sandgen.config import Settings
from services.api.server import ApiServer, CeleryWorker

REDIS_URL = "redis://127.0.0.1:6379/11"


@dataclass
class Deployment:
    name: str
    settings: Settings
    client: object  # sandgen_client.Client or AuthenticatedClient
    key_id: str | None = None  # the client's API key (service mode): owner of the jobs it may see


def _service(tmp_path, model_dir):
    import redis
    from sandgen_client import AuthenticatedClient

    from sandgen.security.keystore import create_key

    redis.Redis.from_url(REDIS_URL).flushdb()
    with scratch_postgres("sandgen_it") as url:
        settings = Settings(database_url=url, celery_broker_url=REDIS_URL, sandgen_data_dir=tmp_path,
                            sandgen_model_dir=model_dir, sandgen_task_retries=2, sandgen_retry_backoff_s=0.2)
        upgrade(settings.catalog_url)
        with session_scope(settings) as s:
            key, token = create_key(s, "integration", ["generate", "read"])
            key_id = key.id
        with CeleryWorker(settings, "generation", log_path=tmp_path / "worker.log") as worker, \
                ApiServer(settings, log_path=tmp_path / "api.log") as api:
            client = AuthenticatedClient(base_url=api.url, token=token, prefix="", auth_header_name="X-API-Key",
                                         timeout=60.0)
            yield Deployment("service", settings, client, key_id)
            assert worker.alive(), worker.log_tail()
        redis.Redis.from_url(REDIS_URL).flushdb()


def _embedded(tmp_path, model_dir):
    from sandgen_client import Client

    settings = Settings(database_url=None, celery_broker_url=None, sandgen_data_dir=tmp_path,
                        sandgen_model_dir=model_dir)
    with ApiServer(settings, log_path=tmp_path / "api.log") as api:
        yield Deployment("embedded", settings, Client(base_url=api.url, timeout=60.0))
    engine_for(settings.catalog_url).dispose()


@pytest.fixture(params=["service", "embedded"])
def deployment(request, tmp_path, tiny_model_dir):
    make = _service if request.param == "service" else _embedded
    yield from make(tmp_path, tiny_model_dir)
