"""The catalog page in headless Chromium against a real `sandgen serve` (embedded mode, keys required)
holding 40 real synthetic grains: browse, filter, 3D view, download, order with a key.

Screenshots go to out/web/.
"""

from __future__ import annotations

import math

import httpx
import numpy as np
import pytest

from web_helpers import SHOTS, pixel_std, wait_js

H = math.sqrt(3) / 2


def open_page(p, url: str):
    """Load the page and wait for its first grid; returns the navigation response."""
    response = p.goto(url + "/")
    wait_js(p, "() => document.querySelector('#grid').dataset.loaded")
    return response


def reload_grid(p, action) -> None:
    """Run an action that reloads the grid and wait until the new grid is in."""
    before = p.get_attribute("#grid", "data-loaded") or ""
    action()
    wait_js(p, "b => (document.querySelector('#grid').dataset.loaded || '') !== b", before)


def cards(p) -> list[dict]:
    return p.eval_on_selector_all("#grid .card", "els => els.map(e => ({...e.dataset}))")


def api_grains(site, **params) -> list[dict]:
    return httpx.get(site.url + "/grains", params={"limit": 1000, **params}, timeout=30).json()["items"]


def test_browse_and_filter_by_a_d_range_and_a_ternary_region(site, page):
    p = page.page
    response = open_page(p, site.url)
    assert "script-src 'self'" in response.headers["content-security-policy"]
    shown = cards(p)
    assert len(shown) == len(api_grains(site)) > 0
    wait_js(p, "() => Number(document.querySelector('#ternary').dataset.points) > 0")
    wait_js(p, "n => document.querySelector('#grid').dataset.pictures === n", str(len(shown)))  # every card's picture
    SHOTS.mkdir(parents=True, exist_ok=True)
    p.screenshot(path=str(SHOTS / "browse.png"))

    lo, hi = 0.15, 0.25
    p.fill("#filter-form [name=d_min]", str(lo))
    p.fill("#filter-form [name=d_max]", str(hi))
    reload_grid(p, lambda: p.click("#filter-apply"))
    shown = cards(p)
    expected = api_grains(site, d_min=lo, d_max=hi)
    assert 0 < len(shown) == len(expected) < len(api_grains(site))
    assert all(lo <= float(c["d"]) <= hi for c in shown)
    assert {c["id"] for c in shown} == {g["id"] for g in expected}
    assert all(lo <= float(t.split()[0]) <= hi for t in p.locator("#grid dd[data-field=D]").all_inner_texts())

    # drag from one C/F/E point to another on the ternary chart: the region's bounds fill the panel
    box = p.locator("#ternary").bounding_box()
    scale = box["width"] / 360
    side = min(300, 240 / H)

    def at(c, f, e):
        return box["x"] + scale * ((360 - side) / 2 + (f + e / 2) * side), box["y"] + scale * (270 - e * H * side)

    p.fill("#filter-form [name=d_min]", "")
    p.fill("#filter-form [name=d_max]", "")
    p.mouse.move(*at(0.75, 0.2, 0.05))
    p.mouse.down()
    p.mouse.move(*at(0.55, 0.3, 0.15), steps=5)
    reload_grid(p, lambda: (p.mouse.move(*at(0.3, 0.45, 0.25), steps=5), p.mouse.up()))
    bounds = {k: float(p.input_value(f"#filter-form [name={k}]")) for k in
              ("c_min", "c_max", "f_min", "f_max", "e_min", "e_max")}
    for axis, (a, b) in {"c": (0.3, 0.75), "f": (0.2, 0.45), "e": (0.05, 0.25)}.items():
        assert bounds[f"{axis}_min"] == pytest.approx(a, abs=0.01) and bounds[f"{axis}_max"] == pytest.approx(b, abs=0.01)
    shown = cards(p)
    inside = [g for g in api_grains(site) if all(bounds[f"{a}_min"] <= g[a.upper()] <= bounds[f"{a}_max"] for a in "cfe")]
    assert {c["id"] for c in shown} == {g["id"] for g in inside} and shown
    assert p.get_attribute("#ternary polygon.region", "points")


def test_convexity_bounds_are_sent_only_when_filled_and_shown_only_when_the_api_has_them(site, page):
    p = page.page
    urls = []
    p.on("request", lambda r: urls.append(r.url))
    open_page(p, site.url)
    assert urls and not any("convexity" in u for u in urls)
    p.fill("#filter-form [name=convexity_min]", "0.5")
    p.fill("#filter-form [name=convexity_max]", "1")
    reload_grid(p, lambda: p.click("#filter-apply"))
    assert any("/grains?" in u and "convexity_min=0.5" in u and "convexity_max=1" in u for u in urls)
    shown = cards(p)
    expected = api_grains(site, convexity_min=0.5, convexity_max=1)
    assert {c["id"] for c in shown} == {g["id"] for g in expected}
    spec = httpx.get(site.url + "/openapi.json", timeout=30).json()["paths"]["/grains"]["get"]
    if any(q["name"] == "convexity_min" for q in spec["parameters"]):  # the API filters by convexity
        assert all(0.5 <= float(c["convexity"]) <= 1 for c in shown) and p.is_hidden("#filter-note")
    else:  # it does not (yet): the page says so and the cards carry none
        assert "does not report convexity" in p.inner_text("#filter-note")
        assert not any("convexity" in c for c in shown)


