"""The shipped model is found inside the package; a missing or corrupt model is a clear error that
names the path and what is missing; SANDGEN_MODEL_DIR and --model override the shipped model."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest
from typer.testing import CliRunner

from sandgen.config import Settings
from sandgen.paths import DEFAULT_MODEL_DIR, MIGRATIONS_DIR
from sandgen.runtime.sampler import ModelError, load_sampler
from services.cli.main import app

ROOT = Path(__file__).resolve().parents[2]
ONNX_FILES = ("model.json", "latent_mean.npy", "latent_std.npy", "latent_clip.npy", "condition_reference.npy",
              "band_library.npy", "denoiser.onnx", "decoder.onnx")


@pytest.fixture()
def model_copy(tmp_path) -> Path:
    """The files of the shipped model that the onnx backend reads."""
    out = tmp_path / "m"
    out.mkdir()
    for name in ONNX_FILES:
        shutil.copyfile(DEFAULT_MODEL_DIR / name, out / name)
    return out


def test_the_package_holds_the_repository_model_and_migrations(monkeypatch):
    monkeypatch.delenv("SANDGEN_MODEL_DIR", raising=False)
    for name in ONNX_FILES:
        assert (DEFAULT_MODEL_DIR / name).read_bytes() == (ROOT / "artifacts/models/f50-cpu" / name).read_bytes()
    assert sorted(p.name for p in (MIGRATIONS_DIR / "versions").glob("*.py")) == \
        sorted(p.name for p in (ROOT / "migrations/versions").glob("*.py"))
    assert Settings().sandgen_model_dir == DEFAULT_MODEL_DIR


def test_the_onnx_files_alone_make_a_working_model(model_copy):
    assert load_sampler(model_copy, "onnx").sample(2, seed=0, steps=2).shape == (2, 600, 3)


@pytest.mark.parametrize("remove", ["decoder.onnx", "latent_mean.npy", "condition_reference.npy", "band_library.npy"])
def test_a_missing_file_is_named_with_the_model_path(model_copy, remove):
    (model_copy / remove).unlink()
    with pytest.raises(FileNotFoundError, match=f"model {model_copy} lacks {remove}"):
        load_sampler(model_copy, "onnx")


def test_a_missing_or_incomplete_card_is_named(model_copy, tmp_path):
    with pytest.raises(FileNotFoundError, match="no model directory at"):
        load_sampler(tmp_path / "nowhere", "onnx")
    card = json.loads((model_copy / "model.json").read_text())
    (model_copy / "model.json").write_text(json.dumps({k: v for k, v in card.items() if k != "scale_mm"}))
    with pytest.raises(FileNotFoundError, match="model.json lacks scale_mm"):
        load_sampler(model_copy, "onnx")
    (model_copy / "model.json").unlink()
    with pytest.raises(FileNotFoundError, match="no model.json"):
        load_sampler(model_copy, "onnx")


@pytest.mark.parametrize("name,content", [("model.json", b"{not json"), ("denoiser.onnx", b"\x08\x07garbage"),
                                          ("latent_mean.npy", b"not an array")])
def test_a_corrupt_file_is_named(model_copy, name, content):
    (model_copy / name).write_bytes(content)
    with pytest.raises(ModelError, match=str(model_copy / name)):
        load_sampler(model_copy, "onnx")


@pytest.mark.parametrize("how", ["--model", "SANDGEN_MODEL_DIR"])
def test_the_model_option_and_variable_override_the_shipped_model(model_copy, tmp_path, monkeypatch, how):
    (model_copy / "denoiser.onnx").unlink()
    args = ["generate", "--n", "1", "--out", str(tmp_path / "g")]
    if how == "--model":
        args += ["--model", str(model_copy)]
    else:
        monkeypatch.setenv("SANDGEN_MODEL_DIR", str(model_copy))
    res = CliRunner().invoke(app, args)
    assert res.exit_code == 2 and f"model {model_copy} lacks denoiser.onnx" in res.output
    assert not (tmp_path / "g").exists()
