"""Run an assembly's LAMMPS deck in LAMMPS (a child process) and judge the settled result.

The checks: every sphere is still there; the largest sphere speed stays below a bound; the kinetic
energy at the end is a small part of its peak; the porosity of the grains' meshes placed where
LAMMPS left the clumps is close to the pour's; clumps of different grains overlap by little.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from sandgen.dem.lammps import lammps_files
from sandgen.dem.model import MM, DemAssembly

INSTALL = "apt-get install -y lammps"


class EngineMissing(RuntimeError):
    """The DEM engine is not installed; str() names the command that installs it."""


def lammps_binary() -> str:
    """Path of the LAMMPS executable (lmp, lmp_serial or lmp_mpi on PATH), else EngineMissing."""
    for name in ("lmp", "lmp_serial", "lmp_mpi"):
        path = shutil.which(name)
        if path:
            return path
    raise EngineMissing(f"LAMMPS is not installed (no lmp on PATH): {INSTALL}")


@dataclass
class LammpsRun:
    """What a run gave: thermo rows (step, atoms, ke, rke, vmax), the final sphere table (id, mol, x, y,
    z, radius, m), the wall seconds, and the log's tail."""

    thermo: np.ndarray
    spheres: np.ndarray
    seconds: float
    log_tail: str


def write_deck(a: DemAssembly, folder: Path) -> Path:
    """Write the LAMMPS files into `folder`; returns the input script's path."""
    for name, text in lammps_files(a).items():
        path = folder / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)
    return folder / "in.settle"


def _thermo(log: str) -> np.ndarray:
    rows, on = [], False
    for line in log.splitlines():
        parts = line.split()
        if parts[:2] == ["Step", "Atoms"]:
            on = True
            continue
        if on:
            try:
                rows.append([float(x) for x in parts[:5]])
            except ValueError:
                on = False
            else:
                if len(parts) < 5:
                    rows.pop()
                    on = False
    return np.array(rows).reshape(-1, 5)


def run_deck(folder: Path, relax: int | None = None, steps: int | None = None, timeout_s: float = 600.0) -> LammpsRun:
    """Run the deck in `folder` (in.settle and its files) there; read the thermo and the final spheres.
    Raises EngineMissing without LAMMPS, RuntimeError (with the log's tail) when LAMMPS fails."""
    lmp = lammps_binary()
    cmd = [lmp, "-in", "in.settle", "-log", "log.lammps"]
    if relax is not None:
        cmd += ["-var", "relax", str(int(relax))]
    if steps is not None:
        cmd += ["-var", "steps", str(int(steps))]
    env = dict(os.environ, OMP_NUM_THREADS="1")
    t0 = time.time()
    proc = subprocess.run(cmd, cwd=folder, capture_output=True, text=True, timeout=timeout_s, env=env)
    seconds = time.time() - t0
    log = (folder / "log.lammps").read_text() if (folder / "log.lammps").exists() else proc.stdout
    tail = "\n".join((log + proc.stderr).strip().splitlines()[-15:])
    if proc.returncode != 0 or not (folder / "final.dump").exists():
        raise RuntimeError(f"LAMMPS failed (exit status {proc.returncode}): {tail}")
    dump = (folder / "final.dump").read_text().splitlines()
    start = next(i for i, line in enumerate(dump) if line.startswith("ITEM: ATOMS")) + 1
    spheres = np.array([[float(x) for x in line.split()] for line in dump[start:] if line.strip()])
    spheres = spheres[np.argsort(spheres[:, 0])]
    return LammpsRun(thermo=_thermo(log), spheres=spheres, seconds=seconds, log_tail=tail)


def initial_spheres(folder: Path) -> np.ndarray:
    """The Atoms rows of data.clumps: id, type, x, y, z, diameter, density, molecule (atom id order)."""
    lines = (folder / "data.clumps").read_text().splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith("Atoms")) + 2
    rows = np.array([[float(x) for x in line.split()] for line in lines[start:] if line.strip()])
    return rows[np.argsort(rows[:, 0])]


