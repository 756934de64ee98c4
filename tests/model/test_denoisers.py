import pytest
import torch

from sandgen.model.denoisers import UNet, VectorDenoiser, build_denoiser, n_parameters
from sandgen.model.presets import PRESETS, get_preset


def test_every_preset_builds_a_denoiser_of_the_latent_shape():
    torch.manual_seed(0)
    for name in PRESETS:
        net = build_denoiser(get_preset(name)["denoiser"])
        eps, v = net(torch.randn(2, 784), torch.tensor([0, 999]))
        assert eps.shape == (2, 784) and v.shape == (2, 784)


def test_paper_unet_is_the_papers_layout_and_trains():
    cfg = get_preset("paper")["denoiser"]
    assert cfg == {"kind": "unet", "base": 32, "mults": [1, 2, 4, 8], "attention": [32, 16, 8], "time_dim": 128}
    torch.manual_seed(0)
    net = build_denoiser(cfg)
    assert isinstance(net, UNet)
    attn = [m for m in net.modules() if type(m).__name__ == "Attention"]
    assert len(attn) == 3 + 1 + 6  # 32, 16, 8 on the way down, the middle, two per level on the way up
    opt = torch.optim.Adam(net.parameters(), lr=1e-4)
    x, t = torch.randn(2, 784), torch.tensor([3, 500])
    for _ in range(2):
        eps, v = net(x, t)
        loss = (eps ** 2).mean() + (v ** 2).mean()
        opt.zero_grad()
        loss.backward()
        opt.step()
    assert all(p.grad is not None for p in net.parameters())


def test_unknown_kind_is_an_error():
    with pytest.raises(ValueError):
        build_denoiser({"kind": "transformer"})
    with pytest.raises(ValueError):
        get_preset("huge")


def test_vector_denoiser_starts_at_zero_output():
    net = VectorDenoiser(hidden=32, blocks=1, time_dim=16)
    eps, v = net(torch.randn(4, 784), torch.tensor([0, 1, 2, 3]))
    assert eps.abs().max().item() == 0.0 and v.abs().max().item() == 0.0
    assert n_parameters(net) > 0
