"""Flaky grains: flat, elongated superellipsoids with low bumps (a family far from Hamburg's forms).

Mechanism (no spherical-harmonic field, no polytope). In its body frame each grain is a
superellipsoid of semi-axes (1, b, c),

    F(x) = (|x / 1|^(2 / e2) + |y / b|^(2 / e2))^(e2 / e1) + |z / c|^(2 / e1) = 1,

whose radius along a unit ray w is F(w)^(-e1 / 2). The form elongation b and flatness c / b are Beta
distributed with low means (plates, blades and rods), the exponents e1, e2 uniform in [exp_lo,
exp_hi] (below 1 boxy with rounded edges, near 1 ellipsoidal, above 1 pinched towards a lens or
diamond). The surface then carries low bumps: the log-radius gains a sum of J Gaussian caps on the
unit sphere of the template's parameter directions (so they spread over the surface, not over the
rays' angles), of random centres, widths and signed heights (``bump_amp`` the height's standard
deviation). The grain is meshed by casting the rays of a fine template (``n_vertices``), rotated at
random and scaled so its equivalent diameter is drawn from the same law as the angular family's
(Hamburg sand's), so the two families differ in shape only.

Target figures (The Sand Atlas definitions; README, ``scripts/experiments/calibrate_families.py``):
flatness and elongation medians near 0.5 (Hamburg's 0.77 and 0.78), convex and smooth (convexity
near 0.98) with low sphericity from the form alone.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.special import betaincinv

from sandgen.data.families.common import (
    HAMBURG_ED_PROBS,
    HAMBURG_ED_UM,
    grain_directions,
    random_rotations,
    sized_grains,
    stratified_sizes,
    unit_vectors,
)
@dataclass(frozen=True)
class FlakyParams:
    """Parameters of the flaky family (dimensionless; lengths relative to the major semi-axis 1)."""

    elong_mean: float = 0.48  # mean of the form elongation b / a (Beta law)
    elong_conc: float = 10.0  # concentration (a + b) of that Beta law
    flat_mean: float = 0.50  # mean of the form flatness c / b
    flat_conc: float = 10.0
    exp_lo: float = 0.4  # superellipsoid exponents e1, e2 uniform in [exp_lo, exp_hi]
    exp_hi: float = 1.3
    bumps: int = 24  # Gaussian caps on the log-radius
    bump_amp: float = 0.06  # standard deviation of a cap's height (log-radius)
    bump_width_lo: float = 0.15  # cap width (radians on the parameter sphere), uniform
    bump_width_hi: float = 0.45
    n_vertices: int = 4002
    size_probs: tuple = HAMBURG_ED_PROBS  # equivalent-diameter law (µm), quantile knots
    size_values: tuple = HAMBURG_ED_UM


def _beta(u: np.ndarray, mean: float, conc: float) -> np.ndarray:
    return betaincinv(mean * conc, (1.0 - mean) * conc, u)


def _draws(rng: np.random.Generator, n: int, p: FlakyParams) -> dict:
    """Every random number of n grains, in a fixed order and with fixed shapes."""
    d = {}
    d["u_elong"], d["u_flat"] = rng.uniform(size=(2, n))
    d["exponents"] = rng.uniform(p.exp_lo, p.exp_hi, size=(n, 2))
    d["rot"] = random_rotations(rng, n)
    d["bump_centres"] = unit_vectors(rng, (n, p.bumps))
    d["bump_width"] = rng.uniform(p.bump_width_lo, p.bump_width_hi, size=(n, p.bumps))
    d["bump_height"] = p.bump_amp * rng.standard_normal((n, p.bumps))
    d["size"] = stratified_sizes(rng, n, p.size_probs, p.size_values)
    return d


def superellipsoid_radius(w: np.ndarray, axes: np.ndarray, e1: np.ndarray, e2: np.ndarray) -> np.ndarray:
    """Radius along unit rays of axis-aligned superellipsoids.

    Parameters
    ----------
    w : (G, V, 3) unit rays in the body frame; axes : (G, 3) semi-axes; e1, e2 : (G,) exponents.

    Returns
    -------
    (G, V) radii F(w)^(-e1 / 2).
    """
    q = np.abs(w) / axes[:, None, :]
    e1, e2 = e1[:, None], e2[:, None]
    # powers of q <= 1 / min axis: in logs, so that small exponents do not underflow
    with np.errstate(divide="ignore"):
        lq = np.log(np.maximum(q, 1e-300))
    xy = np.logaddexp(2.0 / e2 * lq[..., 0], 2.0 / e2 * lq[..., 1]) * (e2 / e1)
    f = np.logaddexp(xy, 2.0 / e1 * lq[..., 2])
    return np.exp(-0.5 * e1 * f)


def generate(n: int, seed: int, params: FlakyParams = FlakyParams(), progress: bool = False):
    """n flaky grains.

    Parameters
    ----------
    n : number of grains (>= 1); seed : integer seed (same seed, same grains).
    params : FlakyParams. progress : a progress bar on stderr.

    Returns
    -------
    vertices : (n, n_vertices, 3) float64 in µm (star centre at the origin); faces : (2 n_vertices - 4, 3)
    int64, the closed outward triangulation shared by all grains.
    """
    return sized_grains(n, seed, params.n_vertices, lambda rng, k: _draws(rng, k, params),
                        lambda u, d, sl: _form(u, d, sl, params), "flaky", progress)


def _form(u: np.ndarray, d: dict, sl: slice, p: FlakyParams) -> tuple[np.ndarray, np.ndarray]:
    """Directions (g, v, 3) and radii (g, v) of the grains `sl`: the superellipsoid of their axes and
    exponents, with their bumps."""
    b = _beta(d["u_elong"][sl], p.elong_mean, p.elong_conc)
    c = b * _beta(d["u_flat"][sl], p.flat_mean, p.flat_conc)
    axes = np.column_stack([np.ones_like(b), b, c])
    w = grain_directions(u, axes)
    r = superellipsoid_radius(w, axes, d["exponents"][sl, 0], d["exponents"][sl, 1])
    # bumps on the parameter sphere: exp(-(angle / width)^2 / 2), with 1 - cos(angle) ~ angle^2 / 2
    cos = np.einsum("vi,gki->gvk", u, d["bump_centres"][sl])
    kernel = np.exp(-(1.0 - cos) / d["bump_width"][sl, None, :] ** 2)
    return w, r * np.exp(np.einsum("gvk,gk->gv", kernel, d["bump_height"][sl]))
