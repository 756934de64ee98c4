"""Fixtures of the browser tests: headless Chromium (Debian's package, driven by Playwright) and
`sandgen serve` processes holding catalogs of real synthetic grains.

A missing browser fails these tests with the command that installs it (they never skip).
"""

from __future__ import annotations

import os
import shutil
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest

from sandgen.config import Settings
from services.api.server import ApiServer

ROOT = Path(__file__).resolve().parents[2]
#: Screenshots of the browser tests (out/ is not committed; docs/img holds the README's copies).
SHOTS = ROOT / "out" / "web"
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


@pytest.fixture(scope="session")
def browser(tmp_path_factory):
    """One headless Chromium for the session, with a fresh profile."""
    path = require_chromium()
    from playwright.sync_api import sync_playwright

    profile = tmp_path_factory.mktemp("chromium-profile")
    with sync_playwright() as pw:
        context = pw.chromium.launch_persistent_context(
            str(profile), executable_path=path, args=CHROMIUM_ARGS, headless=True, accept_downloads=True,
            viewport={"width": 1280, "height": 900}, device_scale_factor=1)
        try:
            yield context
        finally:
            context.close()


class PageWatch:
    """A page, with the console errors and CSP violations it reported."""

    def __init__(self, page):
        self.page, self.errors = page, []
        page.on("console", lambda m: self.errors.append(m.text) if m.type == "error" else None)
        page.on("pageerror", lambda e: self.errors.append(str(e)))

    def csp_violations(self) -> list:
        return self.page.evaluate("window.__violations || []")


@pytest.fixture
def page(browser):
    """A new tab; fails the test when the page logged an error or broke its CSP."""
    tab = browser.new_page()
    tab.add_init_script("window.__violations = [];"
                        "document.addEventListener('securitypolicyviolation',"
                        " e => window.__violations.push(e.violatedDirective + ' ' + e.blockedURI));")
    watch = PageWatch(tab)
    yield watch
    violations = watch.csp_violations() if not tab.is_closed() else []
    tab.close()
    assert not violations, f"Content-Security-Policy violations: {violations}"
    assert not watch.errors, f"errors in the page: {watch.errors}"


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

    url = f"sqlite:///{catalog}"
    upgrade(url)
    engine_for(url).dispose()
    now = datetime.now(timezone.utc).strftime("%Y-%m-%d %H:%M:%S.%f")
    rows = sorted((str(uuid.uuid4()), "synthetic", None, 0, i, i, m["D"], m["C"], m["F"], m["E"], m["volume"],
                   m["area"], int(bool(m["watertight"])), int(m["n_vertices"]), blob, now)
                  for i, (blob, m) in ((i, grains[i % len(grains)]) for i in range(count)))
    con = sqlite3.connect(catalog)
    try:
        con.execute("PRAGMA journal_mode=OFF")
        con.execute("PRAGMA synchronous=OFF")
        con.executemany("INSERT INTO grains (id, model_version, job_id, batch_index, sample_index, seed, d, c, f, e,"
                        " volume, area, watertight, n_vertices, mesh, created_at)"
                        " VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)", rows)
        con.commit()
        con.execute("PRAGMA journal_mode=WAL")
    finally:
        con.close()


@dataclass
class Site:
    url: str
    settings: Settings
    key: str | None
    server: ApiServer


SMALL_CATALOG = 40


@pytest.fixture(scope="module")
def site(tmp_path_factory, tiny_model_dir):
    """`sandgen serve` (embedded: SQLite + in-process worker, keys required) over 40 real synthetic
    grains, with a `generate` key."""
    from sandgen.catalog.db import engine_for, session_scope
    from sandgen.security.keystore import create_key

    data = tmp_path_factory.mktemp("web-site")
    settings = Settings(database_url=None, celery_broker_url=None, sandgen_data_dir=data,
                        sandgen_model_dir=tiny_model_dir, sandgen_require_keys=True)
    fill_catalog(data / "catalog.sqlite", real_grains(SMALL_CATALOG, seed=3), SMALL_CATALOG)
    with session_scope(settings) as s:
        _, token = create_key(s, "web-tests", ["generate"])
    engine_for(settings.catalog_url).dispose()
    with ApiServer(settings, log_path=data / "api.log") as server:
        yield Site(server.url, settings, token, server)


def pixel_std(png: bytes) -> float:
    """Standard deviation of the grey levels of a PNG (0 for a blank image)."""
    import io

    from PIL import Image

    return float(np.asarray(Image.open(io.BytesIO(png)).convert("L"), dtype=np.float64).std())
