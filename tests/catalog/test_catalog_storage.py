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


def test_template_grains_store_quantised_vertices_and_remeasure_within_1e_4():
    """Stand-in grains share the template's faces: stored as 24-bit vertices, faces rebuilt, D C F E kept."""
    from sandgen.catalog.storage import TEMPLATE_MAGIC, quantisation_error
    from sandgen.data.synth import synth_grains
    from sandgen.geometry.metrics import grain_metrics
    from sandgen.geometry.template import sphere_template

    verts, faces = synth_grains(24, seed=3)
    for v in verts:
        blob = encode_mesh(v, faces)
        assert blob[:4] == TEMPLATE_MAGIC and len(blob) < 0.5 * len(encode_mesh(v, faces[:, [0, 2, 1]]))
        v2, f2 = decode_mesh(blob)
        assert np.array_equal(f2, sphere_template(600).faces)
        assert np.abs(v2 - v).max() <= quantisation_error(v) * (1 + 1e-9)
        want, got = grain_metrics(v, faces), grain_metrics(v2, f2)
        for key in "DCFE":
            assert abs(got[key] - want[key]) <= 1e-4 * abs(want[key]), key


def test_other_faces_keep_the_lossless_encoding(catalog_grains):
    g = catalog_grains[2]
    blob = encode_mesh(g.vertices, g.faces)
    assert blob[:4] != b"SGT1"
    v, _ = decode_mesh(blob)
    np.testing.assert_array_equal(v, g.vertices.astype(np.float32))


def test_mesh_reference_names_its_grain():
    from sandgen.catalog.storage import mesh_reference, referenced_grain

    gid = "0f8fad5b-d9cb-469f-a165-70867728950e"
    assert referenced_grain(mesh_reference(gid)) == gid
    assert referenced_grain(b"x\x9c....") is None
