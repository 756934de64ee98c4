"""How often an ideal latent generator passes the size checks once its decoder adds a per-grain size error.

    python scripts/experiments/decoded_ideal_generator.py --reference data/f50 --noise 0.032 --json

The ideal generator draws D from the size law the reference's meta.json records (a `sandgen synth`
folder); the decoder multiplies each D by a log-normal error of standard deviation `--noise` (0 =
a perfect decoder). Over `--draws` sets of `--n` grains it reports the share that pass the earlier
acceptance (every size statistic within 5.5 % and none out of range) and the share that pass the size
part of the fidelity acceptance (D10 ... std inside chance's 99.9 % band, out of range at most its
99.9th percentile: sandgen.model.fidelity).
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--reference", type=Path, default=Path("data/f50"))
    parser.add_argument("--noise", type=float, default=0.032)
    parser.add_argument("--n", type=int, default=1536)
    parser.add_argument("--draws", type=int, default=2000)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()

    from sandgen.data.folder import read_manifest
    from sandgen.data.synth import recorded_size_law
    from sandgen.geometry.stats import SIZE_KEYS, size_stats
    from sandgen.model.chance import chance_gaps
    from sandgen.model.evaluation import SIZE_TOLERANCE
    from sandgen.model.fidelity import BAND_STATISTICS

    meta, rows = read_manifest(args.reference)
    law = recorded_size_law(meta)
    if law is None:
        raise SystemExit(f"{args.reference} records no size law (not a sandgen synth folder)")
    ref_d = np.array([float(r["D"]) for r in rows])
    ref = size_stats(ref_d)
    chance = chance_gaps(ref_d, args.n, SIZE_TOLERANCE, size_law=law, draws=20_000, seed=args.seed)
    rng = np.random.default_rng(args.seed + 1)
    old = new = 0
    for _ in range(args.draws):
        d = law(rng.uniform(size=args.n)) * np.exp(args.noise * rng.standard_normal(args.n))
        s = size_stats(d)
        outside = int(((d < ref_d.min()) | (d > ref_d.max())).sum())
        old += all(abs(s[k] / ref[k] - 1) <= SIZE_TOLERANCE for k in SIZE_KEYS) and outside == 0
        new += (all(chance["gap_999"][k][0] <= s[k] / ref[k] - 1 <= chance["gap_999"][k][1] for k in BAND_STATISTICS)
                and outside <= chance["out_of_range_p999"])
    out = {"reference": str(args.reference), "noise": args.noise, "n": args.n, "draws": args.draws,
           "p_pass_earlier_acceptance": old / args.draws, "p_pass_fidelity_size_checks": new / args.draws}
    print(json.dumps(out, indent=2) if args.json else
          f"decoder noise {args.noise:.3f}: earlier acceptance {100 * out['p_pass_earlier_acceptance']:.1f} %, "
          f"fidelity size checks {100 * out['p_pass_fidelity_size_checks']:.1f} % of {args.draws} draws")


if __name__ == "__main__":
    main()
