"""A model's report card: the fidelity acceptance on seeds its fit did not use, the classifier
two-sample test, and plots of its grains against its training grains.

    MODEL/report.json   the fidelity report (services.bench.fidelity: per seed KS, size gaps, out of range, C2ST; decoder)
    MODEL/report.md     the same as tables, with the plots
    MODEL/plots/        gradation.png, ternary.png, descriptors.png (generated against training grains)
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

REPORT_JSON = "report.json"
REPORT_MD = "report.md"
PLOTS = "plots"
#: The descriptors whose histograms the card draws, generated against training grains.
HISTOGRAM_KEYS = ("D", "C", "F", "E", "convexity", "sphericity", "flatness", "elongation", "V/D^3")


def _column(rows: list[dict], key: str) -> np.ndarray:
    if key == "V/D^3":
        return np.array([float(r["volume"]) / float(r["D"]) ** 3 for r in rows])
    return np.array([float(r[key]) for r in rows])


def descriptor_histograms(path: Path, gen_rows: list[dict], ref_rows: list[dict]) -> str:
    """descriptors.png: a histogram per descriptor (HISTOGRAM_KEYS), generated over training grains."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(3, 3, figsize=(10, 8))
    for ax, key in zip(axes.ravel(), HISTOGRAM_KEYS):
        r, g = _column(ref_rows, key), _column(gen_rows, key)
        bins = np.linspace(min(r.min(), g.min()), max(r.max(), g.max()), 40)
        ax.hist(r, bins=bins, density=True, alpha=0.5, label=f"training ({len(r)})")
        ax.hist(g, bins=bins, density=True, histtype="step", lw=1.5, label=f"generated ({len(g)})")
        ax.set_title(key)
    axes[0, 0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return str(path)


def c2st_table(report: dict) -> str:
    """The two-sample test per seed: accuracy, its bound, the permutation null, the features that differ most."""
    lines = ["| seed | accuracy | 99.9 % bound | null mean (sd), permutations | p | largest feature gaps (sd) |",
             "|---|---|---|---|---|---|"]
    for s in report["seeds"]:
        c = s["checks"]["c2st"]
        null = c["null"]
        spread = f"{null['mean']:.3f} ({null['std']:.3f}), {null['permutations']}" if null.get("std") is not None else "-"
        top = ", ".join(f"{name} {gap:.2f}" for name, gap in c["top_features"][:3])
        lines.append(f"| {s['seed']} | {c['accuracy']:.3f} {'pass' if c['passed'] else '**fail**'} | {c['bound']:.3f} "
                     f"| {spread} | {c['p_value']:.2f} | {top} |")
    return "\n".join(lines)


def markdown(report: dict, card: dict, fit: dict | None) -> str:
    """report.md: what the model is, the acceptance table, the two-sample test and the plots."""
    from sandgen.model.fidelity import markdown_table

    training = (card.get("training") or {})
    lines = [f"# Report card: {Path(report['model_dir']).name}", "",
             f"Model version `{report['model_version']}`, preset `{card.get('preset')}`, trained on "
             f"{report['n_reference']} grains (`{Path(report['reference_dir']).name}/` beside this file). "
             f"Sampler: {report['sampler']} with {report['steps']} steps, {report['backend']}.", ""]
    if fit:
        walls = ", ".join(f"{k} {v:.0f} s" for k, v in fit.get("wall_s", {}).items())
        lines += [f"Fitted with `{fit['command']}`; wall time {fit.get('total_wall_s', 0):.0f} s ({walls}).", ""]
    if training.get("diffusion"):
        lines += [f"Denoiser: {training['diffusion'].get('steps')} steps, {training['diffusion'].get('parameters')} parameters.", ""]
    lines += ["## Fidelity", "", f"{report['n']} generated grains per seed against the training grains; seeds "
              f"{', '.join(str(s['seed']) for s in report['seeds'])}, which the fit did not use.", "",
              markdown_table(report), "", "## Classifier two-sample test", "",
              "Held-out accuracy of a cross-validated classifier on rotation-invariant surface features "
              "(sandgen.model.two_sample); 0.5 is chance.", "", c2st_table(report), ""]
    plots = report.get("plots") or {}
    lines += ["## Plots", "", f"Generated grains of seed {report.get('plots_seed')} against the training grains.", ""]
    lines += [f"![{name}]({p})" for name, p in plots.items()]
    return "\n".join(lines) + "\n"


def write_report(model_dir: Path, training_dir: Path, report: dict, fit: dict | None = None) -> dict:
    """Write a measured card as report.json, report.md and plots/.

    Parameters
    ----------
    report : the fidelity report of the model against its training grains (services.bench.fidelity's
    bench_fidelity with keep_grains=True, as `sandgen fit` measures it); its "grains" (per seed) are
    dropped from what is written, and the first seed's grains are plotted.

    Returns
    -------
    The report (as report.json holds it).
    """
    from sandgen.data.folder import read_manifest
    from sandgen.jsonio import to_json
    from sandgen.model.card import read_card
    from sandgen.model.evaluation import write_plots

    model_dir = Path(model_dir)
    report = dict(report)
    first = report["seeds"][0]["seed"]
    grains = report.pop("grains")[first]
    _, ref_rows = read_manifest(training_dir)
    gen_rows = [g.metrics for g in grains]
    plots_dir = model_dir / PLOTS
    gradation, ternary = write_plots(plots_dir, gen_rows, ref_rows)
    histograms = descriptor_histograms(plots_dir / "descriptors.png", gen_rows, ref_rows)
    report["plots"] = {name: f"{PLOTS}/{Path(p).name}" for name, p in
                       (("gradation", gradation), ("ternary", ternary), ("descriptors", histograms))}
    report["plots_seed"] = first
    report["n_reference"] = len(ref_rows)
    (model_dir / REPORT_JSON).write_text(to_json(report) + "\n", encoding="utf-8")
    (model_dir / REPORT_MD).write_text(markdown(report, read_card(model_dir), fit), encoding="utf-8")
    return report


def read_report(model_dir: Path) -> dict | None:
    """The report card of a model directory, or None when it has none."""
    path = Path(model_dir) / REPORT_JSON
    return json.loads(path.read_text(encoding="utf-8")) if path.is_file() else None
