"""Denoising networks over the flat 784 latent: the paper's U-Net and a residual MLP.

Both map (x (B, 784), t (B,) int64[, cond (B, K), mask (B, K)]) -> (eps (B, 784), v (B, 784)) and
know nothing about the diffusion process. A denoiser built with `condition` = K > 0 takes a condition
(sandgen.model.condition: K normalised target descriptors and the mask of the given ones), embedded and
added to the time embedding; no condition, or an empty mask, is the unconditional model.
`build_denoiser(config)` makes one from its config dict (stored in model.json).
"""

from __future__ import annotations

import math

import torch
import torch.nn.functional as F
from torch import nn

SIDE = 28  # the latent as an image: 28 x 28
PADDED = 32


def timestep_features(t: torch.Tensor, dim: int, max_period: float = 10000.0) -> torch.Tensor:
    """Sinusoidal features of integer timesteps: (B,) -> (B, dim) float32."""
    half = dim // 2
    freqs = torch.exp(-math.log(max_period) * torch.arange(half, dtype=torch.float32, device=t.device) / half)
    args = t.to(torch.float32)[:, None] * freqs[None]
    return torch.cat([torch.cos(args), torch.sin(args)], dim=1)


class ConditionEmbedding(nn.Module):
    """(cond (B, K), mask (B, K)) -> (B, dim): the given descriptors (zero where not given) beside the
    mask, two dense layers; the last starts at zero, so training starts from the unconditional model."""

    def __init__(self, k: int, dim: int):
        super().__init__()
        self.k = k
        self.mlp = nn.Sequential(nn.Linear(2 * k, dim), nn.SiLU(), nn.Linear(dim, dim))
        nn.init.zeros_(self.mlp[-1].weight)
        nn.init.zeros_(self.mlp[-1].bias)

    def forward(self, cond: torch.Tensor | None, mask: torch.Tensor | None, batch: int) -> torch.Tensor:
        if cond is None or mask is None:
            cond = mask = torch.zeros(batch, self.k)
        return self.mlp(torch.cat([cond * mask, mask], dim=1))


def embed(time: "TimeEmbedding", condition: ConditionEmbedding | None, t, cond, mask) -> torch.Tensor:
    """The time embedding plus, for a conditional denoiser, the condition's: (B, time_dim)."""
    emb = time(t)
    return emb if condition is None else emb + condition(cond, mask, t.shape[0])


class TimeEmbedding(nn.Module):
    """Sinusoidal features, then two dense layers (SiLU, then linear): (B,) -> (B, dim)."""

    def __init__(self, dim: int):
        super().__init__()
        self.dim = dim
        self.mlp = nn.Sequential(nn.Linear(dim, dim), nn.SiLU(), nn.Linear(dim, dim))

    def forward(self, t: torch.Tensor) -> torch.Tensor:
        return self.mlp(timestep_features(t, self.dim))


def _norm(channels: int) -> nn.GroupNorm:
    return nn.GroupNorm(min(8, channels), channels)


class ResBlock(nn.Module):
    """GroupNorm-SiLU-conv twice, the time embedding added in between, with a skip: (B,c,h,w) -> (B,o,h,w)."""

    def __init__(self, channels: int, out_channels: int, time_dim: int):
        super().__init__()
        self.in_layers = nn.Sequential(_norm(channels), nn.SiLU(), nn.Conv2d(channels, out_channels, 3, padding=1))
        self.emb = nn.Sequential(nn.SiLU(), nn.Linear(time_dim, out_channels))
        self.out_layers = nn.Sequential(_norm(out_channels), nn.SiLU(), nn.Conv2d(out_channels, out_channels, 3, padding=1))
        self.skip = nn.Identity() if channels == out_channels else nn.Conv2d(channels, out_channels, 1)

    def forward(self, x: torch.Tensor, emb: torch.Tensor) -> torch.Tensor:
        h = self.in_layers(x) + self.emb(emb)[:, :, None, None]
        return self.skip(x) + self.out_layers(h)


