"""GET /models, GET /models/{name} and its plots; `model` on generation and assemblies; unknown names."""

import pytest
from fastapi.testclient import TestClient
from sqlalchemy import func, select

from sandgen.catalog.db import session_scope
from sandgen.catalog.models import Assembly, Grain, Job
from sandgen.model.registry import ModelRegistry
from services.api.app import create_app
from services.worker import generation

ALPHA, BETA = "alpha", "beta"

SUMMARY_KEYS = {"name", "version", "sand", "source", "grains", "conditional", "default_sampler", "default",
                "headline", "has_report"}


@pytest.fixture
def client(registry_settings):
    with TestClient(create_app(registry_settings)) as c:
        yield c


def test_models_lists_both_and_names_the_default(client, models_folder):
    _, versions = models_folder
    body = client.get("/models").json()
    assert body["default"] == ALPHA
    assert [m["name"] for m in body["models"]] == [ALPHA, BETA]  # not-a-model has no card: not served
    alpha, beta = body["models"]
    assert set(alpha) == set(beta) == SUMMARY_KEYS
    assert (alpha["version"], alpha["default"], alpha["has_report"]) == (versions[ALPHA], True, True)
    assert (beta["version"], beta["default"], beta["has_report"], beta["headline"]) == (versions[BETA], False, False, None)
    assert (alpha["sand"], alpha["source"], alpha["grains"]) == ("alpha-sand", "data/alpha-scans.zip", 48)
    assert alpha["conditional"] is True and alpha["default_sampler"] == "ddim"
    h = alpha["headline"]
    assert (h["passed"], h["seeds_passed"], h["seeds"]) == (False, 1, 2)
    assert h["worst_ks"] == {"descriptor": "C", "statistic": 0.11, "bound": 0.2, "seed": 1}
    assert h["c2st"] == {"accuracy": 0.64, "bound": 0.6, "passed": False, "seed": 2}
    assert [(s["seed"], s["passed"], s["failing"]) for s in h["per_seed"]] == [(1, True, []), (2, False, ["C2ST"])]


def test_model_detail_has_the_whole_report_and_its_plots(client, models_folder, plot_png):
    folder, versions = models_folder
    alpha = client.get(f"/models/{ALPHA}").json()
    assert SUMMARY_KEYS | {"card", "report", "report_md", "plots"} == set(alpha)
    assert alpha["card"]["version"] == versions[ALPHA] and alpha["report"]["seeds"][1]["seed"] == 2
    assert alpha["report_md"].startswith("# Report card: alpha")
    assert alpha["plots"] == {"gradation": f"/models/{ALPHA}/plots/gradation.png"}  # notes.txt is no plot
    png = client.get(alpha["plots"]["gradation"])
    assert png.status_code == 200 and png.headers["content-type"] == "image/png" and png.content == plot_png
    beta = client.get(f"/models/{BETA}").json()
    assert (beta["report"], beta["report_md"], beta["plots"]) == (None, None, {})


@pytest.mark.parametrize("path", ["notes.txt", "nope.png", "..%2Fmodel.json", "%2E%2E%2Freport.json", "gradation.PNG"])
def test_only_the_plots_folder_pngs_are_served(client, path):
    assert client.get(f"/models/{ALPHA}/plots/{path}").status_code == 404


def test_a_link_in_plots_is_not_followed(client, models_folder, tmp_path, plot_png):
    folder, _ = models_folder
    outside = tmp_path / "secret.png"
    outside.write_bytes(plot_png)
    link = folder / ALPHA / "plots" / "linked.png"
    link.symlink_to(outside)
    try:
        assert client.get(f"/models/{ALPHA}/plots/linked.png").status_code == 404
    finally:
        link.unlink()


@pytest.mark.parametrize("method, url, body", [
    ("get", "/models/nope", None),
    ("get", "/models/nope/plots/gradation.png", None),
    ("get", "/models/not-a-model", None),
    ("post", "/grains:generate", {"n": 2, "model": "nope"}),
    ("post", "/grains:generate", {"n": 2, "model": "../alpha"}),
    ("post", "/assemblies", {"model": "nope"}),
])
def test_unknown_model_is_a_422_naming_the_served_ones(client, method, url, body):
    r = client.request(method, url, json=body)
    assert r.status_code == 422, r.text
    error = r.json()["detail"][0]
    assert "unknown model" in error["msg"] and "alpha, beta" in error["msg"]
    assert error["ctx"]["known"] == [ALPHA, BETA]


