"""The periodic angular wedge about z: seam crossings, collisions through the seam, the list and forces
against O(N^2) reference code over explicit rotated images (tests/naive_dem.py), refusals, state."""
import numpy as np
import pytest

from micromacro.dem import Box, ContactModel, FlatWall, Particles, RigidWall, Simulation, Wedge
from micromacro.dem.engine import forces_and_kick, rebuild
from tests import naive_dem

SKIN = 0.2


def _box(theta, r_out=12.0, h=4.0, periodic_z=True, r_inner=5.0):
    """Box holding the sector 0 <= phi < theta out to r_out, with a margin of one grain across each seam."""
    ang = np.linspace(0.0, theta, 64)
    xs = np.r_[r_out * np.cos(ang), 0.0]
    ys = np.r_[r_out * np.sin(ang), 0.0]
    lo = (xs.min() - 1.5, ys.min() - 1.5, 0.0)
    hi = (xs.max() + 1.5, ys.max() + 1.5, h)
    return Box(lo, hi, (False, False, periodic_z), wedge=Wedge(theta, r_inner))


def _ring_packing(theta, r_in=6.0, r_out=11.0, h=4.0, seed=0, jitter=0.02):
    """Sites 1 apart (along rings of radius r_in + k, and in z) filling the sector (r_in, r_out) x
    (0, theta) x (0, h) and its seams, slightly jittered: grains of diameter < 0.95 do not overlap."""
    rng = np.random.default_rng(seed)
    pts = []
    for r in np.arange(r_in + 0.5, r_out, 1.0):
        m = int(np.floor(r * theta * 0.995))  # arcs (and chords) of at least 1.0, across the seam too
        for ph in (np.arange(m) + 0.5) * theta / m:
            for z in np.arange(0.5, h, 1.0):
                pts.append([r * np.cos(ph), r * np.sin(ph), z])
    return np.array(pts) + rng.uniform(-jitter, jitter, (len(pts), 3))


def _rotate(a, angle):
    return naive_dem.rot_z(a, angle)


def _unfold(x_out, x_ref, theta):
    """The wedge turn k (R(k theta) x_out nearest to x_ref) of each grain."""
    return np.array([min((-2, -1, 0, 1, 2), key=lambda k: np.linalg.norm(_rotate(xo, k * theta) - xr))
                     for xo, xr in zip(x_out, x_ref)])


# --- a seam crossing -------------------------------------------------------------------------
@pytest.mark.parametrize("theta", [np.pi / 2, np.pi / 6])
def test_seam_crossing_keeps_radius_speed_and_angular_momentum(theta):
    """A free grain crossing each seam: r, |v|, L_z = m (x v_y - y v_x) and omega (turned) kept, and its
    position is the straight line turned back into the sector."""
    r0, dt = 8.0, 1e-3
    # 0.3 from seam 0 moving backwards in phi, 0.3 from seam Theta moving forwards (v in (r, phi, z))
    for phi0, vel in [(0.3 / r0, (0.4, -2.0, 0.3)), (theta - 0.3 / r0, (-0.5, 2.0, -0.2))]:
        x = np.array([[r0 * np.cos(phi0), r0 * np.sin(phi0), 1.5]])
        # velocity given in the local (r, phi, z) frame, turned to Cartesian
        er, ephi = np.array([np.cos(phi0), np.sin(phi0), 0.0]), np.array([-np.sin(phi0), np.cos(phi0), 0.0])
        v = np.array([vel[0] * er + vel[1] * ephi + [0.0, 0.0, vel[2]]])
        om = np.array([[0.3, -0.7, 1.1]])
        p = Particles.create(x, 0.5, 1.0, v=v, omega=om)
        sim = Simulation(p, _box(theta), ContactModel(1e4), dt=dt, skin=SKIN)
        L0 = x[0, 0] * v[0, 1] - x[0, 1] * v[0, 0]
        nsteps = 600
        sim.run(nsteps, every=150)
        s = sim.snapshot()
        xs, vs, ws = s.x[0], s.v[0], s.omega[0]
        straight = x[0] + v[0] * sim.t
        k = _unfold(s.x, straight[None], theta)[0]
        assert k != 0  # it did cross a seam
        phi = np.arctan2(xs[1], xs[0])
        assert 0.0 <= phi < theta
        np.testing.assert_allclose(_rotate(xs, k * theta), straight, rtol=0, atol=1e-12 * r0)
        np.testing.assert_allclose(_rotate(vs, k * theta), v[0], rtol=0, atol=1e-13)
        np.testing.assert_allclose(_rotate(ws, k * theta), om[0], rtol=0, atol=1e-13)
        assert np.hypot(xs[0], xs[1]) == pytest.approx(np.hypot(*straight[:2]), rel=1e-14)
        assert np.linalg.norm(vs) == pytest.approx(np.linalg.norm(v[0]), rel=1e-14)
        assert xs[0] * vs[1] - xs[1] * vs[0] == pytest.approx(L0, rel=1e-13)


