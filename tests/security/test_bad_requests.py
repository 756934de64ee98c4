"""A battery of bad requests to the real app: each is refused with a 4xx and a clear message, and
nothing changes in the catalog. Downloads take ids only: paths in an id find nothing."""

import pytest
from fastapi.testclient import TestClient
from sqlalchemy import func, select

from sandgen.catalog.db import engine_for, session_scope, upgrade
from sandgen.catalog.models import Assembly, Grain, Job
from sandgen.testing.catalog import ellipsoid_grains, seed_catalog
from sandgen.config import MAX_GENERATE_N, Settings
from sandgen.security.keystore import create_key
from sandgen.testing.reliability import record_bad_input
from services.api.app import create_app

J = "application/json"
BAD = [
    # (method, path, kwargs, expected status, words in the message)
    ("post", "/grains:generate", {"json": {"n": 0}}, 422, "greater than or equal to 1"),
    ("post", "/grains:generate", {"json": {"n": -5}}, 422, "greater than or equal to 1"),
    ("post", "/grains:generate", {"json": {"n": MAX_GENERATE_N + 1}}, 422, f"less than or equal to {MAX_GENERATE_N}"),
    ("post", "/grains:generate", {"json": {"n": 10**30}}, 422, "less than or equal to"),
    ("post", "/grains:generate", {"json": {"n": "ten"}}, 422, "valid integer"),
    ("post", "/grains:generate", {"json": {"n": 1.5}}, 422, "integer"),
    ("post", "/grains:generate", {"json": {}}, 422, "Field required"),
    ("post", "/grains:generate", {"json": [1, 2]}, 422, "dictionary"),
    ("post", "/grains:generate", {"json": {"n": 5, "model": "nope"}}, 422, "unknown model"),
    ("post", "/grains:generate", {"json": {"n": 5, "model": "../../etc/passwd"}}, 422, "unknown model"),
    ("post", "/grains:generate", {"json": {"n": 5, "model": "/tmp"}}, 422, "unknown model"),
    ("post", "/grains:generate", {"json": {"n": 5, "backend": "cuda"}}, 422, "onnx"),
    ("post", "/grains:generate", {"json": {"n": 5, "sampler": "euler"}}, 422, "ddim"),
    ("post", "/grains:generate", {"json": {"n": 5, "steps": 0}}, 422, "greater than or equal to 1"),
    ("post", "/grains:generate", {"json": {"n": 5, "steps": 10**6}}, 422, "less than or equal to"),
    ("post", "/grains:generate", {"json": {"n": 5, "seed": -1}}, 422, "greater than or equal to 0"),
    ("post", "/grains:generate", {"json": {"n": 5, "seed": 2**40}}, 422, "less than or equal to"),
    ("post", "/grains:generate", {"json": {"n": 5, "admin": True}}, 422, "Extra inputs"),
    ("post", "/grains:generate", {"content": b'{"n": 5', "headers": {"Content-Type": J}}, 422, "JSON"),
    ("post", "/grains:generate", {"content": b'{"n": NaN}', "headers": {"Content-Type": J}}, 422, ""),
    ("post", "/grains:generate", {"content": b"\xff\xfe\x00junk", "headers": {"Content-Type": J}}, 400, "parsing"),
    ("post", "/grains:generate", {"content": b"n=5", "headers": {"Content-Type": "text/plain"}}, 422, ""),
    ("get", "/grains", {"params": {"d_min": 0.5, "d_max": 0.1}}, 422, "greater than d_max"),
    ("get", "/grains", {"params": {"c_min": 2}}, 422, "less than or equal to 1"),
    ("get", "/grains", {"params": {"e_max": -0.5}}, 422, "greater than or equal to 0"),
    ("get", "/grains", {"params": {"d_min": "nan"}}, 422, ""),
    ("get", "/grains", {"params": {"d_max": "inf"}}, 422, ""),
    ("get", "/grains", {"params": {"limit": 10**6}}, 422, "less than or equal to"),
    ("get", "/grains", {"params": {"cursor": "'; DROP TABLE grains; --"}}, 422, "cursor"),
    ("get", "/grains", {"params": {"format": "xml"}}, 422, "json"),
    ("get", "/grains", {"params": {"order": "random"}}, 422, "asc"),
    ("get", "/grains", {"params": {"cfe": "1:0,,"}}, 422, "greater than"),
    ("get", "/grains", {"params": {"cfe": "x" * 500}}, 422, "at most 200"),
    ("get", "/stats", {"params": {"f_min": 0.9, "f_max": 0.1}}, 422, "greater than f_max"),
    ("get", "/grains/{gid}/mesh", {"params": {"format": "vtk"}}, 422, "stl"),
    ("get", "/grains/{gid}/mesh", {"params": {"format": "../../x"}}, 422, "stl"),
    ("get", "/grains/..%2F..%2Fetc%2Fpasswd/mesh", {}, 404, "Not Found"),  # no route takes a path
    ("get", "/grains/%2e%2e%2fcatalog.sqlite", {}, 404, "Not Found"),
    ("get", "/grains/{gid}%00", {}, 422, "control characters"),
    ("get", "/grains/{gid}x", {}, 404, "no grain"),  # not a UUID: looked up nowhere
    ("get", "/jobs/../../etc/passwd", {}, 404, ""),
    ("get", "/assemblies/..%2F..%2Fetc%2Fpasswd/bundle", {}, 404, "Not Found"),
    ("get", "/assemblies/..%2Fbundles/bundle", {}, 404, ""),
    ("post", "/assemblies", {"json": {"size": {"d_min": 0.4, "d_max": 0.1}}}, 422, "d_min must not exceed d_max"),
    ("post", "/assemblies", {"json": {"shape": {"C": [0.9, 0.1]}}}, 422, "lo <= hi"),
    ("post", "/assemblies", {"json": {"container": {"diameter_mm": 0}}}, 422, "greater than"),
    ("post", "/assemblies", {"json": {"container": {"height_mm": 1e9}}}, 422, "less than or equal to"),
    ("post", "/assemblies", {"json": {"format": "exe"}}, 422, "stl"),
    ("post", "/assemblies", {"json": {"source": "/etc"}}, 422, "catalog"),
]


