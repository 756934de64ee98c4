"""`sandgen bench catalog`: insert rate and query latency over a catalog of stand-in grains on PostgreSQL.

The grains are `sandgen synth` grains with their real meshes and metrics. The rows go through the real insert path (sandgen.catalog.jobs.complete_batch, one transaction per
batch of 128, meshes encoded as stored); the queries go through a real `sandgen serve` process.
"""

from __future__ import annotations

import time

import numpy as np

from sandgen.config import Settings
from sandgen.testing.catalog import scratch_postgres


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


def _bench_settings(database_url: str) -> Settings:
    """Settings of a bench on this PostgreSQL catalog, with no worker."""
    if not database_url.split("+")[0].startswith("postgres"):
        raise RuntimeError("the catalog bench runs on PostgreSQL; pass a postgresql:// URL")
    return Settings(database_url=database_url, celery_broker_url=None, sandgen_embedded_worker=False)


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
    from services.api.server import ApiServer

    database_url = database_url or Settings().database_url
    if database_url is None:
        with scratch_postgres("sandgen_bench") as url:
            return run_catalog_bench(n_grains, n_requests, url, seed)
    settings = _bench_settings(database_url)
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


def _reference_grains(settings: Settings, n: int, seed: int):
    """n stand-in grains stored through the real insert path; their ids and metrics (bulk.Reference)."""
    from sqlalchemy import select

    from sandgen.catalog import jobs
    from sandgen.catalog.bulk import Reference
    from sandgen.catalog.db import session_scope
    from sandgen.catalog.models import Grain

    sizes = jobs.batch_sizes(n, 128)
    with session_scope(settings) as s:
        job_id = jobs.create_generation_job(s, n, {"bench": True}, "bench-synthetic", 128, list(range(len(sizes)))).id
    for index, size in enumerate(sizes):
        with session_scope(settings) as s:
            jobs.complete_batch(s, job_id, index, _stand_in_records(size, seed * 100_003 + index))
    cols = [Grain.id, *(getattr(Grain, c) for c in jobs.METRIC_COLUMNS)]
    with session_scope(settings) as s:
        rows = s.execute(select(*cols).where(Grain.job_id == job_id)).all()
    metrics = {key: np.array([r[k + 1] for r in rows]) for k, key in enumerate(jobs.METRIC_COLUMNS.values())}
    return Reference([r[0] for r in rows], metrics)


def _box(ref, fraction: float, rng: np.random.Generator) -> dict:
    """A D range and C/F/E region that holds about `fraction` of grains drawn like the reference."""
    m = ref.metrics
    a = float(rng.uniform(0.0, 0.2))
    box = {"c_min": float(np.quantile(m["C"], a)), "c_max": float(np.quantile(m["C"], a + 0.8)),
           "f_max": float(np.quantile(m["F"], 0.9)), "e_min": float(np.quantile(m["E"], 0.1))}
    inside = ((m["C"] >= box["c_min"]) & (m["C"] <= box["c_max"]) & (m["F"] <= box["f_max"])
              & (m["E"] >= box["e_min"]))
    width = min(1.0, fraction / inside.mean())
    u = float(rng.uniform(0.0, 1.0 - width))
    d = np.sort(m["D"][inside])
    box |= {"d_min": float(np.quantile(d, u)), "d_max": float(np.quantile(d, u + width))}
    return {k: round(v, 6) for k, v in box.items()}


