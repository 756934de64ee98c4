"""Training of the point-cloud autoencoder (Adam, ReduceLROnPlateau), resumable.

The loss is the preset's `loss`: `chamfer` (the paper's), `vertex` (mean squared distance of vertex i
to target vertex i: every grain is in template order, so the targets are ordered point sets) or
`vertex+chamfer` (their sum). A decoder trained with a per-vertex term is ordered on the template:
its card says `meshing: template` and its clouds are meshed with the template's triangles.
"""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
import torch
from tqdm.auto import tqdm

from sandgen.data import node2vec, preprocess
from sandgen.data.folder import load_points
from sandgen.geometry.template import sphere_template
from sandgen.model.autoencoder import PointAutoencoder
from sandgen.model.card import save_weights, update_card
from sandgen.model.chamfer import chamfer
from sandgen.model.presets import get_preset
from services.trainer.common import load_checkpoint, save_checkpoint, set_threads

CHECKPOINT = "autoencoder_ckpt.pt"


def prepare(points_mm: np.ndarray, features: np.ndarray, scale_mm: float, seed: int, train_fraction: float = 0.8):
    """Normalised, rotation-augmented inputs and targets, the grains split 80/20.

    The split is by grain, before the augmentation: no rotated copy of a validation grain is trained on.

    Parameters
    ----------
    points_mm : (N, n, 3) grains in mm; features : (n, 8) node2vec features; scale_mm : global scale.

    Returns
    -------
    dict with `train_x` (Nt, 11, n), `train_y` (Nt, n, 3), `val_x`, `val_y` (float32 tensors) and
    `train_grains`, `val_grains` (indices into points_mm).
    """
    rng = np.random.default_rng(seed)
    train_grains, val_grains = preprocess.split_indices(len(points_mm), train_fraction, rng)
    out = {"train_grains": train_grains, "val_grains": val_grains}
    for name, grains in (("train", train_grains), ("val", val_grains)):
        clouds = preprocess.augment_rotations(preprocess.normalise(points_mm[grains], scale_mm), rng)
        out[f"{name}_x"] = torch.from_numpy(preprocess.model_inputs(clouds, features))
        out[f"{name}_y"] = torch.from_numpy(clouds)
    return out


LOSSES = ("chamfer", "vertex", "vertex+chamfer")


def reconstruction_loss(rec: torch.Tensor, tgt: torch.Tensor, kind: str) -> torch.Tensor:
    """Per-cloud loss (B,) of reconstructions (B, n, 3) against targets in the same vertex order."""
    if kind not in LOSSES:
        raise ValueError(f"unknown autoencoder loss {kind!r}: one of {', '.join(LOSSES)}")
    vertex = (rec - tgt).pow(2).sum(-1).mean(1) if "vertex" in kind else 0.0
    return vertex + (chamfer(rec, tgt) if "chamfer" in kind else 0.0)


@torch.no_grad()
def evaluate(model: PointAutoencoder, x: torch.Tensor, y: torch.Tensor, loss: str = "chamfer",
             batch_size: int = 128) -> dict:
    """Mean Chamfer distance and training loss (model units squared), mean size ratio (RMS radius,
    recon / input)."""
    model.eval()
    cd, value, ratio = [], [], []
    for i in range(0, len(x), batch_size):
        rec = model(x[i : i + batch_size])
        tgt = y[i : i + batch_size]
        cd.append(chamfer(rec, tgt))
        value.append(reconstruction_loss(rec, tgt, loss))
        rms = lambda p: (p - p.mean(1, keepdim=True)).pow(2).sum(-1).mean(1).sqrt()
        ratio.append(rms(rec) / rms(tgt))
    return {"chamfer": float(torch.cat(cd).mean()), "loss": float(torch.cat(value).mean()),
            "size_ratio": float(torch.cat(ratio).mean())}


@torch.no_grad()
def reconstruction_sizes(model, points_mm: np.ndarray, features: np.ndarray | None, scale_mm: float) -> dict:
    """How the reconstructions of the (unrotated) grains compare in size D with the grains (features:
    the point kind's node2vec features; None for the radial kind, which reads the points alone).

    Returns
    -------
    dict: `D_ratio_median` (median of D(reconstruction) / D(grain)) and `size_rel_diff`
    (reconstruction statistic / grain statistic - 1, per stats.size_stats key).
    """
    from sandgen.geometry.sphere import min_sphere_diameter
    from sandgen.geometry.stats import size_stats

    model.eval()
    x = preprocess.normalise(points_mm, scale_mm)
    x = torch.from_numpy(x if features is None else preprocess.model_inputs(x, features))
    rec = np.concatenate([model(x[i : i + 256]).numpy() for i in range(0, len(x), 256)]) * scale_mm
    d_rec = np.array([min_sphere_diameter(p) for p in rec])
    d_in = np.array([min_sphere_diameter(p) for p in points_mm])
    s_rec, s_in = size_stats(d_rec), size_stats(d_in)
    return {"D_ratio_median": float(np.median(d_rec / d_in)), "size_rel_diff": {k: s_rec[k] / s_in[k] - 1.0 for k in s_in}}


