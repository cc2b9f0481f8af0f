"""Rigid walls of glued grains rotating about z: exact circles, co-rotation of a grain resting on a rotating
rough bottom (v_phi = Omega r, spin Omega), and the torque record against r x f over the wall's contacts."""
import numpy as np
import pytest

from micromacro.dem import Box, ContactModel, Particles, RigidWall, Simulation, Wedge
from tests.dem.test_threads import _state_equal

OMEGA, G = 0.5, 10.0


def _bottom(radius=5.0):
    """Glued unit grains on a triangular lattice (spacing 1) at z = 0 within ``radius`` of the axis, and the
    centre of the pocket between three of them nearest to (3, 0), one grain's rest height above."""
    a1, a2 = np.array([1.0, 0.0]), np.array([0.5, np.sqrt(3) / 2])
    ij = np.array([(i, j) for i in range(-8, 9) for j in range(-8, 9)])
    xy = ij[:, :1] * a1 + ij[:, 1:] * a2
    xy = xy[np.hypot(xy[:, 0], xy[:, 1]) < radius]
    pockets = xy + (a1 + a2) / 3.0
    pk = pockets[np.argmin(np.hypot(pockets[:, 0] - 3.0, pockets[:, 1]))]
    return np.c_[xy, np.zeros(len(xy))], np.r_[pk, np.sqrt(2.0 / 3.0)]


def _scene(omega=OMEGA, box=None, mu=0.5):
    bottom, pocket = _bottom()
    x = np.r_[bottom, (pocket + [0.0, 0.0, 0.005])[None]]
    group = np.r_[np.zeros(len(bottom), np.int32), -1]
    p = Particles.create(x, 0.5, 1.0, group=group)
    box = box or Box((-7.0, -7.0, -1.0), (7.0, 7.0, 5.0), (False, False, False))
    model = ContactModel(1e4, restitution=0.5, mu=mu, tangential="coulomb_history" if mu > 0 else "none")
    sim = Simulation(p, box, model, walls=[RigidWall(0, (0.0, 0.0, 0.0),
                     omega=omega, center=(0.0, 0.0, 0.0))], gravity=(0.0, 0.0, -G))
    return sim, x, group


def _wall_torque_from_contacts(snap, c=np.zeros(3)):
    """sum over the wall grains' contacts of (x_g + r_g n_g - c) x f_on_g: the force on the glued grain at its
    lever-arm point, as the law applies it (n_g from the glued grain towards its partner)."""
    ct = snap.contacts
    glued = snap.group >= 0
    t = np.zeros(3)
    for i, j, f, n in zip(ct.i, ct.j, ct.force, ct.normal):
        if j >= 0 and glued[j] and not glued[i]:  # force by i on glued j; n from i to j
            t += np.cross(snap.x[j] - snap.radius[j] * n - c, f)
        elif glued[i] and (j < 0 or not glued[j]):  # glued i, force -f on it
            t += np.cross(snap.x[i] + snap.radius[i] * n - c, -f)
    return t


def test_glued_grains_move_on_exact_circles():
    """Glued grains are turned about the axis by Omega dt every step: after 20 000 steps (Omega t = 4.7 rad)
    their radii are unchanged to round-off, 1e-15 per step (measured 5e-13 in all; moving them along the
    tangent, x += v dt, would add (Omega dt)^2 / 2 = 2.7e-8 per step, 5e-4 in all), their positions are
    R(Omega t) x_0 to 1e-10 (the angle's round-off); their velocity is Omega e_z x x and their spin Omega e_z."""
    sim, x0, group = _scene()
    sim.run(20_000, every=5000)
    s = sim.snapshot()
    g = group == 0
    ang = OMEGA * sim.t
    assert sim.measure()["wall_angle"][0] == pytest.approx(ang, rel=1e-12)
    c, sn = np.cos(ang), np.sin(ang)
    expect = np.c_[c * x0[g, 0] - sn * x0[g, 1], sn * x0[g, 0] + c * x0[g, 1], x0[g, 2]]
    np.testing.assert_allclose(np.hypot(s.x[g, 0], s.x[g, 1]), np.hypot(x0[g, 0], x0[g, 1]), rtol=1e-15 * sim.step,
                               atol=0)
    np.testing.assert_allclose(s.x[g], expect, rtol=0, atol=1e-10)
    np.testing.assert_allclose(s.v[g], np.c_[-OMEGA * s.x[g, 1], OMEGA * s.x[g, 0], np.zeros(g.sum())], rtol=0,
                               atol=1e-12)
    np.testing.assert_allclose(s.omega[g], np.tile([0.0, 0.0, OMEGA], (g.sum(), 1)), rtol=0, atol=0)


