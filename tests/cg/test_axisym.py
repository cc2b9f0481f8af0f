"""2D axisymmetric (r, z) coarse-graining of 3D snapshots on cases with known answers."""
import numpy as np
import pytest

from micromacro import cg
from micromacro.cg.kernels import KERNELS
from micromacro.micro import shear_plane_tilt
from tests import naive_cg as naive
from tests.cg.snapshots import random_gas, rings
from tests.cg.test_profile import quadrature

NAMES = sorted(KERNELS)
WEDGE = np.pi / 2


def ring_gas(seed=3):
    """Random 3D gas in a quarter ring r in [2, 4], z in [0, 2], with random contacts."""
    snap = random_gas(seed=seed, dim=3, n=30, periodic=(False, False, False), n_contacts=10, n_flat=2,
                      cutoff=1.0, box=(1.0, 1.0, 2.0))
    rng = np.random.default_rng(seed)
    r, phi = rng.uniform(2.0, 4.0, snap.n), rng.uniform(0.0, WEDGE, snap.n)
    x = np.column_stack((r * np.cos(phi), r * np.sin(phi), snap.x[:, 2]))
    c = snap.contacts
    free = c.j >= 0
    c.branch[free] = x[c.j[free]] - x[c.i[free]]
    snap.x = x
    return snap


@pytest.mark.parametrize("name", NAMES)
def test_mass_integral(name):
    snap = ring_gas()
    w = 0.3
    s = naive.reach(name, w)
    r, wr = quadrature(np.concatenate([np.hypot(snap.x[:, 0], snap.x[:, 1]) + d for d in (-s, 0, s)]), 1.0, 5.0)
    z, wz = quadrature(np.concatenate([snap.x[:, 2] + d for d in (-s, 0, s)]), -1.0, 3.0)
    f = cg.axisymmetric(snap, r, z, kernel=name, width=w, wedge=WEDGE)
    mass = np.einsum("k,l,kl->", wr * WEDGE * r, wz, f.data["density"])
    assert mass == pytest.approx(snap.mass.sum(), rel=1e-10)


@pytest.mark.parametrize("name", NAMES)
def test_contact_stress_invariants_integrate_to_virial(name):
    """Rotation into (r, phi, z) keeps the trace and the zz component: their integrals are sum f.s and sum f_z s_z."""
    snap = ring_gas()
    w, nq = 0.3, 2
    s = naive.reach(name, w)
    c = snap.contacts
    nodes = (np.polynomial.legendre.leggauss(nq)[0] + 1) / 2
    pts = snap.x[c.i][:, None, :] + nodes[None, :, None] * c.branch[:, None, :]
    r_q, z_q = np.hypot(pts[..., 0], pts[..., 1]).ravel(), pts[..., 2].ravel()
    r, wr = quadrature(np.concatenate([r_q + d for d in (-s, 0, s)]), 1.0, 5.0, nodes=6)
    z, wz = quadrature(np.concatenate([z_q + d for d in (-s, 0, s)]), -1.0, 3.0, nodes=6)
    f = cg.axisymmetric(snap, r, z, kernel=name, width=w, wedge=WEDGE, n_quad=nq)
    sig = f.data["contact_stress"]
    weight = np.outer(wr * WEDGE * r, wz)
    trace = np.einsum("kl,klaa->", weight, sig)
    assert trace == pytest.approx(np.sum(c.force * c.branch), rel=1e-10)
    assert np.einsum("kl,kl->", weight, sig[..., 2, 2]) == pytest.approx(np.sum(c.force[:, 2] * c.branch[:, 2]),
                                                                        rel=1e-10)


