"""A deposition that fails or whose Blender process dies mid-pour: the assembly is failed with its
reason, the catalog's grains stay, and the same request poured again succeeds."""

import io
import os
import re
import signal
import time
import zipfile
from pathlib import Path

import httpx
import pytest

from conftest import wait_for
from sandgen.config import Settings
from sandgen.testing.catalog import ellipsoid_grains, seed_catalog
from sandgen.testing.reliability import record_fault
from sandgen.testing.servers import descendants

pytestmark = [pytest.mark.faults, pytest.mark.timeout(420)]
SEEDED = 300
SAFE_MEMBER = re.compile(r"[A-Za-z0-9_][A-Za-z0-9_.-]*(/[A-Za-z0-9_][A-Za-z0-9_.-]*)*")
REQUEST = {"container": {"diameter_mm": 0.8, "height_mm": 0.8}, "seed": 5, "format": "stl"}


def _blender_children(worker_pid: int) -> list[int]:
    found = []
    for pid in descendants(worker_pid):
        try:
            cmd = Path(f"/proc/{pid}/cmdline").read_bytes().replace(b"\0", b" ")
        except OSError:
            continue
        if b"sandgen.assembly.blender_pour" in cmd:
            found.append(pid)
    return found


def _assembly(api, aid, headers):
    return httpx.get(f"{api.url}/assemblies/{aid}", headers=headers, timeout=30).json()


def _grains(cluster) -> int:
    return cluster.sql("SELECT count(*) FROM grains")[0][0]


@pytest.fixture(scope="module")
def seeded(cluster):
    seed_catalog(Settings(database_url=cluster.direct_url), ellipsoid_grains(SEEDED, seed=21), batch_size=100)
    return cluster


def test_failed_deposition_is_recorded_and_grains_stay(seeded):
    cluster = seeded
    api = cluster.api()
    worker = cluster.worker("deposition", queues="deposition")
    try:
        t0 = time.monotonic()
        r = httpx.post(f"{api.url}/assemblies", json={"container": {"diameter_mm": 0.06, "height_mm": 0.06}},
                       headers=cluster.headers(), timeout=30)
        assert r.status_code == 202, r.text
        aid = r.json()["id"]
        failed = wait_for(lambda: (a := _assembly(api, aid, cluster.headers()))["status"] in ("failed", "done") and a, 120,
                          "the assembly to fail")
        bundle = httpx.get(f"{api.url}/assemblies/{aid}/bundle", headers=cluster.headers(), timeout=30)
        record_fault("deposition_fails", grains_expected=SEEDED, grains_found=_grains(cluster),
                     expected={"status": "failed", "error_given": True, "bundle_status": 409},
                     observed={"status": failed["status"], "error_given": bool(failed["error"]),
                               "bundle_status": bundle.status_code},
                     seconds=round(time.monotonic() - t0, 1), detail={"error": (failed["error"] or "")[:200]})
        assert failed["status"] == "failed" and failed["error"], failed
        assert bundle.status_code == 409 and "failed" in bundle.json()["detail"]
        assert _grains(cluster) == SEEDED
    finally:
        worker.stop()


def test_blender_killed_mid_pour_then_retried(seeded):
    cluster = seeded
    api = cluster.api()
    worker = cluster.worker("deposition-kill", queues="deposition")
    try:
        t0 = time.monotonic()
        r = httpx.post(f"{api.url}/assemblies", json=REQUEST, headers=cluster.headers(), timeout=30)
        assert r.status_code == 202, r.text
        aid = r.json()["id"]
        victims = wait_for(lambda: _blender_children(worker.pid), 120, "the Blender pour to start", poll_s=0.2)
        for pid in victims:
            os.kill(pid, signal.SIGKILL)
        failed = wait_for(lambda: (a := _assembly(api, aid, cluster.headers()))["status"] in ("failed", "done") and a, 120,
                          "the assembly to be failed")
        assert failed["status"] == "failed" and failed["error"], failed
        assert worker.alive()  # the worker survives its child's death
        assert _grains(cluster) == SEEDED

        again = httpx.post(f"{api.url}/assemblies", json=REQUEST, headers=cluster.headers(), timeout=30)
        assert again.status_code == 202
        rid = again.json()["id"]
        done = wait_for(lambda: (a := _assembly(api, rid, cluster.headers()))["status"] in ("failed", "done") and a, 300,
                        "the retried assembly to finish", poll_s=1.0)
        bundle = httpx.get(f"{api.url}/assemblies/{rid}/bundle", headers=cluster.headers(), timeout=60)
        record_fault("blender_killed_mid_pour", grains_expected=SEEDED, grains_found=_grains(cluster),
                     expected={"killed_status": "failed", "worker_alive": True, "retry_status": "done",
                               "bundle_status": 200},
                     observed={"killed_status": failed["status"], "worker_alive": worker.alive(),
                               "retry_status": done["status"], "bundle_status": bundle.status_code},
                     seconds=round(time.monotonic() - t0, 1),
                     detail={"error": (failed["error"] or "")[:200], "retry_error": (done.get("error") or "")[:200]})
        assert done["status"] == "done", done
        assert bundle.status_code == 200 and bundle.content[:2] == b"PK"
        names = zipfile.ZipFile(io.BytesIO(bundle.content)).namelist()
        unsafe = [n for n in names if not SAFE_MEMBER.fullmatch(n) or ".." in n.split("/") or n.startswith("/")]
        assert names and not unsafe, unsafe
        assert _grains(cluster) == SEEDED
    finally:
        worker.stop()
