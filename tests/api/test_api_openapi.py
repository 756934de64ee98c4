"""The committed OpenAPI document and client follow the app."""

import json
from pathlib import Path

from services.api.openapi_dump import openapi_document, render

ROOT = Path(__file__).resolve().parents[2]


def test_committed_openapi_matches_the_app():
    committed = (ROOT / "openapi.json").read_text()
    assert committed == render(), "the API changed: run `make openapi` (python -m services.api.openapi_dump openapi.json) and regenerate the client (clients/python/codegen/regenerate.sh)"


def test_generated_client_has_every_operation():
    doc = json.loads((ROOT / "openapi.json").read_text())
    operations = {op["operationId"] for path in doc["paths"].values() for op in path.values()}
    modules = {p.stem for p in (ROOT / "clients/python/sandgen_client/api").rglob("*.py") if p.stem != "__init__"}
    assert operations <= modules, f"client lacks {sorted(operations - modules)}: regenerate it"


def test_documented_routes_exist():
    paths = openapi_document()["paths"]
    for route in ["/grains:generate", "/jobs/{job_id}", "/grains", "/grains/{grain_id}", "/grains/{grain_id}/mesh",
                  "/stats", "/healthz", "/readyz"]:
        assert route in paths, route
