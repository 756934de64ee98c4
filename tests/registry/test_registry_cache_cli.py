"""The workers' LRU of loaded models, and `sandgen models list|add|remove`."""

import json
import shutil

import pytest
from typer.testing import CliRunner

from sandgen.model.card import update_card
from services.cli.models import models_app
from services.worker import generation
from services.worker.model_cache import ModelCache

ALPHA, BETA = "alpha", "beta"


def test_the_cache_keeps_at_most_n_models_least_recently_used_out(models_folder, tmp_path):
    folder, _ = models_folder
    loaded = []
    cache = ModelCache(2, loader=lambda path, backend, threads: loaded.append(path.name) or object())
    gamma = tmp_path / "gamma"
    shutil.copytree(folder / BETA, gamma)
    a = cache.get(folder / ALPHA)
    cache.get(folder / BETA)
    assert cache.get(folder / ALPHA) is a  # a hit: alpha is now the most recent
    cache.get(gamma)  # beta, the least recent, goes
    assert len(cache) == 2 and [k[0] for k in cache.keys()] == [str(folder / ALPHA), str(gamma.resolve())]
    cache.get(folder / BETA)  # loaded again; alpha goes
    assert loaded == [ALPHA, BETA, "gamma", BETA] and (cache.loads, cache.hits, cache.evictions) == (4, 1, 2)
    update_card(gamma, version="tiny-gamma-refitted")  # a model refitted in place is loaded anew
    cache.get(gamma)
    assert loaded[-1] == "gamma" and len(cache) == 2
    cache.resize(1)
    assert len(cache) == 1 and cache.keys()[0][1] == "tiny-gamma-refitted"


def test_workers_size_their_cache_from_the_setting(registry_settings, models_folder):
    folder, versions = models_folder
    settings = registry_settings.model_copy(update={"sandgen_model_cache": 1})
    generation.MODELS.clear()
    for name in (ALPHA, BETA):
        batch = generation.sample_batch(settings, {"model": name, "steps": 2}, 2, seed=3)
        assert len(batch.records) == 2
    assert [k[1] for k in generation.MODELS.keys()] == [versions[BETA]]  # alpha was dropped


@pytest.fixture
def cli_env(monkeypatch, tmp_path, models_folder):
    """A models folder of its own (alpha the default, beta), set through the environment as the CLI reads it."""
    src, _ = models_folder
    folder = tmp_path / "models"
    for name in (ALPHA, BETA):
        shutil.copytree(src / name, folder / name)
    monkeypatch.setenv("SANDGEN_MODELS_DIR", str(folder))
    monkeypatch.setenv("SANDGEN_MODEL_DIR", str(folder / ALPHA))
    return folder


def _run(*args, code=0):
    result = CliRunner().invoke(models_app, list(args))
    assert result.exit_code == code, result.output
    return result


def test_cli_lists_adds_and_removes(cli_env, models_folder, tiny_model_dir, tmp_path):
    folder = cli_env
    listing = json.loads(_run("list", "--json").output)
    assert listing["default"] == ALPHA and [m["name"] for m in listing["models"]] == [ALPHA, BETA]
    assert "* alpha" in _run("list").output

    added = json.loads(_run("add", str(tiny_model_dir), "--name", "gamma", "--json").output)
    assert added["name"] == "gamma" and (folder / "gamma" / "model.json").is_file()
    linked = json.loads(_run("add", str(tiny_model_dir), "--name", "delta", "--link", "--json").output)
    assert linked["linked"] and (folder / "delta").is_symlink()
    assert [m["name"] for m in json.loads(_run("list", "--json").output)["models"]] == [ALPHA, BETA, "delta", "gamma"]

    _run("remove", "delta")
    assert not (folder / "delta").exists() and (tiny_model_dir / "model.json").is_file()  # the link's target stays
    _run("remove", "gamma", "--json")
    assert not (folder / "gamma").exists()


def test_cli_refuses_what_it_must(cli_env, tiny_model_dir, tmp_path):
    folder = cli_env
    incomplete = tmp_path / "incomplete"
    shutil.copytree(tiny_model_dir, incomplete)
    (incomplete / "denoiser.onnx").unlink()
    assert "not a complete model" in _run("add", str(incomplete), "--name", "broken", code=2).output
    assert "already served" in _run("add", str(tiny_model_dir), "--name", BETA, code=2).output
    assert "invalid model name" in _run("add", str(tiny_model_dir), "--name", "../x", code=2).output
    assert "default model" in _run("remove", ALPHA, code=2).output
    assert "unknown model" in _run("remove", "nope", code=2).output
    assert (folder / ALPHA).is_dir()
    _run("remove", ALPHA, "--force")
    assert not (folder / ALPHA).exists()
    listing = json.loads(_run("list", "--json").output)
    assert listing["default"] is None and [m["name"] for m in listing["models"]] == [BETA]  # no other one


def test_bench_model_memory_measures_each_loaded_model(cli_env, tiny_model_dir):
    """`sandgen bench model-memory`: a fresh process's resident memory before any model and after each
    load and batch; every model kept loaded costs memory, and the count that fits follows from it."""
    from services.cli.main import app

    result = CliRunner().invoke(app, ["bench", "model-memory", ALPHA, "--copies", "3", "--n", "4", "--budget-mb",
                                      "2048", "--json"])
    assert result.exit_code == 0, result.output
    out = json.loads(result.output[result.output.index("{"):])
    steps = out["steps"]
    assert len(steps) == 3 and out["base_mb"] > 0
    assert all(b["loaded_mb"] > a["sampled_mb"] for a, b in zip(steps, steps[1:]))  # each load adds memory
    assert out["per_model_mb"] > 0 and out["first_model_mb"] == pytest.approx(steps[0]["sampled_mb"] - out["base_mb"])
    room = 2048 - out["base_mb"] - out["first_model_mb"]
    assert out["models_in_budget"] == 1 + int(room // out["per_model_mb"])
