"""POST /grains:generate with a box: targeted jobs run by the embedded worker on the tiny conditional
model (SQLite catalog), their attempts, hits and yield, the attempt cap, and the boxes refused up front."""

import time

import pytest
from fastapi.testclient import TestClient
from sqlalchemy import func, select

from sandgen.catalog.db import engine_for, session_scope, upgrade
from sandgen.catalog.models import Grain, IdempotencyKey, Job
from sandgen.config import Settings
from sandgen.security.idempotency import ANONYMOUS
from services.api.app import create_app
from services.worker import generation


def _settings(tmp_path, model_dir, worker: bool) -> Settings:
    settings = Settings(database_url=f"sqlite:///{tmp_path / 'c.sqlite'}", celery_broker_url=None,
                        sandgen_data_dir=tmp_path, sandgen_model_dir=model_dir, sandgen_embedded_worker=worker,
                        sandgen_batch_size=4, sandgen_poll_s=0.1, sandgen_task_retries=1, sandgen_retry_backoff_s=0.0)
    upgrade(settings.catalog_url)
    return settings


@pytest.fixture(scope="module")
def served(tmp_path_factory, tiny_model_dir):
    """(client, settings) of the app and its embedded worker process over the tiny model."""
    settings = _settings(tmp_path_factory.mktemp("targeted"), tiny_model_dir, worker=True)
    with TestClient(create_app(settings)) as client:
        yield client, settings
    engine_for(settings.catalog_url).dispose()


@pytest.fixture
def unconditional(tmp_path, unconditional_tiny_model_dir):
    """(client, settings) of the app over an unconditional model (no worker: nothing is generated)."""
    settings = _settings(tmp_path, unconditional_tiny_model_dir, worker=False)
    with TestClient(create_app(settings)) as client:
        yield client, settings
    engine_for(settings.catalog_url).dispose()


def _finished(client, url: str, timeout: float = 120.0) -> dict:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        job = client.get(url).json()
        if job["status"] in ("done", "failed"):
            return job
        time.sleep(0.1)
    raise AssertionError(f"{url} not finished after {timeout} s")


def _rows(settings, table) -> int:
    with session_scope(settings) as s:
        return s.execute(select(func.count()).select_from(table)).scalar_one()


def test_a_targeted_job_stores_only_grains_inside_the_box(served, tiny_boxes):
    client, settings = served
    box = tiny_boxes["wide"].as_params()
    body = {"n": 6, "seed": 4, **box}
    first = client.post("/grains:generate", json=body, headers={"Idempotency-Key": "targeted-1"})
    assert first.status_code == 202, first.text
    assert first.json()["params"]["box"] == box and (first.json()["attempts"], first.json()["hits"]) == (0, 0)
    again = client.post("/grains:generate", json=body, headers={"Idempotency-Key": "targeted-1"})
    assert again.headers["Idempotent-Replayed"] == "true" and again.json() == first.json()
    job = _finished(client, first.json()["url"])
    assert (job["status"], job["n_done"], job["batches"]) == ("done", 6, {"total": 2, "done": 2, "failed": 0})
    assert job["attempts"] >= job["hits"] >= 6 and job["yield"] == pytest.approx(job["hits"] / job["attempts"])
    grains = client.get(job["grains_url"]).json()["items"]
    assert len(grains) == 6 and all(box["d_min"] <= g["D_mm"] <= box["d_max"] for g in grains)
    assert generation.run_batch(settings, job["id"], 0) is None  # a batch run again inserts nothing
    with session_scope(settings) as s:
        assert s.execute(select(func.count()).select_from(Grain).where(Grain.job_id == job["id"])).scalar_one() == 6
    plain = client.post("/grains:generate", json={"n": 1}).json()
    assert "box" not in plain["params"] and (plain["attempts"], plain["hits"], plain["yield"]) == (None, None, None)


def test_a_targeted_job_at_its_attempt_cap_fails_with_its_yield(served, tiny_boxes):
    client, _ = served
    narrow = tiny_boxes["narrow"]
    cfe = ",".join(f"{getattr(narrow, f'{a}_min')}:{getattr(narrow, f'{a}_max')}" for a in "cfe")
    r = client.post("/grains:generate", json={"n": 2, "seed": 1, "cfe": cfe, "convexity_min": narrow.convexity_min,
                                              "convexity_max": narrow.convexity_max})
    assert r.status_code == 202, r.text
    assert r.json()["params"]["box"] == narrow.as_params()
    job = _finished(client, r.json()["url"])
    assert (job["status"], job["n_done"], job["attempts"], job["hits"], job["yield"]) == ("failed", 0, 40, 0, 0.0)
    assert job["error"] == "batch 0: attempt cap reached: 0 of 2 grains inside the box after 40 attempts (yield 0.0 %)"


@pytest.mark.parametrize("bounds, field, words", [
    ({"d_min": 0.3, "d_max": 0.2}, "d_min", "greater than d_max"),
    ({"c_min": 0.6, "c_max": 0.4}, "c_min", "greater than c_max"),
    ({"cfe": "0.6:0.4,,"}, "cfe", "greater than c_max"),
    ({"c_max": 1.5}, "c_max", "less than or equal to 1"),
    ({"convexity_min": -0.1}, "convexity_min", "greater than or equal to 0"),
    ({"cfe": "0.2:1.3,,"}, "cfe", "[0, 1]"),
    ({"d_min": -0.1}, "d_min", "greater than or equal to 0"),
    ({"d_min": True}, "d_min", "valid number"),
    ({"cfe": "0.3:0.5,,", "c_min": 0.3}, "cfe", "either cfe or c_min"),
    ({"d_min": 5.0, "d_max": 6.0}, "box", "no training grain of the model lies in this box; the model knows D_mm"),
])
def test_bad_boxes_are_422_and_queue_nothing(served, bounds, field, words):
    client, settings = served
    jobs_before = _rows(settings, Job)
    r = client.post("/grains:generate", json={"n": 4, **bounds}, headers={"Idempotency-Key": f"bad-{field}"})
    assert r.status_code == 422, r.text
    error = next(d for d in r.json()["detail"] if d["loc"] == ["body", field])
    assert words in error["msg"]
    if field == "box":  # the ranges the model knows, for a client to read
        assert set(error["ctx"]["ranges"]) == {"D_mm", "C", "F", "E", "convexity"}
    assert _rows(settings, Job) == jobs_before
    with session_scope(settings) as s:
        assert s.get(IdempotencyKey, (ANONYMOUS, f"bad-{field}")) is None


def test_a_box_for_an_unconditional_model_is_422(unconditional):
    client, settings = unconditional
    r = client.post("/grains:generate", json={"n": 4, "d_min": 0.2})
    assert r.status_code == 422
    assert r.json()["detail"][0]["loc"] == ["body", "model"] and "is unconditional" in r.json()["detail"][0]["msg"]
    assert _rows(settings, Job) == 0
    assert client.post("/grains:generate", json={"n": 4}).status_code == 202  # untargeted: as before
