"""The fidelity acceptance: its checks on sets built to pass or fail, and `sandgen bench fidelity`."""

import json

import numpy as np
import pytest
from scipy.special import erfinv
from typer.testing import CliRunner

from sandgen.geometry.stats import ks_critical
from sandgen.model.chance import chance_gaps
from sandgen.model.fidelity import (
    check_summary,
    decoder_checks,
    legacy_validation_grains,
    markdown_table,
    sample_checks,
    summary_line,
)
from services.cli.main import app


def _rows(d, seed=0):
    rng = np.random.default_rng(seed)
    c = rng.uniform(0.3, 0.6, len(d))
    return [{"D": float(x), "C": float(ci), "F": 0.3, "E": 0.2, "volume": 0.15 * float(x) ** 3, "convexity": 0.9,
             "sphericity": 0.9}
            for x, ci in zip(d, c)]


def test_the_ks_bound_is_the_issue_figure():
    assert ks_critical(1536, 1542) == pytest.approx(0.0703, abs=5e-4)


def test_a_set_from_the_reference_law_passes_and_a_narrow_one_fails():
    rng = np.random.default_rng(1)
    law = lambda u: np.exp(np.log(0.22) + 0.35 * np.sqrt(2) * erfinv(2 * u - 1))  # noqa: E731  (a log-normal law)
    ref_d = law(rng.uniform(size=800))
    chance = chance_gaps(ref_d, 800, 0.055, size_law=law, draws=3000)
    good = sample_checks(_rows(law(rng.uniform(size=800)), 1), _rows(ref_d, 2), chance)
    assert good["passed"], good["failing"]
    narrow = ref_d.mean() + 0.9 * (law(rng.uniform(size=800)) - ref_d.mean())  # 10 % too little spread
    bad = sample_checks(_rows(narrow, 3), _rows(ref_d, 2), chance)
    assert not bad["passed"] and "std" in bad["failing"]
    assert bad["ks"]["C"]["passed"] and bad["ks"]["C"]["bound"] == pytest.approx(ks_critical(800, 800))
    brief = check_summary(bad)
    assert brief["failing"] == bad["failing"] and brief["size_gap"]["std"] == bad["size"]["std"]["gap"]
    assert brief["ks"]["D"] == bad["ks"]["D"]["statistic"] and brief["out_of_range"] == bad["out_of_range"]["count"]
    line = summary_line("narrow", brief)
    assert line.startswith("narrow fail KS D ") and f"std {100 * brief['size_gap']['std']:+.1f}" in line


def test_decoder_checks_catch_a_small_and_a_bulky_decoder():
    true = _rows(np.linspace(0.1, 0.4, 50))
    assert decoder_checks(true, true)["passed"]
    small = [{**r, "D": r["D"] * 0.97, "volume": r["volume"] * 0.97**3} for r in true]
    assert decoder_checks(true, small)["failing"] == ["D_ratio_median"]
    bulky = [{**r, "volume": r["volume"] * 1.05, "convexity": 0.95} for r in true]
    assert decoder_checks(true, bulky)["failing"] == ["convexity_mean_shift", "V_D3_mean"]


def test_legacy_split_keeps_the_grains_none_of_whose_clouds_trained():
    held = legacy_validation_grains(1542)
    assert 40 <= len(held) <= 90  # about 1542 x 0.2^2
    assert held == sorted(set(held)) and max(held) < 1542


def test_bench_fidelity_runs_on_the_tiny_model(tiny_model_dir, grain_folder, tmp_path):
    readme = tmp_path / "README.md"
    readme.write_text("intro\n<!-- fidelity table: begin -->\nold\n<!-- fidelity table: end -->\nrest\n")
    result = CliRunner().invoke(app, ["bench", "fidelity", "--seeds", "101,102", "--n", "24", "--c2st-permutations", "2", "--model",
                                      str(tiny_model_dir), "--reference", str(grain_folder), "--readme",
                                      str(readme), "--json"])
    assert result.exit_code == 0, result.output
    res = json.loads(result.stdout)
    assert [s["seed"] for s in res["seeds"]] == [101, 102]
    assert set(res["seeds"][0]["checks"]["ks"]) == {"D", "C", "F", "E", "V/D^3", "convexity", "sphericity"}
    c2st = res["seeds"][0]["checks"]["c2st"]
    assert c2st["n"] == 24 and c2st["m"] == 48 and c2st["accuracy"] > c2st["bound"]  # tiny grains are told apart
    assert res["decoder"]["grains"] == 10 and res["decoder"]["split"] == "grains"  # 48 grains, 80/20 by grain
    assert res["passed"] is False  # two epochs of training cannot pass
    text = readme.read_text()
    assert text.startswith("intro\n") and text.endswith("rest\n") and "old" not in text
    assert markdown_table(res) in text and "sandgen bench fidelity --seeds 101,102" in text


def test_bench_fidelity_needs_seeds_and_a_grain_folder(tmp_path):
    assert CliRunner().invoke(app, ["bench", "fidelity", "--seeds", "a,b"]).exit_code == 2
    bad = CliRunner().invoke(app, ["bench", "fidelity", "--seeds", "1", "--reference", str(tmp_path)])
    assert bad.exit_code == 2 and "not a grain folder" in bad.stderr
