"""Blender side of the gravity pour. Runs in a child process only:

    python -m sandgen.assembly.blender_pour IN.npz OUT.npz

IN.npz (written by `sandgen.assembly.deposition.write_pour_input`) holds the grain pool in mm, each
grain centred at its volume centroid: `vertices` (sum n_i, 3) float64, `faces` (sum m_i, 3) int64
(indices local to the grain), `vertex_counts` (N,), `face_counts` (N,), `volume` (N,) mm^3, `radius`
(N,) mm (largest vertex distance from the centroid), `margin` (N,) collision margins in scene units, and `params` (a JSON string, see
`deposition.PourParams`).

The scene is scaled by `params.scale` (scene units per mm) so that the median grain is about one unit
across, where Bullet's fixed tolerances work. The container is a closed-bottom cylinder built from
thick convex pieces (a floor slab and wall segments), so bodies cannot tunnel through thin triangles.
Grains are dropped in waves from random positions inside the diameter between the drop heights; each
wave is simulated until the kinetic energy per grain, measured from the frame-to-frame displacement,
falls below a threshold. After each wave the settled transforms become the new initial state and
the next wave, sized from the measured fill level, is added. The pour stops when the level reaches
the fill height.

OUT.npz: `used` (K,) int pool indices in pour order, `position` (K, 3) mm (world position of each
grain's centroid), `rotation` (K, 4) unit quaternions (w, x, y, z), and `report` (a JSON string with
the waves, frames, levels, timing). On failure OUT.npz holds only `error` (a JSON string with the
reason) and the process exits with status 3.
"""

from __future__ import annotations

import json
import math
import sys
import time

import numpy as np

from sandgen.assembly.metrics import quat_to_matrix


class PourFailure(RuntimeError):
    """The pour cannot give a valid packing; the message says why."""


def _grain_arrays(data) -> list[tuple[np.ndarray, np.ndarray]]:
    """Split the concatenated pool arrays into per-grain (vertices, faces)."""
    v_end = np.cumsum(data["vertex_counts"])
    f_end = np.cumsum(data["face_counts"])
    verts = np.split(np.asarray(data["vertices"], dtype=np.float64), v_end[:-1])
    faces = np.split(np.asarray(data["faces"], dtype=np.int64), f_end[:-1])
    return list(zip(verts, faces))


def random_quaternions(rng: np.random.Generator, n: int) -> np.ndarray:
    """Uniformly random unit quaternions (n, 4), (w, x, y, z)."""
    q = rng.normal(size=(n, 4))
    return q / np.linalg.norm(q, axis=1, keepdims=True)


