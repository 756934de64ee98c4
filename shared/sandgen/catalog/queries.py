"""Read queries of the grain catalog: filters (D range, C/F/E region, convexity), keyset pages, statistics."""

from __future__ import annotations

import base64
import json
import re
from dataclasses import dataclass, fields

import numpy as np
from sqlalchemy import Float, Select, String, bindparam, func, literal, select, tuple_
from sqlalchemy.orm import Session

from sandgen.catalog.models import SAMPLE_BUCKETS, Grain, is_row_id
from sandgen.geometry.stats import DESCRIPTOR_KEYS

#: Columns of a grain listing (everything but the mesh), in CSV order.
LISTING_COLUMNS = ("id", "model_version", "model_name", "job_id", "batch_index", "sample_index", "seed",
                   "d", "c", "f", "e", "volume", "area", "watertight", "n_vertices",
                   "flatness", "elongation", "sphericity", "convexity", "created_at")
#: bounded axes of the filter: field prefix -> (catalog column, lower limit, upper limit)
_AXES = {"d": ("d", 0.0, None), "c": ("c", 0.0, 1.0), "f": ("f", 0.0, 1.0), "e": ("e", 0.0, 1.0),
         "convexity": ("convexity", 0.0, 1.0)}
MAX_PAGE = 1000
#: A number as JSON writes it, in ASCII digits (float() also takes Arabic-Indic, full-width or
#: mathematical digits, `1_0`, `nan`, `inf` and surrounding Unicode spaces).
NUMBER = re.compile(r"[+-]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][+-]?[0-9]+)?")
#: The spaces a compact range may carry around its parts (ASCII only: a no-break space is refused).
RANGE_SPACES = " \t"
#: GET /stats answers exactly when at most this many grains match; above, from a sample of them.
EXACT_LIMIT = 10_000
#: Grains a sampled answer reads (about; the sample is whole buckets).
SAMPLE_TARGET = 10_000


class FilterError(ValueError):
    """A filter that cannot select anything sensible; the message says which bound and why."""

    def __init__(self, message: str, field: str):
        super().__init__(message)
        self.field = field


@dataclass(frozen=True)
class GrainFilter:
    """Which grains: D in [d_min, d_max] mm, C/F/E and convexity in their ranges, of one model (its
    registry name, e.g. f50-cpu), one model version and/or one job.

    Every bound is inclusive and optional (None = open). A convexity bound leaves out grains whose
    convexity is not measured (catalogued before it was); a model name leaves out grains stored
    before names were kept (their model_version still finds them).
    """

    d_min: float | None = None
    d_max: float | None = None
    c_min: float | None = None
    c_max: float | None = None
    f_min: float | None = None
    f_max: float | None = None
    e_min: float | None = None
    e_max: float | None = None
    convexity_min: float | None = None
    convexity_max: float | None = None
    model: str | None = None
    job: str | None = None
    model_version: str | None = None

    def validate(self) -> "GrainFilter":
        """Raise FilterError for lo > hi, a negative D, or C/F/E/convexity outside [0, 1]; return self."""
        for axis, (_, low, high) in _AXES.items():
            lo, hi = getattr(self, f"{axis}_min"), getattr(self, f"{axis}_max")
            for name, v in ((f"{axis}_min", lo), (f"{axis}_max", hi)):
                if v is None:
                    continue
                if not np.isfinite(v):
                    raise FilterError(f"{name} must be a finite number", name)
                if high is None and v < low:
                    raise FilterError(f"{name} must be >= 0 (mm), got {v}", name)
                if high is not None and not low <= v <= high:
                    raise FilterError(f"{name} must lie in [0, 1], got {v}", name)
            if lo is not None and hi is not None and lo > hi:
                raise FilterError(f"{axis}_min ({lo}) is greater than {axis}_max ({hi})", f"{axis}_min")
        return self

    def as_params(self) -> dict:
        """The filter as query parameters (set bounds only)."""
        return {f.name: getattr(self, f.name) for f in fields(self) if getattr(self, f.name) is not None}


def parse_range(text: str, axis: str, field: str) -> tuple[float | None, float | None]:
    """Parse one range `LO:HI` of an axis (D, C, F, E or convexity); an empty side is open (`0.2:`
    means >= 0.2).

    Raises
    ------
    FilterError naming `field` when the text is not LO:HI of numbers.
    """
    if ":" not in text:
        raise FilterError(f"{field}: the {axis} range must be LO:HI (either side may be empty), got {text!r}", field)
    lo, _, hi = text.partition(":")
    out = []
    for side, value in (("min", lo.strip(RANGE_SPACES)), ("max", hi.strip(RANGE_SPACES))):
        if value and not NUMBER.fullmatch(value):
            raise FilterError(f"{field}: bound {axis.lower()}_{side} is not a number in ASCII digits: {value!r}",
                              field)
        out.append(float(value) if value else None)
    return out[0], out[1]


