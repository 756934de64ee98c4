"""The `cpu` preset's radial autoencoder: principal axes of log-radii in closed form, per-channel
latent scales, exported and sampled like the paper's network."""

import numpy as np
import pytest
import torch

from sandgen.data import preprocess
from sandgen.data.folder import load_points
from sandgen.model.card import read_card
from sandgen.model.encoding import encode_grains
from sandgen.runtime import load_sampler
from services.trainer.autoencoder import train_autoencoder
from services.trainer.diffusion import CHANNEL_FLOOR, latent_scaling, train_diffusion
from services.trainer.export import export_model


@pytest.fixture(scope="module")
def radial_model(grain_folder, tmp_path_factory):
    root = tmp_path_factory.mktemp("radial")
    model_dir = root / "model"
    block = train_autoencoder(grain_folder, model_dir, preset="cpu", run_dir=root / "runs", progress=False)
    train_diffusion(grain_folder, model_dir, preset="cpu", run_dir=root / "runs", steps=4, batch_size=8,
                    checkpoint_every=2, progress=False)
    export_model(model_dir)
    return model_dir, block


def test_radial_autoencoder_keeps_the_training_grains_and_splits_by_grain(grain_folder, radial_model):
    model_dir, block = radial_model
    card = read_card(model_dir)
    assert card["autoencoder"] == {"kind": "radial", "rank": 37, "band_start": 36} and card["meshing"] == "template"
    assert block["split"] == "grains" and block["train_grains"] == 38 and len(block["validation_grains"]) == 10
    points = load_points(grain_folder)
    train = np.setdiff1d(np.arange(len(points)), block["validation_grains"])
    z = encode_grains(model_dir, points)
    from sandgen.model.encoding import load_autoencoder

    ae = load_autoencoder(model_dir)
    rec = ae.decode(torch.from_numpy(z)).numpy()
    rec = rec - rec.mean(1, keepdims=True)  # the decoder puts the star centre at the origin
    truth = preprocess.normalise(points, card["scale_mm"])
    # 38 training grains span their own principal axes: they come back to float error
    assert np.abs(rec[train] - truth[train]).max() < 1e-5
    # grains the fit never saw come back close but not exact
    val_err = np.abs(rec[block["validation_grains"]] - truth[block["validation_grains"]]).max()
    assert 1e-5 < val_err < 0.5
    # decoded grains lie on the template's rays from the origin
    u = ae.directions.numpy()
    dec = ae.decode(torch.from_numpy(z[:3])).numpy()
    np.testing.assert_allclose(dec, np.linalg.norm(dec, axis=-1, keepdims=True) * u[None], atol=1e-6)
    v = ae.components.numpy()
    np.testing.assert_allclose(v @ v.T, np.eye(len(v)), atol=1e-5)
    assert card["size_correction"] == pytest.approx(1.0, abs=1e-4)


def test_channel_scales_are_floored_and_the_scalar_scale_is_one_number():
    rng = np.random.default_rng(0)
    z = rng.standard_normal((200, 5)) * np.array([3.0, 1.0, 0.1, 1e-6, 0.0])
    mean, std = latent_scaling(z, "channel")
    assert std.shape == (5,) and std[0] == pytest.approx(z[:, 0].std(), rel=1e-6)
    assert std[3] == std[4] == pytest.approx(CHANNEL_FLOOR * std[0], rel=1e-6)
    mean, scalar = latent_scaling(z, "scalar")
    assert isinstance(scalar, float) and scalar == pytest.approx(float((z - mean).std()))
    with pytest.raises(ValueError, match="latent_scale"):
        latent_scaling(z, "pca")


