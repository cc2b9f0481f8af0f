"""Validation 5: the Verlet list, the forces and one whole step equal slow O(N^2) reference code (tests/naive_dem.py).

The pair loop is compiled as variants (2D; the generic 3D loop; the 3D loop specialised for spin +
springs without recording, :func:`micromacro.dem.forces._pairs_3d_frictional`), each with run-time
branches (rotation, springs, recording, predicted or half-step dashpot velocity, Lees–Edwards
images, glued walls' infinite contact mass) and a serial and a threaded driver; flat walls live in
the integrator's force merge. :data:`SCENES` sets the branches of the production scenes (S1, S2),
of the LAMMPS benchmark (R2, R3), of 3D scenes and of flat walls, and each is stepped through the
production kernel
(:func:`~micromacro.dem.engine.run_chunk`) with forces recorded or not, serially and threaded,
from one state: the four give the same bytes and equal a velocity-Verlet step written out by hand
around the naive forces (:func:`tests.naive_dem.verlet_step`).
"""
import copy

import numpy as np
import pytest

from micromacro.dem import Box, ContactModel, FlatWall, Particles, RigidWall, Simulation
from micromacro.dem.engine import forces_and_kick, rebuild, run_chunk
from micromacro.dem.guard import OK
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


#: name: (dim, rotation, tangential springs, dashpot velocity, damping, boundaries). S1, S2: the
#: scenes' variants (S1 plane shear, S2 inertial shear: glued-grain walls, the top one servo-driven);
#: R2, R3: the LAMMPS benchmark's (rate damping, half-step dashpots, Lees–Edwards); 3d-*: the 3D loops
#: with the production default (predicted) and each of rotation / springs off; *-flat: flat walls.
SCENES = {
    "S1": (2, True, True, "predicted", "restitution", "walls"),
    "S2": (2, False, False, "predicted", "restitution", "walls"),
    "R2": (2, True, True, "half", "rate", "le"),
    "2d-flat": (2, True, True, "predicted", "none", "flat"),
    "R3": (3, True, True, "half", "rate", "le"),
    "3d-le": (3, True, True, "predicted", "restitution", "le"),
    "3d-walls": (3, False, True, "predicted", "restitution", "walls"),
    "3d-flat": (3, True, True, "predicted", "restitution", "flat"),
    "3d-slick-flat": (3, True, False, "predicted", "restitution", "flat"),
}


def _scene(name, pk, steps=200):
    """The packing ``pk`` in scene ``name``'s boundaries with random velocities, run ``steps`` steps."""
    dim, rotation, springs, dashpot, damping, bnd = SCENES[name]
    x, r, L = pk
    v = np.random.default_rng(5).normal(0.0, 2.0, x.shape)
    lo, hi, periodic = np.zeros(dim), L.copy(), [True] * dim
    le_rate, group, walls, flat, gravity = 0.0, None, (), (), None
    if bnd == "le":
        le_rate = 2.0
        v[:, 0] += le_rate * (x[:, 1] - 0.5 * L[1])
    else:  # walls across y
        lo[1], hi[1], periodic[1] = -1.0, L[1] + 1.0, False
    if bnd == "walls":
        group = np.where(x[:, 1] < 1.0, 0, np.where(x[:, 1] > L[1] - 1.0, 1, -1))
        top = np.zeros(dim)
        top[0] = 1.0
        load = -20.0 * L[0] * (L[2] if dim == 3 else 1.0)
        walls = (RigidWall(0, tuple(np.zeros(dim))), RigidWall(1, tuple(top), servo_axis=1, servo_force=load,
                                                               servo_damping=50.0))
    if bnd == "flat":
        flat = (FlatWall(1, -0.25, 1), FlatWall(1, L[1] + 0.25, -1))
        gravity = np.zeros(dim)
        gravity[1] = -10.0
    p = Particles.create(x, r, 1.0, rotation=rotation, group=group, v=v)
    model = ContactModel(1e4, restitution=0.3, mu=0.4 if springs else 0.0, damping=damping,
                         tangential="coulomb_history" if springs else "none", dashpot_velocity=dashpot,
                         gamma_n=60.0, gamma_t=40.0)
    sim = Simulation(p, Box(lo, hi, tuple(periodic), le_rate=le_rate), model, walls=walls, flat_walls=flat,
                     gravity=gravity, skin=SKIN, max_overlap=0.5)
    sim.run(steps, every=100)
    return sim


def _law(m):
    return naive_dem.Law(m.kn, m.kt, m.mu, m.damping, m.restitution, m.gamma_n, m.gamma_t, m.frictional)


