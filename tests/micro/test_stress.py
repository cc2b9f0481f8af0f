"""Eigen-analysis of known stress and strain-rate tensors."""
import numpy as np
import pytest

from micromacro import micro


def rotation(seed):
    q, _ = np.linalg.qr(np.random.default_rng(seed).normal(size=(3, 3)))
    return q * np.sign(np.linalg.det(q))


def test_3d_principal_stresses_deviator_and_shape_factor():
    rot = rotation(0)
    sigma = rot @ np.diag([3.0, 2.0, 1.0]) @ rot.T
    a = micro.stress_analysis(sigma)
    np.testing.assert_allclose(a.eigenvalues, [3.0, 2.0, 1.0])
    assert a.p == pytest.approx(2.0)
    assert a.sigma_D == pytest.approx(1.0)  # sqrt(4 + 1 + 1) / sqrt(6)
    assert a.s_D == pytest.approx(0.5)
    assert a.lambda_sigma == pytest.approx(2.0 / 3.0)
    assert a.sin_phi_star == pytest.approx(0.5)
    np.testing.assert_allclose(np.abs(np.sum(a.directions * rot, axis=0)), 1.0)  # columns match up to sign


def test_2d_plane_shear_descriptors():
    sxx, syy, sxy = 1.2, 1.0, -0.3
    a = micro.stress_analysis(np.array([[sxx, sxy], [sxy, syy]]))
    q = np.hypot(0.5 * (sxx - syy), sxy)
    assert a.p == pytest.approx(1.1)
    np.testing.assert_allclose(a.eigenvalues, [1.1 + q, 1.1 - q])
    assert a.sigma_D == pytest.approx(q)
    assert a.sin_phi_star == pytest.approx(q / 1.1)
    assert a.mu == pytest.approx(0.3) and a.tau == pytest.approx(0.3)
    assert a.delta == pytest.approx(0.1)
    assert a.theta_sigma == pytest.approx(np.mod(0.5 * np.arctan2(2 * sxy, sxx - syy), np.pi))
    assert np.isnan(a.lambda_sigma)


def test_vectorised_over_profiles_and_cylindrical_shear_stress():
    rng = np.random.default_rng(1)
    s = rng.normal(size=(5, 4, 3, 3))
    s = s + np.swapaxes(s, -1, -2) + 10 * np.eye(3)
    a = micro.stress_analysis(s, flow_axis=1, gradient_axis=0)
    assert a.p.shape == (5, 4) and a.eigenvalues.shape == (5, 4, 3)
    np.testing.assert_allclose(a.tau, np.hypot(s[..., 0, 1], s[..., 2, 1]))  # sqrt(s_rphi^2 + s_zphi^2)
    np.testing.assert_allclose(a.eigenvalues.sum(axis=-1), np.trace(s, axis1=-2, axis2=-1))
    one = micro.stress_analysis(s[2, 3], flow_axis=1, gradient_axis=0)
    assert one.sigma_D == pytest.approx(a.sigma_D[2, 3])


def test_shear_rate_and_strain_rate_directions():
    d = np.zeros((3, 3))
    d[0, 1] = d[1, 0] = 1.5  # v_x = 3 y
    assert micro.shear_rate(d) == pytest.approx(3.0)
    dirs = micro.strain_rate_directions(d)
    np.testing.assert_allclose(dirs["eigenvalues"], [-1.5, 0.0, 1.5], atol=1e-15)
    np.testing.assert_allclose(np.abs(dirs["compressive"]), [np.sqrt(0.5), np.sqrt(0.5), 0.0])
    assert dirs["compressive"][0] * dirs["compressive"][1] < 0  # along 135 degrees
    assert dirs["tensile"][0] * dirs["tensile"][1] > 0  # along 45 degrees
    np.testing.assert_allclose(np.abs(dirs["neutral"]), [0.0, 0.0, 1.0], atol=1e-15)
    assert micro.shear_rate(np.eye(2)) == pytest.approx(0.0)  # isotropic expansion is no shear


@pytest.mark.parametrize("g_r, g_z", [(0.3, 0.4), (-0.3, 0.4), (0.5, -0.1), (0.0, 1.0)])
def test_shear_plane_tilt(g_r, g_z):
    """D_rphi = gdot_r / 2, D_zphi = gdot_z / 2 in (r, phi, z): tilt = arccos(gdot_r / gdot) (seed 001)."""
    d = np.zeros((3, 3))
    d[0, 1] = d[1, 0] = g_r / 2
    d[2, 1] = d[1, 2] = g_z / 2
    tilt, normal = micro.shear_plane_tilt(d, flow_axis=1, reference_axis=0)
    assert tilt == pytest.approx(np.arccos(g_r / np.hypot(g_r, g_z)))
    np.testing.assert_allclose(normal, np.array([g_r, 0.0, g_z]) / np.hypot(g_r, g_z), atol=1e-12)
    assert np.isnan(micro.shear_plane_tilt(np.zeros((3, 3)))[0])


def test_bad_tensors_rejected():
    with pytest.raises(ValueError, match="shape"):
        micro.stress_analysis(np.zeros((3, 2)))
    with pytest.raises(ValueError, match="distinct"):
        micro.stress_analysis(np.eye(2), flow_axis=1, gradient_axis=1)