def parse_cfe(text: str) -> dict[str, float | None]:
    """Parse the compact C/F/E region `C_LO:C_HI,F_LO:F_HI,E_LO:E_HI` (empty side = open).

    Examples: `0.3:0.6,:0.4,0.1:` means C in [0.3, 0.6], F <= 0.4, E >= 0.1; `0.4:,,` means C >= 0.4.

    Returns
    -------
    dict with c_min, c_max, f_min, f_max, e_min, e_max (None where open).

    Raises
    ------
    FilterError when the text is not three comma-separated ranges of numbers.
    """
    parts = text.split(",")
    if len(parts) != 3:
        raise FilterError(f"cfe must be three comma-separated ranges C,F,E like '0.3:0.6,:0.4,0.1:', got {text!r}", "cfe")
    out: dict[str, float | None] = {}
    for axis, part in zip("cfe", parts):
        part = part.strip(RANGE_SPACES)
        out[f"{axis}_min"], out[f"{axis}_max"] = parse_range(part, axis.upper(), "cfe") if part else (None, None)
    return out


def parse_box(d: str | None = None, cfe: str | None = None, convexity: str | None = None) -> GrainFilter:
    """A validated GrainFilter of compact ranges: D `LO:HI` (mm), the C/F/E region (parse_cfe) and
    convexity `LO:HI`, an empty side open (`0.2:` means >= 0.2); no bound at all for all None.

    Raises
    ------
    FilterError for a malformed range, an inverted one, a negative D or C/F/E/convexity outside [0, 1].
    """
    bounds = parse_cfe(cfe) if cfe is not None else {}
    for axis, text in (("D", d), ("convexity", convexity)):
        if text is not None:
            name = axis.lower()
            bounds[f"{name}_min"], bounds[f"{name}_max"] = parse_range(text.strip(RANGE_SPACES), axis, name)
    return GrainFilter(**bounds).validate()


def where(stmt: Select, flt: GrainFilter) -> Select:
    """Add the filter's clauses to a select over Grain."""
    for axis, (column, _, _) in _AXES.items():
        col, lo, hi = getattr(Grain, column), getattr(flt, f"{axis}_min"), getattr(flt, f"{axis}_max")
        if lo is not None:
            stmt = stmt.where(col >= lo)
        if hi is not None:
            stmt = stmt.where(col <= hi)
    if flt.model is not None:
        stmt = stmt.where(Grain.model_name == flt.model)
    if flt.model_version is not None:
        stmt = stmt.where(Grain.model_version == flt.model_version)
    if flt.job is not None:
        stmt = stmt.where(Grain.job_id == flt.job)
    return stmt


def encode_cursor(d: float, grain_id: str) -> str:
    """Opaque cursor after the grain (d, id) in D order."""
    return base64.urlsafe_b64encode(json.dumps([d, grain_id]).encode()).decode().rstrip("=")


def decode_cursor(cursor: str) -> tuple[float, str]:
    """Inverse of encode_cursor; FilterError on a malformed cursor."""
    try:
        raw = base64.urlsafe_b64decode(cursor + "=" * (-len(cursor) % 4))
        d, grain_id = json.loads(raw)
        d = float(d)
    except Exception:
        d, grain_id = None, None
    if d is None or not np.isfinite(d) or not is_row_id(grain_id):
        raise FilterError("cursor is not one returned by this API", "cursor")
    return d, grain_id


def list_grains(
    session: Session, flt: GrainFilter, limit: int = 100, cursor: str | None = None, descending: bool = False
) -> tuple[list, str | None]:
    """One page of grains in D order (ties broken by id), keyset-paginated.

    Parameters
    ----------
    flt : the filter; limit : page size in [1, MAX_PAGE]; cursor : from the previous page, or None;
    descending : largest D first.

    Returns
    -------
    (rows with the LISTING_COLUMNS attributes, next cursor or None on the last page).
    """
    rows = session.execute(page_statement(flt, limit, cursor, descending)).all()
    more = len(rows) > limit
    rows = rows[:limit]
    return rows, (encode_cursor(rows[-1].d, rows[-1].id) if more else None)


