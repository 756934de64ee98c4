"""schemathesis against the served OpenAPI document (service mode: uvicorn process, PostgreSQL, Redis).

Bounded: at most MAX_EXAMPLES generated cases per operation, derandomised (fixed seed), so CI runs the
same cases every time. Checks: no 5xx, status codes, content types, headers and bodies conform to the
document, schema-invalid requests are refused. One check is left out: "schema-valid data accepted",
since the API refuses with 422 what a JSON schema cannot express (an unknown model name, d_min > d_max,
cfe given with c_min): those refusals are tested by name in tests/api/test_api_validation.py.
Nothing consumes the generation queue: accepted jobs stay queued and are dropped with the scratch
database.
"""

from __future__ import annotations

import collections
import json
from pathlib import Path

import pytest
import schemathesis
from hypothesis import HealthCheck, given, settings
from schemathesis.specs.openapi.checks import positive_data_acceptance

from sandgen.catalog.db import session_scope, upgrade
from sandgen.testing.catalog import ellipsoid_grains, scratch_postgres, seed_catalog
from sandgen.config import Settings
from sandgen.security.keystore import create_key
from sandgen.testing.reliability import record_schemathesis
from sandgen.testing.servers import RedisServer
from services.api.server import ApiServer

MAX_EXAMPLES = 25
CASES: collections.Counter = collections.Counter()
FAILURES: collections.Counter = collections.Counter()


@pytest.fixture(scope="module")
def served(tmp_path_factory, tiny_model_dir):
    """(base URL, API key) of a served API over a seeded scratch PostgreSQL catalog and a private Redis."""
    tmp = tmp_path_factory.mktemp("fuzz")
    broker = RedisServer(tmp / "redis.log")
    try:
        with scratch_postgres("test_fuzz") as url:
            settings = Settings(database_url=url, celery_broker_url=broker.url, sandgen_data_dir=tmp,
                                sandgen_model_dir=tiny_model_dir, sandgen_require_keys=True,
                                sandgen_rate_limit_per_minute=100_000,
                                # the fuzzer asks every operation without a key, many times a minute from
                                # one address: it checks the 401, not the throttle (tests/security does)
                                sandgen_auth_failures_per_minute=100_000)
            upgrade(url)
            seed_catalog(settings, ellipsoid_grains(40, seed=11), batch_size=16)
            with session_scope(settings) as s:
                _, token = create_key(s, "fuzz", "admin", max_queued_grains=10**9)
            server = ApiServer(settings, log_path=tmp / "api.log")
            try:
                yield server.url, token
            finally:
                server.stop()
    finally:
        broker.kill()
        if CASES:
            record_schemathesis(len(CASES), sum(CASES.values()), sum(FAILURES.values()))


@pytest.fixture(scope="module")
def api_schema(served):
    """The OpenAPI document as the server serves it."""
    return schemathesis.openapi.from_url(served[0] + "/openapi.json")


def _operations() -> list[tuple[str, str]]:
    """(path, method) of every operation of the committed document (a test keeps it equal to the served one)."""
    doc = json.loads((Path(__file__).resolve().parents[2] / "openapi.json").read_text())
    return [(path, method) for path, ops in doc["paths"].items() for method in ops]


@pytest.mark.parametrize("path, method", _operations(), ids=lambda v: v)
def test_api_conforms(api_schema, served, path, method):
    operation = api_schema[path][method]
    label = f"{method.upper()} {path}"

    @given(case=operation.as_strategy())
    @settings(max_examples=MAX_EXAMPLES, derandomize=True, deadline=None, database=None,
              suppress_health_check=list(HealthCheck))
    def check(case):
        CASES[label] += 1
        try:
            case.call_and_validate(base_url=served[0], headers={"X-API-Key": served[1]}, timeout=30,
                                   excluded_checks=[positive_data_acceptance])
        except BaseException:
            FAILURES[label] += 1
            raise

    check()
