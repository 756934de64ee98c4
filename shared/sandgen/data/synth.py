"""Synthetic F50-like reference grains (stand-ins for the paper's 1,542 synchrotron scans).

Shape model. Each grain is star-shaped over the 600-direction template: vertex i sits at
``r_i * u_i``. The radius is an ellipsoidal form times a log-normal rough field,

    r(u) = rho_E(R^T u) * exp(g(u)),   g(u) = sum_{l=l_min..L} sum_m a_lm Y_lm(u)   (l_min = 2, L = 16),

with Y_lm the real orthonormal spherical harmonics and independent Gaussian a_lm whose degree power
(sum over m of the variances) follows a power law P_l ~ l^-beta, shared equally by the 2l+1
orders, normalised so that g has root-mean-square s over the sphere: the power-law spectrum used to
describe sand morphology in the spherical-harmonic literature. The roughness s varies per grain
(log-normal around ``rough``). rho_E is the radius of an ellipsoid
of semi-axes (1, b, c) along a direction, R a uniformly random rotation. The axis ratios b/a ("form
elongation") and c/b ("form flatness") are Beta distributed. Their parameters, the roughness, its
spread and the spectrum's slope were fitted jointly (``fit_shape_params``, weight 0.5) to two
targets: the paper's database row (C/F/E means and standard deviations) and real Ottawa sand from
The Sand Atlas (``sandgen.data.sand_atlas``: medians and KS distances of convexity and of the
inertia-ellipsoid flatness and elongation), on ``synth --n 1542 --seed 0``.

Size. Target diameters come from a smooth monotone inverse CDF (PCHIP) through the paper's min,
D10, D30, median, D60 and max, with two upper-tail knots fitted so that the law's mean and std are
the paper's (``fit_size_params``); they are drawn by stratified sampling (one uniform per 1/N
probability stratum, shuffled), so a set of N grains reproduces the gradation closely. Each grain is scaled so that its exact minimum-sphere diameter equals its target.

Everything is deterministic per seed (one numpy Generator, fixed draw order).

Limits. Convexity and sphericity depend on the mesh resolution; the fit holds convexity at 600
vertices, where the real table's 7.3 µm scan resolves finer detail (`sandgen bench resolution`
measures the stand-in's own bias). True sphericity is not fitted. The grains are star-shaped, so no
overhangs or re-entrant pockets.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from functools import lru_cache

import numpy as np
from scipy.interpolate import PchipInterpolator
from scipy.special import betaincinv

from sandgen.geometry.harmonics import real_harmonics
from sandgen.geometry.sphere import min_sphere_diameter
from sandgen.geometry.template import sphere_template

CHUNK = 2048  # grains computed at once (memory bound, not a parameter of the result)


@dataclass(frozen=True)
class ShapeParams:
    """Parameters of the shape model (dimensionless).

    Axis ratios are Beta distributed, given by mean and concentration (a + b) of the Beta law.
    """

    elong_mean: float = 0.8144  # mean of b/a (intermediate / major semi-axis)
    elong_conc: float = 13.41
    flat_mean: float = 0.7652  # mean of c/b (minor / intermediate semi-axis)
    flat_conc: float = 12.41
    rough: float = 0.1260  # median standard deviation of the log-radius field g
    rough_spread: float = 0.2340  # log-normal spread of the per-grain roughness
    beta: float = 3.113  # degree power spectrum exponent, P_l ~ l^-beta
    l_max: int = 16
    l_min: int = 2  # lowest degree of the rough field (degree 2 is itself an ellipsoidal form)


#: Named calibrations of the shape model. "joint" (the default) is fitted to the paper's table and
#: to real Ottawa sand; "paper" is the earlier fit to the paper's C/F/E table alone, the stand-in
#: the shipped model was trained on.
CALIBRATIONS = {
    "joint": ShapeParams(),
    "paper": ShapeParams(elong_mean=0.9131, elong_conc=12.246, flat_mean=0.6993, flat_conc=12.407, rough=0.19865,
                         rough_spread=0.25, beta=3.0),
}


@dataclass(frozen=True)
class SizeParams:
    """Size law: a monotone (PCHIP) inverse CDF of the target diameter D (mm) through quantile knots.

    The knots at p = 0, 0.1, 0.3, 0.5, 0.6, 1 are the paper's min, D10, D30, median, D60, max; the
    two at p = 0.9 and 0.99 are free and fitted so that the law's mean and std are the paper's
    (``fit_size_params``).
    """

    probs: tuple = (0.0, 0.1, 0.3, 0.5, 0.6, 0.9, 0.99, 1.0)
    values: tuple = (0.0458, 0.1241, 0.1819, 0.2269, 0.2503, 0.34093, 0.36459, 0.5105)


@lru_cache(maxsize=4)
def sh_basis(n: int = 600, l_max: int = 16) -> tuple[np.ndarray, np.ndarray]:
    """Real orthonormal spherical harmonics at the template directions, degrees 2..l_max.

    Returns
    -------
    basis : (K, n) values Y_lm(u_i); degree : (K,) the degree l of each row.
    """
    basis, degree = real_harmonics(sphere_template(n).directions, 2, l_max)
    basis.setflags(write=False)
    return basis, degree


def _beta_ppf(u: np.ndarray, mean: float, conc: float) -> np.ndarray:
    """Inverse CDF of the Beta law of given mean and concentration at probabilities u."""
    return betaincinv(mean * conc, (1.0 - mean) * conc, u)


def random_rotations(rng: np.random.Generator, n: int) -> np.ndarray:
    """(n, 3, 3) uniformly random rotation matrices (QR of Gaussian matrices, sign-fixed)."""
    q, r = np.linalg.qr(rng.standard_normal((n, 3, 3)))
    q = q * np.sign(np.diagonal(r, axis1=1, axis2=2))[:, None, :]
    det = np.linalg.det(q)
    q[:, :, 0] *= det[:, None]
    return q


def unit_shapes(rng: np.random.Generator, n: int, params: ShapeParams = ShapeParams(), n_vertices: int = 600) -> np.ndarray:
    """Radii of n grains along the template directions, before sizing.

    Returns
    -------
    (n, n_vertices) positive radii (arbitrary scale).
    """
    u = sphere_template(n_vertices).directions
    basis, degree = sh_basis(n_vertices, params.l_max)
    if params.l_min > 2:
        basis, degree = basis[degree >= params.l_min], degree[degree >= params.l_min]
    # Degree power P_l ~ l^-beta shared among the 2l+1 coefficients, scaled so that the field's
    # mean square over the sphere, sum_lm a_lm^2 / (4 pi), has expectation 1 before roughness s.
    var = degree.astype(np.float64) ** (-params.beta) / (2 * degree + 1)
    var *= 4.0 * np.pi / var.sum()
    # Draws through inverse CDFs of fixed uniforms/normals: the set varies smoothly with params.
    u_elong, u_flat = rng.uniform(size=(2, n))
    rot = random_rotations(rng, n)
    z_rough = rng.standard_normal(n)
    coeff = rng.standard_normal((n, len(degree)))
    b_ratio = _beta_ppf(u_elong, params.elong_mean, params.elong_conc)
    c_ratio = b_ratio * _beta_ppf(u_flat, params.flat_mean, params.flat_conc)
    s = params.rough * np.exp(params.rough_spread * z_rough)
    axes = np.column_stack([np.ones(n), b_ratio, c_ratio])
    radii = np.empty((n, n_vertices))
    for lo in range(0, n, CHUNK):  # bounded memory for large n; the draws above fix the result
        sl = slice(lo, lo + CHUNK)
        g = (coeff[sl] * np.sqrt(var)[None, :] * s[sl, None]) @ basis  # (chunk, V)
        body = np.einsum("vi,nij->nvj", u, rot[sl])  # directions in each grain's body frame
        rho = 1.0 / np.sqrt(np.sum((body / axes[sl, None, :]) ** 2, axis=-1))
        radii[sl] = rho * np.exp(g)
    return radii


def size_quantile(params: SizeParams = SizeParams()) -> PchipInterpolator:
    """The inverse CDF p -> D (mm) of the size law."""
    return PchipInterpolator(np.array(params.probs), np.array(params.values))


def recorded_size_law(meta: dict):
    """The size law (inverse CDF) a synthetic grain folder's meta.json records, or None for other folders."""
    if meta.get("kind") != "synthetic" or "size_params" not in meta:
        return None
    params = meta["size_params"]
    return size_quantile(SizeParams(probs=tuple(params["probs"]), values=tuple(params["values"])))


