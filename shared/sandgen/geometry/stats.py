"""Gradation and shape statistics of a set of grains (keys as the paper's tables).

Percentiles are number-weighted (numpy's default linear interpolation), which reproduces the
paper's table; the standard deviation is the population one (ddof=0, numpy's default).
"""

from __future__ import annotations

import numpy as np

SIZE_KEYS = ("D10", "D30", "D60", "Cu", "Cc", "mean", "median", "std", "min", "max")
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
    out = gradation(*np.percentile(d, [10, 30, 60])) | {
        "mean": float(d.mean()),
        "median": float(np.median(d)),
        "std": float(d.std()),
        "min": float(d.min()),
        "max": float(d.max()),
    }
    if d_range is not None:
        lo, hi = d_range
        n_out = int(np.count_nonzero((d < lo) | (d > hi)))
        out["out_of_range"] = n_out
        out["out_of_range_pct"] = 100.0 * n_out / d.size
    return out


def shape_stats(C, F, E) -> dict:
    """Mean, median and population std of C, F, E; each input (N,)."""
    out = {}
    arrays = {"C": _finite(C, "C"), "F": _finite(F, "F"), "E": _finite(E, "E")}
    for stat, fn in (("mean", np.mean), ("median", np.median), ("std", np.std)):
        for k, a in arrays.items():
            out[f"{k}_{stat}"] = float(fn(a))
    return {k: out[k] for k in SHAPE_KEYS}


def summary(D, C, F, E, d_range: tuple[float, float] | None = None) -> dict:
    """{"count": N, "size": size_stats(D, d_range), "shape": shape_stats(C, F, E)}."""
    return {"count": int(np.size(D)), "size": size_stats(D, d_range), "shape": shape_stats(C, F, E)}
