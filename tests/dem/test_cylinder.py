"""Analytic cylindrical walls about z: restitution and duration of a head-on impact (inner and outer),
a frictionless orbit along the outer wall (m v^2 / rho), a grain brought to rolling by a rotating drum,
the recorded force and axial torque, and exact resumption from a checkpoint."""
import numpy as np
import pytest

from micromacro.dem import Box, ContactModel, CylinderWall, Particles, Simulation, collision_time
from tests.dem.test_threads import _state_equal

PHASES = np.linspace(0.0, 1.0, 8, endpoint=False)
R_IN, R_OUT = 3.0, 6.0


def _box():
    return Box((-7.0, -7.0, -2.0), (7.0, 7.0, 2.0), (False, False, True))


def _impact(side, e, phase, phi=0.7, n_c=50):
    """A d = 1 grain hits cylinder ``side`` (+1: the inner one, from outside; -1: the outer one, from inside)
    head on at speed 1, started ``phase`` steps of travel before a clearance of 0.005. Returns (measured e,
    measured duration, analytic t_c for m_eff = m, engine t_c)."""
    r = 0.5
    m = Particles.create(np.zeros((1, 3)), r, 1.0).mass[0]
    tc = collision_time(1e4, m, e)
    er = np.array([np.cos(phi), np.sin(phi), 0.0])
    R = R_IN if side > 0 else R_OUT
    rho0 = R + side * (r + 0.005 + phase * tc / n_c)
    p = Particles.create((rho0 * er)[None], r, 1.0, v=(-side * er)[None])
    sim = Simulation(p, _box(), ContactModel(1e4, restitution=e, mu=0.4), n_c=n_c,
                     cylinder_walls=[CylinderWall(R, side)])
    rec = []

    def track(s):
        rho = np.hypot(*s._ps.x[0, :2])
        rec.append((s.t, r - side * (rho - R)))

    track(sim)
    while True:
        sim.run(1, callback=track)
        if rec[-1][1] < 0 and max(o for _, o in rec) > 0:
            break
    sim.run(5)
    v = sim.snapshot().v[0]
    t, ov = np.array(rec).T
    k = np.nonzero(ov > 0)[0]
    i0, i1 = k[0], k[-1]
    t_on = t[i0 - 1] + (t[i0] - t[i0 - 1]) * (-ov[i0 - 1]) / (ov[i0] - ov[i0 - 1])
    t_off = t[i1] + (t[i1 + 1] - t[i1]) * ov[i1] / (ov[i1] - ov[i1 + 1])
    assert abs(v @ np.array([-er[1], er[0], 0.0])) < 1e-12 and abs(v[2]) < 1e-12  # stays radial
    return side * (v @ er), t_off - t_on, tc, sim.t_c


@pytest.mark.parametrize("side", [1, -1])
@pytest.mark.parametrize("e", [0.1, 0.5, 0.9])
def test_cylinder_impact_restitution_and_duration(side, e):
    """Within 1 % of the analytic e and t_c (m_eff = m_i) at the default n_c = 50, averaged over the phase
    of the contact's start within a step (a single impact scatters by O(dt), as for pairs)."""
    runs = np.array([_impact(side, e, phase) for phase in PHASES])
    assert runs[0, 3] == pytest.approx(runs[0, 2], rel=1e-12)  # one grain: dt = t_c(m) / 50
    assert runs[:, 0].mean() == pytest.approx(e, rel=0.01)
    assert runs[:, 1].mean() == pytest.approx(runs[0, 2], rel=0.01)


def _orbit_start(v, r=0.5, kn=1e4):
    """Centre radius rho of a grain of speed v orbiting inside the outer cylinder at the spring's equilibrium
    overlap: k_n (rho + r - R) = m v^2 / rho."""
    m = Particles.create(np.zeros((1, 3)), r, 1.0).mass[0]
    rho = R_OUT - r
    for _ in range(50):
        rho = R_OUT - r + m * v**2 / (rho * kn)
    return rho, m


