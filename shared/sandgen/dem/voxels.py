"""A grain on a voxel grid: which voxel centres lie inside the closed mesh, and how far each lies from
the surface.

Inside: a scanline fill. Every column of voxel centres along z is a vertical line; the line meets the
mesh's triangles at heights found by a 2D point-in-triangle test, and a voxel centre is inside when
an odd number of those heights lie below it. The grid is shifted by a fraction of a voxel that no
mesh built on round numbers shares, so that lines do not run through edges or vertices.

Distance: the Euclidean distance transform of the inside voxels (scipy), from each inside centre to
the nearest outside centre: the surface lies between the two, so this is the surface distance plus
up to one voxel, half a voxel on average (the radius CLUMP's method gives a sphere at that voxel).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

_SHIFT = np.array([0.1234567, 0.2718281, 0.0])  # fractions of a voxel (x, y); z needs none


@dataclass
class VoxelGrid:
    """Voxel centres origin + pitch * (i, j, k) (mm); `inside` (nx, ny, nz) bool; `distance` (same
    shape) mm from each inside centre to the nearest outside centre (0 outside)."""

    origin: np.ndarray
    pitch: float
    inside: np.ndarray
    distance: np.ndarray

    def centres(self, index: np.ndarray) -> np.ndarray:
        """Coordinates (n, 3) mm of voxel indices (n, 3)."""
        return self.origin + self.pitch * np.asarray(index, dtype=np.float64)

    @property
    def axes(self) -> list[np.ndarray]:
        return [self.origin[a] + self.pitch * np.arange(self.inside.shape[a]) for a in range(3)]


def surface_points(vertices: np.ndarray, faces: np.ndarray, spacing: float) -> np.ndarray:
    """Points on every triangle on a barycentric lattice whose step is at most `spacing` (mm)."""
    a, b, c = (vertices[faces[:, k]] for k in range(3))
    longest = float(max(np.linalg.norm(b - a, axis=1).max(), np.linalg.norm(c - b, axis=1).max(),
                        np.linalg.norm(a - c, axis=1).max()))
    m = max(1, math.ceil(longest / spacing))
    i, j = np.meshgrid(np.arange(m + 1), np.arange(m + 1), indexing="ij")
    keep = i + j <= m
    u, v = i[keep] / m, j[keep] / m
    w = 1.0 - u - v
    pts = a[:, None, :] * w[None, :, None] + b[:, None, :] * u[None, :, None] + c[:, None, :] * v[None, :, None]
    return pts.reshape(-1, 3)


def inside_mask(vertices: np.ndarray, faces: np.ndarray, origin: np.ndarray, pitch: float,
                shape: tuple[int, int, int]) -> np.ndarray:
    """Voxel centres inside the closed mesh (scanline parity along z), bool array of `shape`.

    Every triangle is paired with the columns inside its (x, y) bounding box, all triangles at once;
    each column it covers toggles the parity at the height where it crosses the column."""
    nx, ny, nz = shape
    tri = vertices[faces]  # (m, 3, 3)
    (x0, x1, x2), (y0, y1, y2), (z0, z1, z2) = (tri[:, :, a].T for a in range(3))
    xs, ys = tri[:, :, 0], tri[:, :, 1]
    i_lo = np.maximum(0, np.ceil((xs.min(1) - origin[0]) / pitch)).astype(np.int64)
    i_hi = np.minimum(nx - 1, np.floor((xs.max(1) - origin[0]) / pitch)).astype(np.int64)
    j_lo = np.maximum(0, np.ceil((ys.min(1) - origin[1]) / pitch)).astype(np.int64)
    j_hi = np.minimum(ny - 1, np.floor((ys.max(1) - origin[1]) / pitch)).astype(np.int64)
    det = (y1 - y2) * (x0 - x2) + (x2 - x1) * (y0 - y2)
    ni, nj = i_hi - i_lo + 1, j_hi - j_lo + 1
    # a vertical triangle (det 0) is grazed by the lines, not crossed
    counts = np.where((ni > 0) & (nj > 0) & (np.abs(det) >= 1e-300), ni * nj, 0)
    t = np.repeat(np.arange(len(tri)), counts)
    local = np.arange(t.size) - np.repeat(np.cumsum(counts) - counts, counts)
    ii = i_lo[t] + local // nj[t]
    jj = j_lo[t] + local % nj[t]
    px = origin[0] + pitch * ii
    py = origin[1] + pitch * jj
    x2t, y2t, dt = x2[t], y2[t], det[t]
    l0 = ((y1[t] - y2t) * (px - x2t) + (x2t - x1[t]) * (py - y2t)) / dt
    l1 = ((y2t - y0[t]) * (px - x2t) + (x0[t] - x2t) * (py - y2t)) / dt
    l2 = 1.0 - l0 - l1
    hit = (l0 >= 0) & (l1 >= 0) & (l2 >= 0)
    t, ii, jj = t[hit], ii[hit], jj[hit]
    z = l0[hit] * z0[t] + l1[hit] * z1[t] + l2[hit] * z2[t]
    k = np.clip(np.ceil((z - origin[2]) / pitch).astype(np.int64), 0, nz)
    toggles = np.bincount((ii * ny + jj) * (nz + 1) + k, minlength=nx * ny * (nz + 1)).reshape(nx, ny, nz + 1)
    return (np.cumsum(toggles, axis=2)[:, :, :nz] % 2).astype(bool)


def voxelize(vertices: np.ndarray, faces: np.ndarray, resolution: int) -> VoxelGrid:
    """The grain on a grid of `resolution` voxels across its largest bounding-box side (mm)."""
    from scipy.ndimage import distance_transform_edt

    if resolution < 8:
        raise ValueError("voxel resolution must be at least 8")
    v = np.asarray(vertices, dtype=np.float64)
    f = np.asarray(faces, dtype=np.int64)
    lo, hi = v.min(axis=0), v.max(axis=0)
    pitch = float((hi - lo).max()) / resolution
    if not pitch > 0:
        raise ValueError("a grain mesh of zero extent has no clump")
    origin = lo - pitch + _SHIFT * pitch
    shape = tuple(int(n) for n in np.ceil((hi - origin) / pitch).astype(int) + 2)
    inside = inside_mask(v, f, origin, pitch, shape)
    if not inside.any():
        raise ValueError("no voxel centre lies inside the grain mesh (not closed, or too thin for the grid)")
    distance = distance_transform_edt(inside) * pitch
    return VoxelGrid(origin=origin, pitch=pitch, inside=inside, distance=distance)
