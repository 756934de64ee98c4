import json

import pytest
import torch
from typer.testing import CliRunner

from services.cli.main import app
from sandgen.model.evaluation import generation_metrics, memorisation

runner = CliRunner()


def test_a_set_compared_with_itself(grain_folder, tmp_path):
    res = runner.invoke(app, ["compare", str(grain_folder), str(grain_folder), "--grains", "48", "--points", "600",
                              "--plots", str(tmp_path / "plots"), "--json"])
    assert res.exit_code == 0, res.output
    doc = json.loads(res.stdout)
    assert all(abs(v) < 1e-12 for v in doc["size_rel_diff"].values())
    assert all(v["statistic"] == 0 for v in doc["ks"].values())
    assert doc["acceptance"]["passed"] and doc["generated"]["size"]["out_of_range"] == 0
    # identical sets, all points: every generated grain is a copy of a training grain
    assert doc["memorisation"]["ratio"] < 1e-6 and doc["memorisation"]["fraction_below_baseline_p5"] == 1.0
    assert doc["point_cloud"]["mmd_cd"] < 1e-9 and doc["point_cloud"]["cov_cd"] == 1.0
    # a set against itself: every feature vector has its twin on the other side, so no fold can tell them apart
    assert doc["c2st"]["passed"] and doc["c2st"]["accuracy"] <= 0.5 and doc["c2st"]["n"] == doc["c2st"]["m"] == 48
    for name in ("gradation.png", "ternary.png"):
        assert (tmp_path / "plots" / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert doc["paper"] is None or doc["paper"]["database"]["grains"] == 1542


def test_generated_against_training_grains(tiny_model_dir, grain_folder, tmp_path):
    out = tmp_path / "gen"
    assert runner.invoke(app, ["generate", "--n", "8", "--seed", "0", "--model", str(tiny_model_dir), "--out", str(out)]).exit_code == 0
    res = runner.invoke(app, ["compare", str(out), str(grain_folder), "--grains", "8", "--points", "32"])
    assert res.exit_code == 0, res.output
    assert "D10" in res.stdout and "MMD-CD" in res.stdout and "acceptance" in res.stdout
    assert "two-sample test" not in res.stdout  # 8 grains are too few for its folds


def test_compare_rejects_a_folder_that_is_not_one(grain_folder, tmp_path):
    res = runner.invoke(app, ["compare", str(tmp_path), str(grain_folder)])
    assert res.exit_code == 2 and "not a grain folder" in res.output


def test_compare_with_real_sand(grain_folder):
    import numpy as np

    from sandgen.data.folder import manifest_descriptors, read_manifest
    from sandgen.data.sand_atlas import load_reference
    from sandgen.geometry.stats import compare_descriptors

    res = runner.invoke(app, ["compare", str(grain_folder), "--real", "ottawa", "--json"])
    assert res.exit_code == 0, res.output
    doc = json.loads(res.stdout)["real"]
    info, atlas = load_reference("ottawa")
    want = compare_descriptors(manifest_descriptors(read_manifest(grain_folder)[1]), atlas)
    assert doc["source"]["count"] == info["count"] == 3366 and "CC BY 4.0" in doc["source"]["licence"]
    assert {k: v["statistic"] for k, v in doc["ks"].items()} == pytest.approx({k: v["statistic"] for k, v in want["ks"].items()})
    assert doc["median_diff"] == pytest.approx(want["median_diff"]) and set(doc["ks"]) == {"flatness", "elongation", "sphericity", "convexity"}
    assert doc["source"]["count"] == len(atlas["convexity"])
    assert np.median(atlas["convexity"]) == pytest.approx(0.940, abs=5e-4)
    assert doc["generated"]["convexity_median"] == pytest.approx(want["generated"]["convexity_median"])
    text = runner.invoke(app, ["compare", str(grain_folder), str(grain_folder), "--real", "ottawa",
                               "--grains", "8", "--points", "16"])
    assert text.exit_code == 0, text.output
    assert "descriptors against the reference grains" in text.stdout and "real sand: Ottawa sand 7.3" in text.stdout
    assert runner.invoke(app, ["compare", str(grain_folder)]).exit_code == 2
    bad = runner.invoke(app, ["compare", str(grain_folder), "--real", "mars"])
    assert bad.exit_code == 2 and "unknown real sand" in bad.output


def test_generation_metrics_on_known_sets():
    torch.manual_seed(0)
    ref = torch.randn(6, 20, 3)
    far = ref + 10.0
    same = generation_metrics(ref.clone(), ref)
    assert same["mmd_cd"] < 1e-6 and same["cov_cd"] == 1.0
    apart = generation_metrics(far, ref)
    assert apart["nna_cd"] == 1.0  # perfectly separable sets
    assert apart["mmd_cd"] > 100
    one = generation_metrics(ref[:1].repeat(6, 1, 1), ref)
    assert one["cov_cd"] == pytest.approx(1 / 6)  # mode collapse covers one reference grain


def test_memorisation_against_held_out_grains():
    nn_gen = torch.tensor([0.0, 0.0, 0.1])
    held = torch.tensor([1.0, 1.0, 1.0])
    mem = memorisation(nn_gen, torch.zeros(3, 3), held)
    assert mem["baseline"] == "heldout" and mem["ratio"] == 0.0
    assert mem["fraction_below_baseline_p5"] == pytest.approx(1.0)
