"""Scene S2b (seed 004's pentagons): the side–side cluster graph on hand-built graphs with known answers
(eqs. 17–19), contact classes and partial stresses, the shape in S2's scene, its config and comparison."""
import numpy as np
import pandas as pd
import pytest

from micromacro.config import ConfigError, load, stage_params
from micromacro.dem.polygons import C_SIDE_SIDE, C_SIDE_VERTEX, C_VERTEX_VERTEX
from micromacro.dem.shapes import polygon_area
from micromacro.io.snapshot import Contacts, Snapshot
from micromacro.papers import seed004
from micromacro.scenes.inertial_shear import analysis
from micromacro.scenes.inertial_shear import scene as s2


# ------------------------------------------------------------------ the cluster graph (eqs. 17-19)
def test_a_chain_is_one_loopless_cluster():
    out = analysis.clusters(8, [0, 1, 2, 3], [1, 2, 3, 4])  # grains 5, 6, 7 in no cluster
    assert (out["N_b"], out["N_ss"], out["N_c"], out["L_ss"]) == (4, 5, 1, 0)
    assert out["identity"] and out["size_n"] == 5 and out["size_w"] == 5 and out["largest"] == 5
    assert out["X_c"] == pytest.approx(5 / 8) and out["z2"] == pytest.approx(1.0)
    assert list(out["label"]) == [0, 0, 0, 0, 0, -1, -1, -1]


def test_a_ring_is_one_loop():
    out = analysis.clusters(4, [0, 1, 2, 3], [1, 2, 3, 0])
    assert (out["N_b"], out["N_ss"], out["N_c"], out["L_ss"]) == (4, 4, 1, 1) and out["identity"]
    # eq. 19: 1 + L/N_ss = z2/(2 X_c) + 1/<N_p>_n
    assert 1 + out["L_ss"] / out["N_ss"] == pytest.approx(out["z2"] / (2 * out["X_c"]) + 1 / out["size_n"])


def test_two_clusters_number_and_mass_averaged_sizes():
    mass = np.array([1.0, 1.0, 2.0, 2.0, 2.0, 5.0])
    out = analysis.clusters(6, [0, 2, 3], [1, 3, 4], mass=mass)  # {0, 1} of mass 2, {2, 3, 4} of mass 6
    assert (out["N_c"], out["N_ss"], out["L_ss"]) == (2, 5, 0) and out["identity"]
    assert out["size_n"] == pytest.approx(2.5)
    assert out["size_w"] == pytest.approx((2 * 2 + 6 * 3) / 8)
    assert out["X_c"] == pytest.approx(5 / 6)
    assert analysis.clusters(6, [0, 2, 3], [1, 3, 4])["size_w"] == pytest.approx((4 + 9) / 5)  # sum s^2 / sum s


def test_a_cluster_winding_round_the_periodic_cell_spans_it():
    """Four grains a quarter period apart, bonded in a row and the last to the first across x: one loop that
    winds round the cell (branch vectors add up to L, not 0); the same ring closed inside the cell does not."""
    L = 4.0
    step = np.array([[1.0, 0.0]] * 4)
    wound = analysis.clusters(4, [0, 1, 2, 3], [1, 2, 3, 0], step, L)
    assert wound["L_ss"] == 1 and wound["spanning"] == 1 and wound["extent_x"] == pytest.approx(3.0)
    square = np.array([[1.0, 0.0], [0.0, 1.0], [-1.0, 0.0], [0.0, -1.0]])
    closed = analysis.clusters(4, [0, 1, 2, 3], [1, 2, 3, 0], square, L)
    assert closed["L_ss"] == 1 and closed["spanning"] == 0 and closed["extent_x"] == pytest.approx(1.0)


def test_no_bonds_no_clusters():
    out = analysis.clusters(3, [], [])
    assert (out["N_c"], out["N_ss"], out["L_ss"], out["X_c"]) == (0, 0, 0, 0.0) and out["identity"]
    assert np.isnan(out["size_n"])


