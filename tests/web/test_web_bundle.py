"""The shipped bundle follows its sources, and the API serves it at / with a strict CSP (no browser)."""

from __future__ import annotations

import hashlib
import json
import re
from pathlib import Path

import pytest
from fastapi.testclient import TestClient

from sandgen.catalog.db import engine_for
from sandgen.config import Settings
from services.api.app import create_app
from services.api.routes.web import STATIC_DIR

WEB = Path(__file__).resolve().parents[2] / "web"
REBUILD = "cd web && npm ci && npm run build"


def sources_digest(web: Path = WEB) -> str:
    """The hash web/build.mjs records: sha256 over 'path NUL content NUL' of each source, in path order."""
    files = ["package.json", "package-lock.json", "build.mjs", "../shared/sandgen/reference/f50_paper_tables.json"]
    files += [p.relative_to(web).as_posix() for p in (web / "src").rglob("*") if p.is_file()]
    h = hashlib.sha256()
    for rel in sorted(files):
        h.update(rel.encode() + b"\0")
        h.update((web / rel).read_bytes())
        h.update(b"\0")
    return h.hexdigest()


def test_the_shipped_bundle_is_built_from_the_current_sources():
    manifest = json.loads((STATIC_DIR / "build.json").read_text())
    assert manifest["sources_sha256"] == sources_digest(), f"web/ changed since the bundle was built: run `{REBUILD}`"
    shipped = {p.name for p in STATIC_DIR.iterdir() if p.name != "build.json"}
    assert shipped == set(manifest["files"]), f"services/api/static differs from the build: run `{REBUILD}`"
    for name, digest in manifest["files"].items():
        assert hashlib.sha256((STATIC_DIR / name).read_bytes()).hexdigest() == digest, f"{name} was edited: run `{REBUILD}`"


def test_the_digest_moves_with_any_source(tmp_path):
    """A check that cannot fail is no check: editing a source changes the digest."""
    import shutil

    copy = tmp_path / "web"
    shutil.copytree(WEB, copy, ignore=shutil.ignore_patterns("node_modules"))
    (tmp_path / "shared/sandgen/reference").mkdir(parents=True)
    shutil.copy(WEB / "../shared/sandgen/reference/f50_paper_tables.json", tmp_path / "shared/sandgen/reference")
    before = sources_digest(copy)
    assert before == sources_digest()
    (copy / "src" / "style.css").write_text((copy / "src" / "style.css").read_text() + "\n")
    assert sources_digest(copy) != before


def test_the_page_has_no_inline_script_or_style():
    html = (STATIC_DIR / "index.html").read_text()
    scripts = re.findall(r"<script\b[^>]*>(.*?)</script>", html, flags=re.S)
    assert scripts and all(not s.strip() for s in scripts), "inline script in index.html"
    assert not re.search(r"<style\b", html) and not re.search(r"\sstyle=", html)
    assert not re.search(r"\son[a-z]+=", html), "inline event handler in index.html"
    assert not re.search(r"https?://", html), "the page must load nothing from another origin"


def test_no_browser_fails_the_browser_tests_with_the_install_command(monkeypatch):
    from web_helpers import require_chromium

    monkeypatch.setenv("SANDGEN_CHROMIUM", "/nonexistent/chromium")
    with pytest.raises(pytest.fail.Exception, match="apt-get update && apt-get install -y chromium"):
        require_chromium()
    monkeypatch.delenv("SANDGEN_CHROMIUM")
    assert require_chromium()  # this machine has one (.ci/run installs it)


@pytest.fixture(params=["open reads", "keyed reads"])
def client(request, tmp_path):
    keyed = request.param == "keyed reads"
    settings = Settings(database_url=None, celery_broker_url=None, sandgen_data_dir=tmp_path,
                        sandgen_embedded_worker=False, sandgen_require_keys=keyed, sandgen_keys_for_reads=keyed)
    with TestClient(create_app(settings)) as c:
        yield c, keyed
    engine_for(settings.catalog_url).dispose()


def test_the_api_serves_the_page_with_a_strict_csp(client):
    c, keyed = client
    page = c.get("/")
    assert page.status_code == 200 and page.headers["content-type"].startswith("text/html")
    csp = dict(d.strip().split(" ", 1) for d in page.headers["content-security-policy"].split(";"))
    assert csp["default-src"] == "'none'" and csp["script-src"] == "'self'" and csp["style-src"] == "'self'"
    assert csp["connect-src"] == "'self'" and csp["frame-ancestors"] == "'none'"
    assert "unsafe" not in page.headers["content-security-policy"]
    for asset in re.findall(r'(?:src|href)="(/static/[^"]+)"', page.text):
        r = c.get(asset)
        assert r.status_code == 200, asset
    assert c.get("/static/app.js").headers["content-type"].startswith(("text/javascript", "application/javascript"))
    assert c.get("/static/nothing.js").status_code == 404
    # the page is static; the API keeps its own rules (reads keyed when configured)
    assert c.get("/grains").status_code == (401 if keyed else 200)
    assert "/" not in c.get("/openapi.json").json()["paths"]
