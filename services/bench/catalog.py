"""`sandgen bench catalog`: insert rate and query latency over a catalog of stand-in grains on PostgreSQL.

The grains are `sandgen synth` grains with their real meshes and metrics. The rows go through the real
insert path (sandgen.catalog.jobs.complete_batch, one transaction per batch of 128, meshes encoded as
stored); the queries go through a real `sandgen serve` process. With `--rows N` (run_rows_bench) the
catalog is N bulk-loaded rows of two models instead, and every query, with and without `model=`, is
timed over as many requests as asked for (`--requests`, 200 by default: every p95 comes from at least
100 of them).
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


#: The two models the rows of `--rows` are split between: (registry name, version). The stand-in grains
#: stored for real are the first model's.
BENCH_MODELS = (("bench-a", "bench-a-v1"), ("bench-b", "bench-b-v1"))
#: Grains per page of the timed GET /grains requests (the API's default).
PAGE = 100


def _reference_grains(settings: Settings, n: int, seed: int, model: tuple[str, str]):
    """n stand-in grains stored through the real insert path as grains of `model` (name, version);
    their ids and metrics (bulk.Reference)."""
    from sqlalchemy import select

    from sandgen.catalog import jobs
    from sandgen.catalog.bulk import Reference
    from sandgen.catalog.db import session_scope
    from sandgen.catalog.models import Grain

    name, version = model
    sizes = jobs.batch_sizes(n, 128)
    with session_scope(settings) as s:
        job_id = jobs.create_generation_job(s, n, {"bench": True}, version, 128, list(range(len(sizes)))).id
    for index, size in enumerate(sizes):
        with session_scope(settings) as s:
            jobs.complete_batch(s, job_id, index, _stand_in_records(size, seed * 100_003 + index), model_name=name)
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


def _plans(settings: Settings, params: dict) -> dict[str, list[str]]:
    """EXPLAIN (ANALYZE, BUFFERS) of the statements behind GET /grains and GET /stats for one query
    (a box, with or without `model`): the very statements the routes run (queries.page_statement,
    exact_statement, measures_statement, ...)."""
    from sqlalchemy import func, select, text

    from sandgen.catalog import queries
    from sandgen.catalog.db import engine_for
    from sandgen.catalog.models import Grain

    flt = queries.GrainFilter(**params)
    middle = queries.encode_cursor((params["d_min"] + params["d_max"]) / 2, "00000000-0000-4000-8000-000000000000")
    statements = {
        "GET /grains first page": queries.page_statement(flt, PAGE),
        "GET /grains page after a cursor": queries.page_statement(flt, PAGE, middle),
        "GET /stats count up to the exact limit": queries.count_upto(flt, queries.EXACT_LIMIT + 1),
        "GET /stats bucket-0 probe": queries.probe_statement(flt),
        "GET /stats exact table": queries.exact_statement(flt, queries.EXACT_LIMIT),
        "GET /stats sample (16 buckets)": queries.measures_statement(flt, buckets=16),
        "GET /stats min and max": queries.where(select(func.min(Grain.d), func.max(Grain.d)), flt),
    }
    out = {}
    with engine_for(settings.catalog_url).connect() as conn:
        for name, stmt in statements.items():
            sql = str(stmt.compile(dialect=conn.dialect, compile_kwargs={"literal_binds": True}))
            out[name] = [r[0] for r in conn.execute(text("EXPLAIN (ANALYZE, BUFFERS) " + sql))]
    return out


def _model_rows(ref, n_rows: int, seed: int):
    """Chunks of n_rows synthetic rows, the first half (rounded up) the first bench model's, the rest
    the second's (each drawn from the reference with a seed of its own)."""
    from itertools import chain

    from sandgen.catalog.bulk import synthetic_rows

    counts = (n_rows - n_rows // 2, n_rows // 2)
    return chain.from_iterable(synthetic_rows(ref, n, seed + 1 + k, version, model_name=name)
                               for k, ((name, version), n) in enumerate(zip(BENCH_MODELS, counts)) if n)


def _bulk_load(settings: Settings, ref, n_rows: int, seed: int) -> dict:
    """COPY n_rows synthetic rows (of the two bench models) with the grains table's indexes and keys
    dropped (and the foreign keys that lean on them, such as grain_clumps'), then rebuild them."""
    import psycopg
    from tqdm import tqdm

    from sandgen.catalog.bulk import copy_rows, grain_index_definitions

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
        chunks = _model_rows(ref, n_rows, seed)
        loaded = copy_rows(conn, tqdm(chunks, total=-(-n_rows // 100_000) + 1, desc="copy", unit="100k rows",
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


def _page_cursor(settings: Settings, params: dict, page: int) -> str | None:
    """The cursor a client holds when it asks for page `page` (1 = the first) of PAGE grains of a query:
    that of the last grain of page `page` - 1, as the API encodes it; None when the query has fewer
    than `page` full pages."""
    from sqlalchemy import select

    from sandgen.catalog import queries
    from sandgen.catalog.db import session_scope
    from sandgen.catalog.models import Grain

    flt = queries.GrainFilter(**params)
    with session_scope(settings) as s:
        rows = s.execute(queries.where(select(Grain.d, Grain.id), flt).order_by(Grain.d, Grain.id)
                         .offset(page * PAGE - 1).limit(1)).all()  # the page's last grain: a full page
        if not rows:
            return None
        d, grain_id = s.execute(queries.where(select(Grain.d, Grain.id), flt).order_by(Grain.d, Grain.id)
                                .offset((page - 1) * PAGE - 1).limit(1)).one()
    return queries.encode_cursor(d, grain_id)


def _deep_queries(settings: Settings, ref, rng: np.random.Generator, n: int, page: int, total: int,
                  model: bool) -> list[dict]:
    """n queries (boxes, of one of the two models when `model`) with at least `page` full pages, each
    with the cursor of its page `page`; fewer when boxes that large are too rare to find."""
    share = total / len(BENCH_MODELS) if model else total
    lo = min(0.1, 1.5 * page * PAGE / share)
    out, tries = [], 0
    while len(out) < n and tries < 5 * n:
        tries += 1
        params = _box(ref, float(np.exp(rng.uniform(np.log(lo), np.log(0.1)))), rng)
        if model:
            params["model"] = BENCH_MODELS[len(out) % len(BENCH_MODELS)][0]
        cursor = _page_cursor(settings, params, page)
        if cursor is not None:
            out.append(params | {"cursor": cursor})
    return out


def _load_rows(settings: Settings, ref, n_rows: int, seed: int) -> dict:
    """Bulk-load the rows (_bulk_load), analyse the table, and count what it holds: {"load", "table_bytes",
    "stored", "distinct", "per_model"}."""
    from sqlalchemy import func, select, text

    from sandgen.catalog.db import engine_for, session_scope
    from sandgen.catalog.models import Grain

    load = _bulk_load(settings, ref, n_rows, seed)
    with engine_for(settings.catalog_url).connect() as conn:
        conn.execution_options(isolation_level="AUTOCOMMIT").execute(text("VACUUM ANALYZE grains"))
        table_bytes = conn.execute(text("SELECT pg_total_relation_size('grains')")).scalar_one()
    with session_scope(settings) as s:
        stored = s.execute(select(func.count()).select_from(Grain)).scalar_one()
        distinct = s.execute(select(func.count(func.distinct(Grain.id)))).scalar_one()
        per_model = dict(s.execute(select(Grain.model_name, func.count()).group_by(Grain.model_name)).all())
    return {"load": load, "table_bytes": int(table_bytes), "stored": int(stored), "distinct": int(distinct),
            "per_model": {str(k): int(v) for k, v in per_model.items()}}


def _time_requests(settings: Settings, boxes: list[dict], deep: dict[str, list[dict]], total: int,
                   per_model: dict[str, int]) -> tuple[dict, dict, dict]:
    """Each query of run_rows_bench through a real `sandgen serve` (after three untimed warm-up boxes):
    (times {query: [ms]}, stats methods {query: {exact, sampled}}, matched fractions {query: [fraction]})."""
    import httpx
    from tqdm import tqdm

    from services.api.server import ApiServer

    names = [name for name, _ in BENCH_MODELS]
    times: dict[str, list[float]] = {q: [] for q in (
        "GET /grains", "GET /grains?model=", "GET /stats", "GET /stats?model=", "GET /stats?model= (no box)",
        *deep)}
    methods = {q: {"exact": 0, "sampled": 0} for q in times if q.startswith("GET /stats")}
    matched: dict[str, list[float]] = {q: [] for q in methods}

    def timed(client, query: str, path: str, params: dict) -> None:
        t = time.perf_counter()
        r = client.get(path, params=params)
        times[query].append(1000 * (time.perf_counter() - t))
        body = r.raise_for_status().json()
        if query in methods:
            methods[query][body["method"]] += 1
            scope = total if "model" not in params else per_model.get(params["model"], 0)
            matched[query].append(body["count"] / max(scope, 1))

    with ApiServer(settings) as server, httpx.Client(base_url=server.url, timeout=60) as client:
        for box in boxes[:3]:  # warm-up: the server's first requests, not timed
            for path in ("/grains", "/stats"):
                client.get(path, params=box).raise_for_status()
        for i, box in enumerate(tqdm(boxes, desc="queries", leave=False, disable=None)):
            of_model = box | {"model": names[i % len(names)]}
            timed(client, "GET /grains", "/grains", box)
            timed(client, "GET /grains?model=", "/grains", of_model)
            timed(client, "GET /stats", "/stats", box)
            timed(client, "GET /stats?model=", "/stats", of_model)
            timed(client, "GET /stats?model= (no box)", "/stats", {"model": names[i % len(names)]})
        for query, queries_ in deep.items():
            for params in tqdm(queries_, desc="deep pages", leave=False, disable=None):
                timed(client, query, "/grains", params)
    return times, methods, matched


def run_rows_bench(n_rows: int, n_requests: int, database_url: str | None, seed: int = 0,
                   n_reference: int = 2048, deep_page: int = 100) -> dict:
    """Bulk-load n_rows synthetic rows (bulk.synthetic_rows) of two models (BENCH_MODELS, half each) and
    time, through a real `sandgen serve`, n_requests of each query:

    - `GET /grains` and `GET /stats` over boxes matching 0.1 % to 10 % of the rows (log-uniform), the
      same boxes with `model=` one of the two models (alternately);
    - `GET /stats?model=` with no box (every grain of one model);
    - `GET /grains` page `deep_page` of a box with that many pages (the request that carries the cursor
      of its page `deep_page` - 1), without and with `model=`.

    Parameters
    ----------
    database_url : PostgreSQL URL (tables created if missing), None = a scratch database, dropped after;
    n_reference : stand-in grains stored for real (as the first model's), whose metrics the rows are
    drawn from and whose meshes the rows reference; deep_page : the page of the deep-page query (>= 2).

    Returns
    -------
    {"rows", "rows_stored", "models": {name: rows}, "load": {...}, "latency": {query: p50/p95/mean ms and
     requests}, "stats_methods": {query: {exact, sampled}}, "matched_fraction": {query: {min, median, max}},
     "plans": {query: EXPLAIN lines}, "table_bytes", ...}
    """
    from sandgen.catalog.db import engine_for, upgrade

    if deep_page < 2:
        raise RuntimeError("the deep page is page 2 or later")
    database_url = database_url or Settings().database_url
    if database_url is None:
        with scratch_postgres("sandgen_rows") as url:
            return run_rows_bench(n_rows, n_requests, url, seed, n_reference, deep_page)
    settings = _bench_settings(database_url)
    rng = np.random.default_rng(seed)
    try:
        upgrade(settings.catalog_url)
        ref = _reference_grains(settings, n_reference, seed, BENCH_MODELS[0])
        loaded = _load_rows(settings, ref, n_rows, seed)
        total = n_rows + len(ref.grain_ids)
        fractions = np.exp(rng.uniform(np.log(0.001), np.log(0.1), n_requests))
        boxes = [_box(ref, float(f), rng) for f in fractions]
        deep = {f"GET /grains page {deep_page}": _deep_queries(settings, ref, rng, n_requests, deep_page, total, False),
                f"GET /grains?model= page {deep_page}": _deep_queries(settings, ref, rng, n_requests, deep_page, total,
                                                                      True)}
        times, methods, matched = _time_requests(settings, boxes, deep, total, loaded["per_model"])
        first = BENCH_MODELS[0][0]
        largest = boxes[int(np.argmax(fractions))]
        plans = {f"{name} (largest box)": lines for name, lines in _plans(settings, largest).items()}
        plans |= {f"{name} (largest box, model={first})": lines
                  for name, lines in _plans(settings, largest | {"model": first}).items()}
        stored, distinct = loaded["stored"], loaded["distinct"]
        return {
            "rows": n_rows, "reference_grains": len(ref.grain_ids), "rows_stored": stored,
            "rows_expected": total, "lost": total - distinct, "duplicated": stored - distinct,
            "models": loaded["per_model"],
            "database": "postgresql", "load": loaded["load"], "table_bytes": loaded["table_bytes"], "page": PAGE,
            "deep_page": deep_page,
            "latency": {k: _percentiles(v) for k, v in times.items() if v},
            "stats_methods": methods,
            "matched_fraction": {q: {"min": float(min(v)), "median": float(np.median(v)), "max": float(max(v))}
                                 for q, v in matched.items() if v},
            "plans": plans,
        }
    finally:
        engine_for(settings.catalog_url).dispose()
