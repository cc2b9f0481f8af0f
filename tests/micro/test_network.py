"""Rattlers, coordination, strong/weak networks, force PDFs and contact classes on hand-built cases."""
import numpy as np
import pytest

from micromacro import micro
from micromacro.io.snapshot import Snapshot
from tests.cg.snapshots import make_contacts


def network():
    """Free grains 0-3, 5, 6; wall grain 4; flat wall j = -1 (contact list in the test docstrings)."""
    pairs = [(0, 4), (0, -1), (0, 1), (0, 2),
             (1, 4), (1, -1),
             (2, 3),
             (3, 4), (3, -1),
             (6, 4), (6, -1), (6, 1)]
    i, j = np.array(pairs).T
    rng = np.random.default_rng(0)
    branch = rng.normal(size=(len(pairs), 2))
    force = branch * rng.uniform(0.5, 2.0, (len(pairs), 1))
    force[-1] = 0.0  # 6-1 touches but carries no force
    group = np.array([-1, -1, -1, -1, 0, -1, -1], dtype=np.int32)
    n = len(group)
    return Snapshot(t=0.0, x=np.zeros((n, 2)), v=np.zeros((n, 2)), omega=np.zeros((n, 0)), radius=np.ones(n),
                    mass=np.ones(n), group=group, contacts=make_contacts(i, j, branch, force),
                    box_lo=np.zeros(2), box_hi=np.ones(2), periodic=np.zeros(2, dtype=bool))


def test_iterative_rattler_removal_cascades():
    """2 has two contacts (rattler); removing it leaves 3 with two (rattler); 5 has none; 6 has two force-bearing."""
    snap = network()
    np.testing.assert_array_equal(np.flatnonzero(micro.rattlers(snap)), [2, 3, 5, 6])
    np.testing.assert_array_equal(np.flatnonzero(micro.rattlers(snap, rule="no_contact")), [5])
    # the same from Contacts and the group array
    np.testing.assert_array_equal(micro.rattlers(snap.contacts, group=snap.group), micro.rattlers(snap))


def test_coordination_and_connectivity():
    c = micro.coordination(network())
    assert c.n_grains == 6
    np.testing.assert_allclose(c.P, [4 / 6, 0, 0, 2 / 6])
    assert c.P0 == pytest.approx(4 / 6)
    assert c.z == pytest.approx(1.0)
    assert c.z_star == pytest.approx(3.0)
    assert c.Z == pytest.approx(16 / 6)
    c0 = micro.coordination(network(), rule="no_contact")
    assert c0.P0 == pytest.approx(1 / 6)
    assert c0.z_star == pytest.approx(np.sum(np.arange(c0.P.size) * c0.P) / (5 / 6))


def test_coordination_needs_grain_count_with_bare_contacts():
    with pytest.raises(ValueError, match="number n"):
        micro.coordination(network().contacts)


def test_strong_weak_network():
    s = micro.strong_weak(np.array([1.0, 2.0, 3.0, 6.0]))
    assert (s.N_c, s.N_s, s.N_w) == (4, 2, 2)
    assert s.R_s == 0.5 and s.B_s == pytest.approx(0.75) and s.B_w == pytest.approx(0.25)
    np.testing.assert_array_equal(s.strong, [False, False, True, True])
    snap = network()
    walls = micro.strong_weak(snap, exclude_walls=False)
    bulk = micro.strong_weak(snap)
    assert walls.N_c == 12 and bulk.N_c == 4  # free-free: 0-1, 0-2, 2-3, 6-1


def test_force_pdf_of_exponential_forces():
    f = np.random.default_rng(1).exponential(2.0, 1000000)
    x, pdf = micro.force_pdf(f, bins=40, range=(0.0, 4.0))
    width = x[1] - x[0]
    assert np.sum(pdf) * width == pytest.approx(1.0)
    mask = x < 3.0
    np.testing.assert_allclose(pdf[mask], np.exp(-x[mask]) / (1 - np.exp(-4.0)), rtol=0.05)


def test_contact_classes_in_simple_shear():
    """v_x = gdot y: compressive direction at 135 deg, tensile at 45 deg; mean-force excess per class."""
    angles = np.deg2rad([135, 140, 315, 45, 50, 90, 0])
    n = np.column_stack((np.cos(angles), np.sin(angles)))
    f = np.array([3.0, 2.0, 4.0, 0.5, 0.7, 1.0, 1.2])
    gd = 2.0
    cls = micro.contact_classes(n, f, np.array([[0.0, gd / 2], [gd / 2, 0.0]]))
    np.testing.assert_array_equal(np.flatnonzero(cls.masks["compressive"]), [0, 1, 2])
    np.testing.assert_array_equal(np.flatnonzero(cls.masks["tensile"]), [3, 4])
    assert "neutral" not in cls.masks
    assert cls.excess["compressive"] == pytest.approx(3.0 - f.mean())
    assert cls.excess["tensile"] == pytest.approx(0.6 - f.mean())


def test_contact_classes_3d_neutral_direction():
    n = np.array([[0, 0, 1.0], [0, 0, -1.0], [1, 1, 0] / np.sqrt(2)])
    d = np.zeros((3, 3))
    d[0, 1] = d[1, 0] = 0.5
    cls = micro.contact_classes(n, np.array([1.0, 2.0, 3.0]), np.broadcast_to(d, (3, 3, 3)))
    np.testing.assert_array_equal(cls.masks["neutral"], [True, True, False])
    np.testing.assert_array_equal(cls.masks["tensile"], [False, False, True])
    assert cls.counts["compressive"] == 0 and np.isnan(cls.mean["compressive"])
    with pytest.raises(ValueError, match="threshold"):
        micro.contact_classes(n, np.ones(3), d, threshold=0.5)
