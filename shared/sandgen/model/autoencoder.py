"""The autoencoders: 600-point grains <-> a 784 latent (28 x 28).

`point` is the paper's point-cloud network (600 x 11 inputs: points and node2vec features).
`radial` is linear in the log-radii of grains in template order (vertex i on template direction i
from the grain's star centre): the principal axes of the training grains' log-radii, in closed form.
"""

from __future__ import annotations

import math

import numpy as np
import torch
from torch import nn

LATENT_DIM = 784  # 28 x 28
MAX_RADIUS = 4.0  # the radial decoder's cap, in model units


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


class RadialAutoencoder(nn.Module):
    """A grain in template order is a radius along each template direction u_i from its star centre.
    Its log-radii are a 600-vector with coefficients c = V (log r - mean) on the principal axes V of
    the training grains' log-radii (orthonormal rows, `rank` of them).

    The latent keeps the `band_start` leading coefficients as they are (size and coarse form). The
    rest, the fine band, it splits into an amplitude and a direction: with w = c_band / band_scale (the
    band's training spread per axis), channel band_start holds log |w| (how rough the grain is) and
    the next rank - band_start channels w / |w| * sqrt(rank - band_start) (where the roughness lies).
    A per-grain roughness amplitude is a scale mixture over hundreds of axes, which a denoiser in the
    plain coefficients does not learn from a training set of this size (docs/experiments.md); as one
    channel it is a one-dimensional marginal. Channels past rank + 1 are zero. band_start None: the
    latent is the coefficients themselves.

    Size is a constant added to the log-radii, and every decoded grain is star-shaped over the
    template, so the template's triangles mesh it.
    """

    def __init__(self, n_points: int = 600, rank: int = LATENT_DIM - 1, band_start: int | None = None):
        super().__init__()
        from sandgen.geometry.template import sphere_template

        if band_start is not None and not 0 < band_start < rank:
            raise ValueError(f"band_start must lie in 1..{rank - 1}, got {band_start}")
        if rank + (band_start is not None) > LATENT_DIM:
            raise ValueError(f"rank {rank} does not fit a {LATENT_DIM} latent")
        self.n_points, self.rank, self.band_start = n_points, rank, band_start
        u = torch.from_numpy(np.asarray(sphere_template(n_points).directions, dtype=np.float32))
        projector = torch.eye(3)[None] - u[:, :, None] * u[:, None, :]  # (I - u u^T) per direction
        self.register_buffer("directions", u, persistent=False)  # the template's: not stored
        self.register_buffer("projector", projector, persistent=False)
        self.register_buffer("centre_solve", torch.linalg.inv(projector.sum(0)), persistent=False)
        self.register_buffer("mean", torch.zeros(n_points))
        self.register_buffer("components", torch.zeros(rank, n_points))
        self.register_buffer("band_scale", torch.ones(rank - (band_start or 0)))

    def log_radii(self, points: torch.Tensor) -> torch.Tensor:
        """(B, n, 3) grains -> (B, n) log-radii from the star centre c that best puts vertex i on the
        ray c + r u_i (least squares: sum_i (I - u_i u_i^T)(v_i - c) = 0)."""
        c = torch.einsum("ij,bj->bi", self.centre_solve, torch.einsum("vij,bvj->bi", self.projector, points))
        r = torch.einsum("bvj,vj->bv", points - c[:, None, :], self.directions)
        return torch.log(r.clamp_min(1e-6))

    def coefficients(self, points: torch.Tensor) -> torch.Tensor:
        """(B, n, 3) grains -> (B, rank) coefficients on the principal axes."""
        return (self.log_radii(points) - self.mean) @ self.components.T

    def encode(self, points: torch.Tensor) -> torch.Tensor:
        """(B, n, 3) grains in template order (model units) -> (B, 784) latents."""
        c = self.coefficients(points)
        if self.band_start is not None:
            b = self.band_start
            w = c[:, b:] / self.band_scale
            norm = w.norm(dim=1, keepdim=True).clamp_min(1e-12)
            c = torch.cat([c[:, :b], norm.log(), w / norm * math.sqrt(self.rank - b)], dim=1)
        return torch.cat([c, c.new_zeros(len(c), LATENT_DIM - c.shape[1])], dim=1)

    def decode(self, z: torch.Tensor) -> torch.Tensor:
        """(B, 784) latents -> (B, n, 3) points (model units), star centre at the origin.

        Radii are capped at MAX_RADIUS model units (every training point lies within 1), so a wild
        latent gives a grain far out of range, never an overflow."""
        if self.band_start is None:
            c = z[:, : self.rank]
        else:
            b = self.band_start
            v = z[:, b + 1 : self.rank + 1]
            amplitude = torch.exp(z[:, b : b + 1].clamp_max(math.log(MAX_RADIUS) + 10.0))
            w = amplitude * v / v.norm(dim=1, keepdim=True).clamp_min(1e-12)
            c = torch.cat([z[:, :b], w * self.band_scale], dim=1)
        log_r = (c @ self.components + self.mean).clamp_max(math.log(MAX_RADIUS))
        return torch.exp(log_r)[:, :, None] * self.directions

    def forward(self, points: torch.Tensor) -> torch.Tensor:
        return self.decode(self.encode(points))


#: The autoencoder kinds of a card's `autoencoder.kind` (a card without one is `point`).
KINDS = ("point", "radial")


def build_autoencoder(config: dict, n_points: int, in_channels: int | None = None) -> nn.Module:
    """An untrained autoencoder for a card's `autoencoder` block ({} is the point kind); in_channels:
    the point kind's 3 + node2vec dimensions; the radial kind's block names its rank and band_start."""
    kind = config.get("kind", "point")
    if kind == "point":
        return PointAutoencoder(n_points=n_points, in_channels=in_channels or 11)
    if kind == "radial":
        return RadialAutoencoder(n_points=n_points, rank=config["rank"], band_start=config.get("band_start"))
    raise ValueError(f"unknown autoencoder kind {kind!r}: one of {', '.join(KINDS)}")


class Decoder(nn.Module):
    """The decoder alone, for export: (B, 784) -> (B, n, 3)."""

    def __init__(self, autoencoder: nn.Module):
        super().__init__()
        self.ae = autoencoder

    def forward(self, z: torch.Tensor) -> torch.Tensor:
        return self.ae.decode(z)
