"""The fixed triangulated unit sphere that every grain of the project is built on.

Vertex i of every synthetic or imported grain lies at ``r_i * directions[i]``; all grains therefore
share one connectivity (``faces``), so node2vec features are computed once for the template.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from scipy.spatial import ConvexHull


@dataclass(frozen=True)
class Template:
    """A triangulated unit sphere.

    Attributes
    ----------
    directions : (n, 3) float64 unit vectors.
    faces : (2n-4, 3) int64 vertex indices, counter-clockwise seen from outside (normals outward).
    """

    directions: np.ndarray
    faces: np.ndarray

    @property
    def n(self) -> int:
        return len(self.directions)


def fibonacci_directions(n: int) -> np.ndarray:
    """Near-uniform unit vectors on a golden-angle (Fibonacci) spiral.

    Parameters
    ----------
    n : number of directions.

    Returns
    -------
    (n, 3) float64 unit vectors, z decreasing from near +1 to near -1.
    """
    i = np.arange(n, dtype=np.float64)
    z = 1.0 - (2.0 * i + 1.0) / n
    rho = np.sqrt(1.0 - z * z)
    phi = np.pi * (3.0 - np.sqrt(5.0)) * i
    return np.column_stack([rho * np.cos(phi), rho * np.sin(phi), z])


def orient_outward(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Flip triangles of a star-shaped surface (about the vertex centroid) so their normals point outward.

    Parameters
    ----------
    vertices : (n, 3) float.
    faces : (m, 3) int.

    Returns
    -------
    (m, 3) int64 faces with outward orientation.
    """
    faces = np.asarray(faces, dtype=np.int64).copy()
    v = vertices - vertices.mean(axis=0)
    tri = v[faces]
    det = np.einsum("ij,ij->i", tri[:, 0], np.cross(tri[:, 1], tri[:, 2]))
    flip = det < 0
    faces[flip] = faces[flip][:, [0, 2, 1]]
    return faces


@lru_cache(maxsize=8)
def _template(n: int) -> Template:
    directions = fibonacci_directions(n)
    hull = ConvexHull(directions)
    if len(hull.vertices) != n:
        raise ValueError(f"convex hull of the {n} directions lost {n - len(hull.vertices)} of them")
    faces = orient_outward(directions, hull.simplices)
    directions.setflags(write=False)
    faces.setflags(write=False)
    return Template(directions=directions, faces=faces)


def sphere_template(n: int = 600) -> Template:
    """The fixed, deterministic ``n``-vertex triangulated unit sphere (read-only arrays).

    Parameters
    ----------
    n : number of vertices (at least 4).

    Returns
    -------
    Template with ``directions`` (n, 3) and ``faces`` (2n-4, 3), faces outward.
    """
    if n < 4:
        raise ValueError("a sphere template needs at least 4 vertices")
    return _template(int(n))
