import json

import numpy as np
import pytest
from typer.testing import CliRunner

from services.cli.main import app
from sandgen.data.folder import read_grain_folder
from sandgen.runtime import load_sampler
from sandgen.runtime.pipeline import make_grains
from sandgen.runtime.seeding import batch_seed

runner = CliRunner()


def test_batch_seeds_are_deterministic_and_distinct():
    seeds = [batch_seed(42, i) for i in range(100)]
    assert seeds == [batch_seed(42, i) for i in range(100)]
    assert len(set(seeds)) == 100 and batch_seed(43, 0) != seeds[0]
    assert all(0 <= s < 2**32 for s in seeds)
    with pytest.raises(ValueError):
        batch_seed(-1, 0)


def test_make_grains_meshes_and_measures(tiny_model_dir):
    sampler = load_sampler(tiny_model_dir, "onnx")
    grains = make_grains(sampler, 5, seed=3, steps=5)
    assert [g.sample_index for g in grains] == list(range(5))
    for g in grains:
        assert g.outcome in ("ball_pivoting", "repaired")
        assert g.points.shape == (600, 3) and g.faces.shape[1] == 3
        assert g.metrics["D"] > 0 and abs(g.metrics["C"] + g.metrics["F"] + g.metrics["E"] - 1) < 1e-6
    again = make_grains(None, 5, seed=3, steps=5, model_dir=tiny_model_dir, backend="torch")
    assert np.allclose([g.metrics["D"] for g in grains], [g.metrics["D"] for g in again], rtol=1e-4)


def test_grains_outside_the_kept_d_range_are_redrawn(tiny_model_dir):
    sampler = load_sampler(tiny_model_dir, "onnx")
    free = make_grains(sampler, 12, seed=3, steps=5)
    d = np.sort([g.metrics["D"] for g in free])
    # The draw's own smallest and largest fall outside. A redraw lands inside with the probability the
    # range covers (about 9/13 here; two outside on each side, about 7/13, left each outsider a 1 %
    # chance of missing six times with this random tiny model).
    lo, hi = float(d[1]), float(d[-2])
    sampler.card = {**sampler.card, "d_range_mm": [lo, hi], "sampling": {**sampler.card.get("sampling", {}), "keep_d_range": True}}
    kept = make_grains(sampler, 12, seed=3, steps=5)
    d_kept = np.array([g.metrics["D"] for g in kept])
    assert ((d_kept >= lo) & (d_kept <= hi)).all()
    inside = [i for i, g in enumerate(free) if lo <= g.metrics["D"] <= hi]
    np.testing.assert_allclose(d_kept[inside], [free[i].metrics["D"] for i in inside])  # only the outsiders change
    sampler.card["d_range_mm"] = [0.0, 1e-9]  # no grain can be that small
    with pytest.raises(RuntimeError, match="outside the model's range"):
        make_grains(sampler, 1, seed=3, steps=5)


def test_generate_writes_a_grain_folder(tiny_model_dir, tmp_path):
    out = tmp_path / "gen"
    res = runner.invoke(app, ["generate", "--n", "6", "--seed", "2", "--steps", "4", "--sampler", "respaced",
                              "--model", str(tiny_model_dir), "--out", str(out), "--json"])
    assert res.exit_code == 0, res.output
    doc = json.loads(res.stdout)
    assert doc["count"] == 6 and doc["sampler"] == "respaced" and doc["steps"] == 4 and doc["backend"] == "onnx"
    folder = read_grain_folder(out)
    assert folder.meta["kind"] == "generated" and len(folder.names) == 6
    assert [r["sample_index"] for r in folder.manifest] == list(range(6))
    assert doc["size"]["mean"] == pytest.approx(np.mean([r["D"] for r in folder.manifest]))
    assert doc["descriptors"]["convexity_median"] == pytest.approx(np.median([r["convexity"] for r in folder.manifest]))


@pytest.mark.parametrize("args,message", [
    (["--n", "0"], "--n"),
    (["--n", "2", "--sampler", "euler"], "sampler"),
    (["--n", "2", "--steps", "5000"], "--steps"),
    (["--n", "2", "--backend", "tpu"], "backend"),
])
def test_generate_rejects_bad_input(tiny_model_dir, tmp_path, args, message):
    res = runner.invoke(app, ["generate", *args, "--model", str(tiny_model_dir), "--out", str(tmp_path / "g")])
    assert res.exit_code == 2 and message in res.output
    assert not (tmp_path / "g").exists()


def test_generate_without_a_model_is_a_clear_error(tmp_path):
    res = runner.invoke(app, ["generate", "--n", "2", "--model", str(tmp_path / "none"), "--out", str(tmp_path / "g")])
    assert res.exit_code == 2 and f"no model directory at {tmp_path / 'none'}" in res.output
