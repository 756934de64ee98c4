"""The models a service serves: every model directory of one models folder, by name.

A model is a sub-folder of the models folder (SANDGEN_MODELS_DIR) that holds a card (model.json); its
name is the folder's name. The default model is SANDGEN_MODEL_DIR's when that is a model (even when it
lies outside the models folder, and over a sub-folder of the same name); when it is not, there is no
default model (a request must name one, and one that names none is told so), never another model. A
model made by `sandgen fit` also holds fit.json and its report card (report.json, report.md, plots/).

Reading the registry reads cards and report files only: no runtime, no torch, no onnxruntime.
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass
from pathlib import Path

from sandgen.model.card import CARD

#: The record `sandgen fit` keeps in a model directory (services.trainer.fit.FIT_STATE).
FIT_RECORD = "fit.json"
REPORT_JSON = "report.json"  # sandgen.runtime.report_card's files
REPORT_MD = "report.md"
PLOTS = "plots"
PLOT_SUFFIX = ".png"
#: A model name: what a request's `model` may say and `sandgen models add --name` may give.
NAME_PATTERN = re.compile(r"[A-Za-z0-9][A-Za-z0-9._-]{0,127}")


class UnknownModel(ValueError):
    """A model name the registry does not serve (or no model at all); `known` lists the names it serves."""

    def __init__(self, message: str, known: list[str]):
        super().__init__(message)
        self.known = known


def valid_name(name: str) -> bool:
    return bool(NAME_PATTERN.fullmatch(name or ""))


def _json(path: Path) -> dict | None:
    try:
        value = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError):
        return None
    return value if isinstance(value, dict) else None


class ModelRegistry:
    """The models of `models_dir`, with `default_dir` (SANDGEN_MODEL_DIR) as the default when it is a model.

    Every call looks at the folder again, so a model added or removed is seen at once.
    """

    def __init__(self, models_dir: str | Path, default_dir: str | Path | None = None):
        self.models_dir = Path(models_dir)
        self.default_dir = Path(default_dir) if default_dir is not None else None

    @classmethod
    def of(cls, settings) -> "ModelRegistry":
        """The registry of a sandgen.config.Settings (its models_dir and sandgen_model_dir)."""
        return cls(settings.models_dir, settings.sandgen_model_dir)

    def _default_entry(self) -> tuple[str, Path] | None:
        d = self.default_dir
        if d is not None and d.name and (d / CARD).is_file():
            return d.name, d
        return None

    def models(self) -> dict[str, Path]:
        """Name -> model directory of every served model, sorted by name."""
        found = {}
        try:
            children = list(self.models_dir.iterdir())
        except OSError:
            children = []
        for child in children:
            if valid_name(child.name) and (child / CARD).is_file():
                found[child.name] = child
        default = self._default_entry()
        if default is not None:
            found[default[0]] = default[1]
        return dict(sorted(found.items()))

    def names(self) -> list[str]:
        return list(self.models())

    def default_name(self) -> str | None:
        """SANDGEN_MODEL_DIR's name when it is a model, else None."""
        default = self._default_entry()
        return default[0] if default is not None else None

    def resolve(self, name: str | None) -> Path:
        """The directory of model `name` (None: the default model).

        Raises
        ------
        UnknownModel (a ValueError) naming the served models, when there is no model of that name.
        """
        models = self.models()
        known = list(models)
        if name is None:
            default = self.default_name()
            if default is None:
                served = f"name one of {', '.join(known)}" if known else f"none is in {self.models_dir}"
                raise UnknownModel(f"no model at {self.default_dir} (set SANDGEN_MODEL_DIR), so there is no "
                                   f"default model: {served}", known)
            return models[default]
        if name not in models:
            served = f"the served models are {', '.join(known)}" if known else "no model is served"
            raise UnknownModel(f"unknown model {name!r}: {served}", known)
        return models[name]

    def summary(self, name: str) -> dict:
        """One model as `GET /models` lists it (UnknownModel when there is none of that name)."""
        return model_summary(name, self.resolve(name), name == self.default_name())

    def listing(self) -> dict:
        """{"default": name or None, "models": [summary, ...]} (what `GET /models` answers)."""
        default = self.default_name()
        return {"default": default,
                "models": [model_summary(n, p, n == default) for n, p in self.models().items()]}

    def detail(self, name: str, plot_url=None) -> dict:
        """One model with its card, whole report (report.json, report.md) and plots (name -> URL).

        plot_url(name, file) -> str builds each plot's URL (default: /models/NAME/plots/FILE).
        """
        path = self.resolve(name)
        out = model_summary(name, path, name == self.default_name())
        url = plot_url or (lambda model, file: f"/models/{model}/plots/{file}")
        md = path / REPORT_MD
        try:
            report_md = md.read_text(encoding="utf-8") if md.is_file() else None
        except (OSError, UnicodeDecodeError):
            report_md = None
        return out | {"card": _json(path / CARD) or {}, "report": _json(path / REPORT_JSON),
                      "report_md": report_md,
                      "plots": {Path(f).stem: url(name, f) for f in plot_files(path)}}

    def plot(self, name: str, file: str) -> Path | None:
        """The file of one plot of model `name`, or None when its plots/ folder holds no such PNG
        (UnknownModel for an unknown model). Only names listed in that folder are answered, never a path."""
        path = self.resolve(name)
        return path / PLOTS / file if file in plot_files(path) else None


