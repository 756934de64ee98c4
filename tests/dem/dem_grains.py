"""Grain meshes of the DEM export tests."""

from __future__ import annotations

import numpy as np


def ellipsoids(n: int, d: float, seed: int, subdivisions: int = 1) -> list[tuple[np.ndarray, np.ndarray]]:
    """n closed ellipsoids (icospheres: 42 vertices at 1 subdivision, 162 at 2; mm) about d across, random
    axis ratios."""
    import trimesh

    rng = np.random.default_rng(seed)
    base = trimesh.creation.icosphere(subdivisions=subdivisions)
    out = []
    for _ in range(n):
        axes = np.array([1.0, rng.uniform(0.6, 0.9), rng.uniform(0.45, 0.7)]) * 0.5 * d * rng.uniform(0.9, 1.0)
        out.append((np.asarray(base.vertices) * axes, np.asarray(base.faces)))
    return out
