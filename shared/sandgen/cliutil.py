"""Small helpers shared by the command modules: JSON output and clear errors."""

from __future__ import annotations

import json
import math
import sys
from typing import Any

import typer


def _clean(value: Any) -> Any:
    """Make numpy scalars, arrays and non-finite floats JSON-safe."""
    if isinstance(value, dict):
        return {str(k): _clean(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_clean(v) for v in value]
    if hasattr(value, "tolist"):
        return _clean(value.tolist())
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def to_json(value: Any) -> str:
    return json.dumps(_clean(value), indent=2, sort_keys=False)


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


def progress_enabled() -> bool:
    return sys.stderr.isatty()
