"""How a fine band survives a change of coarse form: the radial latent's fine band taken from a
neighbour and added to another coarse form, against the neighbour's whole grain mapped by the linear
map that takes its coarse form to the other one. No denoiser: the coarse forms are the training
grains' own (an ideal coarse model), so the rows isolate what the fine band does.

Coefficients on the principal axes of the training grains' log-radii (the `cpu` preset's radial
autoencoder, fine band from channel B). For each training grain j, a neighbour k != j is drawn among
the NEIGHBOURS training grains whose scaled coarse coefficients lie nearest j's, then:
- `band`: j's coarse coefficients, j's band amplitude, k's band direction (the `neighbour` sampler);
- `linear`: k's whole grain, its vertices mapped by the 3x3 matrix A that takes k's coarse form to j's
  (least squares over the template's vertices): a linear map keeps flat facets flat and straight
  edges straight, and the hull ratio (convexity) unchanged.
Two more rows map the whole grain by the symmetric-root matrix that gives it the other coarse form's
second moment per volume (`moments`: its inertia ellipsoid), from the neighbour or from a training grain
drawn at random (`any grain`), and two sample that mapped surface again along the template's rays
(`resampled`), as an imported scan is; the `strength` rows stretch a grain only part of the way to
the other ellipsoid. Each set is measured with the fidelity checks and the classifier
two-sample test (no permutations) against the training grains; `distinct neighbours` counts the
training grains that the nearest-neighbour draw ever picks.

    python scripts/experiments/fine_band_affine.py --data GRAINS --band-start 36 --json
"""

from __future__ import annotations

import argparse
import json

import numpy as np
import torch

from radial_latent_baselines import radial_coefficients
from sandgen.data.synth import recorded_size_law
from sandgen.geometry.metrics import grain_metrics, volume_moments
from sandgen.geometry.template import sphere_template
from sandgen.model import fidelity
from sandgen.model.chance import chance_gaps
from sandgen.model.evaluation import SIZE_TOLERANCE
from sandgen.model.two_sample import classifier_two_sample, feature_matrix

NEIGHBOURS = 4


def linear_maps(source: np.ndarray, target: np.ndarray) -> np.ndarray:
    """(N, 3, 3) matrices A minimising sum_i |source_i A - target_i|^2 per grain (row vectors)."""
    sts = np.einsum("nvi,nvj->nij", source, source)
    stt = np.einsum("nvi,nvj->nij", source, target)
    return np.linalg.solve(sts, stt)


def _sqrtm(m: np.ndarray, power: float) -> np.ndarray:
    w, v = np.linalg.eigh(m)
    return np.einsum("nij,nj,nkj->nik", v, w**power, v)


def _logm(m: np.ndarray) -> np.ndarray:
    w, v = np.linalg.eigh(m)
    return np.einsum("nij,nj,nkj->nik", v, np.log(w), v)


def _expm(m: np.ndarray) -> np.ndarray:
    w, v = np.linalg.eigh(m)
    return np.einsum("nij,nj,nkj->nik", v, np.exp(w), v)


def moment_maps(source: np.ndarray, target: np.ndarray, faces: np.ndarray, strength: float = 1.0) -> np.ndarray:
    """(N, 3, 3) symmetric-root maps M_s^-1/2 M^1/2 that give the source solid the second moment per
    volume M (row vectors): the target's M_t (its inertia ellipsoid, so its size and form) at strength 1,
    part of the way from the source's own, exp((1 - s) log M_s + s log M_t), at strength s."""
    vs, _, ms = volume_moments(source, faces)
    vt, _, mt = volume_moments(target, faces)
    ms, mt = ms / vs[:, None, None], mt / vt[:, None, None]
    m = mt if strength == 1.0 else _expm((1.0 - strength) * _logm(ms) + strength * _logm(mt))
    return np.einsum("nij,njk->nik", _sqrtm(ms, -0.5), _sqrtm(m, 0.5))


