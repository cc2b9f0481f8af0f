"""1D profiles and whole-cell averages on cases with known answers."""
import numpy as np
import pytest

from micromacro import cg
from micromacro.cg.kernels import KERNELS
from tests import naive_cg as naive
from tests.cg.snapshots import random_gas, triangular_packing

NAMES = sorted(KERNELS)


def quadrature(breaks, lo, hi, period=0.0, nodes=8):
    """Piecewise Gauss-Legendre points and weights on [lo, hi] with the given break points.

    Every coarse-grained profile is smooth between the kernels' kinks, so this
    integrates it to rounding error.
    """
    breaks = np.asarray(breaks, dtype=np.float64)
    if period > 0.0:
        breaks = lo + np.mod(breaks - lo, period)
    edges = np.unique(np.concatenate(([lo, hi], breaks[(breaks > lo) & (breaks < hi)])))
    edges = edges[np.concatenate(([True], np.diff(edges) > 1e-12))]
    t, wt = np.polynomial.legendre.leggauss(nodes)
    a, b = edges[:-1, None], edges[1:, None]
    return (0.5 * (a + b) + 0.5 * (b - a) * t).ravel(), (0.5 * (b - a) * wt).ravel()


def breaks_of(snap, axis, reach):
    y = snap.x[:, axis]
    c = snap.contacts
    a = snap.x[c.i, axis]
    ends = np.concatenate((y, a, a + c.branch[:, axis], a + np.sign(c.branch[:, axis]) * snap.radius[c.i]))
    return np.concatenate([ends + s for s in (-reach, 0.0, reach)])


@pytest.mark.parametrize("name", NAMES)
@pytest.mark.parametrize("periodic", [False, True])
def test_mass_and_virial_integrals(name, periodic):
    """int rho A dy = total mass and int sigma^c A dy = sum f (x) b (exact identities), with Lees-Edwards."""
    snap = random_gas(seed=7, periodic=(True, periodic), le_offset=1.3 if periodic else 0.0, le_rate=0.4)
    w = 0.45
    reach = naive.reach(name, w)
    lo, hi = (0.0, 8.0) if periodic else (-3.0, 11.0)
    y, wt = quadrature(breaks_of(snap, 1, reach), lo, hi, period=8.0 if periodic else 0.0)
    f = cg.profile(snap, y, axis=1, kernel=name, width=w)
    area = f.attrs["cross_section"]
    assert np.sum(f.data["density"] * wt) * area == pytest.approx(snap.mass.sum(), rel=1e-10)
    virial = np.einsum("ca,cb->ab", snap.contacts.force, snap.contacts.branch)
    np.testing.assert_allclose(np.einsum("k,kab->ab", wt, f.data["contact_stress"]) * area, virial,
                               rtol=1e-10, atol=1e-10 * np.abs(virial).max())
    momentum = (snap.mass[:, None] * snap.v).sum(axis=0)
    if not periodic:  # with Lees-Edwards the images carry extra momentum near the wrap
        np.testing.assert_allclose(np.sum(f.data["momentum"] * wt[:, None], axis=0) * area, momentum, rtol=1e-10)


def test_virial_integral_3d_profile_along_z():
    snap = random_gas(seed=8, dim=3, n=50, periodic=(True, True, True), n_contacts=70, box=(5.0, 4.0, 6.0))
    w = 0.5
    z, wt = quadrature(breaks_of(snap, 2, 1.5), 0.0, 6.0, period=6.0)
    f = cg.profile(snap, z, axis=2, width=w)
    virial = np.einsum("ca,cb->ab", snap.contacts.force, snap.contacts.branch)
    np.testing.assert_allclose(np.einsum("k,kab->ab", wt, f.data["contact_stress"]) * 20.0, virial,
                               rtol=1e-10, atol=1e-10 * np.abs(virial).max())
    cell = cg.cell(snap)
    np.testing.assert_allclose(cell.data["contact_stress"] * 120.0, virial, rtol=1e-12)


