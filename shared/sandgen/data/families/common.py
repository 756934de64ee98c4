"""Building blocks shared by the grain families: star meshes, ray tests, size laws, descriptors.

Every family builds a grain as a star-shaped solid about the origin (its body frame), meshed by
casting the rays of a fixed fine template: vertex i lies at ``r_i * w_i`` with ``w_i`` the template's
direction i mapped through the grain's axes (``grain_directions``), so vertices spread over the
surface roughly evenly whatever the aspect ratio, and all grains of a family share one closed
triangulation (the template's faces). The solids are combinations of primitives whose ray
intersections are exact: convex polytopes (intersections of half-spaces), balls and radial
functions. Lengths are in µm unless stated otherwise.
"""

from __future__ import annotations

import numpy as np
from scipy.interpolate import PchipInterpolator

from sandgen.geometry.metrics import face_normals_areas, hull_volume, inertia_axes, volume

#: The Hamburg sand's equivalent diameter (µm) at probabilities ``HAMBURG_ED_PROBS`` (The Sand Atlas,
#: hamburg-0000004, rows with true sphericity above 1 dropped: 8,030 grains), the size law of the
#: families calibrated to it.
HAMBURG_ED_PROBS = (0.0, 0.01, 0.02, 0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 0.95, 0.98, 0.99, 1.0)
HAMBURG_ED_UM = (93.7, 137.9, 151.4, 176.7, 203.7, 250.5, 300.1, 355.7, 421.9, 494.8, 569.9, 647.2, 745.7,
                 815.2, 893.1, 936.3, 1229.9)


def unit_vectors(rng: np.random.Generator, shape: tuple) -> np.ndarray:
    """Uniform random unit vectors, array of ``shape + (3,)``."""
    v = rng.standard_normal((*shape, 3))
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def random_rotations(rng: np.random.Generator, n: int) -> np.ndarray:
    """(n, 3, 3) uniformly random rotations (body frame -> world frame), from unit quaternions."""
    q = rng.standard_normal((n, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    w, x, y, z = q.T
    return np.stack([
        np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], axis=-1),
        np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], axis=-1),
        np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], axis=-1),
    ], axis=1)


def grain_directions(u: np.ndarray, axes: np.ndarray) -> np.ndarray:
    """Ray directions of each grain in its body frame: the template directions stretched by its axes.

    Stretching the unit sphere's points by the axes and projecting back to the sphere keeps the
    template's triangulation a closed star-shaped surface (a linear map takes the convex hull of the
    points to the convex hull of their images) while crowding rays where an elongated or flat body
    has more surface.

    Parameters
    ----------
    u : (V, 3) unit template directions; axes : (G, 3) positive semi-axes (any scale).

    Returns
    -------
    (G, V, 3) unit vectors.
    """
    w = u[None, :, :] * axes[:, None, :]
    return w / np.linalg.norm(w, axis=-1, keepdims=True)


def polytope_hits(w: np.ndarray, normals: np.ndarray, offsets: np.ndarray, active: np.ndarray | None = None):
    """Entry and exit distances of rays from the origin through convex polytopes {x : n_k . x <= h_k}.

    Parameters
    ----------
    w : (G, V, 3) unit ray directions; normals : (G, K, 3) unit outward normals; offsets : (G, K)
    plane offsets h_k (same length unit as the result); active : (G, K) bool, planes that take part
    (all when None).

    Returns
    -------
    t_near, t_far : (G, V) distances along each ray (t_near clipped at 0; t_far = inf where no plane
    bounds the ray); the ray meets the polytope where t_near <= t_far.
    """
    dot = np.einsum("gvi,gki->gvk", w, normals)
    h = offsets[:, None, :]
    on = np.ones(dot.shape, dtype=bool) if active is None else np.broadcast_to(active[:, None, :], dot.shape)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = h / dot
    t_far = np.where(on & (dot > 1e-12), t, np.inf).min(axis=-1)
    t_near = np.where(on & (dot < -1e-12), t, 0.0).max(axis=-1)
    # a plane parallel to the ray excludes it when the origin lies outside that plane
    parallel_out = (on & (np.abs(dot) <= 1e-12) & (h < 0)).any(axis=-1)
    t_near = np.where(parallel_out, np.inf, np.maximum(t_near, 0.0))
    return t_near, t_far


def ball_hits(w: np.ndarray, centres: np.ndarray, radii: np.ndarray):
    """Entry and exit distances of rays from the origin through balls.

    Parameters
    ----------
    w : (G, V, 3) unit ray directions; centres : (G, 3); radii : (G,).

    Returns
    -------
    t1, t2 : (G, V), NaN where the ray misses the ball.
    """
    b = np.einsum("gvi,gi->gv", w, centres)
    disc = b * b - np.sum(centres * centres, axis=-1)[:, None] + radii[:, None] ** 2
    root = np.sqrt(np.where(disc > 0, disc, np.nan))
    return b - root, b + root


