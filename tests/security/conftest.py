"""Fixtures of the security tests: a migrated catalog on SQLite or on the local PostgreSQL, and Redis."""

from __future__ import annotations

import pytest
from sqlalchemy.orm import sessionmaker

from sandgen.catalog.db import engine_for, make_engine, upgrade
from sandgen.testing.catalog import scratch_postgres
from sandgen.testing.servers import RedisServer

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


@pytest.fixture(scope="session")
def private_redis(tmp_path_factory):
    """A redis-server of these tests' own on a free loopback port (stopped at the end of the session)."""
    server = RedisServer(tmp_path_factory.mktemp("redis") / "redis.log")
    yield server
    server.kill()


@pytest.fixture
def redis_url(private_redis):
    """URL of the private Redis, emptied after each test."""
    import redis

    yield private_redis.url
    client = redis.Redis.from_url(private_redis.url)
    client.flushdb()
    client.close()
