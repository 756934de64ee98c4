"""Bad requests get a 422 naming the field and the reason, and change nothing."""

import pytest

from sandgen.config import MAX_GENERATE_N


def _error(response, field):
    assert response.status_code == 422, response.text
    details = response.json()["detail"]
    hit = [d for d in details if d["loc"][-1] == field]
    assert hit, details
    return hit[0]["msg"]


@pytest.mark.parametrize("params, field, words", [
    ({"d_min": 0.4, "d_max": 0.2}, "d_min", "greater than d_max"),
    ({"c_min": 0.8, "c_max": 0.2}, "c_min", "greater than c_max"),
    ({"e_min": 0.5, "e_max": 0.1}, "e_min", "greater than e_max"),
    ({"c_max": 1.5}, "c_max", "less than or equal to 1"),
    ({"f_min": -0.1}, "f_min", "greater than or equal to 0"),
    ({"d_min": -1}, "d_min", "greater than or equal to 0"),
    ({"cfe": "0.3:0.6,:0.4"}, "cfe", "three comma-separated"),
    ({"cfe": "0.7:0.2,,"}, "cfe", "greater than c_max"),
    ({"cfe": "0.2:1.3,,"}, "cfe", "[0, 1]"),
    ({"cfe": "x:,,"}, "cfe", "not a number"),
    ({"cfe": "0.2:0.4,,", "c_min": 0.1}, "cfe", "either cfe or c_min"),
    ({"convexity_min": 0.9, "convexity_max": 0.8}, "convexity_min", "greater than convexity_max"),
    ({"convexity_max": 1.2}, "convexity_max", "less than or equal to 1"),
    ({"cfe": "0.2:0.4,,", "convexity_min": 0.95, "convexity_max": 0.9}, "convexity_min", "greater than convexity_max"),
    ({"cursor": "garbage"}, "cursor", "cursor"),
    ({"format": "xml"}, "format", "json"),
    ({"limit": 0}, "limit", "greater than or equal to 1"),
])
def test_bad_filters(client, params, field, words):
    for path in ("/grains", "/stats") if field not in ("cursor", "format", "limit") else ("/grains",):
        assert words in _error(client.get(path, params=params), field)


def test_bad_mesh_format(client, api_catalog):
    gid = client.get("/grains", params={"limit": 1}).json()["items"][0]["id"]
    assert "stl" in _error(client.get(f"/grains/{gid}/mesh", params={"format": "vtk"}), "format")


@pytest.mark.parametrize("body, field, words", [
    ({"n": 0}, "n", "greater than or equal to 1"),
    ({"n": MAX_GENERATE_N + 1}, "n", f"less than or equal to {MAX_GENERATE_N}"),
    ({"n": 10, "model": "no-such-model"}, "model", "unknown model"),
    ({"n": 10, "model": "../etc"}, "model", "unknown model"),
    ({"n": 10, "backend": "tensorflow"}, "backend", "onnx"),
    ({"n": 10, "steps": 0}, "steps", "greater than or equal to 1"),
    ({"n": 10, "sampler": "euler"}, "sampler", "ddim"),
    ({"n": 10, "colour": "red"}, "colour", "Extra inputs"),
])
def test_bad_generation_requests_create_no_job(client, body, field, words):
    from sqlalchemy import func, select

    from sandgen.catalog.models import Job

    before = client.app.state.sessionmaker().execute(select(func.count()).select_from(Job)).scalar_one()
    assert words in _error(client.post("/grains:generate", json=body), field)
    after = client.app.state.sessionmaker().execute(select(func.count()).select_from(Job)).scalar_one()
    assert before == after


def test_unknown_ids_are_404(client):
    assert client.get("/grains/nope").status_code == 404
    assert client.get("/grains/nope/mesh").status_code == 404
    assert client.get("/jobs/nope").status_code == 404


def test_sampler_names_follow_the_model_package():
    from typing import get_args

    from sandgen.model.samplers import SAMPLERS
    from services.api.schemas import SamplerName

    assert set(get_args(SamplerName)) == set(SAMPLERS)
