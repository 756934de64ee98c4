"""The Blender pour end to end (a child process), its checks, and its failures as reasons.

Pours are kept small: tens of grains, a low drop zone, a small container.
"""

import io
import json
import zipfile

import numpy as np
import pytest
from sandgen.assembly.deposition import Container, DepositionError, InterpenetrationError, PourParams, run_pour
from sandgen.assembly.metrics import MAX_INTERPENETRATION_D
from sandgen.assembly.pipeline import build_assembly
from sandgen.assembly.selection import PoolGrain
from sandgen.geometry.io import read_mesh

SMALL = Container(diameter_mm=1.0, height_mm=0.6)
LOW_DROP = {"drop_mm": (1.2, 2.4)}


def pool_of(meshes):
    return [PoolGrain(id=f"e{i}", vertices=v, faces=f) for i, (v, f) in enumerate(meshes)]


@pytest.fixture(scope="module")
def poured(make_grains, tmp_path_factory):
    out = tmp_path_factory.mktemp("pour") / "bundle.zip"
    events = []
    metrics = build_assembly(pool_of(make_grains(70, 0.3, seed=1)), SMALL, seed=2, fmt="stl", out_zip=out,
                             progress=events.append, params=PourParams(**LOW_DROP))
    return metrics, out, events


def test_pour_fills_the_container_and_passes_its_checks(poured):
    m, _, events = poured
    assert m["grains"] >= 10
    assert m["pour"]["fill_level_mm"] >= SMALL.height_mm
    assert 0.2 < m["porosity"] < 0.8 and 0.0 < m["porosity_central"] < 0.8
    assert m["CN"] > 1.0 and 0.0 <= m["transitivity"] <= 1.0 and 0.0 < m["density"] <= 1.0
    assert m["max_interpenetration_median_d"] < MAX_INTERPENETRATION_D
    cn = [m["CN_by_tolerance_median_d"][k] for k in sorted(m["CN_by_tolerance_median_d"], key=float)]
    assert cn == sorted(cn)  # a wider tolerance never loses contacts
    assert m["grain_stats"]["count"] == m["grains"]
    stages = [e["stage"] for e in events]
    assert stages[0] == "pour" and "measure" in stages and stages[-1] == "bundle"


def test_bundle_grains_lie_inside_the_container(poured, tmp_path):
    m, out, _ = poured
    with zipfile.ZipFile(out) as z:
        names = z.namelist()
        grains = sorted(n for n in names if n.startswith("grains/"))
        assert len(grains) == m["grains"]
        assert json.loads(z.read("metrics.json"))["porosity"] == pytest.approx(m["porosity"])
        z.extractall(tmp_path)
        rows = z.read("grains.csv").decode().splitlines()
    assert len(rows) == m["grains"] + 1
    tol = 0.05 * m["grain_stats"]["size"]["median"] + 0.01
    for name in grains:
        v, _ = read_mesh(tmp_path / name)
        assert np.hypot(v[:, 0], v[:, 1]).max() <= SMALL.radius_mm + tol
        assert v[:, 2].min() >= -tol
    assert all(not n.startswith("/") and ".." not in n for n in names)


def test_grains_csv_transforms_reproduce_the_world_meshes(poured, make_grains, tmp_path):
    from sandgen.assembly.metrics import centroid, world_vertices

    _, out, _ = poured
    source = {f"e{i}": mesh for i, mesh in enumerate(make_grains(70, 0.3, seed=1))}
    with zipfile.ZipFile(out) as z:
        import csv

        row = next(csv.DictReader(io.StringIO(z.read("grains.csv").decode())))
        v, f = source[row["source_id"]]
        local = v - centroid(v, f)
        q = np.array([[float(row[k]) for k in ("qw", "qx", "qy", "qz")]])
        p = np.array([[float(row[k]) for k in ("x", "y", "z")]])
        expected = world_vertices([local], p, q)[0]
        z.extract("grains/grain_0000.stl", tmp_path)
    got, _ = read_mesh(tmp_path / "grains" / "grain_0000.stl")
    assert got.shape == expected.shape
    order = lambda a: a[np.lexsort(np.round(a, 5).T)]
    assert np.abs(order(got) - order(expected)).max() < 1e-5  # float32 STL


def test_unsettled_pour_fails_with_reason_and_no_bundle(make_grains, tmp_path):
    out = tmp_path / "b.zip"
    with pytest.raises(DepositionError, match="did not settle"):
        build_assembly(pool_of(make_grains(40, 0.3, seed=4)), SMALL, seed=0, fmt="stl", out_zip=out,
                       params=PourParams(max_frames_per_wave=4, **LOW_DROP))
    assert not out.exists()


def test_a_pour_that_interpenetrates_is_poured_again_at_twice_the_substeps(make_grains, tmp_path, monkeypatch):
    from sandgen.assembly import pipeline

    calls = []

    def first_fails(*args, **kwargs):  # the real checks, after a first settled pour is held too deep
        calls.append(len(calls))
        if len(calls) == 1:
            raise InterpenetrationError("interpenetration 0.0154 mm between neighbours exceeds 5% of the median D")
        return real(*args, **kwargs)

    real = pipeline.measure
    monkeypatch.setattr(pipeline, "measure", first_fails)
    events = []
    m = build_assembly(pool_of(make_grains(24, 0.3, seed=6)), Container(0.6, 0.3), seed=1, fmt="stl",
                       out_zip=tmp_path / "b.zip", progress=events.append, params=PourParams(substeps=5, **LOW_DROP))
    assert len(calls) == 2 and m["pour"]["attempts"] == 2 and m["pour"]["substeps"] == 10
    repour = [e for e in events if e["stage"] == "repour"]
    assert len(repour) == 1 and repour[0]["substeps"] == 10 and "interpenetration" in repour[0]["reason"]
    assert (tmp_path / "b.zip").exists()


def test_hung_pour_times_out(make_grains):
    with pytest.raises(DepositionError, match="timed out"):
        meshes = make_grains(40, 0.3, seed=4)
        run_pour(meshes, np.full(40, 0.005), SMALL, 0.3, 30, PourParams(timeout_s=1.0))


def test_blender_crash_is_a_reason(make_grains):
    meshes = make_grains(5, 0.3, seed=4)
    with pytest.raises(DepositionError, match="Blender process failed"):
        run_pour(meshes, np.full(5, 0.005), SMALL, 0.3, 5, PourParams(extra={"solver_iterations": "many"}))


def test_small_pool_is_exhausted(make_grains):
    meshes = make_grains(4, 0.3, seed=5)
    with pytest.raises(DepositionError, match="pool exhausted"):
        run_pour(meshes, np.full(4, 0.005), SMALL, 0.3, 4, PourParams(**LOW_DROP))
