import numpy as np
import pytest

from sandgen.data.synth import synth_grains
from sandgen.geometry.meshing import mesh_points, radial_triangulation
from sandgen.geometry.metrics import grain_metrics, is_watertight
from sandgen.geometry.template import sphere_template


def _check_closed(res, points):
    assert res.watertight and is_watertight(res.faces, len(res.vertices))
    assert len(res.faces) == 2 * len(res.vertices) - 4  # one closed genus-0 surface
    m = grain_metrics(res.vertices, res.faces)
    assert m["volume"] > 0
    # Vertices are input points (ball pivoting may drop at most 1 %).
    assert len(res.vertices) >= 0.99 * len(points)
    d = np.min(np.linalg.norm(res.vertices[:, None] - points[None], axis=-1), axis=1)
    assert d.max() < 1e-9 * np.abs(points).max()


def test_synthetic_clouds_give_closed_meshes_close_to_the_truth():
    verts, faces = synth_grains(12, seed=5)
    outcomes = set()
    for v in verts:
        cloud = v[np.random.default_rng(0).permutation(600)]
        res = mesh_points(cloud)
        assert res.outcome in ("ball_pivoting", "repaired")
        _check_closed(res, cloud)
        truth, got = grain_metrics(v, faces), grain_metrics(res.vertices, res.faces)
        assert got["volume"] == pytest.approx(truth["volume"], rel=0.03)
        assert got["C"] == pytest.approx(truth["C"], abs=0.03)
        outcomes.add(res.outcome)
    assert outcomes == {"ball_pivoting", "repaired"}  # both paths are exercised on this set


def test_sphere_cloud_meshes_by_ball_pivoting():
    res = mesh_points(sphere_template(600).directions * 0.2)
    assert res.outcome == "ball_pivoting"
    _check_closed(res, sphere_template(600).directions * 0.2)


def test_radial_triangulation_from_the_star_centre_is_the_template():
    v, faces = synth_grains(1, seed=4)
    got = radial_triangulation(v[0], np.zeros(3))
    canon = lambda f: {tuple(np.roll(t, -int(np.argmin(t)))) for t in f}  # noqa: E731
    assert got is not None and canon(got) == canon(faces)


def test_volumetric_cloud_fails_loudly():
    # Points filling a ball, not lying on a surface: neither path may pretend it is a grain.
    pts = np.random.default_rng(2).normal(size=(600, 3)) * 0.1
    res = mesh_points(pts)
    assert res.outcome == "failed" and not res.watertight and len(res.faces) == 0 and len(res.vertices) == 0


def test_noisy_surface_is_refused_by_the_repair():
    v, _ = synth_grains(1, seed=0)
    noisy = v[0] + np.random.default_rng(0).normal(size=(600, 3)) * 0.2 * np.abs(v[0]).max()
    assert radial_triangulation(noisy, noisy.mean(axis=0)) is None
    assert radial_triangulation(v[0], v[0].mean(axis=0)) is not None


def test_bad_points_are_refused():
    with pytest.raises(ValueError):
        mesh_points(np.zeros((3, 3)))
    with pytest.raises(ValueError):
        mesh_points(np.full((10, 3), np.nan))


def test_concurrent_threads_are_serialised_not_fatal():
    # Unlocked, PyMeshLab from several threads at once aborts the interpreter (double free); run the
    # check in a child process so a regression fails this test instead of killing the test run.
    import subprocess
    import sys

    code = (
        "import threading\n"
        "from sandgen.data.synth import synth_grains\n"
        "from sandgen.geometry.meshing import mesh_points\n"
        "v, _ = synth_grains(15, seed=0)\n"
        "out = []\n"
        "ts = [threading.Thread(target=lambda: out.extend(mesh_points(x).outcome for x in v)) for _ in range(3)]\n"
        "[t.start() for t in ts]; [t.join() for t in ts]\n"
        "print(len(out), sum(o != 'failed' for o in out))\n"
    )
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=240)
    assert run.returncode == 0, run.stderr[-2000:]
    assert run.stdout.split() == ["45", "45"]
