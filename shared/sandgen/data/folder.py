"""The grain folder: the one on-disk format for sets of grains.

    DIR/meta.json     {"kind": "synthetic"|"imported"|"generated", "unit": "mm", "count": N, ...}
    DIR/manifest.csv  name,D,C,F,E,volume,area,watertight,n_vertices[, extra columns]
    DIR/grains/NAME.ply  binary PLY, mm
"""

from __future__ import annotations

import csv
import json
import re
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from tqdm import tqdm

from sandgen.geometry.io import read_mesh, write_mesh
from sandgen.geometry.metrics import METRIC_KEYS, batch_metrics

KINDS = ("synthetic", "imported", "generated")
_NAME = re.compile(r"^[A-Za-z0-9][A-Za-z0-9._-]*$")


@dataclass
class GrainFolder:
    """A grain folder in memory: names, meshes (vertices mm, faces), manifest rows, meta."""

    names: list[str]
    meshes: list[tuple[np.ndarray, np.ndarray]]
    manifest: list[dict]
    meta: dict = field(default_factory=dict)


def _parse(value: str):
    """CSV cell -> bool, int, float or str."""
    if value in ("True", "False"):
        return value == "True"
    for cast in (int, float):
        try:
            return cast(value)
        except ValueError:
            pass
    return value


def write_grain_folder(
    directory: str | Path,
    names: Sequence[str],
    meshes: Sequence[tuple[np.ndarray, np.ndarray]],
    meta: dict,
    extra_columns: dict[str, Sequence] | None = None,
    metrics: Sequence[dict] | None = None,
    progress: bool = False,
) -> Path:
    """Write a grain folder (creates DIR and DIR/grains). Rewriting a folder replaces it: PLY files
    of DIR/grains that are not among ``names`` (left by an earlier, larger set) are removed.

    Parameters
    ----------
    directory : output folder.
    names : one file-safe name per grain (letters, digits, '.', '_', '-'), unique.
    meshes : (vertices (n, 3) mm, faces (m, 3)) per grain.
    meta : dict with at least "kind" (one of KINDS); "unit" and "count" are set here.
    extra_columns : optional {column: values per grain} appended to the manifest.
    metrics : optional precomputed grain_metrics dicts (computed here when None).
    progress : show a progress bar on stderr while writing the meshes.

    Returns
    -------
    The folder path.
    """
    names = list(names)
    if len(names) != len(meshes):
        raise ValueError(f"{len(names)} names for {len(meshes)} meshes")
    if len(set(names)) != len(names):
        raise ValueError("grain names must be unique")
    bad = [n for n in names if not _NAME.match(n)]
    if bad:
        raise ValueError(f"grain names must be file-safe, got {bad[:3]}")
    if meta.get("kind") not in KINDS:
        raise ValueError(f"meta['kind'] must be one of {KINDS}")
    extra_columns = dict(extra_columns or {})
    for col, values in extra_columns.items():
        if col in METRIC_KEYS or col == "name":
            raise ValueError(f"extra column '{col}' clashes with a manifest column")
        if len(values) != len(names):
            raise ValueError(f"extra column '{col}' has {len(values)} values for {len(names)} grains")
    rows = list(metrics) if metrics is not None else batch_metrics(meshes)

    out = Path(directory)
    (out / "grains").mkdir(parents=True, exist_ok=True)
    keep = {f"{name}.ply" for name in names}
    for stale in (out / "grains").glob("*.ply"):
        if stale.name not in keep:
            stale.unlink()
    for name, (v, f) in tqdm(zip(names, meshes), total=len(names), desc="write", unit="grain", disable=not progress):
        write_mesh(out / "grains" / f"{name}.ply", v, f)
    columns = ["name", *METRIC_KEYS, *extra_columns]
    with open(out / "manifest.csv", "w", newline="") as fh:
        writer = csv.writer(fh)
        writer.writerow(columns)
        for i, (name, row) in enumerate(zip(names, rows)):
            cells = [name] + [row[k] for k in METRIC_KEYS] + [extra_columns[c][i] for c in extra_columns]
            writer.writerow([repr(float(c)) if isinstance(c, (float, np.floating)) else c for c in cells])
    full_meta = {**meta, "unit": "mm", "count": len(names)}
    (out / "meta.json").write_text(json.dumps(full_meta, indent=2) + "\n")
    return out


def read_manifest(directory: str | Path) -> tuple[dict, list[dict]]:
    """(meta, manifest rows) of a grain folder without reading the meshes."""
    d = Path(directory)
    if not (d / "meta.json").is_file() or not (d / "manifest.csv").is_file():
        raise FileNotFoundError(f"{d} is not a grain folder (meta.json and manifest.csv expected)")
    meta = json.loads((d / "meta.json").read_text())
    with open(d / "manifest.csv", newline="") as fh:
        rows = [{k: (v if k == "name" else _parse(v)) for k, v in row.items()} for row in csv.DictReader(fh)]
    return meta, rows


def read_grain_folder(directory: str | Path) -> GrainFolder:
    """Read a grain folder written by write_grain_folder (meshes in manifest order)."""
    d = Path(directory)
    meta, rows = read_manifest(d)
    names = [str(r["name"]) for r in rows]
    meshes = [read_mesh(d / "grains" / f"{n}.ply") for n in names]
    return GrainFolder(names=names, meshes=meshes, manifest=rows, meta=meta)


def load_points(directory: str | Path) -> np.ndarray:
    """Vertex arrays of all grains of a folder.

    Returns
    -------
    (N, n, 3) float32 in mm; raises ValueError if the grains do not share one vertex count.
    """
    folder = read_grain_folder(directory)
    counts = {len(v) for v, _ in folder.meshes}
    if len(counts) != 1:
        raise ValueError(f"grains have different vertex counts: {sorted(counts)[:5]}")
    return np.stack([v for v, _ in folder.meshes]).astype(np.float32)


def manifest_descriptors(rows: list[dict]) -> dict[str, np.ndarray]:
    """{descriptor: (N,) float array} of the Sand Atlas descriptors a manifest holds (empty for
    folders written before they were measured); an empty cell reads as NaN."""
    from sandgen.geometry.stats import DESCRIPTOR_KEYS

    if not rows:
        return {}
    keys = [k for k in DESCRIPTOR_KEYS if all(k in r for r in rows)]
    return {k: np.array([float(r[k]) if r[k] != "" else np.nan for r in rows]) for k in keys}
