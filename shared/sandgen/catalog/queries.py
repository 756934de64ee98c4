"""Read queries of the grain catalog: filters (D range, C/F/E region, convexity), keyset pages, statistics."""

from __future__ import annotations

import base64
import json
from dataclasses import dataclass, fields

import numpy as np
from sqlalchemy import Select, and_, func, or_, select
from sqlalchemy.orm import Session

from sandgen.catalog.models import Grain, is_row_id
from sandgen.geometry.stats import DESCRIPTOR_KEYS

#: Columns of a grain listing (everything but the mesh), in CSV order.
LISTING_COLUMNS = ("id", "model_version", "job_id", "batch_index", "sample_index", "seed",
                   "d", "c", "f", "e", "volume", "area", "watertight", "n_vertices",
                   "flatness", "elongation", "sphericity", "convexity", "created_at")
#: bounded axes of the filter: field prefix -> (catalog column, lower limit, upper limit)
_AXES = {"d": ("d", 0.0, None), "c": ("c", 0.0, 1.0), "f": ("f", 0.0, 1.0), "e": ("e", 0.0, 1.0),
         "convexity": ("convexity", 0.0, 1.0)}
MAX_PAGE = 1000


class FilterError(ValueError):
    """A filter that cannot select anything sensible; the message says which bound and why."""

    def __init__(self, message: str, field: str):
        super().__init__(message)
        self.field = field


@dataclass(frozen=True)
class GrainFilter:
    """Which grains: D in [d_min, d_max] mm, C/F/E and convexity in their ranges, of one model
    version and/or job.

    Every bound is inclusive and optional (None = open). A convexity bound leaves out grains whose
    convexity is not measured (catalogued before it was).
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
        part = part.strip()
        if part and ":" not in part:
            raise FilterError(f"cfe range for {axis.upper()} must be LO:HI (either side may be empty), got {part!r}", "cfe")
        lo, _, hi = part.partition(":")
        for key, value in ((f"{axis}_min", lo.strip()), (f"{axis}_max", hi.strip())):
            try:
                out[key] = float(value) if value else None
            except ValueError:
                raise FilterError(f"cfe bound {key} is not a number: {value!r}", "cfe") from None
    return out


def where(stmt: Select, flt: GrainFilter) -> Select:
    """Add the filter's clauses to a select over Grain."""
    for axis, (column, _, _) in _AXES.items():
        col, lo, hi = getattr(Grain, column), getattr(flt, f"{axis}_min"), getattr(flt, f"{axis}_max")
        if lo is not None:
            stmt = stmt.where(col >= lo)
        if hi is not None:
            stmt = stmt.where(col <= hi)
    if flt.model is not None:
        stmt = stmt.where(Grain.model_version == flt.model)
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
    cols = [getattr(Grain, name) for name in LISTING_COLUMNS]
    stmt = where(select(*cols), flt)
    if cursor is not None:
        d, gid = decode_cursor(cursor)
        if descending:
            stmt = stmt.where(or_(Grain.d < d, and_(Grain.d == d, Grain.id < gid)))
        else:
            stmt = stmt.where(or_(Grain.d > d, and_(Grain.d == d, Grain.id > gid)))
    order = (Grain.d.desc(), Grain.id.desc()) if descending else (Grain.d.asc(), Grain.id.asc())
    rows = session.execute(stmt.order_by(*order).limit(limit + 1)).all()
    more = len(rows) > limit
    rows = rows[:limit]
    return rows, (encode_cursor(rows[-1].d, rows[-1].id) if more else None)


def count_grains(session: Session, flt: GrainFilter) -> int:
    """Number of grains matching the filter."""
    return int(session.execute(where(select(func.count()).select_from(Grain), flt)).scalar_one())


def _driver_rows(session: Session, stmt: Select) -> list[tuple]:
    """Rows of a select fetched on the session's driver connection, bypassing SQLAlchemy's row objects.

    For tens of thousands of rows of four floats this is several times faster (psycopg in binary
    mode; measured with `sandgen bench catalog`), and it stays in the session's transaction.
    """
    conn = session.connection()
    compiled = stmt.compile(dialect=conn.dialect)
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


def measures(session: Session, flt: GrainFilter) -> dict[str, np.ndarray]:
    """D, C, F, E and the Sand Atlas descriptors of every grain matching the filter, as (N,) float64
    arrays (D in mm; NaN where a descriptor is not measured)."""
    cols = [Grain.d, Grain.c, Grain.f, Grain.e, *(getattr(Grain, k) for k in DESCRIPTOR_KEYS)]
    rows = _driver_rows(session, where(select(*cols), flt))
    a = np.array(rows, dtype=np.float64).reshape(-1, len(cols))  # None -> NaN
    return {k: a[:, i] for i, k in enumerate(_MEASURED)}


def filtered_stats(session: Session, flt: GrainFilter) -> dict:
    """The paper's size and shape table and the descriptor table of the filtered grains
    (sandgen.geometry.stats.summary; descriptors over the grains that have them).

    Returns
    -------
    {"count": N, "size": {...} or None, "shape": {...} or None, "descriptors": {...} or None}
    (None when no grain matches; descriptors None when no matching grain has them).
    """
    from sandgen.geometry.stats import summary

    m = measures(session, flt)
    if len(m["D"]) == 0:
        return {"count": 0, "size": None, "shape": None, "descriptors": None}
    measured = ~np.isnan(m["convexity"])
    out = summary(m["D"], m["C"], m["F"], m["E"], descriptors={k: m[k][measured] for k in DESCRIPTOR_KEYS} if measured.any() else None)
    return {"descriptors": None, **out}


def get_grain(session: Session, grain_id: str, with_mesh: bool = False) -> Grain | None:
    """One grain by id (its mesh loaded only when asked)."""
    from sqlalchemy.orm import undefer

    opts = [undefer(Grain.mesh)] if with_mesh else []
    return session.get(Grain, grain_id, options=opts)
