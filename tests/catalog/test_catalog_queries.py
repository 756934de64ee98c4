"""Catalog queries against numpy on the same grains: filters, cfe, keyset pages, statistics."""

import numpy as np
import pytest

from sandgen.catalog import queries
from sandgen.catalog.db import session_scope
from sandgen.catalog.queries import FilterError, GrainFilter, parse_cfe
from sandgen.testing.catalog import seed_catalog
from sandgen.geometry.stats import summary


@pytest.fixture
def seeded(catalog_settings, catalog_grains):
    job_id = seed_catalog(catalog_settings, catalog_grains, batch_size=64)
    m = np.array([[g.metrics[k] for k in ("D", "C", "F", "E", "convexity")] for g in catalog_grains])
    return catalog_settings, job_id, m


def _expected(m, flt: GrainFilter) -> np.ndarray:
    keep = np.ones(len(m), bool)
    for col, axis in enumerate(("d", "c", "f", "e", "convexity")):
        lo, hi = getattr(flt, f"{axis}_min"), getattr(flt, f"{axis}_max")
        if lo is not None:
            keep &= m[:, col] >= lo
        if hi is not None:
            keep &= m[:, col] <= hi
    return keep


FILTERS = [
    GrainFilter(),
    GrainFilter(d_min=0.15, d_max=0.3),
    GrainFilter(d_min=0.1, d_max=0.35, c_min=0.4, c_max=0.7, f_max=0.4, e_min=0.05),
    GrainFilter(**parse_cfe("0.45:,,:0.2")),
    GrainFilter(d_min=10.0),
    GrainFilter(convexity_min=0.978, convexity_max=0.985),
    GrainFilter(d_max=0.3, c_min=0.4, convexity_max=0.982),
]


@pytest.mark.parametrize("flt", FILTERS, ids=lambda f: str(f.as_params()))
def test_filter_returns_exactly_the_matching_grains(seeded, flt):
    settings, _, m = seeded
    keep = _expected(m, flt)
    with session_scope(settings) as s:
        rows, cursor = queries.list_grains(s, flt, limit=1000)
        count = queries.count_grains(s, flt)
    assert cursor is None
    assert count == len(rows) == int(keep.sum())
    got = np.sort([r.d for r in rows])
    np.testing.assert_allclose(got, np.sort(m[keep, 0]))


@pytest.mark.parametrize("descending", [False, True])
def test_pages_cover_each_grain_once_in_d_order(seeded, descending):
    settings, _, m = seeded
    flt = GrainFilter(d_min=0.1)
    seen, cursor = [], None
    with session_scope(settings) as s:
        while True:
            rows, cursor = queries.list_grains(s, flt, limit=17, cursor=cursor, descending=descending)
            seen.extend(rows)
            if cursor is None:
                break
    ds = [r.d for r in seen]
    assert len({r.id for r in seen}) == len(seen) == int((m[:, 0] >= 0.1).sum())
    assert ds == sorted(ds, reverse=descending)


def test_job_and_model_version_filters(seeded):
    settings, job_id, m = seeded
    with session_scope(settings) as s:
        assert queries.count_grains(s, GrainFilter(job=job_id)) == len(m)
        assert queries.count_grains(s, GrainFilter(job="no-such-job")) == 0
        assert queries.count_grains(s, GrainFilter(model_version="synthetic-test")) == len(m)
        assert queries.count_grains(s, GrainFilter(model_version="other")) == 0


def test_the_model_filter_returns_one_models_grains(catalog_settings, catalog_grains):
    """Grains of two models (and some stored before names were kept): `model` finds one model's by name,
    in pages, counts and statistics; `model_version` finds them by version, the unnamed ones included."""
    a, b, old = catalog_grains[:80], catalog_grains[80:170], catalog_grains[170:]
    seed_catalog(catalog_settings, a, model_version="sand-a-v1", model_name="sand-a", batch_size=32)
    seed_catalog(catalog_settings, b, model_version="sand-b-v1", model_name="sand-b", batch_size=32)
    seed_catalog(catalog_settings, old, model_version="sand-a-v1")
    d_a = np.array([g.metrics["D"] for g in a])
    with session_scope(catalog_settings) as s:
        rows, cursor = queries.list_grains(s, GrainFilter(model="sand-a"), limit=1000)
        assert cursor is None and {r.model_name for r in rows} == {"sand-a"}
        np.testing.assert_allclose(sorted(r.d for r in rows), np.sort(d_a))
        seen, cursor = [], None
        while True:  # keyset pages of one model
            page, cursor = queries.list_grains(s, GrainFilter(model="sand-b", d_min=0.1), limit=7, cursor=cursor)
            seen += page
            if cursor is None:
                break
        assert {r.model_name for r in seen} == {"sand-b"}
        assert len(seen) == sum(g.metrics["D"] >= 0.1 for g in b)
        assert queries.count_grains(s, GrainFilter(model="sand-b")) == len(b)
        assert queries.count_grains(s, GrainFilter(model="sand-c")) == 0
        assert queries.count_grains(s, GrainFilter(model_version="sand-a-v1")) == len(a) + len(old)
        assert queries.count_grains(s, GrainFilter(model="sand-a", model_version="sand-a-v1")) == len(a)
        got = queries.filtered_stats(s, GrainFilter(model="sand-a", d_max=0.3))
    want = summary(*(np.array([g.metrics[k] for g in a if g.metrics["D"] <= 0.3]) for k in "DCFE"))
    assert got["count"] == want["count"] > 0
    assert got["size"]["median"] == pytest.approx(want["size"]["median"], rel=1e-12)


