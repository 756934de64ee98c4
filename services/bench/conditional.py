"""`sandgen bench conditional`: targeted against unconditional generation on the paper's ranges A to F.

Per range (a D range or a C/F/E region of f50_paper_tables.json):
- yield: in-box grains per sampled grain, targeted (sandgen.runtime.targeted) and unconditional (the
  same model with an empty mask), with the wall time per in-box grain of each;
- faithfulness: the KS of the in-box grains against a large synthetic reference's in-box grains (C, F
  and E for a size box, D for a shape box) below the 0.1 % critical value;
- memorisation (evaluation.memorisation): each in-box grain's Chamfer distance to its nearest training
  grain against the same distance for the reference's in-box grains, which no training saw.

The reference is `sandgen synth --n N --seed S` computed in memory (the same grains), its descriptors
and the in-box grains' vertices cached in `cache`.
"""

from __future__ import annotations

import json
import time
from pathlib import Path

import numpy as np

from sandgen.catalog.queries import GrainFilter
from sandgen.model.condition import descriptor_values, inside
from sandgen.geometry.stats import ks_critical
from sandgen.paths import PAPER_TABLES

RANGES = "ABCDEF"
MIN_YIELD = 0.5  # in-box grains per sampled grain, targeted
#: Ranges whose cost per in-box grain must be at least MIN_COST_RATIO times below the unconditional's.
COST_RANGES, MIN_COST_RATIO = "BCF", 20.0
MEMORISATION_GRAINS = 128  # in-box grains per set in the memorisation figure
MEMORISATION_POINTS = 128  # points per grain in it


def paper_boxes() -> dict[str, GrainFilter]:
    """The paper's assembly ranges A..F as boxes."""
    ranges = json.loads(PAPER_TABLES.read_text())["assemblies"]["ranges"]
    out = {}
    for name in RANGES:
        r = ranges[name]
        bounds = {}
        if "D_mm" in r:
            bounds |= {"d_min": r["D_mm"][0], "d_max": r["D_mm"][1]}
        for axis in "CFE":
            if axis in r:
                bounds |= {f"{axis.lower()}_min": r[axis][0], f"{axis.lower()}_max": r[axis][1]}
        out[name] = GrainFilter(**bounds).validate()
    return out


def is_size_box(box: GrainFilter) -> bool:
    return box.d_min is not None or box.d_max is not None


def synthetic_reference(n: int, seed: int, boxes: dict, cache: Path | None, keep: int = MEMORISATION_GRAINS) -> dict:
    """Descriptors (n, 5) of `sandgen synth --n n --seed seed` and up to `keep` in-box grains' vertices per
    box: {"values", "vertices": {name: (k, 600, 3)}}, read from `cache` (an .npz) when it holds this
    reference, else computed and written there."""
    if cache is not None and cache.is_file():
        data = np.load(cache)
        if int(data["n"]) == n and int(data["seed"]) == seed and all(f"v_{k}" in data for k in boxes):
            return {"values": data["values"], "vertices": {k: data[f"v_{k}"] for k in boxes}}
    from sandgen.data.synth import synth_grains
    from sandgen.geometry.metrics import batch_metrics

    verts, faces = synth_grains(n, seed)
    values = descriptor_values(batch_metrics([(v, faces) for v in verts]))
    kept = {k: verts[np.flatnonzero(inside(values, b))[:keep]] for k, b in boxes.items()}
    if cache is not None:
        cache.parent.mkdir(parents=True, exist_ok=True)
        np.savez(cache, n=n, seed=seed, values=values, **{f"v_{k}": v for k, v in kept.items()})
    return {"values": values, "vertices": kept}


def _ks(a: np.ndarray, b: np.ndarray) -> dict:
    from scipy.stats import ks_2samp

    bound = ks_critical(len(a), len(b))
    stat = float(ks_2samp(a, b).statistic)
    return {"statistic": round(stat, 4), "bound": round(bound, 4), "passed": stat < bound}


def _memorisation(generated: np.ndarray, heldout: np.ndarray, training: np.ndarray, seed: int) -> dict:
    """evaluation.memorisation of in-box generated grains against the training grains, with the
    reference's in-box grains (never trained on) as the baseline."""
    from sandgen.model.evaluation import _cd, memorisation, subsample_clouds

    rng = np.random.default_rng(seed)
    as_meshes = lambda arr: [(v, None) for v in arr]  # noqa: E731 (subsample_clouds reads vertices only)
    gen = subsample_clouds(as_meshes(generated), MEMORISATION_GRAINS, MEMORISATION_POINTS, rng)
    held = subsample_clouds(as_meshes(heldout), MEMORISATION_GRAINS, MEMORISATION_POINTS, rng)
    train = subsample_clouds(as_meshes(training), len(training), MEMORISATION_POINTS, rng)
    out = memorisation(_cd(gen, train).min(dim=1).values, None, _cd(held, train).min(dim=1).values)
    return {k: (round(v, 6) if isinstance(v, float) else v) for k, v in out.items()}


