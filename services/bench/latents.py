"""`sandgen bench latents`: where a model's generated latents lose the training latents' spread.

Channel groups are read off the training latents: the half of the 784 channels with the larger
standard deviation are the active ones; among them the sparse channels (excess kurtosis above
SPARSE_KURTOSIS: rarely active, heavy-tailed), and the dense rest in thirds by standard deviation.
For each group, the median over its channels of std(generated) / std(training); and the median
distance of a latent from the training mean, generated over training.

Re-noising: training latents noised to step t* (q(x_t* | x_0)) and denoised by the model over the
remaining ancestral steps should come back with their spread; where they do not, the steps above t*
are where the spread is lost.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

SPARSE_KURTOSIS = 20.0


def channel_groups(z_ref: np.ndarray) -> dict[str, np.ndarray]:
    """Channel indices per group (dense_top, dense_mid, dense_low, sparse) of training latents (N, 784)."""
    from scipy.stats import kurtosis

    std = z_ref.std(axis=0)
    active = np.argsort(std)[::-1][: z_ref.shape[1] // 2]
    kurt = kurtosis(z_ref[:, active], axis=0)
    sparse, dense = active[kurt > SPARSE_KURTOSIS], active[kurt <= SPARSE_KURTOSIS]
    thirds = np.array_split(dense[np.argsort(std[dense])[::-1]], 3)
    return {"dense_top": thirds[0], "dense_mid": thirds[1], "dense_low": thirds[2], "sparse": sparse}


def spread_ratios(z_gen: np.ndarray, z_ref: np.ndarray, groups: dict[str, np.ndarray]) -> dict:
    """Per group the median spread ratio (generated / training), and the distance-to-mean ratio."""
    ref_std, gen_std = z_ref.std(axis=0), z_gen.std(axis=0)
    mean = z_ref.mean(axis=0)
    out = {name: {"channels": int(len(idx)), "reference_std_median": float(np.median(ref_std[idx])) if len(idx) else None,
                  "spread_ratio_median": float(np.median(gen_std[idx] / ref_std[idx])) if len(idx) else None}
           for name, idx in groups.items()}
    dist = lambda z: float(np.median(np.linalg.norm(z - mean, axis=1)))  # noqa: E731
    out["distance_to_mean_ratio"] = dist(z_gen) / dist(z_ref)
    return out


def renoised(sampler, x0: np.ndarray, t_star: int, rng: np.random.Generator, batch_size: int = 256) -> np.ndarray:
    """Normalised latents x0 (N, 784) noised to step t_star and denoised back to x_0 by the model."""
    from sandgen.model.samplers import ancestral

    out = []
    for i in range(0, len(x0), batch_size):
        x = x0[i : i + batch_size].astype(np.float32)
        t = np.full((len(x),), int(t_star), dtype=np.int64)
        xt = sampler.diffusion.q_sample(x, t, rng.standard_normal(x.shape).astype(np.float32))
        out.append(ancestral(sampler.denoise, sampler.diffusion, x.shape, rng, start=(xt, t_star), clip=sampler.clip))
    return np.concatenate(out)


def bench_latents(model_dir: Path | None, reference_dir: Path, n: int = 768, seed: int = 5,
                  t_stars: tuple[int, ...] = (250, 500, 750, 999), n_renoise: int = 512, backend: str = "onnx",
                  threads: int | None = None, progress: bool = False) -> dict:
    """Spread of generated and re-noised latents against the training latents, by channel group.

    Parameters
    ----------
    reference_dir : the model's training grains; n, seed : generated latents (the model's default
    sampler); t_stars : re-noising steps; n_renoise : training latents re-noised per step.
    """
    from sandgen.data.folder import load_points
    from sandgen.model.encoding import encode_grains
    from sandgen.runtime.sampler import load_sampler

    sampler = load_sampler(model_dir, backend=backend, threads=threads)
    z_ref = encode_grains(sampler.model_dir, load_points(reference_dir))
    groups = channel_groups(z_ref)
    z_gen = sampler.sample_latents(n, np.random.default_rng(seed), progress=progress)
    std, mean = sampler.latent_std, sampler.latent_mean
    rng = np.random.default_rng(seed + 1)
    pick = rng.choice(len(z_ref), size=min(n_renoise, len(z_ref)), replace=False)
    x0 = (z_ref[pick] - mean) / std
    back = {}
    for t_star in t_stars:
        if not 0 < int(t_star) < sampler.diffusion.num_timesteps:
            raise ValueError(f"re-noising steps must lie in 1..{sampler.diffusion.num_timesteps - 1}, got {t_star}")
        z_back = renoised(sampler, x0, int(t_star), rng) * std + mean
        back[str(int(t_star))] = spread_ratios(z_back, z_ref[pick], groups)
    return {"model_version": sampler.model_version, "reference_dir": str(reference_dir), "generated": n,
            "seed": seed, "sampler": sampler.default_sampler, "steps": sampler.default_steps,
            "sparse_kurtosis": SPARSE_KURTOSIS, "generated_spread": spread_ratios(z_gen, z_ref, groups),
            "renoised": {"latents": int(len(pick)), "by_step": back}}
