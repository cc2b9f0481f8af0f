"""Validation 7: a packing under a force-controlled wall relaxes to the set normal stress (1 %)."""
import numpy as np
import pytest

from micromacro.dem import Box, ContactModel, Particles, RigidWall, Simulation


def test_servo_wall_reaches_set_stress():
    rng = np.random.default_rng(6)
    W, kn, P = 10.0, 1e4, 10.0  # kappa = kn / P = 1e3
    wall_x = np.arange(10) + 0.5
    bottom = np.c_[wall_x, np.full(10, 0.5)]
    gx, gy = np.meshgrid(np.arange(10) * 1.0, np.arange(6) * 0.9 + 1.5)
    gx = gx + 0.5 * (np.arange(6)[:, None] % 2)  # staggered rows, nearly dense
    free = np.c_[gx.ravel(), gy.ravel()]
    top = np.c_[wall_x, np.full(10, free[:, 1].max() + 1.0)]
    x = np.r_[bottom, free, top]
    r = np.r_[np.full(10, 0.5), 0.5 * rng.uniform(0.8, 1.0, len(free)), np.full(10, 0.5)]
    group = np.r_[np.zeros(10), -np.ones(len(free)), np.ones(10)].astype(np.int32)
    p = Particles.create(x, r, 1.0, group=group)
    m_top = p.mass[group == 1].sum()
    walls = [RigidWall(0, (0.0, 0.0)),
             RigidWall(1, (0.0, 0.0), servo_axis=1, servo_force=-P * W, servo_damping=0.5 * np.sqrt(m_top * kn))]
    box = Box((0.0, 0.0), (W, 20.0), (True, False))
    sim = Simulation(p, box, ContactModel(kn, restitution=0.1, mu=0.4), walls=walls)
    sim.run(10_000, every=5000)
    f_top, f_bot, y = [], [], []

    def rec(s):
        m = s.measure()
        f_top.append(m["wall_force"][1, 1])
        f_bot.append(m["wall_force"][0, 1])
        y.append(m["wall_position"][1, 1])

    sim.run(3000, every=30, callback=rec)
    assert np.mean(f_top) / (P * W) - 1 == np.clip(np.mean(f_top) / (P * W) - 1, -0.01, 0.01)
    assert abs(np.mean(f_bot) / (-P * W) - 1) < 0.01
    assert y[-1] < 0 and np.ptp(y) < 1e-3  # the wall came down and rests


def test_sliding_wall_moves_rigidly_across_periodic_boundary():
    W = 6.0
    wall_x = np.arange(6) + 0.5
    x = np.r_[np.c_[wall_x, np.full(6, 0.5)], np.c_[wall_x, np.full(6, 1.6)], np.c_[wall_x, np.full(6, 2.7)]]
    group = np.r_[np.zeros(6), -np.ones(6), np.ones(6)].astype(np.int32)
    p = Particles.create(x, 0.5, 1.0, group=group)
    walls = [RigidWall(0, (0.0, 0.0)), RigidWall(1, (6.0, -0.05))]
    sim = Simulation(p, Box((0.0, 0.0), (W, 5.0), (True, False)), ContactModel(1e4, restitution=0.5, mu=0.4),
                     walls=walls, max_overlap=0.2)
    sim.run(3000, every=1000)
    snap = sim.snapshot()
    shift = sim.measure()["wall_position"][1]
    assert shift[0] == pytest.approx(6.0 * sim.t) and shift[0] > W  # crossed the periodic boundary
    expect = x[group == 1] + shift
    expect[:, 0] = np.mod(expect[:, 0], W)
    got = snap.x[group == 1]
    dx = (got[:, 0] - expect[:, 0] + 0.5 * W) % W - 0.5 * W
    np.testing.assert_allclose(dx, 0.0, atol=1e-9)
    np.testing.assert_allclose(got[:, 1], expect[:, 1], atol=1e-9)
    np.testing.assert_allclose(snap.v[group == 1], np.tile([6.0, -0.05], (6, 1)))
