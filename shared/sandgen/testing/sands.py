"""Grains against a model's report card: which of several models' cards a set of grains agrees with.

A report card (report.json, written by `sandgen fit`) records, per evaluation seed, the gap between the
size figures of the model's generated grains and those of its training grains (the model directory's
training/ folder). The figures it thereby gives the generated grains are the training grains' figures
times (1 + gap), averaged over the seeds: `report_sizes`. `size_disagreement` says how far the sizes of
a set of grains lie from them.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

#: The size figures compared (sandgen.geometry.stats.size_stats keys of the report card's size gaps).
SIZE_FIGURES = ("D10", "D30", "D60", "mean", "median")


def report_sizes(model_dir: str | Path) -> dict[str, float]:
    """The size figures (mm) the report card of a model gives its generated grains."""
    from sandgen.data.folder import read_manifest
    from sandgen.geometry.stats import size_stats

    model_dir = Path(model_dir)
    report = json.loads((model_dir / "report.json").read_text(encoding="utf-8"))
    _, rows = read_manifest(model_dir / "training")
    training = size_stats(np.array([float(r["D"]) for r in rows]))
    return {k: training[k] * (1.0 + float(np.mean([s["checks"]["size"][k]["gap"] for s in report["seeds"]])))
            for k in SIZE_FIGURES}


def size_disagreement(d_mm, sizes: dict[str, float]) -> float:
    """Mean |log(figure of the grains / the card's figure)| over SIZE_FIGURES: 0 when they agree."""
    from sandgen.geometry.stats import size_stats

    own = size_stats(np.asarray(d_mm, dtype=np.float64))
    return float(np.mean([abs(np.log(own[k] / sizes[k])) for k in SIZE_FIGURES]))


def order_from_each(base_url: str, models: list[str], n: int, seed: int, folder: str | Path,
                    timeout_s: float = 300.0, headers: dict | None = None) -> dict[str, list[dict]]:
    """Order n grains from each model through a running service (POST /grains:generate with `model`),
    wait for the jobs, and read each job's grains back with GET /grains?model=NAME&job=ID. Every grain
    is re-measured from the mesh the service serves (written under `folder`): its dict gains
    "remeasured" (sandgen.geometry.metrics.grain_metrics of that mesh).

    Returns {model: [grain JSON + remeasured]}; AssertionError when a job fails or does not finish.
    """
    import time

    import httpx

    from sandgen.geometry.io import read_mesh
    from sandgen.geometry.metrics import grain_metrics

    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    out = {}
    with httpx.Client(base_url=base_url, timeout=60.0, headers=headers or {}) as client:
        jobs = {}
        for name in models:
            r = client.post("/grains:generate", json={"n": n, "seed": seed, "model": name})
            assert r.status_code == 202, r.text
            jobs[name] = r.json()["id"]
        deadline = time.monotonic() + timeout_s
        for name, job_id in jobs.items():
            while True:
                job = client.get(f"/jobs/{job_id}").raise_for_status().json()
                if job["status"] in ("done", "failed", "cancelled"):
                    break
                assert time.monotonic() < deadline, f"job {job_id} of {name} not finished: {job}"
                time.sleep(0.3)
            assert job["status"] == "done", job
            items = client.get("/grains", params={"model": name, "job": job_id, "limit": 1000}).raise_for_status()
            grains = items.json()["items"]
            for g in grains:
                path = folder / f"{g['id']}.ply"
                path.write_bytes(client.get(g["mesh_url"], params={"format": "ply"}).raise_for_status().content)
                g["remeasured"] = grain_metrics(*read_mesh(path))
            out[name] = grains
    return out


def check_two_sands(grains: dict[str, list[dict]], folder: str | Path, n: int, margin: float = 0.5) -> None:
    """Assert that the grains of each model (order_from_each) are n, carry its name and version, that
    their re-measured D is the stored one, and that their sizes lie nearer their own model's report
    card than any other's: size_disagreement with their own at most `margin` times the nearest other's.
    `folder` is the models folder."""
    from sandgen.model.card import read_card

    folder = Path(folder)
    cards = {name: report_sizes(folder / name) for name in grains}
    for name, own in grains.items():
        assert len(own) == n
        assert {(g["model_name"], g["model_version"]) for g in own} == {(name, read_card(folder / name)["version"])}
        d = np.array([g["remeasured"]["D"] for g in own])
        np.testing.assert_allclose(d, [g["D_mm"] for g in own], rtol=1e-4)
        mine = size_disagreement(d, cards[name])
        theirs = min(size_disagreement(d, cards[m]) for m in cards if m != name)
        assert mine <= margin * theirs, (name, mine, theirs, cards)