def radial_resample(points: np.ndarray, maps: np.ndarray, directions: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """(N, n, 3) grains `points` (vertex i along template direction i, star centre at the origin) mapped
    by `maps` (row vectors) and sampled again along the template directions: the mapped surface's
    point on each template ray, found in the source grain's own triangle that the pulled-back ray
    crosses (flat triangles stay flat)."""
    cones = np.linalg.inv(np.transpose(directions[faces], (0, 2, 1)))  # (m, 3, 3): w -> weights on a, b, c
    out = np.empty_like(points)
    for g in range(len(points)):
        back = directions @ np.linalg.inv(maps[g])  # (n, 3) the template rays pulled back
        length = np.linalg.norm(back, axis=1)
        w = back / length[:, None]
        weights = np.einsum("fij,nj->nfi", cones, w)  # (n, m, 3)
        face = np.argmax(weights.min(axis=2), axis=1)  # the triangle whose cone holds the ray
        tri = points[g][faces[face]]  # (n, 3, 3)
        normal = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
        t = (normal * tri[:, 0]).sum(1) / (normal * w).sum(1)
        out[g] = (t / length)[:, None] * directions
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", required=True)
    parser.add_argument("--band-start", type=int, default=36)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    folder, points, scale, model, c = radial_coefficients(args.data)
    b, k = args.band_start, c.shape[1]
    spread = c.std(0)
    keys = c[:, :b] / spread[:b]
    dist = ((keys[:, None, :] - keys[None, :, :]) ** 2).sum(-1)
    np.fill_diagonal(dist, np.inf)
    rng = np.random.default_rng(args.seed)
    near = np.argsort(dist, axis=1)[:, :NEIGHBOURS]
    nb = near[np.arange(len(c)), rng.integers(0, NEIGHBOURS, len(c))]

    def decode(coeff: np.ndarray) -> np.ndarray:
        with torch.no_grad():
            z = torch.from_numpy(np.pad(coeff, ((0, 0), (0, 784 - k))).astype(np.float32))
            return model.decode(z).double().numpy() * scale

    coarse = c.copy()
    coarse[:, b:] = 0.0
    w = c[:, b:] / spread[b:]
    amplitude = np.linalg.norm(w, axis=1, keepdims=True)
    direction = w / amplitude
    band = np.concatenate([c[:, :b], amplitude * direction[nb] * spread[b:]], axis=1)
    faces = sphere_template(points.shape[1]).faces
    coarse_clouds, whole = decode(coarse), decode(c)
    anyone = rng.permutation(len(c))
    runs = {"band": decode(band),
            "linear": np.einsum("nvi,nij->nvj", whole[nb], linear_maps(coarse_clouds[nb], coarse_clouds)),
            "moments, neighbour": np.einsum("nvi,nij->nvj", whole[nb], moment_maps(whole[nb], coarse_clouds, faces)),
            "moments, any grain": np.einsum("nvi,nij->nvj", whole[anyone], moment_maps(whole[anyone], coarse_clouds, faces))}
    u = sphere_template(points.shape[1]).directions
    runs["moments, neighbour, resampled"] = radial_resample(whole[nb], moment_maps(whole[nb], coarse_clouds, faces), u, faces)
    runs["moments, any grain, resampled"] = radial_resample(whole[anyone], moment_maps(whole[anyone], coarse_clouds, faces), u, faces)
    for strength in (0.1, 0.25, 0.5):
        runs[f"moments, any grain, strength {strength}"] = np.einsum(
            "nvi,nij->nvj", whole[anyone], moment_maps(whole[anyone], coarse_clouds, faces, strength))
    ref_d = np.array([float(r["D"]) for r in folder.manifest])
    chance = chance_gaps(ref_d, len(c), SIZE_TOLERANCE, size_law=recorded_size_law(folder.meta), draws=2000)
    reference = feature_matrix([(p, faces) for p in points])
    out = {}
    for name, clouds in runs.items():
        meshes = [(p, faces) for p in clouds]  # star-shaped about the origin: the template meshes them
        rows = [grain_metrics(v, f, watertight=True) for v, f in meshes]
        checks = fidelity.check_summary(fidelity.sample_checks(rows, folder.manifest, chance))
        test = classifier_two_sample(feature_matrix(meshes), reference,
                                     permutations=0, seed=args.seed)
        out[name] = {"checks": checks, "c2st": test["accuracy"], "c2st_bound": test["bound"],
                     "top_features": test["top_features"]}
        if not args.json:
            print(fidelity.summary_line(f"{name:30s}", checks), f"C2ST {test['accuracy']:.3f}",
                  test["top_features"][:3], flush=True)
    distinct = int(len(np.unique(nb)))
    if args.json:
        print(json.dumps({"band_start": b, "seed": args.seed, "n": len(c), "distinct_neighbours": distinct,
                          "runs": out}, indent=2))
    else:
        print(f"distinct neighbours: {distinct} of {len(c)} training grains")


if __name__ == "__main__":
    main()
