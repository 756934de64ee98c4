"""`sandgen bench assembly`: wall time and grains per second of a ~250-grain pour and of a range-A pour
(~1,600 grains) by Blender gravity deposition.

Both pours use a 1.4 mm cylinder whose height is chosen so that container volume x BENCH_SOLID_FRACTION
/ mean grain volume of the selection is the asked count; the report gives the height, the selection's
expected count and the grains poured.
"""

from __future__ import annotations

import math
import os
import resource
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

RANGE_A = (0.1225, 0.14)
# Solid fraction the bench sizes its containers by: measured in 1.4 mm cylinders filled to 0.6-0.7 mm
# (porosity about 0.5 with the wall and floor layers), so that the pours hold about the asked counts.
BENCH_SOLID_FRACTION = 0.5


def _synth_reference(folder: Path, n: int, seed: int) -> None:
    from sandgen.data.folder import write_grain_folder
    from sandgen.data.synth import params_meta, synth_grains
    from sandgen.geometry.metrics import batch_metrics

    verts, faces = synth_grains(n, seed)
    meshes = [(v, faces) for v in verts]
    write_grain_folder(folder, [f"grain_{i:05d}" for i in range(n)], meshes,
                       {"kind": "synthetic", "seed": seed, **params_meta()}, metrics=batch_metrics(meshes))


def bench_assembly(reference: Path | None = None, synth_n: int = 40000, small: int = 250, large: int = 1600,
                   skip_large: bool = False, seed: int = 0, bar_for: Callable | None = None) -> dict:
    """Pour the small and the range-A selection of a grain folder (synthesised when None).

    Parameters
    ----------
    bar_for : (height_mm, label) -> (bar, update), a progress bar over the fill height and the pour's
    progress callback (None: no progress).

    Returns
    -------
    {"cpu_count", ["synth_seconds"], "small": {...}, "range_A": {...}}, a case's entry {"error", "seconds"}
    when its pour failed; ValueError when no grain of the folder matches a case.
    """
    import numpy as np

    from sandgen.assembly.deposition import Container, DepositionError
    from sandgen.assembly.pipeline import build_assembly
    from sandgen.assembly.selection import Filters, reference_pool
    from sandgen.data.folder import read_manifest

    tmp = None
    report: dict = {"cpu_count": os.cpu_count()}
    try:
        if reference is None:
            tmp = tempfile.TemporaryDirectory(prefix="sandgen-bench-")
            reference = Path(tmp.name) / "reference"
            t = time.time()
            _synth_reference(reference, synth_n, seed)
            report["synth_seconds"] = round(time.time() - t, 2)
        _, rows = read_manifest(reference)
        D, C, F, E, vol = (np.array([float(r[k]) for r in rows]) for k in ("D", "C", "F", "E", "volume"))
        cases = [("small", small, Filters())]
        if not skip_large:
            cases.append(("range_A", large, Filters(d_min=RANGE_A[0], d_max=RANGE_A[1])))
        for name, count, flt in cases:
            mask = flt.mask(D, C, F, E)
            if not mask.any():
                raise ValueError(f"no grain of {reference} matches {name}")
            radius = 0.7
            height = count * float(vol[mask].mean()) / (BENCH_SOLID_FRACTION * math.pi * radius ** 2)
            container = Container(diameter_mm=2 * radius, height_mm=round(height, 4))
            try:
                pool, expected, _ = reference_pool(reference, flt, container.volume_mm3, seed)
            except ValueError as exc:
                raise ValueError(f"{name}: {exc}") from None
            bar, update = bar_for(container.height_mm, name) if bar_for else (None, None)
            t = time.time()
            cpu0 = resource.getrusage(resource.RUSAGE_CHILDREN)
            with tempfile.TemporaryDirectory(prefix="sandgen-bench-out-") as out:
                try:
                    m = build_assembly(pool, container, seed, "stl", Path(out) / "bundle.zip", progress=update)
                except DepositionError as exc:
                    report[name] = {"error": str(exc), "seconds": round(time.time() - t, 2)}
                    continue
                finally:
                    if bar is not None:
                        bar.close()
            wall = time.time() - t
            cpu1 = resource.getrusage(resource.RUSAGE_CHILDREN)
            report[name] = {
                "container": {"diameter_mm": container.diameter_mm, "height_mm": container.height_mm},
                "expected_grains": expected, "grains_poured": m["grains_poured"], "grains": m["grains"],
                "waves": len(m["pour"]["waves"]), "frames": m["pour"]["frames"],
                "pour_seconds": m["pour"]["seconds"], "wall_seconds": round(wall, 2),
                # CPU time of the Blender child: on a shared machine the wall time also counts waiting.
                "blender_cpu_seconds": round(cpu1.ru_utime + cpu1.ru_stime - cpu0.ru_utime - cpu0.ru_stime, 2),
                "grains_per_second": round(m["grains_poured"] / wall, 3),
                "porosity": m["porosity"], "CN": m["CN"],
            }
    finally:
        if tmp is not None:
            tmp.cleanup()
    return report
