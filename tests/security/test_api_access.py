"""HTTP access control on the real app: keys, scopes, rate limits (real Redis), queue caps, hosts, CORS,
body sizes, and 503 when the catalog database is gone. No worker runs: nothing is generated."""

import socket
import time

import pytest
from fastapi.testclient import TestClient
from sqlalchemy import func, select

from sandgen.catalog.db import engine_for, session_scope, upgrade
from sandgen.catalog.models import Job
from sandgen.config import Settings
from sandgen.security.keystore import create_key, revoke_key
from sandgen.testing.reliability import record_bad_input
from services.api.app import create_app

def _settings(tmp_path, model_dir, redis_url, **over) -> Settings:
    base = dict(database_url=f"sqlite:///{tmp_path / 'catalog.sqlite'}", celery_broker_url=None,
                sandgen_data_dir=tmp_path, sandgen_embedded_worker=False, sandgen_model_dir=model_dir,
                sandgen_require_keys=True, sandgen_redis_url=redis_url)
    return Settings(**(base | over))


@pytest.fixture
def make_client(tmp_path, tiny_model_dir, redis_url):
    """Build (settings, TestClient) for settings overrides; the catalog is migrated, engines disposed after."""
    made = []

    def make(**over):
        settings = _settings(tmp_path, tiny_model_dir, redis_url, **over)
        upgrade(settings.catalog_url)
        client = TestClient(create_app(settings))
        client.__enter__()
        made.append((settings, client))
        return settings, client

    yield make
    for settings, client in made:
        client.__exit__(None, None, None)
        engine_for(settings.catalog_url).dispose()


def _key(settings, scopes="generate", **limits):
    with session_scope(settings) as s:
        row, token = create_key(s, "test", scopes, **limits)
        return row.id, token


def _jobs(settings):
    with session_scope(settings) as s:
        return s.execute(select(func.count()).select_from(Job)).scalar_one()


def test_generate_needs_a_valid_live_key_with_the_scope(make_client):
    settings, client = make_client()
    key_id, token = _key(settings, "generate")
    _, read_only = _key(settings, "read")
    _, gone = _key(settings, "generate")
    with session_scope(settings) as s:
        revoke_key(s, gone)
    body = {"n": 3, "seed": 1}
    cases = [(None, 401), ("nonsense", 401), (token[:-2] + "zz", 401), (read_only, 403), (gone, 403)]
    answers = [client.post("/grains:generate", json=body, headers={"X-API-Key": header} if header else {})
               for header, _ in cases]
    record_bad_input("api_keys", [r.status_code for r in answers])
    for (header, status), r in zip(cases, answers):
        assert r.status_code == status, (header, r.text)
        assert isinstance(r.json()["detail"], str)
        if status == 401:
            assert r.headers["WWW-Authenticate"] == "X-API-Key"
    assert _jobs(settings) == 0
    r = client.post("/grains:generate", json=body, headers={"X-API-Key": token})
    assert r.status_code == 202, r.text
    assert _jobs(settings) == 1


def test_reads_open_by_default_and_keyed_when_configured(make_client):
    _, client = make_client()
    assert client.get("/grains").status_code == 200
    settings, keyed = make_client(sandgen_keys_for_reads=True)
    _, reader = _key(settings, "read")
    _, generator = _key(settings, "generate")
    assert keyed.get("/grains").status_code == 401
    assert keyed.get("/stats", headers={"X-API-Key": generator}).status_code == 403
    assert keyed.get("/grains", headers={"X-API-Key": reader}).status_code == 200
    assert keyed.get("/healthz").status_code == 200 and keyed.get("/openapi.json").status_code == 200


def test_embedded_default_on_loopback_needs_no_key(make_client):
    settings, client = make_client(sandgen_require_keys=None)
    assert client.post("/grains:generate", json={"n": 2, "seed": 0}).status_code == 202
    _, exposed = make_client(sandgen_require_keys=None, sandgen_host="0.0.0.0")
    assert exposed.post("/grains:generate", json={"n": 2, "seed": 0}).status_code == 401


def test_rate_limit_answers_429_with_retry_after(make_client):
    settings, client = make_client()
    _, token = _key(settings, "generate", rate_limit_per_minute=3)
    _, other = _key(settings, "generate", rate_limit_per_minute=3)
    headers = {"X-API-Key": token}
    codes = [client.post("/grains:generate", json={"n": 1, "seed": i}, headers=headers).status_code
             for i in range(3)]
    refused = client.post("/grains:generate", json={"n": 1}, headers=headers)
    assert codes == [202, 202, 202] and refused.status_code == 429
    assert 1 <= int(refused.headers["Retry-After"]) <= 60 and "3 requests per minute" in refused.json()["detail"]
    assert client.post("/grains:generate", json={"n": 1}, headers={"X-API-Key": other}).status_code == 202
    assert _jobs(settings) == 4


