"""The DEM parts of the command line: bad export requests fail clearly before anything is poured, and
`sandgen settle` reports a real LAMMPS run of the shared pour."""

import json
import subprocess
import sys

import pytest

pytestmark = pytest.mark.slow  # a long module: a parallel run starts it early


def sandgen(*args):
    return subprocess.run([sys.executable, "-m", "services.cli", *args], capture_output=True, text=True, timeout=300,
                          check=False)


@pytest.mark.parametrize("args, message", [
    (["--export", "lammps,pfc"], "unknown export 'pfc'"),
    (["--export", "yade", "--clump-accuracy", "1.5"], "clump accuracy must lie in [0.5, 0.99]"),
])
def test_bad_exports_fail_clearly(args, message, tmp_path):
    r = sandgen("assemble", "--source", "reference", "--reference", str(tmp_path), *args, "--out", str(tmp_path / "x.zip"))
    assert r.returncode == 2 and message in r.stderr, r.stderr
    assert not (tmp_path / "x.zip").exists()


def test_bench_clumps_refuses_an_accuracy_out_of_range():
    r = sandgen("bench", "clumps", "--n", "2", "--accuracy", "0.2")
    assert r.returncode == 2 and "--accuracy" in r.stderr


def test_bench_clumps_reports_its_figures():
    r = sandgen("bench", "clumps", "--n", "3", "--accuracy", "0.6", "--json")
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert out["grains"] == 3 and out["failed"] == 0 and out["spheres_per_grain"]["median"] >= 2
    assert out["volume_error_abs"]["median"] < 0.03 and 0 <= out["inertia_error"]["p95"] < 1


def test_settle_command_runs_lammps_on_a_bundle(engine_bundle):
    bundle, metrics = engine_bundle
    r = sandgen("settle", str(bundle), "--relax", "100", "--steps", "200", "--json")
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert out["engine"] == "LAMMPS" and out["steps"] == 300 and out["spheres_kept"] == metrics["dem"]["spheres"]


def test_settle_names_a_bundle_without_a_deck(tmp_path):
    import zipfile

    z = tmp_path / "plain.zip"
    with zipfile.ZipFile(z, "w") as f:
        f.writestr("metrics.json", "{}")
    r = sandgen("settle", str(z))
    assert r.returncode == 2 and "carries no LAMMPS deck" in r.stderr
