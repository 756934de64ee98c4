"""Assembly jobs through the catalog and the HTTP routes (SQLite catalog, real pours, no mocks)."""

import io
import json
import zipfile

import pytest

POUR_CONTAINER = {"diameter_mm": 1.0, "height_mm": 0.6}


@pytest.fixture
def settings(tmp_path):
    from sandgen.catalog.db import upgrade
    from sandgen.config import Settings

    model = tmp_path / "model"
    model.mkdir()
    (model / "model.json").write_text(json.dumps({"version": "test-model"}))
    (tmp_path / "data").mkdir()
    s = Settings(sandgen_data_dir=tmp_path / "data", sandgen_model_dir=model, sandgen_embedded_worker=False,
                 sandgen_require_keys=False, database_url=None, celery_broker_url=None)
    upgrade(s.catalog_url)
    return s


def add_grains(settings, meshes):
    from sandgen.catalog.db import session_scope
    from sandgen.catalog.models import Grain
    from sandgen.catalog.storage import encode_mesh
    from sandgen.geometry.metrics import grain_metrics

    with session_scope(settings) as s:
        for i, (v, f) in enumerate(meshes):
            m = grain_metrics(v, f)
            s.add(Grain(model_version="test-model", batch_index=0, sample_index=i, seed=0, d=m["D"], c=m["C"],
                        f=m["F"], e=m["E"], volume=m["volume"], area=m["area"], watertight=m["watertight"],
                        n_vertices=m["n_vertices"], mesh=encode_mesh(v, f)))


@pytest.fixture
def client(settings):
    from fastapi.testclient import TestClient

    from services.api.app import create_app

    with TestClient(create_app(settings)) as c:
        yield c


def test_post_pour_get_and_download(client, settings, make_grains):
    from services.worker.assembly_job import run_assembly

    add_grains(settings, make_grains(70, 0.3, seed=1))
    r = client.post("/assemblies", json={"container": POUR_CONTAINER, "seed": 2, "format": "ply"})
    assert r.status_code == 202, r.text
    body = r.json()
    assert body["status"] == "queued" and r.headers["Location"] == body["url"]
    aid = body["id"]
    assert client.get(f"/assemblies/{aid}/bundle").status_code == 409

    assert run_assembly(aid, settings) == "done"
    got = client.get(f"/assemblies/{aid}").json()
    assert got["status"] == "done" and got["progress"] == 1.0
    m = got["metrics"]
    assert m["grains"] >= 10 and 0.2 < m["porosity"] < 0.8 and m["CN"] > 1
    assert m["container"] == POUR_CONTAINER
    bundle = client.get(got["bundle_url"])
    assert bundle.status_code == 200 and bundle.headers["content-type"] == "application/zip"
    with zipfile.ZipFile(io.BytesIO(bundle.content)) as z:
        names = z.namelist()
        assert "assembly.ply" in names and "container.ply" in names and "manifest.json" in names
        assert sum(n.startswith("grains/") for n in names) == m["grains"]
        assert json.loads(z.read("manifest.json"))["source"]["source"] == "catalog"
    assert run_assembly(aid, settings) == "done"  # idempotent: no second pour


def test_missing_grains_are_generated_first(client, settings, make_grains):
    from services.worker.assembly_job import run_assembly
    from sandgen.catalog.db import session_scope
    from sandgen.catalog.models import Assembly, Job

    add_grains(settings, make_grains(5, 0.3, seed=1))
    aid = client.post("/assemblies", json={"container": POUR_CONTAINER, "size": {"d_min": 0.2, "d_max": 0.4}}).json()["id"]
    assert run_assembly(aid, settings) == "waiting_for_grains"
    with session_scope(settings) as s:
        a = s.get(Assembly, aid)
        job = s.get(Job, a.generation_job_id)
        assert job.status == "queued" and job.n_requested >= 30 and job.params["for_assembly"] == aid
        assert a.params["generation_rounds"] == 1
    got = client.get(f"/assemblies/{aid}").json()
    assert got["status"] == "waiting_for_grains" and got["generation_job_id"] == job.id
    assert run_assembly(aid, settings) == "waiting_for_grains"  # the job is still queued
    with session_scope(settings) as s:
        j = s.get(Job, job.id)
        j.status, j.error = "failed", "model crashed"
    assert run_assembly(aid, settings) == "failed"
    assert "model crashed" in client.get(f"/assemblies/{aid}").json()["error"]


def test_failed_pour_is_a_failed_assembly_with_reason(client, settings, make_grains):
    from services.worker.assembly_job import run_assembly

    add_grains(settings, make_grains(30, 0.3, seed=1))
    aid = client.post("/assemblies", json={"container": {"diameter_mm": 0.2, "height_mm": 0.3}}).json()["id"]
    assert run_assembly(aid, settings) == "failed"
    got = client.get(f"/assemblies/{aid}").json()
    assert "does not fit the container" in got["error"] and got["metrics"] is None
    r = client.get(f"/assemblies/{aid}/bundle")
    assert r.status_code == 409 and "failed" in r.json()["detail"]


