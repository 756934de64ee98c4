"""Eight clients generating and querying at once for a bounded time: every job completes with its
exact count, and no request gets a 5xx."""

import collections
import random
import threading
import time

import httpx
import pytest

from conftest import audit, wait_for
from sandgen.testing.reliability import record_fault

CLIENTS = 8
DURATION_S = 10.0
JOBS_PER_CLIENT = 3
pytestmark = [pytest.mark.faults, pytest.mark.timeout(400)]


def _client(base_url, headers, seed, jobs, statuses, errors):
    rng = random.Random(seed)
    deadline = time.monotonic() + DURATION_S
    mine = []
    with httpx.Client(base_url=base_url, headers=headers, timeout=30) as http:
        while time.monotonic() < deadline:
            try:
                if len(mine) < JOBS_PER_CLIENT and rng.random() < 0.3:
                    n = rng.randint(1, 20)
                    r = http.post("/grains:generate", json={"n": n, "seed": rng.randrange(2**31)})
                    statuses[r.status_code] += 1
                    if r.status_code == 202:
                        mine.append((r.json()["id"], n))
                        jobs.append((r.json()["id"], n))
                    continue
                params = {"limit": rng.choice([5, 50])} | ({"d_min": 0.0} if rng.random() < 0.5 else {})
                r = http.get("/grains", params=params)
                statuses[r.status_code] += 1
                r = http.get("/stats")
                statuses[r.status_code] += 1
                if mine:
                    r = http.get(f"/jobs/{rng.choice(mine)[0]}")
                    statuses[r.status_code] += 1
            except httpx.HTTPError as exc:  # a refused or hung connection counts as a failure
                errors.append(f"{type(exc).__name__}: {exc}")


def test_eight_clients_generate_and_query(cluster):
    api = cluster.api()
    worker = cluster.worker("concurrency")
    try:
        t0 = time.monotonic()
        jobs, errors = [], []
        statuses = collections.Counter()
        threads = [threading.Thread(target=_client, args=(api.url, cluster.headers(), i, jobs, statuses, errors))
                   for i in range(CLIENTS)]
        for t in threads:
            t.start()
        for t in threads:
            t.join(timeout=DURATION_S + 60)
        assert not any(t.is_alive() for t in threads)
        assert not errors, errors[:5]
        assert not [s for s in statuses if s >= 500], statuses
        assert set(statuses) <= {200, 202}, statuses
        assert len(jobs) >= CLIENTS  # every client got work queued

        def all_finished():
            rows = cluster.sql("SELECT count(*) FROM jobs WHERE status NOT IN ('done', 'failed')")
            return rows[0][0] == 0

        wait_for(all_finished, 300, "every job to finish", poll_s=1.0)
        audits = [audit(cluster, job_id) for job_id, _ in jobs]
        statuses_done = cluster.sql("SELECT status, count(*) FROM jobs GROUP BY status")
        expected = sum(n for _, n in jobs)
        found = sum(a["found"] for a in audits)
        duplicated = sum(a["duplicated"] for a in audits)
        exact = all(a["found"] == n and not a["inconsistent_batches"] for a, (_, n) in zip(audits, jobs))
        record_fault("concurrent_clients", grains_expected=expected, grains_found=found, grains_duplicated=duplicated,
                     expected={"jobs_by_status": {"done": len(jobs)}, "every_job_exact": True},
                     observed={"jobs_by_status": dict(statuses_done), "every_job_exact": exact},
                     seconds=round(time.monotonic() - t0, 1),
                     detail={"clients": CLIENTS, "requests": sum(statuses.values()), "jobs": len(jobs),
                             "statuses": {str(k): v for k, v in statuses.items()}})
        assert dict(statuses_done) == {"done": len(jobs)}
        assert exact and duplicated == 0 and found == expected
    finally:
        worker.stop()
