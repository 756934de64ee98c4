"""The exported decks run in real engines: LAMMPS settles a poured assembly of more than 200 grains
under gravity (it must run); YADE and LIGGGHTS run their decks where they are installed (.ci/run
installs all three), and say which command installs them where they are not."""

from __future__ import annotations

import csv
import io
import shutil
import subprocess
import zipfile

import numpy as np
import pytest

pytestmark = pytest.mark.slow  # a long module: a parallel run starts it early

MAX_OVERLAP_D50 = 0.05  # largest overlap between clumps of different grains after settling
MAX_SPEED_M_S = 0.5  # a clump flying off would move at the speed of a fall from far higher
RELAX, SETTLE = 1500, 2500


@pytest.fixture(scope="module")
def settled(engine_bundle, tmp_path_factory):
    from sandgen.dem.lammps_run import settle_bundle

    bundle, metrics = engine_bundle
    return metrics, settle_bundle(bundle, tmp_path_factory.mktemp("lammps"), relax=RELAX, steps=SETTLE)


def test_lammps_settles_the_pour(settled):
    metrics, r = settled
    assert metrics["grains"] >= 200 and r["grains"] == metrics["grains"]
    assert r["steps"] == RELAX + SETTLE
    assert r["spheres_kept"] == r["spheres"] == metrics["dem"]["spheres"]  # no particle lost
    assert r["grains_kept"] == r["grains"]  # every clump still inside the container
    assert r["max_speed_m_s"] < MAX_SPEED_M_S
    assert r["ke_final_J"] < 0.05 * r["ke_peak_J"]  # the kinetic energy decays
    assert abs(r["porosity_after"] - r["porosity_before"]) <= 0.03
    assert r["max_clump_overlap_d50"] <= MAX_OVERLAP_D50


def test_lammps_deck_states_its_units(engine_bundle):
    bundle, _ = engine_bundle
    with zipfile.ZipFile(bundle) as z:
        for name in ("in.settle", "data.clumps", "bodies.rigid"):
            head = "\n".join(z.read(f"dem/lammps/{name}").decode().splitlines()[:2])
            assert "SI (m, kg, s)" in head, (name, head)
        mol = sorted(n for n in z.namelist() if n.startswith("dem/lammps/molecules/"))
        assert len(mol) == json_grains(z) and "SI (m, kg, s)" in z.read(mol[0]).decode().splitlines()[0]


def json_grains(z) -> int:
    import json

    return json.loads(z.read("metrics.json"))["grains"]


def _unpack(bundle, code: str, folder):
    with zipfile.ZipFile(bundle) as z:
        for n in z.namelist():
            if n.startswith(f"dem/{code}/"):
                target = folder / n[len(f"dem/{code}/"):]
                target.parent.mkdir(parents=True, exist_ok=True)
                target.write_bytes(z.read(n))
    return folder


def test_yade_runs_the_script(engine_bundle, tmp_path):
    if shutil.which("yade") is None:
        pytest.skip("YADE is not installed: apt-get install -y yade")
    bundle, metrics = engine_bundle
    folder = _unpack(bundle, "yade", tmp_path)
    p = subprocess.run(["yade", "-n", "-x", "settle.py", "300"], cwd=folder, capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stdout[-2000:] + p.stderr[-2000:]
    line = next(x for x in p.stdout.splitlines() if x.startswith("SANDGEN_YADE"))
    assert f"clumps {metrics['grains']}" in line and "steps 300" in line
    rows = list(csv.DictReader(io.StringIO((folder / "final.csv").read_text())))
    z = np.array([float(r["z_m"]) for r in rows])
    assert len(rows) == metrics["grains"] and z.min() > -0.05 * 0.3e-3 and z.max() < 2 * 1.0e-3


def test_liggghts_runs_the_deck(engine_bundle, tmp_path):
    if shutil.which("liggghts") is None:
        pytest.skip("LIGGGHTS is not installed: apt-get install -y liggghts")
    bundle, metrics = engine_bundle
    folder = _unpack(bundle, "liggghts", tmp_path)
    p = subprocess.run(["liggghts", "-in", "in.settle", "-var", "steps", "200"], cwd=folder, capture_output=True,
                       text=True, timeout=300)
    log = (folder / "log.liggghts").read_text() if (folder / "log.liggghts").exists() else ""
    assert p.returncode == 0 and (folder / "final.dump").exists(), (log + p.stdout)[-3000:]
    inserted = [x for x in log.splitlines() if "particle templates" in x or "INFO: Particle insertion" in x]
    assert inserted, log[-2000:]
