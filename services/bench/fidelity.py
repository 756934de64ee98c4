"""`sandgen bench fidelity`: the fidelity acceptance (sandgen.model.fidelity) of a model, measured.

Per seed, n grains from the model's default sampler are compared with the reference grains (the
model's training set), the classifier two-sample test on their surface features among the checks;
the decoder is judged on the validation grains the autoencoder never saw. `sandgen fit` measures a
model's report card with it (sandgen.runtime.report_card.write_report writes what it measured).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from sandgen.model import fidelity, two_sample
from sandgen.model.chance import chance_gaps
from sandgen.model.evaluation import SIZE_TOLERANCE


def _measure(points_mm: np.ndarray, card: dict, progress: bool = False) -> list[dict]:
    """Mesh and measure decoded point clouds as the workers do (one metrics row per grain)."""
    from tqdm.auto import tqdm

    from sandgen.geometry.meshing import mesh_points
    from sandgen.geometry.metrics import grain_metrics
    from sandgen.runtime.pipeline import template_faces_for

    faces = template_faces_for(card)
    rows = []
    for pts in tqdm(points_mm, desc="meshing", unit="grain", disable=not progress):
        mesh = mesh_points(pts, faces)
        if mesh.outcome == "failed":
            raise RuntimeError("a reconstruction could not be meshed")
        rows.append(grain_metrics(mesh.vertices, mesh.faces, watertight=mesh.watertight))
    return rows


def decoder_block(sampler, reference, progress: bool = False) -> dict:
    """decoder_checks of the sampler's autoencoder on the validation grains of `reference` (a
    GrainFolder of its training grains, as read_grain_folder gives it)."""
    from sandgen.model.encoding import encode_grains

    rows = reference.manifest
    held, split = fidelity.validation_grains(sampler.card, len(rows))
    if not held:
        raise ValueError(f"the model in {sampler.model_dir} has no validation grains among these {len(rows)}")
    points = np.stack([reference.meshes[i][0] for i in held]).astype(np.float32)
    reconstructed = _measure(sampler.decode_mm(encode_grains(sampler.model_dir, points)), sampler.card, progress)
    return {**fidelity.decoder_checks([rows[i] for i in held], reconstructed), "split": split}


def bench_fidelity(model_dir: Path | None, reference_dir: Path, seeds: list[int], n: int = 1536,
                   backend: str = "onnx", threads: int | None = None, chance_draws: int = fidelity.CHANCE_DRAWS,
                   c2st_permutations: int = 5, keep_grains: bool = False, progress: bool = False) -> dict:
    """The acceptance table's figures: per seed the three checks, and the decoder block.

    Parameters
    ----------
    model_dir : the model (None = the shipped one); reference_dir : its training grains (a grain folder
    whose manifest carries D C F E volume convexity sphericity); seeds : evaluation seeds no tuning used;
    n : grains per seed, with the model's default sampler and steps; c2st_permutations : label
    permutations of the two-sample test's null; keep_grains : also return each seed's grains (under
    the key "grains", for plots).
    """
    from sandgen.data.folder import read_grain_folder
    from sandgen.data.synth import recorded_size_law
    from sandgen.runtime.pipeline import make_grains
    from sandgen.runtime.sampler import load_sampler

    if not seeds:
        raise ValueError("give at least one evaluation seed")
    sampler = load_sampler(model_dir, backend=backend, threads=threads)
    ref = read_grain_folder(reference_dir)
    ref_d = np.array([float(r["D"]) for r in ref.manifest])
    chance = chance_gaps(ref_d, n, SIZE_TOLERANCE, size_law=recorded_size_law(ref.meta), draws=chance_draws)
    ref_features = two_sample.feature_matrix(ref.meshes, progress=progress, desc="reference features")
    per_seed, kept = [], {}
    for seed in seeds:
        grains = make_grains(sampler, n, seed, progress=progress)
        features = two_sample.feature_matrix([(g.vertices, g.faces) for g in grains], progress=progress)
        c2st = two_sample.classifier_two_sample(features, ref_features, permutations=c2st_permutations, seed=seed,
                                                progress=progress)
        per_seed.append({"seed": seed, "checks": fidelity.sample_checks([g.metrics for g in grains], ref.manifest,
                                                                        chance, c2st)})
        if keep_grains:
            kept[seed] = grains
    decoder = decoder_block(sampler, ref, progress)
    return {"model_version": sampler.model_version, "model_dir": str(sampler.model_dir),
            "reference_dir": str(reference_dir), "n": n, "backend": backend,
            "sampler": sampler.default_sampler, "steps": sampler.default_steps,
            "chance": {"method": chance["method"], "draws": chance["draws"], "gap_999": chance["gap_999"],
                       "out_of_range_p999": chance["out_of_range_p999"]},
            "seeds": per_seed, "decoder": decoder,
            "passed": all(s["checks"]["passed"] for s in per_seed) and decoder["passed"],
            **({"grains": kept} if keep_grains else {})}
