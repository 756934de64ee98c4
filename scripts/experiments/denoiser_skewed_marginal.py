"""Can the MLP denoiser learn one skewed channel among D? A toy of the radial latent's size axis.

1,542 latents: channel 0 a standardised log-normal (sigma 0.6, skewed like the size axis), channels
1..39 standard normal, the rest zero. The `cpu` preset's denoiser (640 x 3) and schedule (cosine from
5e-4 here, batch 128) train for --steps; DDIM K = 50 and respaced K = 250 then draw 1,536 latents,
and the percentiles of channel 0 are compared. `--channels C` gives the MLP only the first C channels.

    python scripts/experiments/denoiser_skewed_marginal.py --dim 784 --steps 3000 --json
    python scripts/experiments/denoiser_skewed_marginal.py --dim 784 --channels 40 --steps 3000 --json
"""

from __future__ import annotations

import argparse
import json

import numpy as np
import torch

from sandgen.model.denoisers import VectorDenoiser
from sandgen.model.diffusion import GaussianDiffusion, linear_betas
from sandgen.model.samplers import get_sampler

PERCENTILES = (1, 10, 50, 90, 99)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--dim", type=int, default=784)
    parser.add_argument("--channels", type=int, default=None)
    parser.add_argument("--hidden", type=int, default=640)
    parser.add_argument("--steps", type=int, default=3000)
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    torch.set_num_threads(args.threads)
    torch.manual_seed(0)
    rng = np.random.default_rng(0)
    n, dim = 1542, args.dim
    x = np.zeros((n, dim), np.float32)
    raw = rng.lognormal(0.0, 0.6, n)
    x[:, 0] = (raw - raw.mean()) / raw.std()
    x[:, 1 : min(40, dim)] = rng.standard_normal((n, min(40, dim) - 1))
    data = torch.from_numpy(x)
    diffusion = GaussianDiffusion(linear_betas(1000))
    net = VectorDenoiser(dim=dim, hidden=args.hidden, blocks=3, channels=args.channels)
    opt = torch.optim.Adam(net.parameters(), lr=5e-4)
    for step in range(args.steps):
        for group in opt.param_groups:
            group["lr"] = 0.5 * 5e-4 * (1 + np.cos(np.pi * step / args.steps))
        idx = torch.from_numpy(rng.integers(0, n, 128))
        t = torch.from_numpy(rng.integers(0, 1000, 128))
        loss = diffusion.training_losses(net, data[idx], t, torch.randn(128, dim))["loss"].mean()
        opt.zero_grad()
        loss.backward()
        opt.step()
    net.eval()

    @torch.no_grad()
    def denoise(xt, ts):
        eps, v = net(torch.from_numpy(xt), torch.from_numpy(ts))
        return eps.numpy(), v.numpy()

    out = {"dim": dim, "channels": args.channels, "steps": args.steps,
           "reference": np.percentile(x[:, 0], PERCENTILES).round(3).tolist()}
    for name, k in (("ddim", 50), ("respaced", 250)):
        gen = get_sampler(name)(denoise, diffusion, (1536, dim), np.random.default_rng(1), steps=k)
        out[f"{name} {k}"] = np.percentile(gen[:, 0], PERCENTILES).round(3).tolist()
    if args.json:
        print(json.dumps(out, indent=2))
    else:
        for key, value in out.items():
            print(f"{key}: {value}")


if __name__ == "__main__":
    main()