class Attention(nn.Module):
    """One-head self-attention over the pixels: (B, c, h, w) -> (B, c, h, w)."""

    def __init__(self, channels: int):
        super().__init__()
        self.norm = _norm(channels)
        self.qkv = nn.Conv1d(channels, 3 * channels, 1)
        self.proj = nn.Conv1d(channels, channels, 1)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        b, c, h, w = x.shape
        q, k, v = self.qkv(self.norm(x).reshape(b, c, h * w)).chunk(3, dim=1)
        weights = torch.softmax(q.transpose(1, 2) @ k / math.sqrt(c), dim=-1)  # (B, hw, hw)
        out = v @ weights.transpose(1, 2)  # (B, c, hw)
        return x + self.proj(out).reshape(b, c, h, w)


class UNet(nn.Module):
    """The paper's U-Net over the 28 x 28 latent, zero-padded to 32 x 32 inside and cropped back.

    The border is never a diffusion variable: every call pads with zeros, so it cannot drift.

    Parameters
    ----------
    base : base channels (paper 32); mults : channel multipliers per stage (paper [1, 2, 4, 8]);
    attention : resolutions with one attention head (paper [32, 16, 8]); time_dim : 128;
    condition : descriptors of the condition (0: unconditional).
    One residual block per stage on the way down, two (one per skip) on the way up.
    """

    def __init__(self, base: int = 32, mults=(1, 2, 4, 8), attention=(32, 16, 8), time_dim: int = 128,
                 condition: int = 0):
        super().__init__()
        self.time = TimeEmbedding(time_dim)
        self.condition = ConditionEmbedding(condition, time_dim) if condition else None
        self.inp = nn.Conv2d(1, base, 3, padding=1)
        self.down = nn.ModuleList()
        chans, ch, res = [base], base, PADDED
        for i, m in enumerate(mults):
            out = base * m
            self.down.append(nn.ModuleList([ResBlock(ch, out, time_dim), Attention(out) if res in attention else nn.Identity()]))
            ch = out
            chans.append(ch)
            if i < len(mults) - 1:
                self.down.append(nn.ModuleList([nn.Conv2d(ch, ch, 3, stride=2, padding=1)]))
                chans.append(ch)
                res //= 2
        self.mid = nn.ModuleList([ResBlock(ch, ch, time_dim), Attention(ch), ResBlock(ch, ch, time_dim)])
        self.up = nn.ModuleList()
        for i, m in reversed(list(enumerate(mults))):
            out = base * m
            for j in range(2):
                block = nn.ModuleList([ResBlock(ch + chans.pop(), out, time_dim), Attention(out) if res in attention else nn.Identity()])
                ch = out
                if j == 1 and i > 0:
                    block.append(nn.Upsample(scale_factor=2, mode="nearest"))
                    block.append(nn.Conv2d(ch, ch, 3, padding=1))
                    res *= 2
                self.up.append(block)
        self.out = nn.Sequential(_norm(ch), nn.SiLU(), nn.Conv2d(ch, 2, 3, padding=1))
        self._skips_left = chans  # must be empty: every skip consumed

    def forward(self, x: torch.Tensor, t: torch.Tensor, cond: torch.Tensor | None = None,
                mask: torch.Tensor | None = None) -> tuple[torch.Tensor, torch.Tensor]:
        """(B, 784), (B,)[, (B, K), (B, K)] -> eps (B, 784), v (B, 784)."""
        b = len(x)
        pad = (PADDED - SIDE) // 2
        h = F.pad(x.reshape(b, 1, SIDE, SIDE), (pad, pad, pad, pad))
        emb = embed(self.time, self.condition, t, cond, mask)
        h = self.inp(h)
        skips = [h]
        for layer in self.down:
            if len(layer) == 1:
                h = layer[0](h)
            else:
                h = layer[1](layer[0](h, emb))
            skips.append(h)
        h = self.mid[2](self.mid[1](self.mid[0](h, emb)), emb)
        for layer in self.up:
            h = layer[1](layer[0](torch.cat([h, skips.pop()], dim=1), emb))
            if len(layer) == 4:
                h = layer[3](layer[2](h))
        out = self.out(h)[:, :, pad : pad + SIDE, pad : pad + SIDE].reshape(b, 2, SIDE * SIDE)
        return out[:, 0], out[:, 1]


