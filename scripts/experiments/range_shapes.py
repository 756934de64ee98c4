"""The shape of the grains of some grain folders inside one D range: count, and the mean of D, C, F, E,
volume, convexity and sphericity of each folder's grains with D in the range (from the manifests).

    python scripts/experiments/range_shapes.py TRAIN GEN --d 0.35:0.3535 --json
"""

from __future__ import annotations

import argparse
import json

import numpy as np

from sandgen.data.folder import read_manifest

FIGURES = ("D", "C", "F", "E", "volume", "convexity", "sphericity")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folders", nargs="+")
    parser.add_argument("--d", required=True, help="D range in mm, LOW:HIGH (inclusive)")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    low, high = (float(x) for x in args.d.split(":"))
    out = {}
    for folder in args.folders:
        _, rows = read_manifest(folder)
        values = {k: np.array([float(r[k]) if r.get(k, "") != "" else np.nan for r in rows]) for k in FIGURES}
        inside = (values["D"] >= low) & (values["D"] <= high)
        out[folder] = {"grains": int(inside.sum()), **{k: float(np.nanmean(values[k][inside])) for k in FIGURES}}
        if not args.json:
            print(folder, out[folder]["grains"], " ".join(f"{k} {out[folder][k]:.4g}" for k in FIGURES))
    if args.json:
        print(json.dumps({"d_mm": [low, high], "folders": out}, indent=2))


if __name__ == "__main__":
    main()
