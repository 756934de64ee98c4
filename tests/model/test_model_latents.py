"""`sandgen bench latents`: the spread of generated and re-noised latents by channel group."""

import json

import numpy as np
from typer.testing import CliRunner

from services.bench.latents import channel_groups, spread_ratios
from services.cli.main import app


def test_groups_and_ratios_on_latents_of_known_spread():
    rng = np.random.default_rng(0)
    z = rng.standard_normal((4000, 8)) * np.array([4, 3, 2, 1, 0.1, 0.1, 0.1, 0.1])
    z[:, 0] = np.where(rng.random(4000) < 0.01, 40.0, 0.0)  # a rarely active, heavy-tailed channel
    groups = channel_groups(z)
    assert groups["sparse"].tolist() == [0]
    assert sorted(np.concatenate([groups[k] for k in ("dense_top", "dense_mid", "dense_low")]).tolist()) == [1, 2, 3]
    narrow = z.mean(axis=0) + 0.9 * (z - z.mean(axis=0))
    r = spread_ratios(narrow, z, groups)
    assert abs(r["dense_top"]["spread_ratio_median"] - 0.9) < 1e-9 and abs(r["distance_to_mean_ratio"] - 0.9) < 1e-9


def test_bench_latents_runs_on_the_tiny_model(tiny_model_dir, grain_folder):
    result = CliRunner().invoke(app, ["bench", "latents", "--model", str(tiny_model_dir), "--reference",
                                      str(grain_folder), "--n", "32", "--renoise", "10,50", "--n-renoise", "16",
                                      "--json"])
    assert result.exit_code == 0, result.output
    res = json.loads(result.stdout)
    assert set(res["renoised"]["by_step"]) == {"10", "50"} and res["renoised"]["latents"] == 16
    assert res["generated_spread"]["distance_to_mean_ratio"] > 0
    bad = CliRunner().invoke(app, ["bench", "latents", "--model", str(tiny_model_dir), "--reference",
                                   str(grain_folder), "--renoise", "0"])
    assert bad.exit_code == 2 and "re-noising steps" in bad.stderr
