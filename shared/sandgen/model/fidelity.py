"""The fidelity acceptance: can generated grains be told from the reference, beyond what chance gives?

Per evaluation seed, a generated set is compared with the reference (the training grains):
1. two-sample KS of D, C, F, E, V/D^3, convexity and true sphericity below the 0.1 % critical value
   c(0.001) sqrt((n + m) / (n m)), c(0.001) = sqrt(-ln(0.0005) / 2) = 1.949 (geometry.stats.ks_critical);
2. each of D10, D30, D60, mean, median and std inside the 99.9 % band of the gaps an ideal generator
   shows (sandgen.model.chance);
3. the count of generated grains outside the reference's D range no larger than the ideal
   generator's 99.9th percentile;
4. where the surface features of both sets are given, the classifier two-sample test
   (sandgen.model.two_sample) at or below chance's 99.9 % bound.
An ideal generator passes all of it on one seed about 98.5 % of the time (15 checks at 0.1 %).

The decoder is judged on the validation grains, which the autoencoder never trained on: the
per-grain D ratio (reconstructed / true) has a median within 1 % of 1 and a standard deviation of at
most 1.5 %, the means of C, F, E and convexity shift by at most 0.01, the mean of V/D^3 is within 2 %.
"""

from __future__ import annotations

import numpy as np

from sandgen.geometry.stats import ks_critical, size_stats

#: The descriptors whose distributions the KS check compares (V/D^3 = volume / D^3).
KS_DESCRIPTORS = ("D", "C", "F", "E", "V/D^3", "convexity", "sphericity")
#: The size statistics held to the 99.9 % band.
BAND_STATISTICS = ("D10", "D30", "D60", "mean", "median", "std")
DECODER_BOUNDS = {"D_ratio_median": 0.01, "D_ratio_std": 0.015, "mean_shift": 0.01, "V_D3_mean_rel": 0.02}
CHANCE_DRAWS = 20_000


def descriptor_columns(rows: list[dict]) -> dict[str, np.ndarray]:
    """The KS descriptors of manifest or metrics rows (which must carry D, C, F, E, volume, convexity,
    sphericity)."""
    keys = ("D", "C", "F", "E", "volume", "convexity", "sphericity")
    missing = [k for k in keys if rows and k not in rows[0]]
    if missing:
        raise ValueError(f"the grains lack {', '.join(missing)}: measure them again (sandgen metrics)")
    col = {k: np.array([float(r[k]) for r in rows]) for k in keys}
    col["V/D^3"] = col.pop("volume") / col["D"] ** 3
    return col


def sample_checks(gen_rows: list[dict], ref_rows: list[dict], chance: dict, c2st: dict | None = None) -> dict:
    """The checks of one generated set against the reference.

    Parameters
    ----------
    gen_rows, ref_rows : metrics rows of the generated and the reference grains.
    chance : chance.chance_gaps of the reference for len(gen_rows) grains (with `gap_999`).
    c2st : two_sample.classifier_two_sample of the two sets' surface features, or None (not judged).

    Returns
    -------
    {"ks": {descriptor: {statistic, bound, passed}}, "size": {statistic: {gap, band, passed}},
     "out_of_range": {count, bound, passed}, "c2st": {accuracy, bound, passed, ...} or None, "passed", "failing"}
    """
    from scipy.stats import ks_2samp

    g, r = descriptor_columns(gen_rows), descriptor_columns(ref_rows)
    bound = ks_critical(len(gen_rows), len(ref_rows))
    ks = {}
    for k in KS_DESCRIPTORS:
        stat = float(ks_2samp(g[k], r[k], method="asymp").statistic)
        ks[k] = {"statistic": stat, "bound": bound, "passed": stat < bound}
    gen_size, ref_size = size_stats(g["D"]), size_stats(r["D"])
    size = {}
    for k in BAND_STATISTICS:
        gap = gen_size[k] / ref_size[k] - 1.0
        lo, hi = chance["gap_999"][k]
        size[k] = {"gap": gap, "band": [lo, hi], "passed": lo <= gap <= hi}
    outside = int(((g["D"] < r["D"].min()) | (g["D"] > r["D"].max())).sum())
    out_of_range = {"count": outside, "bound": chance["out_of_range_p999"],
                    "passed": outside <= chance["out_of_range_p999"]}
    failing = ([f"KS {k}" for k, v in ks.items() if not v["passed"]] + [k for k, v in size.items() if not v["passed"]]
               + ([] if out_of_range["passed"] else ["out_of_range"])
               + (["C2ST"] if c2st is not None and not c2st["passed"] else []))
    return {"n_generated": len(gen_rows), "n_reference": len(ref_rows), "ks": ks, "size": size,
            "out_of_range": out_of_range, "c2st": c2st, "passed": not failing, "failing": failing}


