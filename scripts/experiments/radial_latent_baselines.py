"""What a denoiser must learn in the radial latent: generators that need no training, measured
with the fidelity checks of one seed against the training grains.

Coefficients on the principal axes of the training grains' log-radii (sandgen.model.autoencoder.
RadialAutoencoder, every axis kept), then per grain:
- `gaussian`: every coefficient drawn independently from a normal of its training spread;
- `marginals`: every coefficient drawn independently from its training values;
- `band B`: the B leading coefficients and the fine band's amplitude |w| taken together from one
  training grain, the band's direction drawn at random (w = c_band / spread, isotropic).

    python scripts/experiments/radial_latent_baselines.py --data data/f50 --bands 1,6,16,36,64 --json
"""

from __future__ import annotations

import argparse
import json

import numpy as np
import torch

from sandgen.data import preprocess
from sandgen.data.folder import read_grain_folder
from sandgen.data.synth import recorded_size_law
from sandgen.geometry.meshing import mesh_points
from sandgen.geometry.metrics import grain_metrics
from sandgen.geometry.template import sphere_template
from sandgen.model import fidelity
from sandgen.model.chance import chance_gaps
from sandgen.model.evaluation import SIZE_TOLERANCE
from services.trainer.radial_autoencoder import fit_radial


def radial_coefficients(data: str):
    """(grain folder, points (N, n, 3) mm, scale, radial autoencoder with every axis, coefficients (N, rank))
    of a grain folder's grains."""
    folder = read_grain_folder(data)
    points = np.stack([m[0] for m in folder.meshes]).astype(np.float32)
    scale = preprocess.fit_scale(points)
    model, _, _, _ = fit_radial(points, scale, seed=0, band_start=None)
    with torch.no_grad():
        c = model.coefficients(torch.from_numpy(preprocess.normalise(points, scale))).double().numpy()
    return folder, points, scale, model, c


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", default="data/f50")
    parser.add_argument("--bands", default="1,6,16,36,64")
    parser.add_argument("--n", type=int, default=1536)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    folder, points, scale, model, c = radial_coefficients(args.data)
    spread = c.std(0)
    ref_d = np.array([float(r["D"]) for r in folder.manifest])
    chance = chance_gaps(ref_d, args.n, SIZE_TOLERANCE, size_law=recorded_size_law(folder.meta), draws=2000)
    faces = sphere_template(points.shape[1]).faces
    rng = np.random.default_rng(args.seed)
    n, k = args.n, c.shape[1]

    def measure(coeff: np.ndarray) -> dict:
        with torch.no_grad():
            z = torch.from_numpy(np.pad(coeff, ((0, 0), (0, 784 - k))).astype(np.float32))
            clouds = model.decode(z).numpy() * scale
        rows = [grain_metrics(m.vertices, m.faces, watertight=m.watertight) for m in (mesh_points(p, faces) for p in clouds)]
        return fidelity.sample_checks(rows, folder.manifest, chance)

    w = c / spread
    runs = {"gaussian": rng.standard_normal((n, k)) * spread,
            "marginals": np.stack([rng.choice(c[:, j], n) for j in range(k)], 1)}
    for b in (int(v) for v in args.bands.split(",")):
        amplitude = np.linalg.norm(w[:, b:], axis=1)
        pick = rng.integers(0, len(c), n)
        direction = rng.standard_normal((n, k - b))
        direction /= np.linalg.norm(direction, axis=1, keepdims=True)
        runs[f"band {b}"] = np.concatenate([c[pick, :b], amplitude[pick, None] * direction * spread[b:]], axis=1)
    out = {}
    for name, coeff in runs.items():
        checks = measure(coeff)
        out[name] = fidelity.check_summary(checks)
        if not args.json:
            print(fidelity.summary_line(f"{name:10s}", out[name]), flush=True)
    if args.json:
        print(json.dumps({"rank": k, "seed": args.seed, "n": n, "runs": out}, indent=2))


if __name__ == "__main__":
    main()
