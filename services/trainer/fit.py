"""`sandgen fit`: from a folder of grain meshes to a served model with its report card, in named steps.

    import       meshes (folder, zip) -> MODEL/training, a grain folder; broken files listed, not fatal
    autoencoder  the preset's autoencoder on the training grains
    denoiser     the preset's denoiser on their latents (checkpointed: an interrupted fit resumes)
    export       decoder.onnx and denoiser.onnx
    report       report.json, report.md and plots/ on evaluation seeds the fit did not use

MODEL/fit.json records the settings and each finished step; running the same command again skips
the finished steps and resumes the one that was interrupted.
"""

from __future__ import annotations

import json
import shutil
import time
from pathlib import Path

import numpy as np
from tqdm.auto import tqdm

FIT_STATE = "fit.json"
TRAINING = "training"
CHECKPOINTS = "checkpoints"
STEPS = ("import", "autoencoder", "denoiser", "export", "report")
#: The fewest grains a preset is fitted on: the held-out fifth must still judge the decoder, and the
#: report's two-sample test needs grains on both sides of every fold.
MIN_GRAINS = {"paper": 200, "cpu": 200, "tiny": 20}
#: Evaluation seeds of the report card: the fit itself samples with none of them.
REPORT_SEEDS = (9101, 9102, 9103)
#: Two groups of grain sizes this many times apart are taken for files in different units.
MIXED_UNIT_RATIO = 20.0
#: A median D outside this range (mm) is a unit error for sand.
PLAUSIBLE_MEDIAN_D_MM = (0.005, 50.0)


class FitError(ValueError):
    """Input that cannot be fitted; the message says why and what to do."""


def check_sizes(d_mm: np.ndarray, unit: str) -> None:
    """Refuse sizes that betray a unit error: two groups of sizes MIXED_UNIT_RATIO times apart (files
    in mixed units), or a median D no sand has."""
    log_d = np.sort(np.log10(d_mm))
    if len(log_d) > 1:
        gaps = np.diff(log_d)
        k = int(np.argmax(gaps))
        if gaps[k] > np.log10(MIXED_UNIT_RATIO):
            raise FitError(f"the grain sizes fall into two groups {10 ** gaps[k]:.0f} times apart ({k + 1} grains up to "
                           f"D {10 ** log_d[k]:.4g} mm, {len(log_d) - k - 1} from {10 ** log_d[k + 1]:.4g} mm): files in "
                           "mixed units? Import each unit on its own, or convert them first")
    median = float(10 ** np.median(log_d))
    lo, hi = PLAUSIBLE_MEDIAN_D_MM
    if not lo <= median <= hi:
        hint = "um" if median > hi else "mm"
        raise FitError(f"the median grain size comes out at {median:.4g} mm with --unit {unit}: "
                       f"is the unit right (try --unit {hint}, or --unit voxel --voxel-size)?")


def import_step(src: Path, training: Path, unit: str, voxel_size: float | None, preset: str, progress: bool) -> dict:
    """The training grains as a grain folder in MODEL/training: a grain folder is copied, meshes imported.

    Returns
    -------
    {"source", "kind", "grains", "skipped", "errors"}; raises FitError on too few grains or a unit error.
    """
    from sandgen.data.folder import load_points, read_manifest
    from sandgen.data.importer import import_folder

    src = Path(src)
    if not src.exists():
        raise FitError(f"{src} does not exist")
    if training.exists():
        shutil.rmtree(training)
    if (src / "manifest.csv").is_file():
        shutil.copytree(src, training, ignore=shutil.ignore_patterns("*.tmp"))
        summary = {"source": str(src), "kind": "grain folder", "skipped": 0, "errors": []}
    else:
        report = import_folder(src, training, unit=unit, voxel_size=voxel_size, progress=progress)
        summary = {"source": str(src), "kind": "meshes", "skipped": len(report.errors), "errors": report.errors}
        if not report.imported:
            raise FitError(f"no grain of {src} could be imported ({len(report.errors)} broken, "
                           f"{report.ignored} files that are not meshes)")
    _, rows = read_manifest(training)
    need = MIN_GRAINS.get(preset, MIN_GRAINS["cpu"])
    if len(rows) < need:
        raise FitError(f"{len(rows)} grains to fit on ({summary['skipped']} files broken): the {preset} preset "
                       f"needs at least {need}")
    try:
        load_points(training)
    except ValueError as exc:
        raise FitError(f"{src}: {exc} (import meshes with sandgen import, which resamples them to one template)") from None
    check_sizes(np.array([float(r["D"]) for r in rows]), unit)
    return {**summary, "grains": len(rows)}