def _springs(sim):
    """Internal-order springs ``{(i, j): xi}`` of the list pairs and ``{(i, -1 - k): xi}`` of flat wall k."""
    nl, fl, hd = sim._nl, sim._fl, sim._nl.hist.shape[1]
    out = {}
    for i in range(sim.n):
        for p in range(nl.start[i], nl.start[i + 1]):
            out[(i, int(nl.j[p]))] = nl.hist[p, 0] if hd == 1 else nl.hist[p].copy()
    for k in range(fl.axis.shape[0]):
        for i in range(sim.n):
            out[(i, -1 - k)] = fl.hist[k, i, 0] if hd == 1 else fl.hist[k, i].copy()
    return out if hd else {}


def _flat(sim):
    fl = sim._fl
    return [(int(fl.axis[k]), float(fl.pos[k]), float(fl.side[k])) for k in range(fl.axis.shape[0])]


def _sliding(sim, x, pf):
    """Contacts at the Coulomb limit ``|f_t| = mu |f_n|`` among the pair forces ``pf`` at positions ``x``."""
    box, fl, n = sim.box, sim._fl, 0
    for (i, j), f in pf.items():
        if j >= 0:
            d, _ = naive_dem.min_image(x[j] - x[i], box.lo, box.hi, box.periodic, box.le_rate,
                                       box.le_offset(sim.t + sim.dt))
        else:
            d = np.zeros(sim.dim)
            d[fl.axis[-1 - j]] = -fl.side[-1 - j]
        nrm = d / np.linalg.norm(d)
        fn = f @ nrm
        n += np.linalg.norm(f - fn * nrm) > (1 - 1e-9) * sim.model.mu * abs(fn)
    return n


def _hand_step(sim):
    """The naive step from ``sim``'s state (internal order): (x1, v1, w1, u, F1, T1, springs, pair forces, walls)."""
    ps, ws, box = sim._ps, sim._ws, sim.box
    t1 = sim.t + sim.dt
    inertia = (0.5 if sim.dim == 2 else 0.4) * ps.mass * ps.radius**2
    walls = [naive_dem.Wall(ws.vel[k].copy(), int(ws.axis[k]), ws.sp[k, 0], ws.sp[k, 1], ws.sp[k, 2],
                            ws.force[k].copy()) for k in range(ws.vel.shape[0])]
    hist = _springs(sim)

    def forces_at(x1, u, wu):
        return naive_dem.forces(x1, u, wu, ps.radius, ps.mass, box.lo, box.hi, box.periodic, _law(sim.model),
                                sim.dt, hist, box.le_rate, box.le_offset(t1), ps.group, _flat(sim))

    x1, v1, w1, u, (F1, T1, new, pf) = naive_dem.verlet_step(
        ps.x, ps.v, ps.om, ps.f, ps.tq, ps.mass, inertia, ps.group, walls, sim.dt, sim.gravity,
        sim.model.dashpot_velocity == "predicted", forces_at)
    return x1, v1, w1, u, F1, T1, new, pf, walls


def _engine_step(start, record, parallel):
    """One step of the production kernel from a copy of ``start`` (forces recorded or not, serial or threaded)."""
    sim = copy.deepcopy(start)
    builds = sim.n_builds
    run_chunk(sim._ps, sim._boxp, sim._nl, sim._ws, sim._fl, sim._mdl, sim._bufs, sim._clock, sim._ctr, 1, False,
              record, parallel)
    assert sim._ctr[1] == OK and sim.n_builds == builds  # no rebuild: the grains keep their internal order
    return sim


def _bytes(sim):
    ps, nl = sim._ps, sim._nl
    return [ps.x, ps.v, ps.om, ps.f, ps.tq, nl.hist[:nl.info[0]], sim._fl.hist, sim._ws.vel, sim._ws.force,
            sim._fl.force]


