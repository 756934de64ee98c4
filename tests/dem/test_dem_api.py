"""DEM exports through POST /assemblies and the worker: bad requests are 422 naming the field with
nothing queued; a good one's bundle carries the decks and its clumps are stored once in the catalog
(SQLite catalog, real pour, no mocks)."""

import io
import json
import zipfile

import pytest

POUR_CONTAINER = {"diameter_mm": 0.9, "height_mm": 0.45}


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


@pytest.fixture
def client(settings):
    from fastapi.testclient import TestClient

    from services.api.app import create_app

    with TestClient(create_app(settings)) as c:
        yield c


def count(settings, model) -> int:
    from sqlalchemy import func, select

    from sandgen.catalog.db import session_scope

    with session_scope(settings) as s:
        return s.execute(select(func.count()).select_from(model)).scalar_one()


@pytest.mark.parametrize("body, field", [
    ({"exports": ["lammps", "pfc"]}, "exports"),
    ({"exports": "lammps"}, "exports"),
    ({"exports": ["yade"], "clump_accuracy": 1.2}, "clump_accuracy"),
    ({"exports": ["yade"], "clump_accuracy": 0.1}, "clump_accuracy"),
])
def test_bad_exports_are_422_naming_the_field_and_queue_nothing(client, settings, body, field):
    from sandgen.catalog.models import Assembly

    r = client.post("/assemblies", json={"container": POUR_CONTAINER, **body})
    assert r.status_code == 422, r.text
    assert any(field in d["loc"] for d in r.json()["detail"]), r.text
    assert count(settings, Assembly) == 0


def test_exports_ride_in_the_bundle_and_clumps_are_stored(client, settings):
    from test_dem_store import add_grains

    from sandgen.catalog.models import GrainClump
    from services.worker.assembly_job import run_assembly

    add_grains(settings, 50)
    body = {"container": POUR_CONTAINER, "seed": 2, "exports": ["spheres", "lammps"], "clump_accuracy": 0.5}
    aid = client.post("/assemblies", json=body).json()["id"]
    assert run_assembly(aid, settings) == "done"
    got = client.get(f"/assemblies/{aid}").json()
    assert got["params"]["exports"] == ["spheres", "lammps"]
    m = got["metrics"]
    assert m["dem"]["codes"] == ["lammps", "spheres"] and m["dem"]["grains"] == m["grains"]
    with zipfile.ZipFile(io.BytesIO(client.get(got["bundle_url"]).content)) as z:
        names = set(z.namelist())
        assert {"dem/lammps/in.settle", "dem/lammps/data.clumps", "dem/spheres/spheres.csv"} <= names
        assert not any(n.startswith("dem/yade/") for n in names)
        rows = z.read("dem/spheres/spheres.csv").decode().splitlines()
        assert rows[0] == "grain,sphere,x_m,y_m,z_m,r_m" and len(rows) - 1 == m["dem"]["spheres"]
    assert count(settings, GrainClump) == m["grains"]  # one clump per grain used, kept for the next assembly
