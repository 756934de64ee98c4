"""`sandgen train` and `sandgen export`: bad input is a clear error and writes nothing."""

import json
import shutil

from typer.testing import CliRunner

from services.cli.main import app

runner = CliRunner()


def test_train_rejects_a_folder_that_is_not_a_grain_folder(tmp_path):
    res = runner.invoke(app, ["train", "autoencoder", "--data", str(tmp_path), "--out", str(tmp_path / "m")])
    assert res.exit_code == 2 and "not a grain folder" in res.output
    assert not (tmp_path / "m").exists()


def test_train_rejects_an_unknown_preset(grain_folder, tmp_path):
    res = runner.invoke(app, ["train", "diffusion", "--data", str(grain_folder), "--out", str(tmp_path / "m"), "--preset", "huge"])
    assert res.exit_code == 2 and "unknown preset" in res.output


def test_train_diffusion_needs_a_trained_autoencoder(grain_folder, tmp_path):
    res = runner.invoke(app, ["train", "diffusion", "--data", str(grain_folder), "--out", str(tmp_path / "m"),
                              "--preset", "tiny", "--runs", str(tmp_path / "r")])
    assert res.exit_code == 2 and "no trained autoencoder" in res.output


def test_export_needs_a_trained_denoiser(tiny_model_dir, tmp_path):
    model_dir = tmp_path / "m"
    shutil.copytree(tiny_model_dir, model_dir)
    (model_dir / "denoiser.pt").unlink()
    res = runner.invoke(app, ["export", str(model_dir)])
    assert res.exit_code == 2 and "no trained denoiser" in res.output


def test_export_writes_both_onnx_files(tiny_model_dir, tmp_path):
    model_dir = tmp_path / "m"
    shutil.copytree(tiny_model_dir, model_dir)
    for name in ("decoder.onnx", "denoiser.onnx"):
        (model_dir / name).unlink()
    res = runner.invoke(app, ["export", str(model_dir), "--json"])
    assert res.exit_code == 0, res.output
    doc = json.loads(res.stdout)
    assert doc["opset"] >= 17 and (model_dir / "decoder.onnx").exists() and (model_dir / "denoiser.onnx").exists()
