"""Minimum bounding sphere: sandgen's exact Welzl against trimesh's minimum_nsphere on stand-in grains.

    python scripts/experiments/min_sphere_speed.py --n 500 --json

Both are timed on the same grains in one run, alternating, and the median per-grain times and their
ratio are printed with the largest relative difference of the diameters.
"""

from __future__ import annotations

import argparse
import json
import time

import numpy as np


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=500, help="stand-in grains (sandgen synth, seed 0)")
    parser.add_argument("--rounds", type=int, default=5, help="timed rounds over all grains, per method")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()

    from trimesh.nsphere import minimum_nsphere

    from sandgen.data.synth import synth_grains
    from sandgen.geometry.sphere import min_sphere_diameter

    verts, _ = synth_grains(args.n, 0)
    ours = lambda p: min_sphere_diameter(p)  # noqa: E731
    theirs = lambda p: 2.0 * minimum_nsphere(p)[1]  # noqa: E731
    d_ours = np.array([ours(p) for p in verts])
    d_theirs = np.array([theirs(p) for p in verts])
    times = {"sandgen": [], "trimesh": []}
    for _ in range(args.rounds):
        for name, fn in (("sandgen", ours), ("trimesh", theirs)):
            t = time.perf_counter()
            for p in verts:
                fn(p)
            times[name].append((time.perf_counter() - t) / len(verts))
    med = {k: float(np.median(v)) for k, v in times.items()}
    out = {"grains": args.n, "rounds": args.rounds, "median_s_per_grain": med,
           "ratio_trimesh_over_sandgen": med["trimesh"] / med["sandgen"],
           "max_relative_difference_of_D": float(np.max(np.abs(d_ours / d_theirs - 1.0)))}
    print(json.dumps(out, indent=2) if args.json else
          f"sandgen {1e3 * med['sandgen']:.3f} ms/grain, trimesh {1e3 * med['trimesh']:.3f} ms/grain: "
          f"{out['ratio_trimesh_over_sandgen']:.1f} x; largest |dD/D| {out['max_relative_difference_of_D']:.1e}")


if __name__ == "__main__":
    main()
