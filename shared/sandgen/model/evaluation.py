"""Comparison of a generated grain set with a reference set: the paper's tables side by side, KS
statistics, point-cloud generation metrics (MMD-CD, COV-CD, 1-NNA-CD), memorisation and plots."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import torch

from sandgen.geometry.stats import SIZE_KEYS, summary
from sandgen.model.chance import chance_gaps
from sandgen.model.chamfer import chamfer_matrix

SIZE_TOLERANCE = 0.055  # relative, every size statistic
SHAPE_TOLERANCE = 0.05  # absolute, C/F/E means


def _columns(manifest: list[dict]) -> dict:
    return {k: np.array([float(r[k]) for r in manifest]) for k in ("D", "C", "F", "E")}


def table_stats(manifest_gen: list[dict], manifest_ref: list[dict]) -> dict:
    """Size and shape statistics of both sets, their gaps and the acceptance checks.

    Parameters
    ----------
    manifest_gen, manifest_ref : grain-folder manifest rows (D, C, F, E columns).

    Returns
    -------
    dict: `generated`, `reference` (stats.summary, out-of-range against the reference D range),
    `size_rel_diff` (generated / reference - 1 per size statistic), `shape_abs_diff`, `acceptance`.
    """
    g, r = _columns(manifest_gen), _columns(manifest_ref)
    d_range = (float(r["D"].min()), float(r["D"].max()))
    gen = summary(g["D"], g["C"], g["F"], g["E"], d_range=d_range)
    ref = summary(r["D"], r["C"], r["F"], r["E"], d_range=d_range)
    size_diff = {k: gen["size"][k] / ref["size"][k] - 1.0 for k in SIZE_KEYS}
    shape_diff = {k: gen["shape"][k] - ref["shape"][k] for k in gen["shape"]}
    failing = [k for k, v in size_diff.items() if abs(v) > SIZE_TOLERANCE]
    failing += [k for k in ("C_mean", "F_mean", "E_mean") if abs(shape_diff[k]) > SHAPE_TOLERANCE]
    if gen["size"]["out_of_range"] > 0:
        failing.append("out_of_range")
    return {
        "generated": gen, "reference": ref, "size_rel_diff": size_diff, "shape_abs_diff": shape_diff,
        "acceptance": {"size_tolerance": SIZE_TOLERANCE, "shape_tolerance": SHAPE_TOLERANCE,
                       "passed": not failing, "failing": failing},
    }


def ks_statistics(manifest_gen: list[dict], manifest_ref: list[dict]) -> dict:
    """Two-sample Kolmogorov-Smirnov statistic and p-value for D, C, F, E."""
    from scipy.stats import ks_2samp

    g, r = _columns(manifest_gen), _columns(manifest_ref)
    out = {}
    for k in ("D", "C", "F", "E"):
        res = ks_2samp(g[k], r[k])
        out[k] = {"statistic": float(res.statistic), "pvalue": float(res.pvalue)}
    return out


def subsample_clouds(meshes: list, n_grains: int, n_points: int, rng: np.random.Generator) -> torch.Tensor:
    """n_grains clouds of n_points vertices each, drawn without replacement and centred: (n, p, 3) mm."""
    pick = rng.choice(len(meshes), size=min(n_grains, len(meshes)), replace=False)
    clouds = []
    for i in pick:
        v = np.asarray(meshes[i][0], dtype=np.float32)
        v = v[rng.choice(len(v), size=n_points, replace=len(v) < n_points)]
        clouds.append(v - v.mean(axis=0))
    return torch.from_numpy(np.stack(clouds))


def _cd(a: torch.Tensor, b: torch.Tensor | None = None) -> torch.Tensor:
    """chamfer_matrix(a, b) in blocks of about 2e7 point pairs (b None: a against itself)."""
    other = a if b is None else b
    block = max(1, int(2e7 // (len(other) * a.shape[1] * other.shape[1])))
    return chamfer_matrix(a, b, block=block)


def generation_metrics(gen: torch.Tensor, ref: torch.Tensor) -> dict:
    """MMD-CD, COV-CD and 1-NNA-CD (Achlioptas et al.; Yang et al.) of two cloud sets.

    Parameters
    ----------
    gen : (G, p, 3); ref : (R, p, 3), mm, centred.

    Returns
    -------
    dict: mmd_cd (mm^2, mean over reference of the nearest generated Chamfer distance), cov_cd
    (fraction of reference clouds nearest to some generated one), nna_cd (leave-one-out 1-NN
    accuracy on the union; 0.5 is ideal), and the matrices' shapes.
    """
    d_gr = _cd(gen, ref)
    d_gg = _cd(gen)
    d_rr = _cd(ref)
    mmd = float(d_gr.min(dim=0).values.mean())
    cov = float(len(torch.unique(d_gr.argmin(dim=1))) / len(ref))
    g, r = len(gen), len(ref)
    full = torch.cat([torch.cat([d_gg, d_gr], 1), torch.cat([d_gr.T, d_rr], 1)], 0)
    full.fill_diagonal_(float("inf"))
    labels = torch.cat([torch.zeros(g), torch.ones(r)])
    nna = float((labels[full.argmin(dim=1)] == labels).float().mean())
    return {"mmd_cd": mmd, "cov_cd": cov, "nna_cd": nna, "generated": g, "reference": r,
            "_nn_gen_to_ref": d_gr.min(dim=1).values, "_d_rr": d_rr}


def memorisation(nn_gen: torch.Tensor, d_rr: torch.Tensor, nn_heldout: torch.Tensor | None = None) -> dict:
    """How close generated grains sit to their nearest training grain, against a baseline.

    The baseline is the same distance for held-out grains when given, otherwise each reference
    grain's distance to its nearest other reference grain (leave one out). A ratio well below 1
    means generated grains are closer to training grains than new grains would be: copies.
    """
    if nn_heldout is None:
        d = d_rr.clone()
        d.fill_diagonal_(float("inf"))
        base, kind = d.min(dim=1).values, "reference_leave_one_out"
    else:
        base, kind = nn_heldout, "heldout"
    gen_med, base_med = float(nn_gen.median()), float(base.median())
    threshold = float(torch.quantile(base, 0.05))
    return {"generated_nn_cd_median": gen_med, "baseline_nn_cd_median": base_med, "baseline": kind,
            "ratio": gen_med / base_med if base_med > 0 else None,
            "fraction_below_baseline_p5": float((nn_gen < threshold).float().mean())}


def paper_rows() -> dict | None:
    """The paper's database and 1,536-grain rows (sandgen/reference), when present."""
    from sandgen.paths import PAPER_TABLES

    if not PAPER_TABLES.exists():
        return None
    tables = json.loads(PAPER_TABLES.read_text())
    return {"database": tables["database"], "generated_1536": tables["generated_1536"]}


