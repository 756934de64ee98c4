"""Shared pieces of the training runs: threads, EMA, checkpoints, the model card."""

from __future__ import annotations

import hashlib
import os
from pathlib import Path

import torch
from torch import nn

from sandgen import __version__


def set_threads(threads: int) -> None:
    """Use `threads` torch threads (1 for background runs, so other work keeps a core)."""
    if threads < 1:
        raise ValueError("threads must be at least 1")
    torch.set_num_threads(threads)


class EMA:
    """Exponential moving average of a module's parameters: ema = d * ema + (1 - d) * p, with
    d = min(decay, (1 + step) / (10 + step)) so that short runs are not dominated by the initial weights."""

    def __init__(self, module: nn.Module, decay: float):
        self.decay = decay
        self.shadow = {k: v.detach().clone() for k, v in module.state_dict().items()}

    @torch.no_grad()
    def update(self, module: nn.Module, step: int) -> None:
        d = min(self.decay, (1.0 + step) / (10.0 + step))
        for k, v in module.state_dict().items():
            if v.is_floating_point():
                self.shadow[k].mul_(d).add_(v.detach(), alpha=1.0 - d)
            else:
                self.shadow[k].copy_(v)

    def copy_to(self, module: nn.Module) -> nn.Module:
        module.load_state_dict(self.shadow)
        return module


def save_checkpoint(path: Path, state: dict) -> None:
    """Write a checkpoint atomically (a killed run never leaves a half-written file)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(".tmp")
    torch.save(state, tmp)
    os.replace(tmp, path)


def load_checkpoint(path: Path) -> dict | None:
    """The checkpoint at `path`, or None when there is none."""
    if not path.exists():
        return None
    return torch.load(path, map_location="cpu", weights_only=False)


def model_version(preset: str, dataset_hash: str, weight_files: list[Path]) -> str:
    """The model's version string: package version, preset, data set and a digest of the weights
    (two trainings on the same data are two versions in a catalog)."""
    digest = hashlib.sha256()
    for path in weight_files:
        digest.update(Path(path).read_bytes())
    return f"sandgen-{__version__}-{preset}-{dataset_hash[:8]}-{digest.hexdigest()[:8]}"
