"""`bench conditional` on tiny sizes: targeted against unconditional yields, KS and memorisation per
box, the synthetic reference equal to `sandgen synth`'s grains, and its cache."""

import numpy as np
import pytest

from sandgen.catalog.queries import GrainFilter
from sandgen.model.condition import descriptor_values, inside, load_space
from sandgen.model.card import read_card
from services.bench.conditional import bench_conditional, markdown_table, paper_boxes, synthetic_reference


def test_paper_boxes_are_the_six_ranges():
    boxes = paper_boxes()
    assert list(boxes) == list("ABCDEF")
    assert (boxes["C"].d_min, boxes["C"].d_max) == (0.35, 0.3535) and boxes["C"].c_min is None
    assert (boxes["F"].c_min, boxes["F"].c_max, boxes["F"].e_min, boxes["F"].e_max) == (0.3, 0.4, 0.4, 0.5)


def test_the_reference_is_synths_grains_and_is_cached(tmp_path):
    from sandgen.data.synth import synth_grains
    from sandgen.geometry.metrics import batch_metrics

    boxes = {"wide": GrainFilter(d_min=0.1, d_max=0.4)}
    cache = tmp_path / "ref.npz"
    ref = synthetic_reference(40, 9, boxes, cache, keep=5)
    verts, faces = synth_grains(40, 9)
    want = descriptor_values(batch_metrics([(v, faces) for v in verts]))
    np.testing.assert_array_equal(ref["values"], want)
    assert ref["vertices"]["wide"].shape[1:] == (600, 3) and len(ref["vertices"]["wide"]) <= 5
    again = synthetic_reference(40, 9, boxes, cache, keep=5)
    np.testing.assert_array_equal(again["values"], ref["values"])
    other = synthetic_reference(30, 9, boxes, cache, keep=5)  # another size: not the cached one
    assert len(other["values"]) == 30


def test_bench_reports_yields_costs_ks_and_memorisation(tiny_model_dir, grain_folder, tmp_path):
    space = load_space(tiny_model_dir, read_card(tiny_model_dir))
    lo, hi = np.percentile(space.reference[:, 0], [20, 80])
    boxes = {"size": GrainFilter(d_min=float(lo), d_max=float(hi)), "far": GrainFilter(d_min=50.0, d_max=60.0)}
    res = bench_conditional(tiny_model_dir, grain_folder, n=6, unconditional_n=24, reference_n=60, reference_seed=5,
                            seed=1, cache=tmp_path / "ref.npz", boxes=boxes)
    row = res["ranges"]["size"]
    t, u = row["targeted"], row["unconditional"]
    assert 0 < t["kept"] <= 6 and 0 <= t["hits"] <= t["attempts"] and t["yield"] == pytest.approx(t["hits"] / t["attempts"], abs=1e-4)
    assert u["attempts"] == 24 and u["yield"] == pytest.approx(u["hits"] / 24, abs=1e-4)
    assert set(row["ks"]) == {"C", "F", "E"} and all(0 <= k["statistic"] <= 1 and k["bound"] > 0 for k in row["ks"].values())
    assert row["memorisation"]["baseline"] == "heldout" and row["memorisation"]["ratio"] > 0
    assert row["reference_in_box"] == int(inside(synthetic_reference(60, 5, boxes, tmp_path / "ref.npz")["values"], boxes["size"]).sum())
    assert set(row["checks"]) == {"yield", "cost", "ks"} and row["checks"]["cost"] is None
    assert "error" in res["ranges"]["far"] and "D_mm" in res["ranges"]["far"]["ranges"]
    assert res["passed"] is False  # the unreachable box fails the report
    table = markdown_table(res)
    assert "| size |" in table and "| far |" in table and "no training grain" in table
