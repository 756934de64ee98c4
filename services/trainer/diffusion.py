"""Training of the latent denoiser with the improved-DDPM hybrid loss, EMA, resumable."""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch
from tqdm.auto import tqdm

from sandgen.data import preprocess
from sandgen.data.folder import load_points
from sandgen.model.card import drawn_channels, read_card, save_weights, update_card
from sandgen.model.condition import (DESCRIPTORS, FEATURES, N_GROUPS, ConditionSpace, descriptor_values,
                                     feature_mask, features)
from sandgen.model.denoisers import build_denoiser, n_parameters
from sandgen.model.encoding import encode_grains
from sandgen.model.diffusion import GaussianDiffusion, linear_betas
from sandgen.model.presets import get_preset
from services.trainer.common import EMA, load_checkpoint, model_version, save_checkpoint, set_threads

CHECKPOINT = "diffusion_ckpt.pt"
LATENT_MEAN = "latent_mean.npy"  # (784,) float32 per-channel mean of the training latents
LATENT_STD = "latent_std.npy"  # (784,) float32 per-channel scale (latent_scale "channel")
LATENT_CLIP = "latent_clip.npy"  # (2, 784) float32 per-channel min and max of the scaled training latents
CONDITION_REFERENCE = "condition_reference.npy"  # (N, 5) float64 raw descriptors of the training grains
BAND_LIBRARY = "band_library.npy"  # (N, rank + 1) float32 training latents whose band directions `neighbour` draws
#: How a radial latent's fine-band direction is made: diffused with the rest, drawn isotropic at
#: sampling time, or taken from a training grain near the sampled coarse form (sandgen.runtime.sampler).
BAND_DIRECTIONS = ("diffused", "drawn", "neighbour")
#: Per-channel scales below this fraction of the largest are raised to it ("channel" scaling).
CHANNEL_FLOOR = 1e-3


def latent_scaling(z: np.ndarray, kind: str) -> tuple[np.ndarray, float | np.ndarray]:
    """The per-channel mean and the scale of the training latents z (N, 784).

    `scalar`: one scale for all channels. The paper's latents need it: their channel means spread far
    more than the grains vary within a channel, and a per-channel scale amplifies channels of tiny
    variance through a decoder that does not attenuate them (tried: more under-dispersed, not less).
    `channel`: one scale per channel, floored at CHANNEL_FLOOR of the largest. For the radial
    autoencoder, whose axes are orthonormal: a channel's error comes back scaled by its own spread,
    while one scalar would leave the size axis far above the others and mostly un-noised at t = T.
    """
    mean = z.mean(axis=0).astype(np.float32)
    if kind == "scalar":
        return mean, float((z - mean).std())
    if kind == "channel":
        std = z.std(axis=0)
        return mean, np.maximum(std, CHANNEL_FLOOR * std.max()).astype(np.float32)
    raise ValueError(f"unknown latent_scale {kind!r} (scalar or channel)")


def modelled_channels(card: dict, drawn: slice | None, denoiser: dict) -> dict:
    """{"channels": c} for an MLP denoiser over a radial latent: the channels before the drawn fine-band
    direction, else the rank's (the rest are constant); {} otherwise (the MLP reads every channel)."""
    block = card.get("autoencoder") or {}
    if denoiser.get("kind") != "mlp" or block.get("kind") != "radial":
        return {}
    return {"channels": drawn.start if drawn is not None else block["rank"] + (block.get("band_start") is not None)}


