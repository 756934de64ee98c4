"""`sandgen bench model-memory`: the resident memory one loaded model costs a worker process, and how
many models fit a worker's memory (SANDGEN_MODEL_CACHE keeps that many loaded: services.worker.model_cache).
"""

from __future__ import annotations

import os
from pathlib import Path


def rss_mb() -> float:
    """This process's resident set size in MB (Linux /proc; else the peak from getrusage)."""
    try:
        with open("/proc/self/status") as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1]) / 1024.0
    except OSError:
        pass
    import resource

    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def _measure(model_dir: str, copies: int, n: int, backend: str, threads: int, queue) -> None:
    """In the child: RSS with the worker's modules imported, then after each load and batch."""
    os.environ["OMP_NUM_THREADS"] = str(threads)
    try:
        import time

        from sandgen.runtime import load_sampler, pipeline
        from services.worker import generation  # noqa: F401  (what a worker has imported before any model)

        base = rss_mb()
        steps, kept = [], []
        for i in range(copies):
            t0 = time.perf_counter()
            sampler = load_sampler(Path(model_dir), backend=backend, threads=threads)
            loaded = rss_mb()
            t1 = time.perf_counter()
            pipeline.make_grains(sampler, n, seed=i)
            kept.append(sampler)  # every copy stays loaded, as in a full cache
            steps.append({"loaded_mb": loaded, "sampled_mb": rss_mb(), "load_s": t1 - t0,
                          "batch_s": time.perf_counter() - t1})
        queue.put({"base_mb": base, "steps": steps, "version": kept[0].model_version})
    except BaseException as exc:  # the parent reports it
        queue.put({"error": f"{type(exc).__name__}: {exc}"})


def model_memory(model_dir: str | Path, copies: int = 4, n: int = 128, backend: str = "onnx", threads: int = 1,
                 budget_mb: float = 1024.0, timeout_s: float = 600.0) -> dict:
    """Resident memory of loaded models in a fresh worker-like process.

    The child imports what a worker imports, then loads the model `copies` times (as many distinct
    models of its size would be) and samples a batch of n grains from each, keeping every one loaded.
    The first model also pays for the sampling pipeline's own first use (meshing, measuring), so the
    cost of one more model is the median increment of the later ones.

    Returns
    -------
    {"model_dir", "version", "backend", "threads", "n", "base_mb", "steps": [{"loaded_mb", "sampled_mb",
    "load_s", "batch_s"}], "first_model_mb", "per_model_mb", "budget_mb", "models_in_budget"}:
    models_in_budget is how many fit in `budget_mb` of worker memory after the first.
    """
    import multiprocessing as mp
    import statistics

    ctx = mp.get_context("spawn")
    queue = ctx.Queue()
    proc = ctx.Process(target=_measure, args=(str(model_dir), copies, n, backend, threads, queue))
    proc.start()
    import queue as queues
    import time

    deadline, result = time.monotonic() + timeout_s, None
    try:
        while result is None:
            try:
                result = queue.get(timeout=1.0)
            except queues.Empty:
                if not proc.is_alive():
                    raise RuntimeError(f"the measuring process exited ({proc.exitcode})") from None
                if time.monotonic() > deadline:
                    raise TimeoutError(f"no measure within {timeout_s:.0f} s") from None
    finally:
        proc.join(timeout=30)
        if proc.is_alive():
            proc.kill()
    if "error" in result:
        raise RuntimeError(result["error"])
    steps = result["steps"]
    first = steps[0]["sampled_mb"] - result["base_mb"]
    increments = [b["sampled_mb"] - a["sampled_mb"] for a, b in zip(steps, steps[1:])]
    per_model = statistics.median(increments) if increments else first
    room = budget_mb - result["base_mb"] - first
    fit = 0 if room < 0 else 1 + int(room // per_model) if per_model > 0 else copies
    return {"model_dir": str(model_dir), "version": result["version"], "backend": backend, "threads": threads, "n": n,
            "base_mb": result["base_mb"], "steps": steps, "first_model_mb": first, "per_model_mb": per_model,
            "budget_mb": budget_mb, "models_in_budget": fit}
