"""`sandgen bench catalog`: insert rate and query latency over a synthetic catalog on PostgreSQL.

The rows go through the real insert path (sandgen.catalog.jobs.complete_batch, one transaction per
batch of 128, meshes encoded as stored); the queries go through a real `sandgen serve` process.
"""

from __future__ import annotations

import os
import time

import numpy as np

from sandgen.config import Settings


def _synthetic_records(rng: np.random.Generator, n: int, templates: list) -> list:
    """n GrainRecords with log-normal D (mm) around 0.23 and Dirichlet C/F/E, meshes from templates."""
    from sandgen.catalog.jobs import GrainRecord

    d = rng.lognormal(np.log(0.22), 0.35, n)
    cfe = rng.dirichlet([4.6, 3.3, 2.1], n)
    out = []
    for i in range(n):
        v, f = templates[i % len(templates)]
        metrics = {"D": d[i], "C": cfe[i, 0], "F": cfe[i, 1], "E": cfe[i, 2], "volume": 0.5 * d[i] ** 3,
                   "area": 3.0 * d[i] ** 2, "watertight": True, "n_vertices": len(v)}
        out.append(GrainRecord(i, v * d[i], f, metrics))
    return out


def _templates(rng: np.random.Generator, k: int = 16) -> list:
    """k star-shaped 600-vertex grain meshes of unit size on the shared sphere template."""
    from sandgen.geometry.template import sphere_template

    t = sphere_template(600)
    return [(t.directions * (0.4 + 0.1 * rng.random((len(t.directions), 1))), t.faces) for _ in range(k)]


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
    """Fill a catalog with n_grains synthetic grains and time filtered GET /grains and GET /stats.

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
        templates = _templates(rng)
        sizes = jobs.batch_sizes(n_grains, 128)
        with session_scope(settings) as s:
            job = jobs.create_generation_job(s, n_grains, {"bench": True}, "bench-synthetic", 128,
                                             list(range(len(sizes))))
            job_id = job.id
        batches = [_synthetic_records(rng, size, templates) for size in sizes]
        t0 = time.perf_counter()
        for index, records in enumerate(tqdm(batches, desc="insert", unit="batch", leave=False, disable=None)):
            with session_scope(settings) as s:
                jobs.complete_batch(s, job_id, index, records)
        insert_s = time.perf_counter() - t0
        with session_scope(settings) as s:
            mesh_bytes = s.execute(select(func.avg(func.length(Grain.mesh)))).scalar_one()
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
            "database": "postgresql",
            "insert": {"grains_per_s": n_grains / insert_s, "seconds": insert_s,
                       "bytes_per_grain": float(mesh_bytes), "batch_size": 128},
            "latency": latency,
            "stats_matched_mean": float(np.mean(matched)),
            "grains_page_limit": 100,
        }
    finally:
        engine_for(settings.catalog_url).dispose()
