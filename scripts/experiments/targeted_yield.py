"""In-box yield of targeted generation on the paper's ranges for several guidance scales and numbers
of fine-band candidates: n in-box grains wanted per range, at most --max-attempts sampled.

    python scripts/experiments/targeted_yield.py --model M --guidance 1,2 --band-candidates 1,8 --ranges DEF
"""

from __future__ import annotations

import argparse
import json
import time

from services.bench.conditional import paper_boxes
from sandgen.runtime.sampler import load_sampler
from sandgen.runtime.targeted import make_targeted_grains


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--model", required=True)
    parser.add_argument("--guidance", default="1,2")
    parser.add_argument("--band-candidates", default="1,8")
    parser.add_argument("--ranges", default="ABCDEF")
    parser.add_argument("--n", type=int, default=64)
    parser.add_argument("--max-attempts", type=int, default=400)
    parser.add_argument("--seed", type=int, default=100, help="Range r draws with seed + ord(r).")
    args = parser.parse_args()
    sampler = load_sampler(args.model, threads=2)
    rows = []
    for w in (float(x) for x in args.guidance.split(",")):
        for k in (int(x) for x in args.band_candidates.split(",")):
            for name, box in paper_boxes().items():
                if name not in args.ranges:
                    continue
                t0 = time.perf_counter()
                found = make_targeted_grains(sampler, box, args.n, args.seed + ord(name), guidance=w, band_candidates=k,
                                             max_attempts=args.max_attempts)
                rows.append({"guidance": w, "band_candidates": k, "range": name, **found.report(),
                             "wall_s": round(time.perf_counter() - t0, 1)})
                print(json.dumps(rows[-1]), flush=True)


if __name__ == "__main__":
    main()
