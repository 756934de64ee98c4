"""`sandgen keys create|list|revoke` and `sandgen bench reliability|auth-flood|cost` (reliability and
security area)."""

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
    max_queued: Optional[int] = typer.Option(None, "--max-queued", help="Work units queued at once: 1 a grain, up to 60 a grain in a box (default: the setting)."),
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
    from sandgen.testing.reliability import records_dir
    from services.bench.reliability import read_records, summarise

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


def bench_auth_flood(
    seconds: float = typer.Option(60.0, "--seconds", help="Length of each run."),
    flood: int = typer.Option(1000, "--flood-per-minute", help="Wrong requests a minute."),
    victim_rate: float = typer.Option(1.0, "--victim-per-second", help="Requests a second of the valid key."),
    modes: str = typer.Option("in-process,redis", "--modes", help="Where limits are counted, comma-separated."),
    as_json: bool = typer.Option(False, "--json", help="Print one JSON document."),
) -> None:
    """A valid key's latency and 429s while wrong keys flood the API (its prefix, unknown keys, no key,
    from many addresses and its own), and the in-process limiter's check cost at 100,000 windows."""
    from services.bench.auth_flood import run_auth_flood

    try:
        report = run_auth_flood(seconds, flood, victim_rate, tuple(m.strip() for m in modes.split(",") if m.strip()))
    except ValueError as exc:
        fail(str(exc))
    lines = [f"{r['limits_counted']}: flood {r['flood']['per_minute']:g}/min; victim {r['victim']['requests']} requests, "
             f"{r['victim']['served']} served, {r['victim']['refused_429']} x 429, p95 {r['victim']['p95_ms']} ms"
             for r in report["runs"]]
    lim = report["limiter"]
    lines.append(f"limiter at {lim['buckets']} windows: {lim['known_bucket_us']} us a check, "
                 f"{lim['new_bucket_us']} us for a new window")
    emit(report, as_json, "\n".join(lines))


def bench_cost(
    n_plain: int = typer.Option(64, "--n-plain", help="Grains of the request without a box."),
    n_narrow: int = typer.Option(4, "--n-narrow", help="Grains of the request with the narrowest box."),
    as_json: bool = typer.Option(False, "--json", help="Print one JSON document."),
) -> None:
    """Worker CPU per grain sampled with no box and with the narrowest box the API accepts, and the
    CPU hours one key can cause in an hour with each (its hourly budget plus its queued-work cap)."""
    from services.bench.cost import run_cost_bench

    report = run_cost_bench(n_plain, n_narrow)
    h = report["per_key_hour"]
    emit(report, as_json,
         f"CPU s per grain sampled: no box {report['plain']['cpu_s_per_sampled']}, narrowest box "
         f"{report['narrowest']['cpu_s_per_sampled']} (ratio {report['cpu_per_sampled_ratio']}); one key in an "
         f"hour: {h['plain']['cpu_hours']} CPU h with no box, {h['narrowest']['cpu_hours']} with the narrowest "
         f"(ratio {report['ratio']})")


def register(app: typer.Typer, bench: typer.Typer) -> None:
    """Add `keys`, `bench reliability`, `bench auth-flood` and `bench cost`."""
    keys = typer.Typer(help="API keys of the service: create, list, revoke.", no_args_is_help=True)
    keys.command("create")(keys_create)
    keys.command("list")(keys_list)
    keys.command("revoke")(keys_revoke)
    app.add_typer(keys, name="keys")
    bench.command("reliability")(bench_reliability)
    bench.command("auth-flood")(bench_auth_flood)
    bench.command("cost")(bench_cost)
