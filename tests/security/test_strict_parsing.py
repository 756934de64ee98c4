"""Strict parsing: duplicate JSON keys, repeated query parameters, booleans or `1_0` for integers,
and a reference source the server lacks are refused when the request arrives; timestamps carry a zone."""

from datetime import datetime

from fastapi.testclient import TestClient
from sqlalchemy import func, select

from sandgen.catalog.db import engine_for, session_scope, upgrade
from sandgen.catalog.models import Assembly, Job
from sandgen.config import Settings
from sandgen.testing.reliability import record_bad_input
from services.api.app import create_app

J = {"Content-Type": "application/json"}
BAD = [  # (method, path, kwargs, words in the answer)
    ("post", "/grains:generate", {"content": b'{"n": 20000, "n": 1}', "headers": J}, "more than once"),
    ("post", "/assemblies", {"content": b'{"size": {"d_min": 0.1, "d_min": 0.2}}', "headers": J}, "more than once"),
    ("post", "/grains:generate", {"json": {"n": True}}, "integer"),
    ("post", "/grains:generate", {"json": {"n": 1.0}}, "integer"),
    ("post", "/grains:generate", {"json": {"n": "3"}}, "integer"),
    ("post", "/grains:generate", {"json": {"n": 1, "seed": False}}, "integer"),
    ("post", "/grains:generate", {"json": {"n": 1, "steps": True}}, "integer"),
    ("post", "/assemblies", {"json": {"seed": True}}, "integer"),
    ("post", "/assemblies", {"json": {"source": "reference"}}, "SANDGEN_REFERENCE_DIR"),
    ("get", "/grains?limit=5&limit=6", {}, "more than once"),
    ("get", "/stats?d_min=0.1&d_min=0.2", {}, "more than once"),
    ("get", "/grains?limit=1_0", {}, "decimal integer"),
    ("get", "/grains?limit=true", {}, "decimal integer"),
    ("get", "/grains?limit=%2010", {}, "decimal integer"),
    ("get", "/grains?d_min=1_0", {}, "decimal number"),
    ("get", "/grains?d_max=0x10", {}, "decimal number"),
]


def test_lenient_forms_are_refused_and_timestamps_carry_a_zone(tmp_path, tiny_model_dir):
    settings = Settings(database_url=f"sqlite:///{tmp_path / 'catalog.sqlite'}", celery_broker_url=None,
                        sandgen_data_dir=tmp_path, sandgen_embedded_worker=False, sandgen_model_dir=tiny_model_dir,
                        sandgen_require_keys=False)
    upgrade(settings.catalog_url)
    with TestClient(create_app(settings)) as client:
        answers = [getattr(client, m)(path, **kw) for m, path, kw, _ in BAD]
        record_bad_input("strict_parsing", [r.status_code for r in answers])
        for (m, path, kw, words), r in zip(BAD, answers):
            assert r.status_code == 422 and words in r.text, (m, path, kw, r.status_code, r.text[:300])
        with session_scope(settings) as s:
            assert [s.execute(select(func.count()).select_from(t)).scalar_one() for t in (Job, Assembly)] == [0, 0]
        assert client.get("/grains?limit=10&d_min=0.1e0").status_code == 200  # the plain forms still work
        job = client.post("/grains:generate", json={"n": 2}).json()
        asm = client.post("/assemblies", json={}).json()
        for stamp in (job["created_at"], asm["created_at"], asm["updated_at"]):
            assert datetime.fromisoformat(stamp).utcoffset() is not None, stamp
    engine_for(settings.catalog_url).dispose()
