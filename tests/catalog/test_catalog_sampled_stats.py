"""GET /stats's two answers, exact and sampled, against numpy on the same rows of a bulk-loaded catalog."""

import numpy as np
import pytest

from sandgen.catalog import queries
from sandgen.catalog.bulk import Reference, copy_rows, synthetic_rows
from sandgen.catalog.db import session_scope, upgrade
from sandgen.catalog.queries import GrainFilter
from sandgen.config import Settings
from sandgen.geometry.stats import summary
from sandgen.testing.catalog import scratch_postgres

N_ROWS = 30_000


@pytest.fixture(scope="module")
def loaded():
    """A PostgreSQL catalog of N_ROWS rows of model sand-m drawn from 256 measured stand-in grains,
    vacuumed; (settings, rows)."""
    import psycopg

    from sandgen.data.synth import synth_grains
    from sandgen.geometry.metrics import batch_metrics

    verts, faces = synth_grains(256, seed=5)
    metrics = batch_metrics([(v, faces) for v in verts])
    ref = Reference([f"{i:08x}-0000-4000-8000-000000000000" for i in range(256)],
                    {k: np.array([m[k] for m in metrics]) for k in metrics[0]})
    with scratch_postgres() as url:
        upgrade(url)
        with psycopg.connect(url.replace("postgresql+psycopg://", "postgresql://")) as conn:
            assert copy_rows(conn, synthetic_rows(ref, N_ROWS, seed=11, model_version="m", chunk=7_000,
                                                    model_name="sand-m")) == N_ROWS
            conn.commit()
            rows = np.array(conn.execute("SELECT d, c, f, e FROM grains").fetchall())
        with psycopg.connect(url.replace("postgresql+psycopg://", "postgresql://"), autocommit=True) as conn:
            conn.execute("VACUUM ANALYZE grains")  # the visibility map that index-only scans need
        yield Settings(database_url=url, celery_broker_url=None), rows


def _inside(rows, flt):
    keep = np.ones(len(rows), bool)
    for i, axis in enumerate("dcfe"):
        lo, hi = getattr(flt, f"{axis}_min"), getattr(flt, f"{axis}_max")
        keep &= (rows[:, i] >= lo if lo is not None else True) & (rows[:, i] <= hi if hi is not None else True)
    return rows[keep]


def test_small_matches_are_exact(loaded):
    settings, rows = loaded
    d = np.sort(rows[:, 0])
    flt = GrainFilter(d_min=float(d[1000]), d_max=float(d[4000]), c_min=0.2)
    want = summary(*_inside(rows, flt).T)
    with session_scope(settings) as s:
        got = queries.filtered_stats(s, flt)
    assert got["method"] == "exact" and got["count"] == want["count"] <= queries.EXACT_LIMIT
    for part in ("size", "shape"):
        for key, value in want[part].items():
            assert got[part][key] == pytest.approx(value, rel=1e-12), key


@pytest.mark.parametrize("target", [2_000, 6_000])
def test_large_matches_are_sampled_and_numpy_lies_within_the_bounds(loaded, monkeypatch, target):
    settings, rows = loaded
    monkeypatch.setattr(queries, "SAMPLE_TARGET", target)
    flt = GrainFilter(c_min=0.1, f_max=0.95)
    matched = _inside(rows, flt)
    want = summary(*matched.T)
    with session_scope(settings) as s:
        got = queries.filtered_stats(s, flt)
    assert len(matched) > queries.EXACT_LIMIT and got["method"] == "sampled"
    assert 0 < got["sample_fraction"] < 1 and got["sample_size"] >= 2
    lo, hi = got["bounds"]["count"]
    assert lo <= len(matched) <= hi
    assert got["size"]["min"] == want["size"]["min"] and got["size"]["max"] == want["size"]["max"]
    for part in ("size", "shape"):
        assert set(got["bounds"][part]) == set(want[part])
        for key, value in want[part].items():
            lo, hi = got["bounds"][part][key]
            assert lo <= value <= hi, (key, lo, value, hi)
            assert lo <= got[part][key] <= hi, key
    # The bounds are as tight as the sample allows: D10's interval spans the ranks 0.1 -+ z sigma,
    # sigma = sqrt(0.09 / m), of the matched grains; each end's own rank is a sample quantile's,
    # off by about sigma, so the span exceeds 2 z sigma by at most 3 sqrt(2) sigma (three sd).
    lo, hi = got["bounds"]["size"]["D10"]
    spanned = np.mean((matched[:, 0] >= lo) & (matched[:, 0] <= hi))
    sigma = np.sqrt(0.09 / got["sample_size"])
    assert spanned <= (2 * 3.8906 + 3 * np.sqrt(2)) * sigma


