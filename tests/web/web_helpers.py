"""Helpers of the browser tests: finding Chromium, waiting on the page, catalogs of real synthetic grains."""

from __future__ import annotations

import os
import shutil
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
#: Screenshots of the browser tests (out/ is not committed; docs/img holds the README's copies).
SHOTS = ROOT / "out" / "web"
#: Grains of the catalog the load time is measured on.
BIG_CATALOG = 50_000
INSTALL = "apt-get update && apt-get install -y chromium"
#: Headless, offline, no GPU: WebGL runs on SwiftShader (software).
CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync",
                 "--use-angle=swiftshader", "--enable-unsafe-swiftshader"]


def chromium_path() -> str | None:
    """The Chromium binary: SANDGEN_CHROMIUM when set, else `chromium` on PATH, else /usr/bin/chromium."""
    given = os.environ.get("SANDGEN_CHROMIUM")
    for candidate in ([given] if given else [shutil.which("chromium"), "/usr/bin/chromium"]):
        if candidate and Path(candidate).is_file() and os.access(candidate, os.X_OK):
            return candidate
    return None


def require_chromium() -> str:
    """The Chromium binary, or a test failure naming the command that installs it."""
    path = chromium_path()
    if path is None:
        pytest.fail(f"no Chromium found for the browser tests: install it with `{INSTALL}` (as root; .ci/run "
                    "does it), or set SANDGEN_CHROMIUM to its path", pytrace=False)
    return path


def wait_js(page, function: str, arg=None, timeout_s: float = 30.0):
    """Poll a JS function of one argument until it returns a truthy value; return that value.

    (Playwright's wait_for_function evaluates its predicate with eval, which the page's CSP forbids.)
    """
    import time

    deadline = time.monotonic() + timeout_s
    while True:
        value = page.evaluate(function, arg)
        if value:
            return value
        if time.monotonic() > deadline:
            raise AssertionError(f"timed out after {timeout_s} s waiting for {function} ({arg!r})")
        page.wait_for_timeout(50)


def real_grains(n: int, seed: int, scales=(1.0,)) -> list[tuple]:
    """(mesh bytes as stored, metrics) of n real synthetic F50-like grains, each at every scale."""
    from sandgen.catalog.storage import encode_mesh
    from sandgen.data.synth import synth_grains
    from sandgen.geometry.metrics import grain_metrics

    verts, faces = synth_grains(n, seed=seed)
    return [(encode_mesh(v * s, faces), grain_metrics(v * s, faces)) for v in verts for s in scales]


def fill_catalog(catalog: Path, grains: list[tuple], count: int) -> None:
    """Migrate the SQLite catalog file and insert `count` rows cycling through `grains` (no job).

    One bulk insert without a journal, rows in id order: 50,000 grains take seconds, not a minute.
    """
    import sqlite3
    import uuid
    from datetime import datetime, timezone

    from sandgen.catalog.db import engine_for, upgrade
    from sandgen.catalog.models import sample_bucket

    url = f"sqlite:///{catalog}"
    upgrade(url)
    engine_for(url).dispose()
    now = datetime.now(timezone.utc).strftime("%Y-%m-%d %H:%M:%S.%f")
    ids = [str(uuid.uuid4()) for _ in range(count)]
    rows = sorted((ids[i], "synthetic", None, 0, i, i, m["D"], m["C"], m["F"], m["E"], m["volume"],
                   m["area"], int(bool(m["watertight"])), int(m["n_vertices"]), blob, now, sample_bucket(ids[i]))
                  for i, (blob, m) in ((i, grains[i % len(grains)]) for i in range(count)))
    con = sqlite3.connect(catalog)
    try:
        con.execute("PRAGMA journal_mode=OFF")
        con.execute("PRAGMA synchronous=OFF")
        con.executemany("INSERT INTO grains (id, model_version, job_id, batch_index, sample_index, seed, d, c, f, e,"
                        " volume, area, watertight, n_vertices, mesh, created_at, sample_bucket)"
                        " VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)", rows)
        con.commit()
        con.execute("PRAGMA journal_mode=WAL")
    finally:
        con.close()


def pixel_std(png: bytes) -> float:
    """Standard deviation of the grey levels of a PNG (0 for a blank image)."""
    import io

    from PIL import Image

    return float(np.asarray(Image.open(io.BytesIO(png)).convert("L"), dtype=np.float64).std())


def placed_assembly_bundle(out_zip: Path, n: int = 7, seed: int = 4) -> dict:
    """A bundle of n real synthetic grains set side by side on the container floor (no pour), measured
    and written by the assembly code itself (sandgen.assembly); returns its metrics."""
    from sandgen.assembly import metrics as am
    from sandgen.assembly.bundle import container_mesh, write_bundle
    from sandgen.assembly.deposition import Container
    from sandgen.assembly.pipeline import measure
    from sandgen.assembly.sections import all_sections
    from sandgen.data.synth import synth_grains

    container = Container(diameter_mm=1.4, height_mm=0.6)
    verts, faces = synth_grains(n, seed=seed)
    angles = np.linspace(0, 2 * np.pi, n - 1, endpoint=False)
    spots = [(0.0, 0.0)] + [(0.42 * np.cos(a), 0.42 * np.sin(a)) for a in angles]
    world, centres = [], []
    for v, (x, y) in zip(verts, spots):
        v = v - am.centroid(v, faces)
        v = v + [x, y, -v[:, 2].min() + 0.005]
        world.append(v)
        centres.append(am.centroid(v, faces))
    median_d = float(np.median([np.ptp(v, axis=0).max() for v in world]))
    metrics, edges = measure(world, [faces] * n, np.array(centres), container, median_d, 0.03)
    rows = [{"id": k, "source_id": f"synthetic-{k}", "D": 0.0, "C": 0.0, "F": 0.0, "E": 0.0, "volume": 0.0,
             "x": c[0], "y": c[1], "z": c[2], "qw": 1.0, "qx": 0.0, "qy": 0.0, "qz": 0.0}
            for k, c in enumerate(centres)]
    images = all_sections(world, [faces] * n, container.radius_mm, container.height_mm)
    write_bundle(out_zip, "stl", world, [faces] * n, container_mesh(container.radius_mm, container.height_mm, 0.1),
                 rows, metrics, edges, images, {"kind": "sandgen assembly", "source": {"placed": True}})
    return metrics
