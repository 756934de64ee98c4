"""`sandgen` commands of the model area: train, export, generate, compare, bench sampling, fidelity and latents."""

from __future__ import annotations

from pathlib import Path
from typing import Optional

import typer

from services.cli.util import emit, fail, need, progress_enabled

train_app = typer.Typer(help="Train the autoencoder, then the diffusion model, into a model directory.", no_args_is_help=True)


@train_app.command("autoencoder")
def train_autoencoder_cmd(
    data: Path = typer.Option(..., "--data", help="Grain folder of the training grains."),
    out: Path = typer.Option(..., "--out", help="Model directory to write."),
    preset: str = typer.Option("cpu", help="paper, cpu or tiny."),
    epochs: Optional[int] = typer.Option(None, help="Override the preset's epochs."),
    batch_size: Optional[int] = typer.Option(None, help="Override the preset's batch size."),
    lr: Optional[float] = typer.Option(None, help="Override the preset's learning rate."),
    loss: Optional[str] = typer.Option(None, help="Override the preset's loss: chamfer, vertex or vertex+chamfer."),
    band_start: Optional[int] = typer.Option(None, help="Radial kind: leading coefficients kept before the fine band (0: no band)."),
    max_minutes: Optional[float] = typer.Option(None, help="Stop after the epoch that ends past this many minutes of this call (a resumed run gets a fresh budget)."),
    threads: int = typer.Option(1, help="torch threads (1 keeps a core free for other work)."),
    runs: Optional[Path] = typer.Option(None, help="Checkpoint folder (default runs/<model name>)."),
    seed: int = typer.Option(0, help="Split, augmentation and shuffling seed."),
    resume: bool = typer.Option(True, help="Continue from the run's checkpoint when there is one."),
    as_json: bool = typer.Option(False, "--json", help="Print one JSON document."),
) -> None:
    """Train the point-cloud autoencoder and write autoencoder.pt, node2vec.npy, model.json."""
    need("torch", "training")
    from sandgen.model.presets import PRESETS
    from services.trainer.autoencoder import train_autoencoder

    if preset not in PRESETS:
        fail(f"unknown preset {preset!r}: one of {', '.join(PRESETS)}")
    if not (data / "manifest.csv").is_file():
        fail(f"{data} is not a grain folder (no manifest.csv)")
    try:
        block = train_autoencoder(data, out, preset=preset, run_dir=runs, epochs=epochs, batch_size=batch_size, lr=lr,
                                  loss=loss, band_start=band_start, max_minutes=max_minutes, threads=threads, seed=seed, resume=resume, progress=True)
    except (ValueError, FileNotFoundError) as exc:
        fail(str(exc))
    fitted = (f"{block['rank']} principal axes ({100 * block['variance_kept']:.3f} % of the variance), "
              f"val RMS {block['val_rms_um']:.2f} um" if block.get("kind") == "radial" else f"{block['epochs']} epochs")
    emit(block, as_json, f"autoencoder: {fitted}, val Chamfer {block['val_chamfer']:.3e} "
                         f"({block['val_chamfer_mm2']:.3e} mm^2), size ratio {block['val_size_ratio']:.3f}")


