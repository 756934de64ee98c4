"""Export of the decoder and the denoiser to ONNX (opset 17, dynamic batch).

Large float initializers are stored as float16 and cast to float32 at load time, so the file stays
small and onnxruntime computes in float32 with exactly the weights the torch backend uses.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import onnx
import torch
from onnx import helper, numpy_helper

from sandgen.model.autoencoder import Decoder, LATENT_DIM
from sandgen.model.card import load_weights, read_card, round_to_half, update_card
from sandgen.model.denoisers import build_denoiser
from sandgen.model.encoding import load_autoencoder

OPSET = 17


def halve_initializers(path: Path, min_size: int = 1024) -> None:
    """Rewrite an ONNX file so float32 initializers of at least `min_size` elements are stored as
    float16, each followed by a Cast back to float32 (values must already be float16-exact)."""
    model = onnx.load(str(path))
    graph = model.graph
    casts, kept = [], []
    for init in graph.initializer:
        arr = numpy_helper.to_array(init)
        if init.data_type == onnx.TensorProto.FLOAT and arr.size >= min_size:
            half = arr.astype(np.float16)
            kept.append(numpy_helper.from_array(half, init.name + "__fp16"))
            casts.append(helper.make_node("Cast", [init.name + "__fp16"], [init.name], to=onnx.TensorProto.FLOAT))
        else:
            kept.append(init)
    del graph.initializer[:]
    graph.initializer.extend(kept)
    nodes = casts + list(graph.node)
    del graph.node[:]
    graph.node.extend(nodes)
    onnx.checker.check_model(model)
    onnx.save(model, str(path))


def export_model(model_dir: Path) -> dict:
    """Write decoder.onnx and denoiser.onnx for a trained model directory.

    decoder.onnx: latent (B, 784) float32 -> points (B, n, 3) model units.
    denoiser.onnx: x (B, 784) float32, t (B,) int64[, cond (B, K) float32, mask (B, K) float32] -> eps
    (B, 784), v (B, 784); a conditional denoiser (card `condition`) has the two condition inputs.

    Returns
    -------
    {"decoder": path, "denoiser": path, "opset": 17}.
    """
    model_dir = Path(model_dir)
    card = read_card(model_dir)
    if "denoiser" not in card or not (model_dir / "denoiser.pt").exists():
        raise FileNotFoundError(f"{model_dir} has no trained denoiser (train the diffusion model first)")
    decoder = Decoder(load_autoencoder(model_dir)).eval()
    denoiser = load_weights(build_denoiser(card["denoiser"]), model_dir / "denoiser.pt")
    round_to_half(denoiser)  # already exact (stored in float16); keeps the Cast lossless
    dec_path, den_path = model_dir / "decoder.onnx", model_dir / "denoiser.onnx"
    with torch.no_grad():
        torch.onnx.export(decoder, (torch.zeros(2, LATENT_DIM),), str(dec_path), dynamo=False, opset_version=OPSET,
                          input_names=["latent"], output_names=["points"],
                          dynamic_axes={"latent": {0: "batch"}, "points": {0: "batch"}})
        inputs, names = (torch.zeros(2, LATENT_DIM), torch.zeros(2, dtype=torch.int64)), ["x", "t"]
        k = int(card["denoiser"].get("condition") or 0)
        if k:
            inputs, names = (*inputs, torch.zeros(2, k), torch.ones(2, k)), [*names, "cond", "mask"]
        torch.onnx.export(denoiser, inputs, str(den_path), dynamo=False, opset_version=OPSET, input_names=names,
                          output_names=["eps", "v"],
                          dynamic_axes={**{n: {0: "batch"} for n in names}, "eps": {0: "batch"}, "v": {0: "batch"}})
    halve_initializers(den_path)
    update_card(model_dir, onnx={"opset": OPSET, "decoder": dec_path.name, "denoiser": den_path.name})
    return {"decoder": str(dec_path), "denoiser": str(den_path), "opset": OPSET}
