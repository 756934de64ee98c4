"""Helpers for tests and benches of the catalog: scratch PostgreSQL databases, measured synthetic grains.

Nothing here fakes a result: synthetic grains are real meshes (random ellipsoids built with trimesh)
measured by sandgen.geometry.metrics.
"""

from __future__ import annotations

import uuid
from contextlib import contextmanager
from typing import Iterator

import numpy as np

from sandgen.catalog.jobs import GrainRecord

POSTGRES_ADMIN_URL = "postgresql://postgres@127.0.0.1:5432/postgres"


def postgres_available(admin_url: str = POSTGRES_ADMIN_URL) -> bool:
    """True when the local PostgreSQL accepts connections."""
    import psycopg

    try:
        with psycopg.connect(admin_url, connect_timeout=3):
            return True
    except psycopg.Error:
        return False


@contextmanager
def scratch_postgres(prefix: str = "sandgen_test", admin_url: str = POSTGRES_ADMIN_URL) -> Iterator[str]:
    """A fresh, empty PostgreSQL database for the duration of the block; yields its SQLAlchemy URL.

    The database is dropped afterwards (connections still open are terminated). RuntimeError when
    no PostgreSQL answers at `admin_url`.
    """
    import psycopg

    from sandgen.catalog.db import engine_for

    if not postgres_available(admin_url):
        raise RuntimeError(f"no PostgreSQL at {admin_url.rsplit('@', 1)[-1]} to make a scratch database in")
    name = f"{prefix}_{uuid.uuid4().hex[:10]}"
    with psycopg.connect(admin_url, autocommit=True) as conn:
        conn.execute(f'CREATE DATABASE "{name}"')
    base = admin_url.rsplit("/", 1)[0].replace("postgresql://", "postgresql+psycopg://", 1)
    url = f"{base}/{name}"
    try:
        yield url
    finally:
        engine_for(url).dispose()
        with psycopg.connect(admin_url, autocommit=True) as conn:
            conn.execute(f'DROP DATABASE IF EXISTS "{name}" WITH (FORCE)')


def ellipsoid_grains(n: int, seed: int = 0, subdivisions: int = 2) -> list[GrainRecord]:
    """n measured grain meshes: noisy, randomly rotated ellipsoids of size about 0.1 to 0.5 mm.

    Parameters
    ----------
    subdivisions : icosphere level (2 = 162 vertices, 3 = 642).

    Returns
    -------
    GrainRecords with sample_index 0..n-1 and metrics from sandgen.geometry.metrics.grain_metrics.
    """
    import trimesh
    from scipy.spatial.transform import Rotation

    from sandgen.geometry.metrics import grain_metrics

    rng = np.random.default_rng(seed)
    sphere = trimesh.creation.icosphere(subdivisions=subdivisions)
    base, faces = np.asarray(sphere.vertices), np.asarray(sphere.faces, dtype=np.int64)
    out = []
    for i in range(n):
        axes = np.sort(rng.uniform(0.4, 1.0, 3))[::-1] * rng.uniform(0.05, 0.25)
        radial = 1.0 + 0.03 * rng.standard_normal((len(base), 1))
        v = (base * radial * axes) @ Rotation.random(random_state=rng).as_matrix().T
        out.append(GrainRecord(i, v, faces, grain_metrics(v, faces)))
    return out


def seed_catalog(settings, records: list[GrainRecord], model_version: str = "synthetic-test",
                 batch_size: int = 128, model_name: str | None = None) -> str:
    """Store records as a finished generation job of one model (through the real insert path); returns
    the job id."""
    from sandgen.catalog import jobs
    from sandgen.catalog.db import session_scope

    sizes = jobs.batch_sizes(len(records), batch_size)
    with session_scope(settings) as s:
        job_id = jobs.create_generation_job(s, len(records), {"synthetic": True}, model_version, batch_size,
                                            list(range(len(sizes)))).id
    start = 0
    for index, size in enumerate(sizes):
        batch = [GrainRecord(k, r.vertices, r.faces, r.metrics) for k, r in enumerate(records[start:start + size])]
        with session_scope(settings) as s:
            jobs.complete_batch(s, job_id, index, batch, model_name=model_name)
        start += size
    return job_id
