"""Fixtures of the security tests: a migrated catalog on SQLite or on the local PostgreSQL, and Redis."""

from __future__ import annotations

import pytest
from sqlalchemy.orm import sessionmaker

from sandgen.catalog.db import engine_for, make_engine, upgrade
from sandgen.catalog.testing import scratch_postgres

REDIS_URL = "redis://127.0.0.1:6379/13"


@pytest.fixture(params=["sqlite", "postgresql"])
def catalog_url(request, tmp_path):
    """URL of an empty catalog migrated to head (a fresh SQLite file, or a scratch PostgreSQL database)."""
    if request.param == "sqlite":
        url = f"sqlite:///{tmp_path / 'catalog.sqlite'}"
        upgrade(url)
        yield url
        engine_for(url).dispose()
        return
    with scratch_postgres("test_security") as url:
        upgrade(url)
        yield url


@pytest.fixture
def session_maker(catalog_url):
    """A sessionmaker on the migrated catalog (its engine disposed afterwards)."""
    engine = make_engine(catalog_url)
    yield sessionmaker(engine, expire_on_commit=False)
    engine.dispose()


@pytest.fixture
def redis_url():
    """The local Redis, database 13 (never 0), emptied after the test."""
    import redis

    client = redis.Redis.from_url(REDIS_URL)
    client.ping()
    yield REDIS_URL
    client.flushdb()
    client.close()
