"""`sandgen bench catalog --rows` and `sandgen bench pipeline` on tiny sizes: their plumbing, not speed."""

import json

from typer.testing import CliRunner

from services.cli.main import app


def _json(output: str) -> dict:
    return json.loads(output[output.index("{"):])


def test_bench_catalog_rows_loads_two_models_and_times_every_query():
    result = CliRunner().invoke(app, ["bench", "catalog", "--rows", "5000", "--reference-grains", "64",
                                      "--requests", "4", "--deep-page", "2", "--json"])
    assert result.exit_code == 0, result.output
    out = _json(result.output)
    assert out["rows_stored"] == out["rows_expected"] == 5_064 and out["lost"] == out["duplicated"] == 0
    assert out["load"]["rows"] == 5_000
    assert out["models"] == {"bench-a": 2_564, "bench-b": 2_500}
    queries = {"GET /grains", "GET /grains?model=", "GET /stats", "GET /stats?model=", "GET /stats?model= (no box)",
               "GET /grains page 2", "GET /grains?model= page 2"}
    assert set(out["latency"]) == queries
    assert all(v["requests"] == 4 for v in out["latency"].values())
    assert all(sum(m.values()) == 4 for m in out["stats_methods"].values())
    assert any("Index" in line for line in out["plans"]["GET /grains first page (largest box)"])
    assert "GET /stats exact table (largest box, model=bench-a)" in out["plans"]


def test_bench_pipeline_runs_grains_end_to_end_in_service_mode():
    result = CliRunner().invoke(app, ["bench", "pipeline", "--n", "6", "--workers", "1", "--steps", "3", "--json"])
    assert result.exit_code == 0, result.output
    out = _json(result.output)
    assert out["grains_stored"] == 6 and out["lost"] == out["duplicated"] == 0 and out["jobs_done"] == 1
    assert out["batches_timed"] == out["batches"] == 1
    assert all(out["stage_s"][k] > 0 for k in ("sample", "mesh", "measure", "encode", "insert"))
    assert out["cpu"]["workers_s"] > 0 and out["grains_per_s"] > 0
