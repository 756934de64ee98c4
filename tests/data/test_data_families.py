"""The synthetic sand families: determinism, closed meshes, STL folders in µm that import, and the
angular family's calibration to The Sand Atlas's Hamburg sand."""

import json

import numpy as np
import pytest
import trimesh
from typer.testing import CliRunner

from services.cli.main import app
from sandgen.data.families import FAMILIES, generate_family, get_family
from sandgen.data.families.common import descriptors
from sandgen.data.importer import import_folder
from sandgen.data.sand_atlas import load_reference
from sandgen.data.synth import synth_grains
from sandgen.geometry.metrics import is_watertight, volume
from sandgen.geometry.sphere import min_sphere_diameter

runner = CliRunner()
NEW = ("angular", "flaky")


@pytest.mark.parametrize("name", NEW)
def test_same_seed_same_grains_other_seed_other_grains(name):
    a, fa = generate_family(name, 5, seed=3)
    b, fb = generate_family(name, 5, seed=3)
    c, _ = generate_family(name, 5, seed=4)
    assert np.array_equal(a, b) and np.array_equal(fa, fb)
    assert not np.allclose(a, c)
    assert a.shape[0] == 5 and np.all(np.isfinite(a))


@pytest.mark.parametrize("name", NEW)
def test_meshes_are_closed_outward_and_fine(name):
    verts, faces = generate_family(name, 12, seed=1)
    assert 2000 <= verts.shape[1] <= 6000
    assert is_watertight(faces, verts.shape[1])
    assert np.all(volume(verts, faces) > 0)
    for v in verts[:4]:
        mesh = trimesh.Trimesh(v, faces, process=True)
        assert mesh.is_watertight and mesh.is_winding_consistent and mesh.volume > 0
        assert len(mesh.vertices) == verts.shape[1]  # no two vertices coincide


def test_standin_family_is_synth_in_microns():
    verts, faces = generate_family("standin", 6, seed=2)
    ref, ref_faces = synth_grains(6, 2)
    assert np.array_equal(verts, ref * 1e3) and np.array_equal(faces, ref_faces)


def test_unknown_family_names_the_known_ones(tmp_path):
    with pytest.raises(ValueError, match="angular"):
        get_family("rounded")
    result = runner.invoke(app, ["synth-sand", "rounded", "--n", "2", "--out", str(tmp_path / "x")])
    assert result.exit_code == 2
    assert all(name in result.output for name in FAMILIES)
    assert not (tmp_path / "x").exists()


@pytest.mark.parametrize("name", NEW)
def test_synth_sand_writes_stl_in_microns_that_import_takes(tmp_path, name):
    src, grains = tmp_path / "stl", tmp_path / "grains"
    result = runner.invoke(app, ["synth-sand", name, "--n", "6", "--seed", "5", "--out", str(src), "--json"])
    assert result.exit_code == 0, result.output
    made = json.loads(result.stdout)
    meta = json.loads((src / "family.json").read_text())
    assert meta["family"] == name and meta["seed"] == 5 and meta["n"] == 6 and meta["unit"] == "um"
    assert meta["parameters"]["n_vertices"] == made["n_vertices"]
    files = sorted(src.glob("*.stl"))
    assert len(files) == 6
    assert files[0].read_bytes()[80:84] == np.uint32(2 * made["n_vertices"] - 4).tobytes()  # binary STL
    verts, faces = generate_family(name, 6, seed=5)
    # the files hold the generated grains, in µm
    read = trimesh.load(files[2], process=True)  # welds the triangle soup
    assert len(read.vertices) == made["n_vertices"] and read.is_watertight
    from scipy.spatial import cKDTree

    gap, _ = cKDTree(read.vertices).query(verts[2])
    assert gap.max() < 1e-3 * np.abs(verts[2]).max()  # float32 rounding of coordinates in µm
    report = import_folder(src, grains, unit="um")
    assert len(report.imported) == 6 and report.errors == []
    from sandgen.data.folder import read_manifest

    _, rows = read_manifest(grains)
    for row, v in zip(rows, verts):
        assert row["D_before"] == pytest.approx(min_sphere_diameter(v) * 1e-3, rel=1e-5)  # mm
        assert row["watertight_before"] and not row["holes_closed"] and row["parts"] == 1
    # the reported equivalent diameters are the generated meshes'
    ed = descriptors(verts, faces)["equivalent_diameter"]
    assert made["descriptors"]["equivalent_diameter"]["median"] == pytest.approx(float(np.median(ed)))


def test_angular_family_medians_lie_inside_hamburg_ranges():
    verts, faces = generate_family("angular", 200, seed=11)
    got = descriptors(verts, faces)
    _, hamburg = load_reference("hamburg")
    for key in ("convexity", "sphericity", "flatness", "elongation"):
        p10, p90 = np.quantile(hamburg[key], [0.1, 0.9])
        assert p10 < np.median(got[key]) < p90, key
    # tighter on the two surface descriptors: the calibration holds their medians within 0.03
    # (sphericity comes out lower than Hamburg's, README)
    for key in ("convexity", "sphericity"):
        assert abs(np.median(got[key]) - np.median(hamburg[key])) < 0.03, key
    ed_um = hamburg["equivalent_diameter"] * 1e3
    assert np.median(got["equivalent_diameter"]) == pytest.approx(np.median(ed_um), rel=0.05)


def test_flaky_family_is_flat_and_elongated_and_convex():
    verts, faces = generate_family("flaky", 120, seed=11)
    got = descriptors(verts, faces)
    _, hamburg = load_reference("hamburg")
    for key in ("flatness", "elongation"):
        assert np.median(got[key]) < 0.6 < np.quantile(hamburg[key], 0.1), key
    assert np.median(got["convexity"]) > 0.97