def test_reference_source_needs_a_server_folder(client, settings):
    from sandgen.catalog.db import session_scope
    from sandgen.catalog.models import Assembly
    from services.worker.assembly_job import run_assembly

    r = client.post("/assemblies", json={"source": "reference"})  # refused when it arrives
    assert r.status_code == 422 and "SANDGEN_REFERENCE_DIR" in r.text
    with session_scope(settings) as s:  # one stored before the folder went away fails with the reason
        s.add(a := Assembly(status="queued", progress=0.0, params={"source": "reference"}))
        s.flush()
        aid = a.id
    assert run_assembly(aid, settings) == "failed"
    assert "SANDGEN_REFERENCE_DIR" in client.get(f"/assemblies/{aid}").json()["error"]


@pytest.mark.parametrize("body", [
    {"size": {"d_min": 0.3, "d_max": 0.2}},
    {"shape": {"C": [0.7, 0.2]}},
    {"shape": {"E": [0.1, 1.5]}},
    {"container": {"diameter_mm": -1}},
    {"source": "elsewhere"},
    {"format": "step"},
    {"colour": "red"},
])
def test_invalid_requests_are_422(client, body):
    assert client.post("/assemblies", json=body).status_code == 422


def test_unknown_assembly_is_404(client):
    assert client.get("/assemblies/nope").status_code == 404
    assert client.get("/assemblies/nope/bundle").status_code == 404


def test_deposition_task_runs_the_job(settings, monkeypatch):
    from sandgen.catalog.db import session_scope
    from sandgen.catalog.models import Assembly

    from services.worker.deposition import deposit_assembly

    monkeypatch.setenv("SANDGEN_DATA_DIR", str(settings.sandgen_data_dir))
    monkeypatch.setenv("SANDGEN_MODEL_DIR", str(settings.sandgen_model_dir))
    monkeypatch.delenv("DATABASE_URL", raising=False)
    with session_scope(settings) as s:
        a = Assembly(status="queued", params={"source": "reference"})
        s.add(a)
        s.flush()
        aid = a.id
    assert deposit_assembly.run(aid) == "failed"
    assert deposit_assembly.run("missing-id") is None


def test_running_assembly_is_left_to_its_worker_until_stale(settings):
    from datetime import timedelta

    from services.worker.assembly_job import MAX_ATTEMPTS, STALE_RUNNING_S, run_assembly
    from sandgen.catalog.db import session_scope
    from sandgen.catalog.models import Assembly, utcnow

    with session_scope(settings) as s:
        busy = Assembly(status="running", attempts=1, params={"source": "reference"}, updated_at=utcnow())
        lost = Assembly(status="running", attempts=MAX_ATTEMPTS, params={"source": "reference"},
                        updated_at=utcnow() - timedelta(seconds=STALE_RUNNING_S + 60))
        s.add_all([busy, lost])
        s.flush()
        busy_id, lost_id = busy.id, lost.id
    assert run_assembly(busy_id, settings) == "running"
    assert run_assembly(lost_id, settings) == "failed"
    with session_scope(settings) as s:
        assert "gave up after" in s.get(Assembly, lost_id).error
        assert s.get(Assembly, busy_id).attempts == 1


def test_missing_grains_without_a_model_fail_clearly(client, settings, tmp_path):
    from services.worker.assembly_job import run_assembly
    from sandgen.config import Settings

    no_model = Settings(**{**settings.model_dump(), "sandgen_model_dir": tmp_path / "absent"})
    aid = client.post("/assemblies", json={"size": {"d_min": 0.2, "d_max": 0.3}}).json()["id"]
    assert run_assembly(aid, no_model) == "failed"
    assert "no grains can be generated" in client.get(f"/assemblies/{aid}").json()["error"]


def test_estimated_volume_when_nothing_matches(settings, make_grains):
    from sandgen.assembly.catalog_source import estimated_volume
    from sandgen.assembly.selection import Filters
    from sandgen.catalog.db import session_scope

    with session_scope(settings) as s:
        assert estimated_volume(s, Filters(d_min=0.2, d_max=0.2)) == pytest.approx(0.15 * 0.2 ** 3)
    add_grains(settings, make_grains(10, 0.3, seed=1))
    with session_scope(settings) as s:
        small, large = estimated_volume(s, Filters(d_max=0.1)), estimated_volume(s, Filters(d_min=0.5))
        # Ellipsoids of D about 0.3: volume / D^3 = pi/6 x axis ratios, between 0.1 and 0.35.
        assert 0.1 * 0.1 ** 3 < small < 0.35 * 0.3 ** 3 and large > small