@pytest.mark.parametrize("omega", [0.0, 0.8])
def test_frictionless_orbit_along_the_outer_wall(omega):
    """A frictionless grain launched tangentially along the outer wall (no gravity) keeps |v| and presses on the
    wall with m v^2 / rho (rho: the radius its centre orbits at, measured): the time average of the recorded
    wall force is within 1e-6 of it (1 % is the required accuracy; started at the equilibrium overlap
    k_n delta = m v^2 / rho the radial oscillation is ~1e-8 of the force, measured 1.6e-8), |v| is kept to
    1e-10 (measured 4e-13), the force points outward and the axial torque vanishes. The wall's rotation
    does not matter without friction."""
    v0 = 3.0
    rho0, m = _orbit_start(v0)
    phi = 0.3
    x = np.array([[rho0 * np.cos(phi), rho0 * np.sin(phi), 0.0]])
    v = np.array([[-v0 * np.sin(phi), v0 * np.cos(phi), 0.0]])
    p = Particles.create(x, 0.5, 1.0, v=v, rotation=False)
    sim = Simulation(p, _box(), ContactModel(1e4, restitution=0.5, mu=0.0, tangential="none"),
                     cylinder_walls=[CylinderWall(R_OUT, -1, omega)])
    period = 2 * np.pi * rho0 / v0
    nsteps = int(2 * period / sim.dt)
    force, rho, speed, torque = [], [], [], []

    def rec(s):
        m_ = s.measure()
        snap = s.snapshot()
        force.append(m_["cylinder_wall_force"][0])
        torque.append(m_["cylinder_wall_torque"][0])
        rho.append(np.hypot(*snap.x[0, :2]))
        speed.append(np.linalg.norm(snap.v[0]))
        # the force on the wall points outward, along the grain's radius
        er = np.r_[snap.x[0, :2] / rho[-1], 0.0]
        assert np.linalg.norm(force[-1] - (force[-1] @ er) * er) < 1e-9 * np.linalg.norm(force[-1])

    sim.run(nsteps, every=10, callback=rec)
    force, rho, speed = np.array(force), np.array(rho), np.array(speed)
    assert sim.measure()["n_flat_contacts"] == 1 and sim.t > 1.9 * period  # two revolutions in contact
    assert np.abs(speed / v0 - 1).max() < 1e-10  # measured 4e-13
    expect = m * np.mean(speed) ** 2 / np.mean(rho)
    assert np.mean(np.linalg.norm(force, axis=1)) == pytest.approx(expect, rel=1e-6)  # measured 1.6e-8
    assert np.abs(torque).max() < 1e-9 * expect * R_OUT


def test_rotating_drum_brings_a_grain_to_rolling():
    """A frictional grain orbiting at v0 along the outer cylinder, which rotates at Omega with the surface
    faster (no gravity; the orbit presses it on), slides until its contact point moves with the wall
    surface, v_phi + omega_z r = Omega R, and then rolls with v_phi = (2 Omega R + 5 v0)/7 (impulse
    balance m dv = F dt, I d(omega) = r F dt, I = 2/5 m r^2), within 1 % (the elastic tangential spring,
    as for the flat wall's sliding-to-rolling test). The recorded axial torque on the wall is minus the
    rate of change of the grain's angular momentum, (x x F)_z + T_z, at every check; a checkpoint
    resumes bitwise."""
    Om, r, kn, v0 = 0.5, 0.5, 1e4, 2.0
    rho0, m = _orbit_start(v0)
    x = np.array([[rho0, 0.0, 0.0]])
    p = Particles.create(x, r, 1.0, v=[[0.0, v0, 0.0]])
    model = ContactModel(kn, restitution=0.5, mu=1.0)

    def make():
        return Simulation(p, _box(), model, cylinder_walls=[CylinderWall(R_OUT, -1, Om)])

    sim = make()
    checks = []

    def rec(s):
        mm = s.measure()
        if mm["n_flat_contacts"] == 0:
            return
        F, T, xx = s._ps.f[0], s._ps.tq[0], s._ps.x[0]
        checks.append((mm["cylinder_wall_torque"][0], -(xx[0] * F[1] - xx[1] * F[0] + T[2])))

    wall_speed = Om * R_OUT
    nsteps = int(2.0 / sim.dt)
    sim.run(nsteps, every=50, callback=rec)
    snap = sim.snapshot()
    xg, vg, wg = snap.x[0], snap.v[0], snap.omega[0]
    rho = np.hypot(*xg[:2])
    ephi = np.array([-xg[1], xg[0], 0.0]) / rho
    vphi = vg @ ephi
    assert snap.contacts.i.size == 1  # still on the wall
    assert vphi + wg[2] * r == pytest.approx(wall_speed, rel=0.01)
    assert vphi == pytest.approx((2.0 * wall_speed + 5.0 * v0) / 7.0, rel=0.01)
    assert wg[2] * r == pytest.approx(5.0 / 7.0 * (wall_speed - v0), rel=0.01)
    tw = np.array(checks)
    assert len(tw) > 50 and np.abs(tw[:, 0]).max() > 1e-3
    np.testing.assert_allclose(tw[:, 0], tw[:, 1], rtol=0, atol=1e-12 * np.abs(tw[:, 0]).max())
    half = make().run(nsteps // 2, every=100)
    resumed = Simulation.from_state(half.get_state())
    resumed.run(nsteps - nsteps // 2, every=100)
    _state_equal(sim.get_state(), resumed.get_state())


def test_cylinder_refusals():
    p = Particles.create(np.array([[4.0, 0.0, 0.0]]), 0.5, 1.0)
    with pytest.raises(ValueError, match="radius must be positive"):
        Simulation(p, _box(), ContactModel(1e4), cylinder_walls=[CylinderWall(-1.0, -1)])
    with pytest.raises(ValueError, match="side must be"):
        Simulation(p, _box(), ContactModel(1e4), cylinder_walls=[CylinderWall(5.0, 0)])