# --- one collision, placed anywhere ----------------------------------------------------------
def _collision_setup(alpha):
    """(x, v, omega) of the collision, rotated by alpha about z. Reference (alpha = 0): the pair's centre
    on seam 0 at (8, 0), moving along +y, the line of centres tilted from the line of travel (oblique),
    gap 0.003, spins set so the contact slides."""
    c = np.array([8.0, 0.0, 2.0])
    u = np.array([0.6, 0.8, 0.2]) / np.linalg.norm([0.6, 0.8, 0.2])
    x = np.array([c - 0.5015 * u, c + 0.5015 * u])
    v = np.array([[0.3, 5.4, 0.05], [-0.2, 4.6, -0.05]])
    om = np.array([[0.0, 0.0, 3.0], [1.0, -2.0, -1.0]])
    return _rotate(x, alpha), _rotate(v, alpha), _rotate(om, alpha)


def _collision_sim(theta, x, v, om, skin=0.02):
    p = Particles.create(x, 0.5, 1.0, v=v, omega=om)
    return Simulation(p, _box(theta, h=6.0), ContactModel(1e4, kt_ratio=0.5, restitution=0.5, mu=0.3), n_c=50,
                      skin=skin)


def _collision(theta, alpha, skin=0.02, steps=120, mid=None):
    """A frictional oblique collision of two spinning grains that travel azimuthally at 5 (0.0018 a step,
    a neighbour build every ~6 steps), rotated by alpha about z from the reference placement; contact
    from step 9 to 58. Returns the final snapshot, (elastic energy, contacts) at step ``mid``, and the
    initial (x, v, omega)."""
    x, v, om = _collision_setup(alpha)
    sim = _collision_sim(theta, x, v, om, skin)
    out = None
    if mid is not None:
        sim.run(mid)
        m = sim.measure()
        out = (m["elastic_energy"], m["n_contacts"])
        sim.run(steps - mid)
    else:
        sim.run(steps)
    return sim.snapshot(), out, (x, v, om)


@pytest.mark.parametrize("theta", [np.pi / 2, np.pi / 6])
def test_collision_is_the_same_inside_across_and_beyond_the_seam(theta):
    """The same collision (same relative geometry, rotated) in the middle of the wedge, straddling seam 0,
    straddling seam Theta, crossing a seam during the contact, and given in the next sector: final x, v,
    omega agree after turning back, and so does the stored energy (springs included) mid-contact."""
    ref, ref_mid, ref_init = _collision(theta, 0.5 * theta, mid=45)
    assert ref_mid[1] == 1 and ref_mid[0] > 0
    # the contact is frictional: the spins change
    assert np.abs(ref.omega - ref_init[2]).max() > 0.1
    # the leading grain is 0.059 short of seam Theta and crosses it at step ~35, mid-contact
    placements = {"straddling seam 0": 0.0, "straddling seam Theta": theta, "crossing seam Theta mid-contact":
                  theta - 0.44 / 8.0, "beyond the seam (next sector)": 1.5 * theta}
    for name, alpha in placements.items():
        s, mid, init = _collision(theta, alpha, mid=45)
        turn_ref = _rotate(ref.x, alpha - 0.5 * theta)  # where the reference outcome lands for this placement
        k = _unfold(s.x, turn_ref, theta)
        back = lambda a: np.array([_rotate(a[g], k[g] * theta - (alpha - 0.5 * theta)) for g in range(2)])
        np.testing.assert_allclose(back(s.x), ref.x, rtol=0, atol=1e-10, err_msg=name)
        np.testing.assert_allclose(back(s.v), ref.v, rtol=0, atol=1e-10, err_msg=name)
        np.testing.assert_allclose(back(s.omega), ref.omega, rtol=0, atol=1e-10, err_msg=name)
        assert mid[1] == 1, name
        assert mid[0] == pytest.approx(ref_mid[0], rel=1e-9), name


