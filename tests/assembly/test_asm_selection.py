"""Grain selection: filters, expected counts, pools from a grain folder."""

import numpy as np
import pytest
from sandgen.assembly.selection import (
    Filters,
    choose,
    expected_count,
    pool_size,
    reference_pool,
)


def test_filters_mask_bounds_inclusive():
    D = np.array([0.1, 0.2, 0.3])
    C = np.array([0.2, 0.5, 0.8])
    f = Filters(d_min=0.2, d_max=0.3, c=(0.5, 0.8))
    assert f.mask(D, C, C, C).tolist() == [False, True, True]
    assert Filters().mask(D, C, C, C).all()


@pytest.mark.parametrize("kwargs", [{"d_min": 0.3, "d_max": 0.2}, {"d_min": -1.0}, {"c": (0.6, 0.5)},
                                    {"e": (0.1, 1.5)}, {"d_max": float("nan")}])
def test_filters_reject_bad_ranges(kwargs):
    with pytest.raises(ValueError):
        Filters(**kwargs)


def test_expected_count_from_volumes():
    # 1 mm^3 at solid fraction 0.6 with grains of 0.01 mm^3: 60 grains.
    assert expected_count(1.0, 0.01) == 60
    assert expected_count(1.0, 0.01, solid_fraction=0.5) == 50
    with pytest.raises(ValueError):
        expected_count(1.0, 0.0)
    assert pool_size(60) > 60


def test_choose_is_seeded_and_capped():
    vol = np.full(500, 0.01)
    a, exp_a = choose(500, vol, 1.0, seed=4)
    b, _ = choose(500, vol, 1.0, seed=4)
    c, _ = choose(500, vol, 1.0, seed=5)
    assert exp_a == 60 and len(a) == pool_size(60)
    assert a.tolist() == b.tolist() and a.tolist() != c.tolist()
    assert len(set(a.tolist())) == len(a)
    few, _ = choose(20, vol[:20], 1.0, seed=0)
    assert sorted(few.tolist()) == list(range(20))


def test_reference_pool_reads_only_matching(small_reference):
    from sandgen.data.folder import read_manifest

    _, rows = read_manifest(small_reference)
    D = np.array([r["D"] for r in rows])
    lo, hi = np.percentile(D, [10, 90])
    pool, expected, matching = reference_pool(small_reference, Filters(d_min=lo, d_max=hi), 0.2, seed=1)
    assert matching == int(np.sum((D >= lo) & (D <= hi)))
    assert all(lo <= g.metrics["D"] <= hi for g in pool)
    assert len(pool) == min(matching, pool_size(expected))
    assert pool[0].vertices.shape[1] == 3 and pool[0].faces.shape[1] == 3


def test_reference_pool_errors_are_clear(small_reference, tmp_path):
    with pytest.raises(ValueError, match="no grain"):
        reference_pool(small_reference, Filters(d_min=5.0), 1.0, seed=0)
    with pytest.raises(ValueError, match="needed to fill"):
        reference_pool(small_reference, Filters(), 100.0, seed=0)
    with pytest.raises(FileNotFoundError):
        reference_pool(tmp_path, Filters(), 1.0, seed=0)
