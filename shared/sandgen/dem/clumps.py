"""Multi-sphere clumps of grains, by the Euclidean-distance-transform method of CLUMP (Angelidakis,
Nadimi and Utili, 2021), written here for this package's meshes.

The grain is voxelized (sandgen.dem.voxels); every inside voxel centre knows its distance to the
surface, the radius of the largest sphere centred there that stays inside the grain. Spheres are
placed one at a time: the distance transform of the voxels no sphere covers yet says where the
deepest uncovered pocket is; among the voxels at least 80 % as deep as the deepest, the one farthest
from the surface becomes the next centre, with that distance as its radius. Placement stops when the
spheres cover the fraction `accuracy` of the grain's inside voxels (the one parameter: higher, more
spheres and a closer fit), when the deepest pocket is thinner than half a voxel, or at `max_spheres`; a clump has at least
MIN_SPHERES spheres where the grain leaves room for them.

The spheres lie inside the grain, so a clump's volume is at most the grain's (a DEM code gets the
grain's own mass and inertia beside the spheres, see the writers). `clump_errors` measures a clump
against its mesh: volume, principal moments of inertia (both on a grid twice as fine as the
voxelization, against the mesh's exact values), and the distance of the mesh surface from the
spheres' union.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from sandgen.dem.voxels import VoxelGrid, surface_points, voxelize

DEFAULT_ACCURACY = 0.8
ACCURACY_RANGE = (0.5, 0.99)  # inclusive
DEFAULT_RESOLUTION = 40  # voxels across the largest bounding-box side
MAX_SPHERES = 400
MIN_SPHERES = 2  # LAMMPS's rigid bodies take no single particle
_CANDIDATE_DEPTH = 0.5
CANDIDATES = 40  # centres tried per sphere
MAX_OFFSET = 2.0  # voxels


@dataclass
class Clump:
    """Spheres of one grain in the frame of its mesh: centres (k, 3) mm, radii (k,) mm; the accuracy
    it was made for and its errors against the mesh (clump_errors)."""

    centres: np.ndarray
    radii: np.ndarray
    accuracy: float
    errors: dict = field(default_factory=dict)

    @property
    def n_spheres(self) -> int:
        return int(len(self.radii))

    def shifted(self, offset: np.ndarray) -> "Clump":
        """The same clump with its centres moved by `offset` (3,) mm."""
        return Clump(self.centres + np.asarray(offset, dtype=np.float64), self.radii.copy(), self.accuracy,
                     dict(self.errors))

    def to_bytes(self) -> bytes:
        """Little-endian float64 rows x, y, z, r (mm)."""
        return np.column_stack([self.centres, self.radii]).astype("<f8").tobytes()

    @classmethod
    def from_bytes(cls, blob: bytes, accuracy: float, errors: dict | None = None) -> "Clump":
        rows = np.frombuffer(blob, dtype="<f8").reshape(-1, 4)
        return cls(rows[:, :3].copy(), rows[:, 3].copy(), float(accuracy), dict(errors or {}))


def check_accuracy(accuracy: float) -> float:
    """`accuracy` as a float if it lies in ACCURACY_RANGE, else ValueError naming the range."""
    a = float(accuracy)
    lo, hi = ACCURACY_RANGE
    if not (lo <= a <= hi):
        raise ValueError(f"clump accuracy must lie in [{lo}, {hi}] (the fraction of the grain's volume the "
                         f"spheres fill), got {accuracy!r}")
    return a


def _cover(covered: np.ndarray, grid: VoxelGrid, centre: np.ndarray, r: float) -> None:
    """Mark the voxel centres within r of centre (mm) as covered."""
    lo = np.maximum(0, np.floor((centre - r - grid.origin) / grid.pitch).astype(int))
    hi = np.minimum(np.array(covered.shape) - 1, np.ceil((centre + r - grid.origin) / grid.pitch).astype(int))
    ax = [grid.origin[a] + grid.pitch * np.arange(lo[a], hi[a] + 1) for a in range(3)]
    d2 = ((ax[0][:, None, None] - centre[0]) ** 2 + (ax[1][None, :, None] - centre[1]) ** 2
          + (ax[2][None, None, :] - centre[2]) ** 2)
    covered[lo[0]:hi[0] + 1, lo[1]:hi[1] + 1, lo[2]:hi[2] + 1] |= d2 <= r * r


def _counts_within(mask: np.ndarray, grid: VoxelGrid, centres: np.ndarray, radii: np.ndarray) -> np.ndarray:
    """Numbers (c,) of true voxels of `mask` whose centres lie within radii[i] of centres[i] (mm), all
    candidates against all true voxels at once."""
    p = grid.centres(np.argwhere(mask))
    d2 = ((p[None, :, 0] - centres[:, 0, None]) ** 2 + (p[None, :, 1] - centres[:, 1, None]) ** 2
          + (p[None, :, 2] - centres[:, 2, None]) ** 2)
    return (d2 <= (radii * radii)[:, None]).sum(1)


def place_spheres(grid: VoxelGrid, accuracy: float, max_spheres: int = MAX_SPHERES) -> tuple[np.ndarray, np.ndarray]:
    """The greedy placement of the module docstring on a voxelized grain. Returns centres (k, 3) and
    radii (k,), mm, before the volume match."""
    from scipy.ndimage import distance_transform_edt

    inside = grid.inside
    target = accuracy * int(inside.sum())
    covered = np.zeros_like(inside)
    centres, radii = [], []
    while len(radii) < max_spheres:
        remaining = inside & ~covered
        if int(inside.sum() - remaining.sum()) >= target and len(radii) >= MIN_SPHERES:
            break
        depth = distance_transform_edt(remaining)
        deepest = float(depth.max())
        if deepest < 0.5:
            break
        pool = np.argwhere(depth >= _CANDIDATE_DEPTH * deepest)
        reach = grid.distance[tuple(pool.T)]
        tried = pool[np.argsort(-reach, kind="stable")[:CANDIDATES]]
        c, r = grid.centres(tried), grid.distance[tuple(tried.T)].astype(np.float64)
        gains = _counts_within(remaining, grid, c, r)
        best = int(np.argmax(gains))  # the first of the largest gain
        if gains[best] <= 0:
            break
        _cover(covered, grid, c[best], float(r[best]))
        centres.append(c[best])
        radii.append(float(r[best]))
    if not radii:
        raise ValueError("no sphere fits the grain on this grid")
    return np.array(centres), np.array(radii)


def volume_offset(grid: VoxelGrid, centres: np.ndarray, radii: np.ndarray) -> float:
    """The common radius offset (mm, between 0 and MAX_OFFSET voxels) at which the spheres' union covers
    as many voxel centres as the grain has inside (bisection)."""
    target = int(grid.inside.sum())

    def count(t: float) -> int:
        mask = np.zeros_like(grid.inside)
        for c, r in zip(centres, radii):
            _cover(mask, grid, c, r + t)
        return int(mask.sum())

    lo, hi = 0.0, MAX_OFFSET * grid.pitch
    if count(lo) >= target:
        return 0.0
    if count(hi) <= target:
        return hi
    for _ in range(12):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if count(mid) < target else (lo, mid)
    return 0.5 * (lo + hi)


def make_clump(vertices: np.ndarray, faces: np.ndarray, accuracy: float = DEFAULT_ACCURACY,
               resolution: int = DEFAULT_RESOLUTION, d_mm: float | None = None,
               max_spheres: int = MAX_SPHERES) -> Clump:
    """The clump of a closed grain mesh (mm) at `accuracy` (ACCURACY_RANGE), with its errors.

    d_mm : the grain's size D (for the surface distances relative to D); measured when None.
    Raises ValueError for an accuracy out of range or a mesh without inside.
    """
    accuracy = check_accuracy(accuracy)
    v = np.asarray(vertices, dtype=np.float64)
    f = np.asarray(faces, dtype=np.int64)
    grid = voxelize(v, f, resolution)
    centres, radii = place_spheres(grid, accuracy, max_spheres)
    radii = radii + volume_offset(grid, centres, radii)
    return Clump(centres, radii, accuracy, clump_errors(v, f, centres, radii, d_mm, resolution))


def mesh_mass_properties(vertices: np.ndarray, faces: np.ndarray) -> tuple[float, np.ndarray, np.ndarray]:
    """Volume (mm^3), volume centroid (3,) mm and inertia tensor (3, 3) about the centroid at unit
    density (mm^5) of a closed mesh."""
    import trimesh

    m = trimesh.Trimesh(np.asarray(vertices, dtype=np.float64), np.asarray(faces, dtype=np.int64), process=False)
    props = m.mass_properties
    return float(props["volume"]), np.asarray(props["center_mass"]), np.asarray(props["inertia"])


def union_mass_properties(centres: np.ndarray, radii: np.ndarray, pitch: float) -> tuple[float, np.ndarray, np.ndarray]:
    """Volume, centroid and inertia tensor about the centroid (unit density) of the union of spheres,
    from the centres of a grid of `pitch` (mm) that fall inside at least one sphere."""
    lo = (centres - radii[:, None]).min(axis=0) - pitch
    hi = (centres + radii[:, None]).max(axis=0) + pitch
    shape = tuple(int(n) for n in np.ceil((hi - lo) / pitch).astype(int) + 1)
    grid = VoxelGrid(origin=lo + 0.5 * pitch, pitch=pitch, inside=np.zeros(shape, dtype=bool),
                     distance=np.zeros(0))
    mask = np.zeros(shape, dtype=bool)
    for c, r in zip(centres, radii):
        _cover(mask, grid, c, r)
    pts = grid.centres(np.argwhere(mask))
    dv = pitch ** 3
    volume = len(pts) * dv
    com = pts.mean(axis=0)
    q = pts - com
    # The inertia of each small cube about its own centre (dv * pitch^2 / 6 on each axis) is included.
    second = (q.T @ q) * dv
    inertia = np.eye(3) * (np.trace(second) + len(pts) * dv * pitch ** 2 / 6.0) - second
    return volume, com, inertia


def union_signed_distance(points: np.ndarray, centres: np.ndarray, radii: np.ndarray) -> np.ndarray:
    """(n,) signed distance (mm) of points to the union of spheres: min over spheres of |p - c| - r
    (negative inside; exact outside the union, a bound inside)."""
    from scipy.spatial import cKDTree

    tree = cKDTree(centres)
    k = min(len(radii), 32)
    dist, idx = tree.query(points, k=k)
    dist, idx = dist.reshape(len(points), -1), idx.reshape(len(points), -1)
    near = (dist - radii[idx]).min(axis=1)
    if k < len(radii):  # a large sphere beyond the k nearest centres can still be closer
        big = np.argsort(radii)[-8:]
        near = np.minimum(near, (np.linalg.norm(points[:, None, :] - centres[big][None], axis=2) - radii[big]).min(axis=1))
    return near


def clump_errors(vertices: np.ndarray, faces: np.ndarray, centres: np.ndarray, radii: np.ndarray,
                 d_mm: float | None = None, resolution: int = DEFAULT_RESOLUTION) -> dict:
    """A clump's errors against its mesh.

    Returns
    -------
    {"n_spheres", "volume_error" (signed, (V_clump - V_mesh) / V_mesh), "inertia_error" (largest of
    |I_clump,k - I_mesh,k| / I_mesh,k over the sorted principal moments at one density),
    "surface_mean_d", "surface_max_d" (mean and largest |distance| of points on the mesh surface from
    the spheres' union, fractions of D), "d_mm"}.
    """
    v = np.asarray(vertices, dtype=np.float64)
    f = np.asarray(faces, dtype=np.int64)
    if d_mm is None:
        from sandgen.geometry.sphere import min_sphere_diameter

        d_mm = float(min_sphere_diameter(v))
    extent = float((v.max(axis=0) - v.min(axis=0)).max())
    vol_m, _, inertia_m = mesh_mass_properties(v, f)
    vol_c, _, inertia_c = union_mass_properties(centres, radii, extent / (2 * resolution))
    pm = np.sort(np.linalg.eigvalsh(inertia_m))
    pc = np.sort(np.linalg.eigvalsh(inertia_c))
    surf = surface_points(v, f, extent / resolution)
    rng = np.random.default_rng(0)
    if len(surf) > 4000:
        surf = surf[rng.choice(len(surf), 4000, replace=False)]
    gap = np.abs(union_signed_distance(surf, centres, radii))
    return {
        "n_spheres": int(len(radii)),
        "volume_error": float((vol_c - vol_m) / vol_m),
        "inertia_error": float(np.max(np.abs(pc - pm) / pm)),
        "surface_mean_d": float(gap.mean() / d_mm),
        "surface_max_d": float(gap.max() / d_mm),
        "d_mm": float(d_mm),
    }
