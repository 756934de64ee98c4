"""The built wheel works outside the checkout: installed into a fresh virtual environment (no torch,
no extra), run from a folder outside the checkout with no PYTHONPATH, it generates, measures, migrates
and serves with the model, migrations and reference data it carries.

The wheel is cached by a hash of its sources (scripts/wheel_env.py); the install is fresh every run.
"""

from __future__ import annotations

import importlib.util
import json
import os
import socket
import subprocess
import time
from pathlib import Path

import httpx
import pytest

pytestmark = pytest.mark.slow  # a long module: a parallel run starts it early

ROOT = Path(__file__).resolve().parents[2]
_spec = importlib.util.spec_from_file_location("wheel_env", ROOT / "scripts" / "wheel_env.py")
wheel_env = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(wheel_env)

INSTALL_BUDGET_S = 120  # the fresh install of the base environment (about 30 s on two cores)
PROBE = """
import importlib.util, json, sandgen, services
from sandgen.paths import DEFAULT_MODEL_DIR, MIGRATIONS_DIR, PAPER_TABLES
print(json.dumps({"sandgen": sandgen.__file__, "services": services.__file__, "model": str(DEFAULT_MODEL_DIR),
                  "migrations": str(MIGRATIONS_DIR), "tables": PAPER_TABLES.is_file(),
                  "extras_found": [m for m in ("torch", "psycopg", "celery", "redis", "bpy")
                                   if importlib.util.find_spec(m) is not None]}))
"""


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    """(venv, run folder, environment) of a fresh base install of the wheel."""
    base = tmp_path_factory.mktemp("wheel")
    venv, run = base / "venv", base / "run"
    seconds = wheel_env.fresh_env(venv, wheel_env.built_wheel())
    assert seconds < INSTALL_BUDGET_S, f"the fresh install took {seconds:.0f} s"
    run.mkdir()
    env = {k: v for k, v in os.environ.items()
           if k not in ("PYTHONPATH", "DATABASE_URL", "CELERY_BROKER_URL") and not k.startswith("SANDGEN_")}
    env["SANDGEN_DATA_DIR"] = str(base / "data")
    return venv, run, env


def _sandgen(installed, *args) -> dict:
    venv, run, env = installed
    proc = subprocess.run([str(venv / "bin" / "sandgen"), *args, "--json"], cwd=run, env=env, capture_output=True,
                          text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return json.loads(proc.stdout)


def test_the_wheel_carries_code_and_data_and_no_extra(installed):
    venv, run, env = installed
    out = subprocess.run([str(venv / "bin" / "python"), "-c", PROBE], cwd=run, env=env, capture_output=True,
                         text=True, check=True).stdout
    found = json.loads(out)
    for key in ("sandgen", "services", "model", "migrations"):
        assert Path(found[key]).is_relative_to(venv), (key, found[key])  # nothing from the checkout
    assert found["tables"] and found["extras_found"] == []


def test_generate_and_stats_from_the_wheel(installed):
    venv = installed[0]
    gen = _sandgen(installed, "generate", "--n", "8", "--seed", "0", "--out", "g")
    assert gen["count"] == 8 and gen["backend"] == "onnx" and Path(gen["model_dir"]).is_relative_to(venv)
    stats = _sandgen(installed, "stats", "g")
    assert stats["count"] == 8
    assert stats["size"]["mean"] == pytest.approx(gen["size"]["mean"]) and 0.05 < stats["size"]["mean"] < 1.0
    assert 0 < stats["shape"]["C_mean"] < 1


MISSING_EXTRAS = """
import json, sys
from typer.testing import CliRunner
from services.cli.main import app
out = []
for args in json.loads(sys.argv[1]):
    res = CliRunner().invoke(app, args)
    out.append([res.exit_code, res.output])
print(json.dumps(out))
"""


def test_a_command_that_needs_a_missing_extra_names_it(installed):
    venv, run, env = installed
    cases = {"torch": ["generate", "--n", "2", "--out", "t", "--backend", "torch"], "service": ["worker"],
             "deposition": ["assemble", "--source", "reference", "--reference", "g", "--out", "a.zip"]}
    proc = subprocess.run([str(venv / "bin" / "python"), "-c", MISSING_EXTRAS, json.dumps(list(cases.values()))],
                          cwd=run, env=env, capture_output=True, text=True, timeout=120, check=True)
    for extra, (code, output) in zip(cases, json.loads(proc.stdout)):
        assert code == 2 and f"pip install 'sandgen[{extra}]'" in output, (extra, output)


def test_migrate_from_the_wheel_reaches_the_checkouts_newest_revision(installed):
    from sandgen.catalog.db import head_revision

    done = _sandgen(installed, "migrate")
    assert done["revision"] == head_revision() and done["catalog"].endswith("/data/catalog.sqlite")


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_serve_from_the_wheel_migrates_answers_readyz_and_generates(installed):
    venv, run, env = installed
    port = _free_port()
    server = subprocess.Popen([str(venv / "bin" / "sandgen"), "serve", "--port", str(port)], cwd=run, env=env,
                              stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    url = f"http://127.0.0.1:{port}"
    try:
        deadline, ready = time.monotonic() + 60, None
        while time.monotonic() < deadline and server.poll() is None:
            try:
                ready = httpx.get(f"{url}/readyz", timeout=2)
                if ready.status_code == 200:
                    break
            except httpx.TransportError:
                pass
            time.sleep(0.3)
        assert ready is not None and ready.status_code == 200, server.stdout.read() if server.poll() is not None else ready
        assert ready.json() == {"status": "ready", "mode": "embedded",
                                "checks": {"database": "ok", "broker": "ok", "model": "ok", "rate_limiter": "ok"}}
        job = httpx.post(f"{url}/grains:generate", json={"n": 4, "seed": 1}, timeout=10)
        assert job.status_code == 202, job.text
        deadline = time.monotonic() + 120
        while (body := httpx.get(f"{url}/jobs/{job.json()['id']}", timeout=10).json())["status"] not in ("done", "failed"):
            assert time.monotonic() < deadline, body
            time.sleep(0.5)
        assert body["status"] == "done" and body["n_done"] == 4, body
        assert httpx.get(f"{url}/stats", timeout=10).json()["count"] == 4
    finally:
        server.terminate()
        try:
            server.wait(timeout=20)
        except subprocess.TimeoutExpired:
            server.kill()
            server.wait()
