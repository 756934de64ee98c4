"""Alembic migrations: upgrade head on SQLite and PostgreSQL, and agreement with the models."""

from alembic import command
from alembic.autogenerate import compare_metadata
from alembic.migration import MigrationContext
from alembic.script import ScriptDirectory
from sqlalchemy import inspect, text

from sandgen.catalog.db import alembic_config, engine_for, upgrade
from sandgen.catalog.models import Base
from sandgen.testing.catalog import scratch_postgres


def _diff(url: str) -> list:
    with engine_for(url).connect() as conn:
        ctx = MigrationContext.configure(conn, opts={"compare_type": True, "compare_server_default": False})
        return compare_metadata(ctx, Base.metadata)


def test_models_and_migrations_agree(catalog_settings):
    """Fails when a model changes without a migration (or a migration without the model)."""
    assert _diff(catalog_settings.catalog_url) == []


def test_head_creates_every_table_and_the_range_index(catalog_settings):
    insp = inspect(engine_for(catalog_settings.catalog_url))
    assert set(Base.metadata.tables) <= set(insp.get_table_names())
    index_names = {ix["name"] for ix in insp.get_indexes("grains")}
    assert {"ix_grains_d", "ix_grains_model_d"} <= index_names
    uniques = {tuple(u["column_names"]) for u in insp.get_unique_constraints("grains")}
    assert ("job_id", "batch_index", "sample_index") in uniques


def test_postgres_range_indexes_cover_what_stats_reads():
    """On PostgreSQL the D and sample-bucket indexes, and their per-model twins, carry C, F, E and the
    descriptors (index-only scans for region queries and their statistics)."""
    from sandgen.catalog.models import COVERED

    names = ("ix_grains_d", "ix_grains_sample_d", "ix_grains_model_name_d", "ix_grains_model_name_sample_d")
    with scratch_postgres() as url:
        upgrade(url)
        with engine_for(url).connect() as conn:
            ddl = dict(conn.execute(text("SELECT indexname, indexdef FROM pg_indexes WHERE indexname = ANY(:n)"),
                                    {"n": list(names)}).all())
    assert set(ddl) == set(names)
    assert all(f"INCLUDE ({', '.join(COVERED)})" in d for d in ddl.values()), ddl


def test_downgrade_to_base_and_back(tmp_path):
    url = f"sqlite:///{tmp_path / 'down.sqlite'}"
    upgrade(url)
    command.downgrade(alembic_config(url), "base")
    assert set(inspect(engine_for(url)).get_table_names()) <= {"alembic_version"}
    upgrade(url)
    assert _diff(url) == []


def test_single_head():
    heads = ScriptDirectory.from_config(alembic_config("sqlite://")).get_heads()
    assert len(heads) == 1, f"migration branches: {heads}"


def test_ping_reports_a_schema_behind_the_code(tmp_path):
    import pytest

    from sandgen.catalog.db import ping
    from sandgen.config import Settings

    url = f"sqlite:///{tmp_path / 'old.sqlite'}"
    settings = Settings(database_url=url)
    upgrade(url, "0001")
    with pytest.raises(RuntimeError, match="alembic upgrade head"):
        ping(settings)
    upgrade(url)
    ping(settings)


def test_owners_and_idempotency_migration_goes_down_and_up(catalog_settings):
    """0004 (assembly owners, idempotency keys) downgrades to 0003 and upgrades again, on both databases."""
    url = catalog_settings.catalog_url
    command.downgrade(alembic_config(url), "0003")
    tables = set(inspect(engine_for(url)).get_table_names())
    assert not {"assembly_owners", "idempotency_keys"} & tables and "job_owners" in tables
    upgrade(url)
    assert {"assembly_owners", "idempotency_keys"} <= set(inspect(engine_for(url)).get_table_names())
    assert _diff(url) == []


