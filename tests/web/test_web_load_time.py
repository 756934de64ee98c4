"""Time to the first grid of the browse page over a 50,000-grain catalog (embedded SQLite), measured
in the browser: the `first-grid` performance mark against the navigation start. Figures go to
out/web/load_time.json.
"""

from __future__ import annotations

import json
import shutil
import statistics
import tempfile
from pathlib import Path

import pytest

from web_helpers import SHOTS, fill_catalog, real_grains, wait_js
from sandgen.config import Settings
from services.api.server import ApiServer

GRAINS = 50_000
LOADS = 3
LIMIT_MS = 1000.0


@pytest.fixture(scope="module")
def big_site(tmp_path_factory):
    """`sandgen serve` (embedded, no worker) over 50,000 rows reusing 48 real synthetic meshes (16 grains
    at 3 scales) with their own measures; the catalog lives in RAM (/dev/shm) when there is one."""
    shm = Path("/dev/shm")
    data = Path(tempfile.mkdtemp(prefix="sandgen-web-", dir=shm if shm.is_dir() else tmp_path_factory.getbasetemp()))
    try:
        fill_catalog(data / "catalog.sqlite", real_grains(16, seed=5, scales=(0.8, 1.0, 1.25)), GRAINS)
        settings = Settings(database_url=None, celery_broker_url=None, sandgen_data_dir=data,
                            sandgen_embedded_worker=False)
        with ApiServer(settings, log_path=data / "api.log") as server:
            yield server
    finally:
        shutil.rmtree(data, ignore_errors=True)


TIMING = """() => {
  const nav = performance.getEntriesByType('navigation')[0];
  return {first_grid_ms: performance.getEntriesByName('first-grid')[0].startTime,
          response_end_ms: nav.responseEnd, dom_content_loaded_ms: nav.domContentLoadedEventEnd,
          cards: document.querySelectorAll('#grid .card').length};
}"""


def test_the_first_grid_of_a_50000_grain_catalog_comes_in_under_a_second(big_site, page):
    p = page.page
    loads = []
    for _ in range(LOADS):
        p.goto(big_site.url + "/")
        wait_js(p, "() => performance.getEntriesByName('first-grid').length")
        loads.append(p.evaluate(TIMING))
        # the charts' requests end before the next load, which then has the server to itself
        wait_js(p, "() => Number(document.querySelector('#ternary').dataset.points) > 0")
    assert "of 50,000" in p.inner_text("#grid-count")
    assert all(load["cards"] == 48 for load in loads)
    # the pager walks the cursor of GET /grains: the next 48 in D order, then back
    first_page = p.eval_on_selector_all("#grid .card", "els => els.map(e => [e.dataset.id, Number(e.dataset.d)])")
    for button, expect in (("#page-next", "page 2"), ("#page-prev", "page 1")):
        before = p.get_attribute("#grid", "data-loaded")
        p.click(button)
        wait_js(p, "b => document.querySelector('#grid').dataset.loaded !== b", before)
        assert p.inner_text("#page-number") == expect
        if expect == "page 2":
            second = p.eval_on_selector_all("#grid .card", "els => els.map(e => [e.dataset.id, Number(e.dataset.d)])")
            assert len(second) == 48 and not {i for i, _ in second} & {i for i, _ in first_page}
            assert min(d for _, d in second) >= max(d for _, d in first_page)
    assert p.eval_on_selector_all("#grid .card", "els => els.map(e => [e.dataset.id, Number(e.dataset.d)])") == first_page
    first = [load["first_grid_ms"] for load in loads]
    result = {"grains": GRAINS, "catalog": "embedded SQLite", "loads": loads, "first_grid_ms_cold": first[0],
              "first_grid_ms_median": statistics.median(first)}
    SHOTS.mkdir(parents=True, exist_ok=True)
    (SHOTS / "load_time.json").write_text(json.dumps(result, indent=2) + "\n")
    print(json.dumps(result))
    assert max(first) < LIMIT_MS, result
