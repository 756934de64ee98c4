"""The page with two models served (embedded mode, keys required): the model selector filters the grid
and the statistics and is the model of the orders; the model page shows a report card; every card of
the grid shows its grain's picture, also when reads need a key.

Screenshots go to out/web/ (selector.png, model.png, pictures.png).
"""

from __future__ import annotations

import io
import json
import shutil
from dataclasses import dataclass
from pathlib import Path

import httpx
import numpy as np
import pytest

from web_helpers import ROOT, SHOTS, pixel_std, wait_js

SHIPPED = ROOT / "artifacts" / "models" / "f50-cpu"
#: The shipped model's card and report card (no weights: its page is shown, nothing is generated with it).
CARD_FILES = ("model.json", "fit.json", "report.json", "report.md")
F50, TINY = "f50-cpu", "tiny"
COUNTS = {F50: 20, TINY: 12}


@dataclass
class ModelsSite:
    url: str
    settings: object
    keys: dict
    server: object
    log: Path


def grain_records(n: int, seed: int):
    from sandgen.catalog.jobs import GrainRecord
    from sandgen.data.synth import synth_grains
    from sandgen.geometry.metrics import grain_metrics

    verts, faces = synth_grains(n, seed=seed)
    return [GrainRecord(i, v, faces, grain_metrics(v, faces)) for i, v in enumerate(verts)]


def models_folder(root: Path, tiny_model_dir: Path) -> Path:
    from sandgen.model.card import update_card

    folder = root / "models"
    (folder / F50 / "plots").mkdir(parents=True)
    for name in CARD_FILES:
        shutil.copy(SHIPPED / name, folder / F50 / name)
    for plot in (SHIPPED / "plots").glob("*.png"):
        shutil.copy(plot, folder / F50 / "plots" / plot.name)
    shutil.copytree(tiny_model_dir, folder / TINY)
    update_card(folder / TINY, version="tiny-web", sand="tiny-sand")
    return folder


def serve(tmp_path_factory, tiny_model_dir, name: str, **settings):
    from sandgen.catalog.db import engine_for, session_scope, upgrade
    from sandgen.config import Settings
    from sandgen.security.keystore import create_key
    from sandgen.testing.catalog import seed_catalog
    from services.api.server import ApiServer

    data = tmp_path_factory.mktemp(name)
    folder = models_folder(data, tiny_model_dir)
    s = Settings(database_url=None, celery_broker_url=None, sandgen_data_dir=data, sandgen_model_dir=folder / TINY,
                 sandgen_models_dir=folder, sandgen_require_keys=True, **settings)
    upgrade(s.catalog_url)
    cards = {F50: json.loads((folder / F50 / "model.json").read_text()),
             TINY: json.loads((folder / TINY / "model.json").read_text())}
    for seed, model in ((3, F50), (7, TINY)):
        seed_catalog(s, grain_records(COUNTS[model], seed), model_version=cards[model]["version"], model_name=model)
    keys = {}
    with session_scope(s) as session:
        for scope in ("generate", "assemble", "read"):
            keys[scope] = create_key(session, f"web-{scope}", [scope])[1]
    engine_for(s.catalog_url).dispose()
    return s, keys, ApiServer(s, log_path=data / "api.log"), data / "api.log"


@pytest.fixture(scope="module")
def models_site(tmp_path_factory, tiny_model_dir):
    settings, keys, server, log = serve(tmp_path_factory, tiny_model_dir, "web-models")
    with server:
        yield ModelsSite(server.url, settings, keys, server, log)


def open_page(p, url: str, hash_: str = ""):
    p.goto(url + "/" + hash_)
    wait_js(p, "() => document.querySelector('#grid').dataset.loaded")
    wait_js(p, "() => document.querySelector('#model-select').dataset.models")


def reload_grid(p, action) -> None:
    before = p.get_attribute("#grid", "data-loaded") or ""
    action()
    wait_js(p, "b => (document.querySelector('#grid').dataset.loaded || '') !== b", before)


