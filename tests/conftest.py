"""Session fixtures shared by every test area.

grain_folder
    A grain folder (sandgen.data.folder format) of 48 synthetic F50-like grains, seed 1, written
    once per session by the geometry area's generator (sandgen.data.synth). Read-only: copy it
    before changing anything in it.
tiny_model_dir
    A complete model directory (model.json, autoencoder.pt, denoiser.pt, decoder.onnx,
    denoiser.onnx, node2vec.npy) trained on grain_folder with the `tiny` preset (2 autoencoder
    epochs, 30 diffusion steps) and exported to ONNX, in seconds. Its grains are not realistic;
    it exercises every code path of sampling, decoding, meshing and storage. Default sampler DDIM,
    10 steps. Its denoiser is conditional (targeted generation), with weak conditioning.
    Read-only: copy it before changing anything in it.
unconditional_tiny_model_dir
    The tiny model with its denoiser retrained unconditionally (`train_diffusion(conditional=False)`)
    and exported again.
two_sand_models
    A models folder of two tiny fits (`sandgen fit --preset tiny`, one evaluation seed) from sands of
    different kinds, `standin` and `angular`, each from 24 grains of its family (sandgen.data.families,
    STL in µm as scans arrive), each with its training/ folder and report card. Their shapes
    match neither sand (tiny models); their sizes keep each sand's (angular grains are about three
    times larger). Read-only: copy a model before changing anything in it.
tiny_boxes
    GrainFilter boxes against the tiny model's training grains: `wide` (D between their 20th and 80th
    percentiles: every grain scaled to its target D lands inside, so targeted jobs fill up) and
    `narrow` (C, F, E and convexity within 0.002 of one training grain's: reachable, but the model
    practically never hits it, so targeted jobs reach their attempt cap).
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from sandgen.testing.reliability import RELIABILITY_AREAS, record_test_report


# Starlette's TestClient sends `Host: testserver`; the API accepts only loopback names by default
# (tests of the Host check set SANDGEN_ALLOWED_HOSTS themselves).
os.environ.setdefault("SANDGEN_ALLOWED_HOSTS", "testserver,localhost,127.0.0.1,[::1]")


#: Test folders whose modules share one resource (integration: a Redis database on 6379; dem: the
#: session's Blender pour), so their modules run one after another on one worker of a parallel run.
SHARED_RESOURCE_FOLDERS = ("tests/integration/", "tests/dem/")
#: Marks of long modules: their groups are handed out first, so that none of them ends a parallel run alone.
LONG_MARKS = ("slow", "faults", "integration")


@pytest.hookimpl(tryfirst=True)
def pytest_collection_modifyitems(config, items):
    """Groups for `pytest -n N --dist loadgroup` (make test): each module is one group, so its module
    fixtures are built once, on one worker; the modules of a SHARED_RESOURCE_FOLDERS folder are one.
    The groups holding a LONG_MARKS module come first (the order within each group is kept)."""
    groups = {}
    for item in items:
        path = item.nodeid.split("::", 1)[0]
        groups[item] = next((folder for folder in SHARED_RESOURCE_FOLDERS if path.startswith(folder)), path)
        item.add_marker(pytest.mark.xdist_group(groups[item]))
    long = {groups[item] for item in items if any(item.get_closest_marker(m) for m in LONG_MARKS)}
    items.sort(key=lambda item: groups[item] not in long)


def pytest_runtest_logreport(report):
    """Record each reliability test's outcome, so a failing one shows in the report as a failure."""
    record_test_report(report, RELIABILITY_AREAS)


@pytest.fixture(scope="session")
def grain_folder(tmp_path_factory) -> Path:
    from sandgen.data.folder import write_grain_folder
    from sandgen.data.synth import synth_grains

    out = tmp_path_factory.mktemp("grains") / "synthetic"
    verts, faces = synth_grains(48, seed=1)
    write_grain_folder(out, [f"grain_{i:05d}" for i in range(len(verts))], [(v, faces) for v in verts],
                       {"kind": "synthetic", "seed": 1})
    return out


@pytest.fixture(scope="session")
def tiny_model_dir(grain_folder, tmp_path_factory) -> Path:
    from services.trainer.autoencoder import train_autoencoder
    from services.trainer.diffusion import train_diffusion
    from services.trainer.export import export_model

    root = tmp_path_factory.mktemp("tiny_model")
    model_dir, run_dir = root / "model", root / "runs"
    train_autoencoder(grain_folder, model_dir, preset="tiny", run_dir=run_dir, progress=False)
    train_diffusion(grain_folder, model_dir, preset="tiny", run_dir=run_dir, progress=False)
    export_model(model_dir)
    return model_dir


@pytest.fixture(scope="session")
def unconditional_tiny_model_dir(tiny_model_dir, grain_folder, tmp_path_factory) -> Path:
    import shutil

    from services.trainer.diffusion import train_diffusion
    from services.trainer.export import export_model

    root = tmp_path_factory.mktemp("tiny_unconditional")
    model_dir = root / "model"
    shutil.copytree(tiny_model_dir, model_dir)
    train_diffusion(grain_folder, model_dir, preset="tiny", run_dir=root / "runs", conditional=False, progress=False)
    export_model(model_dir)
    return model_dir


@pytest.fixture(scope="session")
def two_sand_models(tmp_path_factory) -> Path:
    from sandgen.data.families import generate_family, write_stl_folder
    from services.trainer.fit import fit

    root = tmp_path_factory.mktemp("two_sands")
    folder = root / "models"
    for name in ("standin", "angular"):
        vertices, faces = generate_family(name, 24, seed=3)
        write_stl_folder(root / f"{name}-scans", name, 3, vertices, faces)
        fit(root / f"{name}-scans", folder / name, unit="um", preset="tiny", seeds=(11,), report_n=20, progress=False)
    return folder


@pytest.fixture(scope="session")
def tiny_boxes(tiny_model_dir) -> dict:
    import numpy as np

    from sandgen.catalog.queries import GrainFilter
    from sandgen.model.card import read_card
    from sandgen.model.condition import load_space

    reference = load_space(tiny_model_dir, read_card(tiny_model_dir)).reference  # D C F E convexity
    d_lo, d_hi = np.percentile(reference[:, 0], [20, 80])
    grain = reference[np.argsort(reference[:, 0])[len(reference) // 2]]
    near = {f"{axis}_{side}": float(value + sign * 0.002) for axis, value in zip(("c", "f", "e", "convexity"), grain[1:])
            for side, sign in (("min", -1), ("max", 1))}
    return {"wide": GrainFilter(d_min=float(d_lo), d_max=float(d_hi)), "narrow": GrainFilter(**near)}