def plot_files(model_dir: Path) -> list[str]:
    """Names of the PNG files directly in a model's plots/ folder (sorted; links and sub-folders left out)."""
    folder = Path(model_dir) / PLOTS
    try:
        return sorted(p.name for p in folder.iterdir()
                      if p.suffix == PLOT_SUFFIX and p.is_file() and not p.is_symlink())
    except OSError:
        return []


def headline(report: dict | None) -> dict | None:
    """The report card's headline figures, None without a report.

    {"passed", "seeds_passed", "seeds", "per_seed": [{"seed", "passed", "failing", "c2st_accuracy"}],
     "worst_ks": {"descriptor", "statistic", "bound", "seed"}, "c2st": {"accuracy", "bound", "passed",
     "seed"} (the seed of the highest accuracy), "decoder_passed", "n_generated", "n_reference",
     "sampler", "steps"}; a figure the report lacks is None.
    """
    if not report:
        return None
    seeds = [s for s in report.get("seeds") or [] if isinstance(s, dict)]
    per_seed, worst_ks, c2st = [], None, None
    for s in seeds:
        checks = s.get("checks") or {}
        test = checks.get("c2st") or {}
        per_seed.append({"seed": s.get("seed"), "passed": checks.get("passed"), "failing": checks.get("failing", []),
                         "c2st_accuracy": test.get("accuracy")})
        for descriptor, ks in (checks.get("ks") or {}).items():
            if worst_ks is None or ks.get("statistic", 0) > worst_ks["statistic"]:
                worst_ks = {"descriptor": descriptor, "statistic": ks.get("statistic", 0), "bound": ks.get("bound"),
                            "seed": s.get("seed")}
        if test.get("accuracy") is not None and (c2st is None or test["accuracy"] > c2st["accuracy"]):
            c2st = {"accuracy": test["accuracy"], "bound": test.get("bound"), "seed": s.get("seed")}
    if c2st is not None:
        c2st["passed"] = all((s.get("checks") or {}).get("c2st", {}).get("passed", False) for s in seeds)
    passed_seeds = sum(1 for p in per_seed if p["passed"])
    return {"passed": report.get("passed"), "seeds_passed": passed_seeds, "seeds": len(per_seed), "per_seed": per_seed,
            "worst_ks": worst_ks, "c2st": c2st, "decoder_passed": (report.get("decoder") or {}).get("passed"),
            "n_generated": report.get("n"), "n_reference": report.get("n_reference"),
            "sampler": report.get("sampler"), "steps": report.get("steps")}


def _source_name(source: str | None) -> str | None:
    if not source:
        return None
    p = Path(str(source).rstrip("/"))
    return p.name[: -len(p.suffix)] if p.suffix.lower() == ".zip" else p.name


def model_summary(name: str, model_dir: Path, is_default: bool = False) -> dict:
    """One model as `GET /models` lists it: name, version, sand, source, grains, conditional,
    default_sampler, default, headline (the report card's figures, None without one), has_report.

    sand is the card's `sand` when it has one, else the name of the folder (or zip) it was fitted
    from; source is that folder as `sandgen fit` recorded it (fit.json), else the card's training data.
    """
    card = _json(model_dir / CARD) or {}
    fit = _json(model_dir / FIT_RECORD) or {}
    report = _json(model_dir / REPORT_JSON)
    training = card.get("training") or {}
    source = (fit.get("settings") or {}).get("source") or training.get("data")
    grains = training.get("grains")
    if grains is None:
        grains = ((fit.get("done") or {}).get("import") or {}).get("grains")
    if grains is None and report:
        grains = report.get("n_reference")
    sampling = card.get("sampling") or {}
    return {"name": name, "version": card.get("version"), "sand": card.get("sand") or _source_name(source),
            "source": source, "grains": grains, "conditional": bool(card.get("condition")),
            "default_sampler": sampling.get("default_sampler", "ddim"), "default": is_default,
            "headline": headline(report), "has_report": report is not None}
