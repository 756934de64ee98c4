"""Training runs: resumable, checked against their data set, every preset runs."""

import shutil

import numpy as np
import pytest
import torch

from sandgen.data.folder import load_points
from sandgen.model.card import read_card
from sandgen.model.encoding import encode_grains
from services.trainer.autoencoder import CHECKPOINT as AE_CKPT, train_autoencoder
from services.trainer.common import model_version
from services.trainer.diffusion import CHECKPOINT as DIFF_CKPT, learning_rate, train_diffusion


def test_autoencoder_run_resumes_where_it_stopped(grain_folder, tiny_model_dir, tmp_path):
    model_dir, run_dir = tmp_path / "model", tmp_path / "runs"
    model_dir.mkdir()
    shutil.copy(tiny_model_dir / "node2vec.npy", model_dir)  # the cached template features are reused
    first = train_autoencoder(grain_folder, model_dir, preset="tiny", run_dir=run_dir, epochs=1, progress=False)
    assert first["epochs"] == 1
    second = train_autoencoder(grain_folder, model_dir, preset="tiny", run_dir=run_dir, epochs=2, progress=False)
    assert second["epochs"] == 2
    ckpt = torch.load(run_dir / AE_CKPT, weights_only=False)
    assert [h["epoch"] for h in ckpt["history"]] == [1, 2]
    card = read_card(model_dir)
    block = card["training"]["autoencoder"]
    # split by grain: 38 of the 48 grains train, each as itself and one rotated copy; the rest validate
    assert block["split"] == "grains" and block["train_clouds"] == 2 * 38 and block["val_clouds"] == 2 * 10
    assert len(block["validation_grains"]) == 10 and len(set(block["validation_grains"])) == 10
    assert "D_ratio_median" in block["reconstruction_validation"]
    np.testing.assert_array_equal(np.load(model_dir / "node2vec.npy"), np.load(tiny_model_dir / "node2vec.npy"))


def test_autoencoder_resume_keeps_its_node2vec_features(grain_folder, tiny_model_dir, tmp_path):
    run_dir = tmp_path / "runs"
    first_dir, second_dir = tmp_path / "first", tmp_path / "second"
    first_dir.mkdir()
    shutil.copy(tiny_model_dir / "node2vec.npy", first_dir)
    train_autoencoder(grain_folder, first_dir, preset="tiny", run_dir=run_dir, epochs=1, progress=False)
    # resuming into a directory without features must not compute new ones
    train_autoencoder(grain_folder, second_dir, preset="tiny", run_dir=run_dir, epochs=2, progress=False)
    np.testing.assert_array_equal(np.load(second_dir / "node2vec.npy"), np.load(tiny_model_dir / "node2vec.npy"))


def test_max_minutes_budgets_this_call_not_the_whole_run(grain_folder, tiny_model_dir, tmp_path):
    model_dir, run_dir = tmp_path / "model", tmp_path / "runs"
    model_dir.mkdir()
    shutil.copy(tiny_model_dir / "node2vec.npy", model_dir)
    train_autoencoder(grain_folder, model_dir, preset="tiny", run_dir=run_dir, epochs=1, progress=False)
    ckpt = torch.load(run_dir / AE_CKPT, weights_only=False)
    ckpt["wall_s"] = 3600.0  # an earlier part of the run took an hour
    torch.save(ckpt, run_dir / AE_CKPT)
    block = train_autoencoder(grain_folder, model_dir, preset="tiny", run_dir=run_dir, epochs=3,
                              max_minutes=10, progress=False)
    assert block["epochs"] == 3


def test_diffusion_run_resumes_and_checks_its_data(grain_folder, tiny_model_dir, tmp_path):
    model_dir, run_dir = tmp_path / "model", tmp_path / "runs"
    shutil.copytree(tiny_model_dir, model_dir)
    train_diffusion(grain_folder, model_dir, preset="tiny", run_dir=run_dir, steps=4, checkpoint_every=2, progress=False)
    block = train_diffusion(grain_folder, model_dir, preset="tiny", run_dir=run_dir, steps=6, checkpoint_every=2, progress=False)
    ckpt = torch.load(run_dir / DIFF_CKPT, weights_only=False)
    assert block["steps"] == 6 and [h["step"] for h in ckpt["history"]] == [2, 4, 6]
    card = read_card(model_dir)
    z = encode_grains(model_dir, load_points(grain_folder))
    assert z.shape == (48, 784)
    mean = np.load(model_dir / card["latent_mean"])
    np.testing.assert_allclose(mean, z.mean(axis=0), rtol=1e-5, atol=1e-7)
    assert card["latent_std"] == pytest.approx(float((z - mean).std()), rel=1e-5)
    other = tmp_path / "other"
    shutil.copytree(grain_folder, other)
    (other / "grains" / "grain_00000.ply").unlink()
    shutil.copy(other / "grains" / "grain_00001.ply", other / "grains" / "grain_00000.ply")
    with pytest.raises(ValueError, match="not the data set"):
        train_diffusion(other, model_dir, preset="tiny", run_dir=tmp_path / "r2", steps=1, progress=False)