@train_app.command("diffusion")
def train_diffusion_cmd(
    data: Path = typer.Option(..., "--data", help="Grain folder the autoencoder was trained on."),
    out: Path = typer.Option(..., "--out", help="Model directory holding the trained autoencoder."),
    preset: str = typer.Option("cpu", help="paper, cpu or tiny."),
    steps: Optional[int] = typer.Option(None, help="Override the preset's training steps."),
    batch_size: Optional[int] = typer.Option(None, help="Override the preset's batch size."),
    lr: Optional[float] = typer.Option(None, help="Override the preset's learning rate."),
    latent_scale: Optional[str] = typer.Option(None, help="Override the preset's latent scaling: scalar or channel."),
    min_snr_gamma: Optional[float] = typer.Option(None, help="Weight the noise loss by min(SNR, gamma) / SNR (0: unweighted)."),
    band_direction: Optional[str] = typer.Option(None, help="Radial fine band's direction: diffused, drawn isotropic at sampling time, or neighbour (a training grain's near the sampled coarse form)."),
    denoiser_channels: Optional[int] = typer.Option(None, help="Latent channels the MLP denoiser reads (default: the modelled ones)."),
    weights: Optional[str] = typer.Option(None, help="Weights written to denoiser.pt: ema or raw (the last step's)."),
    conditional: Optional[bool] = typer.Option(None, "--conditional/--unconditional", help="Condition the denoiser on D, C, F, E and convexity (default: as the preset says)."),
    drop_each: Optional[float] = typer.Option(None, help="Override the preset's rate at which each descriptor is dropped in training."),
    drop_all: Optional[float] = typer.Option(None, help="Override the preset's rate at which all descriptors are dropped together."),
    max_minutes: Optional[float] = typer.Option(None, help="Stop at the first checkpoint past this many minutes of this call (a resumed run gets a fresh budget)."),
    threads: int = typer.Option(1, help="torch threads."),
    runs: Optional[Path] = typer.Option(None, help="Checkpoint folder (default runs/<model name>)."),
    seed: int = typer.Option(0, help="Batch and noise seed."),
    resume: bool = typer.Option(True, help="Continue from the run's checkpoint when there is one."),
    as_json: bool = typer.Option(False, "--json", help="Print one JSON document."),
) -> None:
    """Train the latent denoiser (improved DDPM, hybrid loss, EMA) and write denoiser.pt and model.json."""
    need("torch", "training")
    from sandgen.model.presets import PRESETS
    from services.trainer.diffusion import train_diffusion

    if preset not in PRESETS:
        fail(f"unknown preset {preset!r}: one of {', '.join(PRESETS)}")
    try:
        block = train_diffusion(data, out, preset=preset, run_dir=runs, steps=steps, batch_size=batch_size, lr=lr,
                                latent_scale=latent_scale, min_snr_gamma=min_snr_gamma,
                                band_direction=band_direction, denoiser_channels=denoiser_channels,
                                weights=weights, conditional=conditional, drop_each=drop_each, drop_all=drop_all,
                                max_minutes=max_minutes, threads=threads, seed=seed, resume=resume, progress=True)
    except (ValueError, FileNotFoundError) as exc:
        fail(str(exc))
    emit(block, as_json, f"diffusion: {block['steps']} steps in {block['wall_s']} s, final loss {block['final_loss']}")


def export_cmd(
    model_dir: Path = typer.Argument(..., help="Trained model directory."),
    as_json: bool = typer.Option(False, "--json", help="Print one JSON document."),
) -> None:
    """Export the decoder and the denoiser to ONNX (opset 17, dynamic batch)."""
    need("torch", "export")
    from services.trainer.export import export_model

    try:
        result = export_model(model_dir)
    except (ValueError, FileNotFoundError) as exc:
        fail(str(exc))
    emit(result, as_json, f"wrote {result['decoder']} and {result['denoiser']}")


def _generation_setup(n, sampler, steps, backend, d_range, cfe, convexity, model, threads):
    """`generate`'s options checked (a clear failure naming the option otherwise) and its model loaded:
    (the box, GrainFilter, and the Sampler)."""
    from sandgen.catalog.queries import FilterError, parse_box
    from sandgen.model.samplers import SAMPLERS
    from sandgen.runtime import load_sampler

    if n < 1:
        fail("--n must be at least 1")
    if sampler is not None and sampler not in SAMPLERS:
        fail(f"unknown sampler {sampler!r}: one of {', '.join(SAMPLERS)}")
    if steps is not None and not 1 <= steps <= 1000:
        fail("--steps must be in 1..1000")
    if backend not in ("onnx", "torch"):
        fail(f"unknown backend {backend!r}: onnx or torch")
    try:
        box = parse_box(d_range, cfe, convexity)
    except FilterError as exc:
        fail(str(exc))
    if backend == "torch":
        need("torch", "--backend torch")
    try:
        return box, load_sampler(model, backend=backend, threads=threads)
    except (FileNotFoundError, ValueError) as exc:
        fail(str(exc))


