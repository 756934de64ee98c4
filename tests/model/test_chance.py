"""The chance-alone size gaps of an ideal generator."""

import numpy as np
import pytest

from sandgen.data.synth import SizeParams, recorded_size_law, size_quantile, target_sizes
from sandgen.model.chance import chance_gaps


def _lognormal(n, seed):
    return np.random.default_rng(seed).lognormal(np.log(0.22), 0.35, n)


def test_none_out_of_range_matches_the_exchangeable_formula():
    # two samples from one continuous law: all m inside the first's range with p = n(n-1)/((n+m)(n+m-1))
    n, m = 300, 200
    res = chance_gaps(_lognormal(n, 0), m, tolerance=0.055, draws=4000, seed=1)
    assert res["method"] == "smoothed bootstrap"
    assert res["p_none_out_of_range"] == pytest.approx(n * (n - 1) / ((n + m) * (n + m - 1)), abs=0.03)


def test_bands_are_centred_and_narrow_in_the_bulk_wide_at_the_extremes():
    res = chance_gaps(_lognormal(1500, 2), 1500, tolerance=0.055, draws=500)
    lo, hi = res["gap_5_95"]["mean"]
    assert lo < 0 < hi and hi - lo < 0.05
    assert res["p_within_tolerance"]["mean"] > 0.99
    max_lo, max_hi = res["gap_5_95"]["max"]
    assert max_hi - max_lo > 3 * (hi - lo)
    assert res["p_size_acceptance"] <= min(res["p_none_out_of_range"], *res["p_within_tolerance"].values())


def test_size_law_draws_generated_sets_against_the_reference_itself():
    law = size_quantile(SizeParams())
    ref = target_sizes(np.random.default_rng(0), 1000, SizeParams())
    res = chance_gaps(ref, 800, tolerance=0.055, size_law=law, draws=3000)
    assert res["method"] == "size law"
    # all 800 inside [min, max] of the reference: (F(max) - F(min))^800, F the law's CDF
    u = np.linspace(0.0, 1.0, 200_001)
    cdf = np.interp([ref.min(), ref.max()], law(u), u)
    assert res["p_none_out_of_range"] == pytest.approx((cdf[1] - cdf[0]) ** 800, abs=0.03)


def test_recorded_size_law_only_for_synthetic_folders():
    params = SizeParams()
    law = recorded_size_law({"kind": "synthetic", "size_params": {"probs": list(params.probs), "values": list(params.values)}})
    assert float(law(0.5)) == pytest.approx(0.2269)
    assert recorded_size_law({"kind": "imported"}) is None


def test_rejects_unusable_references():
    with pytest.raises(ValueError):
        chance_gaps([0.2], 10, tolerance=0.055)
    with pytest.raises(ValueError):
        chance_gaps([0.2, -0.1], 10, tolerance=0.055)


def test_the_999_band_holds_the_5_95_band_and_the_out_of_range_count():
    law = size_quantile(SizeParams())
    ref = target_sizes(np.random.default_rng(3), 600, SizeParams())
    res = chance_gaps(ref, 600, tolerance=0.055, size_law=law, draws=4000, seed=2)
    for k, (lo, hi) in res["gap_999"].items():
        lo5, hi95 = res["gap_5_95"][k]
        assert lo <= lo5 <= hi95 <= hi, k
    # out of range: the count of generated grains beyond the reference's range is Binomial(600, q), q the
    # law's mass outside [min, max]; its 99.9th percentile
    from scipy.stats import binom

    u = np.linspace(0.0, 1.0, 200_001)
    cdf = np.interp([ref.min(), ref.max()], law(u), u)
    expected = binom.ppf(0.999, 600, 1 - (cdf[1] - cdf[0]))
    assert abs(res["out_of_range_p999"] - expected) <= 2
