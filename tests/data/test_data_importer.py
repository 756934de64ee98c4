import numpy as np
import pytest
import trimesh

from sandgen.data.folder import read_grain_folder
from sandgen.data.importer import import_folder, resample_star
from sandgen.geometry.metrics import grain_metrics
from sandgen.geometry.template import sphere_template


@pytest.fixture
def source(tmp_path):
    src = tmp_path / "src"
    (src / "nested").mkdir(parents=True)
    ell = trimesh.creation.icosphere(subdivisions=4, radius=100.0)  # um
    ell.vertices *= [1.0, 0.7, 0.5]
    ell.apply_translation([500.0, -200.0, 50.0])
    ell.export(src / "ellipsoid grain.stl")
    trimesh.creation.box([100.0, 200.0, 300.0]).export(src / "nested" / "box.obj")
    trimesh.creation.capsule(height=200.0, radius=50.0, count=[24, 24]).export(src / "capsule.ply")
    (src / "empty.stl").write_bytes(b"")
    (src / "junk.ply").write_bytes(np.random.default_rng(0).bytes(4000))
    (src / "notes.obj").write_text("this is not a mesh\n")
    box = trimesh.creation.box([1.0, 1.0, 1.0])
    lines = [f"v {x} {y} {z}" for x, y, z in box.vertices]
    lines[0] = "v nan 0 0"
    (src / "nan.obj").write_text("\n".join(lines + [f"f {a + 1} {b + 1} {c + 1}" for a, b, c in box.faces]) + "\n")
    cup = trimesh.creation.icosphere(subdivisions=3, radius=100.0)
    cup.update_faces(cup.face_normals[:, 2] < 0.5)  # a sphere with a large cap cut away
    cup.remove_unreferenced_vertices()
    cup.export(src / "open.stl")
    sheet = trimesh.creation.box([1.0, 1.0, 1.0])  # one face of a box: closing it encloses nothing
    sheet.update_faces(sheet.face_normals[:, 2] > 0.5)
    sheet.remove_unreferenced_vertices()
    sheet.export(src / "sheet.stl")
    fin = trimesh.creation.box([1.0, 1.0, 1.0])  # a closed box with a fin: an edge of three faces
    fv = np.vstack([fin.vertices, [[2.0, 2.0, 0.5]]])
    e = fin.edges_unique[0]
    (src / "fin.obj").write_text("\n".join([f"v {x} {y} {z}" for x, y, z in fv]
                                          + [f"f {a + 1} {b + 1} {c + 1}" for a, b, c in fin.faces]
                                          + [f"f {e[0] + 1} {e[1] + 1} {len(fv)}"]) + "\n")
    ring = trimesh.creation.torus(major_radius=100.0, minor_radius=30.0)  # closed, not star-shaped
    ring.export(src / "ring.ply")
    (src / "README.txt").write_text("not a mesh file")
    return src


def test_import_good_and_broken_files(source, tmp_path):
    report = import_folder(source, tmp_path / "out", unit="um")
    assert sorted(report.imported) == ["box", "capsule", "ellipsoid_grain", "open"]
    reasons = {e["file"].split("/")[-1]: e["reason"] for e in report.errors}
    assert set(reasons) == {"empty.stl", "junk.ply", "notes.obj", "nan.obj", "sheet.stl", "fin.obj", "ring.ply"}
    assert "edges shared by more than two faces" in reasons["fin.obj"]
    assert "rays from the centroid missed" in reasons["ring.ply"]
    assert reasons["empty.stl"] == "empty file"
    assert "NaN" in reasons["nan.obj"]
    assert reasons["sheet.stl"] == "mesh encloses no volume"
    assert "no triangles" in reasons["notes.obj"] and "PLY" in reasons["junk.ply"]
    assert report.ignored == 1

    folder = read_grain_folder(tmp_path / "out")
    assert folder.meta["kind"] == "imported" and folder.meta["count"] == 4
    faces = sphere_template(600).faces
    rows = {r["name"]: r for r in folder.manifest}
    for name, (v, f) in zip(folder.names, folder.meshes):
        assert v.shape == (600, 3)
        np.testing.assert_array_equal(f, faces)
        row = rows[name]
        assert row["n_vertices"] == 600 and row["watertight"] is True and row["watertight_before"] is True
    assert rows["ellipsoid_grain"]["n_vertices_before"] == 2562 and rows["box"]["n_vertices_before"] == 8
    # Unit conversion (um -> mm) and the size before/after resampling of a convex grain.
    ell = rows["ellipsoid_grain"]
    assert ell["D_before"] == pytest.approx(0.2, rel=1e-3)
    assert ell["D"] == pytest.approx(ell["D_before"], rel=0.01)
    assert ell["volume"] == pytest.approx(ell["volume_before"], rel=0.03)
    assert ell["C"] == pytest.approx(ell["C_before"], abs=0.02)
    box = rows["box"]
    assert box["volume_before"] == pytest.approx(0.1 * 0.2 * 0.3)
    assert rows["capsule"]["source"] == "capsule.ply" and box["source"] == "nested/box.obj"
    # The sphere with its cap cut away was closed (flat lid) before resampling, and says so.
    assert rows["open"]["holes_closed"] is True and box["holes_closed"] is False
    assert rows["open"]["volume_before"] < 0.95 * 4 / 3 * np.pi * 0.1**3


