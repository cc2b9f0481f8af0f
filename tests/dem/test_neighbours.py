"""Validation 5: the Verlet list and the forces equal slow O(N^2) reference code (tests/naive_dem.py)."""
import numpy as np
import pytest

from micromacro.dem import Box, ContactModel, Particles, Simulation
from micromacro.dem.engine import forces_and_kick, rebuild
from tests import naive_dem

SKIN = 0.2


def _sheared(pk, le_rate, seed=0, steps=300):
    x, r, L = pk
    dim = x.shape[1]
    rng = np.random.default_rng(seed)
    v = rng.normal(0.0, 2.0, x.shape)
    if le_rate:
        v[:, 0] += le_rate * (x[:, 1] - 0.5 * L[1])
    p = Particles.create(x, r, 1.0, v=v)
    box = Box(np.zeros(dim), L, (True,) * dim, le_rate=le_rate)
    sim = Simulation(p, box, ContactModel(1e4, restitution=0.3, mu=0.4), skin=SKIN, max_overlap=0.5)
    sim.run(steps, every=100)
    return sim


def _list_pairs(sim):
    nl, order = sim._nl, sim._ps.order
    out = {}
    for i in range(sim.n):
        for p in range(nl.start[i], nl.start[i + 1]):
            a, b = int(order[i]), int(order[nl.j[p]])
            h = nl.hist[p, 0] if nl.hist.shape[1] == 1 else nl.hist[p].copy()
            out[(a, b) if a < b else (b, a)] = h if (a < b or np.ndim(h) == 0) else -h
    return out


CASES = [("2d", 0.0), ("2d", 2.0), ("3d", 0.0), ("3d", 2.0)]


@pytest.mark.parametrize("dim,le_rate", CASES)
def test_verlet_list_equals_naive(dim, le_rate, packing2d, packing3d):
    sim = _sheared(packing2d if dim == "2d" else packing3d, le_rate)
    assert sim.n_builds > 1
    snap = sim.snapshot()
    args = (snap.box_lo, snap.box_hi, snap.periodic, le_rate, snap.le_offset)
    touching = naive_dem.pairs_within(snap.x, snap.radius, *args)
    c = snap.contacts
    assert set(zip(c.i.tolist(), c.j.tolist())) == touching
    assert len(touching) > 50
    # a fresh build holds exactly the pairs within r_i + r_j + skin
    rebuild(sim._ps, sim._boxp, sim._nl, sim._fl, sim._ws, sim.t)
    snap = sim.snapshot()
    near = naive_dem.pairs_within(snap.x, snap.radius, *args, extra=SKIN)
    assert set(_list_pairs(sim)) == near


@pytest.mark.parametrize("dim,le_rate", CASES)
def test_forces_equal_naive(dim, le_rate, packing2d, packing3d):
    sim = _sheared(packing2d if dim == "2d" else packing3d, le_rate, steps=200)
    snap = sim.snapshot()
    hist = _list_pairs(sim)
    assert sum(np.any(np.asarray(h) != 0) for h in hist.values()) > 30
    m = sim.model
    from micromacro.dem.contacts import beta_of_restitution
    F, T, new = naive_dem.forces(snap.x, snap.v, snap.omega, snap.radius, snap.mass, snap.box_lo, snap.box_hi,
                                 snap.periodic, m.kn, m.kt, m.mu, beta_of_restitution(m.restitution), sim.dt, hist,
                                 le_rate, snap.le_offset)
    forces_and_kick(sim._ps, sim._boxp, sim._nl, sim._ws, sim._fl, sim._mdl, sim._bufs, sim.t, sim.dt, 0.0, True)
    f_eng = sim._external(sim._ps.f)
    t_eng = sim._external(sim._ps.tq)
    scale = np.abs(F).max()
    np.testing.assert_allclose(f_eng, F, rtol=0, atol=1e-11 * scale)
    np.testing.assert_allclose(t_eng, T, rtol=0, atol=1e-11 * scale)
    h_eng = _list_pairs(sim)
    for key, h in new.items():
        np.testing.assert_allclose(h_eng[key], h, rtol=0, atol=1e-12 + 1e-10 * np.abs(h).max())
    # snapshot contacts carry the same forces (by i on j)
    snap = sim.snapshot()
    acc = np.zeros_like(F)
    np.add.at(acc, snap.contacts.j, snap.contacts.force)
    np.add.at(acc, snap.contacts.i, -snap.contacts.force)
    np.testing.assert_allclose(acc, F, rtol=0, atol=1e-11 * scale)


@pytest.mark.parametrize("dim", [2, 3])
def test_two_cells_on_a_walled_axis(dim):
    """A non-periodic axis holding exactly two cells: pairs across the cell boundary are found."""
    rng = np.random.default_rng(7)
    lo, hi = np.zeros(dim), np.full(dim, 2.6)  # list cutoff 1.2 -> two cells per axis
    hi[-1] = 6.0
    x = rng.uniform(0.3, 2.3, (30, dim))
    x[:, -1] = rng.uniform(0.3, 5.7, 30)
    r = np.full(30, 0.5)
    sim = Simulation(Particles.create(x, r, 1.0), Box(lo, hi, (False,) * dim),
                     ContactModel(1e4, mu=0.0, tangential="none"), skin=SKIN, max_overlap=1.0)
    assert np.any(sim._nl.nc[:dim] == 2)
    near = naive_dem.pairs_within(x, r, lo, hi, (False,) * dim, extra=SKIN)
    assert len(near) > 20
    assert set(_list_pairs(sim)) == near