def _generated(smp, box, n, seed, steps, sampler, batch_size):
    """The grains of `generate`: (grains, the targeted report or {}, the shortfall message or None); aimed
    at the box when it names a range (fails when no grain lands inside)."""
    from sandgen.runtime.pipeline import make_grains
    from sandgen.runtime.targeted import make_targeted_grains

    if not box.as_params():
        return make_grains(smp, n, seed, steps=steps, sampler_name=sampler, batch_size=batch_size,
                           progress=progress_enabled()), {}, None
    try:
        found = make_targeted_grains(smp, box, n, seed, steps=steps, sampler_name=sampler, batch_size=batch_size,
                                     progress=progress_enabled())
    except ValueError as exc:  # an unconditional model, a box without training grains
        fail(str(exc))
    shortfall = found.shortfall(n)
    if not found.grains:
        fail(shortfall, code=1)
    return found.grains, {"box": box.as_params(), **found.report()}, shortfall


def generate_cmd(
    n: int = typer.Option(..., "--n", help="Number of grains."),
    seed: int = typer.Option(0, "--seed", help="Seed: same seed, same grains (whatever the backend)."),
    out: Path = typer.Option(..., "--out", help="Grain folder to write."),
    steps: Optional[int] = typer.Option(None, "--steps", help="Sampling steps K (default from model.json)."),
    sampler: Optional[str] = typer.Option(None, "--sampler", help="ancestral, respaced or ddim (default from model.json)."),
    backend: str = typer.Option("onnx", "--backend", help="onnx (default) or torch (reference)."),
    model: Optional[Path] = typer.Option(None, "--model", help="Model directory (default: the shipped model)."),
    d_range: Optional[str] = typer.Option(None, "--d", help="Box: D range LO:HI in mm (an empty side is open: 0.2:)."),
    cfe: Optional[str] = typer.Option(None, "--cfe", help="Box: C/F/E region C_LO:C_HI,F_LO:F_HI,E_LO:E_HI (empty sides open)."),
    convexity: Optional[str] = typer.Option(None, "--convexity", help="Box: convexity range LO:HI."),
    batch_size: int = typer.Option(128, help="Grains per network call."),
    threads: Optional[int] = typer.Option(None, help="Backend threads (default: the backend's)."),
    as_json: bool = typer.Option(False, "--json", help="Print one JSON document."),
) -> None:
    """Generate grains: sample latents, decode, back to mm, mesh, measure; write a grain folder.

    With a box (--d, --cfe, --convexity) a conditional model aims at it and only grains inside it are
    written, up to 20 attempts per grain; fewer than --n after that cap: those found are written and
    the command exits with status 1 and the yield reached."""
    import time

    from sandgen.data.folder import manifest_descriptors, write_grain_folder
    from sandgen.geometry.stats import summary

    box, smp = _generation_setup(n, sampler, steps, backend, d_range, cfe, convexity, model, threads)
    started = time.perf_counter()
    grains, targeted, shortfall = _generated(smp, box, n, seed, steps, sampler, batch_size)
    wall = time.perf_counter() - started
    names = [f"gen_{seed}_{g.sample_index:06d}" for g in grains]
    meta = {"kind": "generated", "model_version": smp.model_version, "model_dir": str(smp.model_dir), "seed": seed,
            "sampler": sampler or smp.default_sampler, "steps": steps or smp.default_steps, "backend": backend, **targeted}
    write_grain_folder(out, names, [(g.vertices, g.faces) for g in grains], meta,
                       extra_columns={"outcome": [g.outcome for g in grains], "sample_index": [g.sample_index for g in grains]},
                       metrics=[g.metrics for g in grains])
    m = [g.metrics for g in grains]
    stats = summary([r["D"] for r in m], [r["C"] for r in m], [r["F"] for r in m], [r["E"] for r in m],
                    descriptors=manifest_descriptors(m))
    result = {**meta, "out": str(out), "count": len(grains), "wall_s": round(wall, 2),
              "outcomes": {o: sum(g.outcome == o for g in grains) for o in sorted({g.outcome for g in grains})}, **stats}
    text = f"wrote {len(grains)} grains to {out} in {wall:.1f} s (mean D {stats['size']['mean']:.4f} mm)"
    if targeted:
        text += (f"; {targeted['attempts']} attempts, {targeted['hits']} inside the box "
                 f"(yield {100 * targeted['yield']:.1f} %)")
    emit(result, as_json, text)
    if shortfall:
        fail(shortfall, code=1)