def test_resampling_a_star_shaped_mesh_is_exact_at_its_vertices():
    # The template sphere resampled onto itself: every ray from its volume centroid (within 1e-7 of
    # the origin) hits at a vertex, so the grain comes back unchanged up to that offset.
    t = sphere_template(600)
    v = t.directions * 0.3
    out = resample_star(v, np.asarray(t.faces))
    np.testing.assert_allclose(np.linalg.norm(out, axis=1), 0.3, rtol=1e-5)
    m0, m1 = grain_metrics(v, t.faces), grain_metrics(out, t.faces)
    assert m1["volume"] == pytest.approx(m0["volume"], rel=1e-5)
    assert m1["C"] == pytest.approx(m0["C"], abs=1e-5)


def test_units_and_nothing_imported(source, tmp_path):
    with pytest.raises(ValueError):
        import_folder(source, tmp_path / "x", unit="voxel")
    with pytest.raises(ValueError):
        import_folder(source, tmp_path / "x", unit="inch")
    report = import_folder(source / "nested" / "box.obj", tmp_path / "vox", unit="voxel", voxel_size=0.01)
    row = read_grain_folder(tmp_path / "vox").manifest[0]
    assert report.imported == ["box"] and row["volume_before"] == pytest.approx(1.0 * 2.0 * 3.0)
    only_bad = tmp_path / "bad"
    only_bad.mkdir()
    (only_bad / "a.stl").write_bytes(b"")
    report = import_folder(only_bad, tmp_path / "none")
    assert report.imported == [] and len(report.errors) == 1 and not (tmp_path / "none").exists()


@pytest.mark.parametrize("make", [lambda: trimesh.creation.icosphere(subdivisions=3),
                                  lambda: trimesh.creation.box([1.0, 2.0, 3.0]),
                                  lambda: trimesh.creation.torus(major_radius=1.0, minor_radius=0.4)])
def test_outermost_hits_match_trimesh_ray_casting(make):
    from sandgen.data.importer import outermost_hits

    mesh = make()
    v = np.asarray(mesh.vertices) - [0.05, 0.02, 0.01]
    u = sphere_template(600).directions
    ref_mesh = trimesh.Trimesh(v, mesh.faces, process=False)
    loc, ray, _ = ref_mesh.ray.intersects_location(np.zeros((600, 3)), u, multiple_hits=True)
    ref = np.zeros(600)
    np.maximum.at(ref, ray, np.einsum("ij,ij->i", loc, u[ray]))
    np.testing.assert_allclose(outermost_hits(v, np.asarray(mesh.faces), u), ref, atol=1e-12)


def test_a_fine_copy_of_a_rough_grain_comes_back_close(tmp_path):
    # A synthetic grain subdivided to 19k faces and imported: the 600 rays from its volume centroid
    # sample it at other directions than its own vertices, so extremities between rays are lost;
    # the form is scaled back to the original's D, the volume and shape stay close.
    from sandgen.data.importer import import_mesh
    from sandgen.data.synth import synth_grains

    verts, faces = synth_grains(4, seed=3)
    for v in verts:
        fine = trimesh.Trimesh(v, faces, process=False).subdivide().subdivide()
        fine.export(tmp_path / "fine.ply")
        got_mesh = import_mesh(tmp_path / "fine.ply", 1.0)
        truth, got = grain_metrics(v, faces), grain_metrics(got_mesh.vertices, faces)
        assert not got_mesh.holes_closed and got_mesh.parts == 1 and got_mesh.before["n_vertices"] == len(fine.vertices)
        # subdivision is exact; the PLY file holds float32 coordinates (relative error up to about 1e-7)
        assert got_mesh.before["volume"] == pytest.approx(truth["volume"], rel=1e-6)
        assert got["D"] == pytest.approx(truth["D"], rel=1e-6) and 1.0 <= got_mesh.scale < 1.05
        # Restoring D enlarges the whole form by the factor the rays lost at the extremes.
        assert got["volume"] == pytest.approx(truth["volume"], rel=0.1)
        assert got["C"] == pytest.approx(truth["C"], abs=0.04)


