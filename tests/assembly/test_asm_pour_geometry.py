"""Pure functions of the pour (no Blender): drop positions, fill level, container pieces, collision hulls."""

import math

import numpy as np
import pytest
from sandgen.assembly.blender_pour import (
    PourFailure,
    container_pieces,
    drop_positions,
    fill_level,
)
from sandgen.assembly.deposition import (
    Container,
    PourParams,
    collision_hull,
    scene_params,
)
from sandgen.assembly.metrics import Hull


def test_drop_positions_do_not_overlap_and_stay_inside():
    rng = np.random.default_rng(0)
    radii = rng.uniform(0.05, 0.15, size=300)
    p = drop_positions(rng, radii, 0.7, (7.0, 14.0))
    k = len(p)
    assert 0 < k <= 300
    assert np.all(np.hypot(p[:, 0], p[:, 1]) + radii[:k] <= 0.7 + 1e-12)
    assert np.all((p[:, 2] >= 7.0) & (p[:, 2] <= 14.0))
    d = np.linalg.norm(p[:, None] - p[None], axis=2) - (radii[:k, None] + radii[None, :k])
    np.fill_diagonal(d, 1.0)
    assert d.min() >= 0.0


def test_drop_column_fills_up_and_oversized_grains_fail():
    rng = np.random.default_rng(1)
    p = drop_positions(rng, np.full(2000, 0.3), 0.7, (7.0, 8.0), tries=30)
    assert 0 < len(p) < 2000  # the column holds only so many
    with pytest.raises(PourFailure, match="does not fit"):
        drop_positions(rng, np.array([0.8]), 0.7, (7.0, 8.0))


def test_fill_level_of_a_flat_layer():
    xs = np.linspace(-0.7, 0.7, 57)
    gx, gy = np.meshgrid(xs, xs)
    layer = np.c_[gx.ravel(), gy.ravel(), np.full(gx.size, 0.5)]
    layer = layer[np.hypot(layer[:, 0], layer[:, 1]) <= 0.7]
    assert fill_level([layer], 0.7, 0.1) == pytest.approx(0.5)
    assert fill_level([], 0.7, 0.1) == 0.0
    half = layer[layer[:, 0] < 0]
    assert 0.15 < fill_level([half], 0.7, 0.1) < 0.35  # empty columns count as zero


def test_container_pieces_leave_the_inner_radius_free():
    pieces = container_pieces(0.7, 3.0, 0.2, 48)
    assert len(pieces) == 49
    floor_v = pieces[0][0]
    assert floor_v[:, 2].max() == pytest.approx(0.0) and floor_v[:, 2].min() == pytest.approx(-0.2)
    for v, _ in pieces[1:]:
        hull = Hull(v)
        # No wall block reaches inside the inner circle: its support toward the axis is >= 0.7.
        assert np.min(np.hypot(v[:, 0], v[:, 1])) >= 0.7 - 1e-9
        assert hull.signed_distance(np.zeros((1, 3)) + [0, 0, 1.0])[0] > 0.0


def test_collision_hull_and_its_margin_cover_the_grain():
    import trimesh

    v = np.asarray(trimesh.creation.icosphere(subdivisions=4).vertices) * [1.0, 0.7, 0.5]
    hv, _, margin = collision_hull(v, 64)
    assert len(hv) <= 64
    assert 0.0 < margin < 0.1
    assert Hull(hv).signed_distance(v).max() == pytest.approx(margin)
    small = np.random.default_rng(0).normal(size=(20, 3))
    hv2, _, m2 = collision_hull(small, 64)
    assert m2 == pytest.approx(0.0, abs=1e-12) and len(hv2) <= 20


def test_scene_params_scale_and_drop_zone():
    p = scene_params(Container(1.4, 2.5), 0.2, 100, PourParams())
    assert p["scale"] == pytest.approx(5.0)
    assert p["drop_mm"] == [7.0, 14.0] and p["wall_height_mm"] == pytest.approx(6.3)
    tall = scene_params(Container(1.4, 8.0), 0.2, 100, PourParams())
    assert tall["drop_mm"][0] > 8.0 * 1.3 and tall["wall_height_mm"] >= 8.0 * 1.3
    with pytest.raises(ValueError):
        scene_params(Container(1.4, 2.5), 0.0, 100, PourParams())
    with pytest.raises(ValueError):
        Container(diameter_mm=-1.0)
    assert math.isclose(Container().volume_mm3, math.pi * 0.49 * 2.5)
