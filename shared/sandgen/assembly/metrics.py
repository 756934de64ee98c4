"""Assembly metrics and checks: world meshes, hull gaps between neighbours (contacts and
interpenetration), containment, porosity (whole container and a central sub-volume), the contact graph.

Gaps are measured between the grains' convex hulls, the shapes Bullet collides, by the separating
axis test over both hulls' face normals: along the outward normal n of a face (n.x <= d) of one hull,
min over the other hull's vertices of (n.x - d) is their separation along n. The pair's gap is the
largest separation over all face normals of both hulls: positive, a lower bound of the distance
(exact for vertex-face and face-face contacts); negative, an interpenetration of that depth along the
best face normal (an upper bound of the minimum translation distance). Edge-edge axes are left out:
with hulls of many faces their normals are dense enough.
"""

from __future__ import annotations

import math

import numpy as np

CONTACT_TOLERANCES_D = (0.01, 0.02, 0.03, 0.05, 0.1)  # fractions of the median D
DEFAULT_CONTACT_TOLERANCE_D = 0.03
MAX_INTERPENETRATION_D = 0.05


def quat_to_matrix(q: np.ndarray) -> np.ndarray:
    """Rotation matrices (n, 3, 3) of unit quaternions (n, 4) (w, x, y, z)."""
    q = np.asarray(q, dtype=np.float64).reshape(-1, 4)
    w, x, y, z = q.T
    return np.stack([
        np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)], -1),
        np.stack([2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)], -1),
        np.stack([2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)], -1),
    ], -2)


