"""Targeted grain selection: filters on size and shape, the expected grain count of a container,
and the pool of grains a pour draws from (from a grain folder or from catalog rows).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

SOLID_FRACTION_ESTIMATE = 0.6  # random loose packing of sand-like grains, before the pour measures it
POOL_FACTOR = 1.3  # the pool holds this many times the expected count (the pour corrects the count)
POOL_EXTRA = 10


@dataclass(frozen=True)
class Filters:
    """Targeted ranges, inclusive; None means unbounded. D in mm, C/F/E dimensionless."""

    d_min: float | None = None
    d_max: float | None = None
    c: tuple[float, float] | None = None
    f: tuple[float, float] | None = None
    e: tuple[float, float] | None = None

    def __post_init__(self):
        for name in ("d_min", "d_max"):
            v = getattr(self, name)
            if v is not None and not (math.isfinite(v) and v > 0):
                raise ValueError(f"{name} must be a positive number of mm")
        if self.d_min is not None and self.d_max is not None and self.d_min > self.d_max:
            raise ValueError("d_min must not exceed d_max")
        for name in ("c", "f", "e"):
            r = getattr(self, name)
            if r is not None:
                lo, hi = r
                if not (0.0 <= lo <= hi <= 1.0):
                    raise ValueError(f"{name.upper()} range must satisfy 0 <= lo <= hi <= 1, got {r}")

    def mask(self, D, C, F, E) -> np.ndarray:
        """(N,) bool: which grains (arrays of metrics) satisfy all filters."""
        D, C, F, E = (np.asarray(a, dtype=np.float64) for a in (D, C, F, E))
        ok = np.ones(D.shape, dtype=bool)
        if self.d_min is not None:
            ok &= D >= self.d_min
        if self.d_max is not None:
            ok &= D <= self.d_max
        for r, a in ((self.c, C), (self.f, F), (self.e, E)):
            if r is not None:
                ok &= (a >= r[0]) & (a <= r[1])
        return ok

    def as_dict(self) -> dict:
        return {"d_min": self.d_min, "d_max": self.d_max, "C": self.c, "F": self.f, "E": self.e}


@dataclass
class PoolGrain:
    """One grain available to a pour: an id, its mesh (mm) and metrics (grain_metrics keys)."""

    id: str
    vertices: np.ndarray
    faces: np.ndarray
    metrics: dict = field(default_factory=dict)


def expected_count(container_volume_mm3: float, mean_grain_volume_mm3: float,
                   solid_fraction: float = SOLID_FRACTION_ESTIMATE) -> int:
    """Grains needed to fill a container: container volume x solid fraction / mean grain volume."""
    if not mean_grain_volume_mm3 > 0:
        raise ValueError("mean grain volume must be positive")
    return max(1, math.ceil(container_volume_mm3 * solid_fraction / mean_grain_volume_mm3))


def pool_size(expected: int) -> int:
    """Size of the pool drawn for a pour expected to use `expected` grains."""
    return math.ceil(expected * POOL_FACTOR) + POOL_EXTRA


def choose(n_candidates: int, volumes: np.ndarray, container_volume_mm3: float, seed: int,
           limit: int | None = None) -> tuple[np.ndarray, int]:
    """Random pool from the candidates.

    Parameters
    ----------
    n_candidates : number of matching grains; volumes : (n_candidates,) their volumes, mm^3.
    container_volume_mm3 : volume to fill; seed : random seed.
    limit : cap on the pool (defaults to pool_size(expected)).

    Returns
    -------
    (indices into the candidates in pour order, expected count). Uses all candidates when fewer
    than the pool size match.
    """
    if n_candidates == 0:
        raise ValueError("no grain matches the filters")
    expected = expected_count(container_volume_mm3, float(np.mean(volumes)))
    size = min(n_candidates, limit if limit is not None else pool_size(expected))
    order = np.random.default_rng(seed).permutation(n_candidates)[:size]
    return order, expected


def reference_pool(directory: str | Path, filters: Filters, container_volume_mm3: float,
                   seed: int) -> tuple[list[PoolGrain], int, int]:
    """The pool from a grain folder (`sandgen synth` output or any grain folder).

    Returns
    -------
    (pool grains, expected count, number of matching grains in the folder). Raises ValueError when
    the folder is unreadable or too few grains match to fill the container.
    """
    from sandgen.data.folder import read_manifest
    from sandgen.geometry.io import read_mesh

    directory = Path(directory)
    _, rows = read_manifest(directory)
    if not rows:
        raise ValueError(f"{directory} holds no grains")
    D, C, F, E, vol = (np.array([float(r[k]) for r in rows]) for k in ("D", "C", "F", "E", "volume"))
    idx = np.flatnonzero(filters.mask(D, C, F, E) & (vol > 0))
    if len(idx) == 0:
        raise ValueError(f"no grain in {directory} matches the filters {filters.as_dict()}")
    order, expected = choose(len(idx), vol[idx], container_volume_mm3, seed)
    if len(idx) < expected:
        raise ValueError(f"only {len(idx)} grains in {directory} match the filters; about {expected} are "
                         f"needed to fill the container")
    pool = []
    for k in idx[order]:
        row = rows[k]
        v, f = read_mesh(directory / "grains" / f"{row['name']}.ply")
        pool.append(PoolGrain(id=str(row["name"]), vertices=v, faces=f, metrics=dict(row)))
    return pool, expected, len(idx)
