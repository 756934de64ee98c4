"""`sandgen import` from the outside: malformed meshes are reported one by one, the rest goes through."""

import json
import subprocess
import sys

import numpy as np
import trimesh

from sandgen.data.folder import read_grain_folder
from sandgen.testing.reliability import record_bad_input


def _write_batch(folder):
    """Two good grains and eight malformed files; returns {file name: words its reason must contain}."""
    for i, axes in enumerate(([0.3, 0.2, 0.15], [0.25, 0.22, 0.2])):
        good = trimesh.creation.icosphere(3)
        good.apply_scale(axes)
        good.export(folder / f"good{i}.{('stl', 'ply')[i]}")
    (folder / "empty.stl").write_bytes(b"")
    (folder / "junk.ply").write_bytes(np.random.default_rng(0).bytes(5000))
    (folder / "junk.stl").write_bytes(np.random.default_rng(1).bytes(3000))
    (folder / "no_triangles.stl").write_text("solid x\nendsolid x\n")
    sphere = trimesh.creation.icosphere(2)
    v = np.array(sphere.vertices)
    v[7] = np.nan
    (folder / "nan.obj").write_text("".join(f"v {a} {b} {c}\n" for a, b, c in v)
                                    + "".join(f"f {a + 1} {b + 1} {c + 1}\n" for a, b, c in sphere.faces))
    inf = trimesh.Trimesh(np.where(np.arange(len(v))[:, None] == 3, np.inf, sphere.vertices), sphere.faces,
                          process=False)
    inf.export(folder / "inf.ply")
    a, b = trimesh.creation.box(), trimesh.creation.box()
    b.apply_translation([1, 1, 0])  # two cubes sharing one edge: four faces on it
    joined = trimesh.util.concatenate([a, b])
    joined.merge_vertices()
    joined.export(folder / "non_manifold.stl")
    trimesh.Trimesh([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]], [[0, 1, 2], [1, 3, 2], [0, 2, 1], [1, 2, 3]],
                    process=False).export(folder / "flat.stl")
    return {"empty.stl": "empty", "junk.ply": "PLY", "junk.stl": "triangles", "no_triangles.stl": "triangles",
            "nan.obj": "NaN", "inf.ply": "infinite", "non_manifold.stl": "manifold", "flat.stl": "volume"}


def test_malformed_meshes_are_reported_per_file(tmp_path):
    src, out = tmp_path / "src", tmp_path / "out"
    src.mkdir()
    bad = _write_batch(src)
    proc = subprocess.run([sys.executable, "-m", "services.cli", "import", str(src), "--out", str(out), "--json"],
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    report = json.loads(proc.stdout)
    reasons = {p.split("/")[-1]: e["reason"] for e in report["errors"] for p in [e["file"]]}
    record_bad_input("malformed_meshes", [reasons.get(name, "") for name in bad])
    assert sorted(reasons) == sorted(bad), reasons
    for name, words in bad.items():
        assert reasons[name] and words in reasons[name], (name, reasons[name])
    assert report["imported"] == 2 and report["skipped"] == len(bad)
    folder = read_grain_folder(out)
    assert sorted(folder.names) == ["good0", "good1"]
    assert all(len(v) == 600 and np.isfinite(v).all() for v, _ in folder.meshes)
