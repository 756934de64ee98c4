"""The trained autoencoder of a model directory, and the latents it gives grains."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch
from torch import nn

from sandgen.data import preprocess
from sandgen.model.autoencoder import build_autoencoder
from sandgen.model.card import autoencoder_kind, load_weights, read_card


def load_autoencoder(model_dir: Path) -> nn.Module:
    """The trained autoencoder of a model directory (float32, eval mode)."""
    card = read_card(model_dir)
    n = card.get("n_points")
    if n is None:
        raise FileNotFoundError(f"{model_dir} has no trained autoencoder (train it first)")
    kind = autoencoder_kind(card)
    channels = 3 + np.load(Path(model_dir) / "node2vec.npy").shape[1] if kind == "point" else None
    return load_weights(build_autoencoder(card.get("autoencoder") or {}, n, channels), Path(model_dir) / "autoencoder.pt")


@torch.no_grad()
def encode_grains(model_dir: Path, points_mm: np.ndarray, batch_size: int = 256) -> np.ndarray:
    """Latents of grains with the model's autoencoder (and, for the point kind, its node2vec features).

    Parameters
    ----------
    points_mm : (N, n, 3) grains in mm (vertex i along template direction i).

    Returns
    -------
    (N, 784) float32 latents (not normalised).
    """
    card = read_card(model_dir)
    ae = load_autoencoder(model_dir)
    x = preprocess.normalise(points_mm, card["scale_mm"])
    if autoencoder_kind(card) == "point":
        x = preprocess.model_inputs(x, np.load(Path(model_dir) / "node2vec.npy"))
    return np.concatenate([ae.encode(torch.from_numpy(x[i : i + batch_size])).numpy() for i in range(0, len(x), batch_size)])
