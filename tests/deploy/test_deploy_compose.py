"""docker-compose.yml and the Dockerfile, checked without Docker: every service's command must name
a module, script or sandgen command that exists, with health checks, volumes and wiring in place."""

import importlib.util
import shlex
from pathlib import Path

import pytest
import typer
import yaml

from services.cli.main import app as sandgen_app
from sandgen.config import Settings

ROOT = Path(__file__).resolve().parents[2]
COMPOSE = yaml.safe_load((ROOT / "docker-compose.yml").read_text())
SERVICES = COMPOSE["services"]
OURS = [name for name, svc in SERVICES.items() if svc.get("build") or str(svc.get("image", "")).startswith("sandgen")]


def _commands(svc) -> list[list[str]]:
    """The command of a service as a list of argument vectors (a `sh -c` chain split at &&)."""
    cmd = svc["command"]
    argv = shlex.split(cmd) if isinstance(cmd, str) else list(cmd)
    if argv[:2] == ["sh", "-c"]:
        return [shlex.split(part) for part in argv[2].split("&&")]
    return [argv]


def _check_sandgen(argv: list[str]) -> None:
    """`sandgen a b --opt ...`: the (sub)command exists and every --option is one it accepts."""
    cmd = typer.main.get_command(sandgen_app)
    args = argv[1:]
    while hasattr(cmd, "commands") and not (args and args[0] == "--help"):
        assert args and args[0] in cmd.commands, f"no sandgen command {' '.join(argv[:2])!r}"
        cmd, args = cmd.commands[args[0]], args[1:]
    known = {opt for p in cmd.params for opt in getattr(p, "opts", [])} | {"--help"}
    for a in args:
        if a.startswith("--"):
            assert a.split("=")[0] in known, f"{' '.join(argv)}: {a} is not an option of this command"


def _check(argv: list[str]) -> None:
    exe = argv[0]
    if exe == "sandgen":
        _check_sandgen(argv)
    elif exe == "alembic":
        assert (ROOT / "alembic.ini").is_file() and (ROOT / "migrations/env.py").is_file()
    elif exe == "celery":
        module = argv[argv.index("-A") + 1]
        assert importlib.util.find_spec(module) is not None, module
    elif exe == "python":
        assert argv[1] == "-m" and importlib.util.find_spec(argv[2]) is not None, argv
    else:
        raise AssertionError(f"unexpected executable {exe!r} in {argv}")


def test_expected_services():
    assert {"postgres", "redis", "api", "worker", "deposition-worker", "flower", "trainer"} <= set(SERVICES)
    assert SERVICES["trainer"]["profiles"] == ["train"]


@pytest.mark.parametrize("name", OURS)
def test_our_commands_exist(name):
    for argv in _commands(SERVICES[name]):
        _check(argv)


@pytest.mark.parametrize("name", list(SERVICES))
def test_every_service_has_a_health_check(name):
    if name == "migrate":  # one-shot: its exit status is its health
        assert SERVICES[name]["restart"] == "no"
        return
    test = SERVICES[name]["healthcheck"]["test"]
    assert test and test[0] in ("CMD", "CMD-SHELL")
    if test[0] == "CMD" and test[1] == "sandgen":
        _check(test[1:])
    if "celery" in " ".join(test):
        assert "services.worker.celery_app" in " ".join(test)


def test_workers_serve_their_queues():
    s = Settings()
    queue = {name: _commands(SERVICES[name])[0] for name in ("worker", "deposition-worker")}
    assert queue["worker"][queue["worker"].index("--queues") + 1] == s.sandgen_generation_queue
    assert queue["deposition-worker"][queue["deposition-worker"].index("--queues") + 1] == s.sandgen_deposition_queue


def test_wiring_dependencies_and_volumes():
    names = set(SERVICES)
    declared = set(COMPOSE["volumes"])
    for name, svc in SERVICES.items():
        deps = svc.get("depends_on", {})
        assert set(deps) <= names, (name, deps)
        for vol in svc.get("volumes", []):
            source = vol.split(":")[0]
            assert source in declared or source.startswith((".", "/")), (name, vol)
    for name in OURS:
        env = SERVICES[name]["environment"]
        assert "@postgres:5432/" in env["DATABASE_URL"] and env["CELERY_BROKER_URL"].startswith("redis://redis:6379")
    assert "redis://redis:6379" in " ".join(SERVICES["flower"]["command"])
    assert SERVICES["api"]["depends_on"]["migrate"]["condition"] == "service_completed_successfully"
    for stateful in ("postgres", "redis"):
        assert SERVICES[stateful]["volumes"], stateful


def test_dockerfile_runs_the_api_and_installs_the_built_wheel():
    text = (ROOT / "Dockerfile").read_text()
    assert 'CMD ["sandgen", "serve"' in text
    assert "-c constraints.txt" in text and "clients/python" in text
    assert (ROOT / "constraints.txt").is_file()
    assert "python -m build" in text and "pip install --no-deps /tmp/dist/sandgen-*.whl" in text
    build_stage, image = text.split("\nFROM ")[1:]
    assert "COPY . ." in build_stage and "COPY . ." not in image and "pip install -e" not in text  # no checkout in the image
    extras = [e for e in ("torch", "service", "deposition") if f"'{e}'" in text]
    assert extras == ["torch", "service", "deposition"]
