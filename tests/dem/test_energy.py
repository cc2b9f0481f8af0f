"""Validation 2: without damping and friction, energy conservation and where its error comes from.

A Hookean contact's force is continuous at contact onset and end but its derivative jumps, and
velocity Verlet's trapezoidal half kicks integrate that kink with an O(dt^2) error: a contact that
starts at phase theta within its step (onset at ``t_n + theta dt``) leaves the pair's energy
changed by ``-E_h theta (1 - theta)``, one that ends at phase theta by ``+E_h theta (1 - theta)``,
with ``E_h = k_n dt^2 v_n^2 / 2`` (``v_n`` the normal relative speed). Measured against the shadow
energy that velocity Verlet conserves between events (``H~ = H + dt^2/12 sum_p dv.U''_p.dv -
dt^2/24 sum_i |F_i|^2/m_i``, its leading term; Hairer, Lubich & Wanner, *Geometric Numerical
Integration*, ch. IX), which jumps by ``+E_h/6`` at an onset and ``-E_h/6`` at an end, each
event is a kick ``+-E_h (1/6 - theta (1 - theta))`` of zero mean over theta and variance
``E_h^2/180``: the energy random-walks. At the default n_c = 50 this walk is the whole drift:
over 10^4 steps of the dense packing below (48 000 events) it has sigma = 1.5e-4 of the energy,
so a bound of 1e-4 held in 19 of 32 starts, whatever the estimator (H or H~); what the kicks leave
unexplained is below 1e-5. Rebuilding the neighbour list changes nothing (sums reordered only), and
the walk shrinks as dt^2 sqrt(time): sigma = 2.6e-5 over 10^4 steps at n_c = 100 (the last test).
"""
import numpy as np
import pytest

from micromacro.dem import Box, ContactModel, Particles, Simulation, collision_time

KN = 1e4
ELASTIC = ContactModel(KN, restitution=1.0, mu=0.0, damping="none", tangential="none")


def _f(theta):
    return theta * (1.0 - theta)


def _collision(n_c, phase):
    """Head-on elastic collision of two d = 1 disks at relative speed 1 with dt = t_c/n_c, onset at
    ``phase`` of a step: (measured KE_out/KE_in - 1, the kink prediction, omega dt)."""
    r = 0.5
    m = Particles.create(np.zeros((1, 2)), r, 1.0).mass[0]
    tc = collision_time(KN, m / 2)
    dt = tc / n_c
    gap = (int(0.005 / dt) + phase) * dt
    x = np.array([[0.0, 0.0], [2 * r + gap, 0.0]])
    sim = Simulation(Particles.create(x, r, 1.0, rotation=False, v=[[0.5, 0.0], [-0.5, 0.0]]),
                     Box((-3, -3), (4, 4), (False, False)), ELASTIC, dt=dt, skin=0.5)
    e0 = sim.measure()["kinetic_energy"]
    sim.run(int((gap + tc) / dt) + 3)
    assert sim.measure()["n_contacts"] == 0
    wh = np.pi / tc * dt
    t_off = gap + np.pi / (2.0 * np.arcsin(0.5 * wh) / dt)  # Verlet's half period pi / omega~
    return sim.measure()["kinetic_energy"] / e0 - 1, wh**2 * (_f((t_off / dt) % 1.0) - _f(phase)), wh


def test_collision_energy_error_is_the_kink_at_onset_and_end():
    """One collision changes the energy by (omega dt)^2 [f(theta_end) - f(theta_onset)], f = theta (1 - theta):
    second order, zero mean over the phase (contacts lasting a non-integer number of steps)."""
    rms = []
    for n_c in (25.5, 50.5):
        g, pred, wh = np.array([_collision(n_c, q) for q in np.linspace(0.0, 1.0, 16, endpoint=False)]).T
        assert np.abs(g - pred).max() < 0.02 * wh[0] ** 2 / 4  # 2 % of the largest error
        assert abs(g.mean()) < 0.01 * np.abs(g).max()
        rms.append(np.sqrt((g**2).mean()))
    assert rms[0] / rms[1] == pytest.approx((50.5 / 25.5) ** 2, rel=0.05)


def _gas(packing2d, n_c, seed=3):
    x, r, L = packing2d
    v = np.random.default_rng(seed).normal(0.0, 0.3, x.shape)
    p = Particles.create(x, r, 1.0, rotation=False, v=v)
    p.v -= (p.mass[:, None] * p.v).sum(0) / p.mass.sum()
    return Simulation(p, Box((0, 0), L, (True, True)), ELASTIC, max_overlap=0.5, n_c=n_c)


def _listed(sim):
    """Every listed pair: external code ``a n + b`` (a < b), overlap, normal relative speed."""
    ps, nl = sim._ps, sim._nl
    m = nl.info[0]
    i = np.repeat(np.arange(sim.n), np.diff(nl.start))
    j = nl.j[:m]
    d = ps.x[j] - ps.x[i] + nl.sh[:m, :2] * sim.box.length
    dist = np.sqrt((d * d).sum(1))
    a, b = ps.order[i], ps.order[j]
    return (np.minimum(a, b) * sim.n + np.maximum(a, b), ps.radius[i] + ps.radius[j] - dist,
            ((ps.v[j] - ps.v[i]) * d).sum(1) / dist)


