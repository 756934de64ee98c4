"""`sandgen bench resolution`: how the shape descriptors of the stand-in depend on mesh resolution.

The shape model is a field on the sphere (sandgen.data.synth), so the same grains can be evaluated
on the 600-vertex template and on a finer one. The difference, fine minus 600 vertices, is the bias
of a 600-vertex form against a scan that resolves the same surface.
"""

from __future__ import annotations

import numpy as np

from sandgen.data.synth import ShapeParams, synth_grains
from sandgen.geometry.metrics import batch_metrics

KEYS = ("C", "F", "E", "flatness", "elongation", "sphericity", "convexity")
_CHUNK = 32  # fine meshes measured together (memory bound)


def _measure(verts: np.ndarray, faces: np.ndarray) -> dict[str, np.ndarray]:
    rows = []
    for lo in range(0, len(verts), _CHUNK):
        rows += batch_metrics([(v, faces) for v in verts[lo : lo + _CHUNK]])
    return {k: np.array([r[k] for r in rows]) for k in KEYS}


def resolution_bias(n: int = 400, seed: int = 0, fine: int = 10242, shape: ShapeParams = ShapeParams(),
                    progress: bool = False) -> dict:
    """Descriptors of the same n stand-in grains at 600 vertices and at ``fine`` vertices.

    Parameters
    ----------
    n : grains; seed : synth seed; fine : vertices of the fine template.

    Returns
    -------
    {"n", "seed", "vertices": [600, fine], "descriptors": {key: {"median_600", "median_fine",
    "bias_median" (median over grains of fine - 600), "bias_p5", "bias_p95"}}} for C, F, E and the
    Sand Atlas descriptors.
    """
    from tqdm import tqdm

    out = {}
    sets = []
    for n_vertices in tqdm((600, fine), desc="resolution", unit="template", disable=not progress):
        verts, faces = synth_grains(n, seed, shape, n_vertices=n_vertices)
        sets.append(_measure(verts, faces))
    coarse, refined = sets
    for k in KEYS:
        diff = refined[k] - coarse[k]
        out[k] = {"median_600": float(np.median(coarse[k])), "median_fine": float(np.median(refined[k])),
                  "bias_median": float(np.median(diff)), "bias_p5": float(np.percentile(diff, 5)),
                  "bias_p95": float(np.percentile(diff, 95))}
    return {"n": n, "seed": seed, "vertices": [600, fine], "descriptors": out}


def bench_resolution(n: int = 400, seed: int = 0, fine: int = 10242, progress: bool = False) -> dict:
    """resolution_bias of the stand-in, beside the real sand's medians (The Sand Atlas, Ottawa, CC BY 4.0)
    under the key "real": {"reference": its description, "medians": {descriptor: median}}."""
    from sandgen.data.sand_atlas import load_reference

    res = resolution_bias(n, seed, fine, progress=progress)
    info, atlas = load_reference("ottawa")
    res["real"] = {"reference": info, "medians": {k: float(np.median(atlas[k]))
                                                  for k in ("flatness", "elongation", "sphericity", "convexity")}}
    return res