def training_conditions(data_dir: Path) -> tuple[ConditionSpace, np.ndarray]:
    """The condition space of the training grains and their features (N, 7), normalised: their measured
    D, C, F, E and convexity from the folder's manifest, their orientation tensors from their meshes
    (in the order load_points reads the grains)."""
    from sandgen.data.folder import read_grain_folder
    from sandgen.geometry.metrics import orientation_tensor

    folder = read_grain_folder(data_dir)
    lacking = [k for k in DESCRIPTORS if any(r.get(k) in (None, "") for r in folder.manifest)]
    if lacking:
        raise ValueError(f"{data_dir}'s manifest lacks {', '.join(lacking)} for some grains: a conditional "
                         "denoiser needs every training grain measured (re-measure the folder)")
    values = descriptor_values(folder.manifest)
    tensors = np.stack([orientation_tensor(v, f) for v, f in folder.meshes])
    space = ConditionSpace.fit(values, tensors)
    return space, space.normalise(features(values, tensors))


def condition_masks(rng: np.random.Generator, batch: int, drop_each: float, drop_all: float) -> np.ndarray:
    """(batch, 7) float32 training masks of the features: each group of descriptors (size, shape,
    convexity) dropped with probability drop_each, and all at once with probability drop_all
    (classifier-free guidance's unconditional rows)."""
    keep = rng.random((batch, N_GROUPS)) >= drop_each
    keep &= (rng.random(batch) >= drop_all)[:, None]
    return feature_mask(keep)


def training_d_range(data_dir: Path) -> list[float] | None:
    """[min, max] of the training grains' D (mm) from the folder's manifest (None if it has no D)."""
    from sandgen.data.folder import read_manifest

    _, rows = read_manifest(data_dir)
    d = [float(r["D"]) for r in rows if r.get("D") not in (None, "")]
    return [min(d), max(d)] if d else None


def learning_rate(base: float, step: int, steps: int, schedule: str) -> float:
    """The learning rate at `step` of `steps`: `constant`, or `cosine` (half a cosine from base to 0)."""
    if schedule == "constant":
        return base
    if schedule == "cosine":
        return 0.5 * base * (1.0 + math.cos(math.pi * min(step, steps) / steps))
    raise ValueError(f"unknown lr_schedule {schedule!r} (constant or cosine)")


@dataclass
class Schedule:
    """The resolved training settings of one run (the preset's, with the caller's overrides)."""

    steps: int
    batch_size: int
    lr: float
    lr_schedule: str
    weights: str
    min_snr_gamma: float | None
    ema: float
    seed: int
    checkpoint_every: int


@dataclass
class Latents:
    """The training latents, scaled: x0 (N, 784) and how they were made (written to the model directory)."""

    x0: torch.Tensor
    drawn: slice | None
    band_direction: str
    latent_scale: str
    latent_std: float | np.ndarray
    clip: bool


def resolve_schedule(dcfg: dict, steps, batch_size, lr, weights, min_snr_gamma, seed, checkpoint_every) -> Schedule:
    """The run's settings; an unknown learning-rate schedule or weights choice fails here, before any work."""
    schedule = Schedule(steps=steps or dcfg["steps"], batch_size=batch_size or dcfg["batch_size"], lr=lr or dcfg["lr"],
                        lr_schedule=dcfg.get("lr_schedule", "constant"), weights=weights or dcfg.get("weights", "ema"),
                        min_snr_gamma=dcfg.get("min_snr_gamma") if min_snr_gamma is None else (min_snr_gamma or None),
                        ema=dcfg["ema"], seed=seed, checkpoint_every=checkpoint_every)
    learning_rate(schedule.lr, 0, schedule.steps, schedule.lr_schedule)
    if schedule.weights not in ("ema", "raw"):
        raise ValueError(f"unknown weights {schedule.weights!r} (ema or raw)")
    return schedule


def trained_autoencoder(model_dir: Path, data_dir: Path) -> tuple[dict, np.ndarray]:
    """The card of a model directory whose autoencoder was trained on data_dir, and its grains (N, n, 3) mm."""
    card = read_card(model_dir)
    if "n_points" not in card:
        raise FileNotFoundError(f"{model_dir} has no trained autoencoder (train it first)")
    points = load_points(data_dir)
    if card.get("dataset_hash") != preprocess.dataset_hash(points):
        raise ValueError(f"{data_dir} is not the data set the autoencoder of {model_dir} was trained on")
    return card, points


