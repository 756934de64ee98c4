"""`sandgen bench geometry`: grains per second of synth, metrics, the minimum sphere and meshing over n
synthetic grains, and the meshing outcome rates."""

from __future__ import annotations

import os
import time
from collections import Counter


def bench_geometry(n: int, seed: int = 0, calibration: str = "joint", progress: bool = False) -> dict:
    """Time each geometry stage over n stand-in grains (`sandgen synth`, seed `seed`).

    Returns
    -------
    {"n", "calibration", "machine": {cpus, load averages}, "synth", "metrics", "min_sphere", "meshing":
    {"seconds", "grains_per_s", "outcomes", "rates"}}; ValueError for an unknown calibration.
    """
    import numpy as np
    from tqdm import tqdm

    from sandgen.data.synth import CALIBRATIONS, synth_grains
    from sandgen.geometry.meshing import OUTCOMES, mesh_points
    from sandgen.geometry.metrics import batch_metrics
    from sandgen.geometry.sphere import min_sphere

    def rate(seconds: float) -> dict:
        return {"seconds": round(seconds, 3), "grains_per_s": round(n / seconds, 1)}

    if calibration not in CALIBRATIONS:
        raise ValueError(f"unknown calibration {calibration!r}: one of {', '.join(CALIBRATIONS)}")
    load_before = os.getloadavg()[0]
    t = time.perf_counter()
    verts, faces = synth_grains(n, seed, CALIBRATIONS[calibration])
    t_synth = time.perf_counter() - t

    t = time.perf_counter()
    batch_metrics([(v, faces) for v in verts])
    t_metrics = time.perf_counter() - t

    t = time.perf_counter()
    for v in verts:
        min_sphere(v)
    t_sphere = time.perf_counter() - t

    # Mesh the vertex clouds in a shuffled order per grain, as a generator's point output would come.
    rng = np.random.default_rng(seed)
    clouds = [v[rng.permutation(len(v))] for v in verts]
    outcomes = Counter()
    t = time.perf_counter()
    for cloud in tqdm(clouds, desc="meshing", unit="grain", disable=not progress):
        outcomes[mesh_points(cloud).outcome] += 1
    t_mesh = time.perf_counter() - t

    return {
        "n": n,
        "calibration": calibration,
        "machine": {"cpus": os.cpu_count(), "load_avg_1min_before": round(load_before, 2),
                    "load_avg_1min_after": round(os.getloadavg()[0], 2)},
        "synth": rate(t_synth),
        "metrics": rate(t_metrics),
        "min_sphere": rate(t_sphere),
        "meshing": {**rate(t_mesh), "outcomes": {k: outcomes[k] for k in OUTCOMES},
                    "rates": {k: round(outcomes[k] / n, 4) for k in OUTCOMES}},
    }
