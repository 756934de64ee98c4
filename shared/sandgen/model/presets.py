"""Training presets: `paper` (the paper's settings, GPU), `cpu` (trains on two CPU cores), `tiny` (tests).

`paper` and `tiny` train the paper's point-cloud autoencoder; `cpu` fits the radial autoencoder of
grains in template order (sandgen.model.autoencoder), scales its latents per channel, diffuses the
coarse form and the fine band's amplitude, and takes the band's direction from a training grain near
the sampled coarse form (`band_direction: neighbour`), so that whatever fine structure a sand has
(facets, edges, pits, isotropic roughness) is a real grain's. `cpu` and
`tiny` train a conditional denoiser (`condition`: the drop rates of classifier-free guidance and the
guidance scale of targeted generation); `cpu`'s default sampler draws every descriptor from the
training grains and gives it (sandgen.runtime.pipeline.UNCONDITIONAL_MODES).

Each preset gives the autoencoder schedule, the denoiser config (stored in model.json), the
diffusion training schedule and the initial sampling defaults (`sandgen bench sampling
--write-card` replaces them with the K chosen from the measured curve).
"""

from __future__ import annotations

import copy

PRESETS = {
    "paper": {
        "autoencoder": {"epochs": 1000, "batch_size": 16, "lr": 1e-3, "loss": "chamfer"},
        "denoiser": {"kind": "unet", "base": 32, "mults": [1, 2, 4, 8], "attention": [32, 16, 8], "time_dim": 128},
        "diffusion": {"steps": 100_000, "batch_size": 128, "lr": 1e-4, "ema": 0.9999, "timesteps": 1000},
        "sampling": {"default_sampler": "ancestral", "default_steps": 1000},
    },
    "cpu": {
        "autoencoder": {"kind": "radial", "band_start": 36},
        "denoiser": {"kind": "mlp", "hidden": 640, "blocks": 3, "time_dim": 128},
        "diffusion": {"steps": 5_000, "batch_size": 128, "lr": 1e-3, "lr_schedule": "cosine", "ema": 0.999, "timesteps": 1000,
                      "latent_scale": "channel", "band_direction": "neighbour", "min_snr_gamma": 5.0, "clip": "training_range",
                      "condition": {"drop_each": 0.3, "drop_all": 0.15, "guidance": 2.0}},
        "sampling": {"default_sampler": "ddim", "default_steps": 250, "keep_d_range": True,
                     "unconditional": "drawn_descriptors"},
    },
    "tiny": {
        "autoencoder": {"epochs": 2, "batch_size": 16, "lr": 1e-3, "loss": "chamfer"},
        "denoiser": {"kind": "mlp", "hidden": 64, "blocks": 1, "time_dim": 32},
        "diffusion": {"steps": 30, "batch_size": 16, "lr": 1e-3, "ema": 0.9, "timesteps": 1000,
                      "condition": {"drop_each": 0.5, "drop_all": 0.15, "guidance": 1.0}},
        "sampling": {"default_sampler": "ddim", "default_steps": 10},
    },
}


def get_preset(name: str) -> dict:
    """A deep copy of preset `name` (paper, cpu, tiny)."""
    if name not in PRESETS:
        raise ValueError(f"unknown preset {name!r}: one of {', '.join(PRESETS)}")
    return copy.deepcopy(PRESETS[name])