def test_radial_model_samples_alike_on_both_backends(radial_model):
    model_dir, _ = radial_model
    card = read_card(model_dir)
    assert card["latent_std"] == "latent_std.npy" and np.load(model_dir / "latent_std.npy").shape == (784,)
    # the fine band's direction (channel 37 of rank 37, band_start 36) is a training grain's, not
    # diffused: the MLP reads the 37 channels before it
    assert card["diffusion"]["band_direction"] == "neighbour" and card["denoiser"]["channels"] == 37
    onnx_s, torch_s = load_sampler(model_dir, "onnx"), load_sampler(model_dir, "torch")
    assert onnx_s.drawn == slice(37, 38)
    z_gen = onnx_s.sample_latents(64, np.random.default_rng(0), steps=3, sampler="ddim")
    assert set(np.round(np.abs(z_gen[:, 37]), 5)) == {1.0}  # a one-channel band's training directions are +-1
    z = np.random.default_rng(1).standard_normal((3, 784)).astype(np.float32)
    assert np.abs(onnx_s.decode(z) - torch_s.decode(z)).max() < 1e-4
    a = onnx_s.sample(4, seed=3, steps=5, sampler="ddim")
    b = torch_s.sample(4, seed=3, steps=5, sampler="ddim")
    assert a.shape == (4, 600, 3) and np.abs(a - b).max() < 1e-3 * card["scale_mm"]
    assert not (model_dir / "node2vec.npy").exists()  # the radial kind reads points alone


def test_the_fine_band_is_split_into_amplitude_and_direction_and_comes_back(grain_folder):
    from services.trainer.radial_autoencoder import fit_radial

    points = load_points(grain_folder)
    scale = preprocess.fit_scale(points)
    model, train, _, _ = fit_radial(points, scale, seed=0, band_start=5)
    assert model.rank == 37 and model.band_start == 5
    x = torch.from_numpy(preprocess.normalise(points[train], scale))
    z = model.encode(x)
    c = model.coefficients(x)
    w = c[:, 5:] / model.band_scale
    assert torch.allclose(z[:, :5], c[:, :5])
    assert torch.allclose(z[:, 5], w.norm(dim=1).log(), atol=1e-5)  # the roughness amplitude
    assert torch.allclose(z[:, 6:38].norm(dim=1), torch.full((len(z),), np.sqrt(32.0)), rtol=1e-5)
    assert float(z[:, 38:].abs().max()) == 0.0
    rec = model.decode(z)
    rec, x = rec - rec.mean(1, keepdim=True), x - x.mean(1, keepdim=True)
    assert float((rec - x).abs().max()) < 1e-5
    # the direction's length does not matter: the amplitude channel alone sets the roughness
    z2 = z.clone()
    z2[:, 6:38] *= 3.0
    assert torch.allclose(model.decode(z2), model.decode(z), atol=1e-6)
    with pytest.raises(ValueError, match="band_start"):
        fit_radial(points, scale, seed=0, band_start=0)


def test_neighbour_band_directions_come_from_the_nearest_training_grains(grain_folder, tmp_path):
    from sandgen.runtime.sampler import NEIGHBOURS

    model_dir = tmp_path / "model"
    train_autoencoder(grain_folder, model_dir, preset="cpu", band_start=5, progress=False)
    train_diffusion(grain_folder, model_dir, preset="cpu", run_dir=tmp_path / "runs", steps=4, batch_size=8,
                    band_direction="neighbour", progress=False)
    export_model(model_dir)
    card = read_card(model_dir)
    assert card["diffusion"]["band_direction"] == "neighbour" and card["denoiser"]["channels"] == 6
    library = np.load(model_dir / card["band_library"])
    assert library.shape == (48, 38)  # every training grain: 5 coarse channels, the amplitude, 32 of direction
    sampler = load_sampler(model_dir)
    z = sampler.sample_latents(16, np.random.default_rng(0), steps=3, sampler="ddim")
    keys = (library[:, :5] - sampler.latent_mean[:5]) / sampler.latent_std[:5]
    for row in z:
        near = np.argsort((((row[:5] - sampler.latent_mean[:5]) / sampler.latent_std[:5] - keys) ** 2).sum(1))[:NEIGHBOURS]
        assert any(np.allclose(row[6:38], library[i, 6:38]) for i in near)
    three = sampler.band_directions(z[:2], np.random.default_rng(1), 3)
    assert three.shape == (3, 2, 32) and not np.allclose(three[0, 0], three[1, 0])  # drawn without repeats
    with pytest.raises(ValueError, match="band_direction"):
        train_diffusion(grain_folder, model_dir, preset="cpu", run_dir=tmp_path / "r2", steps=1, band_direction="copied",
                        progress=False)