def target_sizes(rng: np.random.Generator, n: int, params: SizeParams = SizeParams()) -> np.ndarray:
    """(n,) target diameters in mm: stratified draws (one per 1/n probability stratum, shuffled)."""
    u = (np.arange(n) + rng.uniform(size=n)) / n
    rng.shuffle(u)
    return size_quantile(params)(u)


def synth_grains(n: int, seed: int, shape: ShapeParams = ShapeParams(), size: SizeParams = SizeParams(),
                 n_vertices: int = 600):
    """Generate n F50-like grains.

    Parameters
    ----------
    n : number of grains; seed : integer seed (same seed, same grains).
    n_vertices : template size; the shape field and the draws do not depend on it, so a finer
    template gives the same grains at a finer resolution (each sized to its target D again).

    Returns
    -------
    vertices : (n, n_vertices, 3) float64 in mm, vertex i on template direction i from the origin
    (the star centre; the vertex centroid is near, not at, the origin); faces : (2 n_vertices - 4, 3)
    int64, the template's, shared by all.
    """
    if n < 1:
        raise ValueError("n must be at least 1")
    template = sphere_template(n_vertices)
    rng = np.random.default_rng(seed)
    radii = unit_shapes(rng, n, shape, n_vertices)
    sizes = target_sizes(rng, n, size)
    verts = radii[:, :, None] * template.directions[None, :, :]
    d0 = np.array([min_sphere_diameter(v) for v in verts])
    verts *= (sizes / d0)[:, None, None]
    return verts, np.array(template.faces)


