"""Acceptance of the grain catalog service, through the generated client (issue 4).

Generate 256 grains; the job is done with exactly 256; a D range + C/F/E region query returns exactly
the grains SQL selects; meshes load in trimesh with the catalogued D and C/F/E; GET /stats equals
`sandgen stats` on the same grains. Once against PostgreSQL + Redis + a Celery worker process, once on
the embedded default with nothing but `sandgen serve`.
"""

import io
import json
import subprocess
import sys
import time

import numpy as np
import pytest
import trimesh
from sandgen_client.api.grains import generate_grains, get_grain_mesh, get_stats, list_grains
from sandgen_client.api.health import readyz
from sandgen_client.api.jobs import get_job
from sandgen_client.models import GenerateRequest, GetGrainMeshFormat
from sqlalchemy import select, text

from sandgen.catalog.db import engine_for
from sandgen.catalog.models import Grain
from sandgen.catalog.storage import decode_mesh
from sandgen.data.folder import write_grain_folder
from sandgen.geometry.metrics import grain_metrics

pytestmark = pytest.mark.integration

N = 256


def _wait_done(client, job_id: str, timeout: float = 600.0):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        job = get_job.sync(job_id, client=client)
        if job.status in ("done", "failed"):
            return job
        time.sleep(0.5)
    raise AssertionError(f"job {job_id} still {job.status} after {timeout} s ({job.n_done} grains)")


def _catalog(settings, job_id):
    """id, D, C, F, E of the job's grains, straight from SQL."""
    with engine_for(settings.catalog_url).connect() as conn:
        rows = conn.execute(text("SELECT id, d, c, f, e FROM grains WHERE job_id = :j"), {"j": job_id}).all()
    return {r.id: (r.d, r.c, r.f, r.e) for r in rows}


def test_generate_query_download_and_stats(deployment, tmp_path):
    client, settings = deployment.client, deployment.settings
    ready = readyz.sync_detailed(client=client)
    assert ready.status_code == 200, ready.content

    accepted = generate_grains.sync_detailed(client=client, body=GenerateRequest(n=N, seed=21))
    assert accepted.status_code == 202, accepted.content
    job = _wait_done(client, accepted.parsed.id)
    assert (job.status, job.n_done, job.n_requested, job.progress, job.error) == ("done", N, N, 1.0, None)
    catalog = _catalog(settings, job.id)
    assert len(catalog) == N

    # A D range and a C/F/E region chosen from the data; the answer must be exactly SQL's.
    m = np.array(list(catalog.values()))
    d_lo, d_hi = np.quantile(m[:, 0], [0.2, 0.8])
    c_lo, f_hi, e_lo = np.quantile(m[:, 1], 0.2), np.quantile(m[:, 2], 0.8), np.quantile(m[:, 3], 0.1)
    region = dict(d_min=round(float(d_lo), 6), d_max=round(float(d_hi), 6))
    cfe = f"{c_lo:.6f}:,:{f_hi:.6f},{e_lo:.6f}:"
    c_lo, f_hi, e_lo = (float(x) for x in (f"{c_lo:.6f}", f"{f_hi:.6f}", f"{e_lo:.6f}"))
    with engine_for(settings.catalog_url).connect() as conn:
        expected = set(conn.execute(
            select(Grain.id).where(Grain.job_id == job.id, Grain.d >= region["d_min"], Grain.d <= region["d_max"],
                                   Grain.c >= c_lo, Grain.f <= f_hi, Grain.e >= e_lo)).scalars())
    got, cursor = [], None
    while True:
        page = list_grains.sync(client=client, job=job.id, cfe=cfe, limit=50, **region,
                                **({"cursor": cursor} if cursor else {}))
        got += page.items
        cursor = page.next_cursor
        if not cursor:
            break
    assert 0 < len(expected) < N
    assert len(got) == len({g.id for g in got}) == len(expected)
    assert {g.id for g in got} == expected
    assert [g.d_mm for g in got] == sorted(g.d_mm for g in got)

    # Meshes download and measure as catalogued.
    for grain, fmt in zip(got[:3], ("stl", "ply", "obj")):
        r = get_grain_mesh.sync_detailed(grain.id, client=client, format_=GetGrainMeshFormat(fmt))
        assert r.status_code == 200
        mesh = trimesh.load(io.BytesIO(r.content), file_type=fmt, process=fmt == "stl", force="mesh")
        measured = grain_metrics(np.asarray(mesh.vertices), np.asarray(mesh.faces))
        np.testing.assert_allclose([measured[k] for k in "DCFE"], [grain.d_mm, grain.c, grain.f, grain.e], atol=1e-5)

    # GET /stats equals `sandgen stats` on the same grains exported to a grain folder.
    api_stats = get_stats.sync(client=client, job=job.id).to_dict()
    with engine_for(settings.catalog_url).connect() as conn:
        rows = conn.execute(select(Grain.id, Grain.mesh).where(Grain.job_id == job.id)).all()
    folder = tmp_path / "exported"
    write_grain_folder(folder, [r.id for r in rows], [decode_mesh(r.mesh) for r in rows], {"kind": "generated"})
    cli = subprocess.run([sys.executable, "-m", "services.cli", "stats", str(folder), "--json"],
                         capture_output=True, text=True, check=True)
    cli_stats = json.loads(cli.stdout)
    assert api_stats["count"] == cli_stats["count"] == N
    for part in ("size", "shape"):
        for key, value in cli_stats[part].items():
            assert api_stats[part][key] == pytest.approx(value, rel=1e-5, abs=1e-7), (part, key)
