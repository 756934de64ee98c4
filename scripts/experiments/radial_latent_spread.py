"""How wide a radial model draws its modelled channels: std of 1,536 generated latents over the std of
the training latents, per group of channels (size axis, form, the next ten, the rest of the 36
leading coefficients, the roughness amplitude), for several samplers; and the percentiles 1/10/50/90/99
of the size axis and the amplitude, training against generated.

    python scripts/experiments/radial_latent_spread.py --model M --settings ddim:50,respaced:250,ddim:250
"""

from __future__ import annotations

import argparse
import json

import numpy as np

from sandgen.data.folder import load_points
from sandgen.model.encoding import encode_grains
from sandgen.runtime.sampler import load_sampler

GROUPS = {"size (0)": slice(0, 1), "form (1-5)": slice(1, 6), "6-15": slice(6, 16), "16-35": slice(16, 36),
          "amplitude (36)": slice(36, 37)}
PERCENTILES = (1, 10, 50, 90, 99)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--model", required=True)
    parser.add_argument("--reference", default="data/f50")
    parser.add_argument("--settings", default="ddim:50,respaced:250,ddim:250")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--n", type=int, default=1536)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    sampler = load_sampler(args.model, threads=2)
    z = encode_grains(sampler.model_dir, load_points(args.reference))
    out = {}
    for setting in args.settings.split(","):
        name, steps = setting.split(":")
        gen = sampler.sample_latents(args.n, np.random.default_rng(args.seed), steps=int(steps), sampler=name)
        ratio = gen.std(0) / np.maximum(z.std(0), 1e-12)
        out[setting] = {"std_ratio": {group: float(np.median(ratio[sl])) for group, sl in GROUPS.items()},
                        "percentiles": {str(ch): {"training": np.percentile(z[:, ch], PERCENTILES).round(3).tolist(),
                                                  "generated": np.percentile(gen[:, ch], PERCENTILES).round(3).tolist()}
                                        for ch in (0, 36)}}
        if not args.json:
            print(setting, " ".join(f"{g} {v:.3f}" for g, v in out[setting]["std_ratio"].items()), flush=True)
            for ch, pc in out[setting]["percentiles"].items():
                print(f"  channel {ch}: training {pc['training']} generated {pc['generated']}")
    if args.json:
        print(json.dumps({"model": args.model, "seed": args.seed, "settings": out}, indent=2))


if __name__ == "__main__":
    main()
