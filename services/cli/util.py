"""Small helpers shared by the command modules: JSON output and clear errors."""

from __future__ import annotations

import sys
from typing import Any

import typer

from sandgen.jsonio import to_json


def emit(value: Any, as_json: bool, text: str | None = None) -> None:
    """Print one JSON document with --json, otherwise the human text (or the JSON)."""
    if as_json or text is None:
        typer.echo(to_json(value))
    else:
        typer.echo(text)


def fail(message: str, code: int = 2) -> None:
    """Stop the command with a clear message on stderr."""
    typer.echo(f"error: {message}", err=True)
    raise typer.Exit(code)


def need(extra: str, feature: str) -> None:
    """Stop with the pip command to run when `feature` needs an extra that is not installed."""
    from sandgen.extras import MissingExtra, require

    try:
        require(extra, feature)
    except MissingExtra as exc:
        fail(str(exc))


def progress_enabled() -> bool:
    return sys.stderr.isatty()
