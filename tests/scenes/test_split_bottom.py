"""S3, the split-bottom cell: its wedge, its glued walls, a tiny poured packing at rest, the rotating parts, the
shear run's record, the frictional path, and the band's analyses on synthetic flows."""
import numpy as np
import pytest

from micromacro.dem import Simulation
from micromacro.scenes.split_bottom import scene as sc

PACKING = {"ke_threshold": 1e-5, "check_every": 0.02, "max_time": 2.0, "max_overlap": 0.25}


def section(inner_radius=0.06, filling_height=0.012, wedge_angle=None, mu=0.0):
    """A ``split_bottom`` config section: the paper's grains, slit and outer wall; a shallow narrow wedge by
    default (inner wall at 0.06 m, H = 12 mm: ~500 free grains)."""
    return {"cell": {"inner_radius": inner_radius, "slit_radius": 0.085, "outer_radius": 0.110,
                     "filling_height": filling_height, "wedge_angle": wedge_angle},
            "grains": {"diameter": 2.2e-3, "size_ratio": 2.0, "density": 2000.0},
            "contact": {"kn": 100.0, "restitution": 0.5, "mu": mu, "kt_ratio": 2.0 / 7.0},
            "gravity": 10.0, "frequency": 0.01, "walls": {"bottom_coverage": 0.45, "side_coverage": 0.2},
            "integration": {"n_c": 25, "skin": 0.2, "max_overlap": 0.1},
            "packing": {"solid_fraction": 0.65, "loose_fraction": 0.35, **PACKING}}


def band_snapshot(scene, rng, n, rc, w, height, noise=0.0, still_below=-np.inf):
    """A snapshot of ``n`` free grains at random in the wedge's ring between 0.04 and 0.11 m, below ``height``
    (m), on seed 001's band v_φ = r Ω ½[1 + erf((r − R_c(z))/W(z))] (``rc``, ``w``: functions of z, m), times
    1 + ``noise`` N(0, 1) where noise is given, at rest below ``still_below`` (m)."""
    from micromacro.fits.laws import erf_band
    from micromacro.io.snapshot import Contacts, Snapshot

    rho, phi = np.sqrt(rng.uniform(0.04**2, 0.11**2, n)), rng.uniform(0.0, scene.wedge_angle, n)
    z = rng.uniform(0.0, height, n)
    vphi = rho * scene.omega * erf_band(rho, rc(z), w(z))
    if noise:
        vphi = vphi * (1 + noise * rng.normal(size=n))
    vphi[z < still_below] = 0.0
    x = np.column_stack((rho * np.cos(phi), rho * np.sin(phi), z))
    v = np.column_stack((-vphi * np.sin(phi), vphi * np.cos(phi), np.zeros(n)))
    return Snapshot(0.0, x, v, np.zeros((n, 0)), np.full(n, 1e-3), np.ones(n), np.full(n, -1, np.int32),
                    Contacts.empty(3), np.zeros(3), np.ones(3), np.zeros(3, bool))


@pytest.fixture(scope="module")
def packed():
    scene = sc.SplitBottom.from_config(section())
    snap, stats = sc.make_packing(scene, np.random.default_rng(7), PACKING)
    return scene, snap, stats


def _cyl(x):
    return np.hypot(x[:, 0], x[:, 1]), np.arctan2(x[:, 1], x[:, 0])


# --- the wedge ---------------------------------------------------------------------------------
def test_smallest_wedge_has_its_seams_two_cutoffs_apart_and_narrows_with_the_inner_wall():
    paper = sc.SplitBottom.from_config(section(inner_radius=0.0147, filling_height=0.04))
    moved = sc.SplitBottom.from_config(section(inner_radius=0.04, filling_height=0.04))
    for s in (paper, moved):
        assert s.wedge().chord == pytest.approx(2.0 * s.cutoff, rel=1e-8)
        assert s.wedge().chord >= 2.0 * s.cutoff
    assert np.degrees(paper.wedge_angle) == pytest.approx(25.9, abs=0.1)
    assert np.degrees(moved.wedge_angle) == pytest.approx(9.6, abs=0.1)
    assert paper.cutoff == pytest.approx(4.0 / 3.0 * 2.2e-3 + 0.2 * 2.2e-3)


