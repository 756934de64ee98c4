"""Samplers: plain functions of (denoise, diffusion, shape, rng, steps), on numpy arrays.

`denoise(x (B, D) float32, timesteps (B,) int64, **model_kwargs) -> (eps, v)` is the network (any
backend, numpy in and out); `model_kwargs` (a condition: cond and mask) is passed to every call, as
improved DDPM's samplers pass theirs. `rng` is a numpy Generator, the only source of noise, so every
backend draws the same numbers. `clip` = (lo, hi), each (D,): the predicted x_0 is clamped to that box at every step (the
training latents' range per channel, as improved DDPM clamps images to [-1, 1]). Each returns the
(B, D) float32 latents x_0.
"""

from __future__ import annotations

import numpy as np
from tqdm.auto import tqdm

from sandgen.model.diffusion import GaussianDiffusion, respace


def _normal(rng: np.random.Generator, shape: tuple[int, ...]) -> np.ndarray:
    return rng.standard_normal(shape).astype(np.float32)


def _call(denoise, diffusion: GaussianDiffusion, x: np.ndarray, step: int, model_kwargs: dict | None):
    t = np.full((len(x),), step, dtype=np.int64)
    eps, v = denoise(x, diffusion.model_timesteps(t), **(model_kwargs or {}))
    return t, eps, v


def ancestral(denoise, diffusion: GaussianDiffusion, shape, rng: np.random.Generator, steps=None, progress=False,
              start=None, clip=None, model_kwargs=None):
    """Ancestral sampling with the learned variance over every step of `diffusion` (the paper's, T = 1000).

    `steps` is ignored (all of the process's steps are taken). `start` = (x_t (B, D) array, t) begins
    the reverse process at step t from x_t instead of at T - 1 from noise.
    """
    x, first = (_normal(rng, tuple(shape)), diffusion.num_timesteps - 1) if start is None else start
    for step in tqdm(range(int(first), -1, -1), disable=not progress, desc="sampling", leave=False):
        t, eps, v = _call(denoise, diffusion, x, step, model_kwargs)
        out = diffusion.p_mean_variance(eps, v, x, t, clamp_variance=True, clip=clip)
        x = out["mean"]
        if step > 0:
            x = x + np.exp(0.5 * out["log_variance"]) * _normal(rng, tuple(shape))
    return x


def respaced(denoise, diffusion: GaussianDiffusion, shape, rng: np.random.Generator, steps=100, progress=False,
             clip=None, model_kwargs=None):
    """Ancestral sampling with the learned variance on the process respaced to `steps` steps."""
    return ancestral(denoise, respace(diffusion, int(steps)), shape, rng, progress=progress, clip=clip,
                     model_kwargs=model_kwargs)


def ddim(denoise, diffusion: GaussianDiffusion, shape, rng: np.random.Generator, steps=50, progress=False, clip=None,
         model_kwargs=None):
    """Deterministic DDIM (eta = 0) over `steps` respaced steps; only x_T is drawn from `rng`."""
    spaced = respace(diffusion, int(steps))
    x = _normal(rng, tuple(shape))
    for step in tqdm(range(spaced.num_timesteps - 1, -1, -1), disable=not progress, desc="sampling", leave=False):
        t, eps, _ = _call(denoise, spaced, x, step, model_kwargs)
        x0 = spaced.predict_x0(x, t, eps)
        if clip is not None:  # the noise that the clamped x_0 implies
            x0 = np.clip(x0, clip[0], clip[1])
            ac = float(spaced.alphas_cumprod[step])
            eps = (x - np.float32(np.sqrt(ac)) * x0) / np.float32(np.sqrt(1.0 - ac))
        ac_prev = float(spaced.alphas_cumprod_prev[step])
        x = np.float32(np.sqrt(ac_prev)) * x0 + np.float32(np.sqrt(1.0 - ac_prev)) * eps
    return x


SAMPLERS = {"ancestral": ancestral, "respaced": respaced, "ddim": ddim}


def get_sampler(name: str):
    """The sampler function called `name` (ancestral, respaced, ddim)."""
    if name not in SAMPLERS:
        raise ValueError(f"unknown sampler {name!r}: one of {', '.join(SAMPLERS)}")
    return SAMPLERS[name]
