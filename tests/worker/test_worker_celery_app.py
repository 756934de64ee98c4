"""The Celery app: reliable delivery settings, both tasks registered, each on its queue."""

from sandgen.config import Settings
from services.worker.celery_app import make_celery


def test_delivery_settings_and_routes():
    app = make_celery(Settings(celery_broker_url="redis://127.0.0.1:6379/9"))
    conf = app.conf
    assert conf.task_acks_late and conf.task_reject_on_worker_lost
    assert conf.worker_prefetch_multiplier == 1
    assert conf.task_routes["sandgen.generate_batch"] == {"queue": "generation"}
    assert conf.task_routes["sandgen.deposit_assembly"] == {"queue": "deposition"}
    app.loader.import_default_modules()
    assert {"sandgen.generate_batch", "sandgen.deposit_assembly"} <= set(app.tasks)


def test_worker_command_refuses_without_a_broker(monkeypatch):
    from typer.testing import CliRunner

    from services.cli.main import app

    monkeypatch.delenv("CELERY_BROKER_URL", raising=False)
    result = CliRunner().invoke(app, ["worker"])
    assert result.exit_code == 2 and "CELERY_BROKER_URL" in result.output
    monkeypatch.setenv("CELERY_BROKER_URL", "redis://127.0.0.1:6379/9")
    result = CliRunner().invoke(app, ["worker", "--queues", "painting"])
    assert result.exit_code == 2 and "unknown queue" in result.output
