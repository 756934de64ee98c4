"""NUL bytes, control characters and lone surrogates in any text value: a 422 that says why, never a
500, on SQLite and on PostgreSQL (which refuses NUL in text and answered such requests with a 500)."""

import base64
import json

import pytest
from fastapi.testclient import TestClient
from sqlalchemy import select

from sandgen.catalog.db import engine_for, session_scope
from sandgen.catalog.models import Grain
from sandgen.config import Settings
from sandgen.security.keystore import create_key
from sandgen.testing.catalog import ellipsoid_grains, seed_catalog
from sandgen.testing.reliability import record_bad_input
from services.api.app import create_app


def _cursor(d, grain_id) -> str:
    return base64.urlsafe_b64encode(json.dumps([d, grain_id]).encode()).decode().rstrip("=")


@pytest.fixture
def keyed_app(catalog_url, tmp_path, tiny_model_dir):
    settings = Settings(database_url=catalog_url, celery_broker_url=None, sandgen_data_dir=tmp_path,
                        sandgen_embedded_worker=False, sandgen_model_dir=tiny_model_dir, sandgen_require_keys=True)
    seed_catalog(settings, ellipsoid_grains(3, seed=5, subdivisions=1))
    with session_scope(settings) as s:
        _, token = create_key(s, "text", "admin")
        gid = s.execute(select(Grain.id).limit(1)).scalar_one()
    with TestClient(create_app(settings), headers={"X-API-Key": token}) as client:
        yield client, gid
    engine_for(catalog_url).dispose()


J = {"Content-Type": "application/json"}
CASES = [  # (method, path, kwargs): each one was a 500 on PostgreSQL or when the 422 echoed the input
    ("get", "/grains/%00", {}),
    ("get", "/grains/x%00/mesh", {}),
    ("get", "/grains/{gid}%01", {}),
    ("get", "/jobs/%00", {}),
    ("get", "/assemblies/%00", {}),
    ("get", "/assemblies/%00/bundle", {}),
    ("post", "/jobs/%00:cancel", {}),
    ("get", "/grains?model=%00", {}),
    ("get", "/grains?job=%00", {}),
    ("get", "/stats?model=a%00b", {}),
    ("get", "/grains?cfe=0.1:0.2%00,,", {}),
    ("get", "/grains", {"params": {"cursor": _cursor(0.1, "\u0000")}}),
    ("get", "/grains", {"params": {"cursor": _cursor(0.1, "x" * 40)}}),
    ("post", "/grains:generate", {"content": b'{"n": 1, "model": "a\\u0000b"}', "headers": J}),
    ("post", "/grains:generate", {"content": b'{"n": "\\ud800"}', "headers": J}),
    ("post", "/grains:generate", {"content": b'{"n": 1, "model": "\\udfff"}', "headers": J}),
    ("post", "/grains:generate", {"content": b'{"x\\ud800": 1}', "headers": J}),
    ("post", "/assemblies", {"content": b'{"format": "\\ud800"}', "headers": J}),
    ("post", "/assemblies", {"content": b'{"source": "catalog\\u0000"}', "headers": J}),
]


def test_text_with_nul_or_surrogates_is_a_clear_422(keyed_app, catalog_url):
    client, gid = keyed_app
    answers = [getattr(client, method)(path.replace("{gid}", gid), **kw) for method, path, kw in CASES]
    record_bad_input(f"text_nul_surrogate_{catalog_url.split(':')[0].split('+')[0]}", [r.status_code for r in answers])
    for (method, path, _), r in zip(CASES, answers):
        assert r.status_code == 422, (method, path, r.status_code, r.text[:300])
        assert r.json()["detail"], (method, path)
    echoed = answers[14].json()["detail"][0]["input"]
    assert echoed == "\\ud800"  # escaped, not dropped: the client sees what it sent

