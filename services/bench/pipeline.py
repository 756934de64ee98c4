"""`sandgen bench pipeline`: grains end to end in service mode, from `POST /grains:generate` to `done`.

The bench starts everything itself: a scratch PostgreSQL database, a private redis-server, K
`sandgen worker` processes (Celery, one task at a time each) and `sandgen serve`. It posts the
grains (jobs of at most SANDGEN_MAX_GENERATE grains), polls the jobs until they finish, then reads
from the catalog what each batch spent per stage and counts the grains stored.
"""

from __future__ import annotations

import os
import tempfile
import time
from datetime import timezone
from pathlib import Path

from sandgen.config import Settings
from sandgen.testing.servers import descendants

STAGES = ("sample", "decode", "mesh", "measure", "encode", "insert")
CLOCK_TICKS = os.sysconf("SC_CLK_TCK")


def _cpu_s(pid: int) -> float:
    """User + system CPU seconds of pid and its live descendants."""
    total = 0.0
    for p in [pid, *descendants(pid)]:
        try:
            fields = Path(f"/proc/{p}/stat").read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        total += (int(fields[11]) + int(fields[12])) / CLOCK_TICKS  # utime, stime
    return total


def _machine_busy() -> tuple[float, float]:
    """(busy, total) CPU seconds of the whole machine since boot (/proc/stat)."""
    values = [int(x) for x in Path("/proc/stat").read_text().split("\n", 1)[0].split()[1:]]
    idle = values[3] + values[4]
    return (sum(values) - idle) / CLOCK_TICKS, sum(values) / CLOCK_TICKS


def _wait_ready(worker, wait_s: float) -> None:
    deadline = time.monotonic() + wait_s
    while time.monotonic() < deadline:
        if not worker.alive():
            raise RuntimeError(f"worker exited ({worker.proc.returncode}):\n{worker.log_tail()}")
        if " ready." in worker.log_tail(20_000):
            return
        time.sleep(0.3)
    raise RuntimeError(f"worker not ready after {wait_s} s:\n{worker.log_tail()}")


def _post_jobs(client, n: int, per_job: int, seed: int, steps: int | None, sampler: str | None) -> list[str]:
    ids, left, k = [], n, 0
    while left > 0:
        body = {"n": min(per_job, left), "seed": seed + k}
        body |= {"steps": steps} if steps else {}
        body |= {"sampler": sampler} if sampler else {}
        r = client.post("/grains:generate", json=body)
        if r.status_code != 202:
            raise RuntimeError(f"POST /grains:generate answered {r.status_code}: {r.text}")
        ids.append(r.json()["id"])
        left, k = left - body["n"], k + 1
    return ids


def _wait_jobs(client, ids: list[str], n: int, timeout_s: float) -> dict[str, dict]:
    from tqdm import tqdm

    deadline = time.monotonic() + timeout_s
    with tqdm(total=n, desc="grains", unit="grain", leave=False, disable=None) as bar:
        while True:
            jobs = {i: client.get(f"/jobs/{i}").raise_for_status().json() for i in ids}
            bar.update(sum(j["n_done"] for j in jobs.values()) - bar.n)
            if all(j["status"] in ("done", "failed") for j in jobs.values()):
                return jobs
            if time.monotonic() > deadline:
                raise RuntimeError(f"jobs not finished after {timeout_s} s: "
                                   + ", ".join(f"{j['status']} {j['n_done']}/{j['n_requested']}" for j in jobs.values()))
            time.sleep(0.5)


def _catalog_figures(settings: Settings, ids: list[str]) -> dict:
    """Stage sums, queue waits and grain counts of the jobs, read from the catalog."""
    from sqlalchemy import func, select

    from sandgen.catalog.db import session_scope
    from sandgen.catalog.models import Grain, Job, JobBatch

    with session_scope(settings) as s:
        created = {j.id: j.created_at for j in s.execute(select(Job).where(Job.id.in_(ids))).scalars()}
        batches = s.execute(select(JobBatch).where(JobBatch.job_id.in_(ids))).scalars().all()
        stored = s.execute(select(func.count()).select_from(Grain).where(Grain.job_id.in_(ids))).scalar_one()
        distinct = s.execute(select(func.count()).select_from(
            select(Grain.job_id, Grain.batch_index, Grain.sample_index).where(Grain.job_id.in_(ids))
            .distinct().subquery())).scalar_one()
        attempts = sum(b.attempts for b in batches)
    stage_s = {stage: 0.0 for stage in STAGES}
    waits = []
    for b in batches:
        for stage in STAGES:
            stage_s[stage] += float((b.timings or {}).get(stage, 0.0))
        if b.started_at is not None:
            start, made = b.started_at, created[b.job_id]
            if start.tzinfo is None:  # SQLite returns naive UTC
                start, made = start.replace(tzinfo=timezone.utc), made.replace(tzinfo=timezone.utc)
            waits.append((start - made).total_seconds())
    return {"stage_s": stage_s, "queue_wait_s": {"sum": sum(waits), "mean": sum(waits) / max(1, len(waits)),
                                                 "max": max(waits, default=0.0)},
            "batches": len(batches), "batches_timed": sum(1 for b in batches if b.timings),
            "attempts": attempts, "grains_stored": int(stored), "grains_distinct": int(distinct)}


