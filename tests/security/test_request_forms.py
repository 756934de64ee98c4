"""Forms of a request that must not pass for others: Unicode digits in `cfe`, an encoded slash in a
path, a trailing slash after a static file; a 422 that says back only a little of a huge input; the
API documentation from the server's own files under its own Content-Security-Policy."""

import re

import pytest
from fastapi.testclient import TestClient
from sqlalchemy import func, select

from sandgen.catalog.db import engine_for, session_scope, upgrade
from sandgen.catalog.models import Job
from sandgen.config import Settings
from sandgen.testing.catalog import ellipsoid_grains, seed_catalog
from services.api.app import create_app

# C in [0.3, 0.6] written with digits float() takes and this API must not: Arabic-Indic, full-width,
# mathematical bold, and a trailing no-break space.
UNICODE_CFE = ["\u0660.\u0663:0.6,,", "\uff10.\uff13:0.6,,", "\U0001d7ce.\U0001d7d1:0.6,,", "0.3:0.6\u00a0,,"]


@pytest.fixture(scope="module")
def app_client(tmp_path_factory, tiny_model_dir):
    """The real app (embedded catalog on SQLite, no worker, keys not required) over two stored grains."""
    tmp = tmp_path_factory.mktemp("forms")
    settings = Settings(database_url=f"sqlite:///{tmp / 'catalog.sqlite'}", celery_broker_url=None,
                        sandgen_data_dir=tmp, sandgen_embedded_worker=False, sandgen_model_dir=tiny_model_dir,
                        sandgen_require_keys=False)
    upgrade(settings.catalog_url)
    seed_catalog(settings, ellipsoid_grains(2))
    with TestClient(create_app(settings), base_url="http://localhost") as client:
        yield settings, client
    engine_for(settings.catalog_url).dispose()


def _jobs(settings) -> int:
    with session_scope(settings) as s:
        return s.execute(select(func.count()).select_from(Job)).scalar_one()


@pytest.mark.parametrize("cfe", UNICODE_CFE, ids=["arabic-indic", "full-width", "math-bold", "trailing-nbsp"])
def test_cfe_takes_ascii_digits_only(app_client, cfe):
    settings, client = app_client
    jobs_before = _jobs(settings)
    listed = client.get("/grains", params={"cfe": cfe})
    stats = client.get("/stats", params={"cfe": cfe})
    generated = client.post("/grains:generate", json={"n": 1, "cfe": cfe})
    for r in (listed, stats, generated):
        assert r.status_code == 422 and "ASCII digits" in r.text, (r.status_code, r.text[:300])
    assert _jobs(settings) == jobs_before
    assert client.get("/grains", params={"cfe": " 0.3 : 0.6 ,,"}).status_code == 200  # ASCII spaces still do


def test_an_encoded_slash_reaches_no_route(app_client):
    _, client = app_client
    grain_id = client.get("/grains").json()["items"][0]["id"]
    assert client.get(f"/grains/{grain_id}/mesh").status_code == 200
    for path in (f"/grains/{grain_id}%2Fmesh", f"/grains/{grain_id}%2fmesh"):
        r = client.get(path)
        assert r.status_code == 404 and r.headers["content-type"] == "application/json", (path, r.status_code)
        assert "encoded slash" in r.json()["detail"]


def test_a_static_file_is_served_at_its_own_path_only(app_client):
    _, client = app_client
    assert client.get("/static/app.js").status_code == 200
    for path in ("/static/app.js/", "/static/style.css/"):
        r = client.get(path)
        assert r.status_code == 404 and "function" not in r.text, path


def test_a_422_says_back_only_the_start_of_a_huge_input(app_client):
    settings, client = app_client
    jobs_before, huge = _jobs(settings), "x" * 50_000
    answers = [client.get("/grains", params={"d_min": huge}),
               client.post("/grains:generate", json={"n": 1, "model": huge}),
               client.post("/grains:generate", json={"n": 1, "steps": [huge]})]
    for r in answers:
        assert r.status_code == 422, r.text[:300]
        assert len(r.content) < 2_000, len(r.content)
        assert "characters in all)" in r.text
    assert _jobs(settings) == jobs_before
    short = client.get("/grains", params={"d_min": "abc"})
    assert short.status_code == 422 and short.json()["detail"][0]["input"] == "abc"  # short inputs as sent


def test_docs_come_from_the_server_itself_under_its_csp(app_client):
    _, client = app_client
    page = client.get("/docs")
    assert page.status_code == 200 and page.headers["content-type"].startswith("text/html")
    csp = page.headers["content-security-policy"]
    assert "frame-ancestors 'none'" in csp and "script-src 'self'" in csp and "default-src 'none'" in csp
    assert page.headers["x-frame-options"] == "DENY"
    assert "<script>" not in page.text  # no inline script: 'self' alone runs it
    refs = re.findall(r'(?:src|href)="([^"]+)"', page.text)
    assert refs and all(ref.startswith("/docs/") for ref in refs), refs  # nothing from another origin
    for ref in refs:
        r = client.get(ref)
        assert r.status_code == 200 and len(r.content) > 100, ref
        assert r.headers["content-security-policy"] == csp
    assert "SwaggerUIBundle" in client.get("/docs/swagger-ui-bundle.js").text
    assert "/openapi.json" in client.get("/docs/start.js").text
    assert client.get("/docs/../pyproject.toml").status_code == 404
    assert client.get("/docs/index.html").status_code == 404  # only the files the page uses
