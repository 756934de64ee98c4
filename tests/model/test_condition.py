"""Conditions: features and their normalisation, the groups a box gives, target draws inside a box,
the training masks."""

import numpy as np
import pytest

from sandgen.catalog.queries import GrainFilter
from sandgen.geometry.metrics import cfe_from_tensor
from sandgen.model.condition import (ConditionSpace, UnreachableBox, box_groups, descriptor_values, draw_targets,
                                     features, inside, random_rotations, sizes_for_shapes,
                                     turned_tensors)
from services.trainer.diffusion import condition_masks


def _values(rng, n):
    c = rng.uniform(0.2, 0.7, n)
    f = rng.uniform(0.0, 1 - c)
    rows = [{"D": d, "C": a, "F": b, "E": 1 - a - b, "convexity": v}
            for d, a, b, v in zip(np.exp(rng.normal(np.log(0.22), 0.35, n)), c, f, rng.uniform(0.85, 0.97, n))]
    return descriptor_values(rows)


@pytest.fixture(scope="module")
def space():
    rng = np.random.default_rng(3)
    values = _values(rng, 400)
    return ConditionSpace.fit(values, turned_tensors(values, rng))


def test_turned_tensors_keep_c_f_e_and_turn_uniformly():
    rng = np.random.default_rng(1)
    values = _values(rng, 500)
    tensors = turned_tensors(values, rng)
    np.testing.assert_allclose(np.trace(tensors, axis1=1, axis2=2), 1.0, atol=1e-12)
    for got, want in zip(cfe_from_tensor(tensors), values[:, 1:4].T):
        np.testing.assert_allclose(got, want, atol=1e-9)
    r = random_rotations(rng, 20_000)
    np.testing.assert_allclose(r @ np.swapaxes(r, 1, 2), np.broadcast_to(np.eye(3), r.shape), atol=1e-12)
    np.testing.assert_allclose(np.linalg.det(r), 1.0, atol=1e-12)
    np.testing.assert_allclose(r.mean(axis=0), 0.0, atol=0.02)  # uniform: no preferred axis
    np.testing.assert_allclose((r ** 2).mean(axis=0), 1 / 3, atol=0.01)


def test_normalised_features_have_zero_mean_and_unit_spread(space):
    rng = np.random.default_rng(2)
    raw = features(space.reference, turned_tensors(space.reference, rng))
    z = space.normalise(raw)
    assert z.shape == (400, 7)
    assert np.abs(z.mean(axis=0)).max() < 0.2 and np.abs(z.std(axis=0) - 1).max() < 0.2
    np.testing.assert_allclose(raw[:, 0], np.log(space.reference[:, 0]))
    np.testing.assert_allclose(raw[:, 6], space.reference[:, 4])


def test_a_box_gives_the_groups_it_bounds():
    np.testing.assert_array_equal(box_groups(GrainFilter(d_min=0.2, d_max=0.3)), [True, False, False])
    np.testing.assert_array_equal(box_groups(GrainFilter(c_min=0.3)), [False, True, False])
    np.testing.assert_array_equal(box_groups(GrainFilter(d_max=0.3, convexity_min=0.9)), [True, False, True])
    np.testing.assert_array_equal(box_groups(GrainFilter()), [False, False, False])


@pytest.mark.parametrize("box", [GrainFilter(d_min=0.2, d_max=0.2035), GrainFilter(c_min=0.3, c_max=0.4, f_min=0.1, f_max=0.3),
                                 GrainFilter(d_min=0.25, convexity_max=0.9)])
def test_targets_lie_in_the_box_and_follow_its_grains(space, box):
    targets = draw_targets(space, box, 2000, np.random.default_rng(0))
    given = box_groups(box)[[0, 1, 1, 1, 2]]
    shape_box = given[1] and not given[0]  # it gives a size too, drawn given the shape
    given[0] |= shape_box
    probe = np.where(given, targets.values, space.reference[inside(space.reference, box)][0])
    assert inside(probe, box).mean() > 0.999
    np.testing.assert_allclose(targets.values[:, 1:4].sum(axis=1), 1.0, atol=1e-9)
    assert targets.cond.shape == (2000, 7) and (targets.cond[:, targets.mask == 0] == 0).all()
    assert targets.sizes_given == bool(given[0])
    in_box = space.reference[inside(space.reference, box)]
    for i in np.flatnonzero(given)[int(shape_box):]:  # they spread like the box's grains (smoothed), not at one point
        assert targets.values[:, i].std() == pytest.approx(in_box[:, i].std(), rel=0.5)
    again = draw_targets(space, box, 2000, np.random.default_rng(0))
    np.testing.assert_array_equal(targets.cond, again.cond)


def test_a_box_without_training_grains_is_refused_with_the_known_ranges(space):
    with pytest.raises(UnreachableBox) as err:
        draw_targets(space, GrainFilter(d_min=5.0, d_max=6.0), 10, np.random.default_rng(0))
    assert "D_mm" in str(err.value) and err.value.ranges["D_mm"][1] < 5.0
    with pytest.raises(UnreachableBox):  # a C that no training grain reaches
        draw_targets(space, GrainFilter(c_min=0.95), 10, np.random.default_rng(0))


def test_training_masks_drop_each_group_and_all_at_their_rates():
    masks = condition_masks(np.random.default_rng(0), 200_000, drop_each=0.5, drop_all=0.15)
    assert masks.shape == (200_000, 7) and set(np.unique(masks)) == {0.0, 1.0}
    assert ((masks == 0).all(axis=1)).mean() == pytest.approx(0.15 + 0.85 * 0.5 ** 3, abs=0.005)
    assert masks.mean(axis=0) == pytest.approx(np.full(7, 0.85 * 0.5), abs=0.005)
    assert (masks[:, 1:6] == masks[:, [1]]).all()  # the shape's five features together


def test_sizes_for_a_shape_follow_the_sizes_of_grains_of_that_shape():
    rng = np.random.default_rng(4)
    values = _values(rng, 3000)
    values[:, 0] = np.where(values[:, 1] > 0.45, 0.4, 0.1) * np.exp(rng.normal(0, 0.05, 3000))  # D set by C
    space = ConditionSpace.fit(values, turned_tensors(values, rng))
    compact = np.tile([0.65, 0.2, 0.15], (500, 1))
    flat = np.tile([0.25, 0.5, 0.25], (500, 1))
    assert np.median(sizes_for_shapes(space, compact, rng)) == pytest.approx(0.4, rel=0.1)
    assert np.median(sizes_for_shapes(space, flat, rng)) == pytest.approx(0.1, rel=0.1)
    plain = draw_targets(space, GrainFilter(c_min=0.6, c_max=0.7), 200, rng, shape_sizes=False)
    assert not plain.sizes_given and (plain.cond[:, 0] == 0).all()
