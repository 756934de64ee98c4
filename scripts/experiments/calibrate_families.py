"""Sand Atlas descriptors of the synthetic sand families next to The Sand Atlas's Hamburg sand.

For each family: N grains (seed S) are generated and written as STL files in µm, imported with
sandgen.data.importer (``sandgen import --unit um``) into a temporary grain folder, and the medians
and 10-90 % ranges of equivalent diameter (µm), true sphericity, convexity, flatness and elongation
are printed for the source meshes (the import manifest's *_before columns, measured on the meshes
as read) and for the imported 600-vertex forms, beside the Hamburg table (rows with sphericity above
1 dropped). ``--folder FAMILY=DIR`` reads an existing import of ``sandgen synth-sand`` output
instead of generating. ``--probe`` changes a family's parameters (calibration).

    python scripts/experiments/calibrate_families.py --n 1542 --seed 0
    python scripts/experiments/calibrate_families.py --folder angular=/work/data/angular --folder flaky=/work/data/flaky --json
    python scripts/experiments/calibrate_families.py --families angular --n 400 --probe '{"chips_max": 6}' --source-only
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time
from dataclasses import asdict, replace
from pathlib import Path

import numpy as np

from sandgen.data.families import FAMILIES, get_family, write_stl_folder
from sandgen.data.families.common import descriptors, spread
from sandgen.data.folder import read_manifest
from sandgen.data.sand_atlas import load_reference

KEYS = ("equivalent_diameter", "sphericity", "convexity", "flatness", "elongation")
LABELS = {"equivalent_diameter": "ED (µm)", "sphericity": "sphericity", "convexity": "convexity",
          "flatness": "flatness", "elongation": "elongation"}


def hamburg() -> dict:
    """Spreads of the Hamburg table (ED in µm)."""
    _, table = load_reference("hamburg")
    return {k: spread(table[k] * (1e3 if k == "equivalent_diameter" else 1.0)) for k in KEYS}


def from_manifest(directory: Path) -> tuple[dict, dict, int]:
    """(source spreads, imported spreads, grain count) of an imported grain folder's manifest."""
    _, rows = read_manifest(directory)

    def column(key: str, suffix: str) -> np.ndarray:
        if key == "equivalent_diameter":  # from the volume (mm^3), in µm
            return np.cbrt(6.0 * np.array([r[f"volume{suffix}"] for r in rows]) / np.pi) * 1e3
        return np.array([r[f"{key}{suffix}"] for r in rows], dtype=np.float64)

    return ({k: spread(column(k, "_before")) for k in KEYS}, {k: spread(column(k, "")) for k in KEYS}, len(rows))


def measure_family(name: str, n: int, seed: int, probe: dict, source_only: bool) -> dict:
    """Generate, write, import and measure one family."""
    from sandgen.data.importer import import_folder

    family = get_family(name)
    params = replace(family.params, **probe)
    t0 = time.perf_counter()
    verts, faces = family.generate(n, seed, params)
    out = {"family": name, "n": n, "seed": seed, "probe": probe, "parameters": asdict(params),
           "n_vertices": int(verts.shape[1]), "generate_s": round(time.perf_counter() - t0, 1)}
    if source_only:
        out["source"] = {k: spread(v) for k, v in descriptors(verts, faces).items()}
        return out
    with tempfile.TemporaryDirectory(prefix="sandgen-families-") as tmp:
        stl, grains = Path(tmp) / "stl", Path(tmp) / "grains"
        write_stl_folder(stl, name, seed, verts, faces)
        t0 = time.perf_counter()
        report = import_folder(stl, grains, unit="um")
        out["import_s"] = round(time.perf_counter() - t0, 1)
        out["import"] = {"imported": len(report.imported), "skipped": len(report.errors), "errors": report.errors[:5]}
        out["source"], out["imported"], _ = from_manifest(grains)
    return out


def _cell(s: dict, key: str) -> str:
    f = "{:.0f}" if key == "equivalent_diameter" else "{:.3f}"
    return f"{f.format(s['median'])} ({f.format(s['p10'])}-{f.format(s['p90'])})"


def table(ref: dict, results: list[dict]) -> str:
    """A markdown table: Hamburg, then each family's source meshes and imported forms."""
    lines = ["| | " + " | ".join(LABELS[k] for k in KEYS) + " |", "|---" * (len(KEYS) + 1) + "|",
             "| Hamburg sand (The Sand Atlas, 11 µm) | " + " | ".join(_cell(ref[k], k) for k in KEYS) + " |"]
    for r in results:
        for part, label in (("source", f"source meshes, {r['n_vertices']} vertices"), ("imported", "after import, 600 vertices")):
            if part in r:
                lines.append(f"| {r['family']}, {label} | " + " | ".join(_cell(r[part][k], k) for k in KEYS) + " |")
    return "\n".join(lines)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--families", default="angular,flaky", help=f"comma-separated, of {', '.join(FAMILIES)}")
    ap.add_argument("--n", type=int, default=1542, help="grains per family")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--probe", default="{}", help="JSON of parameter changes (applied to every family listed)")
    ap.add_argument("--source-only", action="store_true", help="measure the generated meshes only (no files, no import)")
    ap.add_argument("--folder", action="append", default=[], metavar="FAMILY=DIR",
                    help="read an imported grain folder of synth-sand output instead of generating")
    ap.add_argument("--json", action="store_true", help="print one JSON document")
    args = ap.parse_args()
    ref = hamburg()
    results = []
    for item in args.folder:
        name, sep, directory = item.partition("=")
        if not sep:
            ap.error(f"--folder takes FAMILY=DIR, got {item!r}")
        get_family(name)
        source, imported, count = from_manifest(Path(directory))
        meta_path = Path(directory).parent / f"{Path(directory).name}-stl" / "family.json"
        results.append({"family": name, "folder": directory, "n": count, "n_vertices": None, "source": source,
                        "imported": imported})
        if meta_path.is_file():
            results[-1]["n_vertices"] = json.loads(meta_path.read_text())["n_vertices"]
    if not args.folder:
        probe = json.loads(args.probe)
        for name in args.families.split(","):
            results.append(measure_family(name.strip(), args.n, args.seed, probe, args.source_only))
    if args.json:
        print(json.dumps({"hamburg": ref, "families": results}, indent=2))
    else:
        print(table(ref, results))


if __name__ == "__main__":
    main()
