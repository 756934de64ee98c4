"""`sandgen fit`: meshes in, a served model with its report card out; resumption; refused input."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from sandgen.data.folder import read_grain_folder
from sandgen.geometry.io import write_mesh
from services.cli.main import app
from services.trainer.fit import FitError, check_sizes, fit

pytestmark = pytest.mark.slow  # a long module: a parallel run starts it early


def _scan_folder(grain_folder: Path, out: Path, count: int, scale: float = 1000.0) -> Path:
    """The first `count` grains as STL files in µm (as scans arrive), and one broken file."""
    folder = read_grain_folder(grain_folder)
    out.mkdir(parents=True)
    for name, (v, f) in list(zip(folder.names, folder.meshes))[:count]:
        write_mesh(out / f"{name}.stl", v * scale, f)
    (out / "broken.stl").write_bytes(b"solid broken\nnot a facet\n")
    return out


FIT_ARGS = dict(unit="um", preset="tiny", seeds=(11, 12, 13), report_n=12)


@pytest.fixture(scope="module")
def fitted(grain_folder, tmp_path_factory):
    """(scan folder, model directory, the command's JSON) of one `sandgen fit` on 30 scans and a broken file."""
    tmp = tmp_path_factory.mktemp("fit")
    src = _scan_folder(grain_folder, tmp / "scans", 30)
    model = tmp / "model"
    result = CliRunner().invoke(app, ["fit", str(src), "--out", str(model), "--unit", FIT_ARGS["unit"],
                                      "--preset", FIT_ARGS["preset"], "--seeds", "11,12,13",
                                      "--report-n", str(FIT_ARGS["report_n"]), "--json"])
    assert result.exit_code == 0, result.output
    return src, model, json.loads(result.stdout)


def test_fit_takes_meshes_to_a_model_with_its_report_card(fitted, tmp_path):
    src, model, state = fitted
    assert list(state["done"]) == ["import", "autoencoder", "denoiser", "export", "report"]
    imported = state["done"]["import"]
    assert imported["grains"] == 30 and imported["skipped"] == 1 and "broken.stl" in imported["errors"][0]["file"]
    training = read_grain_folder(model / "training")
    assert len(training.names) == 30 and training.meta["source_unit"] == "um"
    d_mm = np.array([r["D"] for r in training.manifest])
    assert 0.04 < np.median(d_mm) < 0.6  # µm files read back in mm
    report = json.loads((model / "report.json").read_text())
    assert [s["seed"] for s in report["seeds"]] == [11, 12, 13] and report["n"] == 12
    assert all("c2st" in s["checks"] and "sphericity" in s["checks"]["ks"] for s in report["seeds"])
    for plot in report["plots"].values():
        assert (model / plot).stat().st_size > 1000
    text = (model / "report.md").read_text()
    assert "Classifier two-sample test" in text and "](plots/ternary.png)" in text
    assert not (model / "checkpoints").exists()

    out = tmp_path / "gen"
    gen = CliRunner().invoke(app, ["generate", "--model", str(model), "--n", "4", "--seed", "0", "--out", str(out)])
    assert gen.exit_code == 0, gen.output
    assert len(read_grain_folder(out).names) == 4


def test_a_second_run_resumes_at_the_unfinished_step(fitted, tmp_path):
    src, fitted_model, first = fitted
    model = tmp_path / "model"
    shutil.copytree(fitted_model, model)
    state = json.loads((model / "fit.json").read_text())
    del state["done"]["report"]  # as if the fit had stopped during its report
    (model / "fit.json").write_text(json.dumps(state))
    (model / "report.json").unlink()
    weights = (model / "denoiser.pt").read_bytes()
    second = fit(src, model, progress=False, **FIT_ARGS)
    assert (model / "report.json").is_file() and (model / "denoiser.pt").read_bytes() == weights
    assert second["wall_s"]["denoiser"] == first["wall_s"]["denoiser"]
    assert list(second["done"]) == list(first["done"])
    with pytest.raises(FitError, match="other settings"):
        fit(src, model, progress=False, **{**FIT_ARGS, "unit": "mm"})


def test_too_few_grains_are_refused_with_the_count(grain_folder, tmp_path):
    src = _scan_folder(grain_folder, tmp_path / "scans", 6)
    result = CliRunner().invoke(app, ["fit", str(src), "--out", str(tmp_path / "m"), "--unit", "um", "--preset", "tiny"])
    assert result.exit_code == 2
    assert "6 grains to fit on (1 files broken): the tiny preset needs at least 20" in result.output


def test_mixed_and_wrong_units_are_refused():
    d = np.concatenate([np.linspace(0.1, 0.5, 40), 1000 * np.linspace(0.1, 0.5, 10)])
    with pytest.raises(FitError, match="mixed units"):
        check_sizes(d, "mm")
    with pytest.raises(FitError, match="try --unit um"):
        check_sizes(1000 * np.linspace(0.1, 0.5, 40), "mm")
    check_sizes(np.linspace(0.05, 0.9, 40), "mm")