def test_grain_on_rotating_bottom_co_rotates_and_torque_record():
    """A frictional grain dropped into a pocket of the rough bottom rotating at Omega (no split) is dragged
    into co-rotation: after 3 time units (the spin-up, with slips and a hop in the pocket, is over by
    t = 2.5) v_phi = Omega r and v_r = v_z = 0 within 1e-4 of Omega r (measured ~1e-6: a residual
    oscillation in the pocket). Its spin is Omega e_z within 5 delta/d (measured 6e-4 = 2.7 delta/d): the
    law's lever arms are the radii, so a rigidly co-rotating touching pair slips at delta Omega and the
    spin settles where the three contacts' slips balance. The recorded torque on the wall about the axis
    equals sum (x_c - c) x f over the wall grains' contacts (at their lever-arm points), during the spin-up
    and at the end; the wall carries the grain's weight."""
    sim, x0, group = _scene()
    early = []

    def rec(s):
        if s.step == 200:
            early.append((s.measure()["wall_torque"][0].copy(), _wall_torque_from_contacts(s.snapshot())))

    sim.run(600, every=100, callback=rec)
    sim.run(int(3.0 / sim.dt) - 600, every=2000)
    s = sim.snapshot()
    free = np.nonzero(group < 0)[0][0]
    xg, vg, wg = s.x[free], s.v[free], s.omega[free]
    rho = np.hypot(xg[0], xg[1])
    er, ephi = np.r_[xg[:2] / rho, 0.0], np.r_[-xg[1] / rho, xg[0] / rho, 0.0]
    ref = OMEGA * rho
    assert xg[2] > 0.5 and 2.5 < rho < 3.5  # still in its pocket
    assert vg @ ephi == pytest.approx(ref, rel=1e-4)
    assert abs(vg @ er) < 1e-4 * ref and abs(vg[2]) < 1e-4 * ref
    d_over = sim.measure()["max_overlap"]  # delta / (r_i + r_j), 2.3e-4 here
    np.testing.assert_allclose(wg, [0.0, 0.0, OMEGA], rtol=0, atol=5 * d_over * OMEGA)
    (t_rec, t_con), = early
    assert abs(t_rec[2]) > 1e-3  # the wall was driving the grain then
    np.testing.assert_allclose(t_rec, t_con, rtol=0, atol=1e-10 * np.abs(t_rec).max())
    t_end = sim.measure()["wall_torque"][0]
    np.testing.assert_allclose(t_end, _wall_torque_from_contacts(s), rtol=0, atol=1e-10 * np.abs(t_end).max())
    m = s.mass[free]
    assert sim.measure()["wall_force"][0][2] == pytest.approx(-m * G, rel=1e-6)


def test_frictionless_grain_co_rotates_caged_without_spin():
    """Without friction the rotating bottom drives the grain through the pocket's geometry only: it co-rotates
    (v_phi = Omega r within 1e-4) and its spin stays zero (no tangential force at all)."""
    sim, x0, group = _scene(mu=0.0)
    sim.run(int(3.0 / sim.dt), every=2000)
    s = sim.snapshot()
    free = np.nonzero(group < 0)[0][0]
    xg, vg = s.x[free], s.v[free]
    rho = np.hypot(xg[0], xg[1])
    assert vg @ np.r_[-xg[1] / rho, xg[0] / rho, 0.0] == pytest.approx(OMEGA * rho, rel=1e-4)
    assert np.all(s.omega[free] == 0.0)


def test_static_bottom_leaves_the_grain_at_rest():
    """Control: the same bottom standing still (omega = 0) leaves the grain at rest in its pocket, with no
    axial torque on the wall (the co-rotation above comes from the wall's rotation); the horizontal
    torque components are the weight's moment about the centre, x_g x (-m g e_z)."""
    sim, _, group = _scene(omega=0.0)
    sim.run(3000, every=1000)
    free = group < 0
    s = sim.snapshot()
    assert np.abs(s.v[free]).max() < 1e-6
    t = sim.measure()["wall_torque"][0]
    assert abs(t[2]) < 1e-6
    xg, m = s.x[free][0], s.mass[free][0]
    np.testing.assert_allclose(t[:2], np.cross(xg, [0.0, 0.0, -m * G])[:2], rtol=1e-6)