def rigid_motions(before: np.ndarray, after: np.ndarray, mol: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per molecule (1..n) the rotation (3, 3) and translation (3,) taking its spheres' `before` centres
    to their `after` centres (Kabsch; a body of fewer than three spheres is only translated)."""
    n = int(mol.max())
    rots, shifts = np.repeat(np.eye(3)[None], n, axis=0), np.zeros((n, 3))
    for m in range(1, n + 1):
        sel = mol == m
        a, b = before[sel], after[sel]
        ca, cb = a.mean(axis=0), b.mean(axis=0)
        r = np.eye(3)
        if len(a) >= 3:
            u, _, vt = np.linalg.svd((a - ca).T @ (b - cb))
            d = np.sign(np.linalg.det(vt.T @ u.T))
            r = vt.T @ np.diag([1.0, 1.0, d]) @ u.T
        rots[m - 1], shifts[m - 1] = r, cb - r @ ca
    return rots, shifts


def clump_overlap(spheres_xyz_mm: np.ndarray, radii_mm: np.ndarray, mol: np.ndarray) -> float:
    """Largest overlap (mm) between spheres of different molecules."""
    from scipy.spatial import cKDTree

    tree = cKDTree(spheres_xyz_mm)
    pairs = tree.query_pairs(2.0 * float(radii_mm.max()), output_type="ndarray")
    if not len(pairs):
        return 0.0
    i, j = pairs[:, 0], pairs[:, 1]
    other = mol[i] != mol[j]
    depth = radii_mm[i] + radii_mm[j] - np.linalg.norm(spheres_xyz_mm[i] - spheres_xyz_mm[j], axis=1)
    return float(max(0.0, depth[other].max())) if other.any() else 0.0


def settle_bundle(bundle: Path, folder: Path, relax: int | None = None, steps: int | None = None,
                  timeout_s: float = 600.0) -> dict:
    """Unpack a bundle's LAMMPS deck into `folder`, run it, and report (module docstring): spheres
    and grains kept, steps, wall seconds, largest sphere speed, kinetic energy at its peak and at the
    end, porosity before (the pour's, metrics.json) and after (the bundle's grain meshes moved as
    LAMMPS moved their clumps, same region and method), the largest overlap between clumps of
    different grains (mm and fraction of D50)."""
    import json
    import zipfile

    from sandgen.assembly import metrics as am
    from sandgen.geometry.io import read_mesh

    folder.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(bundle) as z:
        names = z.namelist()
        deck = [n for n in names if n.startswith("dem/lammps/") and not n.endswith("/")]
        if not deck:
            raise ValueError(f"{bundle} carries no LAMMPS deck (order it with exports lammps)")
        for n in deck:
            target = folder / n[len("dem/lammps/"):]
            target.parent.mkdir(parents=True, exist_ok=True)
            target.write_bytes(z.read(n))
        metrics = json.loads(z.read("metrics.json"))
        manifest = json.loads(z.read("manifest.json"))
        meshes = []
        for n in sorted(x for x in names if x.startswith("grains/grain_")):
            target = folder / "meshes" / n.split("/")[-1]
            target.parent.mkdir(parents=True, exist_ok=True)
            target.write_bytes(z.read(n))
            meshes.append(read_mesh(target))
    run = run_deck(folder, relax, steps, timeout_s)
    before = initial_spheres(folder)
    mol = before[:, 7].astype(int)
    d50 = float(metrics["grain_stats"]["size"]["median"])
    radius = 0.5 * float(manifest["container"]["diameter_mm"])
    height = float(manifest["container"]["height_mm"])
    report = {"engine": "LAMMPS", "grains": len(meshes), "spheres": int(len(before)),
              "spheres_kept": int(len(run.spheres)),
              "steps": int(run.thermo[-1, 0]) if len(run.thermo) else 0, "wall_seconds": round(run.seconds, 2),
              "porosity_before": metrics.get("porosity")}
    if len(run.spheres) != len(before):
        report["grains_kept"] = int(len(np.unique(run.spheres[:, 1])))
        return report
    after_mm = run.spheres[:, 2:5] / MM
    rots, shifts = rigid_motions(before[:, 2:5] / MM, after_mm, mol)
    world = [v @ r.T + t for (v, _), r, t in zip(meshes, rots, shifts)]
    faces = [f for _, f in meshes]
    centres = np.array([am.centroid(v, f) for v, f in zip(world, faces)])
    radial = np.hypot(centres[:, 0], centres[:, 1])
    inside = (radial <= radius + 0.05 * d50) & (centres[:, 2] >= -0.05 * d50)
    top = height - d50
    solid, region = am.solid_volume(world, faces, radius, 0.0, top)
    ke = run.thermo[:, 2] + run.thermo[:, 3]
    overlap = clump_overlap(after_mm, run.spheres[:, 5] / MM, run.spheres[:, 1].astype(int))
    report.update({
        "grains_kept": int(inside.sum()), "dt_s": float(manifest.get("dem", {}).get("contact", {}).get("dt", 0.0)),
        "max_speed_m_s": float(run.thermo[:, 4].max()), "ke_peak_J": float(ke.max()), "ke_final_J": float(ke[-1]),
        "ke_final_over_peak": float(ke[-1] / ke.max()) if ke.max() > 0 else 0.0,
        "porosity_after": float(1.0 - solid / region),
        "max_clump_overlap_mm": overlap, "max_clump_overlap_d50": overlap / d50, "d50_mm": d50,
        "thermo": run.thermo.tolist(),
    })
    return report
