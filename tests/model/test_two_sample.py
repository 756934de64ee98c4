"""The classifier two-sample test: invariant features, its chance bound, and sets it must tell apart or not."""

from __future__ import annotations

import numpy as np
import pytest

from sandgen.data.synth import random_rotations, synth_grains
from sandgen.model import fidelity, two_sample


def _faceted(rng: np.random.Generator, n: int, faces: np.ndarray, directions: np.ndarray) -> list:
    """Star-shaped polytopes on the template: each direction's radius is the nearest of 12 random planes."""
    out = []
    for _ in range(n):
        normals = rng.standard_normal((12, 3))
        normals /= np.linalg.norm(normals, axis=1, keepdims=True)
        dist = rng.uniform(0.8, 1.0, 12)
        cos = directions @ normals.T
        r = np.min(np.where(cos > 1e-3, dist / np.maximum(cos, 1e-3), np.inf), axis=1)
        out.append((directions * np.minimum(r, 3.0)[:, None], faces))
    return out


def test_the_bound_is_the_issue_figure():
    assert two_sample.chance_bound(1536, 1542) == pytest.approx(0.528, abs=5e-4)


def test_features_are_rotation_and_scale_invariant():
    verts, faces = synth_grains(3, seed=4)
    rot = random_rotations(np.random.default_rng(0), 1)[0]
    for v in verts:
        a = two_sample.surface_features(v, faces)
        b = two_sample.surface_features(2.5 * v @ rot.T + 1.0, faces)
        assert a.shape == (len(two_sample.feature_names()),)
        np.testing.assert_allclose(a, b, rtol=1e-6, atol=1e-6)


def test_faceted_grains_are_told_from_smooth_ones_and_two_smooth_draws_are_not():
    from sandgen.geometry.template import sphere_template

    t = sphere_template(600)
    verts_a, faces = synth_grains(120, seed=1)
    verts_b, _ = synth_grains(120, seed=2)
    smooth_a = two_sample.feature_matrix([(v, faces) for v in verts_a])
    smooth_b = two_sample.feature_matrix([(v, faces) for v in verts_b])
    faceted = two_sample.feature_matrix(_faceted(np.random.default_rng(3), 120, t.faces, t.directions))
    same = two_sample.classifier_two_sample(smooth_a, smooth_b, permutations=3, seed=0)
    apart = two_sample.classifier_two_sample(faceted, smooth_b, permutations=3, seed=0)
    assert same["passed"] and same["accuracy"] <= same["bound"]
    assert not apart["passed"] and apart["accuracy"] > 0.95
    assert apart["null"]["permutations"] == 3 and apart["null"]["mean"] < same["bound"]
    assert apart["top_features"][0][0] in two_sample.feature_names()
    assert same["bound"] == pytest.approx(two_sample.chance_bound(120, 120))


def test_rounding_on_flat_facets_does_not_tell_a_set_from_itself():
    from sandgen.geometry.template import sphere_template

    t = sphere_template(600)
    grains = _faceted(np.random.default_rng(5), 80, t.faces, t.directions)
    rounded = [(v.astype(np.float32).astype(np.float64) * (1.0 + 1e-7 * np.random.default_rng(i).standard_normal(v.shape)),
                f) for i, (v, f) in enumerate(grains)]  # float32 vertices, as a model decodes them
    exact, noisy = two_sample.feature_matrix(grains), two_sample.feature_matrix(rounded)
    np.testing.assert_allclose(noisy, exact, rtol=1e-4, atol=1e-4)  # the concave and saddle counts among them
    test = two_sample.classifier_two_sample(noisy, exact, permutations=0, seed=0)
    assert test["passed"] and test["accuracy"] <= 0.5  # every grain has its twin on the other side


def test_a_failed_two_sample_test_fails_the_seed():
    rows = [{"D": 0.2 + 0.001 * i, "C": 0.5, "F": 0.3, "E": 0.2, "volume": 0.0012, "convexity": 0.9,
             "sphericity": 0.9} for i in range(50)]
    chance = {"gap_999": {k: (-1.0, 1.0) for k in fidelity.BAND_STATISTICS}, "out_of_range_p999": 50}
    c2st = {"accuracy": 0.9, "bound": 0.6, "passed": False}
    checks = fidelity.sample_checks(rows, rows, chance, c2st)
    assert checks["failing"] == ["C2ST"] and not checks["passed"]
    assert fidelity.sample_checks(rows, rows, chance)["passed"]


def test_too_few_grains_are_refused():
    with pytest.raises(ValueError, match="at least 10 grains"):
        two_sample.classifier_two_sample(np.zeros((4, 3)), np.zeros((40, 3)))
