"""The autoencoders: 600-point grains <-> a 784 latent (28 x 28).

`point` is the paper's point-cloud network (600 x 11 inputs: points and node2vec features).
`linear` is the optimal linear autoencoder of grains in template order: the principal axes of the
training grains' 1,800-vectors (vertex i along template direction i), fitted in closed form.
"""

from __future__ import annotations

import torch
from torch import nn

LATENT_DIM = 784  # 28 x 28


class PointAutoencoder(nn.Module):
    """Encoder Conv1d 11->64, PReLU, Conv1d 64->784, PReLU, AdaptiveMaxPool1d(1);
    decoder Conv1d 784->64, PReLU, Conv1d 64->3n, reshaped to (n, 3).

    Parameters
    ----------
    n_points : points per cloud (600); in_channels : 3 + node2vec dims (11); hidden : 64.
    """

    def __init__(self, n_points: int = 600, in_channels: int = 11, hidden: int = 64, latent: int = LATENT_DIM):
        super().__init__()
        self.n_points = n_points
        self.encoder = nn.Sequential(
            nn.Conv1d(in_channels, hidden, 1),
            nn.PReLU(),
            nn.Conv1d(hidden, latent, 1),
            nn.PReLU(),
            nn.AdaptiveMaxPool1d(1),
        )
        self.decoder = nn.Sequential(
            nn.Conv1d(latent, hidden, 1),
            nn.PReLU(),
            nn.Conv1d(hidden, 3 * n_points, 1),
        )

    def encode(self, x: torch.Tensor) -> torch.Tensor:
        """(B, 11, n) inputs -> (B, 784) latents."""
        return self.encoder(x).squeeze(-1)

    def decode(self, z: torch.Tensor) -> torch.Tensor:
        """(B, 784) latents -> (B, n, 3) points (model units)."""
        return self.decoder(z.unsqueeze(-1)).reshape(-1, self.n_points, 3)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        """(B, 11, n) -> (B, n, 3) reconstruction."""
        return self.decode(self.encode(x))


class LinearAutoencoder(nn.Module):
    """z = V (x - mean), x = V^T z + mean on flattened (n, 3) grains; V holds orthonormal rows.

    Parameters
    ----------
    n_points : vertices per grain (600); latent : rows of V (784); rows beyond the fitted rank are zero.
    """

    def __init__(self, n_points: int = 600, latent: int = LATENT_DIM):
        super().__init__()
        self.n_points = n_points
        self.register_buffer("mean", torch.zeros(3 * n_points))
        self.register_buffer("components", torch.zeros(latent, 3 * n_points))

    def encode(self, points: torch.Tensor) -> torch.Tensor:
        """(B, n, 3) centred, normalised grains in template order -> (B, 784) latents."""
        return (points.reshape(len(points), -1) - self.mean) @ self.components.T

    def decode(self, z: torch.Tensor) -> torch.Tensor:
        """(B, 784) latents -> (B, n, 3) points (model units)."""
        return (z @ self.components + self.mean).reshape(-1, self.n_points, 3)

    def forward(self, points: torch.Tensor) -> torch.Tensor:
        return self.decode(self.encode(points))


#: The autoencoder kinds of a card's `autoencoder.kind` (a card without one is `point`).
KINDS = ("point", "linear")


def build_autoencoder(kind: str, n_points: int, in_channels: int | None = None) -> nn.Module:
    """An untrained autoencoder of `kind` (in_channels: the point kind's 3 + node2vec dimensions)."""
    if kind == "point":
        return PointAutoencoder(n_points=n_points, in_channels=in_channels or 11)
    if kind == "linear":
        return LinearAutoencoder(n_points=n_points)
    raise ValueError(f"unknown autoencoder kind {kind!r}: one of {', '.join(KINDS)}")


class Decoder(nn.Module):
    """The decoder alone, for export: (B, 784) -> (B, n, 3)."""

    def __init__(self, autoencoder: nn.Module):
        super().__init__()
        self.ae = autoencoder

    def forward(self, z: torch.Tensor) -> torch.Tensor:
        return self.ae.decode(z)