def card_ids(p) -> list[str]:
    return p.eval_on_selector_all("#grid .card", "els => els.map(e => e.dataset.id)")


def api_ids(site, **params) -> list[str]:
    return [g["id"] for g in httpx.get(site.url + "/grains", params={"limit": 1000, **params}, timeout=30).json()["items"]]


def test_the_model_selector_filters_the_grid_and_the_statistics(models_site, page):
    p = page.page
    urls = []
    p.on("request", lambda r: urls.append(r.url))
    open_page(p, models_site.url)
    options = p.eval_on_selector_all("#model-select option", "els => els.map(e => [e.value, e.textContent])")
    assert [v for v, _ in options] == ["", F50, TINY]
    assert dict(options)[TINY] == f"{TINY} (tiny-sand), default"
    assert sorted(card_ids(p)) == sorted(api_ids(models_site)) and len(card_ids(p)) == sum(COUNTS.values())
    for model in (F50, TINY, ""):
        urls.clear()
        reload_grid(p, lambda: p.select_option("#model-select", model))
        expected = api_ids(models_site, **({"model": model} if model else {}))
        assert card_ids(p) == expected and len(expected) == (COUNTS[model] if model else sum(COUNTS.values()))
        wait_js(p, "n => document.querySelector('#stats').textContent.startsWith(`${n} grains`)", len(expected))
        grid_and_stats = [u for u in urls if "/grains?" in u or "/stats?" in u or u.endswith("/stats")]
        assert grid_and_stats and all((f"model={model}" in u) == bool(model) for u in grid_and_stats), grid_and_stats
        if model == F50:
            stats = httpx.get(models_site.url + "/stats", params={"model": F50}, timeout=30).json()
            assert f"D10 {stats['size']['D10']:.4f}" in p.inner_text("#stats")
            pictures_loaded(p)
            wait_js(p, "n => Number(document.querySelector('#ternary').dataset.points) === n", len(expected))
            SHOTS.mkdir(parents=True, exist_ok=True)
            p.screenshot(path=str(SHOTS / "selector.png"))
    # the header links the report card of the selected model (of the default one with all models)
    assert p.get_attribute("#model-link", "href") == f"#/model/{TINY}"
    p.select_option("#model-select", F50)
    assert p.get_attribute("#model-link", "href") == f"#/model/{F50}"


def test_the_orders_use_the_selected_model(models_site, page):
    p = page.page
    posted = []
    p.on("request", lambda r: posted.append((r.url, r.post_data_json)) if r.method == "POST" else None)
    # the assembly is not poured here (its body is what is checked): the request is answered in the page
    p.route("**/assemblies", lambda route: route.fulfill(status=503, content_type="application/json",
                                                         body=json.dumps({"detail": "not poured in this test"})))
    open_page(p, models_site.url)
    reload_grid(p, lambda: p.select_option("#model-select", TINY))
    before = set(card_ids(p))
    p.fill("#api-key", models_site.keys["generate"])
    p.fill("#generate-form [name=n]", "2")
    p.fill("#generate-form [name=seed]", "5")
    p.click("#generate-submit")
    wait_js(p, "() => ['done', 'failed'].includes(document.querySelector('#job').dataset.status)", timeout_s=180)
    assert p.get_attribute("#job", "data-status") == "done", (p.inner_text("#job-status"), models_site.server.log_tail())
    wait_js(p, "n => document.querySelectorAll('#grid .card').length === n", len(before) + 2)
    job_id = p.get_attribute("#job", "data-job-id")
    made = httpx.get(models_site.url + "/grains", params={"job": job_id}, timeout=30).json()["items"]
    assert len(made) == 2 and set(card_ids(p)) == before | {g["id"] for g in made}
    assert set(api_ids(models_site, model=TINY)) == before | {g["id"] for g in made}  # stored under the model
    assert posted[-1] == (models_site.url + "/grains:generate", {"n": 2, "model": TINY, "seed": 5})

    p.fill("#api-key", models_site.keys["assemble"])
    p.fill("#assembly-form [name=d_min]", "0.2")
    p.click("#assembly-submit")
    p.wait_for_selector("#assembly-error:not([hidden])")
    assert p.inner_text("#assembly-error") == "503: not poured in this test"
    assert posted[-1] == (models_site.url + "/assemblies", {
        "container": {"diameter_mm": 1.4, "height_mm": 2.5}, "source": "catalog", "model": TINY, "seed": 0,
        "format": "stl", "size": {"d_min": 0.2}})
    # with all models, an order names none (the service's default model)
    p.select_option("#model-select", "")
    sent = len(posted)
    p.click("#assembly-submit")
    for _ in range(100):  # the browser logs each refused request once its answer is in, after the request
        if len(posted) > sent and sum("503" in e for e in page.errors) >= 2:
            break
        p.wait_for_timeout(50)
    assert posted[-1][0] == models_site.url + "/assemblies" and "model" not in posted[-1][1]
    page.errors[:] = [e for e in page.errors if "503" not in e]