@pytest.mark.parametrize("name", SCENES)
def test_step_equals_naive(name, packing2d, packing3d):
    dim, rotation, springs, dashpot, damping, bnd = SCENES[name]
    sim = _scene(name, packing2d if dim == 2 else packing3d)
    rebuild(sim._ps, sim._boxp, sim._nl, sim._fl, sim._ws, sim.t)  # then the step needs none
    x1, v1, w1, u, F1, T1, new, pf, walls = _hand_step(sim)
    # the scene reaches what it claims: contacts, sliding springs, wall contacts
    assert len(pf) > 100
    if springs:
        assert _sliding(sim, x1, pf) > 10
    if bnd == "walls":
        assert sum(1 for i, j in pf if (sim._ps.group[i] >= 0) != (sim._ps.group[j] >= 0)) > 10
    if bnd == "flat":
        assert sum(1 for _, j in pf if j < 0) > 5
    if dashpot == "predicted":  # the dashpots see a velocity other than the half step's
        assert np.abs(u - (x1 - sim._ps.x) / sim.dt).max() > 1e-6 * np.abs(u).max()
    runs = {(rec, par): _engine_step(sim, rec, par) for rec in (False, True) for par in (False, True)}
    ref = _bytes(runs[False, False])
    for key, run in runs.items():  # recorded or not, serial or threaded: the same bytes
        for a, b in zip(ref, _bytes(run)):
            assert np.array_equal(a, b), key
    eng = runs[True, True]
    ps = eng._ps
    fscale = np.abs(F1).max()
    np.testing.assert_allclose(ps.x, x1, rtol=0, atol=1e-12)
    np.testing.assert_allclose(ps.f, F1, rtol=0, atol=1e-11 * fscale)
    np.testing.assert_allclose(ps.tq, T1, rtol=0, atol=1e-11 * fscale)
    vscale = np.abs(v1).max()
    np.testing.assert_allclose(ps.v, v1, rtol=0, atol=1e-12 * vscale)
    np.testing.assert_allclose(ps.om, w1, rtol=0, atol=1e-12 * np.abs(w1).max() if rotation else 0.0)
    if dashpot == "predicted":
        np.testing.assert_allclose(ps.vd, u, rtol=0, atol=1e-12 * vscale)
    hist = _springs(eng)
    for key, h in hist.items():
        np.testing.assert_allclose(h, new.get(key, 0.0), rtol=0, atol=1e-12 + 1e-10 * np.abs(h).max())
    for k, w in enumerate(walls):
        np.testing.assert_allclose(eng._ws.force[k], w.force, rtol=0, atol=1e-11 * fscale)
        np.testing.assert_allclose(eng._ws.vel[k], w.velocity, rtol=0, atol=1e-12)
    for k in range(eng._fl.axis.shape[0]):
        on_wall = sum((f for (i, j), f in pf.items() if j == -1 - k), np.zeros(dim))
        np.testing.assert_allclose(eng._fl.force[k], on_wall, rtol=0, atol=1e-11 * fscale)
    # the recorded forces (by i on j) are the naive pair forces, in the snapshot too
    nl = eng._nl
    for i in range(eng.n):
        for p in range(nl.start[i], nl.start[i + 1]):
            np.testing.assert_allclose(nl.pf[p], pf.get((i, int(nl.j[p])), 0.0), rtol=0, atol=1e-11 * fscale)
    for k in range(eng._fl.axis.shape[0]):
        for i in range(eng.n):
            np.testing.assert_allclose(eng._fl.pf[k, i], pf.get((i, -1 - k), 0.0), rtol=0, atol=1e-11 * fscale)
    c = eng.snapshot().contacts
    acc = np.zeros((eng.n, dim))
    np.add.at(acc, c.i, -c.force)
    np.add.at(acc, c.j[c.j >= 0], c.force[c.j >= 0])
    np.testing.assert_allclose(acc, eng._external(F1), rtol=0, atol=1e-11 * fscale)


@pytest.mark.parametrize("name", ["S1", "R3", "3d-le"])
def test_start_forces_equal_naive(name, packing2d, packing3d):
    """The forces of a run's start (:func:`~micromacro.dem.engine.forces_and_kick`: recorded, dashpots see ``v``)."""
    sim = _scene(name, packing2d if SCENES[name][0] == 2 else packing3d)
    ps, box = sim._ps, sim.box
    F, T, new, _ = naive_dem.forces(ps.x, ps.v, ps.om, ps.radius, ps.mass, box.lo, box.hi, box.periodic,
                                    _law(sim.model), sim.dt, _springs(sim), box.le_rate, sim.le_offset, ps.group,
                                    _flat(sim))
    forces_and_kick(ps, sim._boxp, sim._nl, sim._ws, sim._fl, sim._mdl, sim._bufs, sim.t, sim.dt, 0.0, True)
    scale = np.abs(F).max()
    np.testing.assert_allclose(ps.f, F, rtol=0, atol=1e-11 * scale)
    np.testing.assert_allclose(ps.tq, T, rtol=0, atol=1e-11 * scale)
    for key, h in _springs(sim).items():
        np.testing.assert_allclose(h, new.get(key, 0.0), rtol=0, atol=1e-12 + 1e-10 * np.abs(h).max())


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