@pytest.fixture(scope="module")
def app_client(tmp_path_factory, tiny_model_dir):
    tmp = tmp_path_factory.mktemp("bad")
    settings = Settings(database_url=f"sqlite:///{tmp / 'catalog.sqlite'}", celery_broker_url=None,
                        sandgen_data_dir=tmp, sandgen_embedded_worker=False, sandgen_model_dir=tiny_model_dir,
                        sandgen_require_keys=True)
    upgrade(settings.catalog_url)
    seed_catalog(settings, ellipsoid_grains(20, seed=4), batch_size=10)
    with session_scope(settings) as s:
        _, token = create_key(s, "bad", "admin")
        gid = s.execute(select(Grain.id).limit(1)).scalar_one()
    with TestClient(create_app(settings), headers={"X-API-Key": token}) as client:
        yield settings, client, gid
    engine_for(settings.catalog_url).dispose()


def _counts(settings):
    with session_scope(settings) as s:
        return tuple(s.execute(select(func.count()).select_from(t)).scalar_one() for t in (Grain, Job, Assembly))


def test_bad_requests_are_refused_clearly_and_change_nothing(app_client):
    settings, client, gid = app_client
    before = _counts(settings)
    unclear, outcomes = [], []
    for method, path, kwargs, status, words in BAD:
        r = getattr(client, method)(path.replace("{gid}", gid), **kwargs)
        detail = r.json().get("detail") if r.headers.get("content-type", "").startswith(J) else None
        text = detail if isinstance(detail, str) else " ".join(f"{d.get('loc')} {d.get('msg')}" for d in detail or [])
        clear = r.status_code == status and bool(text) and words in text
        outcomes.append(r.status_code if clear else None)  # an unclear answer counts as not refused
        if not clear:
            unclear.append((method, path, kwargs, r.status_code, r.text[:200]))
    record_bad_input("http_requests", outcomes)
    assert not unclear, unclear
    assert _counts(settings) == before
