"""`sandgen assemble` from the command line: a reference pour to a bundle, and clear errors."""

import json
import subprocess
import sys
import zipfile

import pytest


def sandgen(*args):
    return subprocess.run([sys.executable, "-m", "services.cli", *args], capture_output=True, text=True, timeout=300, check=False)


def test_assemble_from_reference_folder(small_reference, tmp_path):
    out = tmp_path / "bundle.zip"
    r = sandgen("assemble", "--source", "reference", "--reference", str(small_reference), "--diameter", "1.0",
                "--height", "0.5", "--seed", "3", "--format", "stl", "--out", str(out), "--json")
    assert r.returncode == 0, r.stderr
    m = json.loads(r.stdout)
    assert m["out"] == str(out) and m["grains"] >= 10 and m["container"] == {"diameter_mm": 1.0, "height_mm": 0.5}
    assert m["grain_stats"]["count"] == m["grains"] and m["CN"] > 1
    with zipfile.ZipFile(out) as z:
        assert json.loads(z.read("manifest.json"))["source"]["reference"] == str(small_reference)


@pytest.mark.parametrize("args, message", [
    (["--source", "reference"], "needs --reference"),
    (["--source", "nowhere"], "--source must be"),
    (["--format", "step"], "expected one of stl, ply, obj"),
    (["--d-min", "0.4", "--d-max", "0.2"], "d_min must not exceed d_max"),
    (["--c", "0.8", "0.2"], "C range"),
    (["--height", "-1"], "container"),
])
def test_bad_arguments_fail_clearly(args, message, tmp_path):
    r = sandgen("assemble", *args, "--out", str(tmp_path / "x.zip"))
    assert r.returncode == 2
    assert message in r.stderr
    assert not (tmp_path / "x.zip").exists()


def test_too_few_reference_grains(small_reference, tmp_path):
    r = sandgen("assemble", "--source", "reference", "--reference", str(small_reference), "--height", "5",
                "--out", str(tmp_path / "x.zip"))
    assert r.returncode == 2 and "needed to fill the container" in r.stderr


def test_catalog_source_without_grains_fails_clearly(tmp_path):
    import os

    from sandgen.catalog.db import upgrade
    from sandgen.config import Settings

    (tmp_path / "data").mkdir()
    upgrade(Settings(sandgen_data_dir=tmp_path / "data", database_url=None).catalog_url)
    env = {k: v for k, v in os.environ.items() if k not in ("DATABASE_URL", "CELERY_BROKER_URL")}
    env["SANDGEN_DATA_DIR"] = str(tmp_path / "data")
    r = subprocess.run([sys.executable, "-m", "services.cli", "assemble", "--source", "catalog", "--d-min", "0.2",
                        "--out", str(tmp_path / "x.zip")], capture_output=True, text=True, timeout=120, env=env, check=False)
    assert r.returncode == 2 and "no catalog grain matches" in r.stderr


def test_bench_assembly_tiny_pour_reports_its_figures():
    r = sandgen("bench", "assembly", "--synth-n", "400", "--small", "20", "--skip-large", "--json")
    assert r.returncode == 0, r.stderr
    small = json.loads(r.stdout)["small"]
    assert small["grains_poured"] >= 10 and small["wall_seconds"] > 0 and small["CN"] > 0


def test_bench_assembly_exits_non_zero_when_a_pour_fails():
    r = sandgen("bench", "assembly", "--synth-n", "400", "--small", "1", "--skip-large", "--json")  # one grain cannot pack
    assert r.returncode == 1, r.stdout + r.stderr
    assert json.loads(r.stdout)["small"]["error"] == "fewer than two grains settled in the container"
    assert "pour failed: small" in r.stderr