def compare_cmd(
    generated: Path = typer.Argument(..., help="Grain folder of generated grains."),
    reference: Optional[Path] = typer.Argument(None, help="Grain folder of the reference (training) grains."),
    real: Optional[str] = typer.Option(None, "--real", help="Also compare the Sand Atlas descriptors with real sand: ottawa."),
    grains: int = typer.Option(256, help="Grains per set in the point-cloud metrics."),
    points: int = typer.Option(256, help="Points per grain in the point-cloud metrics."),
    heldout: Optional[Path] = typer.Option(None, help="Held-out grains (not trained on) for the memorisation baseline."),
    plots: Optional[Path] = typer.Option(None, help="Folder for gradation.png and ternary.png."),
    seed: int = typer.Option(0, help="Subsampling seed."),
    card: Optional[Path] = typer.Option(None, "--card", help="Model directory whose model.json records these figures (evaluation block)."),
    as_json: bool = typer.Option(False, "--json", help="Print one JSON document."),
) -> None:
    """Compare generated grains with reference grains (the paper's tables, KS, MMD/COV/1-NNA-CD,
    memorisation, Sand Atlas descriptors, the classifier two-sample test) and/or with real sand
    (--real: the descriptors and their KS)."""
    from sandgen.data.folder import manifest_descriptors, read_manifest
    from sandgen.data.sand_atlas import REFERENCES, load_reference
    from sandgen.geometry.stats import compare_descriptors
    if reference is not None:
        need("torch", "compare")  # the point-cloud metrics; the descriptors alone need no torch

    if reference is None and real is None:
        fail("give a REFERENCE grain folder, --real ottawa, or both")
    if real is not None and real not in REFERENCES:
        fail(f"unknown real sand {real!r}: one of {', '.join(REFERENCES)}")
    if card is not None and reference is None:
        fail("--card records a comparison with a REFERENCE grain folder")
    for d in (generated, *([reference] if reference else []), *([heldout] if heldout else [])):
        if not (d / "manifest.csv").is_file():
            fail(f"{d} is not a grain folder (no manifest.csv)")
    if grains < 2 or points < 1:
        fail("--grains must be at least 2 and --points at least 1")
    res: dict = {"generated_dir": str(generated)}
    if reference is not None:
        from sandgen.model.evaluation import compare_folders

        try:
            res = compare_folders(generated, reference, n_grains=grains, n_points=points, seed=seed, heldout=heldout, plots=plots)
        except (ValueError, FileNotFoundError) as exc:
            fail(str(exc))
    if real is not None:
        _, rows = read_manifest(generated)
        gen = manifest_descriptors(rows)
        if not gen:
            fail(f"{generated} has no Sand Atlas descriptor columns (a folder written before they were measured)")
        info, atlas = load_reference(real)
        res["real"] = {"source": info, **compare_descriptors(gen, atlas)}
    if card is not None:
        from sandgen.model.card import read_card, update_card

        if not read_card(card):
            fail(f"{card} has no model.json")
        meta, _ = read_manifest(generated)
        update_card(card, evaluation={
            "generation": {k: meta.get(k) for k in ("count", "seed", "sampler", "steps", "backend", "model_version")},
            "reference": {"dir": str(reference), "count": res["reference"]["count"]},
            **{k: res[k] for k in ("generated", "reference", "size_rel_diff", "shape_abs_diff", "acceptance", "chance",
                                   "ks", "point_cloud", "memorisation",
                                   *(k for k in ("descriptors", "c2st") if k in res))}})
    text = [_compare_text(res)] if reference is not None else []
    if real is not None:
        text.append(descriptor_table(res["real"], f"real sand: {res['real']['source']['title']}"))
    emit(res, as_json, "\n".join(text))


