import json

import numpy as np
import pytest
import trimesh
from typer.testing import CliRunner

from services.cli.main import app
from sandgen.data.folder import manifest_descriptors, read_grain_folder
from sandgen.geometry.stats import summary

runner = CliRunner()


def _json(result):
    assert result.exit_code == 0, result.output
    return json.loads(result.stdout)


def test_synth_then_stats_equals_the_stats_module(tmp_path):
    out = tmp_path / "f50"
    made = _json(runner.invoke(app, ["synth", "--n", "30", "--seed", "2", "--out", str(out), "--json"]))
    stats = _json(runner.invoke(app, ["stats", str(out), "--json"]))
    folder = read_grain_folder(out)
    assert folder.meta["count"] == 30 and folder.meta["seed"] == 2
    arrays = {k: [r[k] for r in folder.manifest] for k in "DCFE"}
    assert stats == summary(arrays["D"], arrays["C"], arrays["F"], arrays["E"], descriptors=manifest_descriptors(folder.manifest))
    assert made["size"] == stats["size"] and made["shape"] == stats["shape"] and made["descriptors"] == stats["descriptors"]
    assert set(stats["descriptors"]) >= {"flatness_median", "elongation_median", "sphericity_median", "convexity_median"}
    ranged = _json(runner.invoke(app, ["stats", str(out), "--json", "--d-min", "0.1", "--d-max", "0.3"]))
    d = np.array(arrays["D"])
    assert ranged["size"]["out_of_range"] == int(np.sum((d < 0.1) | (d > 0.3)))
    # Same seed, same files.
    again = tmp_path / "again"
    _json(runner.invoke(app, ["synth", "--n", "30", "--seed", "2", "--out", str(again), "--json"]))
    assert (out / "manifest.csv").read_bytes() == (again / "manifest.csv").read_bytes()
    assert (out / "grains" / "grain_00007.ply").read_bytes() == (again / "grains" / "grain_00007.ply").read_bytes()


def test_synth_calibrations(tmp_path):
    from sandgen.data.synth import CALIBRATIONS, ShapeParams

    assert CALIBRATIONS["joint"] == ShapeParams()
    # "paper" is the fit to the paper's table alone: the parameters the earlier stand-in was drawn with
    assert (CALIBRATIONS["paper"].rough, CALIBRATIONS["paper"].elong_mean) == (0.19865, 0.9131)
    for name in CALIBRATIONS:
        made = _json(runner.invoke(app, ["synth", "--n", "40", "--seed", "0", "--calibration", name,
                                         "--out", str(tmp_path / name), "--json"]))
        meta = read_grain_folder(tmp_path / name).meta
        assert meta["calibration"] == name and meta["shape_params"]["rough"] == CALIBRATIONS[name].rough
        assert made["descriptors"]["convexity_median"] < 0.9 if name == "paper" else made["descriptors"]["convexity_median"] > 0.92
    bad = runner.invoke(app, ["synth", "--n", "2", "--calibration", "nope", "--out", str(tmp_path / "x")])
    assert bad.exit_code == 2 and "unknown calibration" in bad.output


def test_synth_into_a_file_is_a_clear_error(tmp_path):
    (tmp_path / "file").write_text("x")
    result = runner.invoke(app, ["synth", "--n", "2", "--out", str(tmp_path / "file")])
    assert result.exit_code == 2 and "cannot write" in result.output


def test_stats_of_a_missing_or_broken_folder_is_a_clear_error(tmp_path):
    result = runner.invoke(app, ["stats", str(tmp_path / "nope")])
    assert result.exit_code == 2 and "not a grain folder" in result.output
    _json(runner.invoke(app, ["synth", "--n", "3", "--seed", "0", "--out", str(tmp_path / "s"), "--json"]))
    manifest = tmp_path / "s" / "manifest.csv"
    manifest.write_text(manifest.read_text().replace(",0.", ",x0.", 1))  # first D is no number
    result = runner.invoke(app, ["stats", str(tmp_path / "s")])
    assert result.exit_code == 2 and "not a valid manifest" in result.output


def test_metrics_command(tmp_path):
    trimesh.creation.box([1.0, 2.0, 3.0]).export(tmp_path / "box.stl")
    (tmp_path / "bad.ply").write_bytes(b"")
    ok = _json(runner.invoke(app, ["metrics", str(tmp_path / "box.stl"), "--json"]))["grains"][0]
    assert ok["D"] == pytest.approx(np.sqrt(14.0)) and ok["C"] == pytest.approx(1 / 3) and ok["watertight"]
    result = runner.invoke(app, ["metrics", str(tmp_path / "box.stl"), str(tmp_path / "bad.ply"), "--json"])
    doc = json.loads(result.stdout)
    assert result.exit_code == 1 and len(doc["grains"]) == 1 and doc["errors"][0]["reason"] == "empty file"


def test_import_command(tmp_path):
    src = tmp_path / "src"
    src.mkdir()
    trimesh.creation.icosphere(subdivisions=3, radius=0.2).export(src / "a.stl")
    (src / "b.stl").write_bytes(b"solid junk\n")
    doc = _json(runner.invoke(app, ["import", str(src), "--out", str(tmp_path / "out"), "--json"]))
    assert doc["imported"] == 1 and doc["skipped"] == 1 and doc["errors"][0]["file"].endswith("b.stl")
    bad = runner.invoke(app, ["import", str(src / "b.stl"), "--out", str(tmp_path / "none"), "--json"])
    assert bad.exit_code == 1 and json.loads(bad.stdout)["imported"] == 0
    assert runner.invoke(app, ["import", str(src), "--out", str(tmp_path / "v"), "--unit", "voxel"]).exit_code == 2


def test_bench_geometry_small(tmp_path):
    doc = _json(runner.invoke(app, ["bench", "geometry", "--n", "8", "--json"]))
    assert doc["n"] == 8 and sum(doc["meshing"]["outcomes"].values()) == 8
    assert doc["meshing"]["outcomes"]["failed"] == 0
    assert all(doc[k]["grains_per_s"] > 0 for k in ("synth", "metrics", "min_sphere", "meshing"))


def test_geometry_commands_import_nothing_heavy_at_startup():
    import subprocess
    import sys

    code = ("import sys, services.cli.geometry\n"
            "print(sorted(m for m in ('pymeshlab', 'trimesh', 'scipy', 'torch', 'numpy') if m in sys.modules))")
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert run.returncode == 0 and run.stdout.strip() == "[]", run.stdout + run.stderr
