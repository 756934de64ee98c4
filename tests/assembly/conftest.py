"""Shared fixtures of the assembly tests: small real grain meshes and grain folders (no mocks)."""

from __future__ import annotations

import numpy as np
import pytest


def ellipsoid_grains(n: int, d: float, seed: int = 0, subdivisions: int = 2) -> list[tuple[np.ndarray, np.ndarray]]:
    """n closed ellipsoid meshes (mm) of bounding size about d, random axis ratios."""
    import trimesh

    rng = np.random.default_rng(seed)
    base = trimesh.creation.icosphere(subdivisions=subdivisions)
    out = []
    for _ in range(n):
        axes = np.array([1.0, rng.uniform(0.6, 0.9), rng.uniform(0.45, 0.7)]) * 0.5 * d * rng.uniform(0.9, 1.0)
        out.append((np.asarray(base.vertices) * axes, np.asarray(base.faces)))
    return out


@pytest.fixture(scope="session")
def make_grains():
    """The ellipsoid_grains factory."""
    return ellipsoid_grains


@pytest.fixture(scope="session")
def small_reference(tmp_path_factory):
    """A grain folder of 60 ellipsoids (D about 0.3 mm), written with sandgen.data.folder."""
    from sandgen.data.folder import write_grain_folder

    d = tmp_path_factory.mktemp("reference")
    meshes = ellipsoid_grains(60, 0.3, seed=3)
    write_grain_folder(d, [f"g{i:03d}" for i in range(len(meshes))], meshes, {"kind": "synthetic"})
    return d
