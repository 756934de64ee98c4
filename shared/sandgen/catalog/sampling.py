"""Statistics of a large filtered set from a uniform random sample of it, with error bounds.

The catalog stores each grain's sample bucket (sandgen.catalog.models.sample_bucket, from its random
id), so the matching grains of buckets 0..k-1 are a uniform random sample without replacement of
fraction k / SAMPLE_BUCKETS of the matching set. From that sample this module gives the paper's size
and shape table (sandgen.geometry.stats keys) and, for each figure, an interval that holds the exact
value of the whole set at confidence CONFIDENCE (normal approximations, two-sided):
- count: the sample size m is Binomial(N, p), so N in (m -+ z sqrt(m (1 - p))) / p;
- percentiles and medians: distribution-free order-statistic interval, ranks m q -+ z sqrt(m q (1 - q));
- Cu, Cc: interval arithmetic on the D10, D30, D60 intervals;
- means: z s / sqrt(m), with the finite-population factor sqrt(1 - p);
- standard deviations: the variance's standard error sqrt((m4 - s^4) / m), same factor;
- min, max: exact (the caller reads them from the index), interval of width 0.
"""

from __future__ import annotations

import math

import numpy as np

from sandgen.geometry.stats import summary

CONFIDENCE = 0.9999
Z = 3.8906  # two-sided normal quantile of CONFIDENCE


def _quantile_bounds(sorted_x: np.ndarray, q: float) -> list[float]:
    m = len(sorted_x)
    half = Z * math.sqrt(m * q * (1.0 - q))
    lo, hi = int(math.floor(m * q - half)) - 1, int(math.ceil(m * q + half))
    return [float(sorted_x[max(lo, 0)]), float(sorted_x[min(hi, m - 1)])]


def _mean_bounds(x: np.ndarray, fpc: float) -> list[float]:
    half = Z * float(x.std(ddof=1)) / math.sqrt(len(x)) * fpc
    return [float(x.mean()) - half, float(x.mean()) + half]


def _std_bounds(x: np.ndarray, fpc: float) -> list[float]:
    centred = x - x.mean()
    var, m4 = float(np.mean(centred ** 2)), float(np.mean(centred ** 4))
    half = Z * math.sqrt(max(m4 - var * var, 0.0) / len(x)) * fpc
    return [math.sqrt(max(var - half, 0.0)), math.sqrt(var + half)]


def sampled_summary(sample: dict[str, np.ndarray], fraction: float, extremes: tuple[float, float]) -> dict:
    """The table of the whole set estimated from a uniform sample of it, with its bounds.

    Parameters
    ----------
    sample : {"D", "C", "F", "E"} -> (m,) arrays of the sampled grains (m >= 2);
    fraction : the sampling fraction p in (0, 1]; extremes : the set's exact (min D, max D).

    Returns
    -------
    sandgen.geometry.stats.summary's dict with count estimated (m / p), D min and max exact, plus
    "bounds": {"count": [lo, hi], "size": {key: [lo, hi]}, "shape": {key: [lo, hi]}}.
    """
    m = len(sample["D"])
    if m < 2:
        raise ValueError("a sampled summary needs at least 2 sampled grains")
    fpc = math.sqrt(max(1.0 - fraction, 0.0))
    out = summary(sample["D"], sample["C"], sample["F"], sample["E"])
    half = Z * math.sqrt(m * (1.0 - fraction))
    out["count"] = int(round(m / fraction))
    bounds: dict = {"count": [max(m, int(math.floor((m - half) / fraction))), int(math.ceil((m + half) / fraction))]}
    d = np.sort(sample["D"])
    size = {"D10": _quantile_bounds(d, 0.1), "D30": _quantile_bounds(d, 0.3), "D60": _quantile_bounds(d, 0.6),
            "median": _quantile_bounds(d, 0.5), "mean": _mean_bounds(d, fpc), "std": _std_bounds(d, fpc)}
    (d10lo, d10hi), (d30lo, d30hi), (d60lo, d60hi) = size["D10"], size["D30"], size["D60"]
    size["Cu"] = [d60lo / d10hi, d60hi / d10lo]
    size["Cc"] = [d30lo * d30lo / (d10hi * d60hi), d30hi * d30hi / (d10lo * d60lo)]
    out["size"]["min"], out["size"]["max"] = float(extremes[0]), float(extremes[1])
    size["min"], size["max"] = [float(extremes[0])] * 2, [float(extremes[1])] * 2
    shape = {}
    for k in ("C", "F", "E"):
        x = sample[k]
        shape[f"{k}_mean"] = _mean_bounds(x, fpc)
        shape[f"{k}_median"] = _quantile_bounds(np.sort(x), 0.5)
        shape[f"{k}_std"] = _std_bounds(x, fpc)
    bounds["size"] = {k: size[k] for k in out["size"]}
    bounds["shape"] = {k: shape[k] for k in out["shape"]}
    out["bounds"] = bounds
    return out
