"""How closely a conditional model's grains meet their targets: 256 training grains' own descriptors
given as the condition (the groups in --given, turned at random), the grains generated, meshed and
measured; per given descriptor the correlation and RMS error of measured against target, beside the
training grains' spread. --band-floor also prints what a random fine-band direction alone moves the
descriptors by: the training grains' latents decoded with their own band direction and with a drawn one.

    python scripts/experiments/conditional_accuracy.py --model M --guidance 1 --given all [--band-floor]
"""

from __future__ import annotations

import argparse
import json

import numpy as np

from sandgen.model.condition import (DESCRIPTOR_GROUPS, DESCRIPTORS, descriptor_values, feature_mask, features,
                                     turned_tensors)
from services.bench.fidelity import _measure
from sandgen.runtime.sampler import load_sampler

GIVEN = {"all": (True, True, True), "size": (True, False, False), "shape": (False, True, False),
         "shape+convexity": (False, True, True)}


def _measured(sampler, latents) -> np.ndarray:
    return descriptor_values(_measure(sampler.decode_mm(latents), sampler.card))


def _errors(got: np.ndarray, want: np.ndarray, columns) -> dict:
    return {DESCRIPTORS[i]: {"corr": round(float(np.corrcoef(got[:, i], want[:, i])[0, 1]), 3),
                             "rmse": round(float(np.sqrt(((got[:, i] - want[:, i]) ** 2).mean())), 4),
                             "training_sd": round(float(want[:, i].std()), 4)} for i in columns}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--model", required=True)
    parser.add_argument("--guidance", type=float, default=1.0)
    parser.add_argument("--given", choices=sorted(GIVEN), default="all")
    parser.add_argument("--n", type=int, default=256)
    parser.add_argument("--seed", type=int, default=5)
    parser.add_argument("--band-floor", action="store_true")
    parser.add_argument("--reference", default="data/f50", help="The training grains (for --band-floor).")
    args = parser.parse_args()
    sampler = load_sampler(args.model, threads=2)
    rng = np.random.default_rng(args.seed)
    want = sampler.condition.reference[rng.choice(len(sampler.condition.reference), args.n, replace=False)]
    groups = np.array(GIVEN[args.given])
    mask = feature_mask(groups)
    cond = sampler.condition.normalise(features(want, turned_tensors(want, rng))) * mask
    got = _measured(sampler, sampler.sample_latents(args.n, rng, cond=cond, mask=mask, guidance=args.guidance))
    columns = [i for i, g in enumerate(DESCRIPTOR_GROUPS) if groups[g]]
    out = {"model": args.model, "guidance": args.guidance, "given": args.given, "n": args.n, "seed": args.seed,
           "errors": _errors(got, want, columns)}
    if args.band_floor:
        from sandgen.data.folder import load_points
        from sandgen.model.encoding import encode_grains

        z = encode_grains(sampler.model_dir, load_points(args.reference)[: args.n])
        drawn = z.copy()
        drawn[:, sampler.drawn] = rng.standard_normal((len(z), sampler.drawn.stop - sampler.drawn.start)).astype(np.float32)
        out["band_floor"] = _errors(_measured(sampler, drawn), _measured(sampler, z), range(len(DESCRIPTORS)))
    print(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
