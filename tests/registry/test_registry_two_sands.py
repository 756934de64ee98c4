"""Two models fitted from different sands, served by one `sandgen serve` in embedded mode (SQLite, the
in-process worker): the grains ordered from each are stored under its name and version, and re-measured
from the meshes the service serves they agree with their own model's report card, not the other's."""

import httpx
import pytest

from sandgen.catalog.db import engine_for
from sandgen.config import Settings
from sandgen.testing.sands import check_two_sands, order_from_each
from services.api.server import ApiServer

SANDS = ["angular", "standin"]  # two_sand_models


@pytest.fixture
def embedded(tmp_path, two_sand_models):
    settings = Settings(database_url=None, celery_broker_url=None, sandgen_data_dir=tmp_path,
                        sandgen_model_dir=two_sand_models / "standin", sandgen_models_dir=two_sand_models)
    with ApiServer(settings, log_path=tmp_path / "api.log") as api:
        yield api
    engine_for(settings.catalog_url).dispose()


def test_one_embedded_service_serves_two_sands(embedded, two_sand_models, tmp_path):
    listing = httpx.get(f"{embedded.url}/models").json()
    assert listing["default"] == "standin"
    assert [(m["name"], m["has_report"], m["grains"]) for m in listing["models"]] == [("angular", True, 24),
                                                                                       ("standin", True, 24)]
    grains = order_from_each(embedded.url, SANDS, 10, seed=5, folder=tmp_path / "meshes")
    check_two_sands(grains, two_sand_models, 10)
    for name in SANDS:
        assert httpx.get(f"{embedded.url}/stats", params={"model": name}).json()["count"] == 10