def _energies(sim):
    """(H, H~): energy and Verlet's shadow energy ``H + dt^2/12 sum_p dv.U''_p.dv - dt^2/24 sum_i |F_i|^2/m_i``,
    ``U''_p = k_n (n n - delta/r (1 - n n))``."""
    ps, nl = sim._ps, sim._nl
    m = nl.info[0]
    i = np.repeat(np.arange(sim.n), np.diff(nl.start))
    j = nl.j[:m]
    d = ps.x[j] - ps.x[i] + nl.sh[:m, :2] * sim.box.length
    dist = np.sqrt((d * d).sum(1))
    delta = ps.radius[i] + ps.radius[j] - dist
    c = delta > 0
    dv = ps.v[j[c]] - ps.v[i[c]]
    vn = (dv * d[c]).sum(1) / dist[c]
    quad = KN * (vn**2 - delta[c] / dist[c] * ((dv * dv).sum(1) - vn**2)).sum()
    meas = sim.measure()
    h = meas["kinetic_energy"] + meas["elastic_energy"]
    return h, h + sim.dt**2 / 12 * quad - sim.dt**2 / 24 * ((ps.f**2).sum(1) / ps.mass).sum()


def _kicks(sim, steps):
    """Run ``steps`` single steps; return the kink prediction of the shadow energy's change,
    ``sum +-E_h (1/6 - theta (1 - theta))`` (+ onsets, - ends; theta linear in the overlap), and its
    variance ``sum E_h^2 / 180``."""
    c0, d0, v0 = _listed(sim)
    total = var = 0.0
    for _ in range(steps):
        builds = sim.n_builds
        sim.run(1)
        c1, d1, v1 = _listed(sim)
        k0 = k1 = slice(None)
        if sim.n_builds != builds:  # a new list: match the pairs by code (a touching pair is in both)
            _, k0, k1 = np.intersect1d(c0, c1, assume_unique=True, return_indices=True)
        a0, a1 = d0[k0], d1[k1]
        eh = 0.5 * KN * sim.dt**2 * (0.5 * (v0[k0] + v1[k1])) ** 2
        on, end = (a0 <= 0) & (a1 > 0), (a0 > 0) & (a1 <= 0)
        kick = eh * (1.0 / 6.0 - _f(a0 / (a0 - a1)))
        total += kick[on].sum() - kick[end].sum()
        var += (eh[on | end] ** 2).sum() / 180.0
        c0, d0, v0 = c1, d1, v1
    return total, var


def test_nve_drift_at_the_default_time_step_is_the_kink_walk(packing2d):
    """n_c = 50, 10^4 steps: the shadow energy changes by the events' kicks (to the next order in omega dt),
    and the energy drift stays within 4 sigma of their random walk."""
    sim = _gas(packing2d, 50)
    sim.run(2000)  # equilibrate: the stored elastic energy thermalises
    h0, s0 = _energies(sim)
    builds = sim.n_builds
    predicted, var = _kicks(sim, 10_000)
    h1, s1 = _energies(sim)
    sigma = np.sqrt(var)
    assert sim.n_builds > builds + 10  # rebuilds happened on the way
    assert abs((s1 - s0) - predicted) < 2 * np.pi / 50 * sigma
    assert abs(h1 - h0) < 4 * sigma
    assert 5e-5 < sigma / h0 < 5e-4  # the walk of the module docstring (1.5e-4)


def test_nve_energy_and_momentum(packing2d):
    """n_c = 100: drift < 1e-4 over 10^4 steps (mean of the last 2000 steps minus the first 2000, and the
    linear trend); bounded O((omega dt)^2) fluctuation < 5e-4; momentum to round-off."""
    sim = _gas(packing2d, 100)
    sim.run(2000)
    energies, momenta = [], []

    def rec(s):
        m = s.measure()
        energies.append(m["kinetic_energy"] + m["elastic_energy"])
        momenta.append((s._ps.mass[:, None] * s._ps.v).sum(0))

    rec(sim)
    sim.run(10_000, every=100, callback=rec)
    e = np.array(energies) / energies[0]
    assert sim.measure()["n_contacts"] > 200  # dense: contacts persist (Z > 2)
    drift = abs(e[-20:].mean() - e[:20].mean())
    slope = np.polyfit(np.arange(e.size), e, 1)[0] * e.size
    assert drift < 1e-4 and abs(slope) < 1e-4
    assert np.abs(e - 1).max() < 5e-4
    pscale = (sim._ps.mass * np.linalg.norm(sim._ps.v, axis=1)).sum()
    assert np.abs(np.array(momenta)).max() < 1e-12 * pscale
