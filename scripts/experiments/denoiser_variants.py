"""Train a variant of the `cpu` denoiser on a model's autoencoder, export it, and compare its grains.

    python scripts/experiments/denoiser_variants.py --autoencoder old/artifacts/models/f50-cpu \
        --data data/f50-paper --out runs/variants/wide --hidden 1024 --steps 14000 --seeds 1,2,3

The autoencoder of `--autoencoder` (default: the shipped model; node2vec features too, for the point
kind) is copied into `--out`; the denoiser is trained with the `cpu` preset changed only where an
option says so (width, blocks, steps, batch size; a point autoencoder's latents are scaled by one
scalar, as the preset did when the point kind was its autoencoder), exported to ONNX, and `--n` grains per seed are generated with the default sampler and
compared with the training grains (the figures `sandgen compare` prints, per seed, as JSON lines).
Each variant takes 30 to 40 minutes of two cores.
"""

from __future__ import annotations

import argparse
import json
import shutil
from pathlib import Path

SHIPPED = Path(__file__).resolve().parents[2] / "artifacts" / "models" / "f50-cpu"
AUTOENCODER_FILES = ("autoencoder.pt", "node2vec.npy", "model.json")  # node2vec: the point kind's


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--autoencoder", type=Path, default=SHIPPED, help="model directory whose autoencoder is used")
    parser.add_argument("--data", type=Path, required=True, help="that autoencoder's training grains")
    parser.add_argument("--out", type=Path, required=True, help="model directory of the variant")
    parser.add_argument("--hidden", type=int, default=None)
    parser.add_argument("--blocks", type=int, default=None)
    parser.add_argument("--steps", type=int, default=None)
    parser.add_argument("--batch-size", type=int, default=None)
    parser.add_argument("--seeds", default="1,2,3")
    parser.add_argument("--n", type=int, default=1536)
    parser.add_argument("--threads", type=int, default=2)
    args = parser.parse_args()

    from sandgen.data.folder import write_grain_folder
    from sandgen.model import presets
    from sandgen.model.card import autoencoder_kind, read_card
    from sandgen.model.evaluation import compare_folders
    from sandgen.runtime.pipeline import make_grains
    from sandgen.runtime.sampler import load_sampler
    from services.trainer.diffusion import train_diffusion
    from services.trainer.export import export_model

    args.out.mkdir(parents=True, exist_ok=True)
    for name in AUTOENCODER_FILES:
        if (args.autoencoder / name).exists() and not (args.out / name).exists():
            shutil.copy(args.autoencoder / name, args.out / name)
    scale = "scalar" if autoencoder_kind(read_card(args.out)) == "point" else None
    for key in ("hidden", "blocks"):
        if getattr(args, key) is not None:
            presets.PRESETS["cpu"]["denoiser"][key] = getattr(args, key)
    block = train_diffusion(args.data, args.out, preset="cpu", steps=args.steps, batch_size=args.batch_size,
                            latent_scale=scale, threads=args.threads)
    export_model(args.out)
    print(json.dumps({"training": block}))
    sampler = load_sampler(args.out, threads=args.threads)
    for seed in (int(s) for s in args.seeds.split(",")):
        grains = make_grains(sampler, args.n, seed)
        gen = args.out / f"gen_s{seed}"
        write_grain_folder(gen, [f"g{i:05d}" for i in range(len(grains))], [(g.vertices, g.faces) for g in grains],
                           {"kind": "generated", "seed": seed}, metrics=[g.metrics for g in grains])
        res = compare_folders(gen, args.data)
        print(json.dumps({"seed": seed, "size_rel_diff": res["size_rel_diff"],
                          "out_of_range": res["generated"]["size"]["out_of_range"], "ks": res["ks"]}))


if __name__ == "__main__":
    main()
