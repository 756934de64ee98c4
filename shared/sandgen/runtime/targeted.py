"""Targeted generation: grains inside a box of D, C/F/E and convexity, sampled conditioned on targets.

Each round draws target descriptors inside the box (sandgen.model.condition.draw_targets), samples
that many grains conditioned on them (the fine band's direction chosen among draws for a shape box,
decode_closest_band), meshes and measures every one and keeps those inside the box, until n are in or the
attempts reach their cap. Where a size is given (the box bounds D, or bounds the shape, whose size is
then drawn given it), each grain is first scaled to its target D: D is the minimum bounding sphere's
diameter, so it scales with the grain, and C, F, E and convexity do not change (`fit_size`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from sandgen.model.condition import descriptor_values, draw_targets, inside
from sandgen.runtime.pipeline import Grain, check_stop, scaled_to, template_faces_for, timed
from sandgen.runtime.sampler import Sampler

#: Attempts allowed per grain wanted, by default: a box the model hits less than once in this many
#: draws ends with the grains found and the yield reached.
ATTEMPTS_PER_GRAIN = 20
MIN_ROUND = 16  # grains sampled in a round at the least
BAND_CANDIDATES = 8  # fine-band directions a grain of a shape box chooses from


@dataclass
class TargetedResult:
    """The in-box grains kept (at most n, in the order found; sample_index counts every attempt), the
    grains sampled (attempts) and how many of them were inside the box (hits)."""

    grains: list[Grain] = field(default_factory=list)
    attempts: int = 0
    hits: int = 0

    @property
    def yield_(self) -> float:
        """Hits per sampled grain (0 before any attempt)."""
        return self.hits / self.attempts if self.attempts else 0.0

    def report(self) -> dict:
        return {"attempts": self.attempts, "hits": self.hits, "yield": round(self.yield_, 4)}

    def shortfall(self, n: int) -> str | None:
        """The error of a draw that reached its attempt cap with fewer than n grains, else None."""
        if len(self.grains) >= n:
            return None
        return (f"attempt cap reached: {len(self.grains)} of {n} grains inside the box after {self.attempts} "
                f"attempts (yield {100 * self.yield_:.1f} %)")


def decode_closest_band(sampler: Sampler, latents: np.ndarray, targets, rng: np.random.Generator, candidates: int,
                        faces: np.ndarray) -> np.ndarray:
    """The grains (n, p, 3) mm of the latents, each with the fine-band direction that is the one, of
    `candidates` directions (the sampled one first, then the sampler's band_directions), whose grain's
    C, F, E lie nearest the targets'.

    The band's direction is drawn, not diffused (sampler.drawn), so the network cannot aim it; the
    roughness it carries moves C, F and E by about 0.02 (docs/experiments.md). Choosing among draws is
    a resampling of that direction given the target. The latents are decoded as they are when the model
    has no drawn band, the shape is not given, or `candidates` < 2.
    """
    from sandgen.geometry.metrics import cfe

    if sampler.drawn is None or candidates < 2 or not targets.mask[1] or faces is None:
        return sampler.decode_mm(latents)
    trials = np.repeat(latents[None], candidates, axis=0)
    trials[1:, :, sampler.drawn] = sampler.band_directions(latents, rng, candidates - 1)
    points = sampler.decode_mm(trials.reshape(-1, latents.shape[1])).reshape(candidates, len(latents), -1, 3)
    got = np.stack(cfe(points.reshape(-1, points.shape[2], 3), faces), axis=-1).reshape(candidates, len(latents), 3)
    best = ((got - targets.values[None, :, 1:4]) ** 2).sum(axis=-1).argmin(axis=0)
    return points[best, np.arange(len(latents))]


def make_targeted_grains(
    sampler: Sampler,
    box,
    n: int,
    seed: int,
    steps: int | None = None,
    sampler_name: str | None = None,
    guidance: float | None = None,
    fit_size: bool = True,
    band_candidates: int = BAND_CANDIDATES,
    max_attempts: int | None = None,
    batch_size: int = 128,
    progress: bool = False,
    timings: dict | None = None,
    should_stop=None,
) -> TargetedResult:
    """Up to n grains inside `box` (a catalog.queries.GrainFilter), from a conditional model.

    Parameters
    ----------
    sampler : a Sampler of a conditional model; box : the D (mm), C/F/E and convexity ranges;
    n : grains wanted; seed : the draw's seed (same seed, same grains); steps, sampler_name, guidance :
    sampling settings (defaults from the card); fit_size : scale each grain to its target D when the
    box bounds D; band_candidates : fine-band directions to choose from when the box bounds the shape
    (decode_closest_band); max_attempts : grains sampled at most (default ATTEMPTS_PER_GRAIN x n);
    batch_size : grains per network call; timings : seconds per stage are added to it; should_stop :
    a callable asked before each sampling round (None: never stop).

    Returns
    -------
    TargetedResult; fewer than n grains when the cap was reached. Raises
    sandgen.model.condition.UnreachableBox for a box without training grains, ValueError for an
    unconditional model, sandgen.runtime.pipeline.Stopped when should_stop says so. Call on the main
    thread of a process (PyMeshLab).
    """
    from sandgen.geometry.meshing import mesh_points
    from sandgen.geometry.metrics import grain_metrics

    space = sampler.condition
    if space is None:
        raise ValueError(f"model {sampler.model_dir} is unconditional: targeted generation needs a conditional model")
    cap = ATTEMPTS_PER_GRAIN * n if max_attempts is None else int(max_attempts)
    faces = template_faces_for(sampler.card)
    result = TargetedResult()
    round_index = 0
    while len(result.grains) < n and result.attempts < cap:
        check_stop(should_stop, result.attempts, result.hits)
        rng = np.random.default_rng([int(seed), round_index])
        rate = max(result.yield_, 0.5) if result.attempts else 1.0
        m = min(cap - result.attempts, max(MIN_ROUND, math.ceil((n - len(result.grains)) / rate)))
        targets = draw_targets(space, box, m, rng)
        with timed(timings, "sample"):
            latents = sampler.sample_latents(m, rng, steps, sampler_name, batch_size, progress, cond=targets.cond,
                                             mask=targets.mask, guidance=guidance)
        with timed(timings, "decode"):
            points = decode_closest_band(sampler, latents, targets, rng, band_candidates, faces)
        if fit_size and targets.sizes_given:
            points = scaled_to(points, targets.values[:, 0])
        for i in range(m):
            pts = points[i]
            with timed(timings, "mesh"):
                mesh = mesh_points(pts, faces)
            if mesh.outcome == "failed":
                continue
            with timed(timings, "measure"):
                metrics = grain_metrics(mesh.vertices, mesh.faces, watertight=mesh.watertight)
            if inside(descriptor_values([metrics]), box)[0]:
                result.hits += 1
                if len(result.grains) < n:
                    result.grains.append(Grain(pts, mesh.vertices, mesh.faces, metrics, mesh.outcome, result.attempts + i))
        result.attempts += m
        round_index += 1
    return result