def training_latents(model_dir: Path, card: dict, points: np.ndarray, dcfg: dict, band_direction: str | None,
                     latent_scale: str | None) -> Latents:
    """Encode the grains, zero a band direction that sampling makes, scale per the preset; write the
    scaling files (and, for `neighbour`, the training latents the directions come from)."""
    z = encode_grains(model_dir, points)
    band_direction = band_direction or dcfg.get("band_direction", "diffused")
    if band_direction not in BAND_DIRECTIONS:
        raise ValueError(f"unknown band_direction {band_direction!r} ({', '.join(BAND_DIRECTIONS)})")
    drawn = drawn_channels(card) if band_direction != "diffused" else None
    if drawn is None:
        band_direction = "diffused"  # a latent without a fine band
    else:
        if band_direction == "neighbour":
            np.save(model_dir / BAND_LIBRARY, z[:, : drawn.stop].astype(np.float32))
        z[:, drawn] = 0.0  # the band's direction is made at sampling time, not diffused
    latent_scale = latent_scale or dcfg.get("latent_scale", "scalar")
    latent_mean, latent_std = latent_scaling(z, latent_scale)
    np.save(model_dir / LATENT_MEAN, latent_mean)
    if isinstance(latent_std, np.ndarray):
        np.save(model_dir / LATENT_STD, latent_std)
    x0 = (z - latent_mean) / latent_std
    clip = dcfg.get("clip") == "training_range"
    if clip:
        np.save(model_dir / LATENT_CLIP, np.stack([x0.min(0), x0.max(0)]).astype(np.float32))
    return Latents(torch.from_numpy(x0), drawn, band_direction, latent_scale, latent_std, clip)


def training_condition(model_dir: Path, data_dir: Path, dcfg: dict, preset: str, conditional: bool | None,
                       drop_each: float | None, drop_all: float | None):
    """The condition settings (drop rates, guidance) and the training grains' condition space and
    normalised features (N, 7), or (None, None, None) for an unconditional run; writes the reference."""
    condition = dcfg.get("condition") if conditional is not False else None
    if conditional and not condition:
        raise ValueError(f"preset {preset!r} has no condition settings")
    if not condition:
        return None, None, None
    condition = {**condition, **{k: v for k, v in (("drop_each", drop_each), ("drop_all", drop_all)) if v is not None}}
    if not all(0.0 <= condition[k] < 1.0 for k in ("drop_each", "drop_all")):
        raise ValueError("drop rates must lie in [0, 1)")
    space, features_all = training_conditions(data_dir)
    np.save(model_dir / CONDITION_REFERENCE, space.reference)
    return condition, space, torch.from_numpy(features_all)


def denoiser_config(cfg: dict, card: dict, drawn: slice | None, conditional: bool, channels: int | None) -> dict:
    """The denoiser block of the card: the preset's, over the modelled channels, with the condition's width."""
    out = {**cfg["denoiser"], **modelled_channels(card, drawn, cfg["denoiser"])}
    out["condition"] = len(FEATURES) if conditional else 0  # replaces a retrained card's
    if channels is not None and out.get("kind") == "mlp":
        out["channels"] = channels
    return out