def params_meta(shape: ShapeParams = ShapeParams(), size: SizeParams = SizeParams()) -> dict:
    """The generator's parameters, for meta.json."""
    return {"shape_params": asdict(shape), "size_params": asdict(size)}


def fit_size_params(table: dict) -> SizeParams:
    """Fit the two free quantile knots (p = 0.9, 0.99) to a gradation table's mean and std.

    Parameters
    ----------
    table : dict with D10 D30 D60 median min max mean std (mm), e.g. the paper's "database" size row.

    Returns
    -------
    SizeParams whose law passes through the table's quantiles with its mean and std.
    """
    from scipy.optimize import least_squares

    probs = SizeParams().probs
    grid = (np.arange(100_000) + 0.5) / 100_000
    fixed = [table[k] for k in ("min", "D10", "D30", "median", "D60")]

    def law(x):
        return SizeParams(probs=probs, values=tuple(fixed + [float(x[0]), float(x[1]), table["max"]]))

    def residual(x):
        d = size_quantile(law(x))(grid)
        return [d.mean() / table["mean"] - 1.0, d.std() / table["std"] - 1.0]

    start = [table["D60"] + 0.5 * (table["max"] - table["D60"]) * 0.4, table["D60"] + 0.5 * (table["max"] - table["D60"])]
    return law(least_squares(residual, start).x)


#: free parameters of the shape fit and their transforms to an unbounded search space
_FREE = {
    "elong_mean": "logit", "elong_conc": "log", "flat_mean": "logit", "flat_conc": "log",
    "rough": "log", "rough_spread": "log", "beta": "log",
}
PAPER_KEYS = ("C_mean", "F_mean", "E_mean", "C_std", "F_std", "E_std")
ATLAS_TARGETS = ("convexity", "flatness", "elongation")
# misfit scales: a gap of one scale costs 1 (a tenth to a half of the acceptance tolerances)
_SCALE = {"mean": 0.005, "std": 0.01, "median": 0.005, "ks": 0.04}