class MLPBlock(nn.Module):
    """Pre-norm residual block: LayerNorm, linear, + time embedding, SiLU, linear: (B, h) -> (B, h)."""

    def __init__(self, hidden: int, time_dim: int):
        super().__init__()
        self.norm = nn.LayerNorm(hidden)
        self.fc1 = nn.Linear(hidden, hidden)
        self.emb = nn.Linear(time_dim, hidden)
        self.fc2 = nn.Linear(hidden, hidden)

    def forward(self, h: torch.Tensor, emb: torch.Tensor) -> torch.Tensor:
        return h + self.fc2(F.silu(self.fc1(self.norm(h)) + self.emb(emb)))


class VectorDenoiser(nn.Module):
    """A residual MLP over the latent channels (no image prior: the 28 x 28 "pixels" are unrelated
    max-pooled channels).

    The noise estimate is eps = g(t) * x + F(x_c, t): a per-channel, time-dependent gain on the input
    (zero at the start) plus the MLP. Channels in which the grains hardly vary need eps ~ x /
    sqrt(1 - alpha_bar_t), which the gain gives directly instead of through a hidden width below 784.
    The MLP reads and writes only the first `channels` channels (all when None): a latent whose other
    channels are constant (past its rank) or drawn apart (a radial fine band's direction) keeps their
    noise out of the MLP's input, where it drowns the few channels that carry the grains (docs/experiments.md).

    Parameters
    ----------
    dim : latent size (784); hidden : width; blocks : residual blocks; time_dim : 128; channels : see above;
    condition : descriptors of the condition (0: unconditional). The condition (the given values and the
    mask) also enters the input layer beside the latent: through the time embedding alone it moved the
    noise estimate too little to steer the grains (docs/experiments.md).
    """

    def __init__(self, dim: int = SIDE * SIDE, hidden: int = 640, blocks: int = 3, time_dim: int = 128,
                 channels: int | None = None, condition: int = 0):
        super().__init__()
        self.dim = dim
        self.channels = dim if channels is None else channels
        if not 0 < self.channels <= dim:
            raise ValueError(f"channels must lie in 1..{dim}, got {channels}")
        self.time = TimeEmbedding(time_dim)
        self.condition = ConditionEmbedding(condition, time_dim) if condition else None
        self.time_act = nn.SiLU()
        self.inp = nn.Linear(self.channels + 2 * condition, hidden)
        self.blocks = nn.ModuleList([MLPBlock(hidden, time_dim) for _ in range(blocks)])
        self.out = nn.Sequential(nn.LayerNorm(hidden), nn.SiLU(), nn.Linear(hidden, 2 * self.channels))
        self.gain = nn.Linear(time_dim, dim)
        for layer in (self.out[-1], self.gain):
            nn.init.zeros_(layer.weight)
            nn.init.zeros_(layer.bias)

    def forward(self, x: torch.Tensor, t: torch.Tensor, cond: torch.Tensor | None = None,
                mask: torch.Tensor | None = None) -> tuple[torch.Tensor, torch.Tensor]:
        """(B, 784), (B,)[, (B, K), (B, K)] -> eps (B, 784), v (B, 784)."""
        c = self.channels
        emb = self.time_act(embed(self.time, self.condition, t, cond, mask))
        inputs = x[:, :c]
        if self.condition is not None:
            if cond is None or mask is None:
                cond = mask = torch.zeros(len(x), self.condition.k)
            inputs = torch.cat([inputs, cond * mask, mask], dim=1)
        h = self.inp(inputs)
        for block in self.blocks:
            h = block(h, emb)
        out = self.out(h)
        eps, v = out[:, :c], out[:, c:]
        if c < self.dim:
            rest = torch.zeros_like(x[:, c:])  # traced with the batch dimension left free
            eps, v = torch.cat([eps, rest], dim=1), torch.cat([v, rest], dim=1)
        return eps + self.gain(emb) * x, v


def build_denoiser(config: dict) -> nn.Module:
    """A denoiser from its config: {"kind": "unet", base, mults, attention, time_dim[, condition]} or
    {"kind": "mlp", hidden, blocks, time_dim[, channels, condition]}."""
    args = {k: v for k, v in config.items() if k != "kind"}
    if config.get("kind") == "unet":
        return UNet(**{k: tuple(v) if isinstance(v, list) else v for k, v in args.items()})
    if config.get("kind") == "mlp":
        return VectorDenoiser(**args)
    raise ValueError(f"unknown denoiser kind {config.get('kind')!r} (unet or mlp)")


def n_parameters(module: nn.Module) -> int:
    """Number of parameters."""
    return sum(p.numel() for p in module.parameters())
