"""The model directory: its card (model.json) and the weight files.

Weights are stored as float16 state dicts and computed in float32 (the shipped model stays small).
Reading a card does not import torch (the API and the catalog read cards without the runtime).
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from torch import nn

CARD = "model.json"
CARD_VERSION = 1


def read_card(model_dir: str | Path) -> dict:
    """The card of a model directory ({} when it has none yet)."""
    path = Path(model_dir) / CARD
    if not path.exists():
        return {}
    return json.loads(path.read_text())


def autoencoder_kind(card: dict) -> str:
    """The card's autoencoder kind (`point` for cards written before there was a choice)."""
    return (card.get("autoencoder") or {}).get("kind", "point")


def drawn_channels(card: dict) -> slice | None:
    """The latent channels of a radial autoencoder's fine-band direction (band_start + 1 .. rank), or
    None when the autoencoder has no fine band."""
    block = card.get("autoencoder") or {}
    if block.get("kind") != "radial" or block.get("band_start") is None:
        return None
    return slice(block["band_start"] + 1, block["rank"] + 1)


def update_card(model_dir: str | Path, **fields) -> dict:
    """Merge `fields` into the card (dict values merged one level deep), write it atomically, return it."""
    model_dir = Path(model_dir)
    model_dir.mkdir(parents=True, exist_ok=True)
    card = read_card(model_dir)
    card.setdefault("card_version", CARD_VERSION)
    for key, value in fields.items():
        if isinstance(value, dict) and isinstance(card.get(key), dict):
            card[key] = {**card[key], **value}
        else:
            card[key] = value
    tmp = model_dir / (CARD + ".tmp")
    tmp.write_text(json.dumps(card, indent=2) + "\n")
    os.replace(tmp, model_dir / CARD)
    return card


def save_weights(module: nn.Module, path: str | Path, half: bool = True) -> None:
    """Save a state dict, floating tensors as float16 when `half`."""
    import torch

    state = {k: (v.detach().half() if half and v.is_floating_point() else v.detach()).clone() for k, v in module.state_dict().items()}
    tmp = Path(str(path) + ".tmp")
    torch.save(state, tmp)
    os.replace(tmp, path)


def load_weights(module: nn.Module, path: str | Path) -> nn.Module:
    """Load a state dict saved by save_weights into `module`, as float32; returns the module in eval mode."""
    if not Path(path).exists():
        raise FileNotFoundError(f"no weights at {path}")
    import torch

    state = torch.load(path, map_location="cpu", weights_only=True)
    module.load_state_dict({k: v.float() if v.is_floating_point() else v for k, v in state.items()})
    return module.float().eval()


def round_to_half(module: nn.Module) -> nn.Module:
    """Round every floating parameter and buffer to float16 precision (kept float32), in place."""
    import torch

    with torch.no_grad():
        for tensor in list(module.parameters()) + list(module.buffers()):
            if tensor.is_floating_point():
                tensor.copy_(tensor.half().float())
    return module