def train_autoencoder(
    data_dir: Path,
    model_dir: Path,
    preset: str = "cpu",
    run_dir: Path | None = None,
    epochs: int | None = None,
    batch_size: int | None = None,
    lr: float | None = None,
    loss: str | None = None,
    band_start: int | None = None,
    max_minutes: float | None = None,
    threads: int = 1,
    seed: int = 0,
    resume: bool = True,
    progress: bool = True,
) -> dict:
    """Train the autoencoder on a grain folder and write autoencoder.pt, node2vec.npy and the card.

    Parameters
    ----------
    data_dir : grain folder of the training grains (one vertex count, template connectivity).
    model_dir : model directory to write; run_dir : checkpoints and log (default runs/<model name>).
    epochs, batch_size, lr, loss : override the preset's (loss: one of LOSSES); band_start : the radial
    kind's (0: no fine band); max_minutes : stop after the epoch that ends past this many minutes of this call.
    threads : torch threads; seed : split, augmentation and shuffling; resume : continue a checkpoint.

    Returns
    -------
    The card's training.autoencoder block (epochs, wall time, train/validation Chamfer, size ratio).
    """
    set_threads(threads)
    cfg = get_preset(preset)["autoencoder"]
    if cfg.get("kind", "point") == "radial":
        band = cfg.get("band_start") if band_start is None else (band_start or None)  # 0: no fine band
        return _train_radial(data_dir, Path(model_dir), preset, seed, band)
    epochs = epochs or cfg["epochs"]
    batch_size = batch_size or cfg["batch_size"]
    lr = lr or cfg["lr"]
    loss_kind = loss or cfg.get("loss", "chamfer")
    reconstruction_loss(torch.zeros(1, 1, 3), torch.zeros(1, 1, 3), loss_kind)  # an unknown loss fails here
    model_dir, run_dir = Path(model_dir), Path(run_dir or Path("runs") / Path(model_dir).name)
    points = load_points(data_dir)
    ckpt = load_checkpoint(run_dir / CHECKPOINT) if resume else None
    feats = template_features(model_dir, points.shape[1], ckpt, seed)
    scale = preprocess.fit_scale(points)
    data = prepare(points, feats, scale, seed)
    torch.manual_seed(seed)
    model = PointAutoencoder(n_points=points.shape[1], in_channels=3 + feats.shape[1])
    best, history, wall = run_epochs(model, data, feats, epochs, batch_size, lr, loss_kind, ckpt, run_dir, seed,
                                     max_minutes, progress)
    model.load_state_dict(best["state"])
    save_weights(model, model_dir / "autoencoder.pt", half=False)
    block = point_block(model, data, points, feats, scale, loss_kind, best, history, wall, batch_size, lr, threads)
    # decoder size calibration: a Chamfer-trained decoder pulls extreme points in, so its grains
    # come out small in D by a factor measured here on the training split (and reported on the
    # validation split); sizes in mm are divided by it (C, F, E are scale-free and unaffected)
    size_correction = 1.0 / block["reconstruction"]["D_ratio_median"]
    update_card(model_dir, preset=preset, dataset_hash=preprocess.dataset_hash(points), scale_mm=scale,
                size_correction=size_correction, n_points=points.shape[1],
                meshing="ball_pivoting" if loss_kind == "chamfer" else "template", autoencoder={"kind": "point"},
                training={"data": str(data_dir), "grains": len(points), "autoencoder": block})
    return block


def template_features(model_dir: Path, n: int, ckpt: dict | None, seed: int) -> np.ndarray:
    """The node2vec features of the template (n, 8): a resumed encoder's own, else computed once per model."""
    if ckpt is not None and "node2vec" in ckpt:
        # a resumed encoder must see the features it was trained with (node2vec is random: a new
        # computation gives other axes), wherever the model directory is
        model_dir.mkdir(parents=True, exist_ok=True)
        np.save(model_dir / "node2vec.npy", ckpt["node2vec"])
        return ckpt["node2vec"]
    return node2vec.load_or_compute(model_dir / "node2vec.npy", sphere_template(n).faces, n, seed=seed)