def test_one_grain_in_3d_and_its_stl_re_measures_to_the_catalog_d(site, page, tmp_path):
    import trimesh

    from sandgen.geometry.sphere import min_sphere_diameter

    p = page.page
    open_page(p, site.url)
    first = cards(p)[0]
    p.click("#grid .card >> nth=0")
    p.wait_for_selector("#grain-viewer[data-state=ready]", timeout=30_000)
    canvas = p.locator("#grain-viewer canvas")
    still = canvas.screenshot()
    assert pixel_std(still) > 5, "the 3D canvas is blank"
    p.screenshot(path=str(SHOTS / "grain.png"), clip={"x": 0, "y": 0, "width": 1280, "height": 610})
    # rotate by dragging, zoom with the wheel: the view changes
    cb = canvas.bounding_box()
    cx, cy = cb["x"] + cb["width"] / 2, cb["y"] + cb["height"] / 2
    p.mouse.move(cx, cy)
    p.mouse.down()
    p.mouse.move(cx + 120, cy + 40, steps=8)
    p.mouse.up()
    p.wait_for_timeout(300)
    rotated = canvas.screenshot()
    p.mouse.wheel(0, -400)
    p.wait_for_timeout(300)
    zoomed = canvas.screenshot()
    assert still != rotated != zoomed

    grain = httpx.get(f"{site.url}/grains/{first['id']}", timeout=30).json()
    assert p.locator("#grain-metrics td[data-key=D_mm]").inner_text() == f"{grain['D_mm']:.4f}"
    with p.expect_download() as download:
        p.click("#view-grain button[data-format=stl]")
    path = tmp_path / download.value.suggested_filename
    download.value.save_as(path)
    assert path.suffix == ".stl"
    mesh = trimesh.load(path, process=False, force="mesh")
    d = min_sphere_diameter(np.asarray(mesh.vertices))
    assert d == pytest.approx(grain["D_mm"], rel=1e-5)  # float32 STL against the float64 catalog value


def test_an_order_with_a_key_runs_to_done_and_the_grid_grows(site, page):
    p = page.page
    urls = []
    p.on("request", lambda r: urls.append((r.url, r.method, r.headers.get("x-api-key"))))
    open_page(p, site.url)
    before = {c["id"] for c in cards(p)}
    n = 3
    p.fill("#api-key", site.key)
    p.fill("#generate-form [name=n]", str(n))
    p.fill("#generate-form [name=seed]", "11")
    p.click("#generate-submit")
    statuses = []
    for _ in range(1200):  # watch the progress until the job ends (at most 120 s)
        statuses.append((p.get_attribute("#job", "data-status"), p.eval_on_selector("#job-progress", "e => e.value")))
        if statuses[-1][0] in ("done", "failed"):
            break
        p.wait_for_timeout(100)
    assert statuses[-1] == ("done", 1), (statuses[-5:], p.inner_text("#job-status"), site.server.log_tail())
    assert f"done, {n} of {n} grains" in p.inner_text("#job-status")
    wait_js(p, "n => document.querySelectorAll('#grid .card').length === n", len(before) + n)
    job_id = p.get_attribute("#job", "data-job-id")
    new = {g["id"] for g in api_grains(site, job=job_id)}
    assert len(new) == n and {c["id"] for c in cards(p)} == before | new
    # the key went in the header of the order only, and nowhere else
    posts = [(u, k) for u, m, k in urls if m == "POST"]
    assert posts == [(site.url + "/grains:generate", site.key)]
    assert not any(site.key in u for u, _, _ in urls) and site.key not in p.url
    assert p.evaluate("localStorage.length + sessionStorage.length") == 0 and p.evaluate("document.cookie") == ""


def test_a_wrong_key_shows_the_401_on_the_page(site, page):
    p = page.page
    open_page(p, site.url)
    before = len(cards(p))
    wrong = "sgk_" + "0" * 40
    p.fill("#api-key", wrong)
    p.fill("#generate-form [name=n]", "2")
    p.click("#generate-submit")
    p.wait_for_selector("#generate-error:not([hidden])")
    message = p.inner_text("#generate-error")
    detail = httpx.post(site.url + "/grains:generate", json={"n": 2}, headers={"X-API-Key": wrong}).json()["detail"]
    assert message == f"401: {detail}"
    assert p.is_hidden("#job") and len(cards(p)) == before
    page.errors[:] = [e for e in page.errors if "401" not in e]  # the browser logs the refused request