def test_the_covering_indexes_carry_every_column_stats_reads():
    """GET /stats reads its rows from an index alone on PostgreSQL (no heap): every column of its
    statements, with every filter, lies in each covering index (key columns and INCLUDE)."""
    from sqlalchemy import Column
    from sqlalchemy.sql import visitors

    from sandgen.catalog.models import Grain

    flt = GrainFilter(d_min=0.1, d_max=0.3, c_min=0.2, c_max=0.8, f_min=0.1, f_max=0.5, e_min=0.1, e_max=0.4,
                      convexity_min=0.9, convexity_max=0.99, model="m")
    statements = [queries.measures_statement(flt, buckets=4), queries.measures_statement(flt, limit=10),
                  queries.packed_statement(queries.measures_statement(flt, buckets=4)), queries.exact_statement(flt, 10),
                  queries.count_upto(flt, 11), queries.probe_statement(flt)]
    read = {c.name for stmt in statements for c in visitors.iterate(stmt) if isinstance(c, Column)}
    assert read >= {"d", "c", "f", "e", "convexity", "flatness", "model_name", "sample_bucket"}
    indexes = {ix.name: ix for ix in Grain.__table__.indexes}
    for name, extra in (("ix_grains_d", {"model_name", "sample_bucket"}), ("ix_grains_sample_d", {"model_name"}),
                        ("ix_grains_model_name_d", {"sample_bucket"}), ("ix_grains_model_name_sample_d", set())):
        ix = indexes[name]
        carried = {c.name for c in ix.columns} | set(ix.dialect_options["postgresql"]["include"])
        assert read - extra <= carried, (name, read - extra - carried)


def test_stats_equal_the_geometry_summary(seeded):
    settings, _, m = seeded
    flt = GrainFilter(d_max=0.3, c_min=0.3)
    keep = _expected(m, flt)
    with session_scope(settings) as s:
        got = queries.filtered_stats(s, flt)
        empty = queries.filtered_stats(s, GrainFilter(d_min=50))
    want = summary(*(m[keep, i] for i in range(4)))
    assert got["count"] == want["count"] == int(keep.sum())
    for part in ("size", "shape"):
        for key, value in want[part].items():
            assert got[part][key] == pytest.approx(value, rel=1e-12), key
    assert empty == {"count": 0, "size": None, "shape": None, "descriptors": None, "method": "exact"}
    assert got["method"] == "exact"


def test_stats_carry_the_descriptor_table(seeded, catalog_grains):
    from sandgen.geometry.stats import DESCRIPTOR_KEYS, descriptor_stats

    settings, _, m = seeded
    flt = GrainFilter(convexity_min=0.982)
    keep = m[:, 4] >= 0.982
    assert 0 < keep.sum() < len(m)
    with session_scope(settings) as s:
        got = queries.filtered_stats(s, flt)
    want = descriptor_stats({k: [g.metrics[k] for g, kept in zip(catalog_grains, keep) if kept] for k in DESCRIPTOR_KEYS})
    assert got["count"] == int(keep.sum())
    assert got["descriptors"] == pytest.approx(want, rel=1e-12)
    assert got["descriptors"]["convexity_median"] >= 0.982


def test_parse_cfe():
    assert parse_cfe("0.3:0.6,:0.4,0.1:") == {"c_min": 0.3, "c_max": 0.6, "f_min": None, "f_max": 0.4,
                                               "e_min": 0.1, "e_max": None}
    assert parse_cfe(",,") == dict.fromkeys(["c_min", "c_max", "f_min", "f_max", "e_min", "e_max"])
    for bad in ["0.3:0.6", "0.3,0.4,0.5", "a:b,,", "0.1:0.2,,,"]:
        with pytest.raises(FilterError) as err:
            parse_cfe(bad)
        assert err.value.field == "cfe"


@pytest.mark.parametrize("kwargs, field", [
    ({"d_min": 0.5, "d_max": 0.2}, "d_min"),
    ({"d_min": -1.0}, "d_min"),
    ({"c_max": 1.2}, "c_max"),
    ({"f_min": 0.6, "f_max": 0.5}, "f_min"),
    ({"e_min": float("nan")}, "e_min"),
    ({"convexity_min": 0.9, "convexity_max": 0.8}, "convexity_min"),
    ({"convexity_max": 1.5}, "convexity_max"),
])
def test_invalid_filters_name_their_bound(kwargs, field):
    with pytest.raises(FilterError) as err:
        GrainFilter(**kwargs).validate()
    assert err.value.field == field


def test_malformed_cursor_is_rejected(seeded):
    settings, _, _ = seeded
    with session_scope(settings) as s, pytest.raises(FilterError) as err:
        queries.list_grains(s, GrainFilter(), cursor="not-a-cursor")
    assert err.value.field == "cursor"


@pytest.mark.parametrize("dialect", ["postgresql", "sqlite"])
def test_a_sample_of_many_buckets_binds_no_parameter_per_bucket(dialect):
    """The bucket numbers of a sample are written into its statement: a sample of 1,000 buckets binds
    only the filter's values (hundreds of bound parameters cost the driver more than the scan)."""
    from sqlalchemy.dialects import postgresql, sqlite

    dialects = {"postgresql": postgresql.psycopg.dialect(), "sqlite": sqlite.dialect()}
    flt = GrainFilter(d_min=0.1, d_max=0.3, c_min=0.2, model="m")
    compiled = queries.measures_statement(flt, buckets=1000).compile(
        dialect=dialects[dialect], compile_kwargs={"render_postcompile": True})
    assert len(compiled.params) == 4  # d_min, d_max, c_min, model
    assert "999)" in str(compiled) and "IN (0, 1, 2" in str(compiled)