def test_import_from_a_zip_archive(source, tmp_path):
    import zipfile

    archive = tmp_path / "download.zip"
    with zipfile.ZipFile(archive, "w") as z:
        z.write(source / "capsule.ply", "particles/capsule.ply")
        z.write(source / "empty.stl", "particles/empty.stl")
    report = import_folder(archive, tmp_path / "zout")
    folder = read_grain_folder(tmp_path / "zout")
    assert report.imported == ["capsule"] and folder.meta["source"] == str(archive)
    assert folder.manifest[0]["source"] == "particles/capsule.ply"
    assert report.errors == [{"file": f"{archive}:particles/empty.stl", "reason": "empty file"}]
    (tmp_path / "bad.zip").write_bytes(b"not a zip")
    with pytest.raises(ValueError, match="zip"):
        import_folder(tmp_path / "bad.zip", tmp_path / "none")


def test_separate_bodies(tmp_path):
    from sandgen.data.importer import import_mesh

    grain = trimesh.creation.icosphere(subdivisions=3, radius=0.1)
    speck = trimesh.creation.icosphere(subdivisions=1, radius=0.01).apply_translation([0.3, 0, 0])
    twin = trimesh.creation.icosphere(subdivisions=3, radius=0.08).apply_translation([0.5, 0, 0])
    trimesh.util.concatenate([grain, speck]).export(tmp_path / "speck.stl")
    trimesh.util.concatenate([grain, twin]).export(tmp_path / "twins.stl")
    for name in ("speck.stl", "twins.stl"):  # the largest closed part is kept, whatever the others
        got = import_mesh(tmp_path / name, 1.0)
        assert got.parts == 2 and got.before["n_vertices"] == len(grain.vertices)
        assert got.before["volume"] == pytest.approx(grain.volume)


def test_a_sand_atlas_download_keeps_every_grains_size(tmp_path):
    # The Sand Atlas layout: a zip of binary STL files in µm, one grain per file; here synthetic
    # grains refined past the template (4,800 faces), one file of two parts and one empty file.
    import zipfile

    from sandgen.data.synth import synth_grains

    verts, faces = synth_grains(6, seed=11)
    archive = tmp_path / "ottawa-meshes.zip"
    with zipfile.ZipFile(archive, "w") as z:
        for i, v in enumerate(verts):
            fine = trimesh.Trimesh(v * 1e3, faces, process=False).subdivide()
            if i == 2:  # a second, smaller part beside the grain
                extra = trimesh.creation.icosphere(subdivisions=2, radius=40.0).apply_translation([1e3 * v[:, 0].max() + 100, 0, 0])
                fine = trimesh.util.concatenate([fine, extra])
            z.writestr(f"ottawa-0000009/stl/particle_{i:05d}.stl", fine.export(file_type="stl"))
        z.writestr("ottawa-0000009/stl/particle_99999.stl", b"")
    report = import_folder(archive, tmp_path / "atlas", unit="um")
    folder = read_grain_folder(tmp_path / "atlas")
    assert report.imported == [f"particle_{i:05d}" for i in range(6)]
    assert report.errors == [{"file": f"{archive}:ottawa-0000009/stl/particle_99999.stl", "reason": "empty file"}]
    assert report.notes == [{"file": f"{archive}:ottawa-0000009/stl/particle_00002.stl", "note": "kept the largest closed of 2 parts"}]
    for v, row in zip(verts, folder.manifest):
        truth = grain_metrics(v, faces)
        assert row["D"] == pytest.approx(row["D_before"], rel=1e-6)
        assert row["D"] == pytest.approx(truth["D"], rel=0.005)
        assert row["parts"] == (2 if row["name"] == "particle_00002" else 1)
        assert row["convexity"] == pytest.approx(row["convexity_before"], abs=0.03)
        assert row["convexity_before"] == pytest.approx(truth["convexity"], abs=1e-3)