def descriptor_table(cmp: dict, reference_label: str) -> str:
    """The Sand Atlas descriptor lines of a compare_descriptors result."""
    lines = [f"descriptors against {reference_label}", f"{'median':<12}{'reference':>12}{'generated':>12}{'gap':>10}{'KS':>8}{'KS 0.1%':>9}"]
    for k, gap in cmp["median_diff"].items():
        ks = cmp["ks"][k]
        lines.append(f"{k:<12}{cmp['reference'][f'{k}_median']:>12.3f}{cmp['generated'][f'{k}_median']:>12.3f}{gap:>+10.3f}"
                     f"{ks['statistic']:>8.3f}{ks['critical_0.1%']:>9.3f}")
    return "\n".join(lines)


def _compare_text(res: dict) -> str:
    """The side-by-side table of `sandgen compare`."""
    lines = [f"{'statistic':<12}{'reference':>12}{'generated':>12}{'gap':>10}"]
    for k, gap in res["size_rel_diff"].items():
        lines.append(f"{k:<12}{res['reference']['size'][k]:>12.4f}{res['generated']['size'][k]:>12.4f}{100 * gap:>9.1f}%")
    for k, gap in res["shape_abs_diff"].items():
        lines.append(f"{k:<12}{res['reference']['shape'][k]:>12.3f}{res['generated']['shape'][k]:>12.3f}{gap:>+10.3f}")
    g = res["generated"]["size"]
    lines.append(f"outside the reference D range: {g['out_of_range']} ({g['out_of_range_pct']:.2f} %)")
    lines.append("KS: " + ", ".join(f"{k} {v['statistic']:.3f}" for k, v in res["ks"].items()))
    if "descriptors" in res:
        lines.append(descriptor_table(res["descriptors"], "the reference grains"))
    pc = res["point_cloud"]
    lines.append(f"MMD-CD {pc['mmd_cd']:.3e} mm^2, COV-CD {100 * pc['cov_cd']:.1f} %, 1-NNA-CD {100 * pc['nna_cd']:.1f} %")
    if "c2st" in res:
        c = res["c2st"]
        lines.append(f"two-sample test: a classifier tells them apart {100 * c['accuracy']:.1f} % of the time "
                     f"(chance's 99.9 % bound {100 * c['bound']:.1f} %: {'pass' if c['passed'] else 'FAIL'}); "
                     "largest feature gaps " + ", ".join(f"{n} {g:.2f} sd" for n, g in c["top_features"][:3]))
    mem = res["memorisation"]
    lines.append(f"memorisation: nearest-training-grain CD median {mem['generated_nn_cd_median']:.3e} vs "
                 f"{mem['baseline_nn_cd_median']:.3e} ({mem['baseline']}), ratio {mem['ratio']:.2f}")
    acc = res["acceptance"]
    lines.append("acceptance: " + ("passed" if acc["passed"] else "FAILED on " + ", ".join(acc["failing"])))
    ch = res["chance"]
    lines.append(f"by chance alone ({ch['method']}, {ch['draws']} draws), an ideal generator passes the size acceptance in "
                 f"{100 * ch['p_size_acceptance']:.0f} % of draws (none out of range {100 * ch['p_none_out_of_range']:.0f} %, "
                 f"min within {100 * ch['p_within_tolerance']['min']:.0f} %, max {100 * ch['p_within_tolerance']['max']:.0f} %)")
    return "\n".join(lines)


