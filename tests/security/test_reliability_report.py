"""The reliability report: tests record what they measured, `sandgen bench reliability` judges and sums it."""

import json
import os
import subprocess
import sys
import textwrap

from typer.testing import CliRunner

from sandgen.testing.reliability import record_bad_input, record_fault, record_schemathesis, record_test
from services.bench.reliability import read_records, summarise
from services.cli.main import app


def test_records_are_judged_from_their_measurements(tmp_path, monkeypatch):
    monkeypatch.setenv("SANDGEN_RELIABILITY_DIR", str(tmp_path))
    record_fault("worker_sigkill", grains_expected=300, grains_found=300,
                 expected={"status": "done"}, observed={"status": "done"})
    record_fault("worker_sigkill", grains_expected=10, grains_found=7, grains_duplicated=1)
    record_fault("redis_restart", grains_expected=5, grains_found=5,
                 expected={"status": "done"}, observed={"status": "failed"})
    record_schemathesis(12, 250, 0)
    record_bad_input("generate", [422, 401, 413, 503, 500, None, "bad mesh: NaN", ""])
    record_test("tests/faults/test_x.py::test_a", "passed")
    (tmp_path / "records-junk.jsonl").write_text("{not json\n")
    report = summarise(read_records(tmp_path))
    assert report["faults"] == {"injected": 3, "survived": 1,
                                "by_name": {"worker_sigkill": {"injected": 2, "survived": 1},
                                            "redis_restart": {"injected": 1, "survived": 0}}}
    assert report["grains"] == {"expected": 315, "found": 312, "lost": 3, "duplicated": 1}
    assert report["schemathesis"] == {"runs": 1, "operations": 12, "cases": 250, "failures": 0}
    assert report["bad_inputs"]["tried"] == 8 and report["bad_inputs"]["refused"] == 5
    assert report["tests"] == {"run": 1, "failed": 0, "failed_names": []}
    assert report["corrupt_records"] == 1 and report["ok"] is False

    out = tmp_path / "report" / "reliability.json"
    result = CliRunner().invoke(app, ["bench", "reliability", "--records", str(tmp_path), "--out", str(out), "--json"])
    assert result.exit_code == 1  # the report holds failures
    assert json.loads(out.read_text())["grains"]["lost"] == 3 == json.loads(result.stdout)["grains"]["lost"]


def test_a_clean_run_passes(tmp_path, monkeypatch):
    monkeypatch.setenv("SANDGEN_RELIABILITY_DIR", str(tmp_path))
    record_fault("worker_sigkill", grains_expected=8, grains_found=8, expected={"status": "done"},
                 observed={"status": "done"})
    record_bad_input("generate", [422, 401])
    record_test("tests/faults/test_x.py::test_a", "passed")
    result = CliRunner().invoke(app, ["bench", "reliability", "--records", str(tmp_path), "--json"])
    assert result.exit_code == 0 and json.loads(result.stdout)["ok"] is True


def test_a_failing_fault_test_shows_as_a_failure(tmp_path):
    """A fault test made to fail on purpose, run by pytest with the suite's own hook."""
    area = tmp_path / "tests" / "faults"
    area.mkdir(parents=True)
    (tmp_path / "conftest.py").write_text(textwrap.dedent("""
        from sandgen.testing.reliability import RELIABILITY_AREAS, record_test_report

        def pytest_runtest_logreport(report):
            record_test_report(report, RELIABILITY_AREAS)
    """))
    (area / "test_on_purpose.py").write_text(textwrap.dedent("""
        from sandgen.testing.reliability import record_fault

        def test_worker_killed():
            found = 7  # what the fault left behind
            record_fault("worker_killed", grains_expected=8, grains_found=found)
            assert found == 8

        def test_fine():
            assert True
    """))
    records = tmp_path / "records"
    env_run = subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", "--rootdir",
                              str(tmp_path), str(area)], cwd=tmp_path, capture_output=True, text=True, timeout=120,
                             env={**os.environ, "SANDGEN_RELIABILITY_DIR": str(records)})
    assert env_run.returncode == 1, env_run.stdout + env_run.stderr
    result = CliRunner().invoke(app, ["bench", "reliability", "--records", str(records), "--json"])
    report = json.loads(result.stdout)
    assert result.exit_code == 1
    assert report["tests"] == {"run": 2, "failed": 1,
                               "failed_names": ["tests/faults/test_on_purpose.py::test_worker_killed"]}
    assert report["faults"]["by_name"] == {"worker_killed": {"injected": 1, "survived": 0}}
    assert report["grains"]["lost"] == 1


def test_missing_records_fail_clearly(tmp_path):
    result = CliRunner().invoke(app, ["bench", "reliability", "--records", str(tmp_path / "none")])
    assert result.exit_code == 2 and "no records" in result.stderr
