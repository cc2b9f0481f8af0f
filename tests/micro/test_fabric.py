"""Fabric and force tensors, Fourier anisotropies from tensors and from histograms, friction estimates."""
import numpy as np
import pytest

from micromacro import micro
from tests.cg.snapshots import random_gas

TRUE = {"a_c": 0.3, "theta_c": 2.4, "a_n": 0.25, "theta_n": 2.5, "a_t": 0.08, "theta_t": 2.3}


def _forces(theta, fn_scale, ft_noise, p):
    n = np.column_stack((np.cos(theta), np.sin(theta)))
    t = np.column_stack((-n[:, 1], n[:, 0]))
    fn = (1.0 + p["a_n"] * np.cos(2 * (theta - p["theta_n"]))) * fn_scale
    ft = -p["a_t"] * np.sin(2 * (theta - p["theta_t"])) + ft_noise
    return n, fn[:, None] * n + ft[:, None] * t


def synthetic(seed, count, p=TRUE):
    """Contacts with theta ~ P(theta) = (1 + a_c cos 2(theta - theta_c))/2pi (rejection sampling), normal
    forces f_n(theta) times gamma(2) noise of mean 1, tangential forces f_t(theta) plus normal noise."""
    rng = np.random.default_rng(seed)
    theta = rng.uniform(0, 2 * np.pi, 3 * count)
    keep = rng.uniform(0, 1 + p["a_c"], theta.size) < 1 + p["a_c"] * np.cos(2 * (theta - p["theta_c"]))
    theta = theta[keep][:count]
    return _forces(theta, rng.gamma(2.0, 0.5, count), 0.1 * rng.normal(size=count), p)


def quantile_set(count, p=TRUE):
    """Deterministic contacts at the quantiles of P(theta) with noise-free Fourier forces (fbar = 1)."""
    grid = np.linspace(0, 2 * np.pi, 400001)
    cdf = (grid + 0.5 * p["a_c"] * (np.sin(2 * (grid - p["theta_c"])) + np.sin(2 * p["theta_c"]))) / (2 * np.pi)
    theta = np.interp((np.arange(count) + 0.5) / count, cdf, grid)
    return _forces(theta, np.ones(count), np.zeros(count), p)


def _angle_diff(a, b):
    return (a - b + np.pi / 2) % np.pi - np.pi / 2


def _as_dict(a):
    return {k: getattr(a, k) for k in TRUE}


@pytest.mark.parametrize("method", [micro.anisotropy_tensor, micro.anisotropy_histogram])
def test_recovers_anisotropies_within_statistical_error(method):
    """Estimates within 4 standard errors, the errors measured from 10 disjoint sub-samples."""
    n, f = synthetic(0, 200000)
    est = _as_dict(method(n, f))
    subs = [_as_dict(method(n[k::10], f[k::10])) for k in range(10)]
    for key, true in TRUE.items():
        values = np.array([s[key] for s in subs])
        if key.startswith("theta"):
            err = np.std(_angle_diff(values, est[key]), ddof=1) / np.sqrt(10)
            assert abs(_angle_diff(est[key], true)) < 4 * err, key
        else:
            err = np.std(values, ddof=1) / np.sqrt(10)
            assert abs(est[key] - true) < 4 * err, key


def test_tensor_and_histogram_agree_on_large_samples():
    n, f = synthetic(1, 200000)
    tensor, hist = micro.anisotropy_tensor(n, f), micro.anisotropy_histogram(n, f, n_bins=72)
    sigma = {"a_c": 0.0032, "theta_c": 0.005, "a_n": 0.0027, "theta_n": 0.0056, "a_t": 0.00035, "theta_t": 0.0019}
    for key in TRUE:  # their difference is far below the statistical error of either
        diff = getattr(tensor, key) - getattr(hist, key)
        assert abs(_angle_diff(diff, 0.0) if key.startswith("theta") else diff) < sigma[key], key
    assert hist.histograms["P"].sum() * np.pi / 72 == pytest.approx(0.5)
    assert tensor.f_mean == pytest.approx(hist.f_mean, rel=1e-3)


def test_exact_tensor_inversion_and_first_order_form():
    """Noise-free quantile set: the exact inversion returns the parameters; seed 004's first-order form
    returns |u + v| / (1 + Re(u v*)/2) - a_c for a_n."""
    n, f = quantile_set(100000)
    exact = micro.anisotropy_tensor(n, f)
    for key, true in TRUE.items():
        assert getattr(exact, key) == pytest.approx(true, abs=1e-6), key
    assert exact.f_mean == pytest.approx(1.0, abs=1e-6)
    first = micro.anisotropy_tensor(n, f, first_order=True)
    u = TRUE["a_c"] * np.exp(2j * TRUE["theta_c"])
    v = TRUE["a_n"] * np.exp(2j * TRUE["theta_n"])
    assert first.a_n == pytest.approx(abs(u + v) / (1 + 0.5 * (u * np.conj(v)).real) - TRUE["a_c"], abs=1e-6)
    assert first.method == "tensor-first-order" and abs(first.a_n - TRUE["a_n"]) > 1e-3
    est = micro.friction_estimates(exact)
    assert est["mu_star"] == pytest.approx(0.5 * (0.3 + 0.25 + 0.08), abs=1e-6)
    assert est["mu_harmonic"] == pytest.approx(0.5 * (0.3 * abs(np.sin(4.8)) + 0.25 * abs(np.sin(5.0))), abs=1e-6)


def test_tensors_and_deviatoric_fabric():
    n = np.array([[1.0, 0.0], [0.0, 1.0], [0.0, -1.0], [np.sqrt(0.5), np.sqrt(0.5)]])
    f = np.array([[2.0, 0.5], [0.1, 1.0], [0.0, -1.0], [1.0, 1.0]])
    fab = micro.fabric_tensor(n)
    assert np.trace(fab) == pytest.approx(1.0)
    np.testing.assert_allclose(fab, [[0.375, 0.125], [0.125, 0.625]])
    chi_n, chi_t = micro.force_tensors(n, f)
    np.testing.assert_allclose(chi_n + chi_t, np.einsum("ca,cb->ab", f, n) / 4)
    np.testing.assert_allclose(chi_n, chi_n.T)
    assert micro.deviatoric_fabric(np.diag([1.0, 2.0, 4.0])) == pytest.approx(np.sqrt(7.0))
    assert micro.deviatoric_fabric(np.diag([0.7, 0.3])) == pytest.approx(0.4)
    np.testing.assert_allclose(micro.deviatoric_fabric(np.stack([np.eye(3), np.diag([1.0, 2.0, 4.0])])),
                               [0.0, np.sqrt(7.0)])


def test_contacts_input_excludes_walls_and_needs_2d():
    snap = random_gas(seed=2, n_walls=6, n_flat=4)
    a = micro.anisotropy_tensor(snap)
    bulk = micro.select_contacts(snap)
    b = micro.anisotropy_tensor(bulk.normal, bulk.force)
    assert a == b and len(bulk) < len(snap.contacts)
    with pytest.raises(ValueError, match="2D"):
        micro.anisotropy_histogram(random_gas(seed=2, dim=3))
    with pytest.raises(ValueError, match="forces must be"):
        micro.anisotropy_tensor(bulk.normal, bulk.force[:-1])
