"""From a Sampler to measured grains: sample, mesh, measure. Used by `sandgen generate` and the workers."""

from __future__ import annotations

import time
from contextlib import contextmanager
from dataclasses import dataclass

import numpy as np
from tqdm.auto import tqdm

from sandgen.runtime.sampler import Sampler, load_sampler

MAX_TRIES = 5  # redraws of a grain whose meshing fails (or whose D lies outside the model's kept range)


class Stopped(Exception):
    """A draw given up because its `should_stop` said so (its job was cancelled); `sampled` is the
    grains it had sampled, `hits` those inside the box of a targeted draw (None otherwise)."""

    def __init__(self, sampled: int, hits: int | None = None):
        super().__init__(f"stopped after {sampled} grains sampled")
        self.sampled, self.hits = sampled, hits


def check_stop(should_stop, sampled: int, hits: int | None = None) -> None:
    """Raise Stopped when `should_stop` (a callable, or None for never) says to stop."""
    if should_stop is not None and should_stop():
        raise Stopped(sampled, hits)


@dataclass
class Grain:
    """One generated grain.

    points : (n, 3) float32 sampled points, mm; vertices (v, 3) and faces (m, 3) its mesh, mm;
    metrics : geometry.metrics.grain_metrics dict; outcome : meshing outcome (geometry.meshing.OUTCOMES);
    sample_index : position in the job's draw order (0..n-1).
    """

    points: np.ndarray
    vertices: np.ndarray
    faces: np.ndarray
    metrics: dict
    outcome: str
    sample_index: int


def kept_d_range(card: dict) -> tuple[float, float] | None:
    """The D range (mm) outside which a model's grains are redrawn: its training grains' range when
    the card's sampling says `keep_d_range` (the generator's support is the sizes it was trained on)."""
    if not (card.get("sampling") or {}).get("keep_d_range") or not card.get("d_range_mm"):
        return None
    lo, hi = card["d_range_mm"]
    return float(lo), float(hi)


def _redraw_seed(seed: int, index: int, attempt: int) -> int:
    """The seed of the `attempt`-th redraw of grain `index` of a draw seeded `seed`."""
    return int(np.random.SeedSequence([int(seed), int(index), int(attempt), 0x5EED]).generate_state(1)[0])


def template_faces_for(card: dict) -> np.ndarray | None:
    """The template's faces when the model's decoder is ordered on the template (card `meshing` is
    `template`: trained with a per-vertex loss), else None: its clouds are meshed as unordered points."""
    if card.get("meshing") != "template":
        return None
    from sandgen.geometry.template import sphere_template

    return sphere_template(int(card["n_points"])).faces


@contextmanager
def timed(timings: dict | None, stage: str):
    """Add the block's wall time to timings[stage] (seconds), when timings is a dict."""
    t0 = time.perf_counter()
    try:
        yield
    finally:
        if timings is not None:
            timings[stage] = timings.get(stage, 0.0) + time.perf_counter() - t0


#: How the default sampler of a conditional model draws a grain (card `sampling.unconditional`): the
#: groups (size, shape, convexity) whose targets are drawn from the training grains and given, or None:
#: an empty mask (the unconditional model).
UNCONDITIONAL_MODES = {"empty_mask": None, "drawn_descriptors": (True, True, True)}


def unconditional_groups(sampler: Sampler) -> np.ndarray | None:
    """(3,) bool: the groups the default sampler draws and gives, None for an empty mask or an
    unconditional model. Raises ValueError for an unknown mode."""
    mode = (sampler.card.get("sampling") or {}).get("unconditional", "empty_mask")
    if mode not in UNCONDITIONAL_MODES:
        raise ValueError(f"{sampler.model_dir}: unknown sampling.unconditional {mode!r} (one of {', '.join(UNCONDITIONAL_MODES)})")
    groups = UNCONDITIONAL_MODES[mode]
    return None if groups is None or sampler.condition is None else np.array(groups)