def bench_conditional(model_dir: Path | None, training_dir: Path, n: int = 200, unconditional_n: int = 3072,
                      reference_n: int = 100_000, reference_seed: int = 7001, seed: int = 4242,
                      ranges: str = RANGES, cache: Path | None = None, backend: str = "onnx",
                      threads: int | None = None, boxes: dict | None = None, progress: bool = False) -> dict:
    """The figures of the conditional-generation acceptance.

    Parameters
    ----------
    model_dir : a conditional model (None: the shipped one); training_dir : its training grains
    (the memorisation figure's training set); n : in-box grains wanted per range; unconditional_n :
    grains of the one unconditional draw whose in-box fractions give the unconditional yields;
    reference_n, reference_seed : the synthetic reference (a seed no training used); seed : the draws';
    boxes : {name: GrainFilter} in place of the paper's ranges. A box without training grains is
    reported with its error and the ranges the model knows.
    """
    from sandgen.data.folder import load_points
    from sandgen.runtime.pipeline import make_grains
    from sandgen.runtime.sampler import load_sampler
    from sandgen.runtime.targeted import make_targeted_grains

    from sandgen.model.condition import UnreachableBox

    boxes = boxes or {k: b for k, b in paper_boxes().items() if k in ranges}
    sampler = load_sampler(model_dir, backend=backend, threads=threads)
    if sampler.condition is None:
        raise ValueError(f"model {sampler.model_dir} is unconditional")
    reference = synthetic_reference(reference_n, reference_seed, boxes, cache)
    training = load_points(training_dir)

    t0 = time.perf_counter()
    plain = make_grains(sampler, unconditional_n, seed, progress=progress)
    plain_wall = time.perf_counter() - t0
    plain_values = descriptor_values([g.metrics for g in plain])

    rows = {}
    for i, (name, box) in enumerate(boxes.items()):
        t0 = time.perf_counter()
        try:
            found = make_targeted_grains(sampler, box, n, seed + 1 + i, progress=progress)
        except UnreachableBox as exc:
            rows[name] = {"box": box.as_params(), "error": str(exc), "ranges": exc.ranges}
            continue
        wall = time.perf_counter() - t0
        got = descriptor_values([g.metrics for g in found.grains])
        ref = reference["values"][inside(reference["values"], box)]
        hits_plain = int(inside(plain_values, box).sum())
        plain_cost = plain_wall / hits_plain if hits_plain else None
        cost = wall / len(found.grains) if found.grains else None
        axes = ("C", "F", "E") if is_size_box(box) else ("D",)
        column = {"D": 0, "C": 1, "F": 2, "E": 3}
        ks = {a: _ks(got[:, column[a]], ref[:, column[a]]) for a in axes} if len(got) and len(ref) else {}
        mem = None
        if len(found.grains) and len(reference["vertices"].get(name, [])):
            mem = _memorisation(np.stack([g.vertices for g in found.grains]), reference["vertices"][name], training, seed)
        rows[name] = {
            "box": box.as_params(), "kind": "size" if is_size_box(box) else "shape",
            "targeted": {**found.report(), "kept": len(found.grains), "wall_s": round(wall, 2),
                         "s_per_in_box_grain": None if cost is None else round(cost, 5)},
            "unconditional": {"attempts": unconditional_n, "hits": hits_plain,
                              "yield": round(hits_plain / unconditional_n, 5),
                              "s_per_in_box_grain": None if plain_cost is None else round(plain_cost, 5)},
            "cost_ratio": None if cost is None or plain_cost is None else round(plain_cost / cost, 1),
            "reference_in_box": int(len(ref)), "ks": ks, "memorisation": mem,
        }
        ratio = rows[name]["cost_ratio"]
        rows[name]["checks"] = {
            "yield": found.yield_ >= MIN_YIELD,
            "cost": None if name not in COST_RANGES else ratio is not None and ratio >= MIN_COST_RATIO,
            "ks": bool(ks) and all(k["passed"] for k in ks.values()),
        }
    return {"model_version": sampler.model_version, "model_dir": str(sampler.model_dir), "backend": backend,
            "guidance": sampler.guidance, "n": n, "seed": seed,
            "reference": {"n": reference_n, "seed": reference_seed, "command": f"sandgen synth --n {reference_n} --seed {reference_seed}"},
            "unconditional": {"n": unconditional_n, "wall_s": round(plain_wall, 2)}, "ranges": rows,
            "passed": all("checks" in r and all(v is not False for v in r["checks"].values()) for r in rows.values())}


def _fmt(v, spec: str) -> str:
    return "n/a" if v is None else format(v, spec)


def markdown_table(res: dict) -> str:
    """The report as a markdown table: one row per range."""
    lines = ["| range | box | yield targeted | yield unconditional | s per in-box grain (targeted / unconditional) "
             "| cost ratio | KS (bound) | memorisation ratio |", "|---|---|---|---|---|---|---|---|"]
    for name, r in res["ranges"].items():
        box = ", ".join(f"{k} {v:g}" for k, v in r["box"].items())
        if "error" in r:
            lines.append(f"| {name} | {box} | {r['error']} | | | | | |")
            continue
        t, u = r["targeted"], r["unconditional"]
        ks = "; ".join(f"{a} {k['statistic']:.3f} ({k['bound']:.3f}){'' if k['passed'] else ' FAIL'}"
                       for a, k in r["ks"].items())
        mem = r["memorisation"]["ratio"] if r["memorisation"] else None
        lines.append(f"| {name} | {box} | {100 * t['yield']:.1f} % ({t['hits']}/{t['attempts']}) | "
                     f"{100 * u['yield']:.2f} % ({u['hits']}/{u['attempts']}) | {_fmt(t['s_per_in_box_grain'], '.4f')} / "
                     f"{_fmt(u['s_per_in_box_grain'], '.4f')} | {_fmt(r['cost_ratio'], '.1f')} | {ks} | {_fmt(mem, '.2f')} |")
    return "\n".join(lines)