def test_too_narrow_a_wedge_is_refused():
    smallest = sc.SplitBottom.from_config(section()).wedge_angle
    with pytest.raises(ValueError, match="wedge too narrow"):
        sc.SplitBottom.from_config(section(wedge_angle=0.95 * smallest))
    with pytest.raises(ValueError, match="inner_radius < slit_radius"):
        sc.SplitBottom.from_config(section(inner_radius=0.09))


# --- the glued walls ---------------------------------------------------------------------------
def test_glued_walls_cover_the_bottom_split_at_the_slit_and_line_the_cylinders():
    scene = sc.SplitBottom.from_config(section(filling_height=0.02))
    x, r, group = sc.glued_walls(scene, np.random.default_rng(3))
    rho, phi = _cyl(x)
    ri, rs, ro, theta = scene.inner_radius, scene.slit_radius, scene.outer_radius, scene.wedge_angle
    assert np.all((phi >= 0.0) & (phi < theta))
    bottom = group <= sc.MOVING_BOTTOM
    np.testing.assert_array_equal(x[bottom, 2], r[bottom])  # resting on z = 0
    assert np.all(rho[group == sc.STILL_BOTTOM] + r[group == sc.STILL_BOTTOM] <= rs)
    assert np.all(rho[group == sc.MOVING_BOTTOM] - r[group == sc.MOVING_BOTTOM] >= rs)
    assert np.all(rho[bottom] - r[bottom] >= ri - 1e-15) and np.all(rho[bottom] + r[bottom] <= ro + 1e-15)
    np.testing.assert_allclose(rho[group == sc.INNER_WALL], ri + r[group == sc.INNER_WALL], rtol=1e-14)
    np.testing.assert_allclose(rho[group == sc.OUTER_WALL], ro - r[group == sc.OUTER_WALL], rtol=1e-14)
    side = ~bottom
    assert np.all((x[side, 2] >= r[side]) & (x[side, 2] <= scene.height - r[side]))
    # the bottom's projected coverage is the configured one, and it is spread over the whole ring: every
    # annulus of 5 mm holds at least 0.3 (grains counted by their centres)
    area = np.pi * r**2
    assert area[bottom].sum() / scene.bottom_area == pytest.approx(scene.bottom_coverage, rel=0.03)
    edges = np.arange(ri, ro + 1e-9, 0.005)
    for lo, hi in zip(edges[:-1], edges[1:]):
        inside = bottom & (rho >= lo) & (rho < hi)
        assert area[inside].sum() / (0.5 * theta * (hi**2 - lo**2)) > 0.3, (lo, hi)
    # no two glued grains overlap, directly or through the wedge's images
    for t in (np.eye(3), *scene.turns()):
        d = np.linalg.norm((x @ t.T)[:, None, :] - x[None, :, :], axis=2)
        assert np.all((d >= r[:, None] + r[None, :]) | (d == 0.0))
    assert all(np.sum(group == k) > 0 for k in range(4))