def register(app: typer.Typer, bench: typer.Typer) -> None:
    """Add this area's commands to the main app and the bench group."""
    app.add_typer(train_app, name="train")
    app.command("export")(export_cmd)
    app.command("generate")(generate_cmd)
    app.command("compare")(compare_cmd)
    _register_bench(bench)


def bench_sampling_cmd(
    model: Optional[Path] = typer.Option(None, "--model", help="Model directory (default: the shipped model)."),
    reference: Path = typer.Option(Path("data/f50"), "--reference", help="Training grains for the quality curve."),
    n: int = typer.Option(512, "--n", help="Grains generated per K for the quality curve."),
    ks: str = typer.Option("250,100,50,25,10", "--ks", help="Comma-separated step counts K."),
    samplers: Optional[str] = typer.Option(None, "--samplers", help="Comma-separated samplers for the curve (default: the model's)."),
    threads: int = typer.Option(1, help="Threads for both backends (the same for a fair ratio)."),
    timing_steps: int = typer.Option(3, help="Timed U-Net steps of the paper's method."),
    batch: int = typer.Option(128, "--batch", min=1, max=1024,
                              help="Batch size of both timings (the paper's is 128)."),
    seed: int = typer.Option(0, help="Sampling seed."),
    write_card: bool = typer.Option(False, help="Store the suggested default K and the figures in model.json."),
    as_json: bool = typer.Option(False, "--json", help="Print one JSON document."),
) -> None:
    """Per-grain sampling cost: the paper's method (torch U-Net, ancestral 1,000 steps) against the
    default (onnxruntime, K steps), side by side in this run, and quality against K."""
    need("torch", "bench sampling")
    from services.bench.sampling import bench_sampling

    try:
        k_list = [int(k) for k in ks.split(",") if k.strip()]
    except ValueError:
        fail(f"--ks must be comma-separated integers, got {ks!r}")
    if not k_list or any(not 1 <= k <= 1000 for k in k_list):
        fail("--ks values must be in 1..1000")
    if not (reference / "manifest.csv").is_file():
        fail(f"{reference} is not a grain folder (make it with: sandgen synth --n 1542 --seed 0 --out {reference})")
    try:
        res = bench_sampling(model, reference, n=n, ks=k_list, samplers=samplers.split(",") if samplers else None,
                             threads=threads, timing_steps=timing_steps, seed=seed, write_card=write_card,
                             progress=progress_enabled(), batch=batch)
    except (ValueError, FileNotFoundError) as exc:
        fail(str(exc))
    lines = [f"paper method (torch U-Net, ancestral 1000): {res['paper']['per_step_s']:.3f} s/step at batch {res['paper']['batch_size']}, "
             f"{res['paper']['per_grain_s']:.3f} s/grain",
             f"default ({res['default']['backend']}, {res['default']['sampler']} K={res['default']['steps']}): "
             f"{res['default']['per_grain_s']:.5f} s/grain; ratio {res['ratio']:.0f}x"]
    for row in res["curve"]:
        lines.append(f"  {row['sampler']:>9} K={row['steps']:<4} {row['per_grain_s']:.5f} s/grain  worst size gap "
                     f"{100 * row['worst_size_gap']:.1f}%  worst shape gap {row['worst_shape_gap']:.3f}  "
                     f"out of range {row['out_of_range']}  KS(D) {row['ks_D']:.3f}  passed {row['passed']}")
    lines.append(f"suggested default: {res['suggested']['sampler']} K={res['suggested']['steps']}")
    emit(res, as_json, "\n".join(lines))


README_MARKS = ("<!-- fidelity table: begin -->", "<!-- fidelity table: end -->")


def _replace_marked(path: Path, table: str, command: str) -> None:
    """Put the table between the README's fidelity marks (the marks must be there)."""
    text = path.read_text(encoding="utf-8")
    begin, end = README_MARKS
    if begin not in text or end not in text:
        fail(f"{path} has no {begin} ... {end} block to fill")
    head, rest = text.split(begin, 1)
    _, tail = rest.split(end, 1)
    path.write_text(f"{head}{begin}\n`{command}`:\n\n{table}\n{end}{tail}", encoding="utf-8")


