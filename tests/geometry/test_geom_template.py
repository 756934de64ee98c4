import numpy as np

from sandgen.geometry.metrics import is_watertight, volume
from sandgen.geometry.template import sphere_template


def test_template_shape_and_determinism():
    t = sphere_template(600)
    assert t.directions.shape == (600, 3) and t.faces.shape == (1196, 3)
    assert t.faces.dtype == np.int64
    np.testing.assert_allclose(np.linalg.norm(t.directions, axis=1), 1.0, atol=1e-12)
    # Rebuilt from scratch (bypassing the cache) it is identical.
    from sandgen.geometry import template as mod

    fresh = mod._template.__wrapped__(600)
    np.testing.assert_array_equal(fresh.directions, t.directions)
    np.testing.assert_array_equal(fresh.faces, t.faces)


def test_template_closed_outward_and_every_vertex_used():
    t = sphere_template(600)
    assert is_watertight(t.faces, 600)
    assert set(np.unique(t.faces)) == set(range(600))
    tri = t.directions[t.faces]
    det = np.einsum("ij,ij->i", tri[:, 0], np.cross(tri[:, 1], tri[:, 2]))
    assert np.all(det > 0)  # every face outward
    # Inscribed polyhedron: volume below the ball's, and close to it.
    assert 0.98 * 4 / 3 * np.pi < volume(t.directions, t.faces) < 4 / 3 * np.pi


def test_template_read_only():
    t = sphere_template()
    assert not t.directions.flags.writeable and not t.faces.flags.writeable