# --- a tiny poured packing ---------------------------------------------------------------------
def test_poured_packing_is_at_rest_in_the_ring_with_its_weight_on_the_bottom(packed):
    """~500 free grains poured into a 6.4° wedge (inner wall at 0.06 m) and settled: E_kin per grain below
    10⁻⁵ m g d, every grain inside the wedge and the ring, the filling height within 10 % of H, the
    free grains' weight on the walls within 0.5 % and on the bottom within 3 % (the rest on the side walls'
    glued grains, which grains also lift from below: measured bottom 1.013, sides −0.013)."""
    scene, snap, stats = packed
    assert stats["ke"] < PACKING["ke_threshold"]
    assert stats["n_grains"] == np.sum(snap.group < 0) > 400
    assert stats["steps"] > 0 and stats["time"] < PACKING["max_time"]
    assert stats["bottom_share"] + stats["side_share"] == pytest.approx(1.0, abs=5e-3)
    assert stats["bottom_share"] == pytest.approx(1.0, abs=0.03)
    assert stats["filling_height"] == pytest.approx(scene.height, rel=0.1)
    assert 0.58 < stats["solid_fraction"] < 0.68
    free = snap.group < 0
    rho, phi = _cyl(snap.x[free])
    r = snap.radius[free]
    assert np.all((phi >= 0.0) & (phi < scene.wedge_angle))
    tol = scene.max_overlap * 2 * r  # a grain may press into a cylinder by its overlap
    assert np.all(rho - r >= scene.inner_radius - tol) and np.all(rho + r <= scene.outer_radius + tol)
    assert np.all(snap.x[free, 2] - r >= -tol)
    assert stats["max_overlap"] < 0.1
    assert stats["n_wall"] == [int(np.sum(snap.group == k)) for k in range(4)]


def test_rotating_parts_carry_their_grains_on_circles_at_omega(packed):
    """From the packing, the moving bottom and the outer wall at Ω = 0.5 rad/s for 2000 steps: their grains
    keep ρ and z, turn by Ω t (modulo the wedge), move at Ω e_z × x; the still walls' grains do not move."""
    scene, snap, _ = packed
    omega = 0.5
    sim = sc.simulation(scene, snap, omega=omega)
    assert isinstance(sim, Simulation)
    sim.run(2000, every=500)
    end = sim.snapshot()
    rho0, phi0 = _cyl(snap.x)
    rho1, phi1 = _cyl(end.x)
    glued = snap.group >= 0
    np.testing.assert_allclose(rho1[glued], rho0[glued], rtol=1e-12)
    np.testing.assert_array_equal(end.x[glued, 2], snap.x[glued, 2])
    moving = np.isin(snap.group, sc.ROTATING)
    turned = np.mod(phi1 - phi0 - omega * sim.t, scene.wedge_angle)
    turned = np.minimum(turned, scene.wedge_angle - turned)
    assert moving.sum() > 10 and np.all(turned[moving] < 1e-10)
    still = glued & ~moving
    np.testing.assert_array_equal(end.x[still], snap.x[still])
    np.testing.assert_allclose(end.v[moving], omega * np.column_stack((-end.x[moving, 1], end.x[moving, 0],
                                                                       np.zeros(moving.sum()))), atol=1e-15)
    np.testing.assert_array_equal(end.v[still], 0.0)
    np.testing.assert_array_equal(sim.measure()["wall_omega"], [0.0, omega, 0.0, omega])


def test_size_law_moments_of_spheres():
    """⟨D³⟩ of both laws against a large sample (the fill's grain count uses it)."""
    from micromacro.packing import SizeLaw

    rng = np.random.default_rng(0)
    for law in (SizeLaw.polydisperse(2.2e-3, 1.0 / 3.0), SizeLaw.equal_area(2.2e-3, 2.0)):
        d = law.draw(rng, 400_000)
        assert law.mean_cube_diameter() == pytest.approx(np.mean(d**3), rel=3e-3)
        assert law.mean_volume() == pytest.approx(np.pi / 6 * np.mean(d**3), rel=3e-3)


def test_surface_profile_and_band_fit_recover_a_known_band():
    """Grains on the erf law v_φ = r Ω ½[1 + erf((r − R_c)/W)] (R_c = 0.07 m, W = 0.008 m) with 5 % noise in
    four snapshots: the surface profile (grains above H − 2d only) and its fit give R_c and W within 2 %."""
    from micromacro.scenes.split_bottom import analysis as an

    scene = sc.SplitBottom.from_config(section(inner_radius=0.04, filling_height=0.04))
    rng = np.random.default_rng(5)
    # below the surface layer at rest: ignored by the surface profile
    snaps = [band_snapshot(scene, rng, 4000, lambda z: 0.07, lambda z: 0.008, 0.04, noise=0.05,
                           still_below=0.04 - 2 * scene.d) for _ in range(4)]
    prof = an.surface_profile(snaps, scene, 0.04, 2 * scene.d, 0.0025)
    band, report = an.band_fit(prof)
    assert report.reliable
    assert band["Rc"] == pytest.approx(0.07, rel=0.02) and band["W"] == pytest.approx(0.008, rel=0.02)
    assert an.band_inertial_number(scene, 0.07, 0.008, 0.02, 0.6) == pytest.approx(
        0.07 * scene.omega / (np.sqrt(np.pi) * 0.008) * 2.2e-3 / np.sqrt(0.6 * 10.0 * 0.02))


