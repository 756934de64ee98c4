"""The shipped model (artifacts/models/f50-cpu) as users get it: it loads, generates closed grains in
its training range, both backends agree, and the README's demo commands run."""

import json
import os
import re
import shlex
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from sandgen.model.card import read_card
from sandgen.runtime.pipeline import make_grains

ROOT = Path(__file__).resolve().parents[2]
SHIPPED = ROOT / "artifacts" / "models" / "f50-cpu"


@pytest.fixture(scope="module")
def grains_by_backend():
    return {backend: make_grains(None, 16, seed=7, steps=50, backend=backend, model_dir=SHIPPED)
            for backend in ("onnx", "torch")}


def test_shipped_model_generates_closed_grains_in_its_training_range(grains_by_backend):
    size = read_card(SHIPPED)["evaluation"]["reference"]["size"]  # the training grains' sizes
    for grains in grains_by_backend.values():
        assert len(grains) == 16 and [g.sample_index for g in grains] == list(range(16))
        assert all(g.metrics["watertight"] and g.outcome != "failed" for g in grains)
        d = np.array([g.metrics["D"] for g in grains])
        assert ((d >= size["min"]) & (d <= size["max"])).all(), d


def test_shipped_model_backends_agree(grains_by_backend):
    onnx_grains, torch_grains = grains_by_backend["onnx"], grains_by_backend["torch"]
    points = np.stack([g.points for g in onnx_grains]), np.stack([g.points for g in torch_grains])
    assert np.abs(points[0] - points[1]).max() < 1e-4 * float(np.abs(points[0]).max())
    d_onnx, d_torch = (np.array([g.metrics["D"] for g in grains]) for grains in (onnx_grains, torch_grains))
    np.testing.assert_allclose(d_onnx, d_torch, rtol=1e-4)


def _demo_commands() -> list[list[str]]:
    """The commands of the Makefile's `demo` target (what the README's quick start runs)."""
    text = (ROOT / "Makefile").read_text()
    body = re.search(r"^demo:.*\n((?:\t.*\n)+)", text, re.M).group(1)
    return [shlex.split(line.strip().replace("$(BIN)/", "")) for line in body.splitlines()]


def test_the_demo_commands_run(tmp_path):
    commands = _demo_commands()
    assert [c[:2] for c in commands] == [["sandgen", "generate"], ["sandgen", "stats"]]
    for command in commands:
        args = [tmp_path / "demo" if a == "out/demo" else a for a in command[1:]]
        env = {k: v for k, v in os.environ.items() if k != "SANDGEN_MODEL_DIR"}  # the default model, as users get it
        run = subprocess.run([sys.executable, "-m", "services.cli", *map(str, args)], capture_output=True,
                             text=True, timeout=600, env=env)
        assert run.returncode == 0, run.stderr
    assert "D10" in run.stdout
    meta = json.loads((tmp_path / "demo" / "meta.json").read_text())
    assert meta["count"] == 64 and len(list((tmp_path / "demo" / "grains").glob("*.ply"))) == 64
