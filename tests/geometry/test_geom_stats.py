import numpy as np
import pytest

from sandgen.geometry.stats import SHAPE_KEYS, SIZE_KEYS, shape_stats, size_stats, summary
from sandgen.paths import PAPER_TABLES


def test_known_percentiles_of_a_fixed_list():
    d = np.arange(1, 12, dtype=float)  # 1..11: linear-interpolated percentiles are 1 + p/10
    s = size_stats(d)
    assert s["D10"] == pytest.approx(2.0) and s["D30"] == pytest.approx(4.0) and s["D60"] == pytest.approx(7.0)
    assert s["Cu"] == pytest.approx(3.5) and s["Cc"] == pytest.approx(16 / 14)
    assert s["mean"] == 6 and s["median"] == 6 and s["min"] == 1 and s["max"] == 11
    assert s["std"] == pytest.approx(np.sqrt(10.0))  # population std of 1..11


def test_out_of_range_and_keys_match_the_paper_file():
    import json

    ref = json.loads(PAPER_TABLES.read_text())
    s = size_stats([0.1, 0.2, 0.3, 0.4], d_range=(0.15, 0.35))
    assert s["out_of_range"] == 2 and s["out_of_range_pct"] == 50.0
    assert set(ref["generated_1536"]["size"]) == set(s)
    assert set(ref["database"]["size"]) == set(SIZE_KEYS) == set(size_stats([1.0, 2.0]))
    assert set(ref["database"]["shape"]) == set(SHAPE_KEYS)


def test_shape_stats_and_summary():
    C, F, E = [0.2, 0.4, 0.9], [0.5, 0.3, 0.05], [0.3, 0.3, 0.05]
    s = shape_stats(C, F, E)
    assert s["C_mean"] == pytest.approx(0.5) and s["C_median"] == 0.4 and s["F_median"] == 0.3
    assert s["E_std"] == pytest.approx(np.std(E))
    out = summary([1.0, 2.0, 3.0], C, F, E)
    assert out["count"] == 3 and out["shape"] == s and out["size"]["median"] == 2.0


def test_bad_values_are_refused():
    with pytest.raises(ValueError):
        size_stats([])
    with pytest.raises(ValueError):
        size_stats([0.1, np.nan])