def test_generation_with_the_second_model_stores_its_version(client, registry_settings, models_folder):
    _, versions = models_folder
    generation.MODELS.clear()
    jobs_of = {}
    for name in (BETA, None):
        r = client.post("/grains:generate", json={"n": 3, "seed": 4, "steps": 2} | ({"model": name} if name else {}))
        assert r.status_code == 202, r.text
        jobs_of[name or ALPHA] = r.json()
        assert r.json()["model_version"] == versions[name or ALPHA]
    for job in jobs_of.values():
        assert generation.run_batch(registry_settings, job["id"], 0) == 3
    with session_scope(registry_settings) as s:
        stored = dict(s.execute(select(Job.id, func.min(Grain.model_version)).join(Grain, Grain.job_id == Job.id)
                                .group_by(Job.id)).all())
    assert stored == {jobs_of[n]["id"]: versions[n] for n in (ALPHA, BETA)}
    assert sorted(k[1] for k in generation.MODELS.keys()) == sorted(versions.values())


def test_an_assembly_generates_the_grains_it_lacks_with_its_model(client, registry_settings, models_folder):
    """A catalog of alpha grains: an assembly naming beta counts none of them and asks beta for grains."""
    from services.worker.assembly_job import _prepare

    _, versions = models_folder
    job = client.post("/grains:generate", json={"n": 4, "seed": 1, "steps": 2}).json()
    generation.run_batch(registry_settings, job["id"], 0)
    ids = {}
    for name in (ALPHA, BETA):
        r = client.post("/assemblies", json={"model": name, "container": {"diameter_mm": 0.4, "height_mm": 0.4}})
        assert r.status_code == 202, r.text
        assert r.json()["params"]["model"] == name
        ids[name] = r.json()["id"]
    with session_scope(registry_settings) as s:
        step = _prepare(s, registry_settings, ids[BETA])
    assert step["status"] == "waiting_for_grains", step
    with session_scope(registry_settings) as s:
        made = s.get(Job, step["job_id"])
        assert (made.model_version, made.params["model"]) == (versions[BETA], BETA)
        assert s.get(Assembly, ids[BETA]).generation_job_id == made.id


def test_registry_resolves_the_default_and_refuses_names_outside_the_folder(models_folder):
    folder, _ = models_folder
    registry = ModelRegistry(folder, folder / "missing")  # SANDGEN_MODEL_DIR not a model: no default
    assert registry.default_name() is None and registry.listing()["default"] is None
    with pytest.raises(ValueError, match="no default model: name one of alpha, beta"):
        registry.resolve(None)
    assert registry.resolve(ALPHA) == folder / ALPHA
    registry = ModelRegistry(folder, folder / BETA)
    assert registry.default_name() == BETA
    for name in ("", ".", "..", "../beta", f"{folder}/beta", "not-a-model"):
        with pytest.raises(ValueError, match="unknown model"):
            registry.resolve(name)
    with pytest.raises(ValueError, match="no model at .* none is in"):
        ModelRegistry(folder / "not-a-model", folder / "missing").resolve(None)


def test_fit_record_name_is_the_trainers():
    from sandgen.model import registry
    from sandgen.runtime import report_card
    from services.trainer.fit import FIT_STATE

    assert registry.FIT_RECORD == FIT_STATE
    assert (registry.REPORT_JSON, registry.REPORT_MD, registry.PLOTS) == (report_card.REPORT_JSON, report_card.REPORT_MD,
                                                                          report_card.PLOTS)


def test_with_keyed_reads_the_models_need_a_read_key_and_no_shared_cache_keeps_a_plot(registry_settings):
    from sandgen.catalog.db import session_scope as scope
    from sandgen.security.keystore import create_key

    settings = registry_settings.model_copy(update={"sandgen_require_keys": True, "sandgen_keys_for_reads": True})
    with scope(settings) as s:
        _, token = create_key(s, "reader", ["read"])
    with TestClient(create_app(settings)) as keyed:
        for url in ("/models", f"/models/{ALPHA}", f"/models/{ALPHA}/plots/gradation.png"):
            assert keyed.get(url).status_code == 401, url
        r = keyed.get(f"/models/{ALPHA}/plots/gradation.png", headers={"X-API-Key": token})
        assert r.status_code == 200 and r.headers["cache-control"].startswith("private")
        assert [m["name"] for m in keyed.get("/models", headers={"X-API-Key": token}).json()["models"]] == [ALPHA, BETA]


def test_without_keyed_reads_a_plot_may_be_cached_by_anyone(client):
    r = client.get(f"/models/{ALPHA}/plots/gradation.png")
    assert r.status_code == 200 and r.headers["cache-control"] == "public, max-age=300"