@pytest.mark.parametrize("name", NAMES)
def test_axisymmetric_velocity_gradient_on_rings(name):
    """v_r = a r, v_phi = Omega r + s z, v_z = b z on a ring lattice: the cylindrical gradient, exactly.

    Grid points on the rings see symmetric kernel weights, so V on the grid is exactly
    linear and finite differences exact; the hoop terms -V_phi/r and V_r/r are checked.
    """
    a, om, s, b = 0.2, 0.5, 0.3, -0.1

    def velocity(x):
        r = np.hypot(x[:, 0], x[:, 1])
        e_r, e_phi = np.column_stack((x[:, 0] / r, x[:, 1] / r)), np.column_stack((-x[:, 1] / r, x[:, 0] / r))
        v_phi = om * r + s * x[:, 2]
        return np.column_stack((a * r[:, None] * e_r + v_phi[:, None] * e_phi, b * x[:, 2]))

    h = 0.1
    snap = rings(1.0 + h * np.arange(31), h * np.arange(31), velocity=velocity, wedge=WEDGE)
    f = cg.axisymmetric(snap, 1.0 + h * np.arange(31), h * np.arange(31), kernel=name, width=1.4 * h, wedge=WEDGE)
    # kinetic stress: zero where the kernel reaches only rings whose V is exact (5 rings from the lattice edge)
    np.testing.assert_allclose(f.data["kinetic_stress"][9:22, 9:22], 0.0, atol=1e-12)
    inner = slice(5, 26)
    rg, zg = f.grid["r"][inner], f.grid["z"][inner]
    rr, zz = np.meshgrid(rg, zg, indexing="ij")
    f.data = {k: v[inner, inner] for k, v in f.data.items()}
    np.testing.assert_allclose(f.data["velocity"][..., 1], om * rr + s * zz, rtol=1e-10)
    expected = np.zeros(rr.shape + (3, 3))
    expected[..., 0, 0] = a
    expected[..., 0, 1] = -om - s * zz / rr
    expected[..., 1, 0] = om
    expected[..., 1, 1] = a
    expected[..., 1, 2] = s
    expected[..., 2, 2] = b
    np.testing.assert_allclose(f.data["velocity_gradient"][1:-1, 1:-1], expected[1:-1, 1:-1], rtol=1e-9, atol=1e-11)
    mass_per_ring = 12 * snap.mass[0]
    ring_density = mass_per_ring / (WEDGE * rr * (1.4 * h) ** 2)
    if name == "heaviside":  # bins 1.4 h wide around a ring hold exactly that ring
        np.testing.assert_allclose(f.data["density"], ring_density, rtol=1e-12)


def test_shear_plane_tilt_of_split_bottom_like_flow():
    """v_phi = Omega r + s z: gdot_r = -s z / r, gdot_z = s; tilt = arccos(gdot_r / gdot) (seed 001)."""
    om, s = 0.5, 0.3
    h = 0.1

    def velocity(x):
        r = np.hypot(x[:, 0], x[:, 1])
        v_phi = om * r + s * x[:, 2]
        return np.column_stack((-x[:, 1] / r * v_phi, x[:, 0] / r * v_phi, np.zeros(len(x))))

    snap = rings(1.0 + h * np.arange(21), h * np.arange(21), velocity=velocity, wedge=WEDGE)
    rg, zg = 1.0 + h * np.arange(7, 14), h * np.arange(7, 14)
    f = cg.axisymmetric(snap, rg, zg, width=1.4 * h, wedge=WEDGE)
    rr, zz = np.meshgrid(rg, zg, indexing="ij")
    g_r, g_z = -s * zz / rr, s
    tilt, normal = shear_plane_tilt(f.data["strain_rate"], flow_axis=1, reference_axis=0)
    np.testing.assert_allclose(tilt, np.arccos(g_r / np.hypot(g_r, g_z)), rtol=1e-9)
    np.testing.assert_allclose(f.data["shear_rate"], np.hypot(g_r, g_z), rtol=1e-9)


def test_axisymmetric_rejects_bad_input():
    snap = ring_gas()
    with pytest.raises(ValueError, match="r_points must be > 0"):
        cg.axisymmetric(snap, [0.0, 1.0], [0.0, 1.0], width=0.2)
    with pytest.raises(ValueError, match="wedge"):
        cg.axisymmetric(snap, [1.0, 2.0], [0.0, 1.0], width=0.2, wedge=7.0)
    with pytest.raises(ValueError, match="3D snapshot"):
        cg.axisymmetric(random_gas(), [1.0, 2.0], [0.0, 1.0], width=0.2)
