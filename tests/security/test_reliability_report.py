"""The reliability report: records appended by tests, summed by `sandgen bench reliability`."""

import json

from typer.testing import CliRunner

from services.cli.main import app
from sandgen.security.reliability import read_records, record, summarise


def test_records_are_summed(tmp_path, monkeypatch):
    monkeypatch.setenv("SANDGEN_RELIABILITY_DIR", str(tmp_path))
    record("fault", name="worker_sigkill", survived=True, grains_expected=300, grains_found=300)
    record("fault", name="worker_sigkill", survived=False, grains_expected=10, grains_found=7, grains_duplicated=1)
    record("schemathesis", operations=12, cases=250, failures=0)
    record("bad_input", name="generate", tried=30, refused=30)
    (tmp_path / "records-junk.jsonl").write_text("{not json\n")
    report = summarise(read_records(tmp_path))
    assert report["faults"] == {"injected": 2, "survived": 1,
                                "by_name": {"worker_sigkill": {"injected": 2, "survived": 1}}}
    assert report["grains"] == {"expected": 310, "found": 307, "lost": 3, "duplicated": 1}
    assert report["schemathesis"] == {"runs": 1, "operations": 12, "cases": 250, "failures": 0}
    assert report["bad_inputs"]["tried"] == 30 and report["corrupt_records"] == 1

    out = tmp_path / "report" / "reliability.json"
    result = CliRunner().invoke(app, ["bench", "reliability", "--records", str(tmp_path), "--out", str(out), "--json"])
    assert result.exit_code == 0
    assert json.loads(out.read_text())["grains"]["lost"] == 3 == json.loads(result.stdout)["grains"]["lost"]


def test_missing_records_fail_clearly(tmp_path):
    result = CliRunner().invoke(app, ["bench", "reliability", "--records", str(tmp_path / "none")])
    assert result.exit_code == 2 and "no records" in result.stderr