@pytest.mark.parametrize("name", NAMES)
def test_lattice_bulk_density(name):
    """Rows of a triangular lattice (spacing h): exact bulk density over a lattice period for every kernel.

    Pointwise, a kernel with a finite support sums over lattice rows with a ripple:
    none for Heaviside bins two rows wide, about 3e-3 for the Gaussian (its
    truncation jump) and 3e-4 for Lucy at w = 2h.
    """
    snap, _ = triangular_packing(columns=10, rows=30, grain_wall=False)
    h = np.sqrt(3.0) / 2.0
    bulk = 10 * snap.mass[0] / (10.0 * h)
    w = 2.0 * h
    y0 = 0.5 + 12 * h
    y, wt = quadrature([y0 + k * h / 4 for k in range(5)], y0, y0 + h, nodes=10)
    f = cg.profile(snap, y, kernel=name, width=w)
    assert np.sum(f.data["density"] * wt) / h == pytest.approx(bulk, rel=1e-12)
    ripple = {"heaviside": 1e-13, "gaussian": 4e-3, "lucy": 5e-4}[name]
    np.testing.assert_allclose(f.data["density"], bulk, rtol=ripple)
    np.testing.assert_allclose(f.data["volume_fraction"][0] / (f.data["density"][0] / snap.mass[0]),
                               np.pi * 0.25, rtol=1e-12)


@pytest.mark.parametrize("name", NAMES)
def test_affine_velocity_gradient(name):
    """v = (gdot y + u0, eps y): the profile's gradient column equals the imposed one, any kernel.

    Grid points one lattice spacing apart see the same kernel-row arrangement, so
    V(y_k) = a + b (y_k + const) and the differences are exact.
    """
    snap, _ = triangular_packing(columns=8, rows=30, grain_wall=False)
    snap.v = np.column_stack((0.7 * snap.x[:, 1] + 0.2, -0.05 * snap.x[:, 1]))
    h = np.sqrt(3.0) / 2.0
    y = 0.5 + h * np.arange(8, 22) + 0.3 * h
    f = cg.profile(snap, y, kernel=name, width=1.5 * h)
    grad = f.data["velocity_gradient"]
    np.testing.assert_allclose(grad[:, :, 1], np.tile([0.7, -0.05], (len(y), 1)), rtol=1e-10, atol=1e-12)
    np.testing.assert_array_equal(grad[:, :, 0], 0.0)
    np.testing.assert_allclose(f.data["strain_rate"][:, 0, 1], 0.35, rtol=1e-10)
    np.testing.assert_allclose(f.data["shear_rate"], np.sqrt(0.7**2 + 0.05**2), rtol=1e-10)


@pytest.mark.parametrize("name", NAMES)
def test_lees_edwards_lattice(name):
    """A lattice filling a Lees-Edwards box with v_x = gdot y: V = gdot y on the whole period,
    the strain rate is gdot/2 at every point including the wrap, and the kinetic stress vanishes."""
    snap, _ = triangular_packing(columns=8, rows=20, grain_wall=False)
    h = np.sqrt(3.0) / 2.0
    snap.contacts = snap.contacts.select(snap.contacts.j >= 0)
    snap.box_lo, snap.box_hi = np.array([0.0, 0.5 - h / 2]), np.array([8.0, 0.5 - h / 2 + 20 * h])
    snap.periodic = np.array([True, True])
    snap.le_rate, snap.le_offset = 0.3, 1.1
    snap.v = np.column_stack((0.3 * (snap.x[:, 1] - snap.box_lo[1]), np.zeros(snap.n)))
    y = snap.box_lo[1] + h * np.arange(20)  # midway between rows: no lattice offset by symmetry
    f = cg.profile(snap, y, kernel=name, width=1.4 * h)  # (3w not on a row: no rounding at the cut)
    np.testing.assert_allclose(f.data["velocity"][:, 0], 0.3 * (y - snap.box_lo[1]), rtol=1e-10, atol=1e-12)
    np.testing.assert_allclose(f.data["strain_rate"][:, 0, 1], 0.15, rtol=1e-10)
    np.testing.assert_allclose(f.data["kinetic_stress"], 0.0, atol=1e-12)


def test_cell_regression_gradient_and_kinetic_stress():
    snap = random_gas(seed=9, periodic=(False, False))
    grad = np.array([[0.3, 1.2], [-0.4, 0.1]])
    noise = snap.v.copy()
    snap.v = snap.x @ grad.T + 0.5
    f = cg.cell(snap, lo=[-1.0, -1.0], hi=[11.0, 9.0])
    np.testing.assert_allclose(f.data["velocity_gradient"], grad, rtol=1e-12)
    np.testing.assert_allclose(f.data["strain_rate"], 0.5 * (grad + grad.T), rtol=1e-12)
    snap.v = noise
    f = cg.cell(snap, lo=[-1.0, -1.0], hi=[11.0, 9.0])
    m = snap.mass
    dv = noise - (m[:, None] * noise).sum(0) / m.sum()
    np.testing.assert_allclose(f.data["kinetic_stress"], np.einsum("n,na,nb->ab", m, dv, dv) / 120.0, rtol=1e-12)
    assert f.data["density"] == pytest.approx(m.sum() / 120.0)


