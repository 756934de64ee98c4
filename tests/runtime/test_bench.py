import json
import shutil

from typer.testing import CliRunner

from services.cli.main import app
from sandgen.model.card import read_card

runner = CliRunner()


def test_bench_sampling_measures_both_methods_and_a_curve(tiny_model_dir, grain_folder, tmp_path):
    model_dir = tmp_path / "model"
    shutil.copytree(tiny_model_dir, model_dir)
    res = runner.invoke(app, ["bench", "sampling", "--model", str(model_dir), "--reference", str(grain_folder),
                              "--n", "8", "--ks", "4,2", "--samplers", "ddim,respaced", "--timing-steps", "1",
                              "--batch", "8", "--write-card", "--json"])
    assert res.exit_code == 0, res.output
    doc = json.loads(res.stdout)
    assert doc["paper"]["steps"] == 1000 and doc["paper"]["batch_size"] == doc["default"]["batch_size"] == 8
    assert doc["paper"]["per_step_s"] > 0 and doc["paper"]["per_grain_s"] == doc["paper"]["per_step_s"] * 1000 / 8
    assert doc["ratio"] == doc["paper"]["per_grain_s"] / doc["default"]["per_grain_s"]
    assert [(r["sampler"], r["steps"]) for r in doc["curve"]] == [("ddim", 4), ("ddim", 2), ("respaced", 4), ("respaced", 2)]
    chosen = doc["suggested"]
    card = read_card(model_dir)
    assert card["sampling"] == {"default_steps": chosen["steps"], "default_sampler": chosen["sampler"]}
    assert len(card["bench_sampling"]["curve"]) == 4


def test_bench_sampling_rejects_bad_steps(tiny_model_dir, grain_folder):
    res = runner.invoke(app, ["bench", "sampling", "--model", str(tiny_model_dir), "--reference", str(grain_folder), "--ks", "0"])
    assert res.exit_code == 2 and "--ks" in res.output


def test_suggest_prefers_the_cheapest_good_pass_then_the_fewest_failures():
    from services.bench.sampling import suggest

    def row(sampler, steps, cost, ks, failing):
        return {"sampler": sampler, "steps": steps, "per_grain_s": cost, "ks_D": ks, "failing": failing, "passed": not failing}

    passing = [row("ddim", 250, 0.03, 0.050, []), row("ddim", 50, 0.01, 0.065, []), row("ddim", 10, 0.001, 0.09, [])]
    assert suggest(passing) == {"sampler": "ddim", "steps": 50, "passed": True}
    failing = [row("ddim", 250, 0.03, 0.06, ["std", "min", "max"]), row("respaced", 250, 0.04, 0.05, ["min", "max"]),
               row("respaced", 100, 0.01, 0.04, ["D60", "min", "max"])]
    assert suggest(failing) == {"sampler": "respaced", "steps": 250, "passed": False}
