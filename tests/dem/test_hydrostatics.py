"""Validation 4: a column settled under gravity puts its whole weight on the bottom wall (0.1 %)."""
import numpy as np

from micromacro.dem import Box, ContactModel, FlatWall, Particles, Simulation


def test_column_weight_on_bottom_wall():
    rng = np.random.default_rng(5)
    W, n = 8.0, 64
    gx, gy = np.meshgrid(np.arange(8) * 1.0 + 0.5, np.arange(8) * 1.25 + 0.7)
    x = np.c_[gx.ravel(), gy.ravel()] + rng.uniform(-0.02, 0.02, (n, 2))
    r = 0.5 * rng.uniform(0.8, 0.95, n)
    g = 10.0
    p = Particles.create(x, r, 1.0)
    box = Box((0.0, -0.5), (W, 20.0), (True, False))
    sim = Simulation(p, box, ContactModel(1e4, restitution=0.1, mu=0.4), flat_walls=[FlatWall(1, 0.0, +1)],
                     gravity=(0.0, -g))
    sim.run(12_000, every=2000)
    forces = []
    sim.run(2000, every=20, callback=lambda s: forces.append(s.measure()["flat_wall_force"][0, 1]))
    weight = p.mass.sum() * g
    assert sim.measure()["kinetic_energy"] < 1e-6 * weight
    assert np.mean(forces) / -weight == np.float64(np.mean(forces) / -weight)  # finite
    assert abs(np.mean(forces) / -weight - 1.0) < 1e-3
