import torch
from torch import nn

from sandgen.model.autoencoder import PointAutoencoder


def test_layers_are_the_papers():
    ae = PointAutoencoder()
    enc = list(ae.encoder)
    assert [type(m) for m in enc] == [nn.Conv1d, nn.PReLU, nn.Conv1d, nn.PReLU, nn.AdaptiveMaxPool1d]
    assert (enc[0].in_channels, enc[0].out_channels, enc[2].out_channels) == (11, 64, 784)
    dec = list(ae.decoder)
    assert [type(m) for m in dec] == [nn.Conv1d, nn.PReLU, nn.Conv1d]
    assert (dec[0].in_channels, dec[0].out_channels, dec[2].out_channels) == (784, 64, 1800)


def test_shapes_and_point_order_invariance_of_the_latent():
    torch.manual_seed(0)
    ae = PointAutoencoder().eval()
    x = torch.randn(3, 11, 600)
    z = ae.encode(x)
    assert z.shape == (3, 784)
    assert ae.decode(z).shape == (3, 600, 3)
    perm = torch.randperm(600)
    assert torch.allclose(ae.encode(x[:, :, perm]), z, atol=1e-6)  # max pooling: a set function
