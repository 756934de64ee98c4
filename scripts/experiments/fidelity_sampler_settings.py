"""The fidelity checks of one model under several sampler settings, on one (tuning) seed.

    python scripts/experiments/fidelity_sampler_settings.py --model M --settings ddim:50,ddim:250 --seed 0

Per setting (sampler:K), 1,536 grains through the workers' path (make_grains: a grain outside the
model's kept D range is redrawn when its card says so) against the training grains: the KS of
every descriptor, the size gaps in % and the out-of-range count, with the 99.9 % bands of 2,000
ideal draws. `sandgen bench fidelity` is the acceptance; this is for choosing settings.
"""

from __future__ import annotations

import argparse
import json

import numpy as np

from sandgen.data.folder import read_grain_folder
from sandgen.data.synth import recorded_size_law
from sandgen.model import fidelity
from sandgen.model.chance import chance_gaps
from sandgen.model.evaluation import SIZE_TOLERANCE
from sandgen.runtime.pipeline import make_grains
from sandgen.runtime.sampler import load_sampler


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--model", required=True)
    parser.add_argument("--reference", default="data/f50")
    parser.add_argument("--settings", default="ddim:50,ddim:250")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--n", type=int, default=1536)
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--no-clip", action="store_true", help="sample without the card's latent clipping")
    parser.add_argument("--no-redraw", action="store_true", help="keep grains outside the kept D range")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    sampler = load_sampler(args.model, threads=args.threads)
    if args.no_clip:
        sampler.clip = None
    if args.no_redraw:
        sampler.card = {**sampler.card, "sampling": {**sampler.card.get("sampling", {}), "keep_d_range": False}}
    ref = read_grain_folder(args.reference)
    ref_d = np.array([float(r["D"]) for r in ref.manifest])
    chance = chance_gaps(ref_d, args.n, SIZE_TOLERANCE, size_law=recorded_size_law(ref.meta), draws=2000)
    out = {}
    for setting in args.settings.split(","):
        name, steps = setting.split(":")
        grains = make_grains(sampler, args.n, args.seed, steps=int(steps), sampler_name=name)
        checks = fidelity.sample_checks([g.metrics for g in grains], ref.manifest, chance)
        out[setting] = fidelity.check_summary(checks)
        if not args.json:
            print(fidelity.summary_line(setting, out[setting]), flush=True)
    if args.json:
        print(json.dumps({"model": args.model, "seed": args.seed, "n": args.n, "settings": out}, indent=2))


if __name__ == "__main__":
    main()
