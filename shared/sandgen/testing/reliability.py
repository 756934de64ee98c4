"""Figures of the reliability report: tests record what they measured, `sandgen bench reliability`
judges and sums it.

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


def read_records(folder: Path) -> list[dict]:
    """Every record under `folder` (unreadable lines are kept as `corrupt` records)."""
    out: list[dict] = []
    for path in sorted(Path(folder).glob("*.jsonl")):
        for line in path.read_text(encoding="utf-8").splitlines():
            if not line.strip():
                continue
            try:
                out.append(json.loads(line))
            except json.JSONDecodeError:
                out.append({"kind": "corrupt"})
    return out


def survived(fault: dict) -> bool:
    """The judgement of one fault record, from its measurements alone."""
    return (int(fault.get("grains_found", -1)) == int(fault.get("grains_expected", 0))
            and int(fault.get("grains_duplicated", 0)) == 0
            and fault.get("observed", {}) == fault.get("expected", {}))


def refused(outcome) -> bool:
    """Was a bad input refused with a clear answer: a 4xx or 503 status, or a reason given?"""
    if isinstance(outcome, bool) or outcome is None:
        return False
    if isinstance(outcome, int):
        return 400 <= outcome < 500 or outcome == 503
    return bool(str(outcome).strip())


def summarise(records: list[dict]) -> dict:
    """The report: faults injected and survived, schemathesis cases, bad inputs tried and refused,
    grains lost, and the tests that ran and failed.

    Returns
    -------
    {"faults": {"injected", "survived", "by_name": {name: {"injected", "survived"}}},
     "grains": {"expected", "found", "lost", "duplicated"},
     "schemathesis": {"runs", "operations", "cases", "failures"},
     "bad_inputs": {"tried", "refused", "by_name": {name: {"tried", "refused"}}},
     "tests": {"run", "failed", "failed_names"}, "corrupt_records": int, "ok": bool}
    """
    faults = {"injected": 0, "survived": 0, "by_name": {}}
    grains = {"expected": 0, "found": 0, "lost": 0, "duplicated": 0}
    fuzz = {"runs": 0, "operations": 0, "cases": 0, "failures": 0}
    bad = {"tried": 0, "refused": 0, "by_name": {}}
    tests = {"run": 0, "failed": 0, "failed_names": []}
    corrupt = 0
    for r in records:
        kind = r.get("kind")
        if kind == "fault":
            ok = survived(r)
            entry = faults["by_name"].setdefault(r["name"], {"injected": 0, "survived": 0})
            entry["injected"] += 1
            entry["survived"] += ok
            faults["injected"] += 1
            faults["survived"] += ok
            expected, found = int(r.get("grains_expected", 0)), int(r.get("grains_found", 0))
            grains["expected"] += expected
            grains["found"] += found
            grains["lost"] += max(0, expected - found)
            grains["duplicated"] += int(r.get("grains_duplicated", 0))
        elif kind == "schemathesis":
            fuzz["runs"] += 1
            for k in ("operations", "cases", "failures"):
                fuzz[k] += int(r.get(k, 0))
        elif kind == "bad_input":
            outcomes = r.get("outcomes", [])
            entry = bad["by_name"].setdefault(r["name"], {"tried": 0, "refused": 0})
            n_refused = sum(refused(o) for o in outcomes)
            for target in (entry, bad):
                target["tried"] += len(outcomes)
                target["refused"] += n_refused
        elif kind == "test":
            tests["run"] += 1
            if r.get("outcome") in ("failed", "error"):
                tests["failed"] += 1
                tests["failed_names"].append(r.get("nodeid"))
        else:
            corrupt += 1
    ok = (faults["survived"] == faults["injected"] and bad["refused"] == bad["tried"]
          and fuzz["failures"] == 0 and tests["failed"] == 0 and grains["lost"] == 0
          and grains["duplicated"] == 0 and corrupt == 0)
    return {"faults": faults, "grains": grains, "schemathesis": fuzz, "bad_inputs": bad, "tests": tests,
            "corrupt_records": corrupt, "ok": ok}
