import numpy as np
import torch

from sandgen.model.chamfer import chamfer, chamfer_matrix


def brute_chamfer(a: np.ndarray, b: np.ndarray) -> float:
    ab = [min(float(((p - q) ** 2).sum()) for q in b) for p in a]
    ba = [min(float(((q - p) ** 2).sum()) for p in a) for q in b]
    return float(np.mean(ab) + np.mean(ba))


def test_chamfer_matches_brute_force():
    rng = np.random.default_rng(0)
    a = rng.normal(size=(3, 17, 3))
    b = rng.normal(size=(3, 11, 3)) * 2 + 0.5
    got = chamfer(torch.from_numpy(a), torch.from_numpy(b)).numpy()
    want = [brute_chamfer(a[i], b[i]) for i in range(3)]
    np.testing.assert_allclose(got, want, rtol=1e-9)


def test_chamfer_of_identical_clouds_is_zero_and_symmetric():
    rng = np.random.default_rng(1)
    a = torch.from_numpy(rng.normal(size=(2, 30, 3)).astype(np.float32))
    b = torch.from_numpy(rng.normal(size=(2, 30, 3)).astype(np.float32))
    assert torch.allclose(chamfer(a, a), torch.zeros(2), atol=1e-5)
    assert torch.allclose(chamfer(a, b), chamfer(b, a), rtol=1e-5)


def test_chamfer_matrix_matches_pairwise_calls():
    rng = np.random.default_rng(2)
    a = torch.from_numpy(rng.normal(size=(5, 20, 3)))
    b = torch.from_numpy(rng.normal(size=(4, 20, 3)))
    m = chamfer_matrix(a, b, block=2)
    assert m.shape == (5, 4)
    for i in range(5):
        for j in range(4):
            assert abs(float(m[i, j]) - brute_chamfer(a[i].numpy(), b[j].numpy())) < 1e-9


def test_the_matrix_of_a_set_with_itself_is_the_full_one_computed_once_per_pair():
    torch.manual_seed(1)
    a = torch.randn(7, 30, 3)
    full = chamfer_matrix(a, a, block=3)
    own = chamfer_matrix(a, block=2)
    assert torch.equal(own, own.T) and torch.all(own.diagonal() == 0)
    off = ~torch.eye(7, dtype=torch.bool)
    assert torch.allclose(own[off], full[off], rtol=1e-5, atol=1e-6)