def compare_grains(gen_manifest: list[dict], gen_meshes: list, ref_manifest: list[dict], ref_meshes: list,
                   n_grains: int = 256, n_points: int = 256, seed: int = 0, heldout_meshes: list | None = None,
                   c2st_permutations: int = 5) -> dict:
    """Everything `sandgen compare` reports for two grain sets held in memory.

    Parameters
    ----------
    *_manifest : manifest rows (D, C, F, E); *_meshes : (vertices mm, faces) per grain;
    n_grains, n_points : the point-cloud subsample; heldout_meshes : optional held-out grains;
    c2st_permutations : label permutations of the classifier two-sample test's null.
    """
    if not gen_manifest or not ref_manifest:
        raise ValueError("both grain sets must hold grains")
    from sandgen.data.folder import manifest_descriptors
    from sandgen.geometry.stats import compare_descriptors

    out = table_stats(gen_manifest, ref_manifest)
    out["ks"] = ks_statistics(gen_manifest, ref_manifest)
    gen_d, ref_d = manifest_descriptors(gen_manifest), manifest_descriptors(ref_manifest)
    if set(gen_d) & set(ref_d):  # folders written before the descriptors were measured have none
        out["descriptors"] = compare_descriptors(gen_d, ref_d)
    rng = np.random.default_rng(seed)
    gen_c = subsample_clouds(gen_meshes, n_grains, n_points, rng)
    ref_c = subsample_clouds(ref_meshes, n_grains, n_points, rng)
    metrics = generation_metrics(gen_c, ref_c)
    nn_held = None
    if heldout_meshes is not None:
        held_c = subsample_clouds(heldout_meshes, n_grains, n_points, rng)
        nn_held = _cd(held_c, ref_c).min(dim=1).values
    out["memorisation"] = memorisation(metrics.pop("_nn_gen_to_ref"), metrics.pop("_d_rr"), nn_held)
    out["point_cloud"] = {**metrics, "points_per_grain": n_points, "unit": "mm^2"}
    if min(len(gen_meshes), len(ref_meshes)) >= 10:  # the two-sample test's folds need grains on both sides
        from sandgen.model import two_sample

        out["c2st"] = two_sample.classifier_two_sample(two_sample.feature_matrix(gen_meshes),
                                                       two_sample.feature_matrix(ref_meshes),
                                                       permutations=c2st_permutations, seed=seed)
    return out


