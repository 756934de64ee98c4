"""`sandgen serve` as a process: its embedded worker child starts with it and ends with it."""

import os
import time
from pathlib import Path

import httpx
import pytest

from sandgen.config import Settings
from services.api.server import ApiServer

pytestmark = pytest.mark.integration


def _children(pid: int) -> set[int]:
    out = set()
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[1]) == pid:
            out.add(int(stat.parent.name))
    return out


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0] != "Z"


def test_sigterm_stops_the_server_and_its_worker(tmp_path, tiny_model_dir):
    settings = Settings(database_url=None, celery_broker_url=None, sandgen_data_dir=tmp_path,
                        sandgen_model_dir=tiny_model_dir)
    server = ApiServer(settings, log_path=tmp_path / "api.log")
    try:
        deadline = time.monotonic() + 60
        while httpx.get(server.url + "/readyz").status_code != 200:  # the worker child is up
            assert time.monotonic() < deadline, server.log_tail()
            time.sleep(0.2)
        children = _children(server.pid)
        assert children, "the embedded worker should be a child of the server"
    finally:
        code = server.stop(timeout=30)
    # uvicorn shuts down gracefully, then exits by the signal it caught (-15)
    assert code in (0, -15) and "Application shutdown complete" in server.log_tail(), (code, server.log_tail())
    time.sleep(0.5)
    assert not [pid for pid in children if _alive(pid)]


def test_a_server_dies_with_the_process_that_started_it(tmp_path):
    """A test or bench run killed outright leaves no `sandgen serve` behind."""
    import subprocess
    import sys

    script = (
        "import os\n"
        "from sandgen.config import Settings\n"
        "from services.api.server import ApiServer\n"
        f"s = Settings(database_url=None, celery_broker_url=None, sandgen_data_dir={str(tmp_path)!r},"
        " sandgen_embedded_worker=False)\n"
        "print(ApiServer(s).pid, flush=True)\n"
        "os._exit(0)\n"
    )
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=120, check=True)
    pid = int(out.stdout.strip().splitlines()[-1])
    deadline = time.monotonic() + 20
    while _alive_or_zombie(pid) and time.monotonic() < deadline:
        time.sleep(0.2)
    assert not _alive_or_zombie(pid)


def _alive_or_zombie(pid: int) -> bool:
    try:
        os.kill(pid, 0)
        return True
    except ProcessLookupError:
        return False
