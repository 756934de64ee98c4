import math

import numpy as np
import pytest
import torch

from sandgen.model import samplers
from sandgen.model.diffusion import GaussianDiffusion, linear_betas, respace, spaced_timesteps

T = 1000


@pytest.fixture(scope="module")
def diffusion():
    return GaussianDiffusion(linear_betas(T))


def test_linear_schedule_is_the_papers():
    betas = linear_betas(1000)
    assert betas[0] == pytest.approx(1e-4) and betas[-1] == pytest.approx(0.02)
    assert np.all(np.diff(betas) > 0)


def test_q_sample_has_the_forward_marginal(diffusion):
    x0 = torch.full((20000, 1), 2.0, dtype=torch.float64)
    t = torch.full((20000,), 300)
    xt = diffusion.q_sample(x0, t, torch.randn(20000, 1, generator=torch.Generator().manual_seed(0), dtype=torch.float64))
    ac = diffusion.alphas_cumprod[300]
    assert float(xt.mean()) == pytest.approx(2.0 * math.sqrt(ac), abs=0.02)
    assert float(xt.var()) == pytest.approx(1.0 - ac, rel=0.03)


def test_vb_vanishes_when_the_network_is_exact(diffusion):
    torch.manual_seed(0)
    x0 = torch.randn(8, 16, dtype=torch.float64)
    noise = torch.randn(8, 16, dtype=torch.float64)
    t = torch.tensor([1, 2, 10, 100, 400, 700, 998, 999])
    xt = diffusion.q_sample(x0, t, noise)
    v = -torch.ones_like(x0)  # frac 0: the (clipped) posterior variance
    vb = diffusion.vb_terms(noise, v, x0, xt, t)
    assert torch.allclose(vb, torch.zeros(8, dtype=torch.float64), atol=1e-8)
    # a wrong variance (beta_t) costs a positive KL where beta_t and the posterior variance differ (small t)
    wrong = diffusion.vb_terms(noise, torch.ones_like(x0), x0, xt, t)
    assert (wrong[:4] > 1e-5).all() and (wrong >= 0).all()


def test_t0_term_is_the_continuous_gaussian_likelihood(diffusion):
    x0 = torch.zeros(1, 4, dtype=torch.float64)
    eps = torch.zeros(1, 4, dtype=torch.float64)
    t = torch.zeros(1, dtype=torch.int64)
    xt = diffusion.q_sample(x0, t, eps)
    v = torch.ones(1, 4, dtype=torch.float64)  # frac 1: variance beta_0
    nll = float(diffusion.vb_terms(eps, v, x0, xt, t)[0])
    want = 0.5 * math.log(2 * math.pi * diffusion.betas[0]) / math.log(2.0)  # bits per dim, x0 at the mean
    assert nll == pytest.approx(want, rel=1e-9)


class Constant(torch.nn.Module):
    """A 'network' whose outputs are free parameters (to inspect the loss gradients)."""

    def __init__(self, d):
        super().__init__()
        self.eps = torch.nn.Parameter(torch.zeros(d))
        self.v = torch.nn.Parameter(torch.zeros(d))

    def forward(self, x, t):
        return self.eps.expand_as(x), self.v.expand_as(x)


def test_hybrid_loss_stops_the_mean_in_the_vlb(diffusion):
    net = Constant(6)
    x0 = torch.randn(4, 6)
    t = torch.tensor([0, 5, 200, 900])
    noise = torch.randn(4, 6)
    out = diffusion.training_losses(net, x0, t, noise)
    out["vb"].sum().backward()
    assert net.eps.grad is None  # the vlb trains the variance only
    assert float(net.v.grad.abs().max()) > 0.0
    net.zero_grad()
    out = diffusion.training_losses(net, x0, t, noise)
    assert torch.allclose(out["loss"], out["mse"] + out["vb"])
    out["mse"].sum().backward()
    assert float(net.eps.grad.abs().max()) > 0.0 and net.v.grad is None


def test_respacing_keeps_the_cumulative_alphas(diffusion):
    keep = spaced_timesteps(T, 50)
    assert len(keep) == 50 and keep[0] == 0 and keep[-1] == T - 1
    spaced = respace(diffusion, 50)
    np.testing.assert_array_equal(spaced.timestep_map, keep)
    np.testing.assert_allclose(spaced.alphas_cumprod, diffusion.alphas_cumprod[keep], rtol=1e-12)
    assert respace(diffusion, T) is diffusion
    with pytest.raises(ValueError):
        spaced_timesteps(T, 0)


def oracle(diffusion, mu, s):
    """The exact noise prediction for data x0 ~ N(mu, s^2): E[eps | x_t]."""

    def denoise(x, t):
        assert isinstance(x, np.ndarray) and x.dtype == np.float32 and t.dtype == np.int64
        ac = diffusion.alphas_cumprod[t].astype(np.float32)[:, None]
        a, b = np.sqrt(ac), np.sqrt(1 - ac)
        eps = b * (x - a * mu) / (a * a * s * s + b * b)
        return eps.astype(np.float32), np.zeros_like(x)

    return denoise


