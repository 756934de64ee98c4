"""The default sampler of a conditional model: an empty mask, or descriptors drawn from the training
grains and given (card `sampling.unconditional`), each grain scaled to its drawn D."""

import json
import shutil

import numpy as np
import pytest

from sandgen.model.condition import draw_targets
from sandgen.runtime import load_sampler
from sandgen.runtime.pipeline import make_grains


def _with_mode(tiny_model_dir, tmp_path, mode):
    model_dir = tmp_path / mode
    shutil.copytree(tiny_model_dir, model_dir)
    card = json.loads((model_dir / "model.json").read_text())
    card["sampling"]["unconditional"] = mode
    (model_dir / "model.json").write_text(json.dumps(card))
    return load_sampler(model_dir)


def test_drawn_descriptors_give_every_grain_its_drawn_size(tiny_model_dir, tmp_path):
    sampler = _with_mode(tiny_model_dir, tmp_path, "drawn_descriptors")
    grains = make_grains(sampler, 6, seed=4)
    targets = draw_targets(sampler.condition, None, 6, np.random.default_rng(4), groups=np.ones(3, bool))
    assert targets.mask.all()
    np.testing.assert_allclose([g.metrics["D"] for g in grains], targets.values[:, 0], rtol=1e-5)
    again = make_grains(sampler, 6, seed=4)
    np.testing.assert_array_equal(grains[0].vertices, again[0].vertices)
    plain = make_grains(_with_mode(tiny_model_dir, tmp_path, "empty_mask"), 6, seed=4)
    assert not np.allclose([g.metrics["D"] for g in plain], targets.values[:, 0], rtol=1e-3)


def test_an_unknown_mode_is_a_clear_error(tiny_model_dir, tmp_path):
    with pytest.raises(ValueError, match="sampling.unconditional"):
        make_grains(_with_mode(tiny_model_dir, tmp_path, "sometimes"), 2, seed=0)
