import json

import numpy as np
import pytest

from sandgen.data.synth import SizeParams, fit_size_params, size_quantile, synth_grains
from sandgen.geometry.metrics import batch_metrics, cfe
from sandgen.geometry.sphere import min_sphere_diameter
from sandgen.geometry.stats import summary
from sandgen.geometry.template import sphere_template
from sandgen.paths import PAPER_TABLES

PAPER = json.loads(PAPER_TABLES.read_text())["database"]


def test_deterministic_per_seed_and_template_form():
    a, fa = synth_grains(20, seed=7)
    b, fb = synth_grains(20, seed=7)
    c, _ = synth_grains(20, seed=8)
    np.testing.assert_array_equal(a, b)
    np.testing.assert_array_equal(fa, fb)
    assert not np.allclose(a, c)
    t = sphere_template(600)
    np.testing.assert_array_equal(fa, t.faces)
    # Star-shaped over the template: vertex i lies on direction i.
    r = np.linalg.norm(a, axis=-1)
    np.testing.assert_allclose(a / r[..., None], np.broadcast_to(t.directions, a.shape), atol=1e-12)
    rows = batch_metrics([(v, fa) for v in a])
    assert all(m["watertight"] and m["n_vertices"] == 600 and m["volume"] > 0 for m in rows)


def test_each_grain_has_its_target_diameter():
    verts, _ = synth_grains(50, seed=3)
    rng = np.random.default_rng(3)
    # Same draw order as synth_grains: shapes first, then sizes; D equals the target exactly.
    from sandgen.data.synth import target_sizes, unit_shapes

    unit_shapes(rng, 50)
    targets = target_sizes(rng, 50)
    got = np.array([min_sphere_diameter(v) for v in verts])
    np.testing.assert_allclose(got, targets, rtol=1e-10)


def test_size_law_is_fitted_to_the_paper():
    fitted = fit_size_params(PAPER["size"])
    np.testing.assert_allclose(fitted.values, SizeParams().values, rtol=1e-4)
    q = size_quantile()
    grid = (np.arange(100_000) + 0.5) / 100_000
    assert np.all(np.diff(q(grid)) > 0)
    for p, key in ((0.1, "D10"), (0.3, "D30"), (0.5, "median"), (0.6, "D60")):
        assert q(p) == pytest.approx(PAPER["size"][key], rel=1e-9)
    assert q(grid).mean() == pytest.approx(PAPER["size"]["mean"], rel=1e-4)
    assert q(grid).std() == pytest.approx(PAPER["size"]["std"], rel=1e-4)


@pytest.fixture(scope="module")
def grains_of_seed():
    """synth_grains(1542, seed), made once per seed for this module's calibration tests."""
    made = {}
    return lambda seed: made.setdefault(seed, synth_grains(1542, seed=seed))


@pytest.mark.parametrize("seed", [0, 1])  # 0 is the seed of the issue (and of the fit), 1 is not
def test_calibration_against_the_paper_database_row(seed, grains_of_seed):
    verts, faces = grains_of_seed(seed)
    D = np.array([min_sphere_diameter(v) for v in verts])
    C, F, E = cfe(verts, faces)
    s = summary(D, C, F, E)
    for key in ("D10", "D30", "D60", "mean", "median", "std"):
        assert s["size"][key] == pytest.approx(PAPER["size"][key], rel=0.03), key
    for key in ("min", "max"):
        assert s["size"][key] == pytest.approx(PAPER["size"][key], rel=0.15), key
    for key in ("C", "F", "E"):
        assert s["shape"][f"{key}_mean"] == pytest.approx(PAPER["shape"][f"{key}_mean"], abs=0.02), key
        assert s["shape"][f"{key}_std"] == pytest.approx(PAPER["shape"][f"{key}_std"], abs=0.03), key


def test_calibration_against_real_ottawa_sand(grains_of_seed):
    # The targets on `synth --n 1542 --seed 0`: median convexity within 0.02, median flatness and
    # elongation within 0.03, two-sample KS distance of each below 0.12.
    from scipy.stats import ks_2samp

    from sandgen.data.sand_atlas import load_reference
    from sandgen.geometry.metrics import hull_volume, inertia_axes, volume

    _, real = load_reference("ottawa")
    verts, faces = grains_of_seed(0)
    axes = inertia_axes(verts, faces)
    measured = {"convexity": volume(verts, faces) / np.array([hull_volume(v) for v in verts]),
                "flatness": axes[:, 2] / axes[:, 1], "elongation": axes[:, 1] / axes[:, 0]}
    for key, tolerance in (("convexity", 0.02), ("flatness", 0.03), ("elongation", 0.03)):
        got = measured[key]
        assert np.median(got) == pytest.approx(np.median(real[key]), abs=tolerance), key
        assert ks_2samp(got, real[key]).statistic < 0.12, key


def test_shape_fit_recovers_from_a_perturbed_start():
    from dataclasses import replace

    from sandgen.data.synth import ShapeParams, fit_shape_params, unit_shapes

    target_params = ShapeParams()
    t = sphere_template(600)

    def table(params, n=200):
        r = unit_shapes(np.random.default_rng(0), n, params)
        c, f, e = cfe(r[:, :, None] * t.directions, t.faces)
        return dict(C_mean=c.mean(), F_mean=f.mean(), E_mean=e.mean(), C_std=c.std(), F_std=f.std(), E_std=e.std())

    def misfit(params):
        got, want = table(params), table(target_params)
        return sum((got[k] - want[k]) ** 2 for k in want)

    start = replace(target_params, flat_mean=0.85, rough=0.12)
    fitted = fit_shape_params(table(target_params), n=200, start=start, max_evals=50)
    assert misfit(fitted) < 0.3 * misfit(start)  # the fit is a descent (a few minutes to converge)
