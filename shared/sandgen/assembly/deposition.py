"""Deposition driver: prepares a grain pool, runs the Blender pour in a child process, reads back the
final transforms. A Blender crash, hang or failed pour becomes a `DepositionError` with its reason;
nothing of Blender runs in the calling process.
"""

from __future__ import annotations

import dataclasses
import json
import math
import os
import subprocess
import sys
import tempfile
import threading
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from sandgen.extras import MissingExtra, require


class DepositionError(RuntimeError):
    """A failed, exploded or timed-out pour, or an assembly that fails its checks; str() is the reason."""


class InterpenetrationError(DepositionError):
    """A settled pour whose neighbours overlap deeper than the check allows (a finer time step helps)."""


@dataclass(frozen=True)
class Container:
    """Closed-bottom cylinder, mm. The fill height is the height the packing must reach."""

    diameter_mm: float = 1.4
    height_mm: float = 2.5

    def __post_init__(self):
        if not (self.diameter_mm > 0 and self.height_mm > 0 and math.isfinite(self.diameter_mm)
                and math.isfinite(self.height_mm)):
            raise ValueError("container diameter and height must be positive numbers (mm)")

    @property
    def radius_mm(self) -> float:
        return 0.5 * self.diameter_mm

    @property
    def volume_mm3(self) -> float:
        return math.pi * self.radius_mm ** 2 * self.height_mm


@dataclass
class PourParams:
    """Settings of the Blender pour (lengths in mm unless named otherwise)."""

    seed: int = 0
    collision: str = "convex_hull"  # or "mesh"
    drop_mm: tuple[float, float] = (7.0, 14.0)  # heights of the grain centres at release
    wall_collar: float = 0.3  # the simulated wall is at least this fraction taller than the container
    hull_vertices: int = 96  # vertices of the simplified convex hull Bullet collides
    margin_fraction: float = 0.5  # collision margin, fraction of the simplified hull's largest deviation
    fps: int = 24
    substeps: int = 10
    solver_iterations: int = 10
    gravity: float = 9.81  # scene units / s^2
    friction: float = 0.5
    restitution: float = 0.0
    linear_damping: float = 0.1
    angular_damping: float = 0.2
    sleep_linear: float = 0.4  # scene units (median D) / s
    sleep_angular: float = 0.5  # rad / s
    ke_threshold: float = 1e-4  # kinetic energy per grain / (g * median D) counted as settled
    settle_frames: int = 10
    max_frames_per_wave: int = 1500
    max_waves: int = 10
    first_wave_fraction: float = 0.9
    timeout_s: float | None = None  # None: 600 s + 2 s per expected grain
    extra: dict = field(default_factory=dict)


@dataclass
class PourResult:
    """Final state of a pour: pool indices used (k,), centroid positions (k, 3) mm,
    rotations (k, 4) quaternions (w, x, y, z), and the pour report (waves, frames, seconds)."""

    used: np.ndarray
    position: np.ndarray
    rotation: np.ndarray
    report: dict


def collision_hull(vertices: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray, float]:
    """A convex hull of at most `n` of the mesh's own hull vertices, spread by farthest-point sampling,
    and the margin that makes it cover the full hull.

    Bullet's cost per step grows with the hull's vertex count. A subset of the hull vertices gives an
    inscribed hull; Bullet inflates a hull by its collision margin, so a margin equal to the largest
    distance of a full-hull vertex outside the subset hull makes the collided shape contain the grain.

    Parameters
    ----------
    vertices : (v, 3) grain vertices (any unit).
    n : largest number of hull vertices kept (>= 8).

    Returns
    -------
    (k, 3) hull vertices, (f, 3) hull faces, margin (vertex units).
    """
    import trimesh

    from sandgen.assembly.metrics import Hull

    hull = trimesh.convex.convex_hull(vertices)
    hv = np.asarray(hull.vertices)
    if len(hv) > n:
        chosen = [int(np.argmax(np.linalg.norm(hv - hv.mean(axis=0), axis=1)))]
        dist = np.linalg.norm(hv - hv[chosen[0]], axis=1)
        for _ in range(n - 1):
            k = int(np.argmax(dist))
            chosen.append(k)
            dist = np.minimum(dist, np.linalg.norm(hv - hv[k], axis=1))
        hull = trimesh.convex.convex_hull(hv[chosen])
    margin = max(0.0, float(Hull(np.asarray(hull.vertices)).signed_distance(hv).max()))
    return np.asarray(hull.vertices), np.asarray(hull.faces), margin


