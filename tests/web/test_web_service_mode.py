"""The same page in service mode: `sandgen serve` on PostgreSQL with a Redis broker (keys required)."""

from __future__ import annotations

import httpx

from web_helpers import wait_js
from sandgen.catalog.db import engine_for, upgrade
from sandgen.catalog.jobs import GrainRecord
from sandgen.testing.catalog import scratch_postgres, seed_catalog
from sandgen.data.synth import synth_grains
from sandgen.geometry.metrics import grain_metrics
from sandgen.config import Settings
from services.api.server import ApiServer

REDIS_URL = "redis://127.0.0.1:6379/12"


def test_the_page_browses_and_keeps_the_api_rules_in_service_mode(page, tmp_path):
    p = page.page
    with scratch_postgres("sandgen_web") as url:
        settings = Settings(database_url=url, celery_broker_url=REDIS_URL, sandgen_data_dir=tmp_path)
        upgrade(settings.catalog_url)
        verts, faces = synth_grains(12, seed=2)
        seed_catalog(settings, [GrainRecord(i, v, faces, grain_metrics(v, faces)) for i, v in enumerate(verts)])
        engine_for(settings.catalog_url).dispose()
        with ApiServer(settings, log_path=tmp_path / "api.log") as server:
            response = p.goto(server.url + "/")
            assert "script-src 'self'" in response.headers["content-security-policy"]
            wait_js(p, "() => document.querySelector('#grid').dataset.loaded")
            ids = p.eval_on_selector_all("#grid .card", "els => els.map(e => e.dataset.id)")
            listed = httpx.get(server.url + "/grains", params={"limit": 100}, timeout=30).json()["items"]
            assert ids == [g["id"] for g in listed] and len(ids) == 12
            p.click("#generate-submit")  # no key: service mode requires one
            wait_js(p, "() => !document.querySelector('#generate-error').hidden")
            assert p.inner_text("#generate-error").startswith("401: an API key is required")
    page.errors[:] = [e for e in page.errors if "401" not in e]  # the browser logs the refused request
