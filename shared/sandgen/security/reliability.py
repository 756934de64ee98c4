"""Figures of the reliability report: tests append records, `sandgen bench reliability` sums them.

Records are JSON lines in `SANDGEN_RELIABILITY_DIR` (default out/reliability/), one file per writer
process. Kinds and their fields:
- `fault`: name, survived (bool), grains_expected, grains_found, grains_duplicated, seconds, detail.
- `schemathesis`: operations, cases, failures.
- `bad_input`: name, tried, refused (requests or files refused with a clear error, nothing else lost).
"""

from __future__ import annotations

import json
import os
import time
from pathlib import Path

KINDS = ("fault", "schemathesis", "bad_input")


def records_dir() -> Path:
    """Folder of the records (`SANDGEN_RELIABILITY_DIR`, default out/reliability under the working directory)."""
    return Path(os.environ.get("SANDGEN_RELIABILITY_DIR") or Path("out") / "reliability")


def record(kind: str, **fields) -> None:
    """Append one record (kind in KINDS; fields JSON-serialisable) to this process's file."""
    if kind not in KINDS:
        raise ValueError(f"unknown record kind {kind!r}")
    folder = records_dir()
    folder.mkdir(parents=True, exist_ok=True)
    line = json.dumps({"kind": kind, "time": time.time(), **fields}, sort_keys=True)
    with open(folder / f"records-{os.getpid()}.jsonl", "a", encoding="utf-8") as fh:
        fh.write(line + "\n")


def read_records(folder: Path) -> list[dict]:
    """Every record under `folder` (unreadable lines are skipped and counted as `corrupt` records)."""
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


def summarise(records: list[dict]) -> dict:
    """The report: faults injected and survived, schemathesis cases, bad inputs tried, grains lost.

    Returns
    -------
    {"faults": {"injected", "survived", "by_name": {name: {"injected", "survived"}}},
     "grains": {"expected", "found", "lost", "duplicated"},
     "schemathesis": {"runs", "operations", "cases", "failures"},
     "bad_inputs": {"tried", "refused", "by_name": {name: {"tried", "refused"}}},
     "corrupt_records": int}
    """
    faults = {"injected": 0, "survived": 0, "by_name": {}}
    grains = {"expected": 0, "found": 0, "lost": 0, "duplicated": 0}
    fuzz = {"runs": 0, "operations": 0, "cases": 0, "failures": 0}
    bad = {"tried": 0, "refused": 0, "by_name": {}}
    corrupt = 0
    for r in records:
        kind = r.get("kind")
        if kind == "fault":
            entry = faults["by_name"].setdefault(r["name"], {"injected": 0, "survived": 0})
            entry["injected"] += 1
            faults["injected"] += 1
            if r.get("survived"):
                entry["survived"] += 1
                faults["survived"] += 1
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
            entry = bad["by_name"].setdefault(r["name"], {"tried": 0, "refused": 0})
            for k in ("tried", "refused"):
                entry[k] += int(r.get(k, 0))
                bad[k] += int(r.get(k, 0))
        else:
            corrupt += 1
    return {"faults": faults, "grains": grains, "schemathesis": fuzz, "bad_inputs": bad, "corrupt_records": corrupt}
