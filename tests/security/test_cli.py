"""`sandgen keys create|list|revoke` from the outside (the CLI app, a real catalog)."""

import json

import pytest
from typer.testing import CliRunner

from sandgen.catalog.db import engine_for, session_scope
from services.cli.main import app
from sandgen.config import Settings
from sandgen.security.keystore import AuthError, authenticate


@pytest.fixture
def cli(catalog_url, monkeypatch):
    """Run `sandgen ...` on the test catalog; returns (exit code, stdout, stderr)."""
    monkeypatch.setenv("DATABASE_URL", catalog_url)
    monkeypatch.delenv("CELERY_BROKER_URL", raising=False)
    runner = CliRunner()

    def run(*args):
        result = runner.invoke(app, list(args))
        return result.exit_code, result.stdout, result.stderr

    yield run
    engine_for.cache_clear()


def _status(token, scope):
    with session_scope(Settings()) as s:
        try:
            authenticate(s, token, scope)
            return 200
        except AuthError as exc:
            return exc.status


def test_create_list_revoke(cli):
    code, out, _ = cli("keys", "create", "--name", "lab", "--scopes", "generate,assemble", "--rate-limit", "30",
                       "--json")
    assert code == 0
    created = json.loads(out)
    token = created["key"]
    assert created["scopes"] == ["generate", "assemble"] and created["rate_limit_per_minute"] == 30
    assert _status(token, "generate") == 200 and _status(token, "admin") == 403

    code, out, _ = cli("keys", "list", "--json")
    listed = json.loads(out)["keys"]
    assert code == 0 and [k["prefix"] for k in listed] == [created["prefix"]]
    assert token not in out  # the key is printed once, at creation

    code, out, _ = cli("keys", "revoke", created["prefix"], "--json")
    assert code == 0 and json.loads(out)["revoked"] is True
    assert _status(token, "generate") == 403
    code, out, _ = cli("keys", "list", "--active", "--json")
    assert json.loads(out)["keys"] == []


@pytest.mark.parametrize("catalog_url", ["sqlite"], indirect=True)
def test_plain_text_output_shows_the_key_once(cli):
    code, out, _ = cli("keys", "create", "--name", "x", "--scopes", "read")
    assert code == 0 and out.splitlines()[0].startswith("sgk_") and "shown once" in out
    code, out, _ = cli("keys", "list")
    assert code == 0 and "sgk_" not in out and " x " in out


@pytest.mark.parametrize("catalog_url", ["sqlite"], indirect=True)
@pytest.mark.parametrize("args, message", [
    (("keys", "create", "--name", "x", "--scopes", "root"), "unknown scope(s) root"),
    (("keys", "create", "--name", "x", "--scopes", "read", "--max-queued", "0"), "max queued grains must be"),
    (("keys", "revoke", "nosuchkey"), "no API key 'nosuchkey'"),
])
def test_bad_commands_fail_clearly(cli, args, message):
    code, out, err = cli(*args)
    assert code == 2 and message in err and out == ""