def centroid(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Volume centroid (3,) of a closed mesh (mm); the vertex mean if it encloses no volume."""
    a, b, c = (vertices[faces[:, k]] for k in range(3))
    vol6 = np.einsum("ij,ij->i", a, np.cross(b, c))
    total = vol6.sum()
    if abs(total) < 1e-18:
        return vertices.mean(axis=0)
    return ((a + b + c) * vol6[:, None]).sum(axis=0) / (4.0 * total)


def world_vertices(local: list[np.ndarray], position: np.ndarray, rotation: np.ndarray) -> list[np.ndarray]:
    """Grain vertices in world coordinates: R(q_i) v + p_i for each grain (mm)."""
    rot = quat_to_matrix(rotation)
    return [v @ r.T + p for v, r, p in zip(local, rot, np.asarray(position))]


class Hull:
    """Convex hull of one grain in world coordinates: vertices (k, 3), planes n.x <= d."""

    def __init__(self, vertices: np.ndarray):
        from scipy.spatial import ConvexHull

        h = ConvexHull(vertices)
        self.vertices = vertices[h.vertices]
        self.normals = h.equations[:, :3]
        self.offsets = -h.equations[:, 3]

    def signed_distance(self, points: np.ndarray) -> np.ndarray:
        """(n,) signed distance of points to this hull: negative inside (exact), positive outside
        (a lower bound, exact where the nearest point lies inside a face)."""
        return np.max(points @ self.normals.T - self.offsets, axis=1)


def hull_gap(a: Hull, b: Hull) -> float:
    """Gap between two hulls (mm) by the separating axis test over their face normals (module
    docstring): negative for an interpenetration of that depth."""
    ab = np.min(b.vertices @ a.normals.T - a.offsets, axis=0).max()
    ba = np.min(a.vertices @ b.normals.T - b.offsets, axis=0).max()
    return float(max(ab, ba))


def neighbour_pairs(position: np.ndarray, radius: np.ndarray, slack: float) -> np.ndarray:
    """(p, 2) index pairs i < j whose bounding spheres (centre, radius) come within `slack` mm."""
    from scipy.spatial import cKDTree

    tree = cKDTree(position)
    pairs = tree.query_pairs(2 * float(np.max(radius)) + slack, output_type="ndarray")
    if len(pairs) == 0:
        return pairs.reshape(0, 2)
    d = np.linalg.norm(position[pairs[:, 0]] - position[pairs[:, 1]], axis=1)
    keep = d <= radius[pairs[:, 0]] + radius[pairs[:, 1]] + slack
    return pairs[keep]


def pair_gaps(world: list[np.ndarray], position: np.ndarray, slack: float) -> tuple[np.ndarray, np.ndarray]:
    """Hull gaps of all neighbouring pairs.

    Parameters
    ----------
    world : grain vertices in world coordinates (mm); position : (n, 3) grain centroids (mm).
    slack : pairs whose bounding spheres are farther apart than this are skipped (mm).

    Returns
    -------
    pairs (p, 2) int, gaps (p,) mm.
    """
    radius = np.array([np.linalg.norm(v - c, axis=1).max() for v, c in zip(world, position)])
    pairs = neighbour_pairs(np.asarray(position), radius, slack)
    hulls = [Hull(v) for v in world]
    gaps = np.array([hull_gap(hulls[i], hulls[j]) for i, j in pairs])
    return pairs, gaps


def containment_violations(world: list[np.ndarray], position: np.ndarray, radius_mm: float,
                           height_mm: float, tol_mm: float) -> list[str]:
    """Reasons why grains are not inside the container (empty when all are): a vertex beyond the
    inner radius or below the floor by more than tol_mm, or a centroid above the container top."""
    bad = []
    for i, (v, c) in enumerate(zip(world, position)):
        r = float(np.hypot(v[:, 0], v[:, 1]).max())
        if r > radius_mm + tol_mm:
            bad.append(f"grain {i} reaches r={r:.4g} mm beyond the wall ({radius_mm:.4g} mm)")
        elif v[:, 2].min() < -tol_mm:
            bad.append(f"grain {i} reaches z={v[:, 2].min():.4g} mm below the floor")
        elif c[2] > height_mm:
            bad.append(f"grain {i} has its centroid at z={c[2]:.4g} mm above the container")
    return bad


def _clip(mesh, origin, normal):
    """The part of `mesh` on the side of the plane that `normal` points to (capped), or None."""
    side = (np.asarray(mesh.vertices) - origin) @ normal
    if side.min() >= 0:
        return mesh
    if side.max() <= 0:
        return None
    out = mesh.slice_plane(origin, normal, cap=True)
    return out if out is not None and len(out.faces) else None


def solid_volume(world: list[np.ndarray], faces: list[np.ndarray], radius_mm: float, z0: float, z1: float,
                 sides: int = 96) -> tuple[float, float]:
    """Grain volume inside a cylinder r <= radius_mm, z0 <= z <= z1 (mm^3), by exact mesh clipping.

    The cylinder is a regular prism of `sides` faces circumscribing the circle; the returned region
    volume is the prism's, so the ratio is consistent.

    Returns
    -------
    (solid volume, region volume), mm^3.
    """
    import trimesh

    ang = (np.arange(sides) + 0.5) * 2 * math.pi / sides
    inward = -np.c_[np.cos(ang), np.sin(ang), np.zeros(sides)]
    points = -inward * radius_mm
    region = sides * radius_mm ** 2 * math.tan(math.pi / sides) * (z1 - z0)
    solid = 0.0
    for v, f in zip(world, faces):
        zmin, zmax = v[:, 2].min(), v[:, 2].max()
        if zmax <= z0 or zmin >= z1:
            continue
        r = np.hypot(v[:, 0], v[:, 1])
        if r.min() >= radius_mm / math.cos(math.pi / sides):
            continue
        mesh = trimesh.Trimesh(v, f, process=False)
        if zmin < z0:
            mesh = _clip(mesh, np.array([0, 0, z0]), np.array([0, 0, 1.0]))
        if mesh is not None and zmax > z1:
            mesh = _clip(mesh, np.array([0, 0, z1]), np.array([0, 0, -1.0]))
        if mesh is not None and r.max() > radius_mm:
            for p, n in zip(points, inward):
                mesh = _clip(mesh, p, n)
                if mesh is None:
                    break
        if mesh is not None:
            solid += float(mesh.volume)
    return solid, region


def contact_graph(n: int, pairs: np.ndarray, gaps: np.ndarray, tol_mm: float):
    """networkx Graph on n grains with an edge for each pair whose hull gap is <= tol_mm."""
    import networkx as nx

    g = nx.Graph()
    g.add_nodes_from(range(n))
    g.add_edges_from((int(i), int(j), {"gap_mm": float(d)}) for (i, j), d in zip(pairs, gaps) if d <= tol_mm)
    return g


def graph_metrics(g) -> dict:
    """Coordination number (mean degree), transitivity, density and local efficiency of a graph."""
    import networkx as nx

    n = g.number_of_nodes()
    return {
        "CN": 2.0 * g.number_of_edges() / n if n else 0.0,
        "transitivity": nx.transitivity(g),
        "density": nx.density(g),
        "local_efficiency": nx.local_efficiency(g),
        "contacts": g.number_of_edges(),
    }
