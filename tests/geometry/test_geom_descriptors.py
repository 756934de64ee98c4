"""The Sand Atlas descriptors against closed-form values: ellipsoid axes, sphere, boxes, an L-prism."""

import numpy as np
import pytest
import trimesh
from scipy.spatial.transform import Rotation
from shapely.geometry import Polygon

from sandgen.geometry.metrics import ATLAS_KEYS, atlas_descriptors, batch_metrics, grain_metrics, inertia_axes, volume_moments
from sandgen.geometry.template import sphere_template


def _ellipsoid(a, b, c, subdivisions=6):
    m = trimesh.creation.icosphere(subdivisions=subdivisions)
    return np.asarray(m.vertices) * [a / 2, b / 2, c / 2], np.asarray(m.faces)


@pytest.mark.parametrize("axes", [(6.0, 4.0, 2.0), (1.0, 1.0, 0.3), (2.0, 0.7, 0.7)])
def test_ellipsoid_axes_are_its_own(axes):
    v, f = _ellipsoid(*axes)
    rot = Rotation.random(random_state=1).as_matrix()
    d = atlas_descriptors(v @ rot.T + [3.0, -2.0, 1.0], f)
    a, b, c = sorted(axes, reverse=True)
    assert (d["axis_major"], d["axis_middle"], d["axis_minor"]) == pytest.approx((a, b, c), rel=2e-4)
    assert d["flatness"] == pytest.approx(c / b, rel=1e-6) and d["elongation"] == pytest.approx(b / a, rel=1e-6)
    assert d["convexity"] == pytest.approx(1.0, abs=1e-9)


def test_sphere_sphericity_and_convexity_are_one():
    d = atlas_descriptors(*_ellipsoid(1.0, 1.0, 1.0))
    assert d["sphericity"] == pytest.approx(1.0, abs=5e-5)
    assert d["convexity"] == pytest.approx(1.0, abs=1e-9)
    assert d["flatness"] == pytest.approx(1.0, abs=1e-6) and d["elongation"] == pytest.approx(1.0, abs=1e-6)
    coarse = atlas_descriptors(sphere_template(600).directions, sphere_template(600).faces)
    assert 0.99 < coarse["sphericity"] < 1.0  # a polyhedron inscribed in the sphere: less area per volume^(2/3)


@pytest.mark.parametrize("sides", [(1.0, 1.0, 1.0), (1.0, 2.0, 3.0), (0.5, 4.0, 1.0)])
def test_box_closed_form(sides):
    a, b, c = sides
    m = trimesh.creation.box(sides)
    d = atlas_descriptors(m.vertices, m.faces)
    v = a * b * c
    # A box's central moment along an axis is V s^2 / 12: the ellipsoid's axes are proportional to the sides.
    s = np.sort(sides)[::-1]
    assert d["flatness"] == pytest.approx(s[2] / s[1], rel=1e-12) and d["elongation"] == pytest.approx(s[1] / s[0], rel=1e-12)
    assert np.pi / 6 * d["axis_major"] * d["axis_middle"] * d["axis_minor"] == pytest.approx(v, rel=1e-12)
    assert d["sphericity"] == pytest.approx(np.pi ** (1 / 3) * (6 * v) ** (2 / 3) / (2 * (a * b + b * c + a * c)), rel=1e-12)
    vol, centroid, moment = volume_moments(m.vertices + 5.0, m.faces)
    assert vol == pytest.approx(v) and centroid == pytest.approx([5.0, 5.0, 5.0])
    np.testing.assert_allclose(moment, np.diag(v * np.square(sides) / 12), atol=1e-12)


def test_convexity_of_an_l_prism():
    # The L of a 2 x 2 square missing a unit corner, extruded by 1: volume 3, hull 3.5.
    poly = Polygon([(0, 0), (2, 0), (2, 1), (1, 1), (1, 2), (0, 2)])
    m = trimesh.creation.extrude_polygon(poly, 1.0)
    d = atlas_descriptors(m.vertices, m.faces)
    assert d["convexity"] == pytest.approx(3.0 / 3.5, rel=1e-12)
    area = 2 * 3 + 8  # two L faces and the perimeter of 8 times the height
    assert d["sphericity"] == pytest.approx(np.pi ** (1 / 3) * 18 ** (2 / 3) / area, rel=1e-12)


def test_descriptors_in_grain_and_batch_metrics():
    t = sphere_template(600)
    rng = np.random.default_rng(0)
    v = t.directions[None] * np.exp(0.15 * rng.standard_normal((3, 600, 1))) * [1.0, 0.8, 0.5]
    rows = batch_metrics([(x, t.faces) for x in v])
    for x, row in zip(v, rows):
        single = grain_metrics(x, t.faces)
        for k in ATLAS_KEYS:
            assert row[k] == pytest.approx(single[k], rel=1e-12)
        s = 10.0 ** rng.uniform(-3, 1)
        moved = grain_metrics(s * x @ Rotation.random(random_state=2).as_matrix().T + 7.0, t.faces)
        for k in ("flatness", "elongation", "sphericity", "convexity"):
            assert moved[k] == pytest.approx(single[k], rel=1e-8)
        assert moved["axis_major"] == pytest.approx(s * single["axis_major"], rel=1e-8)
        assert 0 < row["convexity"] < 1 and 0 < row["sphericity"] < 1
    np.testing.assert_allclose(inertia_axes(v, t.faces)[:, 0], [r["axis_major"] for r in rows], rtol=1e-12)
