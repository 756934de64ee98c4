"""Conditions of the denoiser: target descriptors, their mask, and target draws inside a box.

The descriptors a user asks for are DESCRIPTORS: D, C, F, E and convexity. The denoiser reads them as
FEATURES: log D; the grain's orientation tensor f (C, F and E are functions of its eigenvalues) as its
five free components; convexity. The latent of a grain depends on how the grain is turned, and C, F, E
do not: conditioned on C, F, E alone the network learned the shape barely (docs/experiments.md), while
the tensor tells it the turned shape. A target C, F, E becomes a tensor with the eigenvalues they give,
turned by a uniformly random rotation (the training grains lie in random orientations).

The features are normalised by the training grains' mean and std and come with a mask (1 = given,
0 = left to the model); an empty mask is unconditional. Descriptors are given in GROUPS: size, shape
(C, F, E together: they sum to 1) and convexity.

Targets for a box (a catalog.queries.GrainFilter: D, C/F/E and convexity ranges) are drawn from the
training grains' descriptors restricted to the box, smoothed by a Gaussian kernel and kept inside it;
only the groups the box bounds are given.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

DESCRIPTORS = ("D", "C", "F", "E", "convexity")
FEATURES = ("log_D", "f11", "f22", "f12", "f13", "f23", "convexity")
#: The group of each descriptor and of each feature: 0 size, 1 shape, 2 convexity.
DESCRIPTOR_GROUPS = (0, 1, 1, 1, 2)
FEATURE_GROUPS = (0, 1, 1, 1, 1, 1, 2)
N_GROUPS = 3
#: The box's fields per descriptor, in DESCRIPTORS order.
BOX_AXES = (("d_min", "d_max"), ("c_min", "c_max"), ("f_min", "f_max"), ("e_min", "e_max"),
            ("convexity_min", "convexity_max"))
#: Rounds of kernel draws before a target that keeps falling outside the box takes its grain's own value.
DRAW_ROUNDS = 20
#: Width, in spreads of C, F and E, of the shape kernel that weighs the training grains' sizes for a
#: shape target: wide enough that a few hundred grains weigh in (docs/experiments.md).
SIZE_KERNEL_WIDTH = 1.0


class UnreachableBox(ValueError):
    """A box that holds no training grain; `ranges` holds the descriptor ranges the model knows."""

    def __init__(self, message: str, ranges: dict):
        super().__init__(message)
        self.ranges = ranges


def descriptor_values(rows) -> np.ndarray:
    """(N, 5) float64 raw descriptors (D in mm, not its log) of metric dicts or manifest rows."""
    return np.array([[float(r["D"]), float(r["C"]), float(r["F"]), float(r["E"]), float(r["convexity"])]
                     for r in rows], dtype=np.float64).reshape(-1, len(DESCRIPTORS))


def tensor_eigenvalues(c, f) -> np.ndarray:
    """(..., 3) eigenvalues f1 >= f2 >= f3 (sum 1) of the orientation tensor with this C and F
    (C = f3/f1, F = (f1 - f2)/f1; E = 1 - C - F follows)."""
    c, f = np.asarray(c, np.float64), np.asarray(f, np.float64)
    f1 = 1.0 / (2.0 - f + c)
    return np.stack([f1, f1 * (1.0 - f), f1 * c], axis=-1)


def random_rotations(rng: np.random.Generator, n: int) -> np.ndarray:
    """(n, 3, 3) uniformly random rotations (unit quaternions from four normal draws)."""
    q = rng.standard_normal((n, 4))
    w, x, y, z = (q / np.linalg.norm(q, axis=1, keepdims=True)).T
    return np.stack([
        np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)], -1),
        np.stack([2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)], -1),
        np.stack([2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)], -1),
    ], axis=1)


def features(values: np.ndarray, tensors: np.ndarray) -> np.ndarray:
    """Raw descriptors (N, 5) and orientation tensors (N, 3, 3) -> the features (N, 7), unnormalised."""
    return np.column_stack([np.log(values[:, 0]), tensors[:, 0, 0], tensors[:, 1, 1], tensors[:, 0, 1],
                            tensors[:, 0, 2], tensors[:, 1, 2], values[:, 4]])


def turned_tensors(values: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """(N, 3, 3) orientation tensors with the C, F, E of `values` (N, 5), each turned at random."""
    ev = tensor_eigenvalues(values[:, 1], values[:, 2])
    r = random_rotations(rng, len(values))
    return (r * ev[:, None, :]) @ np.swapaxes(r, 1, 2)


def feature_mask(groups_given: np.ndarray) -> np.ndarray:
    """(..., 3) given groups -> (..., 7) float32 feature mask."""
    return np.asarray(groups_given, np.float32)[..., list(FEATURE_GROUPS)]


@dataclass(frozen=True)
class ConditionSpace:
    """The normalisation of a model's features and the training grains' raw descriptors (N, 5)."""

    mean: np.ndarray  # (7,) of the features
    std: np.ndarray  # (7,)
    reference: np.ndarray  # (N, 5) raw descriptors of the training grains

    @classmethod
    def fit(cls, reference: np.ndarray, tensors: np.ndarray) -> "ConditionSpace":
        """From the training grains' descriptors (N, 5) and orientation tensors (N, 3, 3)."""
        raw = features(reference, tensors)
        return cls(raw.mean(axis=0), np.maximum(raw.std(axis=0), 1e-6), np.asarray(reference, np.float64))

    def normalise(self, raw_features: np.ndarray) -> np.ndarray:
        """Features (N, 7) -> normalised (N, 7) float32."""
        return ((raw_features - self.mean) / self.std).astype(np.float32)

    def ranges(self) -> dict:
        """{descriptor: [min, max]} of the training grains (D in mm)."""
        names = ("D_mm",) + DESCRIPTORS[1:]
        return {n: [float(self.reference[:, i].min()), float(self.reference[:, i].max())] for i, n in enumerate(names)}