def run_pipeline_bench(n: int, workers: int, threads: int | None = None, seed: int = 0, steps: int | None = None,
                       sampler: str | None = None, timeout_s: float = 7200.0) -> dict:
    """Time n grains end to end in service mode with `workers` worker processes.

    Parameters
    ----------
    threads : compute threads per worker (default: the machine's cores / workers, at least 1);
    steps, sampler : sampling settings of the request (default: the model's).

    Returns
    -------
    {"grains", "workers", "threads_per_worker", "seconds", "grains_per_s", "stage_s" (summed over
     workers), "stage_share", "queue_wait_s", "cpu": {...}, "grains_stored", "lost", "duplicated", ...}
    """
    import httpx

    from sandgen.catalog.db import upgrade
    from sandgen.testing.catalog import scratch_postgres
    from sandgen.testing.servers import RedisServer
    from services.api.server import ApiServer, CeleryWorker

    cores = os.cpu_count() or 1
    threads = threads or max(1, cores // workers)
    with tempfile.TemporaryDirectory(prefix="sandgen-pipeline-") as tmp, scratch_postgres("sandgen_pipeline") as url:
        logs = Path(tmp)
        redis = RedisServer(logs / "redis.log")
        procs = []
        try:
            settings = Settings(database_url=url, celery_broker_url=redis.url, sandgen_threads=threads,
                                sandgen_require_keys=False, sandgen_data_dir=logs / "data")
            upgrade(settings.catalog_url)
            procs = [CeleryWorker(settings, "generation", 1, logs / f"worker{k}.log") for k in range(workers)]
            server = ApiServer(settings, logs / "api.log")
            procs.append(server)
            for w in procs[:-1]:
                _wait_ready(w, 300)
            cpu0 = {p.pid: _cpu_s(p.pid) for p in procs}
            busy0, total0 = _machine_busy()
            with httpx.Client(base_url=server.url, timeout=60) as client:
                t0 = time.perf_counter()
                ids = _post_jobs(client, n, settings.sandgen_max_generate, seed, steps, sampler)
                jobs = _wait_jobs(client, ids, n, timeout_s)
                seconds = time.perf_counter() - t0
            cpu = {p.pid: _cpu_s(p.pid) - cpu0[p.pid] for p in procs}
            busy1, total1 = _machine_busy()
        finally:
            for p in procs:
                p.stop(timeout=30)
            redis.kill()
        figures = _catalog_figures(settings, ids)
    worker_cpu = sum(cpu[p.pid] for p in procs[:-1])
    busy_s = sum(figures["stage_s"].values())
    return {
        "grains": n, "workers": workers, "threads_per_worker": threads, "cores": cores,
        "jobs": len(ids), "jobs_done": sum(j["status"] == "done" for j in jobs.values()),
        "seconds": seconds, "grains_per_s": n / seconds,
        "stage_s": figures["stage_s"],
        "stage_share": {k: v / busy_s if busy_s else 0.0 for k, v in figures["stage_s"].items()},
        "stage_s_per_grain": {k: v / n for k, v in figures["stage_s"].items()},
        "queue_wait_s": figures["queue_wait_s"],
        "worker_idle_s": max(0.0, workers * seconds - busy_s),
        "cpu": {"workers_s": worker_cpu, "api_s": cpu[server.pid],
                "workers_cores_used": worker_cpu / seconds,
                "machine_busy_fraction": (busy1 - busy0) / (total1 - total0) if total1 > total0 else 0.0,
                "load_average": list(os.getloadavg())},
        "batches": figures["batches"], "batches_timed": figures["batches_timed"], "attempts": figures["attempts"],
        "grains_stored": figures["grains_stored"],
        "lost": n - figures["grains_distinct"],
        "duplicated": figures["grains_stored"] - figures["grains_distinct"],
    }
