"""Gradation and shape statistics of a set of grains (keys as the paper's tables).

Percentiles are number-weighted (numpy's default linear interpolation), which reproduces the
paper's table; the standard deviation is the population one (ddof=0, numpy's default).
"""

from __future__ import annotations

import numpy as np

SIZE_KEYS = ("D10", "D30", "D60", "Cu", "Cc", "mean", "median", "std", "min", "max")
#: the Sand Atlas descriptors the tables report (sandgen.geometry.metrics.ATLAS_KEYS without the axes)
DESCRIPTOR_KEYS = ("flatness", "elongation", "sphericity", "convexity")
SHAPE_KEYS = ("C_mean", "F_mean", "E_mean", "C_median", "F_median", "E_median", "C_std", "F_std", "E_std")


def _finite(values, name: str) -> np.ndarray:
    a = np.asarray(values, dtype=np.float64).ravel()
    if a.size == 0:
        raise ValueError(f"{name}: no values")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name}: NaN or infinite values")
    return a


def gradation(d10: float, d30: float, d60: float) -> dict:
    """D10, D30, D60 (mm) and the coefficients they give: Cu = D60 / D10, Cc = D30^2 / (D10 D60)."""
    return {"D10": float(d10), "D30": float(d30), "D60": float(d60), "Cu": float(d60 / d10),
            "Cc": float(d30 * d30 / (d10 * d60))}


def size_stats(D, d_range: tuple[float, float] | None = None) -> dict:
    """Gradation statistics of grain sizes.

    Parameters
    ----------
    D : (N,) sizes in mm.
    d_range : optional (lo, hi) in mm; adds out_of_range (count outside [lo, hi]) and its percentage.

    Returns
    -------
    dict with D10 D30 D60 Cu Cc mean median std min max (mm, Cu and Cc dimensionless).
    """
    d = _finite(D, "D")
    out = {k: float(v[0]) for k, v in size_rows(d[None, :]).items()}
    if d_range is not None:
        lo, hi = d_range
        n_out = int(np.count_nonzero((d < lo) | (d > hi)))
        out["out_of_range"] = n_out
        out["out_of_range_pct"] = 100.0 * n_out / d.size
    return out


def size_rows(d: np.ndarray) -> dict:
    """size_stats of every row of d (sets, n), at once: {statistic: (sets,)} for SIZE_KEYS."""
    d = np.asarray(d, dtype=np.float64)
    d10, d30, d60 = np.percentile(d, [10, 30, 60], axis=1)
    return {"D10": d10, "D30": d30, "D60": d60, "Cu": d60 / d10, "Cc": d30 * d30 / (d10 * d60),
            "mean": d.mean(axis=1), "median": np.median(d, axis=1), "std": d.std(axis=1),
            "min": d.min(axis=1), "max": d.max(axis=1)}


def shape_stats(C, F, E) -> dict:
    """Mean, median and population std of C, F, E; each input (N,)."""
    out = {}
    arrays = {"C": _finite(C, "C"), "F": _finite(F, "F"), "E": _finite(E, "E")}
    for stat, fn in (("mean", np.mean), ("median", np.median), ("std", np.std)):
        for k, a in arrays.items():
            out[f"{k}_{stat}"] = float(fn(a))
    return {k: out[k] for k in SHAPE_KEYS}


def descriptor_stats(values: dict) -> dict:
    """Median, mean and population std of each Sand Atlas descriptor present in ``values``.

    Parameters
    ----------
    values : {descriptor: (N,) values} for some of DESCRIPTOR_KEYS; NaN values (degenerate meshes)
    are left out and counted.

    Returns
    -------
    dict with <name>_median, <name>_mean, <name>_std per descriptor, in DESCRIPTOR_KEYS order, and
    ``undefined`` (values left out, all descriptors together).
    """
    out, undefined = {}, 0
    for k in DESCRIPTOR_KEYS:
        if k not in values:
            continue
        a = np.asarray(values[k], dtype=np.float64).ravel()
        undefined += int(np.count_nonzero(np.isnan(a)))
        a = _finite(a[~np.isnan(a)], k)
        out |= {f"{k}_median": float(np.median(a)), f"{k}_mean": float(a.mean()), f"{k}_std": float(a.std())}
    return out | {"undefined": undefined}


def ks_critical(n: int, m: int, alpha: float = 0.001) -> float:
    """Two-sample KS critical distance at level alpha (asymptotic): c(alpha) sqrt((n + m) / (n m))."""
    return float(np.sqrt(-0.5 * np.log(alpha / 2.0)) * np.sqrt((n + m) / (n * m)))


def compare_descriptors(generated: dict, reference: dict) -> dict:
    """The descriptor table of two sets side by side: statistics, median gaps and KS distances.

    Parameters
    ----------
    generated, reference : {descriptor: (N,) values}; the descriptors of DESCRIPTOR_KEYS present in
    both are compared.

    Returns
    -------
    {"generated": descriptor_stats, "reference": descriptor_stats, "median_diff": {name: gen - ref},
    "ks": {name: {"statistic", "pvalue", "critical_0.1%"}}}.
    """
    from scipy.stats import ks_2samp

    keys = [k for k in DESCRIPTOR_KEYS if k in generated and k in reference]
    if not keys:
        raise ValueError("the two sets share no Sand Atlas descriptor")
    gen = descriptor_stats({k: generated[k] for k in keys})
    ref = descriptor_stats({k: reference[k] for k in keys})
    ks = {}
    for k in keys:
        g, r = (np.asarray(x[k], dtype=np.float64) for x in (generated, reference))
        g, r = g[~np.isnan(g)], r[~np.isnan(r)]
        res = ks_2samp(g, r)
        ks[k] = {"statistic": float(res.statistic), "pvalue": float(res.pvalue), "critical_0.1%": ks_critical(len(g), len(r))}
    return {"generated": gen, "reference": ref,
            "median_diff": {k: gen[f"{k}_median"] - ref[f"{k}_median"] for k in keys}, "ks": ks}


def summary(D, C, F, E, d_range: tuple[float, float] | None = None, descriptors: dict | None = None) -> dict:
    """{"count": N, "size": size_stats(D, d_range), "shape": shape_stats(C, F, E)}, and
    "descriptors": descriptor_stats(descriptors) when descriptor values are given."""
    out = {"count": int(np.size(D)), "size": size_stats(D, d_range), "shape": shape_stats(C, F, E)}
    if descriptors:
        out["descriptors"] = descriptor_stats(descriptors)
    return out
