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


def test_vector_denoiser_on_some_channels_reads_only_those():
    torch.manual_seed(0)
    net = VectorDenoiser(hidden=32, blocks=1, time_dim=16, channels=5)
    for p in net.parameters():  # move off the zero start so the MLP's output shows
        torch.nn.init.normal_(p, std=0.1)
    x, t = torch.randn(3, 784), torch.tensor([5, 500, 900])
    with torch.no_grad():
        eps, v = net(x, t)
    changed = x.clone()
    changed[:, 5:] += 10.0
    with torch.no_grad():
        eps2, v2 = net(changed, t)
        gain = net.gain(net.time_act(net.time(t)))
    assert torch.allclose(v, v2) and float(v[:, 5:].abs().max()) == 0.0  # the MLP never sees channel 5 on
    assert torch.allclose(eps2[:, 5:] - eps[:, 5:], 10.0 * gain[:, 5:], atol=1e-4)  # the gain path alone
    assert torch.allclose(eps2[:, :5], eps[:, :5])  # the first five depend on themselves only
    with pytest.raises(ValueError, match="channels"):
        VectorDenoiser(hidden=8, blocks=1, time_dim=8, channels=0)


@pytest.mark.parametrize("config", [{"kind": "mlp", "hidden": 32, "blocks": 1, "time_dim": 16, "condition": 7},
                                    {"kind": "unet", "base": 8, "mults": [1, 2], "attention": [], "time_dim": 16,
                                     "condition": 7}])
def test_a_conditional_denoiser_reads_the_given_values_only(config):
    torch.manual_seed(0)
    net = build_denoiser(config)
    for p in net.parameters():  # off the zero start, so the condition's path shows
        torch.nn.init.normal_(p, std=0.1)
    x, t = torch.randn(3, 784), torch.tensor([5, 500, 900])
    cond, empty = torch.randn(3, 7), torch.zeros(3, 7)
    given = torch.tensor([[1.0, 0, 0, 0, 0, 0, 0]] * 3)
    with torch.no_grad():
        plain = net(x, t)[0]
        assert torch.allclose(net(x, t, cond, empty)[0], plain)  # an empty mask is the unconditional model
        one = net(x, t, cond, given)[0]
        moved = cond.clone()
        moved[:, 1:] += 5.0  # values that are not given change nothing
        assert torch.allclose(net(x, t, moved, given)[0], one)
        moved[:, 0] += 5.0
        assert not torch.allclose(net(x, t, moved, given)[0], one, atol=1e-4)
        assert not torch.allclose(one, plain, atol=1e-4)
