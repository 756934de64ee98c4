"""`sandgen bench assembly-fidelity`: are assemblies of generated grains like assemblies of training
grains? The paper's final test (its range C in its container), made chance-aware: the band comes
from several pours of training grains with different seeds, not from a fixed tolerance."""

from __future__ import annotations

import json
import tempfile
import time
from pathlib import Path


def _paper_range_c() -> tuple[float, float]:
    from sandgen.paths import PAPER_TABLES

    tables = json.loads(PAPER_TABLES.read_text())
    lo, hi = tables["assemblies"]["ranges"]["C"]["D_mm"]
    return float(lo), float(hi)


def _pours(folder: Path, label: str, seeds: list[int], container, filters, progress: bool) -> list[dict]:
    from tqdm import tqdm

    from sandgen.assembly.deposition import DepositionError
    from sandgen.assembly.pipeline import build_assembly
    from sandgen.assembly.selection import reference_pool

    out = []
    for seed in tqdm(seeds, desc=label, unit="pour", disable=not progress):
        try:
            pool, expected, matching = reference_pool(folder, filters, container.volume_mm3, seed)
        except (OSError, ValueError) as exc:
            raise ValueError(f"{label} grains ({folder}): {exc}") from None
        t = time.time()
        with tempfile.TemporaryDirectory(prefix="sandgen-fidelity-") as tmp:
            try:
                m = build_assembly(pool, container, seed, "stl", Path(tmp) / "bundle.zip")
            except DepositionError as exc:
                out.append({"seed": seed, "error": str(exc)})
                continue
        out.append({"seed": seed, "grains": m["grains"], "porosity": m["porosity"],
                    "porosity_central": m["porosity_central"], "CN": m["CN"], "matching_grains": matching,
                    "wall_seconds": round(time.time() - t, 1)})
    return out


def bench_assembly_fidelity(training: Path, generated: Path, pours: int = 3, seed: int = 0, diameter: float = 1.4,
                            height: float = 2.5, progress: bool = False) -> dict:
    """Pour the paper's range C (D 0.35-0.3535 mm) into its container `pours` times with training grains
    and with generated grains (seeds seed, seed + 1, ...); the generated pours' mean porosity and mean
    coordination number must lie within the spread (min to max) of the training pours.

    Returns
    -------
    The report: "pours" per kind, and "failed" (the pours that failed) or "verdict" per figure and
    "holds"; ValueError for fewer than 3 pours, an invalid container or an unreadable folder.
    """
    import numpy as np

    from sandgen.assembly.deposition import Container
    from sandgen.assembly.selection import Filters

    if pours < 3:
        raise ValueError("--pours must be at least 3 (the band is the spread of the training pours)")
    container = Container(diameter_mm=diameter, height_mm=height)
    d_lo, d_hi = _paper_range_c()
    filters = Filters(d_min=d_lo, d_max=d_hi)
    seeds = list(range(seed, seed + pours))
    runs = {"training": _pours(training, "training", seeds, container, filters, progress),
            "generated": _pours(generated, "generated", seeds, container, filters, progress)}
    failed = [f"{k} seed {r['seed']}: {r['error']}" for k, rs in runs.items() for r in rs if "error" in r]
    report: dict = {"range": "C", "D_mm": [d_lo, d_hi],
                    "container": {"diameter_mm": diameter, "height_mm": height},
                    "training_folder": str(training), "generated_folder": str(generated), "pours": runs}
    if failed:
        report["failed"] = failed
        return report
    verdict = {}
    for key in ("porosity", "CN"):
        train = np.array([r[key] for r in runs["training"]])
        gen = np.array([r[key] for r in runs["generated"]])
        band = [float(train.min()), float(train.max())]
        verdict[key] = {"training_band": band, "training_mean": float(train.mean()),
                        "generated_mean": float(gen.mean()), "generated": gen.tolist(),
                        "generated_in_band": int(((gen >= band[0]) & (gen <= band[1])).sum()),
                        "holds": bool(band[0] <= gen.mean() <= band[1])}
    report["verdict"] = verdict
    report["holds"] = all(v["holds"] for v in verdict.values())
    return report
