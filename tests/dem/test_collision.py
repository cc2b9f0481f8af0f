"""Validation 1: a normal binary collision has restitution e and duration t_c (within 1 %).

The linear dashpot switches on and off discontinuously at zero overlap, so a time-stepped
collision loses extra energy in the first and last steps of a contact: an O(dt) error on e
(measured head-on, e = 0.1: -13 % at n_c = 50, -3 % at n_c = 200, -0.2 % at n_c = 1000; e = 0.9:
-0.03 % at n_c = 50). The test checks convergence to the analytic values at n_c = 1000.
"""
import numpy as np
import pytest

from micromacro.dem import Box, ContactModel, Particles, Simulation, collision_time

N_C = 1000


def _collide(dim, e):
    r = 0.5
    x = np.zeros((2, dim))
    x[1, 0] = 2 * r + 0.02
    v = np.zeros((2, dim))
    v[0, 0], v[1, 0] = 0.5, -0.5
    p = Particles.create(x, r, 1.0, v=v)
    box = Box(-3 * np.ones(dim), 4 * np.ones(dim), (False,) * dim)
    sim = Simulation(p, box, ContactModel(1e4, restitution=e, mu=0.4), n_c=N_C)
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
    e_meas = (snap.v[1, 0] - snap.v[0, 0]) / 1.0
    m = snap.mass[0]
    return e_meas, t_off - t_on, collision_time(1e4, m / 2, e), sim.t_c


@pytest.mark.parametrize("dim", [2, 3])
@pytest.mark.parametrize("e", [0.1, 0.5, 0.9])
def test_restitution_and_duration(dim, e):
    e_meas, duration, tc, sim_tc = _collide(dim, e)
    assert sim_tc == pytest.approx(tc, rel=1e-12)
    assert e_meas == pytest.approx(e, rel=0.01)
    assert duration == pytest.approx(tc, rel=0.01)
