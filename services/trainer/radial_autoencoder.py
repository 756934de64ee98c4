"""Fitting of the `radial` autoencoder: the principal axes of the training grains' log-radii, in closed form.

A grain in template order is 600 radii along the template directions; the leading axes of their
logarithms on the training split keep the validation grains to float error (on the stand-in the
log-radii have rank 334 of 600: every axis is kept), where the paper's network passes everything through 64 hidden units
(scripts/experiments/pca_dimensions.py). No augmentation: a rotated copy is no longer on the template's
rays, and the generated grains come out in the training grains' frame.
"""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
import torch

from sandgen.data import preprocess
from sandgen.model.autoencoder import LATENT_DIM, RadialAutoencoder
from sandgen.model.card import save_weights
from sandgen.model.chamfer import chamfer


#: Singular values below this fraction of the largest are the fit's float residue, not axes.
RANK_TOLERANCE = 1e-6


@torch.no_grad()
def fit_radial(points_mm: np.ndarray, scale_mm: float, seed: int, band_start: int | None,
               train_fraction: float = 0.8):
    """The radial autoencoder of the training split (80/20 by grain, as the point kind splits).

    Returns
    -------
    (model, train_grains, val_grains, variance_kept)
    """
    train, val = preprocess.split_indices(len(points_mm), train_fraction, np.random.default_rng(seed))
    probe = RadialAutoencoder(n_points=points_mm.shape[1])
    logr = probe.log_radii(torch.from_numpy(preprocess.normalise(points_mm[train], scale_mm))).double().numpy()
    mean = logr.mean(0)
    _, s, vt = np.linalg.svd(logr - mean, full_matrices=False)
    rank = int(min((s > RANK_TOLERANCE * s[0]).sum(), LATENT_DIM - 1)) if s[0] > 0 else 1
    band = band_start if band_start is not None and band_start < rank else None
    model = RadialAutoencoder(n_points=points_mm.shape[1], rank=rank, band_start=band)
    model.mean.copy_(torch.from_numpy(mean.astype(np.float32)))
    model.components.copy_(torch.from_numpy(vt[:rank].astype(np.float32)))
    if band is not None:
        coeff = (logr - mean) @ vt[band:rank].T
        model.band_scale.copy_(torch.from_numpy(coeff.std(0).astype(np.float32)))
    variance_kept = float((s[:rank] ** 2).sum() / (s**2).sum()) if s[0] > 0 else 1.0
    return model.eval(), train, val, variance_kept


@torch.no_grad()
def _errors(model: RadialAutoencoder, points: np.ndarray) -> dict:
    """RMS vertex error, Chamfer distance and RMS-radius ratio of the reconstructions (model units);
    both sides are compared about their vertex centroids (the decoder puts the star centre at the origin)."""
    x = torch.from_numpy(points)
    rec = model(x)
    x, rec = x - x.mean(1, keepdim=True), rec - rec.mean(1, keepdim=True)
    rms = lambda p: p.pow(2).sum(-1).mean(1).sqrt()
    return {"rms": float((rec - x).pow(2).sum(-1).mean().sqrt()), "chamfer": float(chamfer(rec, x).mean()),
            "size_ratio": float((rms(rec) / rms(x)).mean())}


def train_radial_autoencoder(points_mm: np.ndarray, model_dir: Path, scale_mm: float, seed: int,
                             band_start: int | None):
    """Fit and save autoencoder.pt.

    Returns
    -------
    (block, model, train_grains, val_grains): the card's training.autoencoder block without the
    reconstruction sizes, which the caller adds as for the point kind.
    """
    started = time.perf_counter()
    model, train, val, kept = fit_radial(points_mm, scale_mm, seed, band_start)
    save_weights(model, Path(model_dir) / "autoencoder.pt", half=False)
    tr = _errors(model, preprocess.normalise(points_mm[train], scale_mm))
    va = _errors(model, preprocess.normalise(points_mm[val], scale_mm))
    block = {
        "kind": "radial", "rank": model.rank, "band_start": model.band_start, "variance_kept": kept,
        "wall_s": round(time.perf_counter() - started, 1),
        "train_rms_um": tr["rms"] * scale_mm * 1000, "val_rms_um": va["rms"] * scale_mm * 1000,
        "train_chamfer": tr["chamfer"], "val_chamfer": va["chamfer"],
        "train_chamfer_mm2": tr["chamfer"] * scale_mm**2, "val_chamfer_mm2": va["chamfer"] * scale_mm**2,
        "val_size_ratio": va["size_ratio"], "train_grains": len(train),
        "split": "grains", "validation_grains": [int(i) for i in val],
    }
    return block, model, train, val
