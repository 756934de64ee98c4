"""Routes over a seeded catalog: listing, filters, pages, CSV, meshes, statistics, health."""

import csv
import io

import numpy as np
import pytest
import trimesh

from sandgen.geometry.metrics import grain_metrics
from sandgen.geometry.stats import summary


def _all(client, params):
    items, cursor = [], None
    while True:
        page = client.get("/grains", params={**params, **({"cursor": cursor} if cursor else {}), "limit": 40}).json()
        items += page["items"]
        cursor = page["next_cursor"]
        if cursor is None:
            return items


def _keep(m, d=(None, None), c=(None, None), f=(None, None), e=(None, None)):
    keep = np.ones(len(m), bool)
    for col, (lo, hi) in enumerate((d, c, f, e)):
        keep &= (m[:, col] >= lo if lo is not None else True) & (m[:, col] <= hi if hi is not None else True)
    return keep


def test_region_query_returns_exactly_the_matching_grains(client, api_catalog):
    _, _, m = api_catalog
    items = _all(client, {"d_min": 0.12, "d_max": 0.4, "cfe": "0.35:0.8,:0.45,0.05:"})
    keep = _keep(m, (0.12, 0.4), (0.35, 0.8), (None, 0.45), (0.05, None))
    assert 0 < len(items) == keep.sum() < len(m)
    np.testing.assert_allclose(sorted(g["D_mm"] for g in items), np.sort(m[keep, 0]))
    assert [g["D_mm"] for g in items] == sorted(g["D_mm"] for g in items)
    same = _all(client, {"d_min": 0.12, "d_max": 0.4, "c_min": 0.35, "c_max": 0.8, "f_max": 0.45, "e_min": 0.05})
    assert [g["id"] for g in same] == [g["id"] for g in items]


def test_descending_order_and_job_filter(client, api_catalog):
    _, job_id, m = api_catalog
    items = _all(client, {"order": "desc", "job": job_id})
    assert len(items) == len(m)
    assert [g["D_mm"] for g in items] == sorted((g["D_mm"] for g in items), reverse=True)
    assert client.get("/grains", params={"job": "other"}).json() == {"items": [], "next_cursor": None}


def test_csv_listing(client, api_catalog):
    _, _, m = api_catalog
    r = client.get("/grains", params={"format": "csv", "d_max": 0.2, "limit": 1000})
    assert r.headers["content-type"].startswith("text/csv")
    rows = list(csv.DictReader(io.StringIO(r.text)))
    assert len(rows) == _keep(m, (None, 0.2)).sum()
    assert {"id", "D_mm", "C", "F", "E", "volume", "area"} <= set(rows[0])
    assert "x-next-cursor" not in r.headers
    paged = client.get("/grains", params={"format": "csv", "limit": 5})
    assert len(list(csv.DictReader(io.StringIO(paged.text)))) == 5 and paged.headers["x-next-cursor"]


@pytest.mark.parametrize("fmt", ["stl", "ply", "obj"])
def test_mesh_downloads_load_with_the_catalogued_measures(client, fmt):
    grain = client.get("/grains", params={"limit": 1, "d_min": 0.2}).json()["items"][0]
    r = client.get(grain["mesh_url"], params={"format": fmt})
    assert r.status_code == 200
    mesh = trimesh.load(io.BytesIO(r.content), file_type=fmt, process=fmt == "stl", force="mesh")
    m = grain_metrics(np.asarray(mesh.vertices), np.asarray(mesh.faces))
    for key, api_key in zip("DCFE", ("D_mm", "C", "F", "E")):
        assert m[key] == pytest.approx(grain[api_key], abs=1e-5), key


def test_one_grain(client):
    grain = client.get("/grains", params={"limit": 1}).json()["items"][0]
    assert client.get(f"/grains/{grain['id']}").json() == grain


def test_stats_equal_the_geometry_summary_of_the_filtered_set(client, api_catalog):
    _, _, m = api_catalog
    got = client.get("/stats", params={"d_min": 0.15, "cfe": "0.4:,,"}).json()
    keep = _keep(m, (0.15, None), (0.4, None))
    want = summary(*(m[keep, i] for i in range(4)))
    assert got["count"] == want["count"] == keep.sum()
    for part in ("size", "shape"):
        assert got[part] == pytest.approx(want[part], rel=1e-9)
    assert client.get("/stats", params={"d_min": 9}).json() == {
        "count": 0, "size": None, "shape": None, "descriptors": None, "method": "exact", "sample_fraction": None,
        "sample_size": None, "confidence": None, "bounds": None}


def test_convexity_filter_on_grains_and_stats(client, api_catalog):
    _, _, m = api_catalog
    lo, hi = np.percentile(m[:, 4], [25, 80])
    items = _all(client, {"convexity_min": lo, "convexity_max": hi, "d_max": 0.4})
    keep = (m[:, 4] >= lo) & (m[:, 4] <= hi) & (m[:, 0] <= 0.4)
    assert 0 < len(items) == keep.sum() < len(m)
    assert all(lo <= g["convexity"] <= hi for g in items)
    assert {"flatness", "elongation", "sphericity", "convexity"} <= set(items[0])
    got = client.get("/stats", params={"convexity_min": lo, "convexity_max": hi, "d_max": 0.4}).json()
    assert got["count"] == keep.sum()
    assert got["descriptors"]["convexity_median"] == pytest.approx(np.median(m[keep, 4]), rel=1e-9)


def test_health_and_readiness_reasons(client):
    assert client.get("/healthz").json() == {"status": "ok"}
    r = client.get("/readyz")
    assert r.status_code == 503  # no model and no worker in this app
    body = r.json()
    assert body["checks"]["database"] == "ok"
    assert "model" in body["checks"]["model"] and "embedded worker not started" in body["checks"]["broker"]
