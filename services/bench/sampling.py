"""`sandgen bench sampling`: per-grain sampling cost of the paper's method against the default, and
quality against the number of steps K."""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
import torch

from sandgen.model.card import update_card
from sandgen.model.denoisers import UNet, n_parameters
from sandgen.model.presets import get_preset
from sandgen.runtime.pipeline import make_grains
from sandgen.runtime.sampler import load_sampler

BATCH = 128
CURVE_SUBSAMPLE = (128, 128)  # grains x points of the point-cloud metrics in the quality curve


def paper_step_cost(threads: int, timing_steps: int = 3, seed: int = 0, batch: int = BATCH) -> dict:
    """Seconds per denoising step of the paper's U-Net in torch fp32 at this batch (the paper's is 128;
    weights do not change the cost), and the implied per-grain cost of ancestral sampling over 1,000 steps."""
    torch.set_num_threads(threads)
    torch.manual_seed(seed)
    cfg = {k: v for k, v in get_preset("paper")["denoiser"].items() if k != "kind"}
    net = UNet(**{k: tuple(v) if isinstance(v, list) else v for k, v in cfg.items()}).eval()
    x = torch.randn(batch, 784)
    t = torch.randint(0, 1000, (batch,))
    with torch.no_grad():
        net(x, t)  # warm-up
        started = time.perf_counter()
        for _ in range(timing_steps):
            net(x, t)
        per_step = (time.perf_counter() - started) / timing_steps
    return {"backend": "torch", "precision": "fp32", "sampler": "ancestral", "steps": 1000, "batch_size": batch,
            "parameters": n_parameters(net), "timed_steps": timing_steps, "per_step_s": per_step,
            "per_grain_s": per_step * 1000 / batch}


def sampling_cost(sampler, steps: int, sampler_name: str, seed: int, batch: int = BATCH) -> float:
    """Measured seconds per grain of sampling and decoding one batch of grains."""
    sampler.sample(2, seed, steps=2, sampler=sampler_name)  # warm-up
    started = time.perf_counter()
    sampler.sample(batch, seed, steps=steps, sampler=sampler_name, batch_size=batch)
    return (time.perf_counter() - started) / batch


def _curve_row(grains, reference, sampler_name: str, steps: int, per_grain: float, seed: int) -> dict:
    from sandgen.model.evaluation import compare_grains

    manifest = [g.metrics for g in grains]
    res = compare_grains(manifest, [(g.vertices, g.faces) for g in grains], reference.manifest, reference.meshes,
                         n_grains=CURVE_SUBSAMPLE[0], n_points=CURVE_SUBSAMPLE[1], seed=seed)
    means = ("C_mean", "F_mean", "E_mean")
    return {"sampler": sampler_name, "steps": steps, "per_grain_s": per_grain,
            "worst_size_gap": max(abs(v) for v in res["size_rel_diff"].values()),
            "worst_shape_gap": max(abs(res["shape_abs_diff"][k]) for k in means),
            "out_of_range": res["generated"]["size"]["out_of_range"], "ks_D": res["ks"]["D"]["statistic"],
            "passed": res["acceptance"]["passed"], "failing": res["acceptance"]["failing"],
            "size_rel_diff": res["size_rel_diff"], "shape_abs_diff": {k: res["shape_abs_diff"][k] for k in means},
            "ks": {k: v["statistic"] for k, v in res["ks"].items()}, "point_cloud": res["point_cloud"]}


def suggest(curve: list[dict]) -> dict:
    """The cheapest (sampler, K) that passes the acceptance with a KS(D) within 0.02 of the best
    passing row; without a passing row, the row with the fewest failing figures, then the smallest
    KS(D) (the whole size distribution; the worst gap is the extreme grains of a few hundred)."""
    passing = [r for r in curve if r["passed"]]
    if passing:
        best_ks = min(r["ks_D"] for r in passing)
        pick = min((r for r in passing if r["ks_D"] <= best_ks + 0.02), key=lambda r: r["per_grain_s"])
    else:
        pick = min(curve, key=lambda r: (len(r["failing"]), r["ks_D"]))
    return {"sampler": pick["sampler"], "steps": pick["steps"], "passed": pick["passed"]}


def bench_sampling(model_dir: Path | None, reference_dir: Path, n: int = 512, ks=(250, 100, 50, 25, 10),
                   samplers=None, threads: int = 1, timing_steps: int = 3, seed: int = 0,
                   write_card: bool = False, progress: bool = False, batch: int = BATCH) -> dict:
    """The figures of `sandgen bench sampling` (see the module docstring); JSON-ready dict."""
    from sandgen.data.folder import read_grain_folder

    torch.set_num_threads(threads)
    sampler = load_sampler(model_dir, backend="onnx", threads=threads)
    names = samplers or [sampler.default_sampler]
    paper = paper_step_cost(threads, timing_steps, seed, batch)
    default_cost = sampling_cost(sampler, sampler.default_steps, sampler.default_sampler, seed, batch)
    default = {"backend": "onnx", "sampler": sampler.default_sampler, "steps": sampler.default_steps,
               "batch_size": batch, "per_grain_s": default_cost, "model_version": sampler.model_version}
    reference = read_grain_folder(reference_dir)
    curve = []
    for name in names:
        for k in ks:
            cost = sampling_cost(sampler, k, name, seed, batch)
            grains = make_grains(sampler, n, seed, steps=k, sampler_name=name, progress=progress)
            curve.append(_curve_row(grains, reference, name, k, cost, seed))
    result = {"threads": threads, "paper": paper, "default": default, "ratio": paper["per_grain_s"] / default_cost,
              "curve_grains": n, "curve_point_cloud_subsample": list(CURVE_SUBSAMPLE), "reference_dir": str(reference_dir), "curve": curve, "suggested": suggest(curve)}
    if write_card:
        chosen = next(r for r in curve if (r["sampler"], r["steps"]) == (result["suggested"]["sampler"], result["suggested"]["steps"]))
        update_card(sampler.model_dir, sampling={"default_steps": result["suggested"]["steps"],
                                                 "default_sampler": result["suggested"]["sampler"]},
                    bench_sampling={"threads": threads, "paper_per_grain_s": paper["per_grain_s"],
                                    "default_per_grain_s": chosen["per_grain_s"],
                                    "ratio": paper["per_grain_s"] / chosen["per_grain_s"],
                                    "curve": [{k: r[k] for k in ("sampler", "steps", "per_grain_s", "worst_size_gap",
                                                                 "worst_shape_gap", "out_of_range", "ks_D", "passed")}
                                              for r in curve]})
    return result
