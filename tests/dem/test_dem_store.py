"""Clumps stored beside the grains in the catalog (SQLite; the same migration runs on PostgreSQL in the
integration tests): computed once, read back identical."""

import json

import numpy as np


def add_grains(settings, n: int) -> list[str]:
    """n ellipsoid grains of D about 0.3 mm in the catalog; returns their ids."""
    from dem_grains import ellipsoids

    from sandgen.catalog.db import session_scope
    from sandgen.catalog.models import Grain
    from sandgen.catalog.storage import encode_mesh
    from sandgen.geometry.metrics import grain_metrics

    ids = []
    with session_scope(settings) as s:
        for i, (v, f) in enumerate(ellipsoids(n, 0.3, seed=1)):
            m = grain_metrics(v, f)
            g = Grain(model_version="test-model", batch_index=0, sample_index=i, seed=0, d=m["D"], c=m["C"],
                      f=m["F"], e=m["E"], volume=m["volume"], area=m["area"], watertight=m["watertight"],
                      n_vertices=m["n_vertices"], mesh=encode_mesh(v, f))
            s.add(g)
            s.flush()
            ids.append(g.id)
    return ids


def test_clumps_are_computed_once_and_read_back(tmp_path):
    from sandgen.catalog.db import session_scope, upgrade
    from sandgen.catalog.models import GrainClump
    from sandgen.catalog.queries import get_grain
    from sandgen.catalog.storage import decode_mesh
    from sandgen.config import Settings
    from sandgen.dem.store import catalog_clumps, stored_clumps

    (tmp_path / "model").mkdir()
    (tmp_path / "model" / "model.json").write_text(json.dumps({"version": "test-model"}))
    settings = Settings(sandgen_data_dir=tmp_path, sandgen_model_dir=tmp_path / "model", database_url=None,
                        celery_broker_url=None, sandgen_embedded_worker=False)
    upgrade(settings.catalog_url)
    ids = add_grains(settings, 3)
    with session_scope(settings) as s:
        grains = []
        for gid in ids:
            v, f = decode_mesh(get_grain(s, gid, with_mesh=True).mesh)
            grains.append((gid, v, f, None))
        calls = []
        first = catalog_clumps(s, grains, 0.6, progress=lambda k, n: calls.append((k, n)))
    assert calls[-1] == (3, 3)
    with session_scope(settings) as s:
        assert s.query(GrainClump).count() == 3
        again = catalog_clumps(s, grains, 0.6, progress=lambda k, n: calls.append("recomputed"))
        assert "recomputed" not in calls
        assert stored_clumps(s, ids, 0.7) == {}  # another accuracy is another clump
    for gid in ids:
        assert np.array_equal(first[gid].centres, again[gid].centres) and np.array_equal(first[gid].radii, again[gid].radii)
        assert again[gid].errors == first[gid].errors and again[gid].errors["n_spheres"] == len(again[gid].radii)