def test_keyed_picture_reads_count_apart_at_ten_times_the_limit(make_client):
    settings, client = make_client(sandgen_keys_for_reads=True)
    _, token = _key(settings, "read", rate_limit_per_minute=2)
    headers = {"X-API-Key": token}
    pictures = [client.get(f"/grains/g{i:05d}/picture.png", headers=headers).status_code for i in range(21)]
    assert pictures == [404] * 20 + [429]  # a grid's pictures: through the limiter, to the route (no such grain)
    over = client.get("/grains/g00000/picture.png", headers=headers)
    assert "20 requests for pictures per minute" in over.json()["detail"]
    reads = [client.get("/grains", headers=headers).status_code for _ in range(3)]
    assert reads == [200, 200, 429]  # the key's own limit is untouched by the pictures


def test_queued_grain_cap_refuses_with_the_figures(make_client):
    settings, client = make_client(sandgen_max_queued_grains=500)
    _, token = _key(settings, "generate")
    headers = {"X-API-Key": token}
    assert client.post("/grains:generate", json={"n": 300}, headers=headers).status_code == 202
    over = client.post("/grains:generate", json={"n": 201}, headers=headers)
    record_bad_input("queue_cap", [over.status_code])
    assert over.status_code == 429
    assert "may cost 300 units, and 201 more would exceed its cap of 500" in over.json()["detail"]
    assert client.post("/grains:generate", json={"n": 200}, headers=headers).status_code == 202
    assert _jobs(settings) == 2


def test_oversized_bodies_get_413(make_client):
    settings, client = make_client(sandgen_max_body_bytes=2048)
    _, token = _key(settings, "generate")
    headers = {"X-API-Key": token, "Content-Type": "application/json"}
    big = b'{"n": 1, "sampler": "' + b"x" * 4096 + b'"}'

    def stream():  # no Content-Length: counted as it arrives
        for _ in range(8):
            yield b" " * 512

    codes = [client.post("/grains:generate", content=body, headers=headers).status_code for body in (big, stream())]
    record_bad_input("oversized_body", codes)
    assert codes == [413, 413]
    assert client.post("/grains:generate", json={"n": 1}, headers={"X-API-Key": token}).status_code == 202
    assert _jobs(settings) == 1


def test_trusted_hosts_and_cors(make_client):
    _, client = make_client(sandgen_allowed_hosts="api.example.org,127.0.0.1",
                            sandgen_cors_origins="https://lab.example.org")
    evil = client.get("/healthz", headers={"Host": "evil.example.com"}).status_code
    record_bad_input("host_header", [evil])
    assert evil == 400
    ok = client.get("/healthz", headers={"Host": "api.example.org", "Origin": "https://lab.example.org"})
    assert ok.status_code == 200 and ok.headers["access-control-allow-origin"] == "https://lab.example.org"
    other = client.get("/healthz", headers={"Host": "api.example.org", "Origin": "https://evil.example.com"})
    assert "access-control-allow-origin" not in other.headers
    pre = client.options("/grains:generate", headers={
        "Host": "api.example.org", "Origin": "https://lab.example.org", "Access-Control-Request-Method": "POST",
        "Access-Control-Request-Headers": "X-API-Key"})
    assert pre.status_code == 200 and "x-api-key" in pre.headers["access-control-allow-headers"].lower()


def _closed_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]  # closed again when the block ends: connections are refused


def test_lost_database_gives_503_fast_never_a_hang(tmp_path, tiny_model_dir, redis_url):
    url = f"postgresql://postgres@127.0.0.1:{_closed_port()}/nowhere?connect_timeout=2"
    settings = _settings(tmp_path, tiny_model_dir, redis_url, database_url=url, celery_broker_url=redis_url,
                         sandgen_require_keys=False)  # service mode: the API starts without its database
    with TestClient(create_app(settings)) as client:
        for method, path, kw in [("get", "/grains", {}), ("get", "/stats", {}),
                                 ("post", "/grains:generate", {"json": {"n": 1}}),
                                 ("get", "/jobs/00000000-0000-4000-8000-000000000000", {})]:
            t0 = time.monotonic()
            r = getattr(client, method)(path, **kw)
            assert r.status_code == 503, (path, r.text)
            assert r.headers["Retry-After"] == "5" and "database is unavailable" in r.json()["detail"]
            assert time.monotonic() - t0 < 10
        ready = client.get("/readyz")
        assert ready.status_code == 503 and ready.json()["checks"]["database"] != "ok"
