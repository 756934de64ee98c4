"""Shared fixtures of the DEM export tests: one real Blender pour of more than 200 grains with its
LAMMPS, YADE, LIGGGHTS and CSV exports (clumps on a coarser grid than the default, to keep the tests
short)."""

from __future__ import annotations

import pytest
from dem_grains import ellipsoids

ENGINE_CONTAINER = (1.6, 1.05)  # diameter, height (mm): about 220 ellipsoids of D 0.3 mm
TEST_ACCURACY = 0.7
TEST_RESOLUTION = 24


def coarse_clumps(grains):
    from sandgen.dem.clumps import make_clump

    return [make_clump(g.vertices, g.faces, TEST_ACCURACY, TEST_RESOLUTION) for g in grains]


@pytest.fixture(scope="session")
def engine_bundle(tmp_path_factory):
    """(bundle path, metrics) of a pour of at least 200 ellipsoid grains exported to every code."""
    from sandgen.assembly.deposition import Container, PourParams
    from sandgen.assembly.pipeline import build_assembly
    from sandgen.assembly.selection import PoolGrain

    meshes = ellipsoids(330, 0.3, seed=5, subdivisions=2)
    pool = [PoolGrain(id=f"e{i}", vertices=v, faces=f) for i, (v, f) in enumerate(meshes)]
    out = tmp_path_factory.mktemp("dem") / "bundle.zip"
    container = Container(*ENGINE_CONTAINER)
    metrics = build_assembly(pool, container, seed=3, fmt="stl", out_zip=out,
                             params=PourParams(drop_mm=(0.8, 3.5), first_wave_fraction=1.05, hull_vertices=32), exports=("lammps", "liggghts", "yade", "spheres"),
                             clump_accuracy=TEST_ACCURACY, clumps_for=coarse_clumps)
    return out, metrics
