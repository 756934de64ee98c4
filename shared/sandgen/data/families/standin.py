"""The stand-in F50-like family (sandgen.data.synth) in the families' interface: vertices in µm.

Its output is synth_grains's, unchanged but for the unit (mm -> µm); its size law is the paper's
gradation of D (the minimum-sphere diameter), not an equivalent-diameter law.
"""

from __future__ import annotations

import numpy as np

from sandgen.data.synth import ShapeParams, synth_grains


def generate(n: int, seed: int, params: ShapeParams = ShapeParams(), progress: bool = False):
    """n stand-in grains: synth_grains(n, seed, params) with vertices in µm.

    Returns
    -------
    vertices : (n, 600, 3) float64 in µm; faces : (1196, 3) int64, the 600-direction template's.
    """
    verts, faces = synth_grains(n, seed, params)
    return verts * 1e3, np.asarray(faces)
