"""`sandgen bench catalog`: insert rate and query latency over a catalog of stand-in grains on PostgreSQL.

The grains are `sandgen synth` grains with their real meshes and metrics. The rows go through the real insert path (sandgen.catalog.jobs.complete_batch, one transaction per
batch of 128, meshes encoded as stored); the queries go through a real `sandgen serve` process.
"""

from __future__ import annotations

import time

import numpy as np

from sandgen.config import Settings


def _stand_in_records(n: int, seed: int) -> list:
    """n real grains of the stand-in (`sandgen synth`, seed `seed`), measured as the worker measures
    generated grains: their meshes and metrics are what a catalog of that many grains stores."""
    from sandgen.catalog.jobs import GrainRecord
    from sandgen.data.synth import synth_grains
    from sandgen.geometry.metrics import batch_metrics

    verts, faces = synth_grains(n, seed)
    meshes = [(v, faces) for v in verts]
    return [GrainRecord(i, v, f, m) for i, ((v, f), m) in enumerate(zip(meshes, batch_metrics(meshes)))]


def _random_query(rng: np.random.Generator) -> dict:
    lo = float(rng.uniform(0.1, 0.3))
    c_lo = float(rng.uniform(0.2, 0.5))
    return {"d_min": round(lo, 4), "d_max": round(lo + float(rng.uniform(0.02, 0.1)), 4),
            "cfe": f"{c_lo:.3f}:{c_lo + 0.3:.3f},:{rng.uniform(0.3, 0.6):.3f},{rng.uniform(0, 0.2):.3f}:"}


def _percentiles(ms: list[float]) -> dict:
    a = np.asarray(ms)
    return {"p50_ms": float(np.percentile(a, 50)), "p95_ms": float(np.percentile(a, 95)),
            "mean_ms": float(a.mean()), "requests": int(a.size)}


def run_catalog_bench(n_grains: int, n_requests: int, database_url: str | None, seed: int = 0) -> dict:
    """Fill a catalog with n_grains stand-in grains and time filtered GET /grains and GET /stats.

    Parameters
    ----------
    database_url : PostgreSQL URL to use (its tables are created if missing); None = a scratch
        database on 127.0.0.1, dropped afterwards.

    Returns
    -------
    {"grains", "insert": {grains_per_s, seconds, bytes_per_grain}, "latency": {endpoint: p50/p95/mean ms},
     "matched": mean grains matched per GET /stats query}
    """
    import httpx
    from sqlalchemy import func, select, text
    from tqdm import tqdm

    from sandgen.catalog import jobs
    from sandgen.catalog.db import engine_for, session_scope, upgrade
    from sandgen.catalog.models import Grain
    from sandgen.testing.catalog import postgres_available, scratch_postgres
    from services.api.server import ApiServer

    database_url = database_url or Settings().database_url
    if database_url is None:
        if not postgres_available():
            raise RuntimeError("no PostgreSQL on 127.0.0.1:5432; pass --database-url")
        with scratch_postgres("sandgen_bench") as url:
            return run_catalog_bench(n_grains, n_requests, url, seed)
    if not database_url.split("+")[0].startswith("postgres"):
        raise RuntimeError("the catalog bench runs on PostgreSQL; pass a postgresql:// URL")
    settings = Settings(database_url=database_url, celery_broker_url=None, sandgen_embedded_worker=False)
    rng = np.random.default_rng(seed)
    try:
        upgrade(settings.catalog_url)
        sizes = jobs.batch_sizes(n_grains, 128)
        with session_scope(settings) as s:
            job = jobs.create_generation_job(s, n_grains, {"bench": True}, "bench-synthetic", 128,
                                             list(range(len(sizes))))
            job_id = job.id
        batches = [_stand_in_records(size, seed * 100_003 + index)
                   for index, size in enumerate(tqdm(sizes, desc="synth", unit="batch", leave=False, disable=None))]
        t0 = time.perf_counter()
        for index, records in enumerate(tqdm(batches, desc="insert", unit="batch", leave=False, disable=None)):
            with session_scope(settings) as s:
                jobs.complete_batch(s, job_id, index, records)
        insert_s = time.perf_counter() - t0
        with session_scope(settings) as s:
            mesh_bytes = s.execute(select(func.avg(func.length(Grain.mesh)))).scalar_one()
            stored = s.execute(select(func.count()).select_from(Grain)).scalar_one()
        # What autovacuum does to a table after bulk inserts: statistics, and the visibility map that
        # lets the (d) INCLUDE (c, f, e) index answer region queries without touching the heap.
        with engine_for(settings.catalog_url).connect() as conn:
            conn.execution_options(isolation_level="AUTOCOMMIT").execute(text("VACUUM ANALYZE grains"))
        latency, matched = {}, []
        with ApiServer(settings) as server, httpx.Client(base_url=server.url, timeout=30) as client:
            for endpoint in ("/grains", "/stats"):
                client.get(endpoint, params=_random_query(rng)).raise_for_status()  # warm-up
                times = []
                for _ in tqdm(range(n_requests), desc=endpoint, leave=False, disable=None):
                    params = _random_query(rng)
                    t = time.perf_counter()
                    r = client.get(endpoint, params=params)
                    times.append(1000 * (time.perf_counter() - t))
                    r.raise_for_status()
                    if endpoint == "/stats":
                        matched.append(r.json()["count"])
                latency[f"GET {endpoint}"] = _percentiles(times)
        return {
            "grains": n_grains,
            "grains_stored": int(stored),
            "database": "postgresql",
            "insert": {"grains_per_s": n_grains / insert_s, "seconds": insert_s,
                       "bytes_per_grain": float(mesh_bytes), "batch_size": 128},
            "latency": latency,
            "stats_matched_mean": float(np.mean(matched)),
            "grains_page_limit": 100,
        }
    finally:
        engine_for(settings.catalog_url).dispose()
