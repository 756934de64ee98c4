"""Fixtures of the worker tests: an empty SQLite catalog whose default model is the tiny model."""

import pytest

from sandgen.catalog.db import engine_for, upgrade
from sandgen.config import Settings


@pytest.fixture
def worker_settings(tmp_path, tiny_model_dir):
    settings = Settings(database_url=None, celery_broker_url=None, sandgen_data_dir=tmp_path,
                        sandgen_model_dir=tiny_model_dir, sandgen_batch_size=8, sandgen_task_retries=1,
                        sandgen_retry_backoff_s=0.0, sandgen_poll_s=0.1)
    upgrade(settings.catalog_url)
    yield settings
    engine_for(settings.catalog_url).dispose()
