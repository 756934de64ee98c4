"""The page over a 50,000-grain catalog (embedded SQLite, no worker): the time to the first grid,
measured in the browser (the `first-grid` performance mark against the navigation start; figures in
out/web/load_time.json), and to its last grain picture (`grid-pictures`: the pictures load after the
grid; on the first load the server renders them, then they come from its cache and the browser's), the
pager, the assembly form and the page of a done assembly.
"""

from __future__ import annotations

import json
import statistics

import httpx

from web_helpers import BIG_CATALOG, SHOTS, wait_js

LOADS = 3
LIMIT_MS = 1000.0
#: A loose bound on the last picture of the first grid (48 rendered by the server on the first load).
PICTURES_LIMIT_MS = 10_000.0


TIMING = """() => {
  const nav = performance.getEntriesByType('navigation')[0];
  return {first_grid_ms: performance.getEntriesByName('first-grid')[0].startTime,
          grid_pictures_ms: performance.getEntriesByName('grid-pictures')[0].startTime,
          response_end_ms: nav.responseEnd, dom_content_loaded_ms: nav.domContentLoadedEventEnd,
          cards: document.querySelectorAll('#grid .card').length,
          pictures: [...document.querySelectorAll('#grid img.picture')].filter(i => i.dataset.state === 'loaded'
                                                                               && i.naturalWidth > 0).length};
}"""


def test_the_first_grid_of_a_50000_grain_catalog_comes_in_under_a_second(big_site, page):
    p = page.page
    loads = []
    for _ in range(LOADS):
        p.goto(big_site.url + "/")
        wait_js(p, "() => performance.getEntriesByName('grid-pictures').length")
        loads.append(p.evaluate(TIMING))
        # the charts' requests end before the next load, which then has the server to itself
        wait_js(p, "() => Number(document.querySelector('#ternary').dataset.points) > 0")
    first = [load["first_grid_ms"] for load in loads]
    pictures = [load["grid_pictures_ms"] for load in loads]
    result = {"grains": BIG_CATALOG, "catalog": "embedded SQLite", "loads": loads, "first_grid_ms_cold": first[0],
              "first_grid_ms_median": statistics.median(first), "grid_pictures_ms_cold": pictures[0],
              "grid_pictures_ms_median": statistics.median(pictures)}
    SHOTS.mkdir(parents=True, exist_ok=True)
    (SHOTS / "load_time.json").write_text(json.dumps(result, indent=2) + "\n")
    print(json.dumps(result))
    # 50,000 matching grains: /stats answers from a sample, and the page says "about" its count
    stats = httpx.get(big_site.url + "/stats", timeout=30).json()
    assert stats["method"] == "sampled" and stats["bounds"]["count"][0] <= BIG_CATALOG <= stats["bounds"]["count"][1]
    assert f"of about {stats['count']:,}" in p.inner_text("#grid-count")
    assert all(load["cards"] == load["pictures"] == 48 for load in loads)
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
    assert max(first) < LIMIT_MS, result
    assert max(pictures) < PICTURES_LIMIT_MS, result


def test_the_assembly_form_posts_the_ranges_and_opens_the_assembly_page(big_site, page):
    p = page.page
    posted = []
    p.on("request", lambda r: posted.append(r.post_data_json) if r.method == "POST" else None)
    p.goto(big_site.url + "/")
    wait_js(p, "() => document.querySelector('#grid').dataset.loaded")
    for name, value in (("d_min", "0.2"), ("d_max", "0.3"), ("c_min", "0.3"), ("c_max", "0.6")):
        p.fill(f"#filter-form [name={name}]", value)
    p.click("#assembly-fill")
    p.fill("#assembly-form [name=diameter_mm]", "1.2")
    p.click("#assembly-submit")
    wait_js(p, "() => /^#\\/assembly\\//.test(location.hash)")
    assert posted == [{"size": {"d_min": 0.2, "d_max": 0.3}, "shape": {"C": [0.3, 0.6]}, "source": "catalog",
                       "seed": 0, "format": "stl", "container": {"diameter_mm": 1.2, "height_mm": 2.5}}]
    wait_js(p, "() => document.querySelector('#assembly-status').dataset.status")
    assert p.inner_text("#assembly-status") == "queued, 0 %"  # this server runs no worker


def test_a_done_assembly_shows_its_metrics_sections_3d_view_and_bundle(big_site, page, tmp_path):
    from sandgen.catalog.db import engine_for, session_scope
    from sandgen.catalog.models import Assembly
    from web_helpers import pixel_std, placed_assembly_bundle

    bundle = big_site.settings.bundles_dir / "placed.zip"
    metrics = placed_assembly_bundle(bundle)
    with session_scope(big_site.settings) as s:
        row = Assembly(status="done", progress=1.0, params={}, metrics=metrics, bundle_path=str(bundle))
        s.add(row)
        s.flush()
        assembly_id = row.id
    engine_for(big_site.settings.catalog_url).dispose()
    p = page.page
    p.goto(f"{big_site.url}/#/assembly/{assembly_id}")
    wait_js(p, "() => document.querySelector('#assembly-viewer').dataset.state === 'ready'")
    assert p.inner_text("#assembly-status") == "done, 100 %"
    assert p.inner_text("#assembly-metrics td[data-key=porosity]") == f"{metrics['porosity']:.3f}"
    assert p.inner_text("#assembly-metrics td[data-key=CN]") == f"{metrics['CN']:.2f}"
    assert p.eval_on_selector_all("#sections img", "els => els.map(e => e.naturalWidth > 0)") == [True] * 3
    assert pixel_std(p.locator("#assembly-viewer canvas").screenshot()) > 5
    assert p.inner_text("#assembly-viewer-note") == f"3D view: all {metrics['grains']} grains."
    with p.expect_download() as download:
        p.click("#bundle-download")
    path = tmp_path / "bundle.zip"
    download.value.save_as(path)
    assert path.read_bytes() == bundle.read_bytes()