# ------------------------------------------------------------------ contact classes of a snapshot
def _snapshot(pairs, classes, group, x=None, force=None):
    """A hand-built polygon snapshot: grains on a line 1 m apart unless ``x`` is given, unit forces along the
    branch unless ``force``, box 10 x 10 m periodic in x."""
    n = len(group)
    x = np.column_stack([np.arange(n, dtype=float), np.full(n, 5.0)]) if x is None else np.asarray(x, float)
    i, j = np.array([p[0] for p in pairs]), np.array([p[1] for p in pairs])
    branch = x[j] - x[i]
    normal = branch / np.linalg.norm(branch, axis=1)[:, None]
    force = normal.copy() if force is None else np.asarray(force, float)
    fn = np.einsum("cd,cd->c", force, normal)
    contacts = Contacts(i.astype(np.int32), j.astype(np.int32), branch, normal, force, fn,
                        force - fn[:, None] * normal, x[i] + 0.5 * branch, np.full(len(i), 1e-4))
    return Snapshot(t=0.0, x=x, v=np.zeros((n, 2)), omega=np.zeros((n, 1)), radius=np.full(n, 0.5),
                    mass=np.ones(n), group=np.asarray(group, np.int32), contacts=contacts,
                    box_lo=np.zeros(2), box_hi=np.array([10.0, 10.0]), periodic=np.array([True, False]),
                    extra={"sides": 5, "theta": np.zeros(n), "contact_class": np.asarray(classes)})


def test_simple_and_double_contacts_per_grain():
    """Grains 0-1-2-3 in a row (free), 4 a wall grain; 5 a free rattler. Contacts: 0-1 ss, 1-2 sv, 2-3 vv,
    3-4 ss (with the wall). Non-rattlers 0..3: simple 0, 1, 2, 1 -> z1* = 1; double 1, 1, 0, 1 -> z2* = 0.75."""
    snap = _snapshot([(0, 1), (1, 2), (2, 3), (3, 4)], [C_SIDE_SIDE, C_SIDE_VERTEX, C_VERTEX_VERTEX, C_SIDE_SIDE],
                     [-1, -1, -1, -1, 0, -1])
    out = analysis.contact_classes(snap)
    assert out["z1_star"] == pytest.approx(1.0) and out["z2_star"] == pytest.approx(0.75)
    assert out["z12"] == pytest.approx(2.5)
    assert out["k_ss"] == pytest.approx(1 / 3) and out["k_vv"] == pytest.approx(1 / 3)  # of the 3 free-free ones
    cl = analysis.side_side_clusters(snap)  # the ss contact with the wall grain is left out
    assert (cl["N_b"], cl["N_ss"], cl["N_c"]) == (1, 2, 1) and cl["X_c"] == pytest.approx(2 / 5)


def test_partial_contact_stresses_split_the_contact_stress_by_class():
    """Two ss and one sv contact in a slab: σ^ss_xy, σ^sv_xy are the branch-vector sums of each class
    (eq. 16) and add up to the contact part of σ_xy."""
    x = [[1.0, 4.0], [2.0, 5.0], [3.0, 4.0], [4.0, 5.0]]
    force = [[0.3, 1.0], [-0.2, -1.0], [0.5, 2.0]]
    snap = _snapshot([(0, 1), (1, 2), (2, 3)], [C_SIDE_SIDE, C_SIDE_VERTEX, C_SIDE_SIDE], [-1] * 4, x, force)
    lo, hi = np.array([0.0, 3.0]), np.array([10.0, 6.0])
    out = analysis.partial_stresses(snap, lo, hi, np.zeros((4, 2)))
    area = 10.0 * 3.0
    b = np.array([[1.0, 1.0], [1.0, -1.0], [1.0, 1.0]])
    f = np.array(force)
    assert out[2] == pytest.approx((f[0, 0] * b[0, 1] + f[2, 0] * b[2, 1]) / area)
    assert out[3] == pytest.approx(f[1, 0] * b[1, 1] / area)
    assert out[0] == pytest.approx(out[2] + out[3])  # at rest: no kinetic part


# ------------------------------------------------------------------ the shape in S2's scene and config
def test_scene_reads_the_shape_and_the_polygon_area():
    cfg = load(None)
    disks = s2.InertialShear.from_config(stage_params(cfg, "inertial_shear", "run"))
    pentagons = s2.InertialShear.from_config(stage_params(cfg, "polygon_shear", "run"))
    assert disks.sides == 0 and pentagons.sides == 5
    assert disks.label == "inertial_shear" and pentagons.label == "polygon_shear"
    assert s2.grain_area(2.0, 5) == pytest.approx(polygon_area(2.0, 5))
    assert s2.grain_area(2.0) == pytest.approx(4 * np.pi)


def test_config_rejects_an_unknown_shape_and_names_the_section():
    with pytest.raises(ConfigError, match="hexagon"):
        load(None, {"polygon_shear": {"grains": {"shape": "hexagon"}}})
    with pytest.raises(ConfigError, match="polygon_shear.continued"):
        load(None, {"polygon_shear": {"inertial_numbers": [0.1], "continued": {"inertial_numbers": [0.2]}}})