def test_paper_preset_runs_a_few_steps(grain_folder, tiny_model_dir, tmp_path):
    model_dir = tmp_path / "model"
    shutil.copytree(tiny_model_dir, model_dir)
    block = train_diffusion(grain_folder, model_dir, preset="paper", run_dir=tmp_path / "runs", steps=2,
                            batch_size=4, checkpoint_every=1, progress=False)
    assert block["steps"] == 2 and np.isfinite(block["final_loss"])
    card = read_card(model_dir)
    assert card["preset"] == "paper" and card["denoiser"]["kind"] == "unet"
    assert block["parameters"] > 5_000_000


def test_cosine_schedule_falls_from_base_to_zero_and_constant_stays():
    rates = [learning_rate(1e-3, s, 100, "cosine") for s in range(101)]
    assert rates[0] == pytest.approx(1e-3) and rates[50] == pytest.approx(5e-4) and rates[100] == pytest.approx(0.0, abs=1e-12)
    assert all(a >= b for a, b in zip(rates, rates[1:]))
    assert learning_rate(1e-3, 70, 100, "constant") == 1e-3
    with pytest.raises(ValueError, match="lr_schedule"):
        learning_rate(1e-3, 0, 100, "step")


def test_model_version_names_the_weights(tmp_path):
    a, b = tmp_path / "a.pt", tmp_path / "b.pt"
    a.write_bytes(b"weights one")
    b.write_bytes(b"weights two")
    v1, v2 = model_version("cpu", "78eadbf93ab1", [a]), model_version("cpu", "78eadbf93ab1", [b])
    assert v1.startswith("sandgen-") and "-cpu-78eadbf9-" in v1
    assert v1 != v2 and v1 == model_version("cpu", "78eadbf93ab1", [a])


def test_a_per_vertex_loss_makes_a_template_ordered_decoder(grain_folder, tiny_model_dir, tmp_path):
    from sandgen.runtime.pipeline import template_faces_for
    from services.trainer.autoencoder import reconstruction_loss

    model_dir = tmp_path / "vertex"
    model_dir.mkdir()
    shutil.copy(tiny_model_dir / "node2vec.npy", model_dir)
    block = train_autoencoder(grain_folder, model_dir, preset="tiny", run_dir=tmp_path / "runs", epochs=1,
                              loss="vertex", progress=False)
    card = read_card(model_dir)
    assert block["loss"] == "vertex" and card["meshing"] == "template"
    assert template_faces_for(card).shape == (2 * 600 - 4, 3)
    assert read_card(tiny_model_dir)["meshing"] == "ball_pivoting" and template_faces_for(read_card(tiny_model_dir)) is None
    a, b = torch.zeros(2, 4, 3), torch.ones(2, 4, 3)
    assert reconstruction_loss(a, b, "vertex").tolist() == [3.0, 3.0]
    with pytest.raises(ValueError, match="unknown autoencoder loss"):
        train_autoencoder(grain_folder, model_dir, preset="tiny", epochs=1, loss="l1", progress=False)


def test_diffusion_writes_the_ema_or_the_raw_weights(grain_folder, tiny_model_dir, tmp_path):
    model_dir, run_dir = tmp_path / "model", tmp_path / "runs"
    shutil.copytree(tiny_model_dir, model_dir)
    block = train_diffusion(grain_folder, model_dir, preset="tiny", run_dir=run_dir, steps=3, weights="raw",
                            checkpoint_every=3, progress=False)
    ckpt = torch.load(run_dir / DIFF_CKPT, weights_only=False)
    saved = torch.load(model_dir / "denoiser.pt", weights_only=True)
    assert block["weights"] == "raw"
    assert all(torch.equal(saved[k], v.half()) for k, v in ckpt["model"].items() if v.is_floating_point())
    assert not all(torch.equal(saved[k], v.half()) for k, v in ckpt["ema"].items() if v.is_floating_point())
    with pytest.raises(ValueError, match="unknown weights"):
        train_diffusion(grain_folder, model_dir, preset="tiny", run_dir=tmp_path / "r2", steps=1, weights="best",
                        progress=False)