@pytest.mark.parametrize("theta", [np.pi / 2, np.pi / 6])
def test_spring_is_turned_with_the_pair_across_the_seam(theta):
    """Mid-contact (step 45, after the leading grain crossed seam Theta and was turned at a build),
    the pair spring read in its first grain's frame is the reference spring turned by the placement."""
    springs = []
    for alpha in (0.5 * theta, theta - 0.44 / 8.0, 0.0):
        x, v, om = _collision_setup(alpha)
        sim = _collision_sim(theta, x, v, om)
        sim.run(45)
        (pair, h), = _pair_springs(sim, theta).items()
        # where the grains would be without the wedge: their straight flight is close enough to pick
        # each one's turn; the spring is in the frame of the first grain
        k = _unfold(sim.snapshot().x, x + v * sim.t, theta)
        springs.append((_rotate(h, k[pair[0]] * theta - alpha), k))
    assert np.linalg.norm(springs[0][0]) > 1e-4
    assert springs[1][1].tolist() == [0, 1]  # the leading grain was turned (by -Theta) during the contact
    for h, _ in springs[1:]:
        np.testing.assert_allclose(h, springs[0][0], rtol=0, atol=1e-12)


# --- the list and the forces against O(N^2) over explicit images -----------------------------
def _pair_springs(sim, theta):
    """{(a, b): spring} over the listed pairs in external indices a < b, the spring in a's frame
    (the engine keeps it in its internal owner's frame: a flipped pair's turns by -k)."""
    nl, order = sim._nl, sim._ps.order
    out = {}
    for i in range(sim.n):
        for p in range(nl.start[i], nl.start[i + 1]):
            a, b, k = int(order[i]), int(order[nl.j[p]]), int(nl.sh[p, 0])
            h = nl.hist[p].copy()
            out[(a, b) if a < b else (b, a)] = h if a < b else -_rotate(h, -k * theta)
    return out


def _list_triples(sim):
    nl, order = sim._nl, sim._ps.order
    out = set()
    for i in range(sim.n):
        for p in range(nl.start[i], nl.start[i + 1]):
            a, b, k = int(order[i]), int(order[nl.j[p]]), int(nl.sh[p, 0])
            out.add((a, b, k) if a < b else (b, a, -k))
    return out


def _wedge_run(theta, steps, seed=0, rotation=True, mu=0.4, callback=None, every=None):
    """A dense gas of frictional, spinning grains in the wedge after ``steps`` steps."""
    x = _ring_packing(theta, seed=seed)
    n = len(x)
    rng = np.random.default_rng(seed + 1)
    v = rng.normal(0.0, 2.0, x.shape)
    p = Particles.create(x, 0.5 * rng.uniform(0.9, 0.97, n), 1.0, v=v, rotation=rotation)
    model = ContactModel(1e4, restitution=0.3, mu=mu, tangential="coulomb_history" if mu > 0 else "none")
    sim = Simulation(p, _box(theta), model, skin=SKIN, max_overlap=0.5)
    sim.run(steps, every=every or steps, callback=callback)
    return sim


@pytest.mark.parametrize("theta", [np.pi / 2, np.pi / 6])
def test_wedge_list_equals_naive(theta):
    seam = []

    def check(s):
        """Touching pairs between builds (grains up to half a skin outside the sector) are the naive ones."""
        snap = s.snapshot()
        touching = naive_dem.pairs_within(snap.x, snap.radius, snap.box_lo, snap.box_hi, snap.periodic, wedge=theta)
        c = snap.contacts
        assert set(zip(c.i.tolist(), c.j.tolist())) == {(i, j) for i, j, _ in touching}
        seam.append(sum(k != 0 for *_, k in touching))

    sim = _wedge_run(theta, 400, callback=check, every=40)
    assert sim.n_builds > 2
    assert sum(seam) >= 2  # pairs across the seams were among them (3 and 14 with these seeds)
    # a fresh build holds exactly the pairs within r_i + r_j + skin, each through its image
    rebuild(sim._ps, sim._boxp, sim._nl, sim._fl, sim._ws, sim.t)
    snap = sim.snapshot()
    near = naive_dem.pairs_within(snap.x, snap.radius, snap.box_lo, snap.box_hi, snap.periodic, extra=SKIN,
                                  wedge=theta)
    assert sum(k != 0 for *_, k in near) >= 10
    assert _list_triples(sim) == near


