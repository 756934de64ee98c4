"""What the collision hull's vertex count costs a Blender pour: one pour of the same grains per count.

    python scripts/experiments/hull_vertices_cost.py --grains 120 --counts 42,96,162,642 --json

Stand-in grains (sandgen synth) are poured into a 1.4 mm cylinder sized for about `--grains` of them,
with PourParams.hull_vertices set to each count in turn (the same seed, pool and container); the
Blender child's CPU seconds, the frames simulated and the porosity are reported per count.
"""

from __future__ import annotations

import argparse
import json
import math
import resource
import tempfile
from pathlib import Path

import numpy as np


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--grains", type=int, default=120)
    parser.add_argument("--counts", default="42,96,162,642")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()

    from sandgen.assembly.deposition import Container, PourParams
    from sandgen.assembly.pipeline import build_assembly
    from sandgen.assembly.selection import Filters, reference_pool
    from sandgen.data.folder import write_grain_folder
    from sandgen.data.synth import params_meta, synth_grains
    from sandgen.geometry.metrics import volume

    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        ref = Path(tmp) / "ref"
        verts, faces = synth_grains(4 * args.grains, args.seed)
        write_grain_folder(ref, [f"g{i:05d}" for i in range(len(verts))], [(v, faces) for v in verts],
                           {"kind": "synthetic", "seed": args.seed, **params_meta()})
        mean_volume = float(np.mean([volume(v, faces) for v in verts]))
        height = args.grains * mean_volume / (0.5 * math.pi * 0.7**2)
        container = Container(diameter_mm=1.4, height_mm=round(height, 4))
        pool, expected, _ = reference_pool(ref, Filters(), container.volume_mm3, args.seed)
        for count in (int(c) for c in args.counts.split(",")):
            before = resource.getrusage(resource.RUSAGE_CHILDREN)
            m = build_assembly(pool, container, args.seed, "stl", Path(tmp) / f"b{count}.zip",
                               params=PourParams(seed=args.seed, hull_vertices=count))
            after = resource.getrusage(resource.RUSAGE_CHILDREN)
            rows.append({"hull_vertices": count, "grains_poured": m["grains_poured"], "frames": m["pour"]["frames"],
                         "blender_cpu_s": round(after.ru_utime + after.ru_stime - before.ru_utime - before.ru_stime, 2),
                         "porosity": m["porosity"], "CN": m["CN"]})
    out = {"container_height_mm": container.height_mm, "expected_grains": expected, "pours": rows}
    print(json.dumps(out, indent=2) if args.json else "\n".join(
        f"{r['hull_vertices']:>4} hull vertices: {r['blender_cpu_s']} s CPU, {r['frames']} frames, "
        f"{r['grains_poured']} grains, porosity {r['porosity']}" for r in rows))


if __name__ == "__main__":
    main()
