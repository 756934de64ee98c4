"""`sandgen generate` with a box (--d, --cfe, --convexity) on the tiny conditional model."""

import json

import pytest
from typer.testing import CliRunner

from sandgen.data.folder import read_grain_folder
from services.cli.main import app

runner = CliRunner()


def _generate(model_dir, out, *args):
    return runner.invoke(app, ["generate", "--seed", "3", "--model", str(model_dir), "--out", str(out), *args])


def test_generate_with_a_box_writes_only_grains_inside_it(tiny_model_dir, tiny_boxes, tmp_path):
    box, out = tiny_boxes["wide"], tmp_path / "g"
    res = _generate(tiny_model_dir, out, "--n", "4", "--d", f"{box.d_min}:{box.d_max}", "--json")
    assert res.exit_code == 0, res.output
    doc = json.loads(res.stdout)
    assert doc["count"] == 4 and doc["box"] == {"d_min": box.d_min, "d_max": box.d_max}
    assert doc["attempts"] >= doc["hits"] >= 4 and doc["yield"] == pytest.approx(doc["hits"] / doc["attempts"], abs=1e-4)
    folder = read_grain_folder(out)
    assert folder.meta["box"] == doc["box"] and len(folder.names) == 4
    assert all(box.d_min <= row["D"] <= box.d_max for row in folder.manifest)
    res = _generate(tiny_model_dir, tmp_path / "open", "--n", "2", "--d", f"{box.d_min}:")  # an open side
    assert res.exit_code == 0 and "inside the box (yield" in res.output


def test_generate_at_the_attempt_cap_exits_non_zero_with_the_yield(tiny_model_dir, tiny_boxes, tmp_path):
    b = tiny_boxes["narrow"]
    cfe = ",".join(f"{getattr(b, f'{a}_min')}:{getattr(b, f'{a}_max')}" for a in "cfe")
    res = _generate(tiny_model_dir, tmp_path / "g", "--n", "2", "--cfe", cfe,
                    "--convexity", f"{b.convexity_min}:{b.convexity_max}")
    assert res.exit_code == 1
    assert "attempt cap reached: 0 of 2 grains inside the box after 40 attempts (yield 0.0 %)" in res.output
    assert not (tmp_path / "g").exists()  # nothing found, nothing written


@pytest.mark.parametrize("args, message", [
    (["--d", "0.3:0.2"], "d_min (0.3) is greater than d_max (0.2)"),
    (["--d", "-0.1:"], "d_min must be >= 0"),
    (["--d", "0.2"], "the D range must be LO:HI"),
    (["--cfe", "0.2:1.3,,"], "c_max must lie in [0, 1]"),
    (["--convexity", "0.9:0.8"], "convexity_min (0.9) is greater than convexity_max (0.8)"),
    (["--d", "5:6"], "no training grain of the model lies in this box; the model knows D_mm"),
])
def test_generate_refuses_a_bad_box_and_writes_nothing(tiny_model_dir, tmp_path, args, message):
    res = _generate(tiny_model_dir, tmp_path / "g", "--n", "2", *args)
    assert res.exit_code == 2 and message in res.output
    assert not (tmp_path / "g").exists()


def test_generate_refuses_a_box_for_an_unconditional_model(unconditional_tiny_model_dir, tmp_path):
    res = _generate(unconditional_tiny_model_dir, tmp_path / "g", "--n", "2", "--d", "0.2:")
    assert res.exit_code == 2 and "is unconditional" in res.output
    assert not (tmp_path / "g").exists()