@pytest.mark.parametrize("name,steps", [("ancestral", None), ("respaced", 100), ("ddim", 50)])
def test_samplers_reproduce_a_known_distribution(diffusion, name, steps):
    mu, s = 1.5, 0.3
    fn = samplers.get_sampler(name)
    x = fn(oracle(diffusion, mu, s), diffusion, (2000, 3), np.random.default_rng(0), steps=steps)
    assert x.shape == (2000, 3)
    assert float(x.mean()) == pytest.approx(mu, abs=0.03)
    assert float(x.std()) == pytest.approx(s, rel=0.1)


def test_samplers_draw_all_noise_from_the_generator(diffusion):
    den = oracle(diffusion, 0.0, 1.0)
    for name in ("respaced", "ddim"):
        fn = samplers.get_sampler(name)
        a = fn(den, diffusion, (5, 4), np.random.default_rng(7), steps=20)
        b = fn(den, diffusion, (5, 4), np.random.default_rng(7), steps=20)
        c = fn(den, diffusion, (5, 4), np.random.default_rng(8), steps=20)
        assert a.dtype == np.float32 and np.array_equal(a, b) and not np.allclose(a, c)
    with pytest.raises(ValueError):
        samplers.get_sampler("euler")


def test_sampling_keeps_the_variance_between_its_bounds_whatever_v(diffusion):
    spaced = respace(diffusion, 50)
    t = torch.tensor([1, 1, 1, 25])
    x = torch.zeros(4, 3)
    v = torch.tensor([[7.0] * 3, [-9.0] * 3, [0.0] * 3, [3.0] * 3])
    free = spaced.p_mean_variance(torch.zeros_like(x), v, x, t)["log_variance"]
    held = spaced.p_mean_variance(torch.zeros_like(x), v, x, t, clamp_variance=True)["log_variance"]
    lo = torch.from_numpy(spaced.posterior_log_variance_clipped[t.numpy()]).float()[:, None]
    hi = torch.from_numpy(np.log(spaced.betas[t.numpy()])).float()[:, None]
    assert bool((free[0] > hi[0] + 5).all())  # a stray v extrapolates far past beta_t
    assert bool(((held >= lo - 1e-6) & (held <= hi + 1e-6)).all())
    torch.testing.assert_close(held[0], hi[0].expand(3))
    torch.testing.assert_close(held[1], lo[1].expand(3))
    torch.testing.assert_close(held[2], free[2])


def test_the_reverse_step_is_the_same_on_numpy_arrays_and_torch_tensors(diffusion):
    spaced = respace(diffusion, 50)
    rng = np.random.default_rng(3)
    x, eps, v = (rng.standard_normal((4, 5)).astype(np.float32) for _ in range(3))
    t = np.array([0, 1, 25, 49])
    a = spaced.p_mean_variance(eps, 3 * v, x, t, clamp_variance=True)
    b = spaced.p_mean_variance(*(torch.from_numpy(z) for z in (eps, 3 * v, x, t)), clamp_variance=True)
    for key in ("mean", "log_variance", "pred_x0"):
        assert isinstance(a[key], np.ndarray) and a[key].dtype == np.float32 and a[key].shape == (4, 5)
        np.testing.assert_allclose(a[key], b[key].numpy(), rtol=1e-6, atol=1e-6)
    np.testing.assert_array_equal(spaced.model_timesteps(t), spaced.model_timesteps(torch.from_numpy(t)).numpy())


def test_respaced_sampling_stays_bounded_under_a_stray_variance_output(diffusion):
    def stray(x, t):
        eps, _ = oracle(diffusion, 0.0, 1.0)(x, t)
        return eps, np.full_like(x, 8.0)  # far outside [-1, 1]

    x = samplers.respaced(stray, diffusion, (500, 2), np.random.default_rng(0), steps=50)
    assert float(x.std()) < 2.0


def test_min_snr_weighting_lowers_the_noise_loss_of_low_noise_steps_only():
    diffusion = GaussianDiffusion(linear_betas(1000))
    torch.manual_seed(0)
    x0, noise = torch.randn(2, 8), torch.randn(2, 8)
    t = torch.tensor([10, 990])  # SNR far above 5 at t = 10, far below at t = 990
    denoise = lambda x, ts: (torch.zeros_like(x), torch.zeros_like(x))
    plain = diffusion.training_losses(denoise, x0, t, noise)
    weighted = diffusion.training_losses(denoise, x0, t, noise, min_snr_gamma=5.0)
    snr = diffusion.alphas_cumprod[10] / (1 - diffusion.alphas_cumprod[10])
    assert torch.allclose(weighted["mse"], plain["mse"])  # the figure recorded stays the plain one
    simple_w, simple_p = weighted["loss"] - weighted["vb"], plain["loss"] - plain["vb"]
    assert float(simple_w[0]) == pytest.approx(float(simple_p[0]) * 5.0 / snr, rel=1e-5)
    assert float(simple_w[1]) == pytest.approx(float(simple_p[1]), rel=1e-6)