def test_the_model_page_shows_the_report_card(models_site, page):
    p = page.page
    report = json.loads((SHIPPED / "report.json").read_text())
    open_page(p, models_site.url)
    p.select_option("#model-select", F50)
    p.click("#model-link")
    wait_js(p, "() => document.querySelector('#view-model').dataset.state === 'ready'")
    assert p.url.endswith(f"#/model/{F50}") and p.is_hidden("#view-browse")
    assert p.inner_text("#model-title") == f"Model {F50}"
    assert p.inner_text("#model-summary td[data-key=version]") == report["model_version"]
    assert p.inner_text("#model-summary td[data-key=grains]") == f"{report['n_reference']:,}"
    seeds = [s["seed"] for s in report["seeds"]]
    head = p.eval_on_selector_all("#model-fidelity thead th", "els => els.map(e => e.textContent)")
    assert head == ["check", "bound", *(f"seed {s}" for s in seeds)]
    rows = p.eval_on_selector_all("#model-fidelity tbody tr", "els => els.map(r => [r.dataset.key, "
                                  "[...r.children].map(c => [c.textContent, c.className])])")
    table = {key: cells for key, cells in rows}
    checks = [s["checks"] for s in report["seeds"]]
    assert [key for key, _ in rows][:len(checks[0]["ks"])] == [f"ks-{k}" for k in checks[0]["ks"]]
    for k in checks[0]["ks"]:  # every KS figure, its bound and its verdict, per seed
        assert table[f"ks-{k}"][1][0] == f"< {checks[0]['ks'][k]['bound']:.3f}"
        assert [c for c in table[f"ks-{k}"][2:]] == [
            [f"{c['ks'][k]['statistic']:.3f}", "pass" if c["ks"][k]["passed"] else "fail"] for c in checks]
    for k in checks[0]["size"]:
        band = checks[0]["size"][k]["band"]
        assert table[f"gap-{k}"][1][0] == f"{100 * band[0]:+.1f}..{100 * band[1]:+.1f} %"
        assert [c[0] for c in table[f"gap-{k}"][2:]] == [f"{100 * c['size'][k]['gap']:+.1f} %" for c in checks]
    assert [c for c in table["c2st"][2:]] == [
        [f"{c['c2st']['accuracy']:.3f}", "pass" if c["c2st"]["passed"] else "fail"] for c in checks]
    assert [c[0] for c in table["seed"][2:]] == ["pass" if c["passed"] else "fail" for c in checks]
    assert p.inner_text("#model-verdict").endswith("pass" if report["passed"] else "fail")
    assert len(p.locator("#model-decoder tbody tr").all()) == 3 + len(report["decoder"]["mean_shift"])
    # the two-sample test: a row per seed, with its accuracy, bound, null and the features that differ most
    c2st = p.eval_on_selector_all("#model-c2st tbody tr", "els => els.map(r => [...r.children].map(c => c.textContent))")
    assert [r[0] for r in c2st] == [str(s) for s in seeds]
    for r, c in zip(c2st, checks):
        assert r[1:3] == [f"{c['c2st']['accuracy']:.3f}", f"{c['c2st']['bound']:.3f}"]
        assert r[5].startswith(f"{c['c2st']['top_features'][0][0]} ")
    # the plots, generated against training, as the registry serves them
    from PIL import Image

    figures = p.eval_on_selector_all("#model-plots figure", "els => els.map(f => [f.dataset.plot, "
                                     "f.querySelector('img').getAttribute('src')])")
    assert sorted(name for name, _ in figures) == sorted(p.stem for p in (SHIPPED / "plots").glob("*.png"))
    wait_js(p, "() => [...document.querySelectorAll('#model-plots img')].every(i => i.complete && i.naturalWidth)")
    widths = p.eval_on_selector_all("#model-plots img", "els => els.map(i => i.naturalWidth)")
    assert widths == [Image.open(SHIPPED / "plots" / f"{name}.png").width for name, _ in figures]
    assert all(src == f"/models/{F50}/plots/{name}.png" for name, src in figures)
    SHOTS.mkdir(parents=True, exist_ok=True)
    p.screenshot(path=str(SHOTS / "model.png"), full_page=True)
    # its grains, from the model page
    reload_grid(p, lambda: p.click("#model-browse"))
    assert p.is_visible("#view-browse") and p.input_value("#model-select") == F50
    assert card_ids(p) == api_ids(models_site, model=F50)


