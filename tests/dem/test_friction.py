"""Validation 3: a grain sliding on a flat wall decelerates at mu g and rolls at v0 / (1 + m r^2 / I)."""
import numpy as np
import pytest

from micromacro.dem import Box, ContactModel, FlatWall, Particles, Simulation


@pytest.mark.parametrize("dim,ratio", [(2, 2.0 / 3.0), (3, 5.0 / 7.0)])
def test_sliding_to_rolling(dim, ratio):
    r, g, mu, kn, v0 = 0.5, 10.0, 0.4, 1e4, 1.0
    p = Particles.create(np.zeros((1, dim)), r, 1.0)
    m = p.mass[0]
    p.x[0, 1] = r - m * g / kn  # resting overlap
    p.v[0, 0] = v0
    grav = np.zeros(dim)
    grav[1] = -g
    box = Box(-2 * np.ones(dim), 3 * np.ones(dim), (False,) * dim)
    sim = Simulation(p, box, ContactModel(kn, restitution=0.5, mu=mu), flat_walls=[FlatWall(1, 0.0, +1)], gravity=grav)
    ts, vs = [], []

    def rec(s):
        ts.append(s.t)
        vs.append(s._ps.v[0, 0])

    t_slip = v0 * (1 - ratio) / (mu * g)
    sim.run(int(2.5 * t_slip / sim.dt), every=1, callback=rec)
    ts, vs = np.array(ts), np.array(vs)
    sl = (ts > 0.1 * t_slip) & (ts < 0.9 * t_slip)
    slope = np.polyfit(ts[sl], vs[sl], 1)[0]
    assert slope == pytest.approx(-mu * g, rel=0.01)
    assert vs[-1] == pytest.approx(ratio * v0, rel=0.01)
    w = sim._ps.om[0, 0] if dim == 2 else sim._ps.om[0, 2]
    assert vs[-1] + w * r == pytest.approx(0.0, abs=0.01 * v0)  # no slip: v = -omega_z r
