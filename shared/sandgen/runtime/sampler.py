"""The Sampler: latents by diffusion, decoded to points in mm, with onnxruntime or torch.

All noise comes from one numpy Generator seeded by `seed`, so both backends give the same grains
up to float error. Each backend supplies two functions over numpy arrays:
denoise(x (B, 784) float32, t (B,) int64, cond (B, K), mask (B, K)) -> (eps, v) and decode(z (B, 784))
-> (B, n, 3) model units. A conditional model (card `condition`) reads cond and mask
(sandgen.model.condition); an unconditional one is called with None for both.
The onnx backend needs no torch (the base install); the torch backend needs the `torch` extra.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
from tqdm.auto import tqdm

from sandgen.extras import require
from sandgen.model.card import CARD, autoencoder_kind, drawn_channels
from sandgen.model.condition import load_space
from sandgen.model.diffusion import GaussianDiffusion, linear_betas
from sandgen.model.samplers import get_sampler

BACKENDS = ("onnx", "torch")
#: Files each backend reads besides model.json and the card's latent_mean (and its latent_std and
#: latent_clip when they name files); the torch backend of a `point` autoencoder also reads node2vec.npy.
BACKEND_FILES = {"onnx": ("denoiser.onnx", "decoder.onnx"), "torch": ("autoencoder.pt", "denoiser.pt")}
CARD_KEYS = ("scale_mm", "latent_mean", "latent_std", "denoiser", "n_points", "diffusion")


class ModelError(ValueError):
    """A model file that is there but unreadable; the message names the file."""


def read_model_card(model_dir: Path, backend: str) -> dict:
    """The card of a model directory checked for `backend`: every file it needs is there.

    Raises FileNotFoundError naming the directory and what is missing, ModelError for an unreadable card.
    """
    if not model_dir.is_dir():
        raise FileNotFoundError(f"no model directory at {model_dir} (set SANDGEN_MODEL_DIR or --model)")
    try:
        card = json.loads((model_dir / CARD).read_text())
    except FileNotFoundError:
        raise FileNotFoundError(f"{model_dir} is not a model directory: no {CARD}") from None
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise ModelError(f"{model_dir / CARD} is unreadable: {exc}") from None
    if not isinstance(card, dict):
        raise ModelError(f"{model_dir / CARD} is not a model card (a JSON object)")
    lacking = [k for k in CARD_KEYS if k not in card]
    if lacking:
        raise FileNotFoundError(f"{model_dir} is not a trained model directory ({CARD} lacks {', '.join(lacking)})")
    files = [str(card["latent_mean"]), *BACKEND_FILES[backend]]
    if isinstance(card["latent_std"], str):
        files.append(card["latent_std"])
    if card.get("latent_clip"):
        files.append(card["latent_clip"])
    if card.get("condition"):
        files.append(card["condition"]["reference"])
    if card.get("band_library"):
        files.append(card["band_library"])
    if backend == "torch" and autoencoder_kind(card) == "point":
        files.append("node2vec.npy")
    absent = [f for f in files if not (model_dir / f).is_file()]
    if absent:
        raise FileNotFoundError(f"model {model_dir} lacks {', '.join(absent)} (needed by the {backend} backend)")
    return card


def _load_npy(path: Path) -> np.ndarray:
    try:
        return np.load(path)
    except (OSError, ValueError) as exc:
        raise ModelError(f"{path} is unreadable: {exc}") from None


def _torch_backend(model_dir: Path, card: dict, threads: int | None):
    require("torch", "the torch backend")
    import torch

    from sandgen.model.autoencoder import build_autoencoder
    from sandgen.model.card import load_weights
    from sandgen.model.denoisers import build_denoiser

    if threads:
        torch.set_num_threads(threads)
    kind = autoencoder_kind(card)
    channels = 3 + _load_npy(model_dir / "node2vec.npy").shape[1] if kind == "point" else None
    try:
        ae = load_weights(build_autoencoder(card.get("autoencoder") or {}, card["n_points"], channels), model_dir / "autoencoder.pt")
        net = load_weights(build_denoiser(card["denoiser"]), model_dir / "denoiser.pt")
    except FileNotFoundError:
        raise
    except Exception as exc:  # torch.load and load_state_dict raise several types for a bad file
        raise ModelError(f"the torch weights in {model_dir} are unreadable: {exc}") from None

    @torch.no_grad()
    def denoise(x, t, cond=None, mask=None):
        extra = () if cond is None else (torch.from_numpy(cond), torch.from_numpy(mask))
        eps, v = net(torch.from_numpy(x), torch.from_numpy(t), *extra)
        return eps.numpy(), v.numpy()

    @torch.no_grad()
    def decode(z):
        return ae.decode(torch.from_numpy(z)).numpy()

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

    def session(name: str):
        try:
            return ort.InferenceSession(str(model_dir / name), opts, providers=["CPUExecutionProvider"])
        except Exception as exc:  # onnxruntime raises its own exception types for unreadable files
            raise ModelError(f"{model_dir / name} is not a readable ONNX model: {exc}") from None

    den, dec = session("denoiser.onnx"), session("decoder.onnx")

    k = int(card["denoiser"].get("condition") or 0)

    def denoise(x, t, cond=None, mask=None):
        feed = {"x": x.astype(np.float32, copy=False), "t": t.astype(np.int64, copy=False)}
        if k:
            if cond is None:  # unconditional: an empty mask
                cond = mask = np.zeros((len(x), k), np.float32)
            feed |= {"cond": cond.astype(np.float32, copy=False), "mask": mask.astype(np.float32, copy=False)}
        eps, v = den.run(["eps", "v"], feed)
        return eps, v

    def decode(z):
        return dec.run(["points"], {"latent": z.astype(np.float32, copy=False)})[0]

    return denoise, decode


def guided(denoise, scale: float):
    """`denoise` under classifier-free guidance of `scale` w: eps_u + w (eps_c - eps_u), the unconditional
    rows (empty mask) run in the same call; v is the conditional one's. w = 1 is the conditional model alone."""
    def run(x, t, cond=None, mask=None):
        if cond is None or scale == 1.0 or not mask.any():
            return denoise(x, t, cond, mask)
        b = len(x)
        eps, v = denoise(np.concatenate([x, x]), np.concatenate([t, t]), np.concatenate([cond, cond]),
                         np.concatenate([mask, np.zeros_like(mask)]))
        return eps[b:] + np.float32(scale) * (eps[:b] - eps[b:]), v[:b]

    return run


