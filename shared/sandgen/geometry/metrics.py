"""Grain metrics: size D, shape C/F/E, volume, area, watertightness, vertex count.

Shape follows Orosz et al. (2021) as used by Vlassis et al. (2023): with the area-weighted surface
orientation tensor f_ij = sum_k A_k n_i n_j / sum_k A_k over the faces and its eigenvalues
f1 >= f2 >= f3: C = f3/f1 (compactness), F = (f1-f2)/f1 (flatness), E = (f2-f3)/f1 (elongation);
C + F + E = 1.

The Sand Atlas descriptors (Vego et al., arXiv:2502.07235) describe the solid: the full axes of its
inertia ellipsoid, scaled so that the ellipsoid's volume equals the grain's (axis_major >= axis_middle
>= axis_minor, mm), flatness = minor / middle, elongation = middle / major, true sphericity
pi^(1/3) (6 V)^(2/3) / A and convexity V / V(convex hull). Sphericity and convexity depend on the
mesh resolution (a coarse polyhedron has less area and fewer concavities than the surface it samples).
"""

from __future__ import annotations

from collections.abc import Iterable

import numpy as np

from sandgen.geometry.sphere import min_sphere_diameter

ATLAS_KEYS = ("axis_major", "axis_middle", "axis_minor", "flatness", "elongation", "sphericity", "convexity")
METRIC_KEYS = ("D", "C", "F", "E", "volume", "area", "watertight", "n_vertices", *ATLAS_KEYS)
_BATCH = 1024  # meshes measured together in batch_metrics