def _plans(settings: Settings, box: dict) -> dict[str, list[str]]:
    """EXPLAIN (ANALYZE, BUFFERS) of the queries behind GET /grains and GET /stats for one box."""
    from sqlalchemy import func, select, text

    from sandgen.catalog import queries
    from sandgen.catalog.db import engine_for
    from sandgen.catalog.models import Grain

    flt = queries.GrainFilter(**box)
    middle = queries.encode_cursor((box["d_min"] + box["d_max"]) / 2, "00000000-0000-4000-8000-000000000000")
    statements = {
        "GET /grains first page": queries.page_statement(flt, 100),
        "GET /grains page after a cursor": queries.page_statement(flt, 100, middle),
        "GET /stats exact attempt": queries.exact_statement(flt, queries.EXACT_LIMIT),
        "GET /stats bucket-0 probe": queries.where(select(func.count()).select_from(Grain), flt)
        .where(Grain.sample_bucket == 0),
        "GET /stats sample (16 buckets)": queries.where(select(Grain.d, Grain.c, Grain.f, Grain.e), flt)
        .where(Grain.sample_bucket.in_(list(range(16)))),
        "GET /stats min and max": queries.where(select(func.min(Grain.d), func.max(Grain.d)), flt),
    }
    out = {}
    with engine_for(settings.catalog_url).connect() as conn:
        for name, stmt in statements.items():
            sql = str(stmt.compile(dialect=conn.dialect, compile_kwargs={"literal_binds": True}))
            out[name] = [r[0] for r in conn.execute(text("EXPLAIN (ANALYZE, BUFFERS) " + sql))]
    return out


