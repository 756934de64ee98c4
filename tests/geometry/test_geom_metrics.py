import numpy as np
import pytest
import trimesh
from scipy.spatial.transform import Rotation

from sandgen.geometry.metrics import batch_metrics, cfe, grain_metrics, is_watertight, orientation_tensor
from sandgen.geometry.template import sphere_template


def _box(a, b, c):
    m = trimesh.creation.box([a, b, c])
    return np.asarray(m.vertices), np.asarray(m.faces)


def test_sphere_compactness_tends_to_one():
    t = sphere_template(600)
    c, f, e = cfe(t.directions, t.faces)
    assert c > 0.999 and f < 1e-3 and e < 1e-3
    m = trimesh.creation.icosphere(subdivisions=5)
    assert cfe(m.vertices, m.faces)[0] > 0.9999


def test_cube_exact():
    c, f, e = cfe(*_box(2, 2, 2))
    assert c == pytest.approx(1.0, abs=1e-12) and f == pytest.approx(0, abs=1e-12) and e == pytest.approx(0, abs=1e-12)


@pytest.mark.parametrize("sides", [(1, 2, 3), (0.5, 4, 1), (3, 3, 1), (2, 1, 1), (0.2, 0.7, 5.0)])
def test_boxes_closed_form(sides):
    # Face pair normal to axis k has total area 2 * product of the other two sides.
    a, b, c = sides
    w = np.sort([b * c, a * c, a * b])[::-1] / (b * c + a * c + a * b)
    C, F, E = cfe(*_box(a, b, c))
    assert C == pytest.approx(w[2] / w[0], rel=1e-12)
    assert F == pytest.approx((w[0] - w[1]) / w[0], abs=1e-12)
    assert E == pytest.approx((w[1] - w[2]) / w[0], abs=1e-12)
    np.testing.assert_allclose(np.sort(np.linalg.eigvalsh(orientation_tensor(*_box(a, b, c)))), np.sort(w), atol=1e-12)
    m = grain_metrics(*_box(a, b, c))
    assert m["volume"] == pytest.approx(a * b * c) and m["area"] == pytest.approx(2 * (a * b + b * c + a * c))
    assert m["D"] == pytest.approx(np.sqrt(a * a + b * b + c * c)) and m["watertight"] and m["n_vertices"] == 8


def test_thin_plate_flatness_and_needle_elongation():
    C, F, E = cfe(*_box(1, 1, 1e-4))
    assert F > 0.999 and C < 1e-3
    C, F, E = cfe(*_box(1e-4, 1e-4, 1))
    assert E > 0.999 and C < 1e-3 and F < 1e-6


def test_invariance_rotation_translation_scale():
    rng = np.random.default_rng(3)
    t = sphere_template(600)
    v = t.directions * np.exp(0.2 * rng.standard_normal(600))[:, None] * [1.0, 0.7, 0.5]
    ref = grain_metrics(v, t.faces)
    for k in range(5):
        rot = Rotation.random(random_state=k).as_matrix()
        s = 10 ** rng.uniform(-3, 3)
        m = grain_metrics(s * v @ rot.T + rng.normal(size=3) * 100 * s, t.faces)
        for key in "CFE":
            assert m[key] == pytest.approx(ref[key], abs=1e-9)
        assert m["D"] == pytest.approx(s * ref["D"], rel=1e-9)
        assert m["volume"] == pytest.approx(s**3 * ref["volume"], rel=1e-9)
        assert m["area"] == pytest.approx(s**2 * ref["area"], rel=1e-9)
    assert ref["C"] + ref["F"] + ref["E"] == pytest.approx(1.0)


def test_batched_cfe_equals_single():
    t = sphere_template(600)
    rng = np.random.default_rng(0)
    v = t.directions[None] * np.exp(0.2 * rng.standard_normal((4, 600, 1)))
    C, F, E = cfe(v, t.faces)
    for i in range(4):
        assert (C[i], F[i], E[i]) == pytest.approx(cfe(v[i], t.faces), abs=1e-12)
    rows = batch_metrics([(x, t.faces) for x in v])
    assert [r["C"] for r in rows] == pytest.approx(list(C), abs=1e-12)


def test_batch_metrics_mixed_connectivities_in_chunks(monkeypatch):
    from sandgen.geometry import metrics as mod

    monkeypatch.setattr(mod, "_BATCH", 3)
    t = sphere_template(600)
    rng = np.random.default_rng(1)
    meshes = [(t.directions * np.exp(0.1 * rng.standard_normal((600, 1))), t.faces) for _ in range(7)]
    meshes.insert(2, _box(1, 2, 3))
    rows = batch_metrics(meshes)
    for row, (v, f) in zip(rows, meshes):
        ref = grain_metrics(v, f)
        assert row.keys() == ref.keys()
        for k in ref:
            assert row[k] == pytest.approx(ref[k], rel=1e-12, abs=1e-15), k


def test_watertight_detection():
    v, f = _box(1, 1, 1)
    assert is_watertight(f)
    assert not is_watertight(f[1:])  # a hole
    flipped = f.copy()
    flipped[0] = flipped[0, [0, 2, 1]]
    assert not is_watertight(flipped)  # inconsistent winding
    assert not is_watertight(np.vstack([f, f[:1]]))  # an edge shared by three faces
    assert not grain_metrics(v, f[1:])["watertight"]


def test_bad_meshes_are_refused_with_a_reason():
    v, f = _box(1, 1, 1)
    for bad_v, bad_f, words in [(v, f[:0], "faces"), (v[:0], f, "vertices"), (v, f + 8, "out of range"),
                                (np.where(v == v.max(), np.nan, v), f, "NaN")]:
        with pytest.raises(ValueError, match=words):
            grain_metrics(bad_v, bad_f)
        with pytest.raises(ValueError, match=words):
            batch_metrics([(v, f), (bad_v, bad_f)])
