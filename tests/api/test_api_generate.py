"""POST /grains:generate writes the job and its batches before anything runs (no worker in this app)."""

import json

import pytest
from fastapi.testclient import TestClient

from sandgen.catalog import jobs
from sandgen.catalog.db import engine_for, session_scope, upgrade
from sandgen.catalog.models import Job
from sandgen.config import Settings
from sandgen.runtime.seeding import batch_seed
from services.api.app import create_app


@pytest.fixture
def gen_client(tmp_path, tiny_model_dir):
    settings = Settings(database_url=f"sqlite:///{tmp_path / 'c.sqlite'}", celery_broker_url=None,
                        sandgen_data_dir=tmp_path, sandgen_embedded_worker=False, sandgen_model_dir=tiny_model_dir)
    upgrade(settings.catalog_url)
    with TestClient(create_app(settings)) as c:
        yield c, settings
    engine_for(settings.catalog_url).dispose()


def test_job_and_batches_are_queued_with_derived_seeds(gen_client, tiny_model_dir):
    client, settings = gen_client
    r = client.post("/grains:generate", json={"n": 300, "seed": 9, "steps": 4, "sampler": "respaced"})
    assert r.status_code == 202
    job = r.json()
    assert r.headers["location"] == job["url"] and job["url"].endswith(f"/jobs/{job['id']}")
    assert (job["status"], job["n_requested"], job["n_done"], job["progress"]) == ("queued", 300, 0, 0.0)
    assert job["batches"] == {"total": 3, "done": 0, "failed": 0}
    assert job["params"] == {"n": 300, "seed": 9, "steps": 4, "sampler": "respaced", "backend": None,
                            "model": tiny_model_dir.name}  # the default model, by name
    assert client.get(job["url"]).json()["id"] == job["id"]
    with session_scope(settings) as s:
        batches = jobs.job_batches(s, job["id"])
        card = json.loads((tiny_model_dir / "model.json").read_text())
        assert s.get(Job, job["id"]).model_version == job["model_version"] == card["version"]
    assert [(b.n, b.seed, b.status) for b in batches] == [(128, batch_seed(9, 0), "pending"),
                                                          (128, batch_seed(9, 1), "pending"),
                                                          (44, batch_seed(9, 2), "pending")]


def test_model_by_name_and_random_seed(gen_client, tiny_model_dir):
    client, _ = gen_client
    a = client.post("/grains:generate", json={"n": 1, "model": tiny_model_dir.name}).json()
    b = client.post("/grains:generate", json={"n": 1}).json()
    assert a["model_version"] == b["model_version"]
    assert isinstance(a["params"]["seed"], int) and a["params"]["seed"] != b["params"]["seed"]