def run_steps(net: torch.nn.Module, diffusion: GaussianDiffusion, x0_all: torch.Tensor, cond_all, condition,
              schedule: Schedule, run_dir: Path, resume: bool, max_minutes: float | None, progress: bool):
    """The training loop, checkpointed every schedule.checkpoint_every steps and resumed from the last one.

    Returns
    -------
    (ema, steps done, history, wall seconds)
    """
    opt = torch.optim.Adam(net.parameters(), lr=schedule.lr)
    ema = EMA(net, schedule.ema)
    step, history, wall = 0, [], 0.0
    ckpt = load_checkpoint(run_dir / CHECKPOINT) if resume else None
    if ckpt is not None:
        net.load_state_dict(ckpt["model"])
        opt.load_state_dict(ckpt["optimizer"])
        ema.shadow = ckpt["ema"]
        step, history, wall = ckpt["step"], ckpt["history"], ckpt["wall_s"]

    started = time.perf_counter() - wall
    deadline = None if max_minutes is None else time.perf_counter() + 60 * max_minutes  # this invocation's budget
    bar = tqdm(total=schedule.steps, initial=step, desc="diffusion", disable=not progress)
    window = []
    net.train()
    while step < schedule.steps:
        rng = np.random.default_rng([schedule.seed, step])
        idx = torch.from_numpy(rng.integers(0, len(x0_all), schedule.batch_size))
        t = torch.from_numpy(rng.integers(0, diffusion.num_timesteps, schedule.batch_size))
        noise = torch.from_numpy(rng.standard_normal((schedule.batch_size, x0_all.shape[1])).astype(np.float32))
        kwargs = None
        if condition:
            mask = condition_masks(rng, schedule.batch_size, condition["drop_each"], condition["drop_all"])
            kwargs = {"cond": cond_all[idx], "mask": torch.from_numpy(mask)}
        losses = diffusion.training_losses(net, x0_all[idx], t, noise, min_snr_gamma=schedule.min_snr_gamma,
                                           model_kwargs=kwargs)
        loss = losses["loss"].mean()
        for group in opt.param_groups:
            group["lr"] = learning_rate(schedule.lr, step, schedule.steps, schedule.lr_schedule)
        opt.zero_grad()
        loss.backward()
        opt.step()
        ema.update(net, step)
        step += 1
        bar.update(1)
        window.append((loss.item(), losses["mse"].mean().item(), losses["vb"].mean().item()))
        if step % schedule.checkpoint_every == 0 or step == schedule.steps:
            wall = time.perf_counter() - started
            mean = np.mean(window, axis=0)
            window = []
            history.append({"step": step, "loss": float(mean[0]), "mse": float(mean[1]), "vb": float(mean[2]), "wall_s": round(wall, 1)})
            bar.set_postfix(loss=f"{mean[0]:.4f}", mse=f"{mean[1]:.4f}")
            save_checkpoint(run_dir / CHECKPOINT, {"model": net.state_dict(), "optimizer": opt.state_dict(),
                                                   "ema": ema.shadow, "step": step, "history": history, "wall_s": wall})
            with open(run_dir / "diffusion.log", "a") as log:
                log.write(f"{history[-1]}\n")
            if deadline is not None and time.perf_counter() > deadline:
                break
    bar.close()
    return ema, step, history, time.perf_counter() - started