def bench_fidelity_cmd(
    seeds: str = typer.Option(..., "--seeds", help="Comma-separated evaluation seeds that no training or tuning used."),
    model: Optional[Path] = typer.Option(None, "--model", help="Model directory (default: the shipped model)."),
    reference: Path = typer.Option(Path("data/f50"), "--reference", help="The model's training grains."),
    n: int = typer.Option(1536, "--n", help="Grains generated per seed."),
    backend: str = typer.Option("onnx", "--backend", help="onnx | torch"),
    threads: Optional[int] = typer.Option(None, "--threads", help="Compute threads."),
    c2st_permutations: int = typer.Option(5, "--c2st-permutations", help="Label permutations of the two-sample test's null."),
    readme: Optional[Path] = typer.Option(None, "--readme", help="Write the table into this file's fidelity block."),
    out: Optional[Path] = typer.Option(None, "--out", help="Write the report here as JSON too."),
    as_json: bool = typer.Option(False, "--json", help="Print one JSON document."),
) -> None:
    """The fidelity acceptance, measured: per seed the KS of D, C, F, E, V/D^3, convexity and true
    sphericity against their 0.1 % critical value, the size statistics against chance's 99.9 % band,
    the out-of-range count, the classifier two-sample test; and the decoder on the validation grains."""
    need("torch", "bench fidelity")  # the autoencoder's encoder for the decoder block
    from sandgen.jsonio import to_json
    from sandgen.model.fidelity import markdown_table
    from services.bench.fidelity import bench_fidelity

    try:
        seed_list = [int(s) for s in seeds.split(",") if s.strip()]
    except ValueError:
        fail(f"--seeds must be comma-separated integers, got {seeds!r}")
    if not (reference / "manifest.csv").is_file():
        fail(f"{reference} is not a grain folder (make it with: sandgen synth --n 1542 --seed 0 --out {reference})")
    try:
        res = bench_fidelity(model, reference, seed_list, n=n, backend=backend, threads=threads,
                             c2st_permutations=c2st_permutations, progress=progress_enabled())
    except (ValueError, FileNotFoundError, RuntimeError) as exc:
        fail(str(exc))
    table = markdown_table(res)
    if out is not None:
        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_text(to_json(res) + "\n", encoding="utf-8")
    if readme is not None:
        _replace_marked(readme, table, f"sandgen bench fidelity --seeds {seeds} --n {n} --reference {reference}")
    emit(res, as_json, table)


def bench_latents_cmd(
    model: Optional[Path] = typer.Option(None, "--model", help="Model directory (default: the shipped model)."),
    reference: Path = typer.Option(Path("data/f50"), "--reference", help="The model's training grains."),
    n: int = typer.Option(768, "--n", help="Latents generated with the model's default sampler."),
    seed: int = typer.Option(5, "--seed", help="Seed of the generated and re-noised latents."),
    renoise: str = typer.Option("250,500,750,999", "--renoise", help="Comma-separated re-noising steps t*."),
    n_renoise: int = typer.Option(512, "--n-renoise", help="Training latents re-noised per step."),
    backend: str = typer.Option("onnx", "--backend", help="onnx | torch"),
    threads: Optional[int] = typer.Option(None, "--threads", help="Compute threads."),
    as_json: bool = typer.Option(False, "--json", help="Print one JSON document."),
) -> None:
    """Where the spread is lost: generated latents' spread by channel group against the training
    latents', and training latents noised to t* and denoised back."""
    need("torch", "bench latents")  # the autoencoder's encoder
    from services.bench.latents import bench_latents

    try:
        steps = tuple(int(t) for t in renoise.split(",") if t.strip())
    except ValueError:
        fail(f"--renoise must be comma-separated integers, got {renoise!r}")
    if not (reference / "manifest.csv").is_file():
        fail(f"{reference} is not a grain folder (make it with: sandgen synth --n 1542 --seed 0 --out {reference})")
    try:
        res = bench_latents(model, reference, n=n, seed=seed, t_stars=steps, n_renoise=n_renoise, backend=backend,
                            threads=threads, progress=progress_enabled())
    except (ValueError, FileNotFoundError) as exc:
        fail(str(exc))

    def line(label: str, r: dict) -> str:
        parts = [f"{k} {v['spread_ratio_median']:.3f} ({v['channels']})" for k, v in r.items()
                 if isinstance(v, dict) and v["spread_ratio_median"] is not None]
        return f"{label}: spread ratio by group " + ", ".join(parts) + f"; distance to mean {r['distance_to_mean_ratio']:.3f}"

    lines = [line(f"generated ({n}, seed {seed})", res["generated_spread"])]
    lines += [line(f"re-noised to t*={t}", r) for t, r in res["renoised"]["by_step"].items()]
    emit(res, as_json, "\n".join(lines))


