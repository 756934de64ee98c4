"""Exact minimum enclosing sphere of a point set (the grain size D is its diameter).

Method: an active-set loop around Welzl's algorithm with move-to-front. The exact minimum sphere of
a small working set S is computed by Welzl; the point farthest from its centre is added to S until
no point lies outside. Since MEB(S) is never larger than MEB(P) and, at the end, encloses P, it *is*
MEB(P). S stays small (the support has at most 4 points), so the work is one vectorised distance
pass per iteration plus a tiny recursion.
"""

from __future__ import annotations

import numpy as np

_REL_TOL = 1e-12


def _circumsphere(boundary: list[np.ndarray]) -> tuple[np.ndarray, float]:
    """Smallest sphere with all ``boundary`` points (0 to 4) on its surface; returns (centre, r^2).

    Closed forms for 2, 3 and 4 points (circumcentre of the segment, triangle, tetrahedron);
    least squares in the affine hull when the points are (nearly) degenerate.
    """
    k = len(boundary)
    if k == 0:
        return np.zeros(3), -1.0
    p0 = boundary[0]
    if k == 1:
        return p0.copy(), 0.0
    if k == 2:
        centre = 0.5 * (p0 + boundary[1])
        d = boundary[1] - centre
        return centre, float(d @ d)
    a, b = boundary[1] - p0, boundary[2] - p0
    axb = np.cross(a, b)
    if k == 3:
        den = 2.0 * float(axb @ axb)
        if den > 1e-24 * float(a @ a) * float(b @ b):
            off = np.cross(float(a @ a) * b - float(b @ b) * a, axb) / den
            return p0 + off, float(off @ off)
    else:
        c = boundary[3] - p0
        den = 2.0 * float(axb @ c)
        if abs(den) > 1e-12 * np.sqrt(float(a @ a) * float(b @ b) * float(c @ c)):
            off = (float(a @ a) * np.cross(b, c) + float(b @ b) * np.cross(c, a) + float(c @ c) * axb) / den
            return p0 + off, float(off @ off)
    m = np.array([p - p0 for p in boundary[1:]])  # degenerate: centre in the affine hull
    lam = np.linalg.lstsq(m @ m.T, 0.5 * np.einsum("ij,ij->i", m, m), rcond=None)[0]
    centre = p0 + lam @ m
    return centre, max(float(np.sum((p - centre) ** 2)) for p in boundary)


def _welzl_mtf(pts: list[np.ndarray], end: int, boundary: list[np.ndarray]) -> tuple[np.ndarray, float]:
    """Welzl's algorithm with move-to-front over pts[:end] and the fixed boundary set."""
    centre, r2 = _circumsphere(boundary)
    if len(boundary) == 4:
        return centre, r2
    i = 0
    while i < end:
        p = pts[i]
        d = p - centre
        if r2 < 0 or float(d @ d) > r2 * (1 + _REL_TOL) + 1e-300:
            centre, r2 = _welzl_mtf(pts, i, boundary + [p])
            pts.insert(0, pts.pop(i))
        i += 1
    return centre, r2


def min_sphere(points: np.ndarray) -> tuple[np.ndarray, float]:
    """Exact minimum enclosing sphere.

    Parameters
    ----------
    points : (n, 3) float, n >= 1, finite.

    Returns
    -------
    centre : (3,) float64, radius : float (same unit as the points).
    """
    p = np.asarray(points, dtype=np.float64)
    if p.ndim != 2 or p.shape[1] != 3 or len(p) == 0:
        raise ValueError(f"points must be a non-empty (n, 3) array, got shape {p.shape}")
    if not np.all(np.isfinite(p)):
        raise ValueError("points contain NaN or infinite coordinates")
    # Work relative to the centroid for better conditioning.
    origin = p.mean(axis=0)
    q = p - origin
    # Seed the working set with the extreme points along the axes.
    seed = np.unique(np.concatenate([q.argmin(axis=0), q.argmax(axis=0)]))
    work = [q[i] for i in seed]
    for _ in range(len(q) + 1):
        centre, r2 = _welzl_mtf(work, len(work), [])
        d2 = np.einsum("ij,ij->i", q - centre, q - centre)
        far = int(np.argmax(d2))
        if d2[far] <= r2 * (1 + 1e-10) + 1e-300:
            return centre + origin, float(np.sqrt(max(r2, d2[far])))
        work.insert(0, q[far])
    raise RuntimeError("minimum sphere did not converge")  # unreachable: each step grows the sphere


def min_sphere_diameter(points: np.ndarray) -> float:
    """Diameter of the exact minimum enclosing sphere of (n, 3) points (same unit as the points)."""
    return 2.0 * min_sphere(points)[1]
