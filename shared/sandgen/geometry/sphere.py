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


def _sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def _dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def _cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _circumsphere(boundary: list[tuple]) -> tuple[tuple, float]:
    """Smallest sphere with all ``boundary`` points (0 to 4, 3-tuples) on its surface: (centre, r^2).

    Closed forms for 2, 3 and 4 points (circumcentre of the segment, triangle, tetrahedron) in plain
    floats (numpy's per-call overhead dominates at this size); least squares in the affine hull
    when the points are (nearly) degenerate.
    """
    k = len(boundary)
    if k == 0:
        return (0.0, 0.0, 0.0), -1.0
    p0 = boundary[0]
    if k == 1:
        return p0, 0.0
    if k == 2:
        centre = tuple(0.5 * (x + y) for x, y in zip(p0, boundary[1]))
        d = _sub(boundary[1], centre)
        return centre, _dot(d, d)
    a, b = _sub(boundary[1], p0), _sub(boundary[2], p0)
    aa, bb = _dot(a, a), _dot(b, b)
    axb = _cross(a, b)
    if k == 3:
        den = 2.0 * _dot(axb, axb)
        if den > 1e-24 * aa * bb:
            off = _cross(tuple(aa * y - bb * x for x, y in zip(a, b)), axb)
            off = (off[0] / den, off[1] / den, off[2] / den)
            return (p0[0] + off[0], p0[1] + off[1], p0[2] + off[2]), _dot(off, off)
    else:
        c = _sub(boundary[3], p0)
        cc = _dot(c, c)
        den = 2.0 * _dot(axb, c)
        if abs(den) > 1e-12 * (aa * bb * cc) ** 0.5:
            bxc, cxa = _cross(b, c), _cross(c, a)
            off = tuple((aa * u + bb * v + cc * w) / den for u, v, w in zip(bxc, cxa, axb))
            return (p0[0] + off[0], p0[1] + off[1], p0[2] + off[2]), _dot(off, off)
    m = np.array([_sub(p, p0) for p in boundary[1:]])  # degenerate: centre in the affine hull
    lam = np.linalg.lstsq(m @ m.T, 0.5 * np.einsum("ij,ij->i", m, m), rcond=None)[0]
    centre = tuple(np.asarray(p0) + lam @ m)
    return centre, max(_dot(d, d) for d in (_sub(p, centre) for p in boundary))


def _welzl_mtf(pts: list[tuple], end: int, boundary: list[tuple]) -> tuple[tuple, float]:
    """Welzl's algorithm with move-to-front over pts[:end] and the fixed boundary set."""
    centre, r2 = _circumsphere(boundary)
    if len(boundary) == 4:
        return centre, r2
    i = 0
    while i < end:
        p = pts[i]
        d = _sub(p, centre)
        if r2 < 0 or _dot(d, d) > r2 * (1 + _REL_TOL) + 1e-300:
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
    work = [tuple(q[i].tolist()) for i in seed]
    for _ in range(len(q) + 1):
        centre, r2 = _welzl_mtf(work, len(work), [])
        diff = q - np.array(centre)
        d2 = np.einsum("ij,ij->i", diff, diff)
        far = int(np.argmax(d2))
        if d2[far] <= r2 * (1 + 1e-10) + 1e-300:
            return np.array(centre) + origin, float(np.sqrt(max(r2, d2[far])))
        work.insert(0, tuple(q[far].tolist()))
    raise RuntimeError("minimum sphere did not converge")  # unreachable: each step grows the sphere


def min_sphere_diameter(points: np.ndarray) -> float:
    """Diameter of the exact minimum enclosing sphere of (n, 3) points (same unit as the points)."""
    return 2.0 * min_sphere(points)[1]