def train_diffusion(
    data_dir: Path,
    model_dir: Path,
    preset: str = "cpu",
    run_dir: Path | None = None,
    steps: int | None = None,
    batch_size: int | None = None,
    lr: float | None = None,
    latent_scale: str | None = None,
    min_snr_gamma: float | None = None,
    band_direction: str | None = None,
    denoiser_channels: int | None = None,
    weights: str | None = None,
    conditional: bool | None = None,
    drop_each: float | None = None,
    drop_all: float | None = None,
    max_minutes: float | None = None,
    threads: int = 1,
    seed: int = 0,
    resume: bool = True,
    checkpoint_every: int = 250,
    progress: bool = True,
) -> dict:
    """Train the denoiser on the latents of the original (unaugmented) grains; write denoiser.pt (the
    EMA weights, or the raw ones where the preset's `weights` says `raw`).

    Parameters
    ----------
    data_dir : the grain folder the autoencoder was trained on (its hash is checked).
    model_dir : model directory holding the trained autoencoder; run_dir : checkpoints (runs/<name>).
    steps, batch_size, lr, latent_scale, min_snr_gamma, band_direction : override the preset's
    (latent_scale: see latent_scaling; min_snr_gamma: GaussianDiffusion.training_losses;
    band_direction: `drawn` or `diffused`, for a radial latent with a fine band; min_snr_gamma 0: none);
    denoiser_channels : the channels an MLP denoiser reads (default: the modelled ones); weights : `ema`
    or `raw`, the weights written to denoiser.pt; conditional : train with the preset's condition (None:
    as the preset says; False: unconditional); drop_each, drop_all : override its drop rates; max_minutes : stop at the first checkpoint past this many minutes of this call.
    threads, seed, resume, checkpoint_every : run settings.

    Returns
    -------
    The card's training.diffusion block.
    """
    set_threads(threads)
    cfg = get_preset(preset)
    dcfg = cfg["diffusion"]
    schedule = resolve_schedule(dcfg, steps, batch_size, lr, weights, min_snr_gamma, seed, checkpoint_every)
    model_dir, run_dir = Path(model_dir), Path(run_dir or Path("runs") / Path(model_dir).name)
    card, points = trained_autoencoder(model_dir, data_dir)
    latents = training_latents(model_dir, card, points, dcfg, band_direction, latent_scale)
    condition, space, cond_all = training_condition(model_dir, data_dir, dcfg, preset, conditional, drop_each, drop_all)

    diffusion = GaussianDiffusion(linear_betas(dcfg["timesteps"]))
    torch.manual_seed(seed)
    denoiser_cfg = denoiser_config(cfg, card, latents.drawn, condition is not None, denoiser_channels)
    net = build_denoiser(denoiser_cfg)
    ema, step, history, wall = run_steps(net, diffusion, latents.x0, cond_all, condition, schedule, run_dir, resume,
                                         max_minutes, progress)
    if schedule.weights == "ema":
        ema.copy_to(net)
    save_weights(net, model_dir / "denoiser.pt", half=True)
    block = {"steps": step, "batch_size": schedule.batch_size, "lr": schedule.lr, "lr_schedule": schedule.lr_schedule,
             "latent_scale": latents.latent_scale, "min_snr_gamma": schedule.min_snr_gamma, "ema": schedule.ema,
             "weights": schedule.weights, "wall_s": round(wall, 1), "threads": threads, "grains": len(points),
             "parameters": n_parameters(net), "final_loss": history[-1]["loss"] if history else None,
             "final_mse": history[-1]["mse"] if history else None}
    write_card(model_dir, data_dir, preset, cfg, card, latents, denoiser_cfg, condition, space, block)
    return block


def write_card(model_dir: Path, data_dir: Path, preset: str, cfg: dict, card: dict, latents: Latents,
               denoiser_cfg: dict, condition: dict | None, space, block: dict) -> None:
    """The card's denoiser, diffusion, training, condition and (first time) sampling blocks."""
    dcfg = cfg["diffusion"]
    version = model_version(preset, card["dataset_hash"], [model_dir / "autoencoder.pt", model_dir / "denoiser.pt"])
    per_channel = isinstance(latents.latent_std, np.ndarray)
    update_card(model_dir, version=version, preset=preset,
                latent_mean=LATENT_MEAN, latent_std=LATENT_STD if per_channel else latents.latent_std,
                latent_clip=LATENT_CLIP if latents.clip else None, d_range_mm=training_d_range(data_dir),
                denoiser=denoiser_cfg,
                diffusion={"timesteps": dcfg["timesteps"], "schedule": "linear", "objective": "eps + learned variance v, hybrid loss (lambda 0.001)",
                           "band_direction": latents.band_direction},
                band_library=BAND_LIBRARY if latents.band_direction == "neighbour" else None,
                training={"data": str(data_dir), "diffusion": block},
                condition=({"descriptors": list(DESCRIPTORS), "features": list(FEATURES), "mean": space.mean.tolist(), "std": space.std.tolist(),
                            "reference": CONDITION_REFERENCE, "drop_each": condition["drop_each"],
                            "drop_all": condition["drop_all"], "guidance": condition["guidance"]}
                           if condition else None),
                **({} if "sampling" in card else {"sampling": cfg["sampling"]}))