def page_statement(flt: GrainFilter, limit: int, cursor: str | None = None, descending: bool = False) -> Select:
    """The select of one page of list_grains (limit + 1 rows, to tell whether more follow)."""
    cols = [getattr(Grain, name) for name in LISTING_COLUMNS]
    stmt = where(select(*cols), flt)
    if cursor is not None:
        d, gid = decode_cursor(cursor)
        # A row comparison, so that PostgreSQL starts the (d, id) index scan at the cursor.
        key, after = tuple_(Grain.d, Grain.id), tuple_(literal(d, Float), literal(gid, String))
        stmt = stmt.where(key < after if descending else key > after)
    order = (Grain.d.desc(), Grain.id.desc()) if descending else (Grain.d.asc(), Grain.id.asc())
    return stmt.order_by(*order).limit(limit + 1)


def count_grains(session: Session, flt: GrainFilter) -> int:
    """Number of grains matching the filter."""
    return int(session.execute(where(select(func.count()).select_from(Grain), flt)).scalar_one())


def _driver_rows(session: Session, stmt: Select) -> list[tuple]:
    """Rows of a select fetched on the session's driver connection, bypassing SQLAlchemy's row objects.

    For tens of thousands of rows of four floats this is several times faster (psycopg in binary
    mode; measured with `sandgen bench catalog`), and it stays in the session's transaction.
    """
    conn = session.connection()
    compiled = stmt.compile(dialect=conn.dialect, compile_kwargs={"render_postcompile": True})
    params = compiled.params
    if compiled.positional:
        params = tuple(params[name] for name in compiled.positiontup)
    driver = conn.connection.driver_connection
    cursor = driver.cursor(binary=True) if conn.dialect.name == "postgresql" else driver.cursor()
    try:
        cursor.execute(str(compiled), params)
        return cursor.fetchall()
    finally:
        cursor.close()


_MEASURED = ("D", "C", "F", "E", *DESCRIPTOR_KEYS)


def measures(session: Session, flt: GrainFilter, buckets: int | None = None, limit: int | None = None
             ) -> dict[str, np.ndarray]:
    """D, C, F, E and the Sand Atlas descriptors of the grains matching the filter, as (N,) float64
    arrays (D in mm; NaN where a descriptor is not measured).

    Parameters
    ----------
    buckets : only grains of sample buckets 0..buckets-1 (a uniform sample of buckets / SAMPLE_BUCKETS);
    limit : read at most this many grains (any of them).
    """
    stmt = measures_statement(flt, buckets, limit)
    if session.connection().dialect.name == "postgresql":
        a = _packed_rows(session, stmt)
    else:
        a = np.array(_driver_rows(session, stmt), dtype=np.float64).reshape(-1, len(_MEASURED))  # None -> NaN
    return {k: a[:, i] for i, k in enumerate(_MEASURED)}


def packed_statement(stmt: Select) -> Select:
    """PostgreSQL: the rows of a select of float columns as one bytea, each row its columns' float8
    values big-endian one after the other (NULL as NaN). Tens of thousands of rows come back as
    one value, with no row or number object made per grain."""
    from sqlalchemy import LargeBinary, literal_column, type_coerce

    sub = stmt.subquery()
    nan = literal_column("'NaN'::float8")
    row = None
    for col in sub.c:
        part = func.float8send(func.coalesce(col, nan))
        row = part if row is None else row.op("||")(part)
    return select(type_coerce(func.string_agg(row, literal_column("''::bytea")), LargeBinary))


def _packed_rows(session: Session, stmt: Select) -> np.ndarray:
    """The rows of a select of float columns as an (N, columns) float64 array, read as one bytea
    (packed_statement)."""
    blob = session.execute(packed_statement(stmt)).scalar_one()
    return np.frombuffer(blob or b"", dtype=">f8").reshape(-1, len(stmt.selected_columns)).astype(np.float64)


def measures_statement(flt: GrainFilter, buckets: int | None = None, limit: int | None = None) -> Select:
    """The select of measures(): D, C, F, E and the descriptors of the matching grains. Every column it
    reads is in the covering indexes (models.COVERED), so on PostgreSQL it is an index-only scan."""
    cols = [Grain.d, Grain.c, Grain.f, Grain.e, *(getattr(Grain, k) for k in DESCRIPTOR_KEYS)]
    stmt = where(select(*cols), flt)
    if buckets is not None:
        # One index descent per bucket on (sample_bucket, d): each reads only its bucket's D range. The
        # bucket numbers are written into the statement, not bound one parameter each: hundreds of bound
        # parameters cost the driver more than the scan (10 ms at 1,000 buckets).
        stmt = stmt.where(Grain.sample_bucket.in_(
            bindparam("sample_buckets", list(range(buckets)), expanding=True, literal_execute=True)))
    if limit is not None:
        stmt = stmt.limit(limit)
    return stmt


