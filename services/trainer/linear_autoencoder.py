"""Fitting of the `linear` autoencoder: the principal axes of the training grains, in closed form.

Grains in template order are 1,800-vectors; the 784 leading axes of the training split keep all but
a sub-micrometre residue of the stand-in's grains (scripts/experiments/pca_dimensions.py), where the
paper's network passes everything through 64 hidden units. No augmentation: a rotated copy would
add orientation to the shape variance, and the generated grains come out in the training grains' frame.
"""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
import torch

from sandgen.data import preprocess
from sandgen.model.autoencoder import LATENT_DIM, LinearAutoencoder
from sandgen.model.card import save_weights
from sandgen.model.chamfer import chamfer


def fit_linear(points_mm: np.ndarray, scale_mm: float, seed: int, train_fraction: float = 0.8):
    """The linear autoencoder of the training split (80/20 by grain, as the point kind splits).

    Returns
    -------
    (model, train_grains, val_grains, variance_kept)
    """
    train, val = preprocess.split_indices(len(points_mm), train_fraction, np.random.default_rng(seed))
    x = preprocess.normalise(points_mm[train], scale_mm).astype(np.float64).reshape(len(train), -1)
    mean = x.mean(0)
    _, s, vt = np.linalg.svd(x - mean, full_matrices=False)
    k = min(LATENT_DIM, len(vt))
    model = LinearAutoencoder(n_points=points_mm.shape[1])
    model.mean.copy_(torch.from_numpy(mean.astype(np.float32)))
    model.components[:k] = torch.from_numpy(vt[:k].astype(np.float32))
    variance_kept = float((s[:k] ** 2).sum() / (s**2).sum()) if s.sum() > 0 else 1.0
    return model.eval(), train, val, variance_kept


@torch.no_grad()
def _errors(model: LinearAutoencoder, points: np.ndarray) -> dict:
    """RMS vertex error, Chamfer distance and RMS-radius ratio of the reconstructions (model units)."""
    x = torch.from_numpy(points)
    rec = model(x)
    rms = lambda p: (p - p.mean(1, keepdim=True)).pow(2).sum(-1).mean(1).sqrt()
    return {"rms": float((rec - x).pow(2).sum(-1).mean().sqrt()), "chamfer": float(chamfer(rec, x).mean()),
            "size_ratio": float((rms(rec) / rms(x)).mean())}


def train_linear_autoencoder(points_mm: np.ndarray, model_dir: Path, scale_mm: float, seed: int):
    """Fit and save autoencoder.pt.

    Returns
    -------
    (block, model, train_grains, val_grains): the card's training.autoencoder block without the
    reconstruction sizes, which the caller adds as for the point kind.
    """
    started = time.perf_counter()
    model, train, val, kept = fit_linear(points_mm, scale_mm, seed)
    save_weights(model, Path(model_dir) / "autoencoder.pt", half=False)
    tr = _errors(model, preprocess.normalise(points_mm[train], scale_mm))
    va = _errors(model, preprocess.normalise(points_mm[val], scale_mm))
    block = {
        "kind": "linear", "components": int((model.components.abs().sum(1) > 0).sum()), "variance_kept": kept,
        "wall_s": round(time.perf_counter() - started, 1),
        "train_rms_um": tr["rms"] * scale_mm * 1000, "val_rms_um": va["rms"] * scale_mm * 1000,
        "train_chamfer": tr["chamfer"], "val_chamfer": va["chamfer"],
        "train_chamfer_mm2": tr["chamfer"] * scale_mm**2, "val_chamfer_mm2": va["chamfer"] * scale_mm**2,
        "val_size_ratio": va["size_ratio"], "train_grains": len(train),
        "split": "grains", "validation_grains": [int(i) for i in val],
    }
    return block, model, train, val