def test_glued_pentagon_walls_carry_their_shape_into_the_shear_cell():
    from micromacro import packing
    from micromacro.dem import ContactModel

    rng = np.random.default_rng(2)
    x = np.column_stack([np.repeat(np.arange(4.0), 4) + 0.5, np.tile(np.arange(4.0), 4) + 0.5]) * 1.5
    theta = rng.uniform(0, 2 * np.pi, 16)
    snap = packing.glue_bands(x, np.full(16, 0.5), (6.0, 6.0), 1.5, 2.0, sides=5, theta=theta)
    assert snap.mass == pytest.approx(2.0 * polygon_area(0.5, 5)) and snap.omega.shape == (16, 1)
    sim = packing.cell_simulation(snap, 2.0, ContactModel.linear(1e3, 0.5), (0.1, 0.0))
    out = sim.snapshot()
    assert out.extra["sides"] == 5 and out.extra["theta"] == pytest.approx(theta)


# ------------------------------------------------------------------ the comparison with the paper
def _row(I, mu, **kw):
    base = {"I": I, "mu": mu, "mu_err": 0.002, "nu": 0.85, "nu_err": 0.001, "delta": 0.1, "delta_err": 0.005,
            "theta_1": np.radians(145.0), "theta_1_err": 0.01, "theta_c": np.radians(140.0), "theta_c_err": 0.01,
            "mu_harmonic": mu, "mu_harmonic_err": 0.01, "z1_star": 3.0, "z1_star_err": 0.02, "z2_star": 1.45,
            "z2_star_err": 0.02, "z12": 5.9, "k_ss": 0.12, "k_ss_err": 0.005, "mu_sv": 0.01, "mu_sv_err": 0.005,
            "X_c": 0.6, "X_c_err": 0.01, "loops_per_ss": 0.002, "loops_per_ss_err": 0.001, "z2_over_Xc": 1.8,
            "z2_over_Xc_err": 0.02, "identity_ok": True, "spanning_snapshots": 0}
    return {**base, **kw}


def _report(**values):
    return {"params": {k: {"value": v, "stderr": 0.001} for k, v in values.items()}, "reliable": True, "why": []}


def test_pentagon_comparison_rows_and_verdicts():
    table = pd.DataFrame([_row(1e-3, 0.2), _row(0.01, 0.25), _row(0.2, 0.36, identity_ok=False)])
    fits = {"mu": _report(mu0=0.185, a=0.4, alpha=0.5), "nu": _report(nu0=0.853, b=0.2, beta=0.6),
            "sin_phi_star": _report(mu0=0.18, a=0.4, alpha=0.5)}
    disks = pd.DataFrame([_row(0.19, 0.34, nu=0.845)])
    ref = {"kappa": 1e4, "n_c": 25, "restitution": 0.05, "status": "ok", "inertial_number": 0.01, "mu": 0.25,
           "mu_err": 0.003, "nu": 0.85, "nu_err": 0.001, "z_star": 3.5, "z_star_err": 0.02}
    probes = [ref, dict(ref, kappa=1e5, mu=0.27), dict(ref, kappa=1e3, mu=0.2)]
    out = seed004.compare_pentagons(table, fits, {"nu_p": 0.852, "nu_p_err": 0.001}, disks,
                                    {"mu": _report(mu0=0.1, a=0.5, alpha=0.5)}, probes,
                                    {"kappa": 1e4, "n_c": 25, "restitution": 0.05})
    verdict = dict(zip(out["quantity"], out["verdict"]))
    assert verdict["mu0 (eq. 10 fit)"] == "agree" and verdict["beta (eq. 11 fit)"] == "agree"
    assert verdict["X_c at the lowest I = 0.001 (paper: quasistatic) (eq. 17)"] == "miss"  # 0.6 vs 0.77
    assert verdict["k_ss at I = 0.01 (paper: 0.1 at I = 0.01)"] == "agree"
    assert verdict["runs where N_ss + L_ss = N_b + N_c failed on a snapshot (eq. 18)"] == "miss"
    assert verdict["mu0(pentagons) - mu0(disks) (eq. 10 fits)"] == "agree"  # 0.085 vs 0.08
    assert verdict["nu(pentagons, I = 0.2) - nu(disks, I = 0.19) (paper: nearly equal for I >= 1e-2)"] == "agree"
    assert verdict["mu(kappa = 100000) - mu(kappa = 10000) at I = 0.01"] == "miss"  # 0.02 > 0.01
    assert not any("kappa = 1000)" in q for q in out["quantity"])  # the softer probe charts only
    assert not any(q.startswith("mu0(pentagons)") for q in
                   seed004.compare_pentagons(table, fits, {"nu_p": 0.852, "nu_p_err": None})["quantity"])


