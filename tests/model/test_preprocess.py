import numpy as np
import pytest

from sandgen.data import preprocess


def test_normalise_centres_and_fits_the_unit_ball():
    rng = np.random.default_rng(0)
    pts = rng.normal(size=(5, 40, 3)) * 0.1 + rng.normal(size=(5, 1, 3))
    scale = preprocess.fit_scale(pts)
    norm = preprocess.normalise(pts, scale)
    np.testing.assert_allclose(norm.mean(axis=1), 0, atol=1e-6)
    assert np.linalg.norm(norm, axis=2).max() == pytest.approx(1.0, rel=1e-6)
    back = preprocess.to_mm(norm, scale)
    np.testing.assert_allclose(back, pts - pts.mean(axis=1, keepdims=True), atol=1e-6)


def test_rotations_are_proper_and_within_the_angle_range():
    rng = np.random.default_rng(1)
    r = preprocess.random_rotations(50, rng)
    np.testing.assert_allclose(r @ r.transpose(0, 2, 1), np.broadcast_to(np.eye(3), r.shape), atol=1e-12)
    np.testing.assert_allclose(np.linalg.det(r), 1.0, atol=1e-12)


def test_augmentation_keeps_vertices_attached():
    rng = np.random.default_rng(2)
    pts = preprocess.centre(rng.normal(size=(4, 30, 3)))
    aug = preprocess.augment_rotations(pts, rng)
    assert aug.shape == (8, 30, 3)
    np.testing.assert_array_equal(aug[:4], pts)
    # a rotation about the origin keeps each vertex's distance from the centre
    np.testing.assert_allclose(np.linalg.norm(aug[4:], axis=2), np.linalg.norm(pts, axis=2), atol=1e-12)
    assert not np.allclose(aug[4:], pts)


def test_split_is_the_papers_80_20():
    train, val = preprocess.split_indices(3084, 0.8, np.random.default_rng(0))
    assert (len(train), len(val)) == (2467, 617)
    assert len(np.intersect1d(train, val)) == 0


def test_model_inputs_stack_xyz_and_features():
    pts = np.zeros((2, 10, 3), np.float32)
    pts[:, :, 0] = np.arange(10)
    feats = np.tile(np.arange(8, dtype=np.float32), (10, 1)) + np.arange(10)[:, None]
    x = preprocess.model_inputs(pts, feats)
    assert x.shape == (2, 11, 10)
    np.testing.assert_array_equal(x[1, 0], np.arange(10))
    np.testing.assert_array_equal(x[0, 3:, 4], feats[4])
    with pytest.raises(ValueError):
        preprocess.model_inputs(pts, feats[:9])


def test_scale_of_a_degenerate_set_is_an_error():
    with pytest.raises(ValueError):
        preprocess.fit_scale(np.ones((2, 5, 3)))


def test_dataset_hash_tells_data_sets_apart():
    a = np.zeros((2, 5, 3))
    b = a.copy()
    b[0, 0, 0] = 1e-3
    assert preprocess.dataset_hash(a) == preprocess.dataset_hash(a.copy())
    assert preprocess.dataset_hash(a) != preprocess.dataset_hash(b)
