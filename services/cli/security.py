"""`sandgen keys create|list|revoke` and `sandgen bench reliability` (reliability and security area)."""

from __future__ import annotations

from pathlib import Path
from typing import Optional

import typer

from sandgen.jsonio import to_json
from services.cli.util import emit, fail


def _session():
    """A committed-on-success session on the configured catalog, its schema brought to head first."""
    from sandgen.catalog.db import session_scope, upgrade
    from sandgen.config import Settings

    settings = Settings()
    upgrade(settings.catalog_url)
    return session_scope(settings)


def keys_create(
    name: str = typer.Option(..., "--name", help="Label of the key (who or what uses it)."),
    scopes: str = typer.Option(..., "--scopes", help="Comma-separated: generate, assemble, read, admin."),
    rate_limit: Optional[int] = typer.Option(None, "--rate-limit", help="Requests per minute (default: the setting)."),
    max_queued: Optional[int] = typer.Option(None, "--max-queued", help="Grains queued at once (default: the setting)."),
    as_json: bool = typer.Option(False, "--json", help="Print one JSON document."),
) -> None:
    """Create an API key and print it once (only its salted hash is stored)."""
    from sandgen.security.keystore import create_key, key_summary

    try:
        with _session() as session:
            row, token = create_key(session, name, scopes, rate_limit, max_queued)
            info = {**key_summary(row), "key": token}
    except ValueError as exc:
        fail(str(exc))
    emit(info, as_json, f"{token}\n(key '{info['name']}', id {info['id']}, scopes {','.join(info['scopes'])}; "
                        "shown once: store it now)")


def keys_list(
    all_keys: bool = typer.Option(True, "--all/--active", help="Include revoked keys (default) or not."),
    as_json: bool = typer.Option(False, "--json", help="Print one JSON document."),
) -> None:
    """List API keys (names, prefixes, scopes, limits, dates; never the keys)."""
    from sandgen.security.keystore import key_summary, list_keys

    with _session() as session:
        rows = [key_summary(r) for r in list_keys(session, include_revoked=all_keys)]
    lines = [f"{r['prefix']}  {r['id']}  {r['name']}  {','.join(r['scopes'])}"
             f"{'  REVOKED ' + r['revoked_at'] if r['revoked'] else ''}" for r in rows]
    emit({"keys": rows}, as_json, "\n".join(lines) if lines else "no API keys")


def keys_revoke(
    ident: str = typer.Argument(..., help="Id or prefix of the key."),
    as_json: bool = typer.Option(False, "--json", help="Print one JSON document."),
) -> None:
    """Revoke an API key: from now on it gets 403."""
    from sandgen.security.keystore import key_summary, revoke_key

    try:
        with _session() as session:
            info = key_summary(revoke_key(session, ident))
    except LookupError as exc:
        fail(str(exc.args[0]))
    emit(info, as_json, f"revoked {info['prefix']} ({info['name']}) at {info['revoked_at']}")


def bench_reliability(
    records: Optional[Path] = typer.Option(None, "--records", help="Folder of test records (default out/reliability)."),
    out: Optional[Path] = typer.Option(None, "--out", help="Write the report here as JSON too."),
    as_json: bool = typer.Option(False, "--json", help="Print one JSON document."),
) -> None:
    """Judge and sum the fault-injection, schemathesis, bad-input and test records of the last test run
    (exit 1 when anything failed)."""
    from sandgen.testing.reliability import read_records, records_dir, summarise

    folder = records or records_dir()
    if not folder.is_dir():
        fail(f"no records in {folder}: run `make faults` (or pytest tests/security tests/fuzz tests/faults) first")
    report = {**summarise(read_records(folder)), "records": str(folder)}
    if out is not None:
        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_text(to_json(report) + "\n", encoding="utf-8")
    f, g, s, b, t = (report[k] for k in ("faults", "grains", "schemathesis", "bad_inputs", "tests"))
    emit(report, as_json,
         f"faults injected {f['injected']}, survived {f['survived']}; grains expected {g['expected']}, "
         f"lost {g['lost']}, duplicated {g['duplicated']}; schemathesis cases {s['cases']} "
         f"({s['failures']} failures); bad inputs tried {b['tried']}, refused {b['refused']}; "
         f"tests run {t['run']}, failed {t['failed']}" + "".join(f"\nFAILED {n}" for n in t["failed_names"]))
    if not report["ok"]:
        raise typer.Exit(1)


def register(app: typer.Typer, bench: typer.Typer) -> None:
    """Add `keys` and `bench reliability`."""
    keys = typer.Typer(help="API keys of the service: create, list, revoke.", no_args_is_help=True)
    keys.command("create")(keys_create)
    keys.command("list")(keys_list)
    keys.command("revoke")(keys_revoke)
    app.add_typer(keys, name="keys")
    bench.command("reliability")(bench_reliability)