def _corner_cross(vertices: np.ndarray, faces: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """First corner p0 and cross product (p1 - p0) x (p2 - p0) of each face, (..., m, 3) each."""
    p0 = vertices[..., faces[:, 0], :]
    b = vertices[..., faces[:, 1], :] - p0
    c = vertices[..., faces[:, 2], :] - p0
    x = np.empty_like(b)
    x[..., 0] = b[..., 1] * c[..., 2] - b[..., 2] * c[..., 1]
    x[..., 1] = b[..., 2] * c[..., 0] - b[..., 0] * c[..., 2]
    x[..., 2] = b[..., 0] * c[..., 1] - b[..., 1] * c[..., 0]
    return p0, x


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
    _, cross = _corner_cross(vertices, faces)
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
    return _tensor_from_cross(_corner_cross(np.asarray(vertices, dtype=np.float64), faces)[1])


def _tensor_from_cross(x: np.ndarray, norm: np.ndarray | None = None) -> np.ndarray:
    """Orientation tensor from face cross products x (..., m, 3) (and their norms, if known)."""
    # |x_k| = 2 A_k and n_k = x_k / |x_k|, so A_k n_k n_k^T = w_k w_k^T / 2 for w_k = x_k / sqrt(|x_k|):
    # the tensor is one matrix product.
    norm = np.linalg.norm(x, axis=-1) if norm is None else norm
    w = x / np.sqrt(np.where(norm > 0, norm, 1.0))[..., None]
    return (np.swapaxes(w, -1, -2) @ w) / norm.sum(axis=-1)[..., None, None]


def surface_measures(vertices: np.ndarray, faces: np.ndarray) -> tuple[np.ndarray, ...]:
    """C, F, E, volume and area of a batch of meshes sharing ``faces``, from one pass over the faces.

    Parameters
    ----------
    vertices : (B, n, 3) float; faces : (m, 3) int.

    Returns
    -------
    C, F, E, volume (unit^3), area (unit^2): each (B,).
    """
    p0, x = _corner_cross(np.asarray(vertices, dtype=np.float64), np.asarray(faces, dtype=np.int64))
    norm = np.linalg.norm(x, axis=-1)
    c, f, e = cfe_from_tensor(_tensor_from_cross(x, norm))
    vol = np.einsum("...i,...i->...", p0, x).sum(axis=-1) / 6.0
    return c, f, e, vol, 0.5 * norm.sum(axis=-1)


def volume_moments(vertices: np.ndarray, faces: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Volume, centroid and central second moment of the solid bounded by closed outward meshes.

    Each face spans a tetrahedron with the origin; a tetrahedron of corners 0, p0, p1, p2 and signed
    volume v has integral of x x^T equal to v / 20 (sum_k p_k p_k^T + s s^T), s = p0 + p1 + p2.

    Parameters
    ----------
    vertices : (..., n, 3) float; faces : (m, 3) int.

    Returns
    -------
    volume (...,), centroid (..., 3), central moment (..., 3, 3): integral of (x - c)(x - c)^T dV.
    """
    v = np.asarray(vertices, dtype=np.float64)
    f = np.asarray(faces, dtype=np.int64)
    origin = v.mean(axis=-2, keepdims=True)  # moments about a point inside: no cancellation far from 0
    p = [v[..., f[:, k], :] - origin for k in range(3)]
    tet = np.einsum("...i,...i->...", p[0], np.cross(p[1], p[2])) / 6.0  # (..., m)
    s = p[0] + p[1] + p[2]
    vol = tet.sum(axis=-1)
    centroid = np.einsum("...m,...mi->...i", tet, s) / 4.0 / vol[..., None]
    second = sum(np.swapaxes(q * tet[..., None], -1, -2) @ q for q in (*p, s)) / 20.0
    central = second - vol[..., None, None] * centroid[..., :, None] * centroid[..., None, :]
    return vol, centroid + origin[..., 0, :], central


def inertia_axes(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Full axes of the volume-enforced inertia ellipsoid of closed outward meshes, longest first.

    A solid ellipsoid of semi-axes a_i has central moment V a_i^2 / 5 along its axes; the axes are
    taken from the moment's eigenvalues that way, then scaled so that (pi / 6) prod(axes) = V.

    Parameters
    ----------
    vertices : (..., n, 3) float, mm; faces : (m, 3) int.

    Returns
    -------
    (..., 3) full axis lengths (mm): major, middle, minor.
    """
    vol, _, moment = volume_moments(vertices, faces)
    ev = np.clip(np.linalg.eigvalsh(moment)[..., ::-1], 0.0, None)
    axes = 2.0 * np.sqrt(5.0 * ev / vol[..., None])
    prod = np.prod(axes, axis=-1)
    scale = np.cbrt(np.divide(6.0 * vol / np.pi, prod, out=np.zeros_like(prod), where=prod > 0))
    return axes * scale[..., None]


def hull_volume(vertices: np.ndarray) -> float:
    """Volume of the convex hull of (n, 3) points (0 for flat or degenerate sets)."""
    from scipy.spatial import ConvexHull, QhullError

    try:
        return float(ConvexHull(np.asarray(vertices, dtype=np.float64)).volume)
    except (QhullError, ValueError):
        return 0.0


def atlas_descriptors(vertices: np.ndarray, faces: np.ndarray) -> dict:
    """The Sand Atlas descriptors of one closed mesh (see the module docstring): ATLAS_KEYS -> float."""
    v = np.asarray(vertices, dtype=np.float64)
    return _atlas_rows(v[None], np.asarray(faces, dtype=np.int64), volume(v, faces)[None], None)[0]


def _atlas_rows(verts: np.ndarray, faces: np.ndarray, vol: np.ndarray, area: np.ndarray | None) -> list[dict]:
    """Atlas descriptor dicts of a (B, n, 3) batch sharing ``faces``, given their volumes (and areas)."""
    axes = inertia_axes(verts, faces)
    if area is None:
        area = face_normals_areas(verts, faces)[1].sum(axis=-1)
    with np.errstate(divide="ignore", invalid="ignore"):
        sphericity = np.pi ** (1.0 / 3.0) * np.cbrt(6.0 * np.abs(vol)) ** 2 / area
        flatness = axes[:, 2] / axes[:, 1]
        elongation = axes[:, 1] / axes[:, 0]
    rows = []
    for j in range(len(verts)):
        hull = hull_volume(verts[j])
        rows.append({
            "axis_major": float(axes[j, 0]), "axis_middle": float(axes[j, 1]), "axis_minor": float(axes[j, 2]),
            "flatness": float(flatness[j]), "elongation": float(elongation[j]), "sphericity": float(sphericity[j]),
            "convexity": float(vol[j] / hull) if hull > 0 else float("nan"),
        })
    return rows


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
    # p0 . (p1 x p2) = p0 . ((p1 - p0) x (p2 - p0))
    p0, x = _corner_cross(np.asarray(vertices, dtype=np.float64), np.asarray(faces))
    return np.einsum("...i,...i->...", p0, x).sum(axis=-1) / 6.0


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
    area (mm^2), watertight (bool), n_vertices (int) and the Sand Atlas descriptors (ATLAS_KEYS).
    """
    v, f = _checked(vertices, faces)
    tight = is_watertight(f, len(v)) if watertight is None else watertight
    return _rows(v[None], f, tight)[0]


def _checked(vertices, faces) -> tuple[np.ndarray, np.ndarray]:
    """Vertices (n, 3) finite float64 and faces (m >= 1, 3) int64 indexing them, or ValueError."""
    v = np.asarray(vertices, dtype=np.float64)
    f = np.asarray(faces, dtype=np.int64)
    if v.ndim != 2 or v.shape[1] != 3 or len(v) == 0:
        raise ValueError(f"vertices must be a non-empty (n, 3) array, got shape {v.shape}")
    if f.ndim != 2 or f.shape[1] != 3 or len(f) == 0:
        raise ValueError(f"faces must be a non-empty (m, 3) array, got shape {f.shape}")
    if f.min() < 0 or f.max() >= len(v):
        raise ValueError("face indices out of range")
    if not np.all(np.isfinite(v)):
        raise ValueError("vertices contain NaN or infinite coordinates")
    return v, f


def _rows(verts: np.ndarray, faces: np.ndarray, watertight: bool) -> list[dict]:
    """Metric dicts of a (B, n, 3) batch sharing ``faces``."""
    c, fl, e, vol, area = surface_measures(verts, faces)
    atlas = _atlas_rows(verts, faces, vol, area)
    return [
        {
            "D": min_sphere_diameter(verts[j]),
            "C": float(c[j]),
            "F": float(fl[j]),
            "E": float(e[j]),
            "volume": float(vol[j]),
            "area": float(area[j]),
            "watertight": bool(watertight),
            "n_vertices": int(verts.shape[1]),
            **atlas[j],
        }
        for j in range(len(verts))
    ]


def batch_metrics(meshes: Iterable[tuple[np.ndarray, np.ndarray]]) -> list[dict]:
    """Metrics of many meshes, equal to grain_metrics of each.

    Meshes that share one connectivity (same faces and vertex count, as template grains do) are
    measured together: C/F/E, volume and area vectorised over the group, the watertight check
    once per group; only the minimum sphere runs per grain.

    Parameters
    ----------
    meshes : iterable of (vertices (n, 3) mm, faces (m, 3)).

    Returns
    -------
    list of dicts as grain_metrics, in input order.
    """
    meshes = [_checked(v, f) for v, f in meshes]
    groups: dict[tuple, list[int]] = {}
    keys: dict[tuple, tuple] = {}  # (id of faces array, n) -> group key: shared arrays hashed once
    for i, (v, f) in enumerate(meshes):
        ident = (id(f), len(v))
        if ident not in keys:
            keys[ident] = (len(v), f.shape, f.tobytes())
        groups.setdefault(keys[ident], []).append(i)
    out: list[dict | None] = [None] * len(meshes)
    for members in groups.values():
        faces = meshes[members[0]][1]
        tight = is_watertight(faces, len(meshes[members[0]][0]))
        for lo in range(0, len(members), _BATCH):  # bounded memory for large sets
            idx = members[lo : lo + _BATCH]
            for i, row in zip(idx, _rows(np.stack([meshes[i][0] for i in idx]), faces, tight)):
                out[i] = row
    return out