def check_summary(checks: dict) -> dict:
    """sample_checks in brief: passed, failing, each KS statistic, each size gap, the out-of-range count."""
    return {"passed": checks["passed"], "failing": checks["failing"],
            "ks": {k: v["statistic"] for k, v in checks["ks"].items()},
            "size_gap": {k: v["gap"] for k, v in checks["size"].items()},
            "out_of_range": checks["out_of_range"]["count"],
            "c2st": checks["c2st"]["accuracy"] if checks.get("c2st") else None}


def summary_line(label: str, summary: dict) -> str:
    """One line of a check_summary: pass or fail, the KS statistics, the size gaps in %, out of range."""
    return (f"{label} {'pass' if summary['passed'] else 'fail'} KS "
            + " ".join(f"{k} {v:.3f}" for k, v in summary["ks"].items())
            + " | " + " ".join(f"{k} {100 * v:+.1f}" for k, v in summary["size_gap"].items())
            + f" | out of range {summary['out_of_range']}"
            + (f" | C2ST {summary['c2st']:.3f}" if summary.get("c2st") is not None else ""))


def decoder_checks(true_rows: list[dict], reconstructed_rows: list[dict]) -> dict:
    """How the decoder's reconstructions of held-out grains compare with the grains, row by row.

    Returns
    -------
    {"grains", "D_ratio_median", "D_ratio_std", "mean_shift": {C, F, E, convexity},
     "V_D3_mean_rel", "bounds", "passed", "failing"}
    """
    t, rec = descriptor_columns(true_rows), descriptor_columns(reconstructed_rows)
    ratio = rec["D"] / t["D"]
    shifts = {k: float(rec[k].mean() - t[k].mean()) for k in ("C", "F", "E", "convexity")}
    out = {"grains": len(true_rows), "D_ratio_median": float(np.median(ratio)), "D_ratio_std": float(ratio.std()),
           "mean_shift": shifts, "V_D3_mean_rel": float(rec["V/D^3"].mean() / t["V/D^3"].mean() - 1.0),
           "bounds": DECODER_BOUNDS}
    failing = []
    if abs(out["D_ratio_median"] - 1.0) > DECODER_BOUNDS["D_ratio_median"]:
        failing.append("D_ratio_median")
    if out["D_ratio_std"] > DECODER_BOUNDS["D_ratio_std"]:
        failing.append("D_ratio_std")
    failing += [f"{k}_mean_shift" for k, v in shifts.items() if abs(v) > DECODER_BOUNDS["mean_shift"]]
    if abs(out["V_D3_mean_rel"]) > DECODER_BOUNDS["V_D3_mean_rel"]:
        failing.append("V_D3_mean")
    return {**out, "passed": not failing, "failing": failing}


def legacy_validation_grains(n_grains: int, seed: int = 0, train_fraction: float = 0.8) -> list[int]:
    """Validation grains of an autoencoder trained before the split by grain: its 80/20 split fell on
    the 2N clouds (each grain and one rotated copy), drawn after the rotations from one Generator.
    The grains none of whose clouds trained are the held-out ones."""
    from sandgen.data import preprocess

    rng = np.random.default_rng(seed)
    preprocess.random_rotations(n_grains, rng)  # the augmentation drew its angles first
    _, val = preprocess.split_indices(2 * n_grains, train_fraction, rng)
    held = set(int(i) for i in val)
    return [i for i in range(n_grains) if i in held and i + n_grains in held]