def bench_conditional_cmd(
    model: Optional[Path] = typer.Option(None, "--model", help="Conditional model directory (default: the shipped model)."),
    training: Path = typer.Option(Path("data/f50"), "--training", help="The model's training grains (memorisation)."),
    n: int = typer.Option(200, "--n", help="In-box grains wanted per range."),
    unconditional_n: int = typer.Option(3072, "--unconditional-n", help="Grains of the unconditional draw."),
    reference_n: int = typer.Option(100_000, "--reference-n", help="Grains of the synthetic reference."),
    reference_seed: int = typer.Option(7001, "--reference-seed", help="Seed of the synthetic reference (no training used it)."),
    seed: int = typer.Option(4242, "--seed", help="Seed of the draws."),
    ranges: str = typer.Option("ABCDEF", "--ranges", help="Which of the paper's ranges A..F."),
    cache: Optional[Path] = typer.Option(Path("out/conditional_reference.npz"), "--cache", help="Cache of the reference's descriptors ('' for none)."),
    backend: str = typer.Option("onnx", "--backend", help="onnx | torch"),
    threads: Optional[int] = typer.Option(None, "--threads", help="Compute threads."),
    out: Optional[Path] = typer.Option(None, "--out", help="Write the report here as JSON too."),
    as_json: bool = typer.Option(False, "--json", help="Print one JSON document."),
) -> None:
    """Targeted against unconditional generation on the paper's ranges A..F: yield, cost per in-box
    grain, KS against a large synthetic reference's in-box grains, and memorisation."""
    need("torch", "bench conditional")  # the Chamfer distances of the memorisation figure
    from sandgen.jsonio import to_json
    from services.bench.conditional import RANGES, bench_conditional, markdown_table

    if not ranges or set(ranges) - set(RANGES):
        fail(f"--ranges must be letters of {RANGES}, got {ranges!r}")
    if not (training / "manifest.csv").is_file():
        fail(f"{training} is not a grain folder (make it with: sandgen synth --n 1542 --seed 0 --out {training})")
    if cache is not None and not str(cache):
        cache = None
    try:
        res = bench_conditional(model, training, n=n, unconditional_n=unconditional_n, reference_n=reference_n,
                                reference_seed=reference_seed, seed=seed, ranges=ranges, cache=cache,
                                backend=backend, threads=threads, progress=progress_enabled())
    except (ValueError, FileNotFoundError) as exc:
        fail(str(exc))
    if out is not None:
        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_text(to_json(res) + "\n", encoding="utf-8")
    emit(res, as_json, markdown_table(res))


def _register_bench(bench: typer.Typer) -> None:
    bench.command("sampling")(bench_sampling_cmd)
    bench.command("fidelity")(bench_fidelity_cmd)
    bench.command("latents")(bench_latents_cmd)
    bench.command("conditional")(bench_conditional_cmd)
