"""The size gaps that chance alone gives a generated set.

Even a generator that drew grain sizes from exactly the distribution behind the reference would
show gaps: two finite samples differ in their percentiles and, above all, in their extremes. Of two
samples from one continuous distribution, n and m points, all m lie inside the range of the n only
with probability n (n - 1) / ((n + m) (n + m - 1)): about 1 in 4 for 1,542 and 1,536.

Where the size law behind the reference is known (a `sandgen synth` folder records it), generated
sets are drawn from that law, many times, and compared with the reference itself. Otherwise both
sets are drawn from a smoothed bootstrap of the reference: log D resampled with Gaussian jitter of
Silverman's bandwidth, so that the extremes are not capped at the reference's; the extremes' figures
then depend on how the tails are smoothed, the percentiles' hardly.
"""

from __future__ import annotations

import numpy as np

from sandgen.geometry.stats import SIZE_KEYS, size_rows


def _smoothed_draws(log_d: np.ndarray, shape: tuple[int, int], rng: np.random.Generator) -> np.ndarray:
    bandwidth = 1.06 * log_d.std() * log_d.size ** -0.2
    return np.exp(rng.choice(log_d, shape) + bandwidth * rng.standard_normal(shape))


#: Two-sided band of the fidelity acceptance: 99.9 % of an ideal generator's gaps fall inside it.
BAND_999 = (0.05, 99.95)


def _draw_tables(d: np.ndarray, n_generated: int, size_law, draws: int, rng: np.random.Generator,
                 chunk: int = 2000) -> tuple[dict, dict, np.ndarray]:
    """Size tables of `draws` reference and generated sets, and each draw's out-of-range count."""
    ref_parts, gen_parts, out_parts = [], [], []
    log_d = np.log(d)
    for start in range(0, draws, chunk):
        k = min(chunk, draws - start)
        if size_law is not None:
            ref_sets = np.broadcast_to(d, (k, d.size))
            gen_sets = size_law(rng.uniform(size=(k, int(n_generated))))
        else:
            ref_sets = _smoothed_draws(log_d, (k, d.size), rng)
            gen_sets = _smoothed_draws(log_d, (k, int(n_generated)), rng)
        lo, hi = ref_sets.min(axis=1, keepdims=True), ref_sets.max(axis=1, keepdims=True)
        out_parts.append(((gen_sets < lo) | (gen_sets > hi)).sum(axis=1))
        if size_law is None:
            ref_parts.append(size_rows(ref_sets))
        gen_parts.append(size_rows(gen_sets))
    join = lambda parts: {key: np.concatenate([p[key] for p in parts]) for key in SIZE_KEYS}  # noqa: E731
    ref_table = size_rows(d[None, :]) if size_law is not None else join(ref_parts)  # the reference itself
    return ref_table, join(gen_parts), np.concatenate(out_parts)


def chance_gaps(reference_d, n_generated: int, tolerance: float, size_law=None, draws: int = 1000, seed: int = 0) -> dict:
    """What an ideal generator's size gaps look like, against a reference of sizes `reference_d`.

    Parameters
    ----------
    reference_d : (N,) reference grain sizes, mm (N >= 2, all > 0).
    n_generated : size of the generated set; tolerance : the relative gap allowed per statistic.
    size_law : optional inverse CDF p -> D (mm) of the distribution the reference was drawn from.
    draws : simulated sets (the 99.9 % band wants 10,000 or more); seed : seeds them.

    Returns
    -------
    dict: `gap_5_95` and `gap_999` {statistic: [low, high] percentiles of generated / reference - 1:
    5th and 95th, and 0.05th and 99.95th}, `p_within_tolerance` {statistic: share of draws within
    tolerance}, `p_none_out_of_range`, `out_of_range_p999` (99.9th percentile of the count of
    generated grains outside the reference's D range), `p_size_acceptance` (every size statistic
    within tolerance and none out of range), `draws`, `method` ("size law" or "smoothed bootstrap").
    """
    d = np.asarray(reference_d, dtype=float)
    if d.size < 2 or n_generated < 1 or not np.all(d > 0):
        raise ValueError("chance_gaps needs at least two positive reference sizes and a generated set")
    rng = np.random.default_rng(seed)
    ref_t, gen_t, out_count = _draw_tables(d, n_generated, size_law, draws, rng)
    gaps = {k: gen_t[k] / ref_t[k] - 1.0 for k in SIZE_KEYS}
    within = {k: np.abs(gaps[k]) <= tolerance for k in SIZE_KEYS}
    none_out = out_count == 0
    all_within = np.logical_and.reduce([within[k] for k in SIZE_KEYS])
    return {
        "method": "size law" if size_law is not None else "smoothed bootstrap", "draws": draws,
        "gap_5_95": {k: [float(v) for v in np.percentile(gaps[k], [5, 95])] for k in SIZE_KEYS},
        "gap_999": {k: [float(v) for v in np.percentile(gaps[k], BAND_999)] for k in SIZE_KEYS},
        "p_within_tolerance": {k: float(within[k].mean()) for k in SIZE_KEYS},
        "p_none_out_of_range": float(none_out.mean()),
        "out_of_range_p999": float(np.percentile(out_count, 99.9)),
        "p_size_acceptance": float((all_within & none_out).mean()),
    }
