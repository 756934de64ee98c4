"""Grain pictures (sandgen.geometry.picture), rendered once per grain and kept as files.

A grain's mesh never changes, so its picture is made the first time it is asked for and then read
back: `DATA_DIR/pictures/v<RENDERER_VERSION>/<first two hex digits of the id>/<id>.png`, written
whole or not at all (a temporary file renamed into place), so processes sharing the data folder
(an API's workers, several API processes) may render the same grain at once and either copy wins.
A new renderer version starts a new folder; the old one can be deleted.

In one process, concurrent first requests for a grain's picture render it once: the first renders,
the others wait for it and read its file (one lock per grain being rendered); at most RENDER_SLOTS
pictures are rendered at once, so a burst of first requests holds a bounded amount of memory.

A grain whose stored mesh is gone raises MeshNotStored (a LookupError); one whose stored bytes do not
decode to a drawable mesh raises MeshNotDrawable (sandgen.geometry.picture): neither is cached, both
are cheap to raise again.

Pictures are not made when grains are stored: a picture costs about as much CPU as a worker spends
on generating the grain, and most grains of a large catalog are never looked at.
"""

from __future__ import annotations

import logging
import os
import tempfile
import threading
import time
from contextlib import contextmanager
from pathlib import Path

from sqlalchemy import select
from sqlalchemy.orm import Session

from sandgen.catalog.models import Grain
from sandgen.geometry.picture import PICTURE_SIZE, RENDERER_VERSION, MeshNotDrawable, picture_png

log = logging.getLogger("sandgen.catalog.pictures")

#: Pictures rendered at once in a process.
RENDER_SLOTS = max(2, os.cpu_count() or 2)
_slots = threading.BoundedSemaphore(RENDER_SLOTS)
_guard = threading.Lock()
_rendering: dict[str, list] = {}  # grain id -> [its lock, threads holding or waiting for it]


class MeshNotStored(LookupError):
    """The catalog holds no mesh for the grain (empty, or a reference to a mesh that is gone)."""


@contextmanager
def _grain_lock(grain_id: str):
    """Hold the lock of one grain's picture (threads asking for other grains do not wait)."""
    with _guard:
        entry = _rendering.setdefault(grain_id, [threading.Lock(), 0])
        entry[1] += 1
    try:
        with entry[0]:
            yield
    finally:
        with _guard:
            entry[1] -= 1
            if entry[1] == 0:
                del _rendering[grain_id]


def pictures_dir(data_dir: Path) -> Path:
    """The folder of the current renderer's pictures under a data folder."""
    return Path(data_dir) / "pictures" / f"v{RENDERER_VERSION}"


def picture_path(root: Path, grain_id: str) -> Path:
    return root / grain_id[:2] / f"{grain_id}.png"


def picture_etag(grain_id: str) -> str:
    """The picture's entity tag: the grain and the renderer (the mesh of a grain never changes)."""
    return f'"{grain_id}.v{RENDERER_VERSION}.{PICTURE_SIZE}"'


def store_picture(root: Path, grain_id: str, png: bytes) -> bool:
    """Write a picture into the cache atomically; False (logged) when the folder is not writable."""
    path = picture_path(root, grain_id)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{grain_id}.", suffix=".tmp")
        try:
            with os.fdopen(fd, "wb") as out:
                out.write(png)
            os.replace(tmp, path)
        except BaseException:
            Path(tmp).unlink(missing_ok=True)
            raise
    except OSError as exc:
        log.warning("grain picture %s not cached: %s", grain_id, exc)
        return False
    return True


def cached_picture(root: Path, grain_id: str) -> bytes | None:
    try:
        return picture_path(root, grain_id).read_bytes()
    except OSError:
        return None


def grain_exists(session: Session, grain_id: str) -> bool:
    return session.execute(select(Grain.id).where(Grain.id == grain_id)).first() is not None


def stored_mesh(session: Session, grain: Grain):
    """(vertices, faces) of a grain's stored mesh; MeshNotStored or MeshNotDrawable when there is none
    or its bytes do not decode."""
    from sandgen.catalog import queries
    from sandgen.catalog.storage import decode_mesh

    try:
        blob = queries.mesh_blob(session, grain)
    except LookupError as exc:
        raise MeshNotStored(str(exc)) from None
    if not blob:
        raise MeshNotStored(f"grain {grain.id}: no stored mesh")
    try:
        return decode_mesh(blob)
    except Exception as exc:  # noqa: BLE001 - stored bytes of any damage: zlib, struct, PLY or shape errors
        raise MeshNotDrawable(f"its stored mesh does not decode ({type(exc).__name__}: {exc})") from None


def grain_picture_png(session: Session, root: Path, grain_id: str) -> bytes | None:
    """A catalogued grain's picture: from the cache, else rendered from its stored mesh and cached.

    Returns None when there is no such grain; raises MeshNotStored when the catalog holds no mesh for
    it and MeshNotDrawable when its stored mesh cannot be drawn.
    """
    from sandgen.catalog import queries

    if not grain_exists(session, grain_id):
        return None
    png = cached_picture(root, grain_id)
    if png is not None:
        return png
    with _grain_lock(grain_id):
        png = cached_picture(root, grain_id)  # rendered while this thread waited
        if png is not None:
            return png
        grain = queries.get_grain(session, grain_id, with_mesh=True)
        if grain is None:  # deleted in between
            return None
        vertices, faces = stored_mesh(session, grain)
        with _slots:
            start = time.perf_counter()
            png = picture_png(vertices, faces)
        log.info("grain picture %s rendered in %.1f ms", grain_id, 1000 * (time.perf_counter() - start))
        store_picture(root, grain_id, png)
        return png