def drop_positions(rng: np.random.Generator, radii: np.ndarray, inner_radius: float,
                   z_range: tuple[float, float], tries: int = 60) -> np.ndarray:
    """Random non-overlapping drop positions inside the diameter (random sequential addition).

    Parameters
    ----------
    radii : (n,) bounding radii of the grains to place (any length unit).
    inner_radius : container inner radius (same unit).
    z_range : (lo, hi) heights of the grain centres.

    Returns
    -------
    (k, 3) positions of the first k grains that could be placed (k <= n); placement stops at the
    first grain that finds no free spot in `tries` attempts (the drop column is full).
    """
    placed: list[np.ndarray] = []
    placed_r: list[float] = []
    cell = 2.0 * float(np.max(radii)) if len(radii) else 1.0
    grid: dict[tuple[int, int, int], list[int]] = {}
    for r in radii:
        lim = inner_radius - r
        if lim <= 0:
            raise PourFailure(f"a grain of radius {r:.4g} does not fit the container of radius {inner_radius:.4g}")
        found = None
        for _ in range(tries):
            rho = lim * math.sqrt(rng.random())
            phi = 2 * math.pi * rng.random()
            p = np.array([rho * math.cos(phi), rho * math.sin(phi), rng.uniform(*z_range)])
            key = tuple((p // cell).astype(int))
            clash = False
            for dx in (-1, 0, 1):
                for dy in (-1, 0, 1):
                    for dz in (-1, 0, 1):
                        for j in grid.get((key[0] + dx, key[1] + dy, key[2] + dz), ()):
                            if np.linalg.norm(placed[j] - p) < placed_r[j] + r:
                                clash = True
                                break
                        if clash:
                            break
                    if clash:
                        break
                if clash:
                    break
            if not clash:
                found = p
                break
        if found is None:
            break
        grid.setdefault(tuple((found // cell).astype(int)), []).append(len(placed))
        placed.append(found)
        placed_r.append(float(r))
    return np.array(placed).reshape(-1, 3)


def fill_level(world_vertices: list[np.ndarray], inner_radius: float, cell: float) -> float:
    """Height of the top of the packing: the mean over columns of side `cell` inside the container
    (centres within inner_radius - cell/2) of the highest grain vertex in the column (0 if empty).
    """
    centres = np.arange(-inner_radius, inner_radius + cell, cell)
    cx, cy = np.meshgrid(centres, centres, indexing="ij")
    inside = np.hypot(cx, cy) <= inner_radius - 0.5 * cell
    top = np.zeros(cx.shape)
    if world_vertices:
        v = np.concatenate(world_vertices)
        i = np.clip(np.round((v[:, 0] + inner_radius) / cell).astype(int), 0, len(centres) - 1)
        j = np.clip(np.round((v[:, 1] + inner_radius) / cell).astype(int), 0, len(centres) - 1)
        np.maximum.at(top, (i, j), v[:, 2])
    return float(np.mean(top[inside]))


# ----------------------------------------------------------------------------- Blender scene


def _new_object(bpy, name: str, vertices: np.ndarray, faces: np.ndarray):
    mesh = bpy.data.meshes.new(name)
    mesh.from_pydata(vertices.tolist(), [], faces.tolist())
    mesh.update()
    return bpy.data.objects.new(name, mesh)


def _prism(points2d: np.ndarray, z0: float, z1: float) -> tuple[np.ndarray, np.ndarray]:
    """A convex prism over a convex polygon (k, 2) between heights z0 < z1 (triangulated fan)."""
    k = len(points2d)
    v = np.vstack([np.c_[points2d, np.full(k, z0)], np.c_[points2d, np.full(k, z1)]])
    faces = []
    for i in range(1, k - 1):
        faces.append([0, i + 1, i])
        faces.append([k, k + i, k + i + 1])
    for i in range(k):
        j = (i + 1) % k
        faces.append([i, j, k + j])
        faces.append([i, k + j, k + i])
    return v, np.array(faces)


def container_pieces(inner_radius: float, wall_height: float, thickness: float,
                     segments: int) -> list[tuple[np.ndarray, np.ndarray]]:
    """Convex pieces of a closed-bottom cylinder: one floor slab and `segments` wall blocks.

    The inner faces of the wall blocks are chords of a polygon circumscribing the inner circle, so
    the free inner radius is at least `inner_radius` everywhere.
    """
    r_in = inner_radius / math.cos(math.pi / segments)
    r_out = r_in + thickness
    ang = np.linspace(0.0, 2 * math.pi, segments, endpoint=False) + math.pi / segments
    floor = np.c_[np.cos(ang), np.sin(ang)] * (r_out + thickness)
    pieces = [_prism(floor, -thickness, 0.0)]
    for a0, a1 in zip(ang, np.roll(ang, -1)):
        quad = np.array([[math.cos(a0) * r_in, math.sin(a0) * r_in], [math.cos(a1) * r_in, math.sin(a1) * r_in],
                         [math.cos(a1) * r_out, math.sin(a1) * r_out], [math.cos(a0) * r_out, math.sin(a0) * r_out]])
        pieces.append(_prism(quad, -thickness, wall_height))
    return pieces


class Scene:
    """The rigid-body scene: container pieces (passive) and the grains added so far (active)."""

    def __init__(self, bpy, params: dict):
        self.bpy = bpy
        self.p = params
        bpy.ops.wm.read_factory_settings(use_empty=True)
        scene = bpy.context.scene
        self.scene = scene
        scene.render.fps = int(params["fps"])
        scene.frame_start = 1
        scene.frame_end = int(params["max_frames_per_wave"]) + 2
        scene.gravity = (0.0, 0.0, -float(params["gravity"]))
        bpy.ops.rigidbody.world_add()
        world = scene.rigidbody_world
        if world.collection is None:
            world.collection = bpy.data.collections.new("RigidBodyWorld")
        world.substeps_per_frame = int(params["substeps"])
        world.solver_iterations = int(params["solver_iterations"])
        world.point_cache.frame_start = 1
        world.point_cache.frame_end = scene.frame_end
        self.world = world
        self.grains: list = []

        s = float(params["scale"])
        pieces = container_pieces(params["inner_radius_mm"] * s, params["wall_height_mm"] * s,
                                  params["wall_thickness_mm"] * s, int(params["wall_segments"]))
        self.container = []
        for i, (v, f) in enumerate(pieces):
            ob = _new_object(bpy, f"container_{i}", v, f)
            scene.collection.objects.link(ob)
            world.collection.objects.link(ob)
            self.container.append(ob)
        self._make_bodies(self.container, passive=True)

    def _make_bodies(self, objects, passive: bool) -> None:
        """Give `objects` rigid-body settings (they are in the world collection already)."""
        bpy = self.bpy
        p = self.p
        with bpy.context.temp_override(selected_objects=objects, selected_editable_objects=objects,
                                       active_object=objects[0], object=objects[0]):
            bpy.ops.rigidbody.objects_add(type="PASSIVE" if passive else "ACTIVE")
        for ob in objects:
            rb = ob.rigid_body
            rb.collision_shape = "CONVEX_HULL" if (passive or p["collision"] == "convex_hull") else "MESH"
            rb.friction = float(p["friction"])
            rb.restitution = float(p["restitution"])
            if not passive:
                rb.linear_damping = float(p["linear_damping"])
                rb.angular_damping = float(p["angular_damping"])
                rb.use_deactivation = True
                rb.deactivate_linear_velocity = float(p["sleep_linear"])
                rb.deactivate_angular_velocity = float(p["sleep_angular"])

    def add_grains(self, names, meshes, volumes, margins, positions, quats) -> None:
        """Add active grains (scene units) at the given positions and orientations."""
        bpy = self.bpy
        new = []
        for name, (v, f), pos, q in zip(names, meshes, positions, quats):
            ob = _new_object(bpy, name, v, f)
            ob.rotation_mode = "QUATERNION"
            ob.rotation_quaternion = tuple(q)
            ob.location = tuple(pos)
            self.scene.collection.objects.link(ob)
            self.world.collection.objects.link(ob)
            new.append(ob)
        self._make_bodies(new, passive=False)
        for ob, vol, margin in zip(new, volumes, margins):
            ob.rigid_body.mass = float(vol)  # unit density: only mass ratios matter
            # Bullet inflates a (simplified) hull by the margin, so the collided shape covers the
            # grain's full hull; a triangle-mesh shape gets a thin margin (1 % of the median D)
            # instead of Blender's default 0.04 units (4 % here).
            ob.rigid_body.use_margin = True
            ob.rigid_body.collision_margin = float(margin) if self.p["collision"] == "convex_hull" else 0.01
        self.grains.extend(new)

    def restart(self) -> None:
        """Rewind the simulation to the first frame with the current (original) transforms."""
        self.world.point_cache.frame_end = self.scene.frame_end  # touching the cache resets it
        bpy = self.bpy
        with bpy.context.temp_override(point_cache=self.world.point_cache):
            bpy.ops.ptcache.free_bake()
        self.scene.frame_set(1)

    def transforms(self) -> tuple[np.ndarray, np.ndarray]:
        """Evaluated world transforms of the grains: positions (n, 3), quaternions (n, 4)."""
        deps = self.bpy.context.evaluated_depsgraph_get()
        pos = np.empty((len(self.grains), 3))
        quat = np.empty((len(self.grains), 4))
        for i, ob in enumerate(self.grains):
            m = ob.evaluated_get(deps).matrix_world
            pos[i] = m.translation
            quat[i] = m.to_quaternion()
        return pos, quat

    def freeze(self, pos: np.ndarray, quat: np.ndarray) -> None:
        """Make the given transforms the grains' initial state for the next wave."""
        for ob, p, q in zip(self.grains, pos, quat):
            ob.location = tuple(p)
            ob.rotation_quaternion = tuple(q)
            ob.rigid_body.use_start_deactivated = True  # settled: asleep until something hits it


def settle(scene: Scene, params: dict, radii: np.ndarray, report: dict) -> tuple[np.ndarray, np.ndarray, int]:
    """Step the simulation until the wave has settled.

    Settled means: after the last grain has landed (no grain above the wall top), the kinetic energy
    per grain, 0.5 |dx/dt|^2 + 0.5 (r |d(angle)/dt|)^2 with dx the frame-to-frame displacement,
    divided by g * median D, stays below `ke_threshold` for `settle_frames` frames.

    Returns positions, quaternions (scene units) and the number of frames simulated.
    Raises PourFailure when a grain escapes or moves too fast (an explosion) or when the wave does
    not settle within `max_frames_per_wave` frames.
    """
    p = params
    dt = 1.0 / float(p["fps"])
    g = float(p["gravity"])
    d_unit = float(p["median_d_mm"]) * float(p["scale"])
    r_in = float(p["inner_radius_mm"]) * float(p["scale"])
    wall_top = float(p["wall_height_mm"]) * float(p["scale"])
    v_limit = 3.0 * math.sqrt(2.0 * g * float(p["drop_mm"][1]) * float(p["scale"])) + 10.0 * d_unit / dt
    prev_pos, prev_quat = scene.transforms()
    quiet = 0
    for frame in range(2, int(p["max_frames_per_wave"]) + 2):
        scene.scene.frame_set(frame)
        pos, quat = scene.transforms()
        if not np.all(np.isfinite(pos)):
            raise PourFailure(f"exploded: non-finite grain position at frame {frame}")
        v = np.linalg.norm(pos - prev_pos, axis=1) / dt
        dots = np.clip(np.abs(np.sum(quat * prev_quat, axis=1)), 0.0, 1.0)
        w = 2.0 * np.arccos(dots) / dt
        if np.max(v) > v_limit:
            raise PourFailure(f"exploded: grain speed {np.max(v) / d_unit:.3g} D/s at frame {frame}")
        radial = np.hypot(pos[:, 0], pos[:, 1])
        if np.any(radial > r_in + 0.5 * d_unit) or np.any(pos[:, 2] < -0.5 * d_unit):
            k = int(np.argmax(np.maximum(radial - r_in, -pos[:, 2])))
            raise PourFailure(f"a grain left the container at frame {frame} "
                              f"(r={radial[k] / p['scale']:.4g} mm, z={pos[k, 2] / p['scale']:.4g} mm)")
        ke = np.mean(0.5 * v ** 2 + 0.5 * (radii * w) ** 2) / (g * d_unit)
        landed = np.all(pos[:, 2] < wall_top)
        quiet = quiet + 1 if (landed and ke < float(p["ke_threshold"])) else 0
        prev_pos, prev_quat = pos, quat
        if quiet >= int(p["settle_frames"]):
            report["ke_last"] = float(ke)
            return pos, quat, frame - 1
    raise PourFailure(f"timed out: wave did not settle within {p['max_frames_per_wave']} frames "
                      f"(kinetic energy {ke:.3g} g*D per grain, threshold {p['ke_threshold']})")


def pour(data, params: dict, progress=None) -> dict:
    """Run the whole pour (imports bpy). Returns the OUT arrays as a dict."""
    import bpy

    t0 = time.time()
    s = float(params["scale"])
    meshes_mm = _grain_arrays(data)
    volumes = np.asarray(data["volume"], dtype=np.float64)
    radii_mm = np.asarray(data["radius"], dtype=np.float64)
    margins = np.asarray(data["margin"], dtype=np.float64)
    n_pool = len(meshes_mm)
    rng = np.random.default_rng(int(params["seed"]))
    scene = Scene(bpy, params)
    target = float(params["fill_height_mm"])
    r_in_mm = float(params["inner_radius_mm"])
    cell_mm = float(params["median_d_mm"])
    expected = int(params["expected_count"])

    used: list[int] = []
    pos = np.zeros((0, 3))
    quat = np.zeros((0, 4))
    level = 0.0
    waves = []
    next_wave = max(1, round(float(params["first_wave_fraction"]) * expected))
    for wave in range(int(params["max_waves"])):
        start = len(used)
        if start >= n_pool:
            raise PourFailure(f"grain pool exhausted: {n_pool} grains poured, fill level {level:.4g} mm "
                              f"of {target:.4g} mm")
        candidates = np.arange(start, min(n_pool, start + next_wave))
        drop = drop_positions(rng, radii_mm[candidates] * 1.02, r_in_mm, tuple(params["drop_mm"]))
        k = len(drop)
        if k == 0:
            raise PourFailure("no grain could be placed in the drop column")
        idx = candidates[:k]
        q_new = random_quaternions(rng, k)
        scene.restart()
        scene.add_grains([f"grain_{i}" for i in idx], [(meshes_mm[i][0] * s, meshes_mm[i][1]) for i in idx],
                         volumes[idx] * s ** 3, margins[idx], drop * s, q_new)
        used.extend(int(i) for i in idx)
        scene.scene.frame_set(1)
        wave_report: dict = {"wave": wave + 1, "added": int(k)}
        pos_s, quat, frames = settle(scene, params, radii_mm[np.array(used)] * s, wave_report)
        scene.freeze(pos_s, quat)
        pos = pos_s / s
        rot = quat_to_matrix(quat)
        world = [meshes_mm[i][0] @ rot[j].T + pos[j] for j, i in enumerate(used)]
        level = fill_level(world, r_in_mm, cell_mm)
        wave_report.update(frames=int(frames), level_mm=level, seconds=round(time.time() - t0, 2))
        waves.append(wave_report)
        if progress:
            progress(wave_report)
        if level >= target:
            break
        # Correct the count from what the pour has shown: grains per mm of fill so far.
        # A few percent over, so that the last waves are not many small ones (each costs a fall and
        # a settling of the whole packing); grains above the container are struck off afterwards.
        needed = math.ceil(len(used) * target / max(level, 1e-9) * 1.05) - len(used)
        next_wave = max(int(params["min_wave"]), needed)
    else:
        raise PourFailure(f"container not filled after {params['max_waves']} waves "
                          f"(fill level {level:.4g} mm of {target:.4g} mm)")
    report = {"waves": waves, "grains_poured": len(used), "fill_level_mm": level,
              "frames": int(sum(w["frames"] for w in waves)), "seconds": round(time.time() - t0, 2)}
    return {"used": np.array(used, dtype=np.int64), "position": pos, "rotation": quat,
            "report": np.array(json.dumps(report))}


def main(argv: list[str]) -> int:
    if len(argv) != 2:
        print("usage: python -m sandgen.assembly.blender_pour IN.npz OUT.npz", file=sys.stderr)
        return 2
    src, dst = argv
    data = np.load(src, allow_pickle=False)
    params = json.loads(str(data["params"]))

    def progress(wave: dict) -> None:
        print("WAVE " + json.dumps(wave), flush=True)

    try:
        out = pour(data, params, progress)
    except PourFailure as exc:
        np.savez(dst, error=np.array(json.dumps({"reason": str(exc)})))
        return 3
    np.savez(dst, **out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
