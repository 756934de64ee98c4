"""Engines, sessions and schema migrations of the catalog."""

from __future__ import annotations

from contextlib import contextmanager
from functools import lru_cache
from pathlib import Path
from typing import Iterator

from sqlalchemy import create_engine, event, text
from sqlalchemy.engine import Engine
from sqlalchemy.orm import Session, sessionmaker

from sandgen.config import Settings
from sandgen.paths import MIGRATIONS_DIR


def _sqlite_pragmas(dbapi_conn, _record) -> None:
    cur = dbapi_conn.cursor()
    cur.execute("PRAGMA journal_mode=WAL")  # readers never block the writer (API + worker child)
    cur.execute("PRAGMA foreign_keys=ON")
    cur.execute("PRAGMA synchronous=NORMAL")
    cur.close()


PG_CONNECT_TIMEOUT_S = 5


def make_engine(url: str) -> Engine:
    """An engine for a catalog URL (SQLite file or PostgreSQL via psycopg).

    SQLite gets WAL, foreign keys and a 30 s busy timeout; its parent folder is created. PostgreSQL
    gets a connect timeout unless the URL names one.
    """
    if url.startswith("sqlite"):
        path = url.split("///", 1)[-1]
        if path and path != ":memory:":
            Path(path).parent.mkdir(parents=True, exist_ok=True)
        engine = create_engine(url, connect_args={"timeout": 30, "check_same_thread": False})
        event.listen(engine, "connect", _sqlite_pragmas)
        return engine
    # A database that drops packets must fail a connection attempt, not hang the request.
    connect_args = {} if "connect_timeout" in url else {"connect_timeout": PG_CONNECT_TIMEOUT_S}
    return create_engine(url, pool_pre_ping=True, pool_size=5, max_overflow=10, connect_args=connect_args)


@lru_cache(maxsize=8)
def engine_for(url: str) -> Engine:
    """One shared engine per URL and process."""
    return make_engine(url)


def session_factory(settings: Settings) -> sessionmaker[Session]:
    """Sessions on the settings' catalog (expire_on_commit off: rows stay readable after commit)."""
    return sessionmaker(engine_for(settings.catalog_url), expire_on_commit=False)


@contextmanager
def session_scope(settings: Settings) -> Iterator[Session]:
    """A session committed on success and rolled back on error."""
    with session_factory(settings)() as session:
        with session.begin():
            yield session


def alembic_config(url: str):
    """Alembic configuration for the shipped migrations (sandgen.paths.MIGRATIONS_DIR) on a given URL."""
    from alembic.config import Config

    cfg = Config()
    cfg.set_main_option("script_location", str(MIGRATIONS_DIR))
    cfg.set_main_option("sqlalchemy.url", url.replace("%", "%%"))
    return cfg


def upgrade(url: str, revision: str = "head") -> None:
    """Run `alembic upgrade` on a catalog URL."""
    from alembic import command

    command.upgrade(alembic_config(url), revision)


@lru_cache(maxsize=1)
def head_revision() -> str:
    """The newest revision of the shipped migrations (read once per process)."""
    from alembic.script import ScriptDirectory

    return ScriptDirectory.from_config(alembic_config("sqlite://")).get_current_head()


def ping(settings: Settings) -> None:
    """Raise when the catalog cannot answer or its schema is not at the newest migration."""
    from alembic.migration import MigrationContext

    with engine_for(settings.catalog_url).connect() as conn:
        conn.execute(text("SELECT 1"))
        current = MigrationContext.configure(conn).get_current_revision()
    if current != head_revision():
        raise RuntimeError(f"catalog schema at {current}, code expects {head_revision()}: run `alembic upgrade head`")
