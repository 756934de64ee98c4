"""Records of the reliability report: tests record what they measured, `sandgen bench reliability`
(services.bench.reliability) judges and sums it.

Tests write their records before they assert, so a failing test leaves its measurements behind and
shows up in the report as a failure. Records are JSON lines in the folder `records_dir()` names, one
file per writer process. Kinds and their fields:
- `fault`: name, grains_expected, grains_found, grains_duplicated, expected and observed (dicts of
  the outcome the test wants and the one it saw: statuses, codes), seconds, detail.
  Survived = every expected grain found, none duplicated, and observed == expected.
- `bad_input`: name, outcomes (one per case tried: the HTTP status code it got, or for files and
  commands the reason given, "" when none). Refused = a 4xx status, a 503 (the service says it
  cannot serve now, with a reason) or a non-empty reason.
- `schemathesis`: operations, cases, failures.
- `test`: nodeid, outcome (passed, failed, skipped, error), written by the test suite's own hook.
"""

from __future__ import annotations

import json
import os
import time
from pathlib import Path

KINDS = ("fault", "schemathesis", "bad_input", "test")
#: Test areas (paths from the repository root) whose outcomes the report counts.
RELIABILITY_AREAS = ("tests/security/", "tests/fuzz/", "tests/faults/")


def records_dir() -> Path:
    """Folder of the records: the setting `SANDGEN_RELIABILITY_DIR` (default out/reliability)."""
    from sandgen.config import Settings

    return Settings().sandgen_reliability_dir


def _write(kind: str, fields: dict) -> None:
    folder = records_dir()
    folder.mkdir(parents=True, exist_ok=True)
    line = json.dumps({"kind": kind, "time": time.time(), **fields}, sort_keys=True)
    with open(folder / f"records-{os.getpid()}.jsonl", "a", encoding="utf-8") as fh:
        fh.write(line + "\n")


def record_fault(name: str, *, grains_expected: int, grains_found: int, grains_duplicated: int = 0,
                 expected: dict | None = None, observed: dict | None = None, seconds: float | None = None,
                 detail: dict | None = None) -> None:
    """What one injected fault left behind: the grains counted and the outcome seen against the one wanted."""
    _write("fault", {"name": name, "grains_expected": int(grains_expected), "grains_found": int(grains_found),
                     "grains_duplicated": int(grains_duplicated), "expected": expected or {},
                     "observed": observed or {}, "seconds": seconds, "detail": detail or {}})


def record_bad_input(name: str, outcomes: list) -> None:
    """The answers to a family of bad inputs: per case an HTTP status code, or the reason a command gave."""
    _write("bad_input", {"name": name, "outcomes": list(outcomes)})


def record_schemathesis(operations: int, cases: int, failures: int) -> None:
    _write("schemathesis", {"operations": int(operations), "cases": int(cases), "failures": int(failures)})


def record_test(nodeid: str, outcome: str) -> None:
    _write("test", {"nodeid": nodeid, "outcome": outcome})


def record_test_report(report, areas: tuple[str, ...]) -> None:
    """pytest's `pytest_runtest_logreport`: one `test` record per test of the given areas."""
    if not report.nodeid.startswith(areas):
        return
    if report.when == "call":
        record_test(report.nodeid, report.outcome)
    elif report.failed:  # an error in setup or teardown
        record_test(report.nodeid, "error")
    elif report.when == "setup" and report.skipped:
        record_test(report.nodeid, "skipped")