def descriptor_table(m: dict[str, np.ndarray]) -> dict | None:
    """The descriptor table (geometry.stats.descriptor_stats) of the measured grains that have them."""
    from sandgen.geometry.stats import descriptor_stats

    measured = ~np.isnan(m["convexity"])
    return descriptor_stats({k: m[k][measured] for k in DESCRIPTOR_KEYS}) if measured.any() else None


def _exact(m: dict[str, np.ndarray]) -> dict:
    from sandgen.geometry.stats import summary

    if len(m["D"]) == 0:
        return {"count": 0, "size": None, "shape": None, "descriptors": None, "method": "exact"}
    return summary(m["D"], m["C"], m["F"], m["E"]) | {"descriptors": descriptor_table(m), "method": "exact"}


def exact_statement(flt: GrainFilter, limit: int) -> Select:
    """PostgreSQL select of count, D10 D30 D60 median, mean, std, min, max of D, then mean, median,
    std of C, F and E, then the descriptor table (descriptor_columns), over at most limit + 1 matching
    grains: every figure of an exact answer in one statement, no row leaving the database."""
    from sqlalchemy.dialects.postgresql import array

    m = where(select(Grain.d, Grain.c, Grain.f, Grain.e, *(getattr(Grain, k) for k in DESCRIPTOR_KEYS)),
              flt).limit(limit + 1).subquery()
    d_parts = func.percentile_cont(array([0.1, 0.3, 0.6, 0.5])).within_group(m.c.d)
    cols = [func.count(), d_parts, func.avg(m.c.d), func.stddev_pop(m.c.d), func.min(m.c.d), func.max(m.c.d)]
    for axis in "cfe":
        col = m.c[axis]
        cols += [func.avg(col), func.percentile_cont(0.5).within_group(col), func.stddev_pop(col)]
    return select(*cols, *descriptor_columns(m))


def descriptor_columns(m) -> list:
    """The descriptor table's aggregates over the rows of subquery m, as descriptor_table computes it:
    over the grains whose convexity is measured, per descriptor its median, mean and population std
    of the values that are numbers, and the count of those that are not; first the count of measured
    grains (0: no table)."""
    from sqlalchemy import and_, literal_column, not_

    nan = literal_column("'NaN'::float8")
    measured = and_(m.c.convexity.isnot(None), m.c.convexity != nan)
    cols = [func.count().filter(measured)]
    for k in DESCRIPTOR_KEYS:
        col = m.c[k]
        ok = and_(measured, col.isnot(None), col != nan)
        cols += [func.percentile_cont(0.5).within_group(col).filter(ok), func.avg(col).filter(ok),
                 func.stddev_pop(col).filter(ok), func.count().filter(and_(measured, not_(ok)))]
    return cols


def _descriptor_row(values) -> dict | None:
    """descriptor_columns' values as descriptor_table's dict (None when no grain is measured)."""
    if not values[0]:
        return None
    out, undefined = {}, 0
    for i, k in enumerate(DESCRIPTOR_KEYS):
        median, mean, std, bad = values[1 + 4 * i:5 + 4 * i]
        undefined += int(bad)
        out |= {f"{k}_median": _number(median), f"{k}_mean": _number(mean), f"{k}_std": _number(std)}
    return out | {"undefined": undefined}


def _number(value) -> float | None:
    return None if value is None else float(value)


def _exact_stats(session: Session, flt: GrainFilter) -> dict:
    """The exact table of a filter that matches at most EXACT_LIMIT grains. On PostgreSQL the database
    computes it, in one statement (exact_statement: percentile_cont is numpy's linear percentile,
    stddev_pop its population std); elsewhere it is computed here from the matching rows."""
    from sandgen.geometry.stats import gradation

    if session.connection().dialect.name != "postgresql":
        return _exact(measures(session, flt, limit=EXACT_LIMIT))
    row = session.execute(exact_statement(flt, EXACT_LIMIT)).one()
    n = int(row[0])
    if n == 0:
        return {"count": 0, "size": None, "shape": None, "descriptors": None, "method": "exact"}
    d10, d30, d60, median = row[1]
    size = gradation(d10, d30, d60) | {"mean": float(row[2]), "median": float(median), "std": float(row[3]),
                                       "min": float(row[4]), "max": float(row[5])}
    shape = {}
    for k, axis in enumerate("CFE"):
        mean, med, std = row[6 + 3 * k:9 + 3 * k]
        shape |= {f"{axis}_mean": float(mean), f"{axis}_median": float(med), f"{axis}_std": float(std)}
    return {"count": n, "size": size, "shape": shape, "descriptors": _descriptor_row(row[15:]), "method": "exact"}


