"""The Sampler: latents by diffusion, decoded to points in mm, with onnxruntime or torch.

All noise comes from one numpy Generator seeded by `seed`, so both backends give the same grains
up to float error. Each backend supplies two functions over torch tensors:
denoise(x (B, 784), t (B,) int64) -> (eps, v) and decode(z (B, 784)) -> (B, n, 3) model units.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch
from tqdm.auto import tqdm

from sandgen.model.card import read_card
from sandgen.model.diffusion import GaussianDiffusion, linear_betas
from sandgen.model.samplers import get_sampler
from sandgen.paths import DEFAULT_MODEL_DIR

BACKENDS = ("onnx", "torch")


def _torch_backend(model_dir: Path, card: dict, threads: int | None):
    from sandgen.model.autoencoder import PointAutoencoder
    from sandgen.model.card import load_weights
    from sandgen.model.denoisers import build_denoiser

    feats_dims = np.load(model_dir / "node2vec.npy").shape[1]
    ae = load_weights(PointAutoencoder(n_points=card["n_points"], in_channels=3 + feats_dims), model_dir / "autoencoder.pt")
    net = load_weights(build_denoiser(card["denoiser"]), model_dir / "denoiser.pt")

    @torch.no_grad()
    def denoise(x, t):
        return net(x, t)

    @torch.no_grad()
    def decode(z):
        return ae.decode(z)

    return denoise, decode


def _onnx_backend(model_dir: Path, card: dict, threads: int | None):
    import onnxruntime as ort

    opts = ort.SessionOptions()
    if threads:
        opts.intra_op_num_threads = threads
        opts.inter_op_num_threads = 1
    # Idle intra-op threads sleep instead of spinning: with one worker per core, spinning threads take
    # CPU from the other workers (docs/experiments.md, "onnxruntime thread spinning").
    opts.add_session_config_entry("session.intra_op.allow_spinning", "0")
    den = ort.InferenceSession(str(model_dir / "denoiser.onnx"), opts, providers=["CPUExecutionProvider"])
    dec = ort.InferenceSession(str(model_dir / "decoder.onnx"), opts, providers=["CPUExecutionProvider"])

    def denoise(x, t):
        eps, v = den.run(["eps", "v"], {"x": x.numpy().astype(np.float32), "t": t.numpy().astype(np.int64)})
        return torch.from_numpy(eps), torch.from_numpy(v)

    def decode(z):
        return torch.from_numpy(dec.run(["points"], {"latent": z.numpy().astype(np.float32)})[0])

    return denoise, decode


class Sampler:
    """Grains from a trained model directory.

    Parameters
    ----------
    model_dir : the model directory; backend : "onnx" (default runtime) or "torch" (reference);
    threads : compute threads of the backend and of torch in this process (None: their defaults).
    """

    def __init__(self, model_dir: str | Path, backend: str = "onnx", threads: int | None = None):
        if backend not in BACKENDS:
            raise ValueError(f"unknown backend {backend!r}: one of {', '.join(BACKENDS)}")
        self.model_dir = Path(model_dir)
        self.card = read_card(self.model_dir)
        needed = ["scale_mm", "latent_mean", "latent_std", "denoiser", "n_points"]
        missing = [k for k in needed if k not in self.card]
        if missing:
            raise FileNotFoundError(f"{self.model_dir} is not a trained model directory (model.json lacks {missing})")
        self.backend = backend
        self.model_version = self.card.get("version", "unknown")
        self.diffusion = GaussianDiffusion(linear_betas(self.card["diffusion"]["timesteps"]))
        self.latent_mean = np.load(self.model_dir / self.card["latent_mean"]).astype(np.float32)
        if threads:  # torch's own ops between network calls too (its default is every core)
            torch.set_num_threads(threads)
        make = _onnx_backend if backend == "onnx" else _torch_backend
        self.denoise, self.decode = make(self.model_dir, self.card, threads)
        sampling = self.card.get("sampling", {})
        self.default_steps = int(sampling.get("default_steps", 50))
        self.default_sampler = sampling.get("default_sampler", "ddim")

    def sample_latents(self, n: int, rng: np.random.Generator, steps: int | None = None, sampler: str | None = None,
                       batch_size: int = 128, progress: bool = False) -> np.ndarray:
        """Latents (n, 784) float32 (un-normalised), batches drawn in order from `rng`."""
        fn = get_sampler(sampler or self.default_sampler)
        steps = int(steps or self.default_steps)
        out = []
        with tqdm(total=n, desc="grains", unit="grain", disable=not progress) as bar:
            for start in range(0, n, batch_size):
                b = min(batch_size, n - start)
                x0 = fn(self.denoise, self.diffusion, (b, 784), rng, steps=steps)
                out.append(x0.numpy() * self.card["latent_std"] + self.latent_mean)
                bar.update(b)
        return np.concatenate(out).astype(np.float32) if out else np.zeros((0, 784), np.float32)

    def decode_mm(self, latents: np.ndarray, batch_size: int = 512) -> np.ndarray:
        """(n, 784) latents -> (n, n_points, 3) float32 points in mm.

        Model units times scale_mm, times the decoder size calibration `size_correction` of the
        card (1 / the median D ratio of the decoder's reconstructions of the training grains).
        """
        parts = [self.decode(torch.from_numpy(latents[i : i + batch_size])).numpy() for i in range(0, len(latents), batch_size)]
        pts = np.concatenate(parts) if parts else np.zeros((0, self.card["n_points"], 3), np.float32)
        return (pts * (self.card["scale_mm"] * self.card.get("size_correction", 1.0))).astype(np.float32)

    def sample(self, n: int, seed: int, steps: int | None = None, sampler: str | None = None,
               batch_size: int = 128, progress: bool = False) -> np.ndarray:
        """n grains as point clouds.

        Parameters
        ----------
        n : number of grains; seed : seeds the one numpy Generator all noise comes from;
        steps : sampling steps K (respaced, ddim; default from model.json); sampler : ancestral,
        respaced or ddim (default from model.json); batch_size : grains per network call.

        Returns
        -------
        (n, n_points, 3) float32 points in mm.
        """
        if n < 0:
            raise ValueError("n must be >= 0")
        rng = np.random.default_rng(seed)
        return self.decode_mm(self.sample_latents(n, rng, steps, sampler, batch_size, progress))


def load_sampler(model_dir: str | Path | None = None, backend: str = "onnx", threads: int | None = None) -> Sampler:
    """A Sampler for `model_dir` (default: the shipped model, sandgen.paths.DEFAULT_MODEL_DIR)."""
    return Sampler(model_dir or DEFAULT_MODEL_DIR, backend=backend, threads=threads)
