"""How many linear dimensions the stand-in's grains need: PCA fitted on the training split (the
autoencoder's 80/20 split by grain, seed 0), the validation grains reconstructed from k components,
meshed with the template's triangles and held to the decoder bounds of `sandgen bench fidelity`.
`--space cartesian` takes the 1,800 vertex coordinates, `--space radial` the 600 log-radii of the
radial autoencoder.

    python scripts/experiments/pca_dimensions.py --data data/f50 --space radial --k 32,64,128,256,334 --json
"""

from __future__ import annotations

import argparse
import json

import numpy as np

from sandgen.data import preprocess
from sandgen.data.folder import read_grain_folder
from sandgen.geometry.meshing import mesh_points
from sandgen.geometry.metrics import grain_metrics
from sandgen.geometry.template import sphere_template
from sandgen.model import fidelity


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", default="data/f50")
    parser.add_argument("--k", default="64,128,256,512,784")
    parser.add_argument("--space", choices=("cartesian", "radial"), default="cartesian")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    folder = read_grain_folder(args.data)
    points = np.stack([m[0] for m in folder.meshes]).astype(np.float64)
    train, val = preprocess.split_indices(len(points), 0.8, np.random.default_rng(0))
    if args.space == "radial":
        import torch

        from sandgen.model.autoencoder import RadialAutoencoder

        radial = RadialAutoencoder(points.shape[1])
        vectors = radial.log_radii(torch.from_numpy(preprocess.centre(points).astype(np.float32))).double().numpy()
        unflatten = lambda x: np.exp(x)[..., None] * radial.directions.numpy()
    else:
        vectors = preprocess.centre(points).reshape(len(points), -1)
        unflatten = lambda x: x.reshape(len(x), -1, 3)
    mean = vectors[train].mean(0)
    _, s, vt = np.linalg.svd(vectors[train] - mean, full_matrices=False)
    faces = sphere_template(points.shape[1]).faces
    truth_rows = [folder.manifest[i] for i in val]
    truth_points = points[val] - points[val].mean(1, keepdims=True)
    out = []
    for k in [int(v) for v in args.k.split(",")]:
        basis = vt[:k]
        rec = unflatten((vectors[val] - mean) @ basis.T @ basis + mean)
        rows = []
        for p in rec:
            mesh = mesh_points(p, faces)
            rows.append(grain_metrics(mesh.vertices, mesh.faces, watertight=mesh.watertight))
        checks = fidelity.decoder_checks(truth_rows, rows)
        rms_um = float(np.sqrt(((rec - rec.mean(1, keepdims=True) - truth_points) ** 2).sum(-1).mean()) * 1000)
        out.append({"k": k, "variance_kept": float((s[:k] ** 2).sum() / (s**2).sum()), "rms_um": rms_um,
                    **{key: checks[key] for key in ("D_ratio_median", "D_ratio_std", "mean_shift", "V_D3_mean_rel", "passed")}})
        if not args.json:
            r = out[-1]
            print(f"k={k:4d} var {r['variance_kept']:.4f} rms {rms_um:.2f} um D ratio {r['D_ratio_median']:.4f} "
                  f"(sd {r['D_ratio_std']:.4f}) conv {r['mean_shift']['convexity']:+.4f} V/D3 {100 * r['V_D3_mean_rel']:+.2f} % "
                  f"{'pass' if r['passed'] else 'fail'}")
    if args.json:
        print(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