def scene_params(container: Container, median_d: float, expected: int, p: PourParams) -> dict:
    """The JSON parameters the Blender script reads (see blender_pour's docstring)."""
    if not median_d > 0:
        raise ValueError("median grain size must be positive")
    params = {k: v for k, v in dataclasses.asdict(p).items() if k not in ("extra", "timeout_s", 
                                                                          "wall_collar", "hull_vertices",
                                                                          "margin_fraction")}
    # The simulated wall reaches up to just below the drop zone, so grains bouncing off the pile stay
    # inside; the drop zone moves up for containers taller than it.
    wall = container.height_mm * (1.0 + p.wall_collar)
    lift = max(0.0, wall / 0.9 - p.drop_mm[0])
    drop = [p.drop_mm[0] + lift, p.drop_mm[1] + lift]
    params.update(
        scale=1.0 / median_d,  # scene units per mm: the median grain is one unit across
        median_d_mm=median_d,
        inner_radius_mm=container.radius_mm,
        wall_height_mm=0.9 * drop[0],
        wall_thickness_mm=max(2.0 * median_d, 0.05 * container.diameter_mm),
        wall_segments=48,
        fill_height_mm=container.height_mm,
        expected_count=int(expected),
        min_wave=max(3, math.ceil(0.5 * math.pi * container.radius_mm ** 2 / median_d ** 2)),  # half a layer
        drop_mm=drop,
    )
    params.update(p.extra)
    return params


def write_pour_input(path: Path, meshes: list[tuple[np.ndarray, np.ndarray]], volumes: np.ndarray,
                     params: dict, hull_vertices: int, margin_fraction: float) -> None:
    """Write IN.npz for the Blender script. `meshes` are centred at their centroids (mm).

    With margin_fraction 1 the collided shapes contain the grains' hulls (contacts leave gaps up to
    twice the simplification error); with 0.5 the true hulls meet within about +-1 deviation.
    """
    bodies = [collision_hull(v, hull_vertices) if params["collision"] == "convex_hull" else (v, f, 0.0)
              for v, f in meshes]
    np.savez(
        path,
        vertices=np.concatenate([b[0] for b in bodies]),
        faces=np.concatenate([b[1] for b in bodies]).astype(np.int64),
        vertex_counts=np.array([len(b[0]) for b in bodies]),
        face_counts=np.array([len(b[1]) for b in bodies]),
        volume=np.asarray(volumes, dtype=np.float64),
        radius=np.array([np.linalg.norm(v, axis=1).max() for v, _ in meshes]),
        margin=np.array([b[2] for b in bodies]) * params["scale"] * margin_fraction,
        params=np.array(json.dumps(params)),
    )


def run_pour(meshes: list[tuple[np.ndarray, np.ndarray]], volumes: np.ndarray, container: Container,
             median_d: float, expected: int, params: PourParams,
             progress: Callable[[dict], None] | None = None) -> PourResult:
    """Pour a pool of grains in a child Blender process.

    Parameters
    ----------
    meshes : pool of grains, each (vertices (n, 3) mm centred at its volume centroid, faces (m, 3)),
        in the order they may be used.
    volumes : (N,) grain volumes, mm^3 (mass is proportional).
    container : the cylinder; median_d : median D of the pool, mm (sets the scene scale).
    expected : estimated number of grains to fill the container (sizes the first wave).
    progress : called with each wave's report (dict) as the child prints it.

    Returns
    -------
    PourResult. Raises DepositionError (reason) on a failed, exploded or timed-out pour or a crash.
    """
    try:
        require("deposition", "pouring an assembly")
    except MissingExtra as exc:
        raise DepositionError(str(exc)) from None
    scene = scene_params(container, median_d, expected, params)
    with tempfile.TemporaryDirectory(prefix="sandgen-pour-") as tmp:
        src, dst = Path(tmp) / "in.npz", Path(tmp) / "out.npz"
        write_pour_input(src, meshes, volumes, scene, params.hull_vertices, params.margin_fraction)
        cmd = [sys.executable, "-m", "sandgen.assembly.blender_pour", str(src), str(dst)]
        env = dict(os.environ, OMP_NUM_THREADS=os.environ.get("OMP_NUM_THREADS", "1"))
        log: list[str] = []
        proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env,
                                cwd=tmp)
        def read() -> None:
            for line in proc.stdout:
                if line.startswith("WAVE ") and progress is not None:
                    progress(json.loads(line[5:]))
                log.append(line.rstrip())
                del log[:-40]

        reader = threading.Thread(target=read, daemon=True)
        reader.start()
        timeout = params.timeout_s if params.timeout_s is not None else 600.0 + 2.0 * expected
        try:
            rc = proc.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
            raise DepositionError(f"timed out: the Blender pour ran longer than {timeout:.0f} s") from None
        reader.join(timeout=5)
        if dst.exists():
            out = np.load(dst, allow_pickle=False)
            if "error" in out:
                raise DepositionError(json.loads(str(out["error"]))["reason"])
            if rc == 0:
                return PourResult(used=out["used"], position=out["position"], rotation=out["rotation"],
                                  report=json.loads(str(out["report"])))
        tail = " | ".join(line for line in log[-5:] if line.strip())
        raise DepositionError(f"the Blender process failed (exit status {rc}): {tail or 'no output'}")
