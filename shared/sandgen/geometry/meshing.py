"""Surface reconstruction of a grain's point cloud.

Template path (outcome ``template``), for ordered clouds whose vertex i lies along template
direction i (a decoder trained with a per-vertex loss): the template's own triangles, accepted only
when every face is oriented outward seen from the centroid or the minimum-sphere centre. Each face
then covers its own cone from that centre and the cones of a sphere triangulation tile space once,
so the surface is closed and free of self-intersections by construction; otherwise the paths below.

Paper's path: PyMeshLab normals from the 5 nearest neighbours, ball pivoting, close
holes. The result is accepted (outcome ``ball_pivoting``) only when it is watertight (every edge
shared by two faces of opposite winding), is one closed genus-0 surface (F = 2V - 4), has positive
volume and keeps at least 99 % of the input points (ball pivoting may skip a few points; those are
dropped from the mesh).

Repair path (outcome ``repaired``), for clouds where ball pivoting leaves holes or non-manifold
edges: radial re-triangulation. The unit directions of the points seen from a centre (the centroid,
then the minimum-sphere centre) are triangulated by their convex hull, which is a closed sphere
triangulation; carried back to the original points it is a closed star-shaped surface through
every point, with its vertices exactly the input points. It is accepted only if every face is
oriented outward seen from the centre; then the surface is embedded (each face lies in its own
cone from the centre, so faces cannot cross). It is as rough as the cloud: a cloud with point
noise gives a rough closed surface, and its C/F/E say so (the surface is not smoothed).

Otherwise the outcome is ``failed`` with ``watertight`` False and empty arrays: this happens only
when no closed surface through the points is found (coincident or coplanar points, so that two
points share a direction from every centre tried). No silently open or folded mesh is returned.

PyMeshLab is not thread-safe: concurrent use from several threads aborts the whole process (double
free, measured here). All PyMeshLab calls therefore go through one module lock, so threads are
serialised rather than fatal; still, call mesh_points on the main thread of a process and use
processes, not threads, for parallel meshing.
"""

from __future__ import annotations

import threading
from dataclasses import dataclass

import numpy as np
from scipy.spatial import ConvexHull, QhullError

from sandgen.geometry.metrics import is_watertight, volume
from sandgen.geometry.sphere import min_sphere
from sandgen.geometry.template import orient_outward

OUTCOMES = ("template", "ball_pivoting", "repaired", "failed")
_PYMESHLAB_LOCK = threading.Lock()
MIN_KEPT = 0.99  # smallest fraction of the points a ball-pivoting mesh may keep


@dataclass
class MeshResult:
    """A meshed grain: vertices (n, 3) mm, faces (m, 3) int64 outward, outcome, watertight."""

    vertices: np.ndarray
    faces: np.ndarray
    outcome: str
    watertight: bool


def _star_ok(vertices: np.ndarray, faces: np.ndarray, centre: np.ndarray) -> bool:
    """True when every face is oriented outward seen from ``centre`` (star-shaped, embedded)."""
    tri = vertices[faces] - centre
    det = np.einsum("ij,ij->i", tri[:, 0], np.cross(tri[:, 1], tri[:, 2]))
    return bool(np.all(det > 0))