def _statements(settings, flt) -> list[str]:
    """The SQL statements filtered_stats runs for a filter."""
    from sqlalchemy import event

    from sandgen.catalog.db import engine_for

    seen = []

    def record(conn, cursor, statement, *args):
        seen.append(statement)

    engine = engine_for(settings.catalog_url)
    event.listen(engine, "before_cursor_execute", record)
    try:
        with session_scope(settings) as s:
            got = queries.filtered_stats(s, flt)
    finally:
        event.remove(engine, "before_cursor_execute", record)
    return got, seen


def test_a_set_just_over_the_limit_is_sampled_without_an_exact_attempt(loaded):
    """Bucket 0 of a set a little over EXACT_LIMIT holds about 10 grains, too few to rule out the exact
    answer: a count that stops at EXACT_LIMIT + 1 decides, and the exact aggregate never runs. A set
    just under the limit gets its whole exact answer, descriptor table included, from one statement."""
    settings, rows = loaded
    d = np.sort(rows[:, 0])
    over = GrainFilter(d_min=float(d[2000]), d_max=float(d[2000 + queries.EXACT_LIMIT + 500]))
    got, seen = _statements(settings, over)
    assert got["method"] == "sampled" and 0 < got["sample_fraction"] < 1
    assert not any("percentile_cont" in sql for sql in seen)
    assert any("LIMIT" in sql and "count(*)" in sql for sql in seen)
    within = GrainFilter(d_min=float(d[2000]), d_max=float(d[2000 + queries.EXACT_LIMIT - 500]))
    got, seen = _statements(settings, within)
    assert got["method"] == "exact" and got["count"] == queries.EXACT_LIMIT - 499
    exact = [sql for sql in seen if "percentile_cont" in sql]
    assert len(exact) == 1 and not any("string_agg" in sql for sql in seen)  # one statement; no row leaves it
    assert got["descriptors"]["undefined"] == 0 and 0 < got["descriptors"]["convexity_median"] < 1


@pytest.mark.parametrize("model", [None, "sand-m"])
def test_stats_read_the_covering_indexes_alone(loaded, model):
    """Every statement GET /stats runs on a region is an index-only scan with no heap fetch, with and
    without `model` (the indexes carry the descriptors the statistics read)."""
    from sqlalchemy import text

    settings, rows = loaded
    d = np.sort(rows[:, 0])
    flt = GrainFilter(d_min=float(d[5000]), d_max=float(d[9000]), c_min=0.2, model=model)
    statements = {"sample": queries.packed_statement(queries.measures_statement(flt, buckets=64)),
                  "exact": queries.exact_statement(flt, queries.EXACT_LIMIT),
                  "count": queries.count_upto(flt, queries.EXACT_LIMIT + 1), "probe": queries.probe_statement(flt)}
    with session_scope(settings) as s:
        for name, stmt in statements.items():
            sql = str(stmt.compile(dialect=s.connection().dialect, compile_kwargs={"literal_binds": True}))
            plan = "\n".join(s.execute(text("EXPLAIN (ANALYZE, BUFFERS) " + sql)).scalars())
            assert "Index Only Scan" in plan and "Heap Fetches: 0" in plan, (name, plan)
            assert " Index Scan" not in plan and "Seq Scan" not in plan and "Heap Scan" not in plan, (name, plan)
