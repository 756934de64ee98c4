import numpy as np
import pytest
import trimesh

from sandgen.geometry.io import MeshReadError, mesh_bytes, read_mesh, write_mesh
from sandgen.geometry.template import sphere_template


@pytest.fixture
def grain():
    t = sphere_template(600)
    r = np.exp(0.1 * np.random.default_rng(0).standard_normal((600, 1)))
    return t.directions * r * 0.2, np.asarray(t.faces)


@pytest.mark.parametrize("fmt", ["ply", "obj", "stl"])
def test_round_trip_each_format(tmp_path, grain, fmt):
    v, f = grain
    path = tmp_path / f"g.{fmt}"
    write_mesh(path, v, f)
    v2, f2 = read_mesh(path)
    # Same triangles in the same winding (STL re-indexes vertices, PLY/OBJ keep the order).
    np.testing.assert_allclose(v2[f2], v[f], atol=1e-7)
    if fmt != "stl":
        np.testing.assert_array_equal(f2, f)
    assert len(v2) == 600  # STL is welded back to 600 shared vertices


def test_fast_ply_reader_agrees_with_trimesh(tmp_path, grain):
    v, f = grain
    write_mesh(tmp_path / "g.ply", v, f)
    ref = trimesh.load(tmp_path / "g.ply", process=False)
    v2, f2 = read_mesh(tmp_path / "g.ply")
    np.testing.assert_array_equal(v2, ref.vertices)
    np.testing.assert_array_equal(f2, ref.faces)
    # Other PLY layouts (ASCII, extra properties) go to the general reader.
    trimesh.Trimesh(v, f, process=False).export(tmp_path / "a.ply", encoding="ascii")
    va, fa = read_mesh(tmp_path / "a.ply")
    np.testing.assert_allclose(va, v, atol=1e-6)
    np.testing.assert_array_equal(fa, f)


def test_broken_files_have_reasons(tmp_path, grain):
    v, f = grain
    data = mesh_bytes(v, f, "ply")
    (tmp_path / "cut.ply").write_bytes(data[: len(data) // 2])
    (tmp_path / "empty.obj").write_bytes(b"")
    (tmp_path / "bad.xyz").write_bytes(b"1 2 3")
    (tmp_path / "idx.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n")
    for name, words in [("cut.ply", "PLY"), ("empty.obj", "empty"), ("bad.xyz", "unsupported"),
                        ("missing.stl", "not found"), ("idx.obj", "OBJ")]:
        with pytest.raises(MeshReadError, match=words):
            read_mesh(tmp_path / name)


def test_mesh_bytes_refuses_unknown_format(grain):
    with pytest.raises(ValueError):
        mesh_bytes(*grain, "vtk")
