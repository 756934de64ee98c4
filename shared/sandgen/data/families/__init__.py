"""Families of synthetic sand that differ in kind, written as mesh folders (STL in µm) like scans.

``FAMILIES`` maps a family's name to its ``Family``: a generator ``generate(n, seed, params,
progress) -> (vertices (n, V, 3) float64 µm, faces (M, 3) int64)`` (all grains of a family share one
closed outward triangulation), its default parameters (a frozen dataclass) and a one-line
description. Adding a family is one entry. ``write_stl_folder`` writes a generated set as
``DIR/NAME.stl`` (binary STL in µm) with ``family.json``.

- ``standin``: the F50-like stand-in of sandgen.data.synth (spherical-harmonic radius field, 600
  vertices), for comparison.
- ``angular``: faceted polytopes with cleavage cuts, chips, notches and knobs, calibrated to The
  Sand Atlas's Hamburg sand (sandgen.data.families.angular).
- ``flaky``: flat, elongated superellipsoids with low bumps (sandgen.data.families.flaky).
"""

from __future__ import annotations

import json
from collections.abc import Callable
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from sandgen.data.families import angular, flaky, standin
from sandgen.data.synth import ShapeParams


@dataclass(frozen=True)
class Family:
    """One family: its generator, default parameters and a one-line description."""

    generate: Callable
    params: object
    description: str


FAMILIES: dict[str, Family] = {
    "standin": Family(standin.generate, ShapeParams(),
                      "the F50-like stand-in (spherical-harmonic radius field on 600 directions)"),
    "angular": Family(angular.generate, angular.AngularParams(),
                      "angular faceted grains with cuts, chips, notches and knobs (Hamburg-calibrated)"),
    "flaky": Family(flaky.generate, flaky.FlakyParams(),
                    "flat, elongated superellipsoids with low bumps"),
}


def get_family(name: str) -> Family:
    """The family called ``name``, or ValueError naming the known ones."""
    if name not in FAMILIES:
        raise ValueError(f"unknown family {name!r}: one of {', '.join(FAMILIES)}")
    return FAMILIES[name]


def generate_family(name: str, n: int, seed: int, progress: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """n grains of family ``name`` with its default parameters: vertices (n, V, 3) µm, faces (M, 3)."""
    family = get_family(name)
    return family.generate(n, seed, family.params, progress=progress)


def grain_names(n: int) -> list[str]:
    """File stems of n grains: grain_00000, grain_00001, ..."""
    return [f"grain_{i:05d}" for i in range(n)]


def write_stl_folder(out: Path, name: str, seed: int, vertices: np.ndarray, faces: np.ndarray,
                     progress: bool = False) -> dict:
    """Write a generated set as ``out/grain_XXXXX.stl`` (binary STL, µm) and ``out/family.json``.

    Parameters
    ----------
    out : folder (created; existing grain files of the same names are overwritten).
    name : family name; seed : its seed; vertices : (n, V, 3) µm; faces : (M, 3) int.

    Returns
    -------
    The family.json document (family, seed, n, unit "um", n_vertices, n_faces, description, parameters).
    """
    import trimesh
    from tqdm import tqdm

    family = get_family(name)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    faces = np.asarray(faces, dtype=np.int64)
    for stem, v in tqdm(list(zip(grain_names(len(vertices)), vertices)), desc=f"write {name}", unit="stl",
                        disable=not progress):
        trimesh.Trimesh(v, faces, process=False).export(out / f"{stem}.stl", file_type="stl")
    meta = {"family": name, "seed": int(seed), "n": int(len(vertices)), "unit": "um",
            "n_vertices": int(vertices.shape[1]), "n_faces": int(len(faces)), "description": family.description,
            "generator": f"sandgen.data.families.{name}", "parameters": asdict(family.params)}
    (out / "family.json").write_text(json.dumps(meta, indent=2) + "\n")
    return meta
