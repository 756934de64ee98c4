"""`sandgen bench clumps`: the accuracy of grains' multi-sphere clumps against their meshes."""

from __future__ import annotations

import time
from pathlib import Path


def bench_clumps(grains: Path | None = None, n: int = 500, accuracy: float | None = None,
                 progress: bool = False) -> dict:
    """Clump every grain at one accuracy: median and 95th percentile of the volume error, the inertia
    error (largest over the principal moments) and the surface distances; spheres per grain.

    Parameters
    ----------
    grains : a grain folder, or None for n stand-in grains (`sandgen synth --n n --seed 0`);
    accuracy : the clump accuracy (None: sandgen.dem.clumps.DEFAULT_ACCURACY).

    Returns
    -------
    The report; ValueError for an invalid accuracy, an unreadable folder, n < 1 or no grain clumped.
    """
    import numpy as np
    from tqdm import tqdm

    from sandgen.dem.clumps import DEFAULT_ACCURACY, DEFAULT_RESOLUTION, check_accuracy, make_clump

    acc = DEFAULT_ACCURACY if accuracy is None else accuracy
    try:
        check_accuracy(acc)
    except ValueError as exc:
        raise ValueError(f"--accuracy: {exc}") from None
    if grains is not None:
        from sandgen.data.folder import read_grain_folder

        try:
            folder = read_grain_folder(grains)
        except (OSError, ValueError) as exc:
            raise ValueError(str(exc)) from None
        meshes, ds, source = folder.meshes, [float(r["D"]) for r in folder.manifest], str(grains)
    else:
        from sandgen.data.synth import synth_grains
        from sandgen.geometry.sphere import min_sphere_diameter

        if n < 1:
            raise ValueError("--n must be at least 1")
        verts, faces = synth_grains(n, 0)
        meshes = [(v, faces) for v in verts]
        ds = [float(min_sphere_diameter(v)) for v in verts]
        source = f"sandgen synth --n {n} --seed 0"
    rows, t0 = [], time.time()
    for (v, f), d in tqdm(list(zip(meshes, ds)), desc="clumps", unit="grain", disable=not progress):
        try:
            rows.append(make_clump(v, f, acc, d_mm=d).errors)
        except ValueError as exc:
            rows.append({"error": str(exc)})
    seconds = time.time() - t0
    ok = [r for r in rows if "error" not in r]
    if not ok:
        raise ValueError("no grain could be clumped")

    def stats(key: str, absolute: bool = True) -> dict:
        x = np.array([r[key] for r in ok], dtype=np.float64)
        mag = np.abs(x) if absolute else x
        return {"median": float(np.median(mag)), "p95": float(np.percentile(mag, 95)), "max": float(mag.max()),
                "mean": float(mag.mean())}

    return {
        "source": source, "grains": len(rows), "failed": len(rows) - len(ok), "accuracy": acc,
        "resolution": DEFAULT_RESOLUTION,
        "spheres_per_grain": stats("n_spheres", absolute=False),
        "volume_error_abs": stats("volume_error"), "volume_error_signed_median": float(np.median([r["volume_error"] for r in ok])),
        "inertia_error": stats("inertia_error"),
        "surface_mean_d": stats("surface_mean_d"), "surface_max_d": stats("surface_max_d"),
        "seconds_per_grain": round(seconds / len(rows), 4),
    }