@pytest.mark.parametrize("grain_wall", [True, False])
@pytest.mark.parametrize("name", NAMES)
def test_walls_compressed_packing(grain_wall, name):
    """Static triangular packing between walls: bulk sigma_yy = wall force / length, sigma_xy = 0."""
    snap, pressure = triangular_packing(columns=12, rows=16, grain_wall=grain_wall)
    h = np.sqrt(3.0) / 2.0
    bottom = 0.5 + h / 2 if grain_wall else 0.0
    top = snap.box_hi[1]
    w = 0.8
    y = np.linspace(bottom + 4 * w, top - 4 * w, 25)
    f = cg.profile(snap, y, kernel=name, width=w)
    sigma = f.data["stress"]
    np.testing.assert_allclose(sigma[:, 1, 1], pressure, rtol=1e-10)
    np.testing.assert_allclose(sigma[:, 0, 1], 0.0, atol=1e-10 * pressure)
    np.testing.assert_allclose(sigma[:, 1, 0], 0.0, atol=1e-10 * pressure)
    cell = cg.cell(snap, lo=[0.0, bottom], hi=[12.0, top])
    assert cell.data["contact_stress"][1, 1] == pytest.approx(pressure, rel=1e-12)
    wall_force = -np.sum(snap.contacts.force[snap.contacts.j == -2, 1])
    assert -wall_force / 12.0 == pytest.approx(pressure, rel=1e-12)


@pytest.mark.parametrize("name", NAMES)
@pytest.mark.parametrize("periodic", [False, True])
def test_profile_matches_naive(name, periodic):
    """All deposited fields against the definitions coded naively (walls, flat walls, Lees-Edwards)."""
    snap = random_gas(seed=11, n=30, n_contacts=40, n_walls=4, n_flat=3, periodic=(True, periodic),
                      le_offset=0.7, le_rate=0.25 if periodic else 0.0, box=(6.0, 5.0))
    points = np.linspace(0.4, 4.6, 12) if periodic else np.linspace(0.5, 4.5, 12)
    w = 0.9
    f = cg.profile(snap, points, kernel=name, width=w)
    ref = naive.profile_fields(snap, points, 1, name, w)
    names = ["density", "momentum", "contact_stress", "fabric"] + ([] if name == "heaviside" else ["kinetic_stress"])
    for field in names:
        np.testing.assert_allclose(f.data[field], ref[field], rtol=1e-9, atol=1e-11, err_msg=field)
    assert f.units["contact_stress"] == "Pa" and f.units["density"] == "kg m^-3"


def test_snapshot_without_contacts():
    snap = random_gas(seed=13, periodic=(True, False))
    snap.contacts = snap.contacts.select(np.zeros(len(snap.contacts), dtype=bool))
    f = cg.profile(snap, np.linspace(1.0, 7.0, 7), width=0.5)
    np.testing.assert_array_equal(f.data["contact_stress"], 0.0)
    np.testing.assert_array_equal(cg.cell(snap).data["contact_stress"], 0.0)


def test_include_walls_counts_wall_grains():
    snap = random_gas(seed=12, n_walls=5, periodic=(True, False))
    y, wt = quadrature(breaks_of(snap, 1, 1.5), -3.0, 11.0)
    for include, mass in ((False, snap.mass[5:].sum()), (True, snap.mass.sum())):
        f = cg.profile(snap, y, width=0.5, include_walls=include)
        assert np.sum(f.data["density"] * wt) * 10.0 == pytest.approx(mass, rel=1e-10)


@pytest.mark.parametrize("kwargs, message", [
    ({"kernel": "cosine", "width": 1.0}, "unknown kernel"),
    ({"width": -1.0}, "positive length"),
    ({"width": 1.0, "points": [0.0, 2.0, 1.0]}, "strictly increasing"),
    ({"width": 1.0, "axis": 2}, "axis"),
    ({"width": 3.0}, "not smaller than the periodic length"),
])
def test_profile_rejects_bad_input(kwargs, message):
    snap = random_gas(seed=0, periodic=(True, True))
    args = {"points": np.linspace(0, 8, 5)}
    args.update(kwargs)
    with pytest.raises(ValueError, match=message):
        cg.profile(snap, args.pop("points"), **args)


def test_cell_rejects_partial_periodic_region():
    snap = random_gas(seed=0, periodic=(True, False))
    with pytest.raises(ValueError, match="whole box along periodic axes"):
        cg.cell(snap, lo=[1.0, 0.0], hi=[9.0, 8.0])
