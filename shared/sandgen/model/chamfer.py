"""Chamfer distance between batched point clouds (squared distances, mean each way)."""

from __future__ import annotations

import torch


def pairwise_sq_dist(a: torch.Tensor, b: torch.Tensor) -> torch.Tensor:
    """Squared Euclidean distances between every point of a and every point of b.

    One batched product of augmented points, [a, |a|^2, 1] . [-2b, 1, |b|^2], so that the (B, n, m)
    result is the only large tensor made. Rounding can leave entries slightly below zero: clamp what
    you read from it.

    Parameters
    ----------
    a : (B, n, 3); b : (B, m, 3).

    Returns
    -------
    (B, n, m) tensor.
    """
    aa = (a * a).sum(-1, keepdim=True)
    bb = (b * b).sum(-1, keepdim=True)
    left = torch.cat([a, aa, torch.ones_like(aa)], -1)
    right = torch.cat([-2.0 * b, torch.ones_like(bb), bb], -1)
    return left @ right.transpose(1, 2)


def chamfer(a: torch.Tensor, b: torch.Tensor) -> torch.Tensor:
    """Chamfer distance per pair of clouds: mean over a of min squared distance to b, plus the reverse.

    Parameters
    ----------
    a : (B, n, 3); b : (B, m, 3), same unit.

    Returns
    -------
    (B,) tensor in that unit squared.
    """
    d = pairwise_sq_dist(a, b)  # clamping the minima equals taking the minima of the clamped distances
    return d.min(dim=2).values.clamp_min(0.0).mean(dim=1) + d.min(dim=1).values.clamp_min(0.0).mean(dim=1)


def chamfer_matrix(a: torch.Tensor, b: torch.Tensor | None = None, block: int = 64) -> torch.Tensor:
    """Chamfer distance between every cloud of a and every cloud of b (b None: of a with itself, where
    each pair is computed once and the diagonal is zero).

    Parameters
    ----------
    a : (N, n, 3); b : (M, m, 3) or None; block : rows of a handled at once (b None: block * N pairs).

    Returns
    -------
    (N, M) tensor ((N, N) when b is None).
    """
    if b is None:
        n = len(a)
        first, second = torch.triu_indices(n, n, 1)
        out = torch.zeros(n, n, dtype=a.dtype)
        step = max(1, block * n)
        for s in range(0, len(first), step):
            i, j = first[s : s + step], second[s : s + step]
            d = chamfer(a[i], a[j])
            out[i, j] = d
            out[j, i] = d
        return out
    rows = []
    for i in range(0, len(a), block):
        ai = a[i : i + block]
        na, nb = len(ai), len(b)
        pa = ai.unsqueeze(1).expand(na, nb, *ai.shape[1:]).reshape(na * nb, *ai.shape[1:])
        pb = b.unsqueeze(0).expand(na, nb, *b.shape[1:]).reshape(na * nb, *b.shape[1:])
        rows.append(chamfer(pa, pb).reshape(na, nb))
    return torch.cat(rows)
