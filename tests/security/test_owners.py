"""Owners of jobs and assemblies: deficit jobs inherit the assembly's key and count against its cap,
deficits are sized by the expected need, impossible ranges are refused, only the owner (or an admin)
sees or cancels an object, and cancelling releases the quota. Real app, SQLite catalog, no worker."""

import json
import math

import pytest
from fastapi.testclient import TestClient
from sqlalchemy import func, select

from sandgen.catalog import jobs
from sandgen.catalog.db import engine_for, session_scope, upgrade
from sandgen.catalog.models import ApiKey, Assembly, Grain, Job, JobOwner
from sandgen.config import Settings
from sandgen.paths import DEFAULT_MODEL_DIR
from sandgen.security.keystore import create_key
from sandgen.security.quota import queued_work
from sandgen.testing.catalog import ellipsoid_grains
from sandgen.testing.reliability import record_bad_input
from services.api.app import create_app
from services.worker.assembly_job import run_assembly

PAPER = {"container": {"diameter_mm": 1.4, "height_mm": 2.5}, "size": {"d_min": 0.2, "d_max": 0.3}}


@pytest.fixture
def f50_card_dir(tmp_path):
    """A model folder holding the shipped model's card as an unconditional model's (its statistics are
    what the deficit of an unconditional model is judged by; a conditional one targets its deficit,
    tests/assembly/test_asm_targeted_deficit.py)."""
    model = tmp_path / "f50-card"
    model.mkdir()
    card = json.loads((DEFAULT_MODEL_DIR / "model.json").read_text())
    card.pop("condition", None)
    card["denoiser"]["condition"] = 0
    (model / "model.json").write_text(json.dumps(card))
    return model


@pytest.fixture
def app(tmp_path, f50_card_dir):
    """(settings, client, keys) over an empty SQLite catalog with keys required; keys: name -> (id, token)."""
    settings = Settings(database_url=f"sqlite:///{tmp_path / 'catalog.sqlite'}", celery_broker_url=None,
                        sandgen_data_dir=tmp_path, sandgen_embedded_worker=False, sandgen_model_dir=f50_card_dir,
                        sandgen_require_keys=True, sandgen_max_queued_grains=5000)
    upgrade(settings.catalog_url)
    keys = {}
    with session_scope(settings) as s:
        for name, scopes, cap in [("alice", "generate,assemble", None), ("bob", "generate,assemble", None),
                                  ("small", "assemble", 100), ("admin", "admin", None)]:
            row, token = create_key(s, name, scopes, max_queued_grains=cap)
            keys[name] = (row.id, token)
    with TestClient(create_app(settings)) as client:
        yield settings, client, keys
    engine_for(settings.catalog_url).dispose()


def _h(keys, name):
    return {"X-API-Key": keys[name][1]}


def _queued(settings, key_id):
    with session_scope(settings) as s:
        return queued_work(s, key_id)


def test_deficit_job_is_sized_by_need_owned_and_counted(app):
    settings, client, keys = app
    r = client.post("/assemblies", json=PAPER, headers=_h(keys, "alice"))
    assert r.status_code == 202, r.text
    aid = r.json()["id"]
    assert run_assembly(aid, settings) == "waiting_for_grains"
    with session_scope(settings) as s:
        a = s.get(Assembly, aid)
        job = s.get(Job, a.generation_job_id)
        owner = s.get(JobOwner, job.id)
        n = job.n_requested
    print(json.dumps({"paper_container_d_0.2_0.3_generated": n}))
    assert owner is not None and owner.api_key_id == keys["alice"][0]
    assert _queued(settings, keys["alice"][0]) == n
    assert 500 <= n <= 4000  # the pour takes about 1,000 grains; 10,000 were generated before


def test_empty_catalog_default_request_asks_for_about_its_own_count(app):
    settings, client, keys = app
    aid = client.post("/assemblies", json={}, headers=_h(keys, "alice")).json()["id"]
    assert run_assembly(aid, settings) == "waiting_for_grains"
    with session_scope(settings) as s:
        n = s.get(Job, s.get(Assembly, aid).generation_job_id).n_requested
    assert 500 <= n <= 2500  # about 1.2 x the expected count: no range to miss


def test_impossible_ranges_and_overdrafts_are_refused_up_front(app):
    settings, client, keys = app
    cases = [
        ({"size": {"d_min": 5.0, "d_max": 6.0}}, "alice", 422, "too rarely"),  # the model makes D <= 0.45 mm
        ({"size": {"d_min": 0.44, "d_max": 0.45}, "shape": {"C": [0.9, 1.0]}}, "alice", 422, "too rarely"),
        (PAPER, "small", 429, "cap of 100"),
    ]
    answers = [client.post("/assemblies", json=body, headers=_h(keys, who)) for body, who, _, _ in cases]
    record_bad_input("assembly_amplification", [r.status_code for r in answers])
    for (body, who, status, words), r in zip(cases, answers):
        assert r.status_code == status and words in r.text, (body, r.text)
    with session_scope(settings) as s:
        assert s.execute(select(func.count()).select_from(Assembly)).scalar_one() == 0


