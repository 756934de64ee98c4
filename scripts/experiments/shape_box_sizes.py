"""Sizes for the paper's shape boxes (ranges D, E, F): the KS of 200 target sizes against the in-box
grains of the synthetic reference `bench conditional` caches (mean and largest over ten draws), for a
smoothed bootstrap of the box's own training grains and for the shape-kernel estimate
(condition.sizes_for_shapes) at several kernel widths, with the effective number of grains weighed.

    python scripts/experiments/shape_box_sizes.py --model artifacts/models/f50-cpu --cache out/conditional_reference.npz
"""

from __future__ import annotations

import argparse
import json

import numpy as np
from scipy.stats import ks_2samp

from sandgen.model import condition
from sandgen.model.card import read_card
from services.bench.conditional import paper_boxes


def _effective_grains(space, cfe: np.ndarray) -> float:
    shapes = space.reference[:, 1:4]
    dist2 = (((cfe[:, None, :] - shapes[None]) / (shapes.std(axis=0) * condition.SIZE_KERNEL_WIDTH)) ** 2).sum(-1)
    w = np.exp(-0.5 * (dist2 - dist2.min(axis=1, keepdims=True)))
    return float((w.sum(1) ** 2 / (w ** 2).sum(1)).mean())


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--model", required=True)
    parser.add_argument("--cache", default="out/conditional_reference.npz", help="`bench conditional`'s reference cache.")
    parser.add_argument("--widths", default="0.35,0.5,0.7,1.0")
    parser.add_argument("--draws", type=int, default=10)
    args = parser.parse_args()
    space = condition.load_space(args.model, read_card(args.model))
    reference = np.load(args.cache)["values"]
    out = {}
    for name in "DEF":
        box = paper_boxes()[name]
        ref_d = reference[condition.inside(reference, box), 0]

        def ks(draw) -> list[float]:
            return [float(ks_2samp(draw(np.random.default_rng(s)), ref_d).statistic) for s in range(args.draws)]

        rows = {"own_grains": ks(lambda rng: condition.draw_targets(space, box, 200, rng, groups=np.ones(3, bool)).values[:, 0])}
        for width in (float(w) for w in args.widths.split(",")):
            condition.SIZE_KERNEL_WIDTH = width
            rows[f"kernel_{width}"] = ks(lambda rng: condition.draw_targets(space, box, 200, rng).values[:, 0])
            rows[f"kernel_{width}_grains"] = _effective_grains(space, condition.draw_targets(space, box, 200, np.random.default_rng(0)).values[:, 1:4])
        out[name] = {k: (round(v, 1) if isinstance(v, float) else [round(float(np.mean(v)), 3), round(float(np.max(v)), 3)])
                     for k, v in rows.items()}
    print(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
