"""Validation 1: a normal binary collision has restitution e and duration t_c (within 1 %).

A time-stepped collision starts at a random phase within a step, and the dashpot switches on
at the first step with overlap, so a single collision scatters about the analytic e by an O(dt)
amount (±4 % for e = 0.1 at n_c = 50) that averages out over the phase. What must not remain is
a bias: with the default predicted dashpot velocity (:mod:`micromacro.dem.integrate`) the
phase-averaged e is within 1 % at the default n_c = 50; LAMMPS's half-step velocity
(``dashpot_velocity="half"``) over-damps by 8 % there and only converges with n_c (first order).
"""
import numpy as np
import pytest

from micromacro.dem import Box, ContactModel, Particles, Simulation, collision_time

PHASES = np.linspace(0.0, 1.0, 8, endpoint=False)


def _collide(dim, e, n_c, phase, dashpot_velocity="predicted"):
    """Head-on collision of two d = 1 grains at relative speed 1, started ``phase`` steps of
    travel before a clearance of 0.005: (measured e, measured duration, analytic t_c, engine t_c)."""
    r = 0.5
    m = Particles.create(np.zeros((1, dim)), r, 1.0).mass[0]
    tc = collision_time(1e4, m / 2, e)
    x = np.zeros((2, dim))
    x[1, 0] = 2 * r + 0.005 + phase * tc / n_c
    v = np.zeros((2, dim))
    v[0, 0], v[1, 0] = 0.5, -0.5
    p = Particles.create(x, r, 1.0, v=v)
    box = Box(-3 * np.ones(dim), 4 * np.ones(dim), (False,) * dim)
    sim = Simulation(p, box, ContactModel(1e4, restitution=e, mu=0.4, dashpot_velocity=dashpot_velocity), n_c=n_c)
    rec = []

    def track(s):
        xx = s._ps.x
        rec.append((s.t, 2 * r - np.linalg.norm(xx[1] - xx[0])))

    track(sim)
    while True:
        sim.run(1, callback=track)
        if rec[-1][1] < 0 and max(o for _, o in rec) > 0:
            break
    sim.run(5)
    snap = sim.snapshot()
    t, ov = np.array(rec).T
    k = np.nonzero(ov > 0)[0]
    i0, i1 = k[0], k[-1]
    # linear interpolation of the zero crossings of the overlap
    t_on = t[i0 - 1] + (t[i0] - t[i0 - 1]) * (-ov[i0 - 1]) / (ov[i0] - ov[i0 - 1])
    t_off = t[i1] + (t[i1 + 1] - t[i1]) * ov[i1] / (ov[i1] - ov[i1 + 1])
    return snap.v[1, 0] - snap.v[0, 0], t_off - t_on, tc, sim.t_c


@pytest.mark.parametrize("dim", [2, 3])
@pytest.mark.parametrize("e", [0.1, 0.5, 0.9])
def test_restitution_and_duration_at_the_default_time_step(dim, e):
    runs = np.array([_collide(dim, e, 50, phase) for phase in PHASES])
    assert runs[0, 3] == pytest.approx(runs[0, 2], rel=1e-12)  # engine's t_c is the analytic one
    assert runs[:, 0].mean() == pytest.approx(e, rel=0.01)
    assert runs[:, 1].mean() == pytest.approx(runs[0, 2], rel=0.01)


@pytest.mark.parametrize("n_c, low", [(50, 0.06), (200, 0.015)])
def test_half_step_dashpot_overdamps_at_first_order(n_c, low):
    """LAMMPS's scheme: e = 0.1 comes out low by ~ 4/n_c (8 % at n_c = 50, 2 % at 200)."""
    e_half = np.mean([_collide(2, 0.1, n_c, phase, "half")[0] for phase in PHASES])
    assert 0.1 * (1 - 2.5 * low) < e_half < 0.1 * (1 - low)


def test_unknown_dashpot_velocity_is_refused():
    with pytest.raises(ValueError, match="dashpot_velocity"):
        ContactModel(1e4, dashpot_velocity="full")
