"""Bulk loading of synthetic catalog rows with COPY, for catalogs of millions of grains.

The rows' metrics are drawn from the joint distribution of measured stand-in grains (a smoothed
bootstrap: a stand-in grain drawn at random, its log D, its C, F, E and its Sand Atlas descriptors moved by a small Gaussian
kernel, volume and area scaled with D); their meshes are references to the stand-in grains' stored
meshes (sandgen.catalog.storage.mesh_reference), so the table holds the rows a catalog of that size
holds, without as many mesh bytes.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Iterator

import numpy as np

from sandgen.catalog.jobs import METRIC_COLUMNS, ROW_COLUMNS, metric_type
from sandgen.catalog.models import sample_bucket, utcnow
from sandgen.catalog.storage import mesh_reference
from sandgen.geometry.stats import DESCRIPTOR_KEYS

#: Kernel widths of the smoothed bootstrap, as fractions of each measure's spread across the stand-in.
KERNEL = 0.1
#: Metrics keys moved by the kernel (D in log space; volume and area follow D), each kept in [0, 1].
SHAPE_KEYS = ("C", "F", "E", *DESCRIPTOR_KEYS)


@dataclass(frozen=True)
class Reference:
    """Measured stand-in grains the synthetic rows are drawn from: their ids and metrics arrays."""

    grain_ids: list[str]
    metrics: dict[str, np.ndarray]  # grain_metrics key -> (n,) values


def draw_metrics(ref: Reference, n: int, rng: np.random.Generator) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    """n draws of the smoothed bootstrap: (source index per row (n,), grain_metrics key -> (n,) values)."""
    src = rng.integers(0, len(ref.grain_ids), n)
    m = ref.metrics
    log_d = np.log(m["D"])
    ratio = np.exp(rng.normal(0.0, KERNEL * log_d.std(), n))
    out = {key: m[key][src] for key in METRIC_COLUMNS.values()}
    out["D"] = out["D"] * ratio
    out["volume"] = out["volume"] * ratio ** 3
    out["area"] = out["area"] * ratio ** 2
    for key in SHAPE_KEYS:
        out[key] = np.clip(out[key] + rng.normal(0.0, KERNEL * m[key].std(), n), 0.0, 1.0)
    return src, out


def _ids(rng: np.random.Generator, n: int) -> list[str]:
    """n random UUID4 strings from rng (reproducible)."""
    raw = bytearray(rng.bytes(16 * n))
    out = []
    for i in range(n):
        b = raw[16 * i:16 * i + 16]
        b[6], b[8] = (b[6] & 0x0F) | 0x40, (b[8] & 0x3F) | 0x80
        h = b.hex()
        out.append(f"{h[:8]}-{h[8:12]}-{h[12:16]}-{h[16:20]}-{h[20:]}")
    return out


def synthetic_rows(ref: Reference, n: int, seed: int, model_version: str, chunk: int = 100_000,
                   model_name: str | None = None) -> Iterator[list[tuple]]:
    """Chunks of n synthetic grain rows (ROW_COLUMNS tuples) of one model, reproducible from seed."""
    rng = np.random.default_rng(seed)
    refs = [mesh_reference(g) for g in ref.grain_ids]
    now = utcnow()
    for start in range(0, n, chunk):
        size = min(chunk, n - start)
        src, metrics = draw_metrics(ref, size, rng)
        columns = [metrics[key].astype(metric_type(col)).tolist() for col, key in METRIC_COLUMNS.items()]
        ids = _ids(rng, size)
        rows = []
        for j in range(size):
            index = start + j
            rows.append((ids[j], model_version, None, index // 128, index % 128, seed,
                         *(c[j] for c in columns), refs[src[j]], now, sample_bucket(ids[j]), model_name))
        yield rows


def copy_rows(conn, rows_chunks) -> int:
    """COPY chunks of ROW_COLUMNS tuples into grains on a psycopg connection (caller commits)."""
    n = 0
    with conn.cursor() as cur, cur.copy(f"COPY grains ({', '.join(ROW_COLUMNS)}) FROM STDIN") as copy:
        for rows in rows_chunks:
            for row in rows:
                copy.write_row(row)
            n += len(rows)
    return n


def grain_index_definitions(conn) -> list[tuple[str, str]]:
    """(name, CREATE INDEX statement) of the grains table's secondary indexes (not key or unique ones)."""
    return conn.execute(
        "SELECT i.indexname, i.indexdef FROM pg_indexes i JOIN pg_class c ON c.relname = i.indexname "
        "JOIN pg_index x ON x.indexrelid = c.oid WHERE i.tablename = 'grains' "
        "AND NOT x.indisprimary AND NOT x.indisunique").fetchall()
