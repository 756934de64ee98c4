"""`sandgen models`: the models the service serves (its models folder): list, add, remove; and
`sandgen bench model-memory`, what one loaded model costs a worker."""

from __future__ import annotations

import os
import shutil
from pathlib import Path
from typing import Optional

import typer

from services.cli.util import emit, fail

models_app = typer.Typer(help="The models the service serves: the model directories of SANDGEN_MODELS_DIR.",
                         no_args_is_help=True)


def register(app: typer.Typer, bench: typer.Typer) -> None:
    """Add this area's commands to the main app."""
    app.add_typer(models_app, name="models")
    bench.command("model-memory")(bench_model_memory)


def _registry():
    from sandgen.config import Settings
    from sandgen.model.registry import ModelRegistry

    settings = Settings()
    return settings, ModelRegistry.of(settings)


def _resolved(name: str | None):
    """(settings, registry, the directory of model `name`), or exit 2 naming the served models."""
    from sandgen.model.registry import UnknownModel

    settings, registry = _registry()
    try:
        return settings, registry, registry.resolve(name)
    except UnknownModel as exc:
        fail(str(exc))


def _report_text(summary: dict) -> str:
    h = summary["headline"]
    if h is None:
        return "no report card"
    ks = h["worst_ks"]
    c2st = h["c2st"]
    parts = [f"{h['seeds_passed']}/{h['seeds']} seeds pass"]
    if ks:
        parts.append(f"worst KS {ks['statistic']:.3f} ({ks['descriptor']}, bound {ks['bound']:.3f})")
    if c2st:
        parts.append(f"C2ST {c2st['accuracy']:.3f} (bound {c2st['bound']:.3f})")
    return ", ".join(parts)


@models_app.command("list")
def list_cmd(as_json: bool = typer.Option(False, "--json", help="Print one JSON document (as GET /models).")) -> None:
    """The served models: name, version, sand, training grains, conditional, default sampler, report card."""
    settings, registry = _registry()
    listing = registry.listing()
    lines = [f"models folder {settings.models_dir}"]
    for m in listing["models"]:
        mark = "*" if m["default"] else " "
        kind = "conditional" if m["conditional"] else "unconditional"
        lines.append(f"{mark} {m['name']}: {m['version']}, sand {m['sand']}, {m['grains']} grains, {kind}, "
                     f"{m['default_sampler']}; {_report_text(m)}")
    if not listing["models"]:
        lines.append("no models")
    emit(listing, as_json, "\n".join(lines))


@models_app.command("add")
def add_cmd(
    src: Path = typer.Argument(..., help="A complete model directory (what `sandgen fit` or `sandgen export` made)."),
    name: str = typer.Option(..., "--name", help="The model's name in the folder (letters, digits, . _ -)."),
    link: bool = typer.Option(False, "--link", help="Link to the directory instead of copying it."),
    as_json: bool = typer.Option(False, "--json", help="Print one JSON document."),
) -> None:
    """Copy (or link) a model directory into the models folder under NAME, after checking that it is complete."""
    from sandgen.model.registry import valid_name
    from sandgen.runtime.sampler import ModelError, read_model_card

    settings, registry = _registry()
    if not valid_name(name):
        fail(f"invalid model name {name!r}: letters, digits, '.', '_' and '-', starting with a letter or digit")
    src = src.resolve()
    try:
        card = read_model_card(src, "onnx")  # every file the service's backend reads is there
    except (FileNotFoundError, ModelError) as exc:
        fail(f"{src} is not a complete model: {exc}")
    if name in registry.names():
        fail(f"a model named {name!r} is already served ({registry.resolve(name)}): remove it first")
    folder = settings.models_dir
    target = folder / name
    if target.exists() or target.is_symlink():
        fail(f"{target} exists already")
    folder.mkdir(parents=True, exist_ok=True)
    if link:
        target.symlink_to(src, target_is_directory=True)
    else:
        tmp = folder / f".{name}.adding"
        shutil.rmtree(tmp, ignore_errors=True)
        shutil.copytree(src, tmp, symlinks=False, ignore=shutil.ignore_patterns("checkpoints", "*.tmp"))
        os.replace(tmp, target)  # seen by the service whole or not at all
    out = registry.summary(name) | {"path": str(target), "linked": link}
    emit(out, as_json, f"added {name} ({card.get('version')}) to {folder}" + (f", a link to {src}" if link else ""))


@models_app.command("remove")
def remove_cmd(
    name: str = typer.Argument(..., help="The model's name."),
    force: bool = typer.Option(False, "--force", help="Remove the default model too."),
    as_json: bool = typer.Option(False, "--json", help="Print one JSON document."),
) -> None:
    """Remove a model from the models folder. Its grains stay in the catalog with their model_version."""
    settings, registry, path = _resolved(name)
    summary = registry.summary(name)
    if summary["default"] and not force:
        fail(f"{name} is the default model (SANDGEN_MODEL_DIR): give --force to remove it anyway (the service then "
             "has no default model until SANDGEN_MODEL_DIR names one)")
    if path.parent.resolve() != settings.models_dir.resolve():
        fail(f"{path} lies outside the models folder {settings.models_dir}: it is the default model "
             "(SANDGEN_MODEL_DIR), not one to remove from the folder")
    if path.is_symlink():
        path.unlink()  # the linked directory itself is left alone
    else:
        tmp = path.with_name(f".{name}.removing")
        os.replace(path, tmp)  # gone from the registry at once
        shutil.rmtree(tmp)
    out = {"removed": name, "path": str(path), "version": summary["version"]}
    emit(out, as_json, f"removed {name} from {settings.models_dir}; its grains ({summary['version']}) stay in the catalog")


def bench_model_memory(
    name: Optional[str] = typer.Argument(None, help="The model (default: the default model)."),
    copies: int = typer.Option(4, min=1, max=32, help="Models kept loaded at once (copies of this one)."),
    n: int = typer.Option(128, min=1, help="Grains sampled from each (a batch)."),
    threads: int = typer.Option(1, min=1, help="Compute threads (a worker's SANDGEN_THREADS)."),
    budget_mb: float = typer.Option(1024.0, help="Worker memory to fit models in, MB."),
    as_json: bool = typer.Option(False, "--json", help="Print one JSON document."),
) -> None:
    """Resident memory a loaded model takes in a worker process (onnx backend), and how many fit a budget."""
    from services.bench.model_memory import model_memory

    settings, _, path = _resolved(name)
    result = model_memory(path, copies=copies, n=n, threads=threads, budget_mb=budget_mb)
    steps = ", ".join(f"{s['sampled_mb']:.0f}" for s in result["steps"])
    emit(result, as_json, f"{path.name} ({result['version']}), onnx, {threads} thread(s): worker RSS "
                          f"{result['base_mb']:.0f} MB before any model, then {steps} MB after each of {copies} loads "
                          f"and batches of {n}; the first model {result['first_model_mb']:.0f} MB, each more "
                          f"{result['per_model_mb']:.0f} MB: {result['models_in_budget']} models fit in "
                          f"{budget_mb:.0f} MB (SANDGEN_MODEL_CACHE is {settings.sandgen_model_cache})")
