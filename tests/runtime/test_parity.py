"""onnxruntime against the torch reference on the same inputs, and the ONNX files themselves."""

import numpy as np
import onnx
import onnxruntime as ort
import pytest
import torch

from sandgen.model.condition import FEATURES
from sandgen.runtime import load_sampler


@pytest.fixture(scope="module")
def backends(tiny_model_dir):
    return load_sampler(tiny_model_dir, "onnx"), load_sampler(tiny_model_dir, "torch")


def test_denoiser_and_decoder_agree(backends):
    onnx_s, torch_s = backends
    rng = np.random.default_rng(0)
    x = rng.standard_normal((7, 784)).astype(np.float32)
    t = rng.integers(0, 1000, 7)
    k = len(FEATURES)
    cond = rng.standard_normal((7, k)).astype(np.float32)
    mask = (rng.random((7, k)) < 0.5).astype(np.float32)
    for args in ((x, t), (x, t, cond, mask)):
        for a, b in zip(onnx_s.denoise(*args), torch_s.denoise(*args)):
            assert a.shape == (7, 784) and a.dtype == b.dtype == np.float32
            assert float(np.abs(a - b).max()) < 1e-4
    z = np.abs(rng.standard_normal((5, 784))).astype(np.float32)
    pa, pb = onnx_s.decode(z), torch_s.decode(z)
    assert pa.shape == (5, 600, 3)
    assert float(np.abs(pa - pb).max()) < 1e-4


@pytest.mark.parametrize("sampler", ["ddim", "respaced"])
def test_same_seed_same_grains_whatever_the_backend(backends, sampler):
    onnx_s, torch_s = backends
    a = onnx_s.sample(6, seed=11, steps=8, sampler=sampler, batch_size=4)
    b = torch_s.sample(6, seed=11, steps=8, sampler=sampler, batch_size=4)
    assert a.shape == (6, 600, 3) and a.dtype == np.float32
    scale = onnx_s.card["scale_mm"]
    assert np.abs(a - b).max() < 1e-4 * scale * 10
    np.testing.assert_array_equal(a, onnx_s.sample(6, seed=11, steps=8, sampler=sampler, batch_size=4))
    assert not np.allclose(a, onnx_s.sample(6, seed=12, steps=8, sampler=sampler, batch_size=4))


def test_onnx_files_have_opset_17_and_a_dynamic_batch(tiny_model_dir):
    for name, feeds in (("decoder.onnx", lambda b: {"latent": np.zeros((b, 784), np.float32)}),
                        ("denoiser.onnx", lambda b: {"x": np.zeros((b, 784), np.float32), "t": np.zeros(b, np.int64),
                                                     "cond": np.zeros((b, len(FEATURES)), np.float32),
                                                     "mask": np.ones((b, len(FEATURES)), np.float32)})):
        model = onnx.load(str(tiny_model_dir / name))
        assert max(o.version for o in model.opset_import if o.domain in ("", "ai.onnx")) >= 17
        sess = ort.InferenceSession(str(tiny_model_dir / name), providers=["CPUExecutionProvider"])
        for b in (1, 3):
            assert sess.run(None, feeds(b))[0].shape[0] == b


def test_denoiser_weights_are_stored_in_half_precision(tiny_model_dir):
    model = onnx.load(str(tiny_model_dir / "denoiser.onnx"))
    big = [i for i in model.graph.initializer if np.prod(i.dims) >= 1024]
    assert big and all(i.data_type == onnx.TensorProto.FLOAT16 for i in big)
    state = torch.load(tiny_model_dir / "denoiser.pt", weights_only=True)
    assert all(v.dtype == torch.float16 for v in state.values() if v.is_floating_point())


def test_model_card_says_what_the_model_is(tiny_model_dir):
    card = load_sampler(tiny_model_dir, "onnx").card
    for key in ("version", "preset", "dataset_hash", "scale_mm", "latent_std", "denoiser", "sampling", "training", "onnx"):
        assert key in card
    assert card["preset"] == "tiny" and card["onnx"]["opset"] >= 17
    assert card["training"]["autoencoder"]["epochs"] == 2 and card["training"]["diffusion"]["steps"] == 30
    assert card["training"]["autoencoder"]["val_chamfer_mm2"] == pytest.approx(
        card["training"]["autoencoder"]["val_chamfer"] * card["scale_mm"] ** 2)


def test_bad_model_dirs_and_backends_are_clear_errors(tmp_path, tiny_model_dir):
    with pytest.raises(FileNotFoundError):
        load_sampler(tmp_path, "onnx")
    with pytest.raises(ValueError):
        load_sampler(tiny_model_dir, "tensorrt")
