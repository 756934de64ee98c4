"""Every text field of the API, from the served OpenAPI document, with a NUL byte, a control character
and a lone surrogate in it, against a PostgreSQL catalog: each request is refused with a 4xx (never a
5xx), and the catalog is unchanged."""

from __future__ import annotations

import json
from urllib.parse import quote

import pytest
from fastapi.testclient import TestClient
from sqlalchemy import func, select

from sandgen.catalog.db import engine_for, session_scope, upgrade
from sandgen.catalog.models import Assembly, Grain, Job
from sandgen.config import Settings
from sandgen.security.keystore import create_key
from sandgen.testing.catalog import ellipsoid_grains, scratch_postgres, seed_catalog
from sandgen.testing.reliability import record_bad_input
from services.api.app import create_app

#: Raw query/path text (percent-encoded) and JSON text (escaped) of the values tried. A URL cannot
#: carry a lone surrogate (its bytes are invalid UTF-8 and are decoded as U+FFFD): only JSON can.
QUERY_VALUES = ("a%00b", "%01", "%7F")  # NUL, SOH, DEL
JSON_VALUES = ('"a\\u0000b"', '"\\u001b"', '"\\ud800"')


def _is_text(schema: dict) -> bool:
    if schema.get("type") == "string" or "enum" in schema:
        return True
    return any(_is_text(s) for s in schema.get("anyOf", []))


def _resolve(doc: dict, schema: dict) -> dict:
    while "$ref" in schema:
        schema = doc["components"]["schemas"][schema["$ref"].rsplit("/", 1)[1]]
    return schema


def _cases(doc: dict, gid: str) -> list[tuple[str, str, bytes | None]]:
    """(method, url, JSON body or None) for each text field of each operation and each value."""
    out = []
    for path, ops in doc["paths"].items():
        for method, op in ops.items():
            params = op.get("parameters", [])
            base = path
            for p in params:
                if p["in"] == "path":
                    base = base.replace("{" + p["name"] + "}", gid)
            for p in params:
                if not _is_text(p.get("schema", {})):
                    continue
                for value in QUERY_VALUES:
                    if p["in"] == "path":
                        url = path.replace("{" + p["name"] + "}", quote(gid) + value)
                        for q in params:
                            url = url.replace("{" + q["name"] + "}", gid)
                    else:
                        url = f"{base}?{p['name']}={value}"
                    out.append((method, url, None))
            body = op.get("requestBody", {}).get("content", {}).get("application/json")
            if body is None:
                continue
            schema = _resolve(doc, body["schema"])
            valid = {"n": 1} if "n" in schema.get("required", []) else {}
            for name, prop in schema.get("properties", {}).items():
                prop = _resolve(doc, prop)
                if not _is_text(prop):
                    continue
                for value in JSON_VALUES:
                    fields = [f'"{k}": {json.dumps(v)}' for k, v in valid.items() if k != name]
                    out.append((method, base, ("{" + ", ".join(fields + [f'"{name}": {value}']) + "}").encode()))
            out.append((method, base, b'{"n": 1, "\\ud800": 1}'))  # a key no UTF-8 encoder takes
    return out


@pytest.fixture(scope="module")
def pg_client(tmp_path_factory, tiny_model_dir):
    tmp = tmp_path_factory.mktemp("textfuzz")
    with scratch_postgres("test_textfuzz") as url:
        settings = Settings(database_url=url, celery_broker_url=None, sandgen_data_dir=tmp,
                            sandgen_embedded_worker=False, sandgen_model_dir=tiny_model_dir,
                            sandgen_require_keys=True)
        upgrade(url)
        seed_catalog(settings, ellipsoid_grains(3, seed=7, subdivisions=1))
        with session_scope(settings) as s:
            _, token = create_key(s, "fuzz", "admin")
            gid = s.execute(select(Grain.id).limit(1)).scalar_one()
        with TestClient(create_app(settings), headers={"X-API-Key": token}) as client:
            yield settings, client, gid
        engine_for(url).dispose()


def _counts(settings):
    with session_scope(settings) as s:
        return tuple(s.execute(select(func.count()).select_from(t)).scalar_one() for t in (Grain, Job, Assembly))


def test_every_text_field_refuses_nul_controls_and_surrogates(pg_client):
    settings, client, gid = pg_client
    doc = client.get("/openapi.json").json()
    cases = _cases(doc, gid)
    before = _counts(settings)
    answers = []
    for method, url, body in cases:
        headers = {"Content-Type": "application/json"} if body is not None else {}
        answers.append(client.request(method.upper(), url, content=body, headers=headers).status_code)
    record_bad_input("text_fuzz_postgresql", answers)
    wrong = [(m, u, b, code) for (m, u, b), code in zip(cases, answers) if not 400 <= code < 500]
    assert len(cases) >= 40
    assert not wrong, wrong
    assert _counts(settings) == before