def ellipsoid_support(normals: np.ndarray, axes: np.ndarray) -> np.ndarray:
    """Support function max_x n . x of axis-aligned ellipsoids of semi-axes ``axes`` (G, 3) along
    ``normals`` (G, K, 3): (G, K)."""
    return np.linalg.norm(normals * axes[:, None, :], axis=-1)


def ellipsoid_radius(w: np.ndarray, axes: np.ndarray) -> np.ndarray:
    """Radius along unit rays w (G, V, 3) of axis-aligned ellipsoids of semi-axes (G, 3): (G, V)."""
    return 1.0 / np.linalg.norm(w / axes[:, None, :], axis=-1)


def size_quantile(probs=HAMBURG_ED_PROBS, values=HAMBURG_ED_UM) -> PchipInterpolator:
    """Monotone inverse CDF p -> equivalent diameter (µm) through quantile knots (PCHIP on log ED)."""
    spline = PchipInterpolator(np.asarray(probs, dtype=np.float64), np.log(np.asarray(values, dtype=np.float64)))
    return lambda p: np.exp(spline(p))


def stratified_sizes(rng: np.random.Generator, n: int, probs=HAMBURG_ED_PROBS, values=HAMBURG_ED_UM) -> np.ndarray:
    """(n,) equivalent diameters (µm): one draw per 1/n probability stratum of the law, shuffled."""
    p = (np.arange(n) + rng.uniform(size=n)) / n
    rng.shuffle(p)
    return size_quantile(probs, values)(p)


#: Grains computed at once (memory bound; the draws, made up front, fix the result).
CHUNK = 64


def sized_grains(n: int, seed: int, n_vertices: int, draw, shape, desc: str, progress: bool = False):
    """n grains of a family, built chunk by chunk: each grain's form turned by its drawn rotation and
    scaled to its drawn equivalent diameter.

    Parameters
    ----------
    draw(rng, n) -> dict : every random draw of the n grains up front, with "rot" (n, 3, 3) and "size"
    (n,) in µm; shape(u, d, sl) -> (w, r) : the grains `sl` of the draws as unit directions (g, v, 3)
    and radii (g, v) over the template directions u; desc : the progress bar's label.

    Returns
    -------
    vertices : (n, n_vertices, 3) float64 in µm; faces : (2 n_vertices - 4, 3) int64, shared by all.
    """
    from tqdm import tqdm

    from sandgen.geometry.template import sphere_template

    if n < 1:
        raise ValueError("n must be at least 1")
    template = sphere_template(n_vertices)
    u, faces = template.directions, np.asarray(template.faces)
    d = draw(np.random.default_rng(seed), n)
    out = np.empty((n, n_vertices, 3))
    for lo in tqdm(range(0, n, CHUNK), desc=desc, unit="chunk", disable=not progress):
        sl = slice(lo, min(lo + CHUNK, n))
        w, r = shape(u, d, sl)
        world = np.einsum("gij,gvj->gvi", d["rot"][sl], r[..., None] * w)
        out[sl] = world * (d["size"][sl] / equivalent_diameter(world, faces))[:, None, None]
    return out, faces


def equivalent_diameter(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Equivalent-sphere diameters (6 V / pi)^(1/3) of closed meshes sharing ``faces``: (G, V, 3) -> (G,)."""
    return np.cbrt(6.0 * volume(vertices, faces) / np.pi)


def descriptors(vertices: np.ndarray, faces: np.ndarray, chunk: int = 64) -> dict[str, np.ndarray]:
    """The Sand Atlas descriptors and equivalent diameter of closed meshes sharing ``faces``.

    Parameters
    ----------
    vertices : (G, V, 3) float (µm); faces : (M, 3) int; chunk : meshes measured at once (memory).

    Returns
    -------
    {equivalent_diameter (µm), sphericity, convexity, flatness, elongation}: each (G,), definitions
    of sandgen.geometry.metrics.
    """
    parts = []
    for lo in range(0, len(vertices), chunk):
        v = vertices[lo:lo + chunk]
        vol = volume(v, faces)
        area = face_normals_areas(v, faces)[1].sum(axis=-1)
        axes = inertia_axes(v, faces)
        hull = np.array([hull_volume(x) for x in v])
        parts.append({
            "equivalent_diameter": np.cbrt(6.0 * vol / np.pi),
            "sphericity": np.pi ** (1.0 / 3.0) * np.cbrt(6.0 * vol) ** 2 / area,
            "convexity": vol / hull,
            "flatness": axes[:, 2] / axes[:, 1],
            "elongation": axes[:, 1] / axes[:, 0],
        })
    return {k: np.concatenate([p[k] for p in parts]) for k in parts[0]}


def spread(values: np.ndarray) -> dict:
    """Median and 10 / 90 % quantiles of (N,) values: {median, p10, p90}."""
    p10, med, p90 = np.quantile(np.asarray(values, dtype=np.float64), [0.1, 0.5, 0.9])
    return {"median": float(med), "p10": float(p10), "p90": float(p90)}