@pytest.mark.parametrize("theta", [np.pi / 2, np.pi / 6])
def test_wedge_forces_equal_naive(theta):
    sim = _wedge_run(theta, 200)

    def seam_springs():
        hist = _pair_springs(sim, theta)
        return hist, sum(np.any(hist[(a, b)] != 0) for a, b, k in _list_triples(sim) if k != 0)

    for _ in range(40):  # on until springs across the seams are stored
        if seam_springs()[1] >= 2:
            break
        sim.run(20)
    # forces from the state at a build (grains inside the sector), springs from the run
    rebuild(sim._ps, sim._boxp, sim._nl, sim._fl, sim._ws, sim.t)
    snap = sim.snapshot()
    hist, n_seam = seam_springs()
    assert n_seam >= 2
    m = sim.model
    law = naive_dem.Law(m.kn, m.kt, m.mu, m.damping, m.restitution, m.gamma_n, m.gamma_t, m.frictional)
    F, T, new, _ = naive_dem.forces(snap.x, snap.v, snap.omega, snap.radius, snap.mass, snap.box_lo, snap.box_hi,
                                    snap.periodic, law, sim.dt, hist, wedge=theta)
    forces_and_kick(sim._ps, sim._boxp, sim._nl, sim._ws, sim._fl, sim._mdl, sim._bufs, sim.t, sim.dt, 0.0, True)
    f_eng, t_eng = sim._external(sim._ps.f), sim._external(sim._ps.tq)
    scale = np.abs(F).max()
    np.testing.assert_allclose(f_eng, F, rtol=0, atol=1e-11 * scale)
    np.testing.assert_allclose(t_eng, T, rtol=0, atol=1e-11 * scale)
    h_eng = _pair_springs(sim, theta)
    for key, h in new.items():
        np.testing.assert_allclose(h_eng[key], h, rtol=0, atol=1e-12 + 1e-10 * np.abs(h).max())
    # snapshot contacts carry the same forces, each in its first grain's frame: summed per grain
    # after turning j's share into j's frame they give the forces again
    c = sim.snapshot().contacts
    acc = np.zeros_like(F)
    x = snap.x
    for i, j, f, b in zip(c.i, c.j, c.force, c.branch):
        k = min((-1, 0, 1), key=lambda kk: np.linalg.norm(x[i] + b - _rotate(x[j], kk * theta)))
        acc[j] += _rotate(f, -k * theta)
        acc[i] -= f
    np.testing.assert_allclose(acc, F, rtol=0, atol=1e-11 * scale)


# --- the run as a whole ----------------------------------------------------------------------
def _spinning_gas(theta, seed=3):
    x = _ring_packing(theta, seed=seed)
    rng = np.random.default_rng(seed + 1)
    v, om = rng.normal(0.0, 1.0, x.shape), rng.normal(0.0, 2.0, x.shape)
    v[:, 0] -= 0.5 * x[:, 1]  # and a mean rotation at 0.5 about z: every grain crosses a seam
    v[:, 1] += 0.5 * x[:, 0]
    return x, v, om


def _lz(sim):
    """Angular momentum about z: orbital plus spin."""
    snap = sim.snapshot()
    spin = (0.4 * snap.mass * snap.radius**2 * snap.omega[:, 2]).sum() if snap.omega.shape[1] else 0.0
    return (snap.mass * (snap.x[:, 0] * snap.v[:, 1] - snap.x[:, 1] * snap.v[:, 0])).sum() + spin