def test_a_later_round_over_the_cap_fails_the_assembly_and_queues_nothing(app):
    settings, client, keys = app
    aid = client.post("/assemblies", json=PAPER, headers=_h(keys, "alice")).json()["id"]
    with session_scope(settings) as s:  # the key's cap shrinks after the request was accepted
        s.get(ApiKey, keys["alice"][0]).max_queued_grains = 10
    assert run_assembly(aid, settings) == "failed"
    with session_scope(settings) as s:
        assert "cap of 10" in s.get(Assembly, aid).error
        assert s.execute(select(func.count()).select_from(Job)).scalar_one() == 0


def test_only_the_owner_or_an_admin_sees_and_cancels(app):
    settings, client, keys = app
    aid = client.post("/assemblies", json=PAPER, headers=_h(keys, "alice")).json()["id"]
    run_assembly(aid, settings)
    with session_scope(settings) as s:
        job_id = s.get(Assembly, aid).generation_job_id
    foreign = [
        client.get(f"/assemblies/{aid}", headers=_h(keys, "bob")),
        client.get(f"/assemblies/{aid}/bundle", headers=_h(keys, "bob")),
        client.get(f"/jobs/{job_id}", headers=_h(keys, "bob")),
        client.post(f"/assemblies/{aid}:cancel", headers=_h(keys, "bob")),
        client.post(f"/jobs/{job_id}:cancel", headers=_h(keys, "bob")),
        client.get(f"/assemblies/{aid}"),
        client.get(f"/jobs/{job_id}"),
        client.post(f"/jobs/{job_id}:cancel"),
    ]
    record_bad_input("foreign_objects", [r.status_code for r in foreign])
    assert [r.status_code for r in foreign] == [404] * 5 + [401] * 3
    assert all("no such" in r.json()["detail"] for r in foreign[:5])
    for who in ("alice", "admin"):
        assert client.get(f"/assemblies/{aid}", headers=_h(keys, who)).status_code == 200
        assert client.get(f"/jobs/{job_id}", headers=_h(keys, who)).json()["params"]["for_assembly"] == aid
    assert _queued(settings, keys["alice"][0]) > 0
    r = client.post(f"/assemblies/{aid}:cancel", headers=_h(keys, "alice"))
    assert r.status_code == 200 and r.json()["status"] == "cancelled"
    assert client.get(f"/jobs/{job_id}", headers=_h(keys, "alice")).json()["status"] == "cancelled"
    assert _queued(settings, keys["alice"][0]) == 0  # the quota is released
    with session_scope(settings) as s:
        assert {b.status for b in jobs.job_batches(s, job_id)} == {"cancelled"}
    again = client.post(f"/assemblies/{aid}:cancel", headers=_h(keys, "admin"))
    assert again.status_code == 409 and "cancelled" in again.json()["detail"]
    assert run_assembly(aid, settings) == "cancelled"


def test_cancelling_a_job_stores_nothing_of_its_running_batch(app):
    settings, client, keys = app
    r = client.post("/grains:generate", json={"n": 300, "seed": 1}, headers=_h(keys, "bob"))
    job_id = r.json()["id"]
    assert _queued(settings, keys["bob"][0]) == 300
    with session_scope(settings) as s:
        assert jobs.start_batch(s, job_id, 0, "test") is not None  # batch 0 is running when the cancel comes
    r = client.post(f"/jobs/{job_id}:cancel", headers=_h(keys, "admin"))
    assert r.status_code == 200 and r.json()["status"] == "cancelled"
    assert _queued(settings, keys["bob"][0]) == 128  # the running batch counts until it stops
    records = ellipsoid_grains(128, seed=2, subdivisions=1)
    with session_scope(settings) as s:
        assert not jobs.complete_batch(s, job_id, 0, records)  # it finishes after the cancel: nothing stored
        assert jobs.start_batch(s, job_id, 1, "test") is None  # a redelivered unstarted batch is dropped
    with session_scope(settings) as s:
        job = s.get(Job, job_id)
        assert job.status == "cancelled" and job.n_done == 0
        assert s.execute(select(func.count()).select_from(Grain)).scalar_one() == 0
        statuses = [b.status for b in jobs.job_batches(s, job_id)]
    assert statuses == ["cancelled", "cancelled", "cancelled"]
    assert _queued(settings, keys["bob"][0]) == 0
    assert client.post(f"/jobs/{job_id}:cancel", headers=_h(keys, "bob")).status_code == 409


def test_assembly_plan_command_prints_what_a_request_would_generate(tmp_path, f50_card_dir, monkeypatch):
    from typer.testing import CliRunner

    from services.cli.main import app

    monkeypatch.setenv("SANDGEN_DATA_DIR", str(tmp_path / "plan"))
    monkeypatch.setenv("SANDGEN_MODEL_DIR", str(f50_card_dir))
    for var in ("DATABASE_URL", "CELERY_BROKER_URL"):
        monkeypatch.delenv(var, raising=False)
    runner = CliRunner()
    plan = json.loads(runner.invoke(app, ["assembly-plan", "--d-min", "0.2", "--d-max", "0.3", "--json"]).stdout)
    assert plan["have"] == 0 and plan["judged_from"] == "card:generated" and not plan["refused_422"]
    assert plan["generate"] == math.ceil(1.2 * plan["needed"] / plan["match_fraction"])
    rare = json.loads(runner.invoke(app, ["assembly-plan", "--d-min", "5", "--d-max", "6", "--json"]).stdout)
    assert rare["refused_422"]
