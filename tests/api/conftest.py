"""Fixtures of the API tests: the app over a seeded SQLite catalog (no worker: nothing is generated)."""

import numpy as np
import pytest
from fastapi.testclient import TestClient

from sandgen.catalog.db import engine_for, upgrade
from sandgen.testing.catalog import ellipsoid_grains, seed_catalog
from sandgen.config import Settings
from services.api.app import create_app


@pytest.fixture(scope="module")
def api_catalog(tmp_path_factory):
    """(settings, job id, (N, 5) array of D C F E convexity) of a catalog of 150 measured synthetic grains."""
    tmp = tmp_path_factory.mktemp("api")
    settings = Settings(database_url=f"sqlite:///{tmp / 'catalog.sqlite'}", celery_broker_url=None,
                        sandgen_data_dir=tmp, sandgen_embedded_worker=False, sandgen_model_dir=tmp / "no-model")
    upgrade(settings.catalog_url)
    grains = ellipsoid_grains(150, seed=3)
    job_id = seed_catalog(settings, grains, batch_size=50)
    yield settings, job_id, np.array([[g.metrics[k] for k in ("D", "C", "F", "E", "convexity")] for g in grains])
    engine_for(settings.catalog_url).dispose()


@pytest.fixture(scope="module")
def client(api_catalog):
    with TestClient(create_app(api_catalog[0])) as c:
        yield c
