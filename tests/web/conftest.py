"""Fixtures of the browser tests: headless Chromium (Debian's package, driven by Playwright) and
`sandgen serve` processes holding catalogs of real synthetic grains.

A missing browser fails these tests with the command that installs it (they never skip).
"""

from __future__ import annotations

import shutil
import tempfile
from dataclasses import dataclass
from pathlib import Path

import pytest

from sandgen.config import Settings
from services.api.server import ApiServer
from web_helpers import BIG_CATALOG, CHROMIUM_ARGS, fill_catalog, real_grains, require_chromium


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


@pytest.fixture(scope="module")
def big_site(tmp_path_factory):
    """`sandgen serve` (embedded, no worker) over 50,000 rows reusing 48 real synthetic meshes (16 grains
    at 3 scales) with their own measures; the catalog lives in RAM (/dev/shm) when there is one."""
    shm = Path("/dev/shm")
    data = Path(tempfile.mkdtemp(prefix="sandgen-web-", dir=shm if shm.is_dir() else tmp_path_factory.getbasetemp()))
    try:
        fill_catalog(data / "catalog.sqlite", real_grains(16, seed=5, scales=(0.8, 1.0, 1.25)), BIG_CATALOG)
        settings = Settings(database_url=None, celery_broker_url=None, sandgen_data_dir=data,
                            sandgen_embedded_worker=False)
        with ApiServer(settings, log_path=data / "api.log") as server:
            yield Site(server.url, settings, None, server)
    finally:
        shutil.rmtree(data, ignore_errors=True)