def _bulk_load(settings: Settings, ref, n_rows: int, seed: int) -> dict:
    """COPY n_rows synthetic rows with the grains table's indexes and keys dropped (and the foreign keys
    that lean on them, such as grain_clumps'), then rebuild them."""
    import psycopg
    from tqdm import tqdm

    from sandgen.catalog.bulk import copy_rows, grain_index_definitions, synthetic_rows

    dsn = settings.catalog_url.replace("postgresql+psycopg://", "postgresql://", 1)
    with psycopg.connect(dsn) as conn:
        indexes = grain_index_definitions(conn)
        keys = conn.execute("SELECT conname, pg_get_constraintdef(oid) FROM pg_constraint "
                            "WHERE conrelid = 'grains'::regclass AND contype IN ('p', 'u')").fetchall()
        referencing = conn.execute("SELECT conrelid::regclass::text, conname, pg_get_constraintdef(oid) FROM pg_constraint "
                                   "WHERE confrelid = 'grains'::regclass AND contype = 'f'").fetchall()
        for table, name, _ in referencing:
            conn.execute(f'ALTER TABLE {table} DROP CONSTRAINT "{name}"')
        for name, _ in indexes:
            conn.execute(f'DROP INDEX "{name}"')
        for name, _ in keys:
            conn.execute(f'ALTER TABLE grains DROP CONSTRAINT "{name}"')
        t0 = time.perf_counter()
        chunks = synthetic_rows(ref, n_rows, seed + 1, "bench-synthetic")
        loaded = copy_rows(conn, tqdm(chunks, total=-(-n_rows // 100_000), desc="copy", unit="100k rows",
                                      leave=False, disable=None))
        conn.commit()
        copy_s = time.perf_counter() - t0
        conn.execute("SET maintenance_work_mem = '256MB'")
        for name, definition in keys:
            conn.execute(f'ALTER TABLE grains ADD CONSTRAINT "{name}" {definition}')
        for _, definition in indexes:
            conn.execute(definition)
        for table, name, definition in referencing:
            conn.execute(f'ALTER TABLE {table} ADD CONSTRAINT "{name}" {definition}')
        conn.commit()
        index_s = time.perf_counter() - t0 - copy_s
    return {"rows": loaded, "copy_s": copy_s, "rows_per_s": loaded / copy_s, "index_build_s": index_s}


def run_rows_bench(n_rows: int, n_requests: int, database_url: str | None, seed: int = 0,
                   n_reference: int = 2048, deep_walks: int = 10) -> dict:
    """Bulk-load n_rows synthetic rows (bulk.synthetic_rows) and time filtered GET /grains (first page
    and the page 100 cursors deep) and GET /stats over boxes matching 0.1 % to 10 % of the rows.

    Parameters
    ----------
    database_url : PostgreSQL URL (tables created if missing), None = a scratch database, dropped after;
    n_reference : stand-in grains stored for real, whose metrics the rows are drawn from and whose
    meshes the rows reference; deep_walks : boxes whose pages are followed 100 cursors deep.

    Returns
    -------
    {"rows", "rows_stored", "load": {...}, "latency": {endpoint: p50/p95/mean ms}, "stats_methods",
     "matched_fraction": {...}, "plans": {query: EXPLAIN lines}, "table_bytes", ...}
    """
    import httpx
    from sqlalchemy import func, select, text
    from tqdm import tqdm

    from sandgen.catalog.db import engine_for, session_scope, upgrade
    from sandgen.catalog.models import Grain
    from services.api.server import ApiServer

    database_url = database_url or Settings().database_url
    if database_url is None:
        with scratch_postgres("sandgen_rows") as url:
            return run_rows_bench(n_rows, n_requests, url, seed, n_reference, deep_walks)
    settings = _bench_settings(database_url)
    rng = np.random.default_rng(seed)
    try:
        upgrade(settings.catalog_url)
        ref = _reference_grains(settings, n_reference, seed)
        load = _bulk_load(settings, ref, n_rows, seed)
        with engine_for(settings.catalog_url).connect() as conn:
            conn.execution_options(isolation_level="AUTOCOMMIT").execute(text("VACUUM ANALYZE grains"))
            table_bytes = conn.execute(text("SELECT pg_total_relation_size('grains')")).scalar_one()
        with session_scope(settings) as s:
            stored = s.execute(select(func.count()).select_from(Grain)).scalar_one()
            distinct = s.execute(select(func.count(func.distinct(Grain.id)))).scalar_one()
        total = n_rows + len(ref.grain_ids)
        fractions = np.exp(rng.uniform(np.log(0.001), np.log(0.1), n_requests))
        boxes = [_box(ref, float(f), rng) for f in fractions]
        times: dict[str, list[float]] = {"GET /grains": [], "GET /grains page 100": [], "GET /stats": []}
        methods, matched = {"exact": 0, "sampled": 0}, []
        with ApiServer(settings) as server, httpx.Client(base_url=server.url, timeout=60) as client:
            client.get("/stats", params=boxes[0]).raise_for_status()  # warm-up
            for box in tqdm(boxes, desc="queries", leave=False, disable=None):
                for endpoint in ("/grains", "/stats"):
                    t = time.perf_counter()
                    r = client.get(endpoint, params=box)
                    times[f"GET {endpoint}"].append(1000 * (time.perf_counter() - t))
                    r.raise_for_status()
                body = r.json()
                methods[body["method"]] += 1
                matched.append(body["count"] / total)
            for box in tqdm(boxes[:deep_walks], desc="deep pages", leave=False, disable=None):
                cursor, page = None, 0
                while page < 100:
                    params = box | ({"cursor": cursor} if cursor else {})
                    t = time.perf_counter()
                    r = client.get("/grains", params=params)
                    ms = 1000 * (time.perf_counter() - t)
                    cursor, page = r.raise_for_status().json()["next_cursor"], page + 1
                    if cursor is None:
                        break
                if page == 100:
                    times["GET /grains page 100"].append(ms)
        plans = _plans(settings, boxes[int(np.argmax(fractions))])
        return {
            "rows": n_rows, "reference_grains": len(ref.grain_ids), "rows_stored": int(stored),
            "rows_expected": total, "lost": total - int(distinct), "duplicated": int(stored) - int(distinct),
            "database": "postgresql", "load": load, "table_bytes": int(table_bytes),
            "latency": {k: _percentiles(v) for k, v in times.items() if v},
            "stats_methods": methods,
            "matched_fraction": {"min": float(min(matched)), "median": float(np.median(matched)),
                                 "max": float(max(matched))},
            "plans": plans,
        }
    finally:
        engine_for(settings.catalog_url).dispose()