def run_epochs(model: PointAutoencoder, data: dict, feats: np.ndarray, epochs: int, batch_size: int, lr: float,
               loss_kind: str, ckpt: dict | None, run_dir: Path, seed: int, max_minutes: float | None,
               progress: bool) -> tuple[dict, list, float]:
    """The training loop, one checkpoint per epoch, resumed from `ckpt`.

    Returns
    -------
    (best epoch's record with its weights under "state", history, wall seconds)
    """
    opt = torch.optim.Adam(model.parameters(), lr=lr)
    sched = torch.optim.lr_scheduler.ReduceLROnPlateau(opt, factor=0.99, patience=5)
    start_epoch, history, wall, best = 0, [], 0.0, None
    if ckpt is not None:
        model.load_state_dict(ckpt["model"])
        opt.load_state_dict(ckpt["optimizer"])
        sched.load_state_dict(ckpt["scheduler"])
        start_epoch, history, wall, best = ckpt["epoch"], ckpt["history"], ckpt["wall_s"], ckpt["best"]

    n_train = len(data["train_x"])
    started = time.perf_counter() - wall
    deadline = None if max_minutes is None else time.perf_counter() + 60 * max_minutes  # this invocation's budget
    bar = tqdm(range(start_epoch, epochs), initial=start_epoch, total=epochs, desc="autoencoder", disable=not progress)
    for epoch in bar:
        model.train()
        order = torch.from_numpy(np.random.default_rng([seed, epoch]).permutation(n_train))
        total = 0.0
        for i in range(0, n_train, batch_size):
            idx = order[i : i + batch_size]
            loss = reconstruction_loss(model(data["train_x"][idx]), data["train_y"][idx], loss_kind).mean()
            opt.zero_grad()
            loss.backward()
            opt.step()
            total += float(loss.detach()) * len(idx)
        val = evaluate(model, data["val_x"], data["val_y"], loss_kind)
        sched.step(val["loss"])
        record = {"epoch": epoch + 1, "train_loss": total / n_train, "val_loss": val["loss"],
                  "val_chamfer": val["chamfer"], "val_size_ratio": val["size_ratio"], "lr": opt.param_groups[0]["lr"]}
        history.append(record)
        if best is None or val["loss"] < best.get("val_loss", best["val_chamfer"]):
            best = {**record, "state": {k: v.clone() for k, v in model.state_dict().items()}}
        wall = time.perf_counter() - started
        save_checkpoint(run_dir / CHECKPOINT, {"model": model.state_dict(), "optimizer": opt.state_dict(),
                                               "scheduler": sched.state_dict(), "epoch": epoch + 1,
                                               "history": history, "wall_s": wall, "best": best, "node2vec": feats})
        bar.set_postfix(train=f"{record['train_loss']:.2e}", val=f"{val['loss']:.2e}", size=f"{val['size_ratio']:.3f}")
        with open(run_dir / "autoencoder.log", "a") as log:
            log.write(f"{record}\n")
        if deadline is not None and time.perf_counter() > deadline:
            break
    return best, history, wall


def point_block(model: PointAutoencoder, data: dict, points: np.ndarray, feats: np.ndarray, scale: float,
                loss_kind: str, best: dict, history: list, wall: float, batch_size: int, lr: float,
                threads: int) -> dict:
    """The card's training.autoencoder block of a trained point autoencoder: losses and sizes on both splits."""
    train_eval = evaluate(model, data["train_x"], data["train_y"], loss_kind)
    val_eval = evaluate(model, data["val_x"], data["val_y"], loss_kind)
    return {
        "epochs": history[-1]["epoch"], "best_epoch": best["epoch"], "batch_size": batch_size, "lr": lr,
        "loss": loss_kind, "train_loss": train_eval["loss"], "val_loss": val_eval["loss"],
        "wall_s": round(wall, 1), "threads": threads,
        "train_clouds": len(data["train_x"]), "val_clouds": len(data["val_x"]),
        "train_chamfer": train_eval["chamfer"], "val_chamfer": val_eval["chamfer"],
        "train_chamfer_mm2": train_eval["chamfer"] * scale**2, "val_chamfer_mm2": val_eval["chamfer"] * scale**2,
        "val_size_ratio": val_eval["size_ratio"],
        "split": "grains", "validation_grains": [int(i) for i in data["val_grains"]],
        "reconstruction": reconstruction_sizes(model, points[data["train_grains"]], feats, scale),
        "reconstruction_validation": reconstruction_sizes(model, points[data["val_grains"]], feats, scale),
    }


def _train_radial(data_dir: Path, model_dir: Path, preset: str, seed: int, band_start: int | None) -> dict:
    """The radial kind: fitted in closed form (seconds), card written as for the point kind."""
    from services.trainer.radial_autoencoder import train_radial_autoencoder

    points = load_points(data_dir)
    scale = preprocess.fit_scale(points)
    model_dir.mkdir(parents=True, exist_ok=True)
    block, model, train, val = train_radial_autoencoder(points, model_dir, scale, seed, band_start)
    block["reconstruction"] = reconstruction_sizes(model, points[train], None, scale)
    block["reconstruction_validation"] = reconstruction_sizes(model, points[val], None, scale)
    update_card(model_dir, preset=preset, dataset_hash=preprocess.dataset_hash(points), scale_mm=scale,
                size_correction=1.0 / block["reconstruction"]["D_ratio_median"], n_points=points.shape[1],
                meshing="template", autoencoder={"kind": "radial", "rank": model.rank, "band_start": model.band_start},
                training={"data": str(data_dir), "grains": len(points), "autoencoder": block})
    return block
