"""Assembly metrics: hull gaps, containment, clipped volumes, graph measures, centroids."""

import math

import numpy as np
import pytest
import trimesh
from sandgen.assembly import metrics as am


def cube(centre, side=1.0):
    m = trimesh.creation.box(extents=(side, side, side))
    return np.asarray(m.vertices) + centre, np.asarray(m.faces)


def test_hull_gap_separated_touching_overlapping():
    a, _ = cube([0, 0, 0])
    assert am.hull_gap(am.Hull(a), am.Hull(cube([1.25, 0, 0])[0])) == pytest.approx(0.25)
    assert am.hull_gap(am.Hull(a), am.Hull(cube([1.0, 0, 0])[0])) == pytest.approx(0.0, abs=1e-12)
    assert am.hull_gap(am.Hull(a), am.Hull(cube([0.9, 0, 0])[0])) == pytest.approx(-0.1)


def test_pair_gaps_finds_neighbours_only():
    world = [cube([0, 0, 0])[0], cube([1.02, 0, 0])[0], cube([5, 0, 0])[0]]
    pos = np.array([[0, 0, 0], [1.02, 0, 0], [5, 0, 0]], dtype=float)
    pairs, gaps = am.pair_gaps(world, pos, slack=0.1)
    assert pairs.tolist() == [[0, 1]]
    assert gaps[0] == pytest.approx(0.02)


def test_containment_violations():
    inside, _ = cube([0, 0, 0.5], side=0.5)
    wide, _ = cube([0.9, 0, 0.5], side=0.5)
    low, _ = cube([0, 0, 0.1], side=0.5)
    high, _ = cube([0, 0, 2.2], side=0.5)
    pos = np.array([[0, 0, 0.5], [0.9, 0, 0.5], [0, 0, 0.1], [0, 0, 2.2]])
    bad = am.containment_violations([inside, wide, low, high], pos, radius_mm=1.0, height_mm=2.0, tol_mm=0.01)
    assert len(bad) == 3
    assert "grain 1" in bad[0] and "wall" in bad[0]
    assert "grain 2" in bad[1] and "floor" in bad[1]
    assert "grain 3" in bad[2] and "above" in bad[2]
    assert am.containment_violations([inside], pos[:1], 1.0, 2.0, 0.01) == []


def test_solid_volume_clips_exactly():
    sphere = trimesh.creation.icosphere(subdivisions=4, radius=0.2)
    v, f = np.asarray(sphere.vertices), np.asarray(sphere.faces)
    full = sphere.volume
    # Fully inside.
    solid, region = am.solid_volume([v + [0, 0, 0.5]], [f], 1.0, 0.0, 1.0)
    assert solid == pytest.approx(full, rel=1e-9)
    assert region == pytest.approx(math.pi * 1.0 ** 2 * 1.0, rel=1e-3)
    # Cut in half by the top plane and by the cylinder wall.
    top, _ = am.solid_volume([v + [0, 0, 1.0]], [f], 1.0, 0.0, 1.0)
    assert top == pytest.approx(full / 2, rel=1e-6)
    # The wall is a 96-gon: a small sphere centred on the middle of one of its faces is halved.
    small = trimesh.creation.icosphere(subdivisions=3, radius=0.02)
    ang = 0.5 * 2 * math.pi / 96
    centre = [math.cos(ang), math.sin(ang), 0.5]
    side, _ = am.solid_volume([np.asarray(small.vertices) + centre], [np.asarray(small.faces)], 1.0, 0.0, 1.0)
    assert side == pytest.approx(small.volume / 2, rel=1e-6)
    outside, _ = am.solid_volume([v + [3.0, 0, 0.5]], [f], 1.0, 0.0, 1.0)
    assert outside == 0.0


def test_graph_metrics_of_known_graphs():
    pairs = np.array([[0, 1], [1, 2], [0, 2], [2, 3]])
    gaps = np.array([0.0, 0.01, -0.01, 0.5])
    g = am.contact_graph(4, pairs, gaps, tol_mm=0.02)
    m = am.graph_metrics(g)
    assert m["contacts"] == 3 and m["CN"] == pytest.approx(1.5)
    assert m["transitivity"] == pytest.approx(1.0)
    assert m["density"] == pytest.approx(3 / 6)
    g2 = am.contact_graph(4, pairs, gaps, tol_mm=1.0)
    assert am.graph_metrics(g2)["transitivity"] == pytest.approx(3 * 1 / 5)


def test_centroid_and_world_vertices():
    v, f = cube([0.3, -0.2, 0.1])
    assert am.centroid(v, f) == pytest.approx([0.3, -0.2, 0.1])
    q = np.array([[math.cos(math.pi / 4), 0, 0, math.sin(math.pi / 4)]])  # 90 degrees about z
    w = am.world_vertices([np.array([[1.0, 0, 0]])], np.array([[0, 0, 1.0]]), q)
    assert w[0][0] == pytest.approx([0, 1, 1])