#: Training grains nearest a sampled coarse form among which `neighbour` draws the fine-band direction.
NEIGHBOURS = 4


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
        self.card = read_model_card(self.model_dir, backend)
        self.backend = backend
        self.model_version = self.card.get("version", "unknown")
        self.diffusion = GaussianDiffusion(linear_betas(self.card["diffusion"]["timesteps"]))
        self.latent_mean = _load_npy(self.model_dir / self.card["latent_mean"]).astype(np.float32)
        std = self.card["latent_std"]  # one scale, or a file of one per channel
        self.latent_std = _load_npy(self.model_dir / std).astype(np.float32) if isinstance(std, str) else np.float32(std)
        box = self.card.get("latent_clip")  # the training latents' range per channel, scaled
        self.clip = tuple(_load_npy(self.model_dir / box).astype(np.float32)) if box else None
        self.band_direction = self.card["diffusion"].get("band_direction", "diffused")
        self.drawn = drawn_channels(self.card) if self.band_direction in ("drawn", "neighbour") else None
        self.band_keys = self.band_values = None
        if self.band_direction == "neighbour":  # the training latents: coarse form (scaled) -> band direction
            library = _load_npy(self.model_dir / self.card["band_library"]).astype(np.float32)
            b = self.drawn.start - 1
            self.band_keys = (library[:, :b] - self.latent_mean[:b]) / self.latent_std[:b]
            self.band_values = library[:, self.drawn]
        try:
            self.condition = load_space(self.model_dir, self.card)
        except ValueError as exc:
            raise ModelError(str(exc)) from None
        self.guidance = float(self.card["condition"]["guidance"]) if self.condition is not None else 1.0

        make = _onnx_backend if backend == "onnx" else _torch_backend
        self.denoise, self.decode = make(self.model_dir, self.card, threads)
        sampling = self.card.get("sampling", {})
        self.default_steps = int(sampling.get("default_steps", 50))
        self.default_sampler = sampling.get("default_sampler", "ddim")

    def sample_latents(self, n: int, rng: np.random.Generator, steps: int | None = None, sampler: str | None = None,
                       batch_size: int = 128, progress: bool = False, cond: np.ndarray | None = None,
                       mask: np.ndarray | None = None, guidance: float | None = None) -> np.ndarray:
        """Latents (n, 784) float32 (un-normalised), batches drawn in order from `rng`.

        cond (n, K) normalised target descriptors and mask (n, K) or (K,) of the given ones
        (sandgen.model.condition) condition a conditional model; guidance is the scale w (default from
        the card). Without them a conditional model samples with an empty mask (unconditionally).
        """
        fn = get_sampler(sampler or self.default_sampler)
        steps = int(steps or self.default_steps)
        if cond is not None and self.condition is None:
            raise ValueError(f"model {self.model_dir} is unconditional: it takes no target descriptors")
        if self.condition is not None:
            k = len(self.condition.mean)
            cond = np.zeros((n, k), np.float32) if cond is None else np.asarray(cond, np.float32)
            mask = np.zeros((n, k), np.float32) if mask is None else np.broadcast_to(np.asarray(mask, np.float32), (n, k))
        denoise = guided(self.denoise, self.guidance if guidance is None else float(guidance))
        out = []
        with tqdm(total=n, desc="grains", unit="grain", disable=not progress) as bar:
            for start in range(0, n, batch_size):
                b = min(batch_size, n - start)
                kwargs = None if cond is None else {"cond": cond[start:start + b], "mask": np.ascontiguousarray(mask[start:start + b])}
                x0 = fn(denoise, self.diffusion, (b, 784), rng, steps=steps, clip=self.clip, model_kwargs=kwargs)
                z = x0 * self.latent_std + self.latent_mean
                if self.drawn is not None:
                    z[:, self.drawn] = self.band_directions(z, rng, 1)[0]
                out.append(z)
                bar.update(b)
        return np.concatenate(out).astype(np.float32) if out else np.zeros((0, 784), np.float32)

    def band_directions(self, z: np.ndarray, rng: np.random.Generator, count: int) -> np.ndarray:
        """(count, n, width) fine-band directions for latents z (n, 784) whose coarse channels are sampled
        (their length is ignored: the amplitude channel sets it).

        `drawn`: isotropic draws. `neighbour`: the directions of `count` training grains drawn at random,
        without repeats, among the max(NEIGHBOURS, count) whose scaled coarse channels lie nearest z's:
        a training grain's fine structure (facets, edges, pits) on a coarse form close to its own.
        """
        width = self.drawn.stop - self.drawn.start
        if self.band_direction == "drawn":
            return rng.standard_normal((count, len(z), width)).astype(np.float32)
        b = self.drawn.start - 1
        keys = (z[:, :b] - self.latent_mean[:b]) / self.latent_std[:b]
        dist = (keys**2).sum(1)[:, None] - 2.0 * keys @ self.band_keys.T + (self.band_keys**2).sum(1)[None]
        k = min(max(NEIGHBOURS, count), len(self.band_keys))
        near = np.argpartition(dist, k - 1, axis=1)[:, :k]
        pick = np.argsort(rng.random(near.shape), axis=1)[:, :count]  # count of the k, at random
        chosen = np.take_along_axis(near, pick, axis=1)  # (n, count)
        return np.ascontiguousarray(self.band_values[chosen.T])

    def decode_mm(self, latents: np.ndarray, batch_size: int = 512) -> np.ndarray:
        """(n, 784) latents -> (n, n_points, 3) float32 points in mm.

        Model units times scale_mm, times the decoder size calibration `size_correction` of the
        card (1 / the median D ratio of the decoder's reconstructions of the training grains).
        """
        parts = [self.decode(latents[i : i + batch_size]) for i in range(0, len(latents), batch_size)]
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
    """A Sampler for `model_dir` (default: SANDGEN_MODEL_DIR, else the shipped model)."""
    from sandgen.config import Settings

    return Sampler(model_dir or Settings().sandgen_model_dir, backend=backend, threads=threads)
