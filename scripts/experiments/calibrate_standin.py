"""Joint calibration of the stand-in's shape model: the paper's F-50 shape table and real Ottawa sand.

Fits sandgen.data.synth.ShapeParams by Nelder-Mead (sandgen.data.synth.fit_shape_params) for each
weight of the real sand in the misfit, then measures every fit on `synth --n 1542` with seeds 0-4
against both targets. Prints one JSON line per fit (CPU only; a fit takes several minutes).

    python scripts/experiments/calibrate_standin.py --weights 0,0.5,1 --evals 200
    python scripts/experiments/calibrate_standin.py --probe '{"rough": 0.13, "beta": 4}'   # no fit
    python scripts/experiments/calibrate_standin.py --base paper --probe '{}'            # the earlier fit
"""

from __future__ import annotations

import argparse
import json
import time
from dataclasses import asdict, replace

import numpy as np

from sandgen.data.sand_atlas import load_reference
from sandgen.data.synth import ATLAS_TARGETS, CALIBRATIONS, PAPER_KEYS, fit_shape_params, shape_figures
from sandgen.paths import PAPER_TABLES


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--weights", default="0.5", help="comma-separated real-sand weights in [0, 1]")
    ap.add_argument("--evals", type=int, default=200, help="objective evaluations per fit")
    ap.add_argument("--start", default="{}", help="JSON of ShapeParams fields to start from")
    ap.add_argument("--free", default=None, help="comma-separated free parameters (default: all)")
    ap.add_argument("--seeds", default="0,1,2,3,4", help="seeds the fits are measured on")
    ap.add_argument("--n", type=int, default=1542, help="grains per objective evaluation (seed 0)")
    ap.add_argument("--probe", action="append", default=[], help="JSON of ShapeParams fields: measure, do not fit")
    ap.add_argument("--base", default="joint", choices=sorted(CALIBRATIONS), help="calibration the probes and the start change")
    args = ap.parse_args()
    table = json.loads(PAPER_TABLES.read_text())["database"]["shape"]
    _, atlas = load_reference("ottawa")
    base = CALIBRATIONS[args.base]
    start = replace(base, **json.loads(args.start))
    free = {"free": tuple(args.free.split(","))} if args.free else {}
    runs = [(None, replace(base, **json.loads(p))) for p in args.probe]
    runs = runs or [(float(x), None) for x in args.weights.split(",")]
    for w, params in runs:
        t = time.perf_counter()
        if params is None:
            params = fit_shape_params(table, atlas, weight=w, start=start, max_evals=args.evals, n=args.n, progress=True, **free)
        fit_s = time.perf_counter() - t
        per_seed = [shape_figures(params, 1542, int(s), atlas) for s in args.seeds.split(",")]
        worst = {k: max(abs(f[k] - table[k]) for f in per_seed) for k in PAPER_KEYS}
        worst |= {k: max(abs(f[k] - float(np.median(atlas[k]))) for f in per_seed) for k in ATLAS_TARGETS}
        worst |= {f"ks_{k}": max(f[f"ks_{k}"] for f in per_seed) for k in ATLAS_TARGETS}
        print(json.dumps({"weight": w, "params": asdict(params), "fit_s": round(fit_s, 1),
                          "seed0": {k: round(v, 4) for k, v in per_seed[0].items()},
                          "worst_over_seeds": {k: round(v, 4) for k, v in worst.items()}}), flush=True)


if __name__ == "__main__":
    main()
