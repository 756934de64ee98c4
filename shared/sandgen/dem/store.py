"""Clumps kept in the catalog (table grain_clumps): computed once per grain, accuracy and resolution,
read back by every later assembly that uses the grain."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from sandgen.dem.clumps import DEFAULT_RESOLUTION, Clump, check_accuracy, make_clump


def accuracy_key(accuracy: float) -> int:
    """The catalog key of an accuracy: x 1000, rounded."""
    return int(round(check_accuracy(accuracy) * 1000))


def stored_clumps(session, grain_ids: list[str], accuracy: float,
                  resolution: int = DEFAULT_RESOLUTION) -> dict[str, Clump]:
    """The clumps the catalog holds for these grains at this accuracy and resolution."""
    from sqlalchemy import select

    from sandgen.catalog.models import GrainClump

    key = accuracy_key(accuracy)
    out: dict[str, Clump] = {}
    ids = list(dict.fromkeys(grain_ids))
    for start in range(0, len(ids), 500):
        rows = session.execute(select(GrainClump).where(
            GrainClump.grain_id.in_(ids[start:start + 500]), GrainClump.accuracy_milli == key,
            GrainClump.resolution == int(resolution))).scalars()
        for r in rows:
            out[r.grain_id] = Clump.from_bytes(r.spheres, key / 1000.0, r.errors)
    return out


def catalog_clumps(session, grains: list[tuple[str, np.ndarray, np.ndarray, float | None]], accuracy: float,
                   resolution: int = DEFAULT_RESOLUTION,
                   progress: Callable[[int, int], None] | None = None) -> dict[str, Clump]:
    """Clumps of catalog grains (id, vertices mm, faces, D mm or None), in the frame of their stored
    meshes: read where stored, else computed and stored (flushed; the caller's transaction commits).
    progress(done, total) is called after each computed clump."""
    from sqlalchemy.exc import IntegrityError

    from sandgen.catalog.models import GrainClump

    have = stored_clumps(session, [g[0] for g in grains], accuracy, resolution)
    missing = [g for g in grains if g[0] not in have]
    for k, (gid, v, f, d) in enumerate(missing):
        if gid in have:
            continue
        clump = make_clump(v, f, accuracy, resolution, d_mm=d)
        have[gid] = clump
        try:
            with session.begin_nested():
                session.add(GrainClump(grain_id=gid, accuracy_milli=accuracy_key(accuracy), resolution=int(resolution),
                                       n_spheres=clump.n_spheres, spheres=clump.to_bytes(), errors=clump.errors))
        except IntegrityError:  # another assembly stored the same clump meanwhile: same inputs, same clump
            pass
        if progress:
            progress(k + 1, len(missing))
    return have