def autoencoder_step(model_dir: Path, training: Path, preset: str, threads: int, progress: bool) -> dict:
    from services.trainer.autoencoder import train_autoencoder

    return train_autoencoder(training, model_dir, preset=preset, run_dir=model_dir / CHECKPOINTS, threads=threads,
                             progress=progress)


def denoiser_step(model_dir: Path, training: Path, preset: str, threads: int, progress: bool) -> dict:
    from services.trainer.diffusion import train_diffusion

    return train_diffusion(training, model_dir, preset=preset, run_dir=model_dir / CHECKPOINTS, threads=threads,
                           progress=progress)


def export_step(model_dir: Path) -> dict:
    from services.trainer.export import export_model

    shutil.rmtree(model_dir / CHECKPOINTS, ignore_errors=True)  # the weights are final: the checkpoints go
    return export_model(model_dir)


def report_step(model_dir: Path, training: Path, seeds: list[int], n: int, threads: int, state: dict,
                progress: bool) -> dict:
    from sandgen.runtime.report_card import write_report
    from services.bench.fidelity import bench_fidelity

    measured = bench_fidelity(model_dir, training, seeds, n=n, threads=threads, keep_grains=True, progress=progress)
    report = write_report(model_dir, training, measured, fit=state)
    return {"passed": report["passed"], "failing": sorted({f for s in report["seeds"] for f in s["checks"]["failing"]}),
            "c2st": [s["checks"]["c2st"]["accuracy"] for s in report["seeds"]]}


def _load_state(model_dir: Path, settings: dict) -> dict:
    path = model_dir / FIT_STATE
    if not path.is_file():
        return {"settings": settings, "done": {}, "wall_s": {}}
    state = json.loads(path.read_text())
    if state.get("settings") != settings:
        changed = sorted(k for k in settings if state.get("settings", {}).get(k) != settings[k])
        raise FitError(f"{model_dir} holds a fit with other settings ({', '.join(changed)}): give a new --out, "
                       "or --restart to fit it again from the start")
    return state


def fit(src: Path, model_dir: Path, unit: str = "mm", voxel_size: float | None = None, preset: str = "cpu",
        seeds: tuple[int, ...] = REPORT_SEEDS, report_n: int = 1536, threads: int = 1, restart: bool = False,
        command: str = "sandgen fit", progress: bool = True) -> dict:
    """Run the fit's steps that are not finished yet; returns MODEL/fit.json's contents."""
    from sandgen.model.presets import PRESETS

    if preset not in PRESETS:
        raise FitError(f"unknown preset {preset!r}: one of {', '.join(PRESETS)}")
    if len(set(seeds)) != len(seeds) or not seeds:
        raise FitError("give distinct evaluation seeds")
    model_dir = Path(model_dir)
    if restart and model_dir.exists():
        shutil.rmtree(model_dir)
    model_dir.mkdir(parents=True, exist_ok=True)
    settings = {"source": str(src), "unit": unit, "voxel_size": voxel_size, "preset": preset,
                "seeds": list(seeds), "report_n": report_n}
    state = _load_state(model_dir, settings)
    state["command"] = command
    training = model_dir / TRAINING
    run = {
        "import": lambda: import_step(Path(src), training, unit, voxel_size, preset, progress),
        "autoencoder": lambda: autoencoder_step(model_dir, training, preset, threads, progress),
        "denoiser": lambda: denoiser_step(model_dir, training, preset, threads, progress),
        "export": lambda: export_step(model_dir),
        "report": lambda: report_step(model_dir, training, list(seeds), report_n, threads, state, progress),
    }
    for name in tqdm(STEPS, desc="fit", unit="step", disable=not progress):
        if name in state["done"]:
            continue
        started = time.perf_counter()
        result = run[name]()
        state["wall_s"][name] = round(time.perf_counter() - started + state["wall_s"].get(name, 0.0), 1)
        state["done"][name] = result
        state["total_wall_s"] = round(sum(state["wall_s"].values()), 1)
        (model_dir / FIT_STATE).write_text(json.dumps(state, indent=2, default=str) + "\n")
    return state
