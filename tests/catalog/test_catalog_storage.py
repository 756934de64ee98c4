"""Mesh storage in the row: compressed binary PLY, lossless at float32."""

import numpy as np

from sandgen.catalog.storage import decode_mesh, encode_mesh
from sandgen.geometry.io import mesh_bytes


def test_round_trip_keeps_vertex_order_and_faces(catalog_grains):
    g = catalog_grains[0]
    v, f = decode_mesh(encode_mesh(g.vertices, g.faces))
    assert np.array_equal(f, g.faces)
    np.testing.assert_allclose(v, g.vertices.astype(np.float32), rtol=0, atol=0)


def test_stored_bytes_are_smaller_than_the_raw_ply(catalog_grains):
    g = catalog_grains[1]
    assert len(encode_mesh(g.vertices, g.faces)) < 0.8 * len(mesh_bytes(g.vertices, g.faces, "ply"))
