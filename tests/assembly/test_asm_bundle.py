"""Bundle pieces: safe member names, the container mesh, the zip layout."""

import json
import math
import zipfile

import numpy as np
import pytest
import trimesh
from sandgen.assembly.bundle import (
    container_mesh,
    grains_csv,
    safe_member,
    write_bundle,
)
from sandgen.geometry.io import read_mesh


@pytest.mark.parametrize("name", ["../x.stl", "/abs.stl", "a/../b", "a//b", "", "a\\b", "a/./b", "é.stl"])
def test_unsafe_names_rejected(name):
    with pytest.raises(ValueError):
        safe_member(name)


def test_safe_names_pass():
    assert safe_member("grains/grain_0001.stl") == "grains/grain_0001.stl"


def test_container_mesh_is_closed_with_the_right_volume():
    v, f = container_mesh(0.7, 2.5, 0.1)
    m = trimesh.Trimesh(v, f)
    assert m.is_watertight
    expected = math.pi * 0.8 ** 2 * 2.6 - math.pi * 0.7 ** 2 * 2.5
    assert m.volume == pytest.approx(expected, rel=0.01)
    assert v[:, 2].min() == pytest.approx(-0.1) and v[:, 2].max() == pytest.approx(2.5)


def test_write_bundle_layout(tmp_path):
    box = trimesh.creation.box(extents=(0.1, 0.1, 0.1))
    world = [np.asarray(box.vertices) + [0, 0, 0.05], np.asarray(box.vertices) + [0.1, 0, 0.05]]
    faces = [np.asarray(box.faces)] * 2
    rows = [{"id": i, "source_id": f"s{i}", "D": 0.17, "C": 0.3, "F": 0.3, "E": 0.4, "volume": 0.001,
             "x": 0.0, "y": 0.0, "z": 0.05, "qw": 1.0, "qx": 0.0, "qy": 0.0, "qz": 0.0} for i in range(2)]
    out = write_bundle(tmp_path / "b.zip", "ply", world, faces, container_mesh(0.5, 1.0, 0.1), rows,
                       {"porosity": 0.4, "bad": float("nan")}, [(0, 1, 0.0)], {"section_z.png": b"png"}, {"kind": "t"})
    with zipfile.ZipFile(out) as z:
        names = set(z.namelist())
        assert {"grains/grain_0000.ply", "grains/grain_0001.ply", "assembly.ply", "container.ply", "grains.csv",
                "metrics.json", "contacts.csv", "sections/section_z.png", "manifest.json"} <= names
        assert json.loads(z.read("metrics.json")) == {"porosity": 0.4, "bad": None}
        assert z.read("contacts.csv").decode().splitlines() == ["i,j,gap_mm", "0,1,0.0"]
        manifest = json.loads(z.read("manifest.json"))
        assert manifest["grains"] == 2 and manifest["format"] == "ply" and set(manifest["members"]) == names
        z.extract("assembly.ply", tmp_path)
    v, f = read_mesh(tmp_path / "assembly.ply")
    assert len(v) == 16 and len(f) == 24
    assert not (tmp_path / "b.zip.part").exists()
    with pytest.raises(ValueError, match="expected one of stl, ply, obj"):
        write_bundle(tmp_path / "c.zip", "step", world, faces, container_mesh(0.5, 1.0, 0.1), rows, {}, [], {}, {})


def test_grains_csv_header():
    assert grains_csv([]).splitlines() == ["id,source_id,D,C,F,E,volume,x,y,z,qw,qx,qy,qz"]
