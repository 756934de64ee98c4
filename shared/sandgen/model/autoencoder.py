"""The paper's point-cloud autoencoder: 600 x 11 inputs -> 784 latent (28 x 28) -> 600 x 3 points."""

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


class Decoder(nn.Module):
    """The decoder alone, for export: (B, 784) -> (B, n, 3)."""

    def __init__(self, autoencoder: PointAutoencoder):
        super().__init__()
        self.ae = autoencoder

    def forward(self, z: torch.Tensor) -> torch.Tensor:
        return self.ae.decode(z)
