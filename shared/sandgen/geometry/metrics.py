"""Grain metrics: size D, shape C/F/E, volume, area, watertightness, vertex count.

Shape follows Orosz et al. (2021) as used by Vlassis et al. (2023): with the area-weighted surface
orientation tensor f_ij = sum_k A_k n_i n_j / sum_k A_k over the faces and its eigenvalues
f1 >= f2 >= f3: C = f3/f1 (compactness), F = (f1-f2)/f1 (flatness), E = (f2-f3)/f1 (elongation);
C + F + E = 1.
"""

from __future__ import annotations

from typing import Iterable

import numpy as np

from sandgen.geometry.sphere import min_sphere_diameter

METRIC_KEYS = ("D", "C", "F", "E", "volume", "area", "watertight", "n_vertices")


def face_normals_areas(vertices: np.ndarray, faces: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Unit normals and areas of triangles; works on one mesh or a batch sharing ``faces``.

    Parameters
    ----------
    vertices : (..., n, 3) float.
    faces : (m, 3) int.

    Returns
    -------
    normals : (..., m, 3) unit vectors (zero for degenerate faces), areas : (..., m).
    """
    tri = vertices[..., faces, :]  # (..., m, 3, 3)
    cross = np.cross(tri[..., 1, :] - tri[..., 0, :], tri[..., 2, :] - tri[..., 0, :])
    norm = np.linalg.norm(cross, axis=-1)
    normals = np.divide(cross, norm[..., None], out=np.zeros_like(cross), where=norm[..., None] > 0)
    return normals, 0.5 * norm


def orientation_tensor(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Area-weighted orientation tensor f_ij = sum_k A_k n_i n_j / sum_k A_k.

    Parameters
    ----------
    vertices : (..., n, 3) float; faces : (m, 3) int.

    Returns
    -------
    (..., 3, 3) symmetric tensor with trace 1.
    """
    normals, areas = face_normals_areas(vertices, faces)
    t = np.einsum("...k,...ki,...kj->...ij", areas, normals, normals)
    return t / areas.sum(axis=-1)[..., None, None]


def cfe_from_tensor(tensor: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """C, F, E from (..., 3, 3) orientation tensors; each result has the batch shape (...)."""
    ev = np.linalg.eigvalsh(tensor)[..., ::-1]  # f1 >= f2 >= f3
    f1, f2, f3 = ev[..., 0], ev[..., 1], ev[..., 2]
    return f3 / f1, (f1 - f2) / f1, (f2 - f3) / f1


def cfe(vertices: np.ndarray, faces: np.ndarray):
    """Compactness, flatness, elongation of a mesh (or a batch of meshes sharing ``faces``).

    Parameters
    ----------
    vertices : (n, 3) or (B, n, 3) float; faces : (m, 3) int.

    Returns
    -------
    (C, F, E): floats for one mesh, (B,) arrays for a batch.
    """
    c, f, e = cfe_from_tensor(orientation_tensor(np.asarray(vertices, dtype=np.float64), faces))
    if np.ndim(c) == 0:
        return float(c), float(f), float(e)
    return c, f, e


def volume(vertices: np.ndarray, faces: np.ndarray):
    """Enclosed volume by the divergence theorem (positive for outward faces), unit^3; batched like cfe."""
    tri = np.asarray(vertices, dtype=np.float64)[..., faces, :]
    det = np.einsum("...i,...i->...", tri[..., 0, :], np.cross(tri[..., 1, :], tri[..., 2, :]))
    return det.sum(axis=-1) / 6.0


def is_watertight(faces: np.ndarray, n_vertices: int | None = None) -> bool:
    """True when every edge is shared by exactly two faces that traverse it in opposite directions.

    Parameters
    ----------
    faces : (m, 3) int; n_vertices : optional vertex count (unused vertices are allowed).
    """
    faces = np.asarray(faces, dtype=np.int64)
    if faces.ndim != 2 or faces.shape[1] != 3 or len(faces) < 4:
        return False
    if np.any(faces[:, 0] == faces[:, 1]) or np.any(faces[:, 1] == faces[:, 2]) or np.any(faces[:, 0] == faces[:, 2]):
        return False
    directed = np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]])
    n = int(faces.max()) + 1 if n_vertices is None else int(n_vertices)
    key = directed[:, 0] * n + directed[:, 1]
    rev = directed[:, 1] * n + directed[:, 0]
    if len(np.unique(key)) != len(key):  # a directed edge used twice: inconsistent winding or >2 faces
        return False
    return bool(np.all(np.isin(rev, key, assume_unique=True)))


def grain_metrics(vertices: np.ndarray, faces: np.ndarray, watertight: bool | None = None) -> dict:
    """All metrics of one grain mesh.

    Parameters
    ----------
    vertices : (n, 3) float, mm; faces : (m, 3) int.
    watertight : precomputed watertightness of ``faces`` (skips the edge check), or None.

    Returns
    -------
    dict with D (mm, minimum-sphere diameter of the vertices), C, F, E, volume (mm^3),
    area (mm^2), watertight (bool), n_vertices (int).
    """
    v = np.asarray(vertices, dtype=np.float64)
    f = np.asarray(faces, dtype=np.int64)
    c, fl, e = cfe(v, f)
    _, areas = face_normals_areas(v, f)
    return {
        "D": min_sphere_diameter(v),
        "C": c,
        "F": fl,
        "E": e,
        "volume": float(volume(v, f)),
        "area": float(areas.sum()),
        "watertight": bool(is_watertight(f, len(v)) if watertight is None else watertight),
        "n_vertices": int(len(v)),
    }


def batch_metrics(meshes: Iterable[tuple[np.ndarray, np.ndarray]]) -> list[dict]:
    """Metrics of many meshes; the watertight check runs once per distinct connectivity.

    Parameters
    ----------
    meshes : iterable of (vertices (n, 3), faces (m, 3)).

    Returns
    -------
    list of dicts as grain_metrics.
    """
    cache: dict[tuple, bool] = {}
    out = []
    for v, f in meshes:
        f = np.asarray(f, dtype=np.int64)
        key = (f.shape, len(v), hash(f.tobytes()))
        if key not in cache:
            cache[key] = is_watertight(f, len(v))
        out.append(grain_metrics(v, f, watertight=cache[key]))
    return out
