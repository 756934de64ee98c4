"""Improved DDPM (Nichol & Dhariwal 2021) over flat latents: schedules, posterior, hybrid loss.

One object knows the process; the network knows nothing about diffusion. Respacing (`respace`)
builds a new process over a subset of the timesteps, whose `timestep_map` translates its steps
back to the timesteps the network was trained on. Samplers are plain functions (samplers.py).

Shapes: x is (B, ...) (the latents are (B, 784)); t is (B,) int64 in 0..num_timesteps-1.
Sampling runs on numpy arrays (so the onnxruntime path needs no torch), training on torch tensors:
the process's methods take either, and answer in the type of x.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    import torch

VLB_WEIGHT = 0.001  # lambda of L_hybrid = L_simple + lambda * L_vlb


def linear_betas(num_timesteps: int = 1000) -> np.ndarray:
    """The linear schedule of Ho et al., scaled to `num_timesteps` as in improved DDPM: (T,) float64."""
    scale = 1000.0 / num_timesteps
    return np.linspace(scale * 1e-4, scale * 0.02, num_timesteps, dtype=np.float64)


def normal_kl(mean1, logvar1, mean2, logvar2) -> torch.Tensor:
    """KL(N(mean1, e^logvar1) || N(mean2, e^logvar2)) elementwise, in nats (torch tensors)."""
    return 0.5 * (-1.0 + logvar2 - logvar1 + (logvar1 - logvar2).exp() + (mean1 - mean2) ** 2 * (-logvar2).exp())


def gaussian_nll(x, mean, logvar) -> torch.Tensor:
    """-log N(x; mean, e^logvar) elementwise, in nats (the continuous t = 0 likelihood; torch tensors)."""
    return 0.5 * (math.log(2.0 * math.pi) + logvar + (x - mean) ** 2 * (-logvar).exp())


def mean_flat(x: torch.Tensor) -> torch.Tensor:
    """Mean over all but the batch dimension: (B, ...) -> (B,)."""
    return x.reshape(len(x), -1).mean(dim=1)


class GaussianDiffusion:
    """The forward process q and the learned reverse process p of improved DDPM.

    Parameters
    ----------
    betas : (K,) float64 noise schedule.
    timestep_map : (K,) int64 network timesteps of the K steps (identity when None).
    """

    def __init__(self, betas: np.ndarray, timestep_map: np.ndarray | None = None):
        betas = np.asarray(betas, dtype=np.float64)
        if betas.ndim != 1 or not ((betas > 0) & (betas <= 1)).all():
            raise ValueError("betas must be a 1-D array in (0, 1]")
        self.betas = betas
        self.num_timesteps = len(betas)
        self.timestep_map = np.arange(len(betas)) if timestep_map is None else np.asarray(timestep_map, dtype=np.int64)
        alphas = 1.0 - betas
        self.alphas_cumprod = np.cumprod(alphas)
        self.alphas_cumprod_prev = np.append(1.0, self.alphas_cumprod[:-1])
        self.sqrt_alphas_cumprod = np.sqrt(self.alphas_cumprod)
        self.sqrt_one_minus_alphas_cumprod = np.sqrt(1.0 - self.alphas_cumprod)
        self.sqrt_recip_alphas_cumprod = np.sqrt(1.0 / self.alphas_cumprod)
        self.sqrt_recipm1_alphas_cumprod = np.sqrt(1.0 / self.alphas_cumprod - 1.0)
        self.posterior_variance = betas * (1.0 - self.alphas_cumprod_prev) / (1.0 - self.alphas_cumprod)
        # the posterior variance is 0 at t = 0: clip its log to the value at t = 1
        self.posterior_log_variance_clipped = np.log(np.append(self.posterior_variance[1], self.posterior_variance[1:]))
        self.posterior_mean_coef1 = betas * np.sqrt(self.alphas_cumprod_prev) / (1.0 - self.alphas_cumprod)
        self.posterior_mean_coef2 = (1.0 - self.alphas_cumprod_prev) * np.sqrt(alphas) / (1.0 - self.alphas_cumprod)

    @staticmethod
    def _at(arr: np.ndarray, t, x):
        """arr[t] as a (B, 1, ...) array or tensor (the type of x) broadcastable to x, in x's dtype."""
        if isinstance(x, np.ndarray):
            vals = arr[np.asarray(t)].astype(x.dtype)
        else:
            vals = x.new_tensor(arr[t.cpu().numpy()])
        return vals.reshape(len(t), *([1] * (x.ndim - 1)))

    def model_timesteps(self, t):
        """(B,) steps of this process -> (B,) int64 timesteps the network was trained on (t's type)."""
        if isinstance(t, np.ndarray):
            return self.timestep_map[t].astype(np.int64)
        return t.new_tensor(self.timestep_map[t.cpu().numpy()]).long()

    def q_sample(self, x0: torch.Tensor, t: torch.Tensor, noise: torch.Tensor) -> torch.Tensor:
        """Sample x_t ~ q(x_t | x_0): (B, ...) -> (B, ...)."""
        return self._at(self.sqrt_alphas_cumprod, t, x0) * x0 + self._at(self.sqrt_one_minus_alphas_cumprod, t, x0) * noise

    def q_posterior(self, x0: torch.Tensor, xt: torch.Tensor, t: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """Mean and clipped log variance of q(x_{t-1} | x_t, x_0), each (B, ...)."""
        mean = self._at(self.posterior_mean_coef1, t, xt) * x0 + self._at(self.posterior_mean_coef2, t, xt) * xt
        log_variance = self._at(self.posterior_log_variance_clipped, t, xt)
        if isinstance(xt, np.ndarray):
            return mean, np.broadcast_to(log_variance, xt.shape)
        return mean, log_variance.expand_as(xt)

    def predict_x0(self, xt: torch.Tensor, t: torch.Tensor, eps: torch.Tensor) -> torch.Tensor:
        """x_0 implied by x_t and the predicted noise: (B, ...)."""
        return self._at(self.sqrt_recip_alphas_cumprod, t, xt) * xt - self._at(self.sqrt_recipm1_alphas_cumprod, t, xt) * eps

    def p_mean_variance(self, eps: torch.Tensor, v: torch.Tensor, xt: torch.Tensor, t: torch.Tensor,
                        clamp_variance: bool = False, clip=None) -> dict:
        """The reverse step p(x_{t-1} | x_t) from the network outputs.

        Parameters
        ----------
        eps : (B, ...) predicted noise; v : (B, ...) variance interpolation in about [-1, 1];
        xt : (B, ...); t : (B,) steps of this process.
        clamp_variance : keep the variance between the posterior's and beta_t (v clamped to [-1, 1]).
            Training leaves v free, as improved DDPM does; samplers clamp, because v is hardly
            constrained near t = 0, where the two bounds almost coincide in the T-step process, and
            a respaced process, whose bounds lie far apart there, would turn a stray v into a huge
            variance.
        clip : (lo, hi) arrays: clamp the predicted x_0 to that box before the posterior mean (numpy).

        Returns
        -------
        dict with `mean`, `log_variance`, `pred_x0`, each (B, ...).
        """
        min_log = self._at(self.posterior_log_variance_clipped, t, xt)
        max_log = self._at(np.log(self.betas), t, xt)
        if clamp_variance:
            v = np.clip(v, -1.0, 1.0) if isinstance(v, np.ndarray) else v.clamp(-1.0, 1.0)
        frac = (v + 1.0) / 2.0
        log_variance = frac * max_log + (1.0 - frac) * min_log
        pred_x0 = self.predict_x0(xt, t, eps)
        if clip is not None:
            pred_x0 = np.clip(pred_x0, clip[0], clip[1])
        mean, _ = self.q_posterior(pred_x0, xt, t)
        return {"mean": mean, "log_variance": log_variance, "pred_x0": pred_x0}

    def vb_terms(self, eps, v, x0, xt, t) -> torch.Tensor:
        """The variational bound term L_t per sample, bits per dimension: (B,).

        KL(q(x_{t-1}|x_t,x_0) || p(x_{t-1}|x_t)) for t > 0, the continuous Gaussian
        negative log likelihood of x_0 under p(x_0|x_1) for t = 0.
        """
        true_mean, true_logvar = self.q_posterior(x0, xt, t)
        out = self.p_mean_variance(eps, v, xt, t)
        kl = mean_flat(normal_kl(true_mean, true_logvar, out["mean"], out["log_variance"])) / math.log(2.0)
        nll = mean_flat(gaussian_nll(x0, out["mean"], out["log_variance"])) / math.log(2.0)
        return nll.where(t == 0, kl)

    def training_losses(self, denoise, x0: torch.Tensor, t: torch.Tensor, noise: torch.Tensor,
                        min_snr_gamma: float | None = None, model_kwargs: dict | None = None) -> dict:
        """The hybrid loss L_simple + lambda L_vlb per sample, the mean stopped in the vlb term.

        Parameters
        ----------
        denoise : callable (x_t (B, ...), timesteps (B,) int64, **model_kwargs) -> (eps, v), each (B, ...).
        x0 : (B, ...) clean latents; t : (B,) steps; noise : (B, ...) standard normal.
        min_snr_gamma : weight L_simple by min(SNR_t, gamma) / SNR_t (min-SNR weighting, Hang et
            al. 2023), which lowers the weight of the low-noise steps; None: unweighted.
        model_kwargs : passed on to `denoise` (a condition: cond and mask, each (B, K)).

        Returns
        -------
        dict of (B,) tensors: `loss`, `mse`, `vb`.
        """
        xt = self.q_sample(x0, t, noise)
        eps, v = denoise(xt, self.model_timesteps(t), **(model_kwargs or {}))
        mse = mean_flat((noise - eps) ** 2)
        simple = mse
        if min_snr_gamma is not None:
            snr = self._at(self.alphas_cumprod / (1.0 - self.alphas_cumprod), t, mse)
            simple = mse * snr.clamp(max=min_snr_gamma) / snr
        # lambda * L_vlb = lambda * T * E_t[L_t]: the per-step term weighted by lambda * T
        vb = self.vb_terms(eps.detach(), v, x0, xt, t) * (VLB_WEIGHT * self.num_timesteps)
        return {"loss": simple + vb, "mse": mse, "vb": vb}


def spaced_timesteps(num_timesteps: int, steps: int) -> np.ndarray:
    """`steps` timesteps evenly spread over 0..num_timesteps-1, first and last included: (steps,) int64."""
    if not 1 <= steps <= num_timesteps:
        raise ValueError(f"steps must be in 1..{num_timesteps}, got {steps}")
    if steps == 1:
        return np.array([num_timesteps - 1], dtype=np.int64)
    return np.unique(np.round(np.linspace(0, num_timesteps - 1, steps)).astype(np.int64))


def respace(diffusion: GaussianDiffusion, steps: int) -> GaussianDiffusion:
    """The process restricted to `steps` of the timesteps (improved DDPM respacing).

    The new betas keep the cumulative alphas of the kept timesteps; `timestep_map` sends each new
    step to its original timestep, so the same network drives the respaced process.
    """
    if steps == diffusion.num_timesteps:
        return diffusion
    keep = spaced_timesteps(diffusion.num_timesteps, steps)
    ac = diffusion.alphas_cumprod[keep]
    betas = 1.0 - ac / np.append(1.0, ac[:-1])
    return GaussianDiffusion(betas, timestep_map=diffusion.timestep_map[keep])
