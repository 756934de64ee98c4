"""Assembly requests against the catalog: their filters and container, and the matching grains.

Assembly.params (as stored by POST /assemblies):
    {"size": {"d_min", "d_max"} | None, "shape": {"C": [lo, hi], "F": [...], "E": [...]} | None,
     "container": {"diameter_mm", "height_mm"}, "source": "catalog" | "reference", "seed", "format"}
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from sandgen.assembly.deposition import Container
from sandgen.assembly.selection import Filters, PoolGrain


def filters_from_params(params: dict) -> Filters:
    """Filters of a stored request (ValueError on an invalid range)."""
    size = params.get("size") or {}
    shape = params.get("shape") or {}

    def rng(key):
        r = shape.get(key)
        return (float(r[0]), float(r[1])) if r is not None else None

    return Filters(d_min=size.get("d_min"), d_max=size.get("d_max"), c=rng("C"), f=rng("F"), e=rng("E"))


def container_from_params(params: dict) -> Container:
    c = params.get("container") or {}
    return Container(diameter_mm=float(c.get("diameter_mm", 1.4)), height_mm=float(c.get("height_mm", 2.5)))


def grain_filter(filters: Filters):
    """The catalog's GrainFilter for assembly filters."""
    from sandgen.catalog.queries import GrainFilter

    def lo_hi(r):
        return (None, None) if r is None else r

    (c0, c1), (f0, f1), (e0, e1) = lo_hi(filters.c), lo_hi(filters.f), lo_hi(filters.e)
    return GrainFilter(d_min=filters.d_min, d_max=filters.d_max, c_min=c0, c_max=c1, f_min=f0, f_max=f1,
                       e_min=e0, e_max=e1).validate()


def catalog_candidates(session, filters: Filters, model_version: str | None = None) -> tuple[list[str], np.ndarray]:
    """Ids (sorted) and volumes (mm^3) of the catalog grains matching the filters (and of one model
    version, when given)."""
    from sqlalchemy import select

    from sandgen.catalog.models import Grain
    from sandgen.catalog.queries import where

    flt = replace(grain_filter(filters), model_version=model_version)
    rows = session.execute(where(select(Grain.id, Grain.volume), flt).order_by(Grain.id)).all()
    return [r[0] for r in rows], np.array([r[1] for r in rows], dtype=np.float64)


def catalog_pool(session, ids: list[str]) -> list[PoolGrain]:
    """Pool grains (meshes decoded) for catalog ids, in the given order."""
    from sandgen.catalog.queries import get_grain
    from sandgen.catalog.storage import decode_mesh

    pool = []
    for gid in ids:
        g = get_grain(session, gid, with_mesh=True)
        v, f = decode_mesh(g.mesh)
        pool.append(PoolGrain(id=g.id, vertices=v, faces=f,
                              metrics={"D": g.d, "C": g.c, "F": g.f, "E": g.e, "volume": g.volume}))
    return pool


def estimated_volume(session, filters: Filters) -> float:
    """Mean volume (mm^3) of grains matching filters that no catalog grain matches yet: the catalog's
    median volume / D^3 ratio (0.15 for an empty catalog, about that of F50-like grains) times the
    cube of the middle of the D range (or of the catalog's median D, 0.23 mm when empty)."""
    from sqlalchemy import select

    from sandgen.catalog.models import Grain

    rows = np.array(session.execute(select(Grain.d, Grain.volume).limit(5000)).all(), dtype=np.float64).reshape(-1, 2)
    ratio = float(np.median(rows[:, 1] / rows[:, 0] ** 3)) if len(rows) else 0.15
    d_typical = float(np.median(rows[:, 0])) if len(rows) else 0.23
    lo = filters.d_min if filters.d_min is not None else min(d_typical, filters.d_max or d_typical)
    hi = filters.d_max if filters.d_max is not None else max(d_typical, lo)
    return ratio * (0.5 * (lo + hi)) ** 3