@pytest.mark.parametrize("theta", [np.pi / 2, np.pi / 6])
def test_wedge_gas_keeps_angular_momentum(theta):
    """Frictionless grains (central forces) rotating through the wedge: L_z is kept to round-off over
    1200 steps in which grains cross the seams and collide through them. (With friction the
    lever-arm convention of the law, r_i + r_j for the distance to the contact, changes L_z by
    delta n x f_t per contact even without a wedge.)"""
    x, v, _ = _spinning_gas(theta)
    p = Particles.create(x, 0.48, 1.0, v=v, rotation=False)
    sim = Simulation(p, _box(theta), ContactModel(1e4, restitution=0.8, mu=0.0, tangential="none"), skin=SKIN,
                     max_overlap=0.5)
    L0 = _lz(sim)
    contacts, turned = [], []
    phi = [np.arctan2(x[:, 1], x[:, 0])]

    def rec(s):
        if s.step % 20 == 0:
            contacts.append(s.measure()["n_contacts"])
        xe = s._external(s._ps.x)  # the engine's positions: a grain's azimuth jumps by Theta when turned
        phi.append(np.arctan2(xe[:, 1], xe[:, 0]))
        turned.append(np.count_nonzero(np.abs(phi[-1] - phi[-2]) > 0.5 * theta))

    sim.run(1200, every=1, callback=rec)
    assert sum(contacts) > 300 and sum(turned) >= 5
    scale = (p.mass * np.hypot(x[:, 0], x[:, 1]) * np.linalg.norm(v, axis=1)).sum()
    assert abs(_lz(sim) - L0) < 1e-13 * scale


def test_wedge_run_is_deterministic():
    """Frictional spinning grains in a quarter wedge: the serial and threaded paths agree bitwise, and a
    checkpoint resumes bitwise (springs across the seams included)."""
    theta = np.pi / 2
    x, v, om = _spinning_gas(theta)

    def make(par):
        p = Particles.create(x, 0.48, 1.0, v=v, omega=om)
        sim = Simulation(p, _box(theta), ContactModel(1e4, restitution=0.8, mu=0.5), skin=SKIN, max_overlap=0.5)
        sim.parallel = par
        return sim

    from tests.dem.test_threads import _state_equal
    ref = make(False).run(1200, every=300)
    _state_equal(ref.get_state(), make(True).run(1200, every=300).get_state())
    half = make(False).run(700, every=350)
    resumed = Simulation.from_state(half.get_state())
    resumed.parallel = False
    resumed.run(500, every=250)
    _state_equal(ref.get_state(), resumed.get_state())


# --- refusals --------------------------------------------------------------------------------
def test_wedge_refusals():
    x = np.array([[8.0, 1.0, 1.0]])
    p = Particles.create(x, 0.5, 1.0)
    cm = ContactModel(1e4)
    # seams closer than two list cutoffs (2 * 1.2) at r_inner: 2 * 1.0 * sin(pi/4) = 1.41
    with pytest.raises(ValueError, match="too narrow"):
        Simulation(p, Box((-2, -2, 0), (13, 13, 4), (False, False, True), wedge=Wedge(np.pi / 2, 1.0)), cm)
    # pi/6 at r_inner 4: chord 2.07 < 2.4 refused; at 5: 2.59 accepted
    x6 = np.array([[8.0, 0.5, 1.0]])
    with pytest.raises(ValueError, match="too narrow"):
        Simulation(Particles.create(x6, 0.5, 1.0), _box(np.pi / 6, r_inner=4.0), cm)
    Simulation(Particles.create(x6, 0.5, 1.0), _box(np.pi / 6, r_inner=5.0), cm)
    with pytest.raises(ValueError, match="3D box"):
        Box((-2, -2), (13, 13), (False, False), wedge=Wedge(np.pi / 2, 5.0))
    with pytest.raises(ValueError, match="3D box"):
        Box((-2, -2, 0), (13, 13, 4), (True, False, True), wedge=Wedge(np.pi / 2, 5.0))
    with pytest.raises(ValueError, match="in \\(0, pi\\]"):
        Wedge(1.5 * np.pi, 5.0)
    with pytest.raises(ValueError, match="normal to z"):
        Simulation(p, _box(np.pi / 2), cm, flat_walls=[FlatWall(0, 0.0, 1)])
    with pytest.raises(ValueError, match="closer to the wedge's axis"):
        Simulation(Particles.create(np.array([[4.0, 1.0, 1.0]]), 0.5, 1.0), _box(np.pi / 2), cm)
    with pytest.raises(ValueError, match="outside the wedge"):
        Simulation(Particles.create(np.array([[-8.0, -1.0, 1.0]]), 0.5, 1.0), _box(np.pi / 2), cm)
    xg = np.array([[8.0, 1.0, 1.0], [8.0, 3.0, 1.0]])
    pg = Particles.create(xg, 0.5, 1.0, group=[0, -1])
    with pytest.raises(ValueError, match="along z only"):
        Simulation(pg, _box(np.pi / 2), cm, walls=[RigidWall(0, (1.0, 0.0, 0.0))])
