"""`sandgen bench reliability`: the records the tests wrote (sandgen.testing.reliability, which describes
their kinds and fields) read back, judged from their measurements alone and summed.
"""

from __future__ import annotations

import json
from pathlib import Path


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
