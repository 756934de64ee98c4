"""`sandgen bench cost`: the worker CPU one API key can cause in an hour, with no box and with the
narrowest box the API accepts.

A key's work is metered in work units of what is sampled (sandgen.security.quota): in any hour it is
at most its hourly budget (the jobs it made in that hour) plus its queued-work cap (what was queued
before). The bench measures the worker's CPU seconds per grain sampled for both requests, through the
worker's own batch function (services.worker.generation.sample_batch), and multiplies by the grains
sampled those units pay for. The narrowest box is a
point: every bound of D, C, F, E and convexity set to one training grain's value, which the API
accepts (a training grain lies in it) and the model never hits, so each grain asked for costs its
whole attempt cap.
"""

from __future__ import annotations

import time


def narrowest_box(model_dir) -> dict:
    """The box of zero width at the model's median-D training grain (all five descriptors), as
    GrainFilter bounds; checked as the API checks a box (services.worker.job_maker.check_box)."""
    import numpy as np

    from sandgen.catalog.queries import GrainFilter
    from services.worker.job_maker import check_box, condition_space

    reference = condition_space(model_dir).reference  # D C F E convexity
    grain = reference[np.argsort(reference[:, 0])[len(reference) // 2]]
    box = {f"{axis}_{side}": float(value) for axis, value in zip(("d", "c", "f", "e", "convexity"), grain)
           for side in ("min", "max")}
    check_box(model_dir, GrainFilter(**box))
    return box


def _cpu_of_batch(settings, params: dict, n: int, seed: int) -> dict:
    """CPU and wall seconds of one worker batch, and its grains sampled."""
    from services.worker.generation import sample_batch

    c0, w0 = time.process_time(), time.perf_counter()
    sample = sample_batch(settings, params, n, seed)
    cpu, wall = time.process_time() - c0, time.perf_counter() - w0
    sampled = sample.sampled if sample.sampled is not None else n
    return {"n": n, "sampled": sampled, "stored": len(sample.records), "cpu_s": round(cpu, 3),
            "wall_s": round(wall, 3), "cpu_s_per_sampled": cpu / sampled}


def run_cost_bench(n_plain: int = 64, n_narrow: int = 4, seed: int = 0) -> dict:
    """CPU per grain sampled with no box (n_plain grains) and with the narrowest box (n_narrow grains,
    n_narrow x the attempt cap sampled), and the CPU hours one key can cause in an hour with each.

    Returns
    -------
    {"settings", "plain", "narrowest" (with its "box"), "per_key_hour", "cpu_per_sampled_ratio",
     "ratio" (narrowest over plain, CPU hours one key can cause in an hour)}
    """
    from sandgen.config import Settings
    from sandgen.security.quota import attempts_per_grain, unit_cost
    from services.worker.generation import _sampler

    settings = Settings(sandgen_threads=1)
    model_dir = settings.resolve_model(None)
    box = narrowest_box(model_dir)
    _sampler(str(model_dir), settings.sandgen_backend, settings.sandgen_threads)  # loaded outside the timing
    _cpu_of_batch(settings, {}, 4, seed + 1)  # warm-up: first meshing and network calls
    plain = _cpu_of_batch(settings, {}, n_plain, seed)
    narrow = _cpu_of_batch(settings, {"box": box}, n_narrow, seed) | {"box": box}
    per_hour, cap = settings.sandgen_max_sampled_per_hour, settings.sandgen_max_queued_grains
    units_in_an_hour = per_hour + cap  # this hour's jobs, and what was queued before it

    def hour(row: dict, targeted: bool) -> dict:
        sampled = units_in_an_hour // unit_cost(targeted)
        return {"work_units": units_in_an_hour, "grains_sampled": sampled,
                "grains_asked": sampled // attempts_per_grain(targeted),
                "cpu_hours": round(sampled * row["cpu_s_per_sampled"] / 3600, 3)}

    per_key_hour = {"plain": hour(plain, False), "narrowest": hour(narrow, True)}
    per_sampled_ratio = narrow["cpu_s_per_sampled"] / plain["cpu_s_per_sampled"]
    for row in (plain, narrow):
        row["cpu_s_per_sampled"] = round(row["cpu_s_per_sampled"], 5)
    return {"settings": {"model": str(model_dir), "backend": settings.sandgen_backend, "threads": 1,
                         "max_sampled_per_hour": per_hour, "max_queued_grains": cap,
                         "attempts_per_grain_in_a_box": attempts_per_grain(True),
                         "units_per_grain_sampled_in_a_box": unit_cost(True)},
            "plain": plain, "narrowest": narrow, "per_key_hour": per_key_hour,
            "cpu_per_sampled_ratio": round(per_sampled_ratio, 3),
            "ratio": round(per_key_hour["narrowest"]["cpu_hours"] / per_key_hour["plain"]["cpu_hours"], 3)}
