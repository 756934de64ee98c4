"""How many grains to generate for an assembly the catalog cannot fill, judged before any is made.

A conditional model's deficit job is targeted at the request's D range and C/F/E region: every grain
it stores lies in them, so the fraction is 1 (basis `targeted`). An unconditional model's grains are
not filtered at birth: of n made, about n x fraction fall in the ranges. That fraction is estimated
from, in this order:
- the catalog's own grains of the model (an unbiased sample of what it makes) when there are at least
  CATALOG_SAMPLE_MIN of them;
- the model card's statistics of grains it generated (`evaluation.generated`), else of its training
  set (`evaluation.reference`): D log-normal with the card's mean and std, cut to its [min, max];
  C, F, E normal with the card's mean and std, taken as independent;
- nothing known: the catalog's match fraction over all its grains, else 1 (generate the deficit and
  let a later round ask again).
A fraction below MIN_MATCH_FRACTION means the model (practically) never makes such grains.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

#: Margin over the expected need (the pour's count varies with the grains drawn).
MARGIN = 1.2
#: Grains of the model the catalog must hold before its own fraction is trusted.
CATALOG_SAMPLE_MIN = 200
#: Below this expected fraction a range is refused: fewer than 1 in 10,000 generated grains would match.
MIN_MATCH_FRACTION = 1e-4


@dataclass(frozen=True)
class MatchEstimate:
    """Expected fraction of generated grains matching the filters, and what it was judged from."""

    fraction: float
    basis: str  # "targeted", "catalog", "card:generated", "card:reference", "catalog:all", "unknown"


def _normal_cdf(x: float, mean: float, std: float) -> float:
    if std <= 0:
        return 1.0 if x >= mean else 0.0
    return 0.5 * (1.0 + math.erf((x - mean) / (std * math.sqrt(2.0))))


def _between(cdf, lo: float | None, hi: float | None) -> float:
    a = cdf(lo) if lo is not None else 0.0
    b = cdf(hi) if hi is not None else 1.0
    return max(0.0, b - a)


def card_statistics(card: dict) -> tuple[dict, str] | None:
    """({"size": ..., "shape": ...}, basis) of a model card's evaluation, None when it has none."""
    evaluation = card.get("evaluation") or {}
    for part in ("generated", "reference"):
        stats = evaluation.get(part) or {}
        size, shape = stats.get("size") or {}, stats.get("shape") or {}
        if all(k in size for k in ("mean", "std", "min", "max")) and all(
                f"{a}_{m}" in shape for a in "CFE" for m in ("mean", "std")):
            return {"size": size, "shape": shape}, f"card:{part}"
    return None


def fraction_from_statistics(stats: dict, filters) -> float:
    """Expected fraction of grains in `filters` (sandgen.assembly.selection.Filters) under card statistics."""
    size, shape = stats["size"], stats["shape"]
    mean, std, d_lo, d_hi = (float(size[k]) for k in ("mean", "std", "min", "max"))
    sigma2 = math.log1p((std / mean) ** 2)
    mu, sigma = math.log(mean) - sigma2 / 2, math.sqrt(sigma2)

    def d_cdf(x: float) -> float:
        x = min(max(x, d_lo), d_hi)
        return _normal_cdf(math.log(x), mu, sigma)

    inside = d_cdf(d_hi) - d_cdf(d_lo)
    lo = filters.d_min if filters.d_min is not None else d_lo
    hi = filters.d_max if filters.d_max is not None else d_hi
    frac = _between(d_cdf, lo, hi) / inside if inside > 0 else 0.0
    for axis, rng in (("C", filters.c), ("F", filters.f), ("E", filters.e)):
        if rng is not None:
            m, s = float(shape[f"{axis}_mean"]), float(shape[f"{axis}_std"])
            frac *= _between(lambda x: _normal_cdf(x, m, s), rng[0], rng[1])
    return frac


def generation_size(deficit: int, fraction: float, limit: int) -> int:
    """Grains to generate so that about `deficit` of them match (at most `limit`, at least the deficit)."""
    if deficit <= 0:
        return 0
    wanted = math.ceil(MARGIN * deficit / max(fraction, MIN_MATCH_FRACTION))
    return int(min(limit, max(deficit, wanted)))
