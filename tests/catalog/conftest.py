"""Fixtures of the catalog tests: measured synthetic grains, SQLite and PostgreSQL catalogs."""

import pytest

from sandgen.catalog.db import engine_for, upgrade
from sandgen.testing.catalog import ellipsoid_grains, scratch_postgres
from sandgen.config import Settings


@pytest.fixture(scope="session")
def catalog_grains():
    """200 measured ellipsoid grains (real meshes, real metrics)."""
    return ellipsoid_grains(200, seed=7)


def _settings(url: str, tmp_path) -> Settings:
    return Settings(database_url=url, celery_broker_url=None, sandgen_data_dir=tmp_path)


@pytest.fixture(params=["sqlite", "postgresql"])
def catalog_settings(request, tmp_path):
    """Settings of an empty, migrated catalog: a SQLite file, then a scratch PostgreSQL database."""
    if request.param == "sqlite":
        settings = _settings(f"sqlite:///{tmp_path / 'catalog.sqlite'}", tmp_path)
        upgrade(settings.catalog_url)
        yield settings
        engine_for(settings.catalog_url).dispose()
    else:
        with scratch_postgres() as url:
            settings = _settings(url, tmp_path)
            upgrade(settings.catalog_url)
            yield settings
