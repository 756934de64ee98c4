"""Real sand from The Sand Atlas: per-grain shape descriptors shipped as package data.

The Sand Atlas (Vego et al., arXiv:2502.07235) publishes per-grain tables of micro-CT scans under
CC BY 4.0. ``REFERENCES`` names the tables the package ships (``sandgen/reference/sand-atlas/``, with
their description json and a licence note); the descriptors are those of
``sandgen.geometry.metrics.ATLAS_KEYS``, computed with the same definitions.
"""

from __future__ import annotations

import csv
import json
from functools import lru_cache

import numpy as np

from sandgen.paths import SAND_ATLAS_DIR

#: name -> Sand Atlas id of the shipped table (file stem of its csv and json).
REFERENCES = {"ottawa": "ottawa-0000009", "hamburg": "hamburg-0000004"}
#: descriptor key -> csv column; lengths in the csv are in µm.
COLUMNS = {
    "axis_major": "Major Axis Length (µm)",
    "axis_middle": "Middle Axis Length (µm)",
    "axis_minor": "Minor Axis Length (µm)",
    "flatness": "Flatness (-)",
    "elongation": "Elongation (-)",
    "sphericity": "True Sphericity (-)",
    "convexity": "Convexity (-)",
    "equivalent_diameter": "Equivalent Diameter (µm)",
}
_LENGTHS = ("axis_major", "axis_middle", "axis_minor", "equivalent_diameter")
CITATION = ("The Sand Atlas (Vego et al., arXiv:2502.07235), CC BY 4.0; Ottawa sand scan: "
            "doi:10.1190/segam2012-1263.1")
#: name -> citation of the shipped table (The Sand Atlas and the table's publication).
CITATIONS = {
    "ottawa": CITATION,
    "hamburg": ("The Sand Atlas (Vego et al., arXiv:2502.07235), CC BY 4.0; Hamburg sand: "
                "doi:10.1007/s11440-021-01315-5"),
}


@lru_cache(maxsize=len(REFERENCES))
def _table(name: str) -> tuple[dict, dict]:
    if name not in REFERENCES:
        raise ValueError(f"unknown real-sand reference {name!r}: one of {', '.join(REFERENCES)}")
    stem = SAND_ATLAS_DIR / REFERENCES[name]
    meta = json.loads(stem.with_suffix(".json").read_text())
    with open(stem.with_suffix(".csv"), newline="", encoding="utf-8") as fh:
        rows = list(csv.DictReader(fh))
    data = {k: np.array([float(r[col]) for r in rows]) for k, col in COLUMNS.items()}
    keep = data["sphericity"] <= 1.0  # a few segmentation artefacts have sphericity above 1
    out = {k: (v[keep] * 1e-3 if k in _LENGTHS else v[keep]) for k, v in data.items()}
    for v in out.values():
        v.setflags(write=False)
    info = {"name": name, "atlas_id": REFERENCES[name], "title": meta.get("title"), "count": int(keep.sum()),
            "dropped": int((~keep).sum()), "microns_per_voxel": float(meta["microns_per_pixel"]),
            "licence": "CC BY 4.0", "citation": CITATIONS[name]}
    return info, out


def load_reference(name: str = "ottawa") -> tuple[dict, dict[str, np.ndarray]]:
    """A shipped Sand Atlas table.

    Parameters
    ----------
    name : one of REFERENCES.

    Returns
    -------
    info (name, atlas_id, title, count, dropped rows, microns_per_voxel, licence, citation) and
    {descriptor: (N,) read-only array}, lengths in mm; rows with sphericity above 1 are dropped.
    """
    info, data = _table(name)
    return dict(info), data