def test_rotating_bottom_in_a_wedge_and_resume():
    """The same scene in a periodic quarter wedge (glued grains of the sector only), the grain started
    co-rotating in a pocket at r = 6.8: glued grains crossing the seam are turned back (their radii kept,
    their velocity stays Omega e_z x x), the grain keeps co-rotating (1e-3) as its pocket's grains cross
    the seam, and a checkpoint resumes bitwise."""
    bottom, pocket = _bottom(radius=9.0)
    keep = (np.arctan2(bottom[:, 1], bottom[:, 0]) >= 0) & (np.arctan2(bottom[:, 1], bottom[:, 0]) < np.pi / 2)
    keep &= np.hypot(bottom[:, 0], bottom[:, 1]) > 3.2
    bottom = bottom[keep]
    # a pocket away from the seams, at radius ~ 6
    pk = bottom[np.argmin(np.abs(bottom[:, 0] - 4.2) + np.abs(bottom[:, 1] - 4.2))][:2] + np.array([0.5, np.sqrt(3) / 6])
    x = np.r_[bottom, np.r_[pk, np.sqrt(2.0 / 3.0) + 0.005][None]]
    group = np.r_[np.zeros(len(bottom), np.int32), -1]
    box = Box((-1.5, -1.5, -1.0), (10.0, 10.0, 5.0), (False, False, False), wedge=Wedge(np.pi / 2, 3.0))

    v0 = np.c_[-OMEGA * x[:, 1], OMEGA * x[:, 0], np.zeros(len(x))]
    w0 = np.tile([0.0, 0.0, OMEGA], (len(x), 1))

    def make():
        p = Particles.create(x, 0.5, 1.0, group=group, v=v0, omega=w0)
        return Simulation(p, box, ContactModel(1e4, restitution=0.5, mu=0.5),
                          walls=[RigidWall(0, (0.0, 0.0, 0.0), omega=OMEGA)], gravity=(0.0, 0.0, -G))

    sim = make()
    steps = int(3.5 / sim.dt)  # Omega t = 1.75 rad: every glued grain crossed seam pi/2 once
    sim.run(steps, every=1000)
    s = sim.snapshot()
    g = group == 0
    phi = np.arctan2(s.x[:, 1], s.x[:, 0])
    assert np.all((phi >= -1e-9) & (phi < np.pi / 2 + 1e-9))
    np.testing.assert_allclose(np.sort(np.hypot(s.x[g, 0], s.x[g, 1])), np.sort(np.hypot(x[g, 0], x[g, 1])),
                               rtol=1e-15 * sim.step, atol=0)
    np.testing.assert_allclose(s.v[g], np.c_[-OMEGA * s.x[g, 1], OMEGA * s.x[g, 0], np.zeros(g.sum())], rtol=0,
                               atol=1e-11)
    free = np.nonzero(~g)[0][0]
    rho = np.hypot(*s.x[free, :2])
    assert s.v[free] @ np.r_[-s.x[free, 1], s.x[free, 0], 0.0] / rho == pytest.approx(OMEGA * rho, rel=1e-3)
    half = make().run(steps // 2, every=1000)
    resumed = Simulation.from_state(half.get_state())
    resumed.run(steps - steps // 2, every=1000)
    _state_equal(sim.get_state(), resumed.get_state())


def test_rotating_wall_refusals():
    bottom, pocket = _bottom()
    x = np.r_[bottom, pocket[None]]
    group = np.r_[np.zeros(len(bottom), np.int32), -1]
    p = Particles.create(x, 0.5, 1.0, group=group)
    with pytest.raises(ValueError, match="must not be periodic"):
        Simulation(p, Box((-7, -7, -1), (7, 7, 5), (True, True, False)), ContactModel(1e4),
                   walls=[RigidWall(0, (0.0, 0.0, 0.0), omega=1.0)])
    with pytest.raises(ValueError, match="center must have 3"):
        Simulation(p, Box((-7, -7, -1), (7, 7, 5), (False, False, False)), ContactModel(1e4),
                   walls=[RigidWall(0, (0.0, 0.0, 0.0), omega=1.0, center=(0.0, 0.0))])