def test_solid_fraction_of_pentagons_is_their_share_of_the_bounding_disks():
    from micromacro.packing import solid_fraction

    group = [0, 0, -1, -1, 1, 1]
    x = [[1.0, 0.0], [3.0, 0.0], [1.0, 2.0], [3.0, 2.5], [1.0, 5.0], [3.0, 5.0]]
    disks = _snapshot([(2, 3)], [C_SIDE_VERTEX], group, x)
    disks.extra.clear()
    pentagons = _snapshot([(2, 3)], [C_SIDE_VERTEX], group, x)
    disk = np.pi * 0.25  # free grains wholly between the walls' mean lines, the wall grains cut in half
    assert solid_fraction(disks) == pytest.approx(2 * disk / (10.0 * 5.0 - 4 * disk / 2))
    pentagon = polygon_area(0.5, 5)
    assert solid_fraction(pentagons) == pytest.approx(2 * pentagon / (10.0 * 5.0 - 4 * pentagon / 2))


@pytest.fixture(scope="module")
def sheared_pentagons():
    """A tiny S2b cell (37 free pentagons) packed and sheared at I = 0.02 by S2's hooks."""
    import logging

    from micromacro.scenes.inertial_shear import stages

    cfg = load(None)
    section = cfg["polygon_shear"]
    section.update(width=6, height=8, contact={"kappa": 1e3, "restitution": 0.05},
                   compression=dict(section["compression"], strain=1e-2, relax=5), min_time=2, samples=10,
                   snapshots=4)
    log = logging.getLogger("test_polygon_shear")
    packed, _ = stages.packing(stage_params(cfg, "polygon_shear", "packing"), np.random.default_rng(3), log)
    run = stage_params(cfg, "polygon_shear", "run")
    _, _, snaps, *_ = stages.shear(run, {"inertial": 0.02, "strain": 0.2}, packed, log, None)
    return s2.InertialShear.from_config(run), packed, snaps


def test_sheared_pentagons_classes_agree_with_the_coordination(sheared_pentagons):
    """On engine snapshots: the packing is of rotating pentagons with glued pentagon walls; z1* + z2* is the
    coordination's z* (a side-side pair counted once), every class occurs, eq. 18 holds."""
    scene, packed, snaps = sheared_pentagons
    assert scene.sides == 5 and packed.extra["sides"] == 5 and packed.omega.shape[1] == 1
    assert packed.mass == pytest.approx(scene.density * polygon_area(packed.radius, 5))
    classes = np.concatenate([s.extra["contact_class"] for s in snaps])
    assert {C_SIDE_VERTEX, C_SIDE_SIDE, C_VERTEX_VERTEX} <= set(classes.tolist())
    for snap in snaps:
        k = analysis.contact_classes(snap)
        assert k["z1_star"] + k["z2_star"] == pytest.approx(analysis.microstructure(snap)["z_star"])
        cl = analysis.side_side_clusters(snap)
        assert cl["identity"] and cl["N_b"] == np.sum((snap.extra["contact_class"] == C_SIDE_SIDE)
                                                      & (snap.group[snap.contacts.i] < 0)
                                                      & (snap.contacts.j >= 0)
                                                      & (snap.group[np.maximum(snap.contacts.j, 0)] < 0))


def test_partial_frictions_add_up_to_mu_less_its_kinetic_part(sheared_pentagons):
    from micromacro import cg

    _, _, snaps = sheared_pentagons
    snap = snaps[-1]
    lo, hi = snap.box_lo, snap.box_hi  # the whole cell (the tiny bulk may hold no side-side contact)
    v_ref = np.zeros_like(snap.v)
    sxy, syy, ss, sv = analysis.partial_stresses(snap, lo, hi, v_ref)
    kinetic = cg.cell(snap, lo=lo, hi=hi, v_ref=v_ref).data["kinetic_stress"][0, 1]
    assert ss + sv + kinetic == pytest.approx(sxy, rel=1e-9)
    assert syy > 0 and ss != 0 and sv != 0