def test_a_model_without_a_report_card_and_an_unknown_model(models_site, page):
    p = page.page
    open_page(p, models_site.url, f"#/model/{TINY}")
    wait_js(p, "() => document.querySelector('#view-model').dataset.state === 'ready'")
    assert p.is_visible("#model-no-report") and p.is_hidden("#model-report")
    assert p.inner_text("#model-summary td[data-key=sand]") == "tiny-sand"
    assert "(default)" in p.inner_text("#model-summary td[data-key=name]")
    p.goto(models_site.url + "/#/model/nope")
    wait_js(p, "() => document.querySelector('#view-model').dataset.state === 'error'")
    assert p.inner_text("#model-error").startswith("422: ") and f"{F50}, {TINY}" in p.inner_text("#model-error")
    page.errors[:] = [e for e in page.errors if "422" not in e]


def pictures_loaded(p) -> list[dict]:
    wait_js(p, "() => { const g = document.querySelector('#grid');"
               " return g.dataset.pictures === String(g.querySelectorAll('.card').length); }")
    return p.eval_on_selector_all("#grid .card", "els => els.map(c => { const i = c.querySelector('img.picture');"
                                  " return {id: c.dataset.id, src: i.src, state: i.dataset.state, w: i.naturalWidth,"
                                  " h: i.naturalHeight}; })")


def test_every_card_shows_its_grains_picture(models_site, page):
    from PIL import Image

    from sandgen.geometry.picture import PICTURE_SIZE

    p = page.page
    open_page(p, models_site.url)
    shown = pictures_loaded(p)
    assert len(shown) == len(api_ids(models_site)) >= sum(COUNTS.values())
    for c in shown:
        assert c["src"] == f"{models_site.url}/grains/{c['id']}/picture.png"
        assert c["state"] == "loaded" and c["w"] == c["h"] == PICTURE_SIZE
    # the picture drawn on a card is the grain's (the API's bytes), and grains look different
    first = p.locator("#grid .card >> nth=0").locator("img.picture")
    assert pixel_std(first.screenshot()) > 5
    served = [httpx.get(c["src"], timeout=30).content for c in shown[:6]]
    assert len(set(served)) == 6
    image = np.asarray(Image.open(io.BytesIO(served[0])))
    box = first.bounding_box()
    assert (box["width"], box["height"]) == (PICTURE_SIZE, PICTURE_SIZE)  # shown at its own size
    at = {"x": round(box["x"]), "y": round(box["y"]), "width": PICTURE_SIZE, "height": PICTURE_SIZE}
    drawn = np.asarray(Image.open(io.BytesIO(p.screenshot(clip=at))).convert("RGB"))
    opaque = image[..., 3] == 255
    assert np.abs(drawn[opaque].astype(float) - image[opaque][:, :3]).mean() < 12
    SHOTS.mkdir(parents=True, exist_ok=True)
    grid = p.locator("#grid").bounding_box()
    p.screenshot(path=str(SHOTS / "pictures.png"),
                 clip={"x": grid["x"], "y": grid["y"], "width": grid["width"], "height": min(grid["height"], 520)})
    # a reload takes them from the browser's cache (or a 304): no picture is rendered or sent again
    statuses = []
    p.on("response", lambda r: statuses.append(r.status) if r.url.endswith("/picture.png") else None)
    p.reload()
    wait_js(p, "() => document.querySelector('#grid').dataset.loaded")
    assert all(c["state"] == "loaded" for c in pictures_loaded(p))
    assert set(statuses) <= {200, 304}


