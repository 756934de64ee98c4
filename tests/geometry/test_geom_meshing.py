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
    canon = lambda f: {tuple(np.roll(t, -int(np.argmin(t)))) for t in f}
    assert got is not None and canon(got) == canon(faces)


def test_noisy_cloud_is_repaired_into_a_closed_surface_through_every_point():
    # Point noise (as in decoded clouds) defeats ball pivoting; the repair still closes the surface
    # through every point, unsmoothed (the noise shows: normals spread, C rises).
    v, faces = synth_grains(3, seed=0)
    rng = np.random.default_rng(0)
    for grain in v:
        noisy = grain + rng.normal(size=(600, 3)) * 0.03 * np.ptp(grain, axis=0).max()
        res = mesh_points(noisy)
        assert res.outcome == "repaired"
        _check_closed(res, noisy)
        np.testing.assert_array_equal(res.vertices, noisy)
        assert grain_metrics(res.vertices, res.faces)["C"] > grain_metrics(grain, faces)["C"]


def test_degenerate_cloud_fails_loudly():
    # Every point twice: two points share each direction from any centre, ball pivoting keeps one
    # of each; no closed surface through all points exists.
    p = sphere_template(300).directions * 0.1
    res = mesh_points(np.vstack([p, p]))
    assert res.outcome == "failed" and not res.watertight and len(res.faces) == 0 and len(res.vertices) == 0
    flat = np.column_stack([np.random.default_rng(0).normal(size=(100, 2)), np.zeros(100)])
    assert mesh_points(flat).outcome == "failed"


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


def test_template_path_keeps_an_ordered_star_shaped_cloud_on_its_triangles():
    verts, faces = synth_grains(2, seed=4)
    mesh = mesh_points(verts[0], faces)
    assert mesh.outcome == "template" and mesh.watertight
    np.testing.assert_array_equal(mesh.faces, faces)
    np.testing.assert_allclose(mesh.vertices, verts[0])


def test_template_path_refuses_a_folded_cloud_and_falls_back():
    verts, faces = synth_grains(1, seed=5)
    folded = verts[0].copy()
    folded[[0, 300]] = folded[[300, 0]]  # two far vertices swapped: their template faces fold over
    mesh = mesh_points(folded, faces)
    assert mesh.outcome in ("ball_pivoting", "repaired") and mesh.watertight