def _grains_before_0005(url: str) -> list[str]:
    from sandgen.catalog.models import new_id

    upgrade(url, "0004")
    ids = [new_id() for _ in range(6)]
    with engine_for(url).begin() as conn:
        for i, grain_id in enumerate(ids):
            conn.execute(text(
                "INSERT INTO grains (id, model_version, batch_index, sample_index, seed, d, c, f, e, volume, area, "
                "watertight, n_vertices, mesh, created_at) VALUES (:id, 'm', 0, :i, 0, 0.1, 0.5, 0.5, 0.5, 1, 1, "
                "true, 600, :mesh, CURRENT_TIMESTAMP)"), {"id": grain_id, "i": i, "mesh": b"x"})
    return ids


def test_0005_gives_existing_grains_the_sample_bucket_of_their_id(tmp_path):
    from sandgen.catalog.models import sample_bucket

    with scratch_postgres() as pg_url:
        for url in (pg_url, f"sqlite:///{tmp_path / 'b.sqlite'}"):
            ids = _grains_before_0005(url)
            upgrade(url)
            with engine_for(url).connect() as conn:
                got = dict(conn.execute(text("SELECT id, sample_bucket FROM grains")).all())
            assert got == {g: sample_bucket(g) for g in ids}


def _grains_before_0008(url: str) -> list[str]:
    from sandgen.catalog.models import new_id

    upgrade(url, "0007")
    ids = [new_id() for _ in range(4)]
    with engine_for(url).begin() as conn:
        for i, grain_id in enumerate(ids):
            conn.execute(text(
                "INSERT INTO grains (id, model_version, batch_index, sample_index, seed, d, c, f, e, volume, area, "
                "watertight, n_vertices, mesh, created_at, sample_bucket, convexity) VALUES (:id, 'v-old', 0, :i, 0, "
                "0.1, 0.5, 0.5, 0.5, 1, 1, true, 600, :mesh, CURRENT_TIMESTAMP, 3, 0.9)"), {"id": grain_id, "i": i, "mesh": b"x"})
    return ids


def test_0008_names_no_old_grain_and_goes_down_and_up(catalog_settings):
    """0008 adds grains.model_name (null for the grains stored before it, which keep their version and
    every measure) and its indexes; it downgrades to 0007 and upgrades again, on both databases."""
    url = catalog_settings.catalog_url
    command.downgrade(alembic_config(url), "base")
    ids = _grains_before_0008(url)
    upgrade(url)
    with engine_for(url).connect() as conn:
        rows = conn.execute(text("SELECT id, model_version, model_name, d, convexity FROM grains")).all()
    assert sorted(r[0] for r in rows) == sorted(ids)
    assert {(r[1], r[2], r[3], r[4]) for r in rows} == {("v-old", None, 0.1, 0.9)}
    index_names = {ix["name"] for ix in inspect(engine_for(url)).get_indexes("grains")}
    assert {"ix_grains_model_name_d", "ix_grains_model_name_sample_d", "ix_grains_d", "ix_grains_sample_d"} <= index_names
    command.downgrade(alembic_config(url), "0007")
    insp = inspect(engine_for(url))
    assert "model_name" not in {c["name"] for c in insp.get_columns("grains")}
    assert not {"ix_grains_model_name_d", "ix_grains_model_name_sample_d"} & {ix["name"] for ix in insp.get_indexes("grains")}
    assert {"ix_grains_d", "ix_grains_sample_d"} <= {ix["name"] for ix in insp.get_indexes("grains")}
    if url.startswith("postgresql"):
        with engine_for(url).connect() as conn:
            ddl = conn.execute(text("SELECT indexdef FROM pg_indexes WHERE indexname = 'ix_grains_d'")).scalar_one()
        assert ddl.endswith("INCLUDE (c, f, e)")
    upgrade(url)
    assert _diff(url) == []
    with engine_for(url).connect() as conn:
        assert conn.execute(text("SELECT count(*) FROM grains WHERE model_name IS NULL")).scalar_one() == 4
