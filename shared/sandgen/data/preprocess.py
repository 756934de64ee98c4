"""Preprocessing of grain point clouds for the autoencoder (the paper's normalisation).

Each grain is centred at the origin (mean of its points); all grains are divided by one global
scale (the largest distance of a point from its grain's centre in the data set), so every point
lies in the unit ball and its coordinates in [-1, 1] under any rotation.
The scale is stored in model.json as `scale_mm`.
"""

from __future__ import annotations

import hashlib

import numpy as np


def centre(points: np.ndarray) -> np.ndarray:
    """Grains moved so that the mean of each one's points is the origin.

    Parameters
    ----------
    points : (N, n, 3) array, any length unit.

    Returns
    -------
    (N, n, 3) array, same unit and dtype.
    """
    points = np.asarray(points)
    if points.ndim != 3 or points.shape[2] != 3:
        raise ValueError(f"points must be (N, n, 3), got {points.shape}")
    return points - points.mean(axis=1, keepdims=True)


def fit_scale(points_mm: np.ndarray) -> float:
    """The global scale (mm): the largest distance of a point from its grain's centre.

    Parameters
    ----------
    points_mm : (N, n, 3) array in mm.

    Returns
    -------
    scale in mm (float > 0).
    """
    scale = float(np.linalg.norm(centre(np.asarray(points_mm, dtype=np.float64)), axis=2).max())
    if not np.isfinite(scale) or scale <= 0:
        raise ValueError("grains have no extent: cannot fit a scale")
    return scale


def normalise(points_mm: np.ndarray, scale_mm: float) -> np.ndarray:
    """(N, n, 3) mm -> (N, n, 3) float32 model units (centred, divided by `scale_mm`)."""
    return (centre(points_mm) / scale_mm).astype(np.float32)


def to_mm(points: np.ndarray, scale_mm: float) -> np.ndarray:
    """(..., 3) model units -> (..., 3) float32 mm."""
    return (np.asarray(points) * scale_mm).astype(np.float32)


def random_rotations(n: int, rng: np.random.Generator) -> np.ndarray:
    """n rotation matrices from Euler angles (x, y, z) drawn uniformly in [-pi/2, pi/2].

    Returns
    -------
    (n, 3, 3) float64 array; R = Rz @ Ry @ Rx.
    """
    a = rng.uniform(-np.pi / 2, np.pi / 2, size=(n, 3))
    c, s = np.cos(a), np.sin(a)
    one, zero = np.ones(n), np.zeros(n)
    rx = np.stack([one, zero, zero, zero, c[:, 0], -s[:, 0], zero, s[:, 0], c[:, 0]], 1).reshape(n, 3, 3)
    ry = np.stack([c[:, 1], zero, s[:, 1], zero, one, zero, -s[:, 1], zero, c[:, 1]], 1).reshape(n, 3, 3)
    rz = np.stack([c[:, 2], -s[:, 2], zero, s[:, 2], c[:, 2], zero, zero, zero, one], 1).reshape(n, 3, 3)
    return rz @ ry @ rx


def augment_rotations(points: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """The grains followed by one randomly rotated copy of each (the paper's augmentation).

    Vertex i stays vertex i, so per-vertex features stay attached to their vertices.

    Parameters
    ----------
    points : (N, n, 3) centred grains.

    Returns
    -------
    (2N, n, 3) array of the same dtype: originals first, then rotated copies.
    """
    rot = random_rotations(len(points), rng)
    rotated = np.einsum("nij,nkj->nki", rot, points.astype(np.float64)).astype(points.dtype)
    return np.concatenate([points, rotated])


def model_inputs(points: np.ndarray, features: np.ndarray) -> np.ndarray:
    """Autoencoder inputs: xyz and the per-vertex node2vec features, channels first.

    Parameters
    ----------
    points : (N, n, 3) model units; features : (n, f) node2vec features of the template.

    Returns
    -------
    (N, 3 + f, n) float32 array.
    """
    n = points.shape[1]
    if features.shape[0] != n:
        raise ValueError(f"features are for {features.shape[0]} vertices, grains have {n}")
    feats = np.broadcast_to(features.T[None], (len(points), features.shape[1], n))
    return np.concatenate([points.transpose(0, 2, 1), feats], axis=1).astype(np.float32)


def split_indices(n: int, train_fraction: float, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """A random train/validation split of range(n): (train indices, validation indices)."""
    order = rng.permutation(n)
    n_train = int(round(train_fraction * n))
    return np.sort(order[:n_train]), np.sort(order[n_train:])


def dataset_hash(points_mm: np.ndarray) -> str:
    """A short sha256 of the grains' float32 coordinates (identifies the training set)."""
    data = np.ascontiguousarray(np.asarray(points_mm, dtype=np.float32))
    return hashlib.sha256(data.tobytes()).hexdigest()[:16]
