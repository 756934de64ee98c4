"""Template grains (stand-in, imported) are stored as quantised vertices: downloaded and re-measured,
they give the catalogued D, C, F, E within 1e-4 relative; a mesh reference serves its grain's mesh."""

import io

import numpy as np
import pytest
import trimesh
from fastapi.testclient import TestClient

from sandgen.catalog import jobs
from sandgen.catalog.db import engine_for, session_scope, upgrade
from sandgen.catalog.models import new_id, utcnow
from sandgen.catalog.storage import mesh_reference
from sandgen.config import Settings
from sandgen.data.synth import synth_grains
from sandgen.geometry.metrics import batch_metrics, grain_metrics
from sandgen.testing.catalog import seed_catalog
from services.api.app import create_app


@pytest.fixture(scope="module")
def client(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("template")
    settings = Settings(database_url=f"sqlite:///{tmp / 'catalog.sqlite'}", celery_broker_url=None,
                        sandgen_data_dir=tmp, sandgen_embedded_worker=False, sandgen_model_dir=tmp / "no-model")
    upgrade(settings.catalog_url)
    verts, faces = synth_grains(12, seed=4)
    metrics = batch_metrics([(v, faces) for v in verts])
    seed_catalog(settings, [jobs.GrainRecord(i, v, faces, m) for i, (v, m) in enumerate(zip(verts, metrics))])
    with TestClient(create_app(settings)) as c:
        yield c
    engine_for(settings.catalog_url).dispose()


@pytest.mark.parametrize("fmt", ["ply", "obj"])
def test_downloaded_template_meshes_remeasure_within_1e_4(client, fmt):
    items = client.get("/grains", params={"limit": 12}).json()["items"]
    assert len(items) == 12
    for grain in items:
        r = client.get(grain["mesh_url"], params={"format": fmt})
        assert r.status_code == 200
        mesh = trimesh.load(io.BytesIO(r.content), file_type=fmt, process=False, force="mesh")
        assert len(mesh.vertices) == 600
        m = grain_metrics(np.asarray(mesh.vertices, dtype=np.float64), np.asarray(mesh.faces))
        for key, api_key in zip("DCFE", ("D_mm", "C", "F", "E")):
            assert abs(m[key] - grain[api_key]) <= 1e-4 * abs(grain[api_key]), (key, m[key], grain[api_key])


def test_a_mesh_reference_serves_the_referenced_grains_mesh(client):
    source = client.get("/grains", params={"limit": 1}).json()["items"][0]
    settings = client.app.state.settings
    with session_scope(settings) as s:
        metrics = jobs.metric_values({"D": source["D_mm"], **{k: source[k] for k in ("C", "F", "E", "volume", "area")},
                                      "watertight": True, "n_vertices": 600})
        jobs.insert_rows(s, [jobs.grain_row(new_id(), "bench", None, 0, 0, 0, metrics,
                                            mesh_reference(source["id"]), utcnow())])
    ref = next(g for g in client.get("/grains", params={"model_version": "bench"}).json()["items"])
    assert client.get(ref["mesh_url"], params={"format": "ply"}).content == \
        client.get(source["mesh_url"], params={"format": "ply"}).content


def test_a_mesh_reference_to_a_missing_grain_is_a_clear_410(client):
    settings = client.app.state.settings
    with session_scope(settings) as s:
        metrics = jobs.metric_values({"D": 0.2, "C": 0.5, "F": 0.3, "E": 0.2, "volume": 0.001, "area": 0.1,
                                      "watertight": True, "n_vertices": 600})
        jobs.insert_rows(s, [jobs.grain_row(new_id(), "dangling", None, 0, 0, 0, metrics,
                                            mesh_reference(new_id()), utcnow())])
    ref = client.get("/grains", params={"model_version": "dangling"}).json()["items"][0]
    r = client.get(ref["mesh_url"])
    assert r.status_code == 410 and "no stored mesh" in r.json()["detail"]