@dataclass(frozen=True)
class Targets:
    """Target descriptors (n, 5) raw, the denoiser's condition (n, 7) normalised (zero where not given)
    and its mask (7,)."""

    values: np.ndarray
    cond: np.ndarray
    mask: np.ndarray

    @property
    def sizes_given(self) -> bool:
        return bool(self.mask[0])


def box_bounds(box) -> np.ndarray:
    """(5, 2) raw lower and upper bounds of a GrainFilter-like box (None: all open), -inf/inf where open."""
    out = np.empty((len(BOX_AXES), 2))
    for i, (lo, hi) in enumerate(BOX_AXES):
        a, b = (None, None) if box is None else (getattr(box, lo), getattr(box, hi))
        out[i] = (-np.inf if a is None else a, np.inf if b is None else b)
    return out


def box_groups(box) -> np.ndarray:
    """(3,) bool: the groups a box bounds (size, shape, convexity)."""
    bounded = np.isfinite(box_bounds(box)).any(axis=1)
    return np.array([bounded[[i for i, g in enumerate(DESCRIPTOR_GROUPS) if g == k]].any() for k in range(N_GROUPS)])


def inside(values: np.ndarray, box) -> np.ndarray:
    """(N,) bool: which raw descriptor rows (N, 5) lie in the box (bounds inclusive)."""
    bounds = box_bounds(box)
    return ((values >= bounds[:, 0]) & (values <= bounds[:, 1])).all(axis=1)


def reference_in_box(space: ConditionSpace, box) -> np.ndarray:
    """The training grains' raw descriptors inside the box; UnreachableBox when there are none."""
    rows = space.reference[inside(space.reference, box)]
    if not len(rows):
        ranges = space.ranges()
        text = ", ".join(f"{k} {lo:.4g}..{hi:.4g}" for k, (lo, hi) in ranges.items())
        raise UnreachableBox(f"no training grain of the model lies in this box; the model knows {text} "
                             "(and only combinations its training grains show)", ranges)
    return rows


def _log_d(values: np.ndarray) -> np.ndarray:
    out = np.array(values, np.float64, copy=True)
    out[:, 0] = np.log(np.maximum(out[:, 0], 1e-12))
    return out


def _silverman_width(x: np.ndarray) -> np.ndarray:
    """Silverman's rule-of-thumb kernel width per column: 0.9 min(sd, IQR / 1.34) n^(-1/5)."""
    sd = x.std(axis=0)
    iqr = np.subtract(*np.percentile(x, [75, 25], axis=0)) / 1.34
    return 0.9 * np.minimum(sd, np.where(iqr > 0, iqr, sd)) * len(x) ** -0.2


