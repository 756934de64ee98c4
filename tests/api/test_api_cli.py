"""`sandgen serve` and `sandgen bench catalog` command surface."""

from typer.testing import CliRunner

from services.cli.main import app
from services.cli.service import describe_mode
from sandgen.config import Settings


def test_mode_line_names_the_mode_and_hides_passwords(tmp_path):
    embedded = describe_mode(Settings(database_url=None, celery_broker_url=None, sandgen_data_dir=tmp_path))
    assert embedded.startswith("embedded mode") and str(tmp_path) in embedded
    service = describe_mode(Settings(database_url="postgresql://u:secret@db/x", celery_broker_url="redis://:pw@r:6379/0"))
    assert service.startswith("service mode") and "secret" not in service and ":pw@" not in service


def test_commands_and_options():
    runner = CliRunner()
    serve = runner.invoke(app, ["serve", "--help"])
    assert serve.exit_code == 0 and "--host" in serve.output and "--port" in serve.output
    bench = runner.invoke(app, ["bench", "catalog", "--help"])
    assert bench.exit_code == 0 and all(o in bench.output for o in ("--grains", "--requests", "--json"))


def test_bench_refuses_sqlite():
    result = CliRunner().invoke(app, ["bench", "catalog", "--grains", "10", "--database-url", "sqlite:///x.db"])
    assert result.exit_code == 2 and "PostgreSQL" in result.output


def test_bench_catalog_runs_on_postgres():
    """The benchmark's plumbing (not its speed): rows inserted, both endpoints answered."""
    import json

    result = CliRunner().invoke(app, ["bench", "catalog", "--grains", "300", "--requests", "5", "--json"])
    assert result.exit_code == 0, result.output
    out = json.loads(result.output[result.output.index("{"):])
    assert out["grains"] == out["grains_stored"] == 300 and out["insert"]["bytes_per_grain"] > 1000
    assert set(out["latency"]) == {"GET /grains", "GET /stats"}
    assert all(v["requests"] == 5 for v in out["latency"].values())
