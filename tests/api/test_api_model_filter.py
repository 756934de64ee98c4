"""`model=` on GET /grains and GET /stats: the grains of one model, by its name, also of a model the
service no longer serves; `model_version=` finds grains by version, those stored before names were kept
included."""

import csv
import io

import pytest
from fastapi.testclient import TestClient

from sandgen.catalog.db import engine_for, upgrade
from sandgen.config import Settings
from sandgen.testing.catalog import ellipsoid_grains, seed_catalog
from services.api.app import create_app


@pytest.fixture(scope="module")
def two_models(tmp_path_factory):
    """A client over a SQLite catalog of 30 grains of sand-a, 20 of sand-b and 10 unnamed grains of
    sand-a's version; the service serves no model at all."""
    tmp = tmp_path_factory.mktemp("models")
    settings = Settings(database_url=f"sqlite:///{tmp / 'catalog.sqlite'}", celery_broker_url=None,
                        sandgen_data_dir=tmp, sandgen_embedded_worker=False, sandgen_model_dir=tmp / "no-model")
    upgrade(settings.catalog_url)
    grains = ellipsoid_grains(60, seed=5)
    seed_catalog(settings, grains[:30], model_version="a-v1", model_name="sand-a")
    seed_catalog(settings, grains[30:50], model_version="b-v1", model_name="sand-b")
    seed_catalog(settings, grains[50:], model_version="a-v1")
    with TestClient(create_app(settings)) as client:
        yield client
    engine_for(settings.catalog_url).dispose()


def test_model_returns_only_that_models_grains(two_models):
    items = two_models.get("/grains", params={"model": "sand-b", "limit": 1000}).json()["items"]
    assert len(items) == 20 and {(g["model_name"], g["model_version"]) for g in items} == {("sand-b", "b-v1")}
    assert two_models.get("/stats", params={"model": "sand-b"}).json()["count"] == 20
    assert two_models.get("/stats", params={"model": "sand-a"}).json()["count"] == 30
    assert two_models.get("/grains", params={"model": "sand-c"}).json()["items"] == []  # no 422: a filter


def test_model_version_still_filters_by_version(two_models):
    items = two_models.get("/grains", params={"model_version": "a-v1", "limit": 1000}).json()["items"]
    assert len(items) == 40 and {g["model_name"] for g in items} == {"sand-a", None}
    both = two_models.get("/stats", params={"model": "sand-a", "model_version": "a-v1"}).json()
    assert both["count"] == 30


def test_csv_carries_the_model_name(two_models):
    r = two_models.get("/grains", params={"model": "sand-a", "format": "csv", "limit": 1000})
    rows = list(csv.DictReader(io.StringIO(r.text)))
    assert len(rows) == 30 and {row["model_name"] for row in rows} == {"sand-a"}
