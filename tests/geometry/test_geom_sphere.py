import itertools

import numpy as np
import pytest
import trimesh

from sandgen.geometry.sphere import min_sphere, min_sphere_diameter


def _brute_force(points):
    """Smallest enclosing sphere over all spheres determined by 2, 3 or 4 points."""
    from sandgen.geometry.sphere import _circumsphere

    best = None
    for k in (2, 3, 4):
        for idx in itertools.combinations(range(len(points)), k):
            c, r2 = _circumsphere([points[i] for i in idx])
            if np.all(np.sum((points - c) ** 2, axis=1) <= r2 * (1 + 1e-9) + 1e-18):
                if best is None or r2 < best:
                    best = r2
    return np.sqrt(best)


@pytest.mark.parametrize("seed", range(5))
def test_matches_brute_force(seed):
    p = np.random.default_rng(seed).normal(size=(12, 3)) * [1.0, 0.6, 0.3]
    assert min_sphere(p)[1] == pytest.approx(_brute_force(p), rel=1e-9)


@pytest.mark.parametrize("seed", range(20))
def test_matches_trimesh(seed):
    rng = np.random.default_rng(seed)
    p = rng.normal(size=(600, 3)) * rng.uniform(0.1, 2.0, 3) + rng.normal(size=3) * 5
    if seed % 2:
        p /= np.linalg.norm(p - p.mean(0), axis=1, keepdims=True)  # many points on the boundary
    c, r = min_sphere(p)
    _, r_ref = trimesh.nsphere.minimum_nsphere(p)
    assert r == pytest.approx(r_ref, rel=1e-9)
    assert np.all(np.linalg.norm(p - c, axis=1) <= r * (1 + 1e-9))


def test_known_spheres():
    # Two points: the diameter is their distance; a regular tetrahedron: circumradius sqrt(3/8) a.
    assert min_sphere_diameter(np.array([[0, 0, 0], [3.0, 4.0, 0]])) == pytest.approx(5.0)
    tet = np.array([[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]], dtype=float)
    c, r = min_sphere(tet)
    np.testing.assert_allclose(c, 0, atol=1e-12)
    assert r == pytest.approx(np.sqrt(3.0))
    # A point inside does not change it; a single point has radius 0.
    assert min_sphere(np.vstack([tet, [[0.1, 0.2, 0.3]]]))[1] == pytest.approx(np.sqrt(3.0))
    assert min_sphere(np.array([[1.0, 2.0, 3.0]]))[1] == 0.0


def test_bad_input():
    with pytest.raises(ValueError):
        min_sphere(np.zeros((0, 3)))
    with pytest.raises(ValueError):
        min_sphere(np.array([[0, 0, np.nan], [1, 1, 1]]))
