"""Train a variant of the shipped denoiser on the shipped autoencoder, export it, and compare its grains.

    python scripts/experiments/denoiser_variants.py --data data/f50 --out runs/variants/wide \
        --hidden 1024 --steps 14000 --seeds 1,2,3

The shipped model's autoencoder (and its node2vec features) are copied into `--out`; the denoiser is
trained with the `cpu` preset changed only where an option says so (width, blocks, steps, batch
size), exported to ONNX, and `--n` grains per seed are generated with the default sampler and
compared with the training grains (the figures `sandgen compare` prints, per seed, as JSON lines).
Each variant takes 30 to 40 minutes of two cores.
"""

from __future__ import annotations

import argparse
import json
import shutil
from pathlib import Path

SHIPPED = Path(__file__).resolve().parents[2] / "artifacts" / "models" / "f50-cpu"
AUTOENCODER_FILES = ("autoencoder.pt", "node2vec.npy", "model.json")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", type=Path, required=True, help="the shipped model's training grains")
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
    from sandgen.model.evaluation import compare_folders
    from sandgen.runtime.pipeline import make_grains
    from sandgen.runtime.sampler import load_sampler
    from services.trainer.diffusion import train_diffusion
    from services.trainer.export import export_model

    args.out.mkdir(parents=True, exist_ok=True)
    for name in AUTOENCODER_FILES:
        if not (args.out / name).exists():
            shutil.copy(SHIPPED / name, args.out / name)
    for key in ("hidden", "blocks"):
        if getattr(args, key) is not None:
            presets.PRESETS["cpu"]["denoiser"][key] = getattr(args, key)
    block = train_diffusion(args.data, args.out, preset="cpu", steps=args.steps, batch_size=args.batch_size,
                            threads=args.threads)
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
