"""An assembly's deficit with the tiny conditional model: a targeted generation job (match fraction 1),
unreachable ranges refused up front, and what a failed deficit job leaves the assembly (SQLite
catalog, the worker's own functions, a real pour; no mocks)."""

import math

import pytest
from fastapi.testclient import TestClient

from sandgen.assembly import deficit
from sandgen.assembly.catalog_source import container_from_params, filters_from_params, grain_filter
from sandgen.catalog import jobs
from sandgen.catalog.db import engine_for, session_scope, upgrade
from sandgen.catalog.models import Assembly, Job
from sandgen.catalog.queries import GrainFilter
from sandgen.config import Settings
from sandgen.geometry.metrics import grain_metrics
from sandgen.testing.catalog import seed_catalog
from services.api.app import create_app
from services.worker import generation
from services.worker.assembly_job import plan_deficit, run_assembly

POUR_CONTAINER = {"diameter_mm": 1.0, "height_mm": 0.6}
SMALL_CONTAINER = {"diameter_mm": 0.2, "height_mm": 0.2}  # a deficit of a few grains


def _settings(tmp_path, model_dir) -> Settings:
    (tmp_path / "data").mkdir()
    settings = Settings(sandgen_data_dir=tmp_path / "data", sandgen_model_dir=model_dir, sandgen_embedded_worker=False,
                        sandgen_require_keys=False, database_url=None, celery_broker_url=None)
    upgrade(settings.catalog_url)
    return settings


@pytest.fixture
def conditional(tmp_path, tiny_model_dir):
    """(client, settings) over an empty catalog whose default model is the tiny conditional model."""
    settings = _settings(tmp_path, tiny_model_dir)
    with TestClient(create_app(settings)) as client:
        yield client, settings
    engine_for(settings.catalog_url).dispose()


def _add_grains(settings, meshes) -> None:
    seed_catalog(settings, [jobs.GrainRecord(i, v, f, grain_metrics(v, f)) for i, (v, f) in enumerate(meshes)])


def _narrow_shape(box: GrainFilter) -> dict:
    """The assembly shape ranges of a narrow box (C, F, E within 0.002 of one training grain's)."""
    return {axis.upper(): [getattr(box, f"{axis}_min"), getattr(box, f"{axis}_max")] for axis in "cfe"}


def _job(settings, assembly_id) -> Job:
    with session_scope(settings) as s:
        job = s.get(Job, s.get(Assembly, assembly_id).generation_job_id)
        s.expunge(job)
        return job


def test_the_deficit_job_of_a_conditional_model_is_targeted_at_the_ranges(conditional, tiny_boxes,
                                                                         unconditional_tiny_model_dir):
    """Narrow ranges are accepted and never judged rare: every grain the job stores matches (fraction 1),
    so it asks for the deficit times the margin. An unconditional model's plan stays an estimate."""
    client, settings = conditional
    body = {"container": SMALL_CONTAINER, "size": {"d_min": 0.1, "d_max": 0.3}, "shape": _narrow_shape(tiny_boxes["narrow"])}
    r = client.post("/assemblies", json=body)
    assert r.status_code == 202, r.text
    filters = filters_from_params(r.json()["params"])
    with session_scope(settings) as s:
        plan = plan_deficit(s, settings, filters, container_from_params(r.json()["params"]))
    assert (plan.basis, plan.fraction, plan.box) == ("targeted", 1.0, grain_filter(filters).as_params())
    assert plan.n_generate == math.ceil(deficit.MARGIN * plan.deficit) and not plan.impossible
    assert run_assembly(r.json()["id"], settings) == "waiting_for_grains"
    job = _job(settings, r.json()["id"])
    assert job.params["box"] == plan.box and job.n_requested == plan.n_generate
    unconditional = Settings(**{**settings.model_dump(), "sandgen_model_dir": unconditional_tiny_model_dir})
    with session_scope(settings) as s:  # the same ranges with an unconditional model: estimated, untargeted
        plan = plan_deficit(s, unconditional, filters, container_from_params(r.json()["params"]))
    assert plan.basis != "targeted" and plan.box is None


def test_ranges_without_training_grains_are_refused_up_front(conditional):
    client, settings = conditional
    r = client.post("/assemblies", json={"size": {"d_min": 5.0, "d_max": 6.0}})
    assert r.status_code == 422
    error = r.json()["detail"][0]
    assert "no training grain of the model lies in this box" in error["msg"] and "D_mm" in error["ctx"]["ranges"]
    with session_scope(settings) as s:
        assert s.query(Assembly).count() == 0


def test_a_deficit_job_at_its_attempt_cap_fails_the_assembly_with_its_yield(conditional, tiny_boxes):
    client, settings = conditional
    body = {"container": SMALL_CONTAINER, "shape": _narrow_shape(tiny_boxes["narrow"])}
    aid = client.post("/assemblies", json=body).json()["id"]
    assert run_assembly(aid, settings) == "waiting_for_grains"
    job = _job(settings, aid)
    assert generation.run_batch(settings, job.id, 0) == 0
    assert _job(settings, aid).status == "failed"
    assert run_assembly(aid, settings) == "failed"
    error = client.get(f"/assemblies/{aid}").json()["error"]
    assert f"generation job {job.id} failed: batch 0: attempt cap reached: 0 of {job.n_requested} grains" in error
    assert "0 catalog grains match the filters, about" in error


def test_an_assembly_pours_what_a_failed_deficit_job_left_when_it_is_enough(conditional, make_grains):
    client, settings = conditional
    _add_grains(settings, make_grains(5, 0.3, seed=1))
    aid = client.post("/assemblies", json={"container": POUR_CONTAINER, "seed": 2,
                                           "size": {"d_min": 0.2, "d_max": 0.4}}).json()["id"]
    assert run_assembly(aid, settings) == "waiting_for_grains"
    job = _job(settings, aid)
    assert job.params["box"] == {"d_min": 0.2, "d_max": 0.4}
    _add_grains(settings, make_grains(65, 0.3, seed=2))  # what its batches stored before one reached its cap
    with session_scope(settings) as s:
        jobs.mark_job_failed(s, job.id, "attempt cap reached: 60 of 64 grains inside the box")
    assert run_assembly(aid, settings) == "done"
    assert client.get(f"/assemblies/{aid}").json()["metrics"]["grains"] >= 10
