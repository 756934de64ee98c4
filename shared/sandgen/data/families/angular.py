"""Angular, irregular grains: faceted polytopes cut, chipped and knobbed (calibrated to Hamburg sand).

Mechanism (no spherical-harmonic field). In its body frame each grain starts from an ellipsoid of
semi-axes (1, b, c) with b = form elongation and c / b = form flatness drawn from Beta laws:

1. **Facets.** K half-spaces n_k . x <= f_k h_E(n_k) (normals spread evenly, turned at random and
   jittered; h_E the ellipsoid's support function; depth f_k uniform in [1 - a (1 - depth_lo), 1]
   with a per-grain angularity a) intersect the ellipsoid enlarged by 1 + a (bound - 1): a random convex
   polytope of flat facets and sharp edges, its farthest corners rounded where the ellipsoid cuts.
2. **Cleavage cuts.** A few further planes, each at a fraction of the current body's support along a
   random normal, slice off large flat faces.
3. **Chips.** Balls whose surface passes a little below the surface (conchoidal fractures) are
   carved out: shallow concave scoops with sharp rims.
4. **Notches.** At a few surface points the wedge beyond two planes through an edge below the point
   (each plane tilted from the radial direction to either side) is removed: broken corners and
   steps, flat faces meeting in a re-entrant edge.
5. **Knobs.** Small convex polytopes (random half-spaces around a ball) set into the surface add
   protrusions, and re-entrant edges where they meet the body.

The solid is star-shaped about the origin and is meshed by casting the rays of a fine template
(``n_vertices``, 4,002 by default), every intersection exact; all grains share the template's closed
triangulation. Each grain is then rotated at random and scaled so that its equivalent diameter
(6 V / pi)^(1/3) is drawn from the Hamburg table's law (stratified over the n grains).

The parameters were calibrated (scripts/experiments/calibrate_families.py) so that the source meshes'
Sand Atlas descriptors (true sphericity, convexity, flatness, elongation: medians and 10-90 % ranges)
match The Sand Atlas's Hamburg sand (hamburg-0000004, CC BY 4.0).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.special import betaincinv

from sandgen.data.families.common import (
    HAMBURG_ED_PROBS,
    HAMBURG_ED_UM,
    ball_hits,
    ellipsoid_radius,
    ellipsoid_support,
    grain_directions,
    polytope_hits,
    random_rotations,
    sized_grains,
    stratified_sizes,
    unit_vectors,
)
from sandgen.geometry.template import fibonacci_directions

KNOB_PLANES = 8


@dataclass(frozen=True)
class AngularParams:
    """Parameters of the angular family (dimensionless unless stated; lengths relative to the
    ellipsoid's major semi-axis 1)."""

    elong_mean: float = 0.705  # mean of the form elongation b / a (Beta law)
    elong_conc: float = 11.0  # concentration (a + b) of that Beta law
    flat_mean: float = 0.70  # mean of the form flatness c / b
    flat_conc: float = 10.0
    planes_min: int = 14  # random half-spaces of the facet step, uniform in [planes_min, planes_max]
    planes_max: int = 30
    plane_jitter: float = 0.3  # Gaussian jitter of the facet normals around an even spread
    bound: float = 1.3  # the ellipsoid, scaled by 1 + a (bound - 1), bounds the polytope (rounds its corners)
    depth_lo: float = 0.8  # a facet plane sits at a uniform fraction [1 - a (1 - depth_lo), 1] of the support
    angularity_lo: float = 0.1  # per-grain angularity a, uniform in [angularity_lo, 1], scales the facet depths and the bound
    cuts_max: int = 3  # cleavage cuts, uniform in [0, cuts_max]
    cut_lo: float = 0.70  # a cut sits at a uniform fraction [cut_lo, cut_hi] of the current support
    cut_hi: float = 0.95
    chips_min: int = 2  # chips, uniform in [chips_min, chips_max]
    chips_max: int = 5
    chip_radius_lo: float = 0.8  # ball radius of a chip, uniform
    chip_radius_hi: float = 2.0
    chip_depth_lo: float = 0.04  # depth of a chip below its surface point, fraction of the point's radius
    chip_depth_hi: float = 0.26
    notches_min: int = 1  # notches, uniform in [notches_min, notches_max]
    notches_max: int = 2
    notch_tilt_lo: float = 15.0  # tilt (degrees) of each of a notch's two planes from its direction, uniform
    notch_tilt_hi: float = 45.0
    notch_depth_lo: float = 0.1  # depth of a notch's edge below its surface point, fraction of the point's radius
    notch_depth_hi: float = 0.3
    knobs_max: int = 4  # knobs, uniform in [0, knobs_max]
    knob_size_lo: float = 0.16  # knob radius, uniform
    knob_size_hi: float = 0.38
    knob_depth_lo: float = 0.5  # a knob's planes sit at a uniform fraction [knob_depth_lo, 1] of its radius
    knob_embed: float = 0.4  # knob centre sits this fraction of its radius below the surface point
    n_vertices: int = 4002
    size_probs: tuple = HAMBURG_ED_PROBS  # equivalent-diameter law (µm), quantile knots
    size_values: tuple = HAMBURG_ED_UM


def _beta(u: np.ndarray, mean: float, conc: float) -> np.ndarray:
    return betaincinv(mean * conc, (1.0 - mean) * conc, u)


def _draws(rng: np.random.Generator, n: int, p: AngularParams) -> dict:
    """Every random number of n grains, in a fixed order and with fixed shapes (counts as masks)."""
    d = {}
    d["u_elong"], d["u_flat"] = rng.uniform(size=(2, n))
    d["rot"] = random_rotations(rng, n)
    d["n_planes"] = rng.integers(p.planes_min, p.planes_max + 1, size=n)
    # facet normals: K evenly spread directions (a Fibonacci set), turned at random and jittered
    plane_rot = random_rotations(rng, n)
    jitter = rng.standard_normal((n, p.planes_max, 3))
    normals = np.zeros((n, p.planes_max, 3))
    for g, k in enumerate(d["n_planes"]):
        normals[g, :k] = fibonacci_directions(int(k)) @ plane_rot[g].T + p.plane_jitter * jitter[g, :k]
    normals[:, :, 0] += np.all(normals == 0, axis=-1)  # unused slots (masked out) stay unit vectors
    d["plane_normals"] = normals / np.linalg.norm(normals, axis=-1, keepdims=True)
    d["plane_depth"] = rng.uniform(0.0, 1.0, size=(n, p.planes_max))
    d["n_cuts"] = rng.integers(0, p.cuts_max + 1, size=n)
    d["cut_normals"] = unit_vectors(rng, (n, max(p.cuts_max, 1)))
    d["cut_frac"] = rng.uniform(p.cut_lo, p.cut_hi, size=(n, max(p.cuts_max, 1)))
    d["n_chips"] = rng.integers(p.chips_min, p.chips_max + 1, size=n)
    d["chip_dirs"] = unit_vectors(rng, (n, max(p.chips_max, 1)))
    d["chip_radius"] = rng.uniform(p.chip_radius_lo, p.chip_radius_hi, size=(n, max(p.chips_max, 1)))
    d["chip_depth"] = rng.uniform(p.chip_depth_lo, p.chip_depth_hi, size=(n, max(p.chips_max, 1)))
    d["n_notches"] = rng.integers(p.notches_min, p.notches_max + 1, size=n)
    d["notch_dirs"] = unit_vectors(rng, (n, max(p.notches_max, 1)))
    d["notch_side"] = unit_vectors(rng, (n, max(p.notches_max, 1)))
    d["notch_tilt"] = np.radians(rng.uniform(p.notch_tilt_lo, p.notch_tilt_hi, size=(n, max(p.notches_max, 1))))
    d["notch_depth"] = rng.uniform(p.notch_depth_lo, p.notch_depth_hi, size=(n, max(p.notches_max, 1)))
    d["n_knobs"] = rng.integers(0, p.knobs_max + 1, size=n)
    d["knob_dirs"] = unit_vectors(rng, (n, max(p.knobs_max, 1)))
    d["knob_size"] = rng.uniform(p.knob_size_lo, p.knob_size_hi, size=(n, max(p.knobs_max, 1)))
    d["knob_normals"] = unit_vectors(rng, (n, max(p.knobs_max, 1), KNOB_PLANES))
    d["knob_depth"] = rng.uniform(p.knob_depth_lo, 1.0, size=(n, max(p.knobs_max, 1), KNOB_PLANES))
    d["angularity"] = rng.uniform(p.angularity_lo, 1.0, size=n)
    d["size"] = stratified_sizes(rng, n, p.size_probs, p.size_values)
    return d


def _surface_point(w: np.ndarray, r: np.ndarray, direction: np.ndarray) -> np.ndarray:
    """(G, 3) the vertex of each grain whose ray is closest to ``direction`` (G, 3)."""
    idx = np.argmax(np.einsum("gvi,gi->gv", w, direction), axis=1)
    g = np.arange(len(w))
    return r[g, idx, None] * w[g, idx]


def _radii(u: np.ndarray, d: dict, sl: slice, p: AngularParams) -> tuple[np.ndarray, np.ndarray]:
    """Body-frame ray directions (G, V, 3) and radii (G, V) of the grains in ``sl``."""
    b = _beta(d["u_elong"][sl], p.elong_mean, p.elong_conc)
    c = b * _beta(d["u_flat"][sl], p.flat_mean, p.flat_conc)
    axes = np.column_stack([np.ones_like(b), b, c])
    w = grain_directions(u, axes)
    # 1. facets
    normals = d["plane_normals"][sl]
    a = d["angularity"][sl, None]
    depth = 1.0 - a * (1.0 - p.depth_lo) * d["plane_depth"][sl]  # uniform in [1 - a (1 - depth_lo), 1]
    offsets = depth * ellipsoid_support(normals, axes)
    active = np.arange(p.planes_max)[None, :] < d["n_planes"][sl, None]
    r = np.minimum((1.0 + a * (p.bound - 1.0)) * ellipsoid_radius(w, axes), polytope_hits(w, normals, offsets, active)[1])
    # 2. cleavage cuts, one after another (each at a fraction of the body's support at that point)
    for j in range(p.cuts_max):
        n_j = d["cut_normals"][sl, j]
        support = np.max(np.einsum("gvi,gi->gv", w, n_j) * r, axis=1)
        t_far = polytope_hits(w, n_j[:, None, :], (d["cut_frac"][sl, j] * support)[:, None])[1]
        on = (j < d["n_cuts"][sl])[:, None]
        r = np.where(on, np.minimum(r, t_far), r)
    # 3. chips: balls whose surface dips below a surface point, carved out along the rays they cross
    for j in range(p.chips_max):
        point = _surface_point(w, r, d["chip_dirs"][sl, j])
        dist = np.linalg.norm(point, axis=1)
        radius = d["chip_radius"][sl, j]
        sink = d["chip_depth"][sl, j] * dist
        centre = point * ((dist + radius - sink) / dist)[:, None]
        t1, t2 = ball_hits(w, centre, radius)
        cut = (j < d["n_chips"][sl])[:, None] & (t1 < r) & (t2 >= r)
        r = np.where(cut, np.maximum(t1, 0.2 * r), r)
    # 4. notches: the wedge beyond two planes through an edge below a surface point is removed
    for j in range(p.notches_max):
        point = _surface_point(w, r, d["notch_dirs"][sl, j])
        dist = np.linalg.norm(point, axis=1)
        radial = point / dist[:, None]
        side = d["notch_side"][sl, j] - np.sum(d["notch_side"][sl, j] * radial, axis=1)[:, None] * radial
        side /= np.linalg.norm(side, axis=1, keepdims=True).clip(1e-12)
        tilt = d["notch_tilt"][sl, j, None]
        normals = np.stack([np.cos(tilt) * radial + np.sin(tilt) * side, np.cos(tilt) * radial - np.sin(tilt) * side], axis=1)
        edge = point * (1.0 - d["notch_depth"][sl, j])[:, None]
        # the removed wedge is the polytope {-n_i . x <= -n_i . edge}
        near, far = polytope_hits(w, -normals, -np.einsum("gki,gi->gk", normals, edge))
        cut = (j < d["n_notches"][sl])[:, None] & (near < r) & (far >= r)
        r = np.where(cut, np.maximum(near, 0.2 * r), r)
    # 5. knobs: small polytopes (half-spaces around a ball) set into the surface
    for j in range(p.knobs_max):
        point = _surface_point(w, r, d["knob_dirs"][sl, j])
        dist = np.linalg.norm(point, axis=1)
        size = d["knob_size"][sl, j]
        centre = point * ((dist - p.knob_embed * size) / dist)[:, None]
        m = d["knob_normals"][sl, j]
        h = np.einsum("gki,gi->gk", m, centre) + d["knob_depth"][sl, j] * size[:, None]
        near, far = polytope_hits(w, m, h)
        t1, t2 = ball_hits(w, centre, size)
        far = np.fmin(far, t2)
        near = np.fmax(near, t1)
        grow = (j < d["n_knobs"][sl])[:, None] & np.isfinite(t2) & (near <= far) & (far > r)
        r = np.where(grow, far, r)
    return w, r


def generate(n: int, seed: int, params: AngularParams = AngularParams(), progress: bool = False):
    """n angular grains.

    Parameters
    ----------
    n : number of grains (>= 1); seed : integer seed (same seed, same grains).
    params : AngularParams. progress : a progress bar on stderr.

    Returns
    -------
    vertices : (n, n_vertices, 3) float64 in µm (star centre at the origin); faces : (2 n_vertices - 4, 3)
    int64, the closed outward triangulation shared by all grains.
    """
    return sized_grains(n, seed, params.n_vertices, lambda rng, k: _draws(rng, k, params),
                        lambda u, d, sl: _radii(u, d, sl, params), "angular", progress)