def compare_folders(generated: Path, reference: Path, n_grains: int = 256, n_points: int = 256, seed: int = 0,
                    heldout: Path | None = None, plots: Path | None = None) -> dict:
    """compare_grains on two grain folders, with the size gaps chance alone gives (chance.chance_gaps,
    from the size law a synth reference records), the paper's rows and optional plots."""
    from sandgen.data.folder import read_grain_folder
    from sandgen.data.synth import recorded_size_law

    gen_f, ref_f = read_grain_folder(generated), read_grain_folder(reference)
    held = read_grain_folder(heldout).meshes if heldout is not None else None
    out = {"generated_dir": str(generated), "reference_dir": str(reference),
           **compare_grains(gen_f.manifest, gen_f.meshes, ref_f.manifest, ref_f.meshes, n_grains, n_points, seed, held)}
    out["chance"] = chance_gaps(_columns(ref_f.manifest)["D"], len(gen_f.manifest), SIZE_TOLERANCE,
                                size_law=recorded_size_law(ref_f.meta), seed=seed)
    out["paper"] = paper_rows()
    if plots is not None:
        out["plots"] = write_plots(plots, gen_f.manifest, ref_f.manifest)
    return out


def write_plots(directory: Path, manifest_gen: list[dict], manifest_ref: list[dict]) -> list[str]:
    """gradation.png (both gradation curves) and ternary.png (C/F/E of both sets); returns the paths."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    g, r = _columns(manifest_gen), _columns(manifest_ref)
    fig, ax = plt.subplots(figsize=(6, 4))
    for cols, label in ((r, f"reference ({len(r['D'])})"), (g, f"generated ({len(g['D'])})")):
        d = np.sort(cols["D"])
        ax.plot(d, 100.0 * np.arange(1, len(d) + 1) / len(d), label=label)
    ax.set_xscale("log")
    ax.set_xlabel("grain size D (mm)")
    ax.set_ylabel("percent finer by number (%)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    paths = [directory / "gradation.png"]
    fig.savefig(paths[0], dpi=120)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(5.5, 5))
    h = np.sqrt(3) / 2
    ax.plot([0, 1, 0.5, 0], [0, 0, h, 0], color="black", lw=1)
    for cols, label, marker in ((r, "reference", "o"), (g, "generated", "^")):
        ax.scatter(cols["F"] + cols["E"] / 2, cols["E"] * h, s=4, alpha=0.4, marker=marker, label=label)
    ax.text(-0.04, -0.05, "C (compact)")
    ax.text(0.9, -0.05, "F (flat)")
    ax.text(0.42, h + 0.03, "E (elongated)")
    ax.set_axis_off()
    ax.set_aspect("equal")
    ax.legend(loc="upper right")
    fig.tight_layout()
    paths.append(directory / "ternary.png")
    fig.savefig(paths[1], dpi=120)
    plt.close(fig)
    return [str(p) for p in paths]
