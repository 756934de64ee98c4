"""Idempotency-Key on POST /grains:generate and POST /assemblies: one job per key and body, 422 for
another body, per API key, forgotten after 24 h; concurrent duplicates on PostgreSQL make one job."""

import concurrent.futures
from datetime import timedelta

import httpx
from fastapi.testclient import TestClient
from sqlalchemy import func, select, update

from sandgen.catalog.db import engine_for, session_scope, upgrade
from sandgen.catalog.models import Assembly, IdempotencyKey, Job, utcnow
from sandgen.config import Settings
from sandgen.security.keystore import create_key
from sandgen.testing.catalog import scratch_postgres
from sandgen.testing.reliability import record_bad_input
from services.api.app import create_app
from services.api.server import ApiServer


def _count(settings, table):
    with session_scope(settings) as s:
        return s.execute(select(func.count()).select_from(table)).scalar_one()


def _keys(settings, *names):
    with session_scope(settings) as s:
        return [create_key(s, name, "generate,assemble")[1] for name in names]


def test_same_key_same_body_is_one_job(catalog_url, tmp_path, tiny_model_dir):
    settings = Settings(database_url=catalog_url, celery_broker_url=None, sandgen_data_dir=tmp_path,
                        sandgen_embedded_worker=False, sandgen_model_dir=tiny_model_dir, sandgen_require_keys=True)
    alice, bob = _keys(settings, "alice", "bob")
    with TestClient(create_app(settings)) as client:
        def post(token, body, idem, path="/grains:generate"):
            return client.post(path, json=body, headers={"X-API-Key": token, "Idempotency-Key": idem})

        first = post(alice, {"n": 3}, "k-1")
        again = post(alice, {"n": 3}, "k-1")
        assert first.status_code == again.status_code == 202
        assert again.json() == first.json() and again.headers["Location"] == first.headers["Location"]
        assert again.headers["Idempotent-Replayed"] == "true"
        assert _count(settings, Job) == 1
        refused = [post(alice, {"n": 4}, "k-1"), post(alice, {}, "k-1", "/assemblies"),
                   post(alice, {"n": 3}, "bad key with spaces"), post(alice, {"n": 3}, "x" * 256)]
        record_bad_input("idempotency_keys", [r.status_code for r in refused])
        assert [r.status_code for r in refused] == [422] * 4
        assert "another request" in refused[0].text and "another request" in refused[1].text
        assert post(bob, {"n": 3}, "k-1").json()["id"] != first.json()["id"]  # per API key
        assert _count(settings, Job) == 2
        with session_scope(settings) as s:  # 24 h later the key is forgotten
            s.execute(update(IdempotencyKey).values(created_at=utcnow() - timedelta(hours=25)))
        assert post(alice, {"n": 3}, "k-1").json()["id"] != first.json()["id"]
        assert _count(settings, Job) == 3
        a1 = post(alice, {}, "asm-1", "/assemblies")
        a2 = post(alice, {}, "asm-1", "/assemblies")
        assert a1.status_code == 202 and a2.json()["id"] == a1.json()["id"]
        assert _count(settings, Assembly) == 1
        stats = client.get("/stats").json()
        assert stats["count"] == 0
    engine_for(catalog_url).dispose()


def test_concurrent_duplicates_on_postgresql_make_one_job(tmp_path, tiny_model_dir):
    with scratch_postgres("test_idem") as url:
        settings = Settings(database_url=url, celery_broker_url=None, sandgen_data_dir=tmp_path,
                            sandgen_embedded_worker=False, sandgen_model_dir=tiny_model_dir,
                            sandgen_require_keys=True)
        upgrade(url)
        (token,) = _keys(settings, "racer")
        server = ApiServer(settings, log_path=tmp_path / "api.log")
        try:
            def post(_):
                return httpx.post(server.url + "/grains:generate", json={"n": 5}, timeout=30,
                                  headers={"X-API-Key": token, "Idempotency-Key": "race-1"})

            with concurrent.futures.ThreadPoolExecutor(8) as pool:
                answers = list(pool.map(post, range(8)))
        finally:
            server.stop()
        assert [r.status_code for r in answers] == [202] * 8, [r.text for r in answers]
        assert len({r.json()["id"] for r in answers}) == 1
        assert _count(settings, Job) == 1


def test_a_default_sent_explicitly_is_the_same_body(catalog_url, tmp_path, tiny_model_dir):
    settings = Settings(database_url=catalog_url, celery_broker_url=None, sandgen_data_dir=tmp_path,
                        sandgen_embedded_worker=False, sandgen_model_dir=tiny_model_dir, sandgen_require_keys=True)
    (alice,) = _keys(settings, "alice")
    headers = {"X-API-Key": alice, "Idempotency-Key": "defaults-1"}
    with TestClient(create_app(settings)) as client:
        first = client.post("/grains:generate", json={"n": 3}, headers=headers)
        again = client.post("/grains:generate", json={"n": 3, "steps": None, "sampler": None, "cfe": None},
                            headers=headers)
        other = client.post("/grains:generate", json={"n": 3, "steps": 5}, headers=headers)
    assert first.status_code == again.status_code == 202, again.text
    assert again.json()["id"] == first.json()["id"] and again.headers["Idempotent-Replayed"] == "true"
    assert other.status_code == 422 and "another request" in other.text  # a value that is no default still differs
    assert _count(settings, Job) == 1
    engine_for(settings.catalog_url).dispose()