def test_band_by_height_recovers_a_band_that_moves_inwards_and_widens():
    """Grains with v_φ = r Ω ½[1 + erf((r − R_c(z))/W(z))], R_c = 0.085 − 0.3 z, W = 0.005 + 0.3 z, in two
    snapshots, coarse-grained on (r, z) (Gaussian, w = d/2) and time-averaged: the fit at each height gives
    R_c(z) within 1.5 mm and W(z) within 20 % (the kernel widens the band by ~w)."""
    from micromacro import cg
    from micromacro.scenes.split_bottom import analysis as an

    scene = sc.SplitBottom.from_config(section(inner_radius=0.04, filling_height=0.04))
    rng = np.random.default_rng(2)
    snaps = [band_snapshot(scene, rng, 8000, lambda z: 0.085 - 0.3 * z, lambda z: 0.005 + 0.3 * z, 0.04)
             for _ in range(2)]
    r, zs = np.arange(0.045, 0.106, 0.0025), np.arange(0.005, 0.036, 0.005)
    fields = cg.time_average([cg.axisymmetric(s, r, zs, width=0.5 * scene.d, wedge=scene.wedge_angle) for s in snaps])
    rows = an.band_by_height(fields, scene)
    assert [row["z"] for row in rows] == pytest.approx(list(zs))
    for row in rows:
        assert row["Rc"] == pytest.approx(0.085 - 0.3 * row["z"], abs=1.5e-3)
        assert row["W"] == pytest.approx(0.005 + 0.3 * row["z"], rel=0.2)


def test_shear_run_records_the_torques_of_still_and_moving_parts(packed):
    """0.1 s of shear at Ω = 0.5 rad/s from the packing: a series entry per 0.01 s and a snapshot per 0.05 s;
    the grains resist the moving parts (negative axial torque on them, positive on the still ones); the
    frictionless cylinders take no axial torque (round-off, 10⁻¹⁸ of the walls')."""
    scene, snap, _ = packed
    fast = sc.SplitBottom(**{**scene.__dict__, "frequency": 0.5 / (2 * np.pi)})
    out = sc.shear(fast, snap, 0.1, 0.01, 0.05)
    assert len(out.series["t"]) == 10 and len(out.snapshots) == 3
    torque = np.array(out.series["torque"])[-5:].mean(axis=0)
    assert torque[sc.MOVING_BOTTOM] + torque[sc.OUTER_WALL] < 0 < torque[sc.STILL_BOTTOM] + torque[sc.INNER_WALL]
    np.testing.assert_allclose(np.array(out.series["cylinder_torque"]), 0.0, atol=1e-15 * np.abs(torque).max())


def test_frictional_grains_get_spins_and_a_tangential_law(packed):
    """μ_p = 0.01 (seed 003): rotation and Coulomb friction with k_t = (2/7) k_n; from the frictionless pack the
    spins start at zero and the rotating bottom sets some turning."""
    scene, snap, _ = packed
    rough = sc.SplitBottom.from_config(section(mu=0.01))
    model = rough.contact_model()
    assert model.frictional and model.kt == pytest.approx(100.0 * 2.0 / 7.0)
    sim = sc.simulation(rough, snap, omega=0.5)
    sim.run(500)
    spins = sim.snapshot().omega
    assert spins.shape == (snap.n, 3) and np.abs(spins[snap.group < 0]).max() > 0.0