def validation_grains(card: dict, n_grains: int) -> tuple[list[int], str]:
    """The grains the model's autoencoder never trained on, and how they were found."""
    block = (card.get("training") or {}).get("autoencoder") or {}
    if "validation_grains" in block:
        return [int(i) for i in block["validation_grains"]], "grains"
    return legacy_validation_grains(n_grains), "clouds (legacy): grains neither of whose clouds trained"


def markdown_table(report: dict) -> str:
    """The README's fidelity table: per seed every figure, its bound and pass or fail; the decoder block."""
    def pf(ok: bool) -> str:
        return "pass" if ok else "**fail**"

    seeds = report["seeds"]
    head = "| check | bound | " + " | ".join(f"seed {s['seed']}" for s in seeds) + " |"
    lines = [head, "|" + "---|" * (2 + len(seeds))]
    for k in KS_DESCRIPTORS:
        cells = [f"{s['checks']['ks'][k]['statistic']:.3f} {pf(s['checks']['ks'][k]['passed'])}" for s in seeds]
        lines.append(f"| KS {k} | < {seeds[0]['checks']['ks'][k]['bound']:.3f} | " + " | ".join(cells) + " |")
    for k in BAND_STATISTICS:
        cells, bands = [], []
        for s in seeds:
            c = s["checks"]["size"][k]
            cells.append(f"{100 * c['gap']:+.1f} % {pf(c['passed'])}")
            bands.append(f"{100 * c['band'][0]:+.1f}..{100 * c['band'][1]:+.1f} %")
        lines.append(f"| {k} gap | {bands[0]} | " + " | ".join(cells) + " |")
    cells = [f"{s['checks']['out_of_range']['count']} {pf(s['checks']['out_of_range']['passed'])}" for s in seeds]
    lines.append(f"| out of range | <= {seeds[0]['checks']['out_of_range']['bound']:.0f} | " + " | ".join(cells) + " |")
    if all(s["checks"].get("c2st") for s in seeds):
        cells = [f"{s['checks']['c2st']['accuracy']:.3f} {pf(s['checks']['c2st']['passed'])}" for s in seeds]
        lines.append(f"| C2ST accuracy | <= {seeds[0]['checks']['c2st']['bound']:.3f} | " + " | ".join(cells) + " |")
    lines.append("| **seed passes** | all above | " + " | ".join(pf(s["checks"]["passed"]) for s in seeds) + " |")
    dec = report["decoder"]
    b = dec["bounds"]
    lines += ["", f"Decoder, {dec['grains']} validation grains ({dec['split']}):", "",
              "| figure | bound | measured |", "|---|---|---|",
              f"| D ratio median | 1 ± {b['D_ratio_median']:.2f} | {dec['D_ratio_median']:.4f} "
              f"{pf(abs(dec['D_ratio_median'] - 1) <= b['D_ratio_median'])} |",
              f"| D ratio std | <= {b['D_ratio_std']:.3f} | {dec['D_ratio_std']:.4f} {pf(dec['D_ratio_std'] <= b['D_ratio_std'])} |"]
    for k, v in dec["mean_shift"].items():
        lines.append(f"| {k} mean shift | ± {b['mean_shift']:.2f} | {v:+.4f} {pf(abs(v) <= b['mean_shift'])} |")
    lines.append(f"| V/D^3 mean | ± {100 * b['V_D3_mean_rel']:.0f} % | {100 * dec['V_D3_mean_rel']:+.1f} % "
                 f"{pf(abs(dec['V_D3_mean_rel']) <= b['V_D3_mean_rel'])} |")
    lines += ["", f"Acceptance (every seed and the decoder pass): {pf(report['passed'])}"]
    return "\n".join(lines)