def ball_pivoting(points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The paper's PyMeshLab reconstruction: k=5 normals, ball pivoting (auto radius), close holes.

    Parameters
    ----------
    points : (n, 3) float.

    Returns
    -------
    vertices (n', 3) float64, faces (m, 3) int64 (unreferenced vertices removed; may be open).
    """
    import pymeshlab

    with _PYMESHLAB_LOCK:
        ms = pymeshlab.MeshSet()
        ms.add_mesh(pymeshlab.Mesh(vertex_matrix=np.asarray(points, dtype=np.float64)))
        ms.compute_normal_for_point_clouds(k=5)
        ms.generate_surface_reconstruction_ball_pivoting()
        if ms.current_mesh().face_number() > 0:
            try:
                ms.meshing_close_holes(maxholesize=len(points))
            except pymeshlab.PyMeshLabException:
                pass  # non-manifold input: close holes refuses; the watertight check below rejects it
            ms.meshing_remove_unreferenced_vertices()
        mesh = ms.current_mesh()
        return np.array(mesh.vertex_matrix(), dtype=np.float64), np.array(mesh.face_matrix(), dtype=np.int64)


def close_holes(vertices: np.ndarray, faces: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Fill the holes of a triangle mesh with PyMeshLab (any hole size; main-thread rule applies).

    Parameters
    ----------
    vertices : (n, 3) float; faces : (m, 3) int.

    Returns
    -------
    vertices, faces with added faces over the holes (closed if the mesh was a manifold with holes;
    unchanged if PyMeshLab refuses, e.g. on non-manifold input).
    """
    import pymeshlab

    with _PYMESHLAB_LOCK:
        ms = pymeshlab.MeshSet()
        ms.add_mesh(pymeshlab.Mesh(vertex_matrix=np.asarray(vertices, dtype=np.float64),
                                   face_matrix=np.asarray(faces, dtype=np.int32)))
        try:
            ms.meshing_close_holes(maxholesize=max(30, len(faces)), selfintersection=False)
        except pymeshlab.PyMeshLabException:
            pass
        mesh = ms.current_mesh()
        return np.array(mesh.vertex_matrix(), dtype=np.float64), np.array(mesh.face_matrix(), dtype=np.int64)


def radial_triangulation(points: np.ndarray, centre: np.ndarray) -> np.ndarray | None:
    """Faces of the closed star-shaped surface through all points, seen from ``centre``.

    Returns
    -------
    (2n-4, 3) int64 faces oriented outward, or None when the points are not star-shaped about
    ``centre`` (coincident directions or a face folded back).
    """
    d = points - centre
    r = np.linalg.norm(d, axis=1)
    if np.any(r <= 1e-12 * max(r.max(), 1e-300)):
        return None
    try:
        hull = ConvexHull(d / r[:, None])
    except QhullError:
        return None
    if len(hull.vertices) != len(points):
        return None
    faces = orient_outward(d / r[:, None], hull.simplices)
    return faces if _star_ok(points, faces, centre) else None


def mesh_points(points: np.ndarray, template_faces: np.ndarray | None = None) -> MeshResult:
    """Mesh a grain point cloud (main thread only, see module docstring).

    Parameters
    ----------
    points : (n, 3) float, mm, finite, n >= 4.
    template_faces : (2n-4, 3) faces of the template the points are ordered on, or None (unordered).

    Returns
    -------
    MeshResult with outcome ``template``, ``ball_pivoting``, ``repaired`` or ``failed``.
    """
    p = np.asarray(points, dtype=np.float64)
    if p.ndim != 2 or p.shape[1] != 3 or len(p) < 4:
        raise ValueError(f"points must be an (n >= 4, 3) array, got shape {p.shape}")
    if not np.all(np.isfinite(p)):
        raise ValueError("points contain NaN or infinite coordinates")
    centroid = p.mean(axis=0)

    if template_faces is not None:
        faces = np.asarray(template_faces, dtype=np.int64)
        if faces.max() >= len(p):
            raise ValueError(f"template faces index {faces.max() + 1} vertices, the cloud has {len(p)}")
        for centre in (centroid, min_sphere(p)[0]):
            if _star_ok(p, faces, centre):
                return MeshResult(p.copy(), faces.copy(), "template", True)

    v, f = ball_pivoting(p)
    kept = len(v) >= MIN_KEPT * len(p)
    if len(f) and kept and len(f) == 2 * len(v) - 4 and is_watertight(f, len(v)):
        if volume(v, f) < 0:
            f = f[:, [0, 2, 1]]
        if volume(v, f) > 0:
            return MeshResult(v, f, "ball_pivoting", True)

    for centre in (centroid, min_sphere(p)[0]):
        f = radial_triangulation(p, centre)
        if f is not None and is_watertight(f, len(p)):
            return MeshResult(p.copy(), f, "repaired", True)
    return MeshResult(np.empty((0, 3)), np.empty((0, 3), dtype=np.int64), "failed", False)