def scaled_to(points: np.ndarray, diameters: np.ndarray) -> np.ndarray:
    """Grains (n, p, 3) scaled about their means so that their minimum bounding spheres have these
    diameters (n,): D scales with the grain; C, F, E and convexity do not change."""
    from sandgen.geometry.sphere import min_sphere_diameter

    out = np.empty_like(points)
    for i, (pts, d) in enumerate(zip(points, diameters)):
        centre = pts.mean(axis=0)
        out[i] = centre + (pts - centre) * (float(d) / min_sphere_diameter(pts))
    return out


def _sample_points(sampler: Sampler, n: int, seed: int, steps, sampler_name, batch_size: int, progress: bool,
                   timings: dict | None) -> np.ndarray:
    """The default sampler's grains (n, p, 3) mm, its stages (latents by diffusion, decoding) timed apart.

    For a conditional model whose card draws descriptors (unconditional_groups), targets are drawn from
    the training grains (condition.draw_targets, anywhere) and given to the conditional model alone
    (guidance 1: guidance sharpens the grains toward their targets and narrows their spread, which
    targeted generation wants and this sampler does not); a drawn size is then set exactly (scaled_to)."""
    from sandgen.model.condition import draw_targets

    rng = np.random.default_rng(seed)
    groups = unconditional_groups(sampler)
    targets = None if groups is None else draw_targets(sampler.condition, None, n, rng, groups=groups)
    with timed(timings, "sample"):
        latents = sampler.sample_latents(n, rng, steps, sampler_name, batch_size, progress,
                                         cond=None if targets is None else targets.cond,
                                         mask=None if targets is None else targets.mask, guidance=1.0)
    with timed(timings, "decode"):
        points = sampler.decode_mm(latents)
        return scaled_to(points, targets.values[:, 0]) if targets is not None and targets.sizes_given else points


def make_grains(
    sampler: Sampler | None,
    n: int,
    seed: int,
    steps: int | None = None,
    sampler_name: str | None = None,
    backend: str = "onnx",
    model_dir=None,
    batch_size: int = 128,
    progress: bool = False,
    timings: dict | None = None,
    should_stop=None,
) -> list[Grain]:
    """Sample n grains, mesh and measure each; a grain whose meshing fails, or whose D lies outside the
    model's kept range (kept_d_range), is redrawn.

    Parameters
    ----------
    sampler : a loaded Sampler, or None to load one for `model_dir` with `backend`.
    n : grains; seed : the draw's seed (same seed, same grains); steps, sampler_name : sampling
    settings (defaults from model.json); batch_size : grains per network call; timings : a dict to
    which the seconds spent per stage are added (sample, decode, mesh, measure; redraws included);
    should_stop : a callable asked after sampling and before each grain is meshed (None: never stop).

    Returns
    -------
    n Grains in draw order. Raises RuntimeError if a grain still fails after MAX_TRIES redraws,
    Stopped when should_stop says so.
    Call on the main thread of a process (PyMeshLab).
    """
    from sandgen.geometry.meshing import mesh_points
    from sandgen.geometry.metrics import grain_metrics

    if sampler is None:
        sampler = load_sampler(model_dir, backend=backend)
    template_faces = template_faces_for(sampler.card)
    points = _sample_points(sampler, n, seed, steps, sampler_name, batch_size, progress, timings)
    grains = []
    d_range = kept_d_range(sampler.card)
    for i in tqdm(range(n), desc="meshing", unit="grain", disable=not progress):
        check_stop(should_stop, n)
        pts = points[i]
        for attempt in range(MAX_TRIES + 1):
            with timed(timings, "mesh"):
                mesh = mesh_points(pts, template_faces)
            if mesh.outcome != "failed":
                with timed(timings, "measure"):
                    metrics = grain_metrics(mesh.vertices, mesh.faces, watertight=mesh.watertight)
                if d_range is None or d_range[0] <= metrics["D"] <= d_range[1]:
                    break
            if attempt == MAX_TRIES:
                raise RuntimeError(f"grain {i} of seed {seed}: meshing failed or D outside the model's range "
                                   f"{MAX_TRIES + 1} times")
            pts = _sample_points(sampler, 1, _redraw_seed(seed, i, attempt), steps, sampler_name, batch_size,
                                 False, timings)[0]
        grains.append(Grain(pts, mesh.vertices, mesh.faces, metrics, mesh.outcome, i))
    return grains
