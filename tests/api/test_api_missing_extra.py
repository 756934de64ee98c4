"""Embedded mode runs jobs on this machine: a request for the torch backend without the torch extra
is refused at once with the pip command to run, and creates no job."""

import pytest
from fastapi.testclient import TestClient
from sqlalchemy import func, select

from sandgen import extras
from sandgen.catalog.db import engine_for, upgrade
from sandgen.catalog.models import Job
from sandgen.config import Settings
from services.api.app import create_app


@pytest.fixture()
def client_without_torch(tmp_path, monkeypatch):
    settings = Settings(database_url=f"sqlite:///{tmp_path / 'catalog.sqlite'}", celery_broker_url=None,
                        sandgen_data_dir=tmp_path, sandgen_embedded_worker=False)  # the shipped model
    upgrade(settings.catalog_url)
    found = extras.find_spec
    monkeypatch.setattr(extras, "find_spec", lambda name: None if name == "torch" else found(name))
    with TestClient(create_app(settings)) as client:
        yield client
    engine_for(settings.catalog_url).dispose()


def _jobs(client) -> int:
    return client.app.state.sessionmaker().execute(select(func.count()).select_from(Job)).scalar_one()


def test_torch_backend_without_the_extra_is_refused(client_without_torch):
    res = client_without_torch.post("/grains:generate", json={"n": 2, "backend": "torch"})
    assert res.status_code == 422 and "pip install 'sandgen[torch]'" in res.text
    assert _jobs(client_without_torch) == 0
    assert client_without_torch.post("/grains:generate", json={"n": 2, "backend": "onnx"}).status_code == 202
    assert _jobs(client_without_torch) == 1