def shape_figures(params: ShapeParams, n: int = 1542, seed: int = 0, atlas: dict | None = None) -> dict:
    """C/F/E means and spreads of n unit shapes (seed fixed) and, against a real-sand table, the
    medians and two-sample KS distances of convexity, flatness and elongation.

    Parameters
    ----------
    atlas : {descriptor: (N,) values} of real sand (sandgen.data.sand_atlas.load_reference), or None.

    Returns
    -------
    dict: PAPER_KEYS, then for each of ATLAS_TARGETS its median and ``ks_<name>`` (with atlas).
    """
    from scipy.stats import ks_2samp

    from sandgen.geometry.metrics import cfe, hull_volume, inertia_axes, volume

    template = sphere_template(600)
    v = unit_shapes(np.random.default_rng(seed), n, params)[:, :, None] * template.directions
    c, f, e = cfe(v, template.faces)
    out = dict(C_mean=c.mean(), F_mean=f.mean(), E_mean=e.mean(), C_std=c.std(), F_std=f.std(), E_std=e.std())
    if atlas is not None:
        axes = inertia_axes(v, template.faces)
        got = {"convexity": volume(v, template.faces) / np.array([hull_volume(x) for x in v]),
               "flatness": axes[:, 2] / axes[:, 1], "elongation": axes[:, 1] / axes[:, 0]}
        for k in ATLAS_TARGETS:
            out[k] = np.median(got[k])
            out[f"ks_{k}"] = ks_2samp(got[k], atlas[k]).statistic
    return {k: float(x) for k, x in out.items()}


def shape_misfit(figures: dict, table: dict, atlas: dict | None = None, weight: float = 0.5) -> float:
    """Weighted misfit of shape_figures: (1 - weight) x paper table + weight x real sand.

    Each gap is divided by its scale (``_SCALE``) and squared; the paper part sums the C/F/E means
    and standard deviations, the real-sand part the medians and KS distances of ATLAS_TARGETS.
    """
    paper = sum(((figures[k] - table[k]) / _SCALE[k.split("_")[1]]) ** 2 for k in PAPER_KEYS)
    if atlas is None:
        return paper
    real = sum(((figures[k] - float(np.median(atlas[k]))) / _SCALE["median"]) ** 2
               + (figures[f"ks_{k}"] / _SCALE["ks"]) ** 2 for k in ATLAS_TARGETS)
    return (1.0 - weight) * paper + weight * real


def fit_shape_params(table: dict, atlas: dict | None = None, weight: float = 0.5, n: int = 1542, seed: int = 0,
                     start: ShapeParams = ShapeParams(), max_evals: int = 300, free: tuple = tuple(_FREE),
                     progress: bool = False) -> ShapeParams:
    """Fit the shape model to the paper's shape table and, optionally, to real sand (minutes).

    Minimises shape_misfit of n unit shapes drawn with a fixed seed (common random numbers, so the
    objective varies smoothly but for the KS steps) by Nelder-Mead over the ``free`` parameters.

    Parameters
    ----------
    table : dict with C_mean F_mean E_mean C_std F_std E_std (the paper's "database" shape row).
    atlas : real-sand descriptors (sandgen.data.sand_atlas.load_reference) or None (paper only).
    weight : share of the real sand in the misfit, 0 (paper only) to 1 (real sand only).
    free : names of the fitted ShapeParams fields (the others are kept from ``start``).
    progress : show a progress bar (stderr) with the best misfit so far.

    Returns
    -------
    Fitted ShapeParams.
    """
    from dataclasses import replace

    from scipy.optimize import minimize
    from tqdm import tqdm

    unknown = set(free) - set(_FREE)
    if unknown:
        raise ValueError(f"cannot fit {sorted(unknown)}: free parameters are {', '.join(_FREE)}")
    to_x = {"logit": lambda p: np.log(p / (1.0 - p)), "log": np.log}
    from_x = {"logit": lambda t: 1.0 / (1.0 + np.exp(-t)), "log": np.exp}

    def params(x):
        return replace(start, **{k: float(from_x[_FREE[k]](xi)) for k, xi in zip(free, x)})

    bar = tqdm(total=max_evals, desc="shape fit", unit="eval", disable=not progress)
    best = [np.inf]

    def loss(x):
        value = shape_misfit(shape_figures(params(x), n, seed, atlas), table, atlas, weight)
        best[0] = min(best[0], value)
        bar.update(1)
        bar.set_postfix(best=f"{best[0]:.4g}")
        return value

    x0 = [to_x[_FREE[k]](getattr(start, k)) for k in free]
    res = minimize(loss, x0, method="Nelder-Mead", options={"maxfev": max_evals, "xatol": 1e-4, "fatol": 1e-8})
    bar.close()
    return params(res.x)