def sizes_for_shapes(space: ConditionSpace, cfe: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """(n,) D (mm) drawn given target C, F, E (n, 3): from every training grain, weighted by a Gaussian
    kernel of its C, F, E's distance to the target's (SIZE_KERNEL_WIDTH spreads of each descriptor),
    its log D smoothed by Silverman's width: a kernel estimate of p(D | C, F, E)."""
    shapes, log_d = space.reference[:, 1:4], np.log(space.reference[:, 0])
    dist2 = (((cfe[:, None, :] - shapes[None]) / (shapes.std(axis=0) * SIZE_KERNEL_WIDTH)) ** 2).sum(axis=-1)
    weights = np.exp(-0.5 * (dist2 - dist2.min(axis=1, keepdims=True)))
    cumulative = np.cumsum(weights, axis=1)
    pick = (cumulative < rng.random(len(cfe))[:, None] * cumulative[:, -1:]).sum(axis=1)
    return np.exp(log_d[pick] + rng.standard_normal(len(cfe)) * _silverman_width(log_d[:, None])[0])


def draw_targets(space: ConditionSpace, box, n: int, rng: np.random.Generator,
                 groups: np.ndarray | None = None, shape_sizes: bool = True) -> Targets:
    """n target descriptors inside the box (None: anywhere), as the denoiser's condition: the groups the
    box bounds are given, or `groups` ((3,) bool: size, shape, convexity) when given. With
    `shape_sizes`, a box that bounds the shape but not the size also gives a size, drawn given each
    target's shape (sizes_for_shapes): the network's own sizes for a given shape miss the training
    grains' (docs/experiments.md).

    A smoothed bootstrap of the training grains in the box that keeps their mean and variance
    (Silverman 1986, 6.4.1): a grain is drawn at random, each of its descriptors (log D, C, F, E,
    convexity) moved by a Gaussian kernel of Silverman's rule-of-thumb width, 0.9 min(sd, IQR / 1.34)
    n^(-1/5), and shrunk toward the in-box mean by 1 / sqrt(1 + (width / sd)^2). A draw outside the box
    is redrawn; after DRAW_ROUNDS the grain's own values are kept. C, F, E are renormalised to sum to 1.
    """
    rows = reference_in_box(space, box)
    groups = box_groups(box) if groups is None else np.asarray(groups, bool)
    given = groups[list(DESCRIPTOR_GROUPS)]
    coords = _log_d(rows)
    centre, sd = coords.mean(axis=0), coords.std(axis=0)
    width = _silverman_width(coords)
    shrink = 1.0 / np.sqrt(1.0 + (width / np.where(sd > 0, sd, 1.0)) ** 2)
    bounds = box_bounds(box)
    bounds[0] = np.log(np.maximum(bounds[0], 1e-12))
    pick = rng.integers(0, len(rows), n)
    out = coords[pick].copy()
    todo = np.arange(n)
    for _ in range(DRAW_ROUNDS):
        if not len(todo):
            break
        noise = rng.standard_normal((len(todo), len(DESCRIPTORS))) * width
        trial = centre + (coords[pick[todo]] - centre + noise) * shrink
        trial[:, 1:4] /= trial[:, 1:4].sum(axis=1, keepdims=True)
        ok = ((trial >= bounds[:, 0]) & (trial <= bounds[:, 1]))[:, given].all(axis=1)
        out[todo[ok]] = trial[ok]
        todo = todo[~ok]
    values = out.copy()
    values[:, 0] = np.exp(out[:, 0])
    if shape_sizes and groups[1] and not groups[0]:  # a shape box: its few grains' sizes are no sample of D
        values[:, 0] = sizes_for_shapes(space, values[:, 1:4], rng)
        groups = groups.copy()
        groups[0] = True
    mask = feature_mask(groups)
    cond = space.normalise(features(values, turned_tensors(values, rng))) * mask
    return Targets(values, cond.astype(np.float32), mask)


def load_space(model_dir, card: dict) -> ConditionSpace | None:
    """The condition space a model's card describes (None for an unconditional model); numpy only, so
    the API can check a box against it without loading the model. Raises FileNotFoundError or
    ValueError for a missing or unreadable reference file."""
    from pathlib import Path

    block = card.get("condition")
    if not block:
        return None
    path = Path(model_dir) / block["reference"]
    try:
        reference = np.load(path).astype(np.float64)
    except FileNotFoundError:
        raise FileNotFoundError(f"model {model_dir} lacks {block['reference']} (its condition reference)") from None
    except (OSError, ValueError) as exc:
        raise ValueError(f"{path} is unreadable: {exc}") from None
    return ConditionSpace(np.asarray(block["mean"], np.float64), np.asarray(block["std"], np.float64), reference)
