"""`sandgen bench assembly-deficit` on the tiny models: two real `sandgen serve` runs (embedded worker,
fresh SQLite catalogs, real Blender pours) in a small container; the report's plumbing, not its speed."""

import json

import pytest
from typer.testing import CliRunner

from sandgen.catalog.queries import GrainFilter
from services.bench.assembly_deficit import request_body, run_assembly_deficit_bench, summary_table, verdict
from services.cli.main import app

pytestmark = pytest.mark.slow  # a long module: a parallel run starts it early

CONTAINER = {"diameter_mm": 0.7, "height_mm": 0.3}


def test_both_assemblies_finish_and_the_report_compares_their_wall_times(unconditional_tiny_model_dir, tiny_model_dir,
                                                                        tiny_boxes):
    box = tiny_boxes["wide"]
    report = run_assembly_deficit_bench(unconditional_tiny_model_dir, tiny_model_dir, box=box, container=CONTAINER,
                                        seed=1, timeout_s=120)
    assert report["range"] == "custom" and report["box"] == box.as_params()
    assert report["request"]["size"] == {"d_min": box.d_min, "d_max": box.d_max}
    assert report["request"]["container"] == CONTAINER and report["order"] == ["unconditional", "conditional"]
    runs = report["runs"]
    for kind, run in runs.items():
        assert run["kind"] == kind and run["status"] == "done" and run["error"] is None, (run["status"], run["error"])
        assert run["jobs"] and all(j["status"] == "done" for j in run["jobs"])
        grains = run["grains"]
        assert 0 < grains["in_box"] <= grains["stored"] <= grains["requested"]
        assert grains["stored"] == sum(j["stored"] for j in run["jobs"])
        assert run["metrics"]["grains"] > 0 and run["metrics"]["CN"] is not None
        assert run["metrics"]["grains_poured"] >= run["metrics"]["grains"]
        split = run["time_split"]
        assert 0 < split["generation_s"] < run["wall_s"] and 0 < split["pour_s"] < run["wall_s"]
    assert not any(j["targeted"] for j in runs["unconditional"]["jobs"])
    assert all(j["targeted"] and j["in_box"] == j["stored"] <= j["hits"] <= j["attempts"]
               for j in runs["conditional"]["jobs"])
    assert runs["conditional"]["grains"]["sampled"] == sum(j["attempts"] for j in runs["conditional"]["jobs"])
    assert report["ratio"] == pytest.approx(runs["unconditional"]["wall_s"] / runs["conditional"]["wall_s"])
    assert report["passed"] == (report["ratio"] >= 3) and bool(report["reasons"]) != report["passed"]
    json.dumps(report)
    table = summary_table(report)
    assert "| unconditional | done |" in table and "| conditional | done |" in table and "ratio" in table


def test_range_c_is_the_paper_d_range_with_the_request_defaults():
    body = request_body(GrainFilter(d_min=0.35, d_max=0.3535), {"diameter_mm": 1.4, "height_mm": 2.5}, 0)
    assert body["size"] == {"d_min": 0.35, "d_max": 0.3535} and "shape" not in body
    shape = request_body(GrainFilter(c_min=0.2, c_max=0.3, e_min=0.1), CONTAINER, 3)["shape"]
    assert shape == {"C": [0.2, 0.3], "E": [0.1, 1.0]}


def test_the_verdict_needs_both_done_and_a_ratio_of_three():
    done = lambda wall: {"status": "done", "error": None, "wall_s": wall}  # noqa: E731
    assert verdict({"unconditional": done(30.0), "conditional": done(10.0)}) == (3.0, True, [])
    ratio, passed, reasons = verdict({"unconditional": done(20.0), "conditional": done(10.0)})
    assert (ratio, passed) == (2.0, False) and "ratio 2.00" in reasons[0]
    failed = {"status": "failed", "error": "pour exploded", "wall_s": 5.0}
    ratio, passed, reasons = verdict({"unconditional": done(30.0), "conditional": failed})
    assert (ratio, passed) == (None, False) and "conditional assembly ended failed: pour exploded" in reasons[0]


def test_model_directories_are_checked_before_anything_starts(tmp_path, tiny_model_dir):
    runner = CliRunner()
    result = runner.invoke(app, ["bench", "assembly-deficit", "--unconditional", str(tmp_path / "absent"),
                                 "--conditional", str(tiny_model_dir)])
    assert result.exit_code == 2 and "--unconditional" in result.output and "no model directory" in result.output
    result = runner.invoke(app, ["bench", "assembly-deficit", "--unconditional", str(tiny_model_dir),
                                 "--conditional", str(tiny_model_dir)])
    assert result.exit_code == 2 and "the model is conditional" in result.output
