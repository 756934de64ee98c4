import numpy as np
import pytest

from sandgen.data import node2vec
from sandgen.geometry.template import sphere_template


def test_mesh_edges_of_a_closed_sphere():
    tpl = sphere_template(60)
    edges = node2vec.mesh_edges(tpl.faces)
    assert len(edges) == 3 * 60 - 6  # Euler: closed genus-0 triangulation
    assert (edges[:, 0] < edges[:, 1]).all()


def test_features_are_computed_once_and_reused(tmp_path):
    tpl = sphere_template(60)
    path = tmp_path / "node2vec.npy"
    feats = node2vec.load_or_compute(path, tpl.faces, 60)
    assert feats.shape == (60, 8) and feats.dtype == np.float32
    assert np.isfinite(feats).all() and feats.std() > 0
    # neighbours on the mesh are closer in feature space than random pairs
    edges = node2vec.mesh_edges(tpl.faces)
    near = np.linalg.norm(feats[edges[:, 0]] - feats[edges[:, 1]], axis=1).mean()
    rng = np.random.default_rng(0)
    i, j = rng.integers(0, 60, 500), rng.integers(0, 60, 500)
    assert near < np.linalg.norm(feats[i] - feats[j], axis=1).mean()
    # the saved array is what later calls return (a recomputation would give other axes)
    np.testing.assert_array_equal(node2vec.load_or_compute(path, tpl.faces, 60), feats)
    with pytest.raises(ValueError):
        node2vec.load_or_compute(path, sphere_template(40).faces, 40)