def count_upto(flt: GrainFilter, limit: int) -> Select:
    """The select of how many grains match, counted up to `limit` (it reads at most `limit` index
    entries, so its answer is min(matches, limit))."""
    return select(func.count()).select_from(where(select(literal(1)).select_from(Grain), flt).limit(limit).subquery())


def probe_statement(flt: GrainFilter) -> Select:
    """The select of the matching grains of sample bucket 0 (1 / SAMPLE_BUCKETS of them, expected)."""
    return where(select(func.count()).select_from(Grain), flt).where(Grain.sample_bucket == 0)


def sample_buckets(probe: int) -> int:
    """Sample buckets to read for about SAMPLE_TARGET grains of a set of more than EXACT_LIMIT grains
    whose bucket 0 holds `probe` of them: at least 1, fewer than SAMPLE_BUCKETS (a small probe, which
    says little, is taken for a set of EXACT_LIMIT + 1)."""
    estimate = max(probe * SAMPLE_BUCKETS, EXACT_LIMIT + 1)
    return max(1, min(SAMPLE_BUCKETS - 1, -(-SAMPLE_TARGET * SAMPLE_BUCKETS // estimate)))


def filtered_stats(session: Session, flt: GrainFilter) -> dict:
    """The paper's size and shape table of the filtered grains (sandgen.geometry.stats.summary keys)
    and the descriptor table of those that have them.

    Up to EXACT_LIMIT matching grains it is exact. Above, it is estimated from the grains of the first
    k sample buckets (k from bucket 0's count, so that about SAMPLE_TARGET grains are read:
    sample_buckets), with each size and shape figure's bounds at sandgen.catalog.sampling.CONFIDENCE;
    min and max stay exact; the descriptor table is then the sample's (no bounds). Bucket 0's count
    comes first: when it shows far more than EXACT_LIMIT grains (over 3 times) the set is sampled at
    once; else a count that stops at EXACT_LIMIT + 1 (index entries only) decides, so the exact table
    is computed only when it is the answer.

    Returns
    -------
    {"count", "size" or None, "shape" or None, "descriptors" or None, "method": "exact" | "sampled"},
    and when sampled "sample_fraction", "sample_size", "confidence", "bounds"
    (sandgen.catalog.sampling.sampled_summary).
    """
    from sandgen.catalog.sampling import CONFIDENCE, sampled_summary

    probe = int(session.execute(probe_statement(flt)).scalar_one())
    if probe * SAMPLE_BUCKETS <= 3 * EXACT_LIMIT and (  # else far more than EXACT_LIMIT match
            int(session.execute(count_upto(flt, EXACT_LIMIT + 1)).scalar_one()) <= EXACT_LIMIT):
        return _exact_stats(session, flt)
    buckets = sample_buckets(probe)
    sample = measures(session, flt, buckets=buckets)
    if len(sample["D"]) < 2:  # a sample too small to bound anything: read them all
        return _exact(measures(session, flt))
    lo, hi = session.execute(where(select(func.min(Grain.d), func.max(Grain.d)), flt)).one()
    fraction = buckets / SAMPLE_BUCKETS
    return sampled_summary(sample, fraction, (lo, hi)) | {
        "descriptors": descriptor_table(sample), "method": "sampled", "sample_fraction": fraction,
        "sample_size": len(sample["D"]), "confidence": CONFIDENCE}


def get_grain(session: Session, grain_id: str, with_mesh: bool = False) -> Grain | None:
    """One grain by id (its mesh loaded only when asked)."""
    from sqlalchemy.orm import undefer

    opts = [undefer(Grain.mesh)] if with_mesh else []
    return session.get(Grain, grain_id, options=opts)


def mesh_blob(session: Session, grain: Grain) -> bytes:
    """A grain's stored mesh bytes, following a mesh reference (sandgen.catalog.storage) to its grain.

    Raises
    ------
    LookupError when the referenced grain does not exist.
    """
    from sandgen.catalog.storage import referenced_grain

    target = referenced_grain(grain.mesh)
    if target is None:
        return grain.mesh
    source = get_grain(session, target, with_mesh=True)
    if source is None or referenced_grain(source.mesh) is not None:
        raise LookupError(f"grain {grain.id}: its mesh reference names no stored mesh ({target})")
    return source.mesh
