import json

import numpy as np
import pytest

from sandgen.data.folder import load_points, read_grain_folder, read_manifest, write_grain_folder
from sandgen.data.synth import synth_grains
from sandgen.geometry.metrics import grain_metrics


def test_round_trip(tmp_path):
    verts, faces = synth_grains(5, seed=1)
    names = [f"g{i}" for i in range(5)]
    meshes = [(v, faces) for v in verts]
    write_grain_folder(tmp_path / "set", names, meshes, {"kind": "synthetic", "seed": 1},
                       extra_columns={"label": ["a", "b", "c", "d", "e"], "score": [0.5, 1, 2, 3, 4]})
    folder = read_grain_folder(tmp_path / "set")
    assert folder.names == names
    assert folder.meta == {"kind": "synthetic", "seed": 1, "unit": "mm", "count": 5}
    assert json.loads((tmp_path / "set" / "meta.json").read_text())["count"] == 5
    for (v, f), (v0, f0), row in zip(folder.meshes, meshes, folder.manifest):
        np.testing.assert_allclose(v, v0, rtol=1e-6, atol=1e-9)  # float32 PLY
        np.testing.assert_array_equal(f, f0)
        m = grain_metrics(v0, f0)
        for k in ("D", "C", "F", "E", "volume", "area"):
            assert row[k] == pytest.approx(m[k], rel=1e-12)  # float64 metrics, not float32 mesh
        assert row["watertight"] is True and row["n_vertices"] == 600
    assert [r["label"] for r in folder.manifest] == list("abcde")
    pts = load_points(tmp_path / "set")
    assert pts.shape == (5, 600, 3) and pts.dtype == np.float32


def test_rewriting_a_folder_leaves_only_the_new_grains(tmp_path):
    verts, faces = synth_grains(4, seed=0)
    write_grain_folder(tmp_path, ["a", "b", "c", "d"], [(v, faces) for v in verts], {"kind": "synthetic"})
    write_grain_folder(tmp_path, ["b", "e"], [(v, faces) for v in verts[:2]], {"kind": "synthetic"})
    assert sorted(p.name for p in (tmp_path / "grains").iterdir()) == ["b.ply", "e.ply"]
    assert read_grain_folder(tmp_path).names == ["b", "e"]


def test_numeric_looking_names_stay_strings(tmp_path):
    verts, faces = synth_grains(2, seed=0)
    write_grain_folder(tmp_path, ["0001", "2.5"], [(v, faces) for v in verts], {"kind": "imported"})
    assert read_manifest(tmp_path)[1][0]["name"] == "0001"
    assert read_grain_folder(tmp_path).names == ["0001", "2.5"]


def test_bad_arguments(tmp_path):
    verts, faces = synth_grains(2, seed=0)
    meshes = [(v, faces) for v in verts]
    with pytest.raises(ValueError):
        write_grain_folder(tmp_path, ["a", "a"], meshes, {"kind": "synthetic"})
    with pytest.raises(ValueError):
        write_grain_folder(tmp_path, ["a", "../b"], meshes, {"kind": "synthetic"})
    with pytest.raises(ValueError):
        write_grain_folder(tmp_path, ["a", "b"], meshes, {"kind": "other"})
    with pytest.raises(ValueError):
        write_grain_folder(tmp_path, ["a", "b"], meshes, {"kind": "synthetic"}, extra_columns={"D": [1, 2]})
    with pytest.raises(FileNotFoundError):
        read_grain_folder(tmp_path / "missing")