@pytest.fixture(scope="module")
def keyed_reads_site(tmp_path_factory, tiny_model_dir):
    settings, keys, server, log = serve(tmp_path_factory, tiny_model_dir, "web-keyed-reads",
                                        sandgen_keys_for_reads=True, sandgen_embedded_worker=False)
    with server:
        yield ModelsSite(server.url, settings, keys, server, log)


def test_pictures_and_models_load_with_the_key_when_reads_need_one(keyed_reads_site, page):
    site = keyed_reads_site
    p = page.page
    p.goto(site.url + "/")
    p.wait_for_selector("#grid-error:not([hidden])")
    assert p.inner_text("#grid-error").startswith("401")
    assert httpx.get(f"{site.url}/grains/{'0' * 8}-0000-4000-8000-{'0' * 12}/picture.png").status_code == 401
    p.fill("#api-key", site.keys["read"])
    reload_grid(p, lambda: p.press("#api-key", "Enter"))
    shown = pictures_loaded(p)
    assert len(shown) == sum(COUNTS.values()) and all(c["state"] == "loaded" and c["w"] for c in shown)
    assert all(c["src"].startswith("blob:") for c in shown)  # fetched with the key, shown from blob URLs
    wait_js(p, "() => document.querySelector('#model-select').dataset.models === '2'")
    r = httpx.get(f"{site.url}/grains/{shown[0]['id']}/picture.png", headers={"X-API-Key": site.keys["read"]})
    assert r.status_code == 200 and r.headers["cache-control"].startswith("private")
    page.errors[:] = [e for e in page.errors if "401" not in e]


def test_a_grain_whose_mesh_cannot_be_drawn_shows_no_picture_and_the_grid_still_completes(models_site, page):
    from sqlalchemy import delete

    from sandgen.catalog.db import session_scope
    from sandgen.catalog.models import Grain, new_id

    grain_id = new_id()
    with session_scope(models_site.settings) as s:  # the smallest grain: the first card of the grid
        s.add(Grain(id=grain_id, model_version="damaged", batch_index=0, sample_index=0, seed=0, d=1e-4, c=0.5,
                    f=0.3, e=0.2, volume=1e-12, area=1e-8, watertight=True, n_vertices=600, mesh=b"damaged"))
    try:
        p = page.page
        open_page(p, models_site.url)
        shown = pictures_loaded(p)  # the grid's count completes with the failed one
        assert shown[0]["id"] == grain_id and shown[0]["state"] == "failed" and shown[0]["w"] == 0
        assert all(c["state"] == "loaded" and c["w"] for c in shown[1:])
        assert p.get_attribute("#grid .card >> nth=0 >> img.picture", "title") == "no picture of this grain"
        r = httpx.get(f"{models_site.url}/grains/{grain_id}/picture.png", headers={"X-API-Key": models_site.keys["read"]})
        assert r.status_code == 422 and "cannot be drawn" in r.json()["detail"]
        page.errors[:] = [e for e in page.errors if "422" not in e]
    finally:
        with session_scope(models_site.settings) as s:
            s.execute(delete(Grain).where(Grain.id == grain_id))
