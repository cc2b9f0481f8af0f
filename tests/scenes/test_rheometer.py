"""The rheometer scene: its grid and chains, the transient detection, the steady values as defined, the fits on
synthetic grids with known parameters, the comparison helpers."""
import numpy as np
import pandas as pd
import pytest

from micromacro.config import load
from micromacro.fits.models import get_law
from micromacro.scenes import SCENES
from micromacro.scenes.rheometer import analysis as an
from micromacro.scenes.rheometer.fits import material_fits
from micromacro.scenes.rheometer.scene import Material
from micromacro.papers.seed000 import interpolate


@pytest.fixture(scope="module")
def smoke():
    return load("config/smoke.yaml")


def test_grid_runs_chain_down_in_I_and_from_the_softer_level(smoke):
    section = dict(smoke["rheometer"], materials={"inertial_shear": {
        "pressures": [1e-2, 1e-3], "inertial_numbers": [0.3, 0.1, 0.01], "leave_out": [[1e-3, 0.01]],
        "properties": smoke["rheometer"]["materials"]["inertial_shear"]["properties"]}},
        probes={"material": "inertial_shear", "pstar": 1e-3, "inertial": 0.1, "variants": {"N9": {"grains": 90}}})
    runs = {r.name: r for r in SCENES["rheometer"].runs(section)}
    assert runs["inertial_shear_p0.01_I0.3"].start is None and runs["inertial_shear_p0.01_I0.3"].packing == "inertial_shear"
    assert runs["inertial_shear_p0.01_I0.1"].start == "inertial_shear_p0.01_I0.3"
    assert runs["inertial_shear_p0.001_I0.3"].start == "inertial_shear_p0.01_I0.3"  # the level's head: the softer level's
    assert runs["inertial_shear_p0.001_I0.1"].start == "inertial_shear_p0.001_I0.3"
    assert "inertial_shear_p0.001_I0.01" not in runs  # left out
    probe = runs["probe_N9"]
    assert probe.packing == "inertial_shear_N90" and probe.start is None and probe.params["grains"] == 90
    assert probe.start_path("rheometer") == "results/packings/rheometer/inertial_shear_N90.h5"


def test_materials_are_the_named_scenes(smoke):
    props = smoke["rheometer"]["materials"]["plane_shear"]["properties"]
    assert props["contact"] == smoke["plane_shear"]["contact"] and props["grains"] == smoke["plane_shear"]["grains"]
    m = Material.from_section("plane_shear", props)
    assert m.frictional and m.kn == pytest.approx(smoke["plane_shear"]["contact"]["kappa"] * smoke["plane_shear"]["pressure"])
    s2 = Material.from_section("inertial_shear", smoke["rheometer"]["materials"]["inertial_shear"]["properties"])
    assert not s2.frictional and s2.d == pytest.approx(smoke["inertial_shear"]["grains"]["diameter"])
    # p* = p/k_n and tau = d sqrt(rho/p): I = gamma_dot tau
    assert s2.pressure(1e-3) == pytest.approx(1e-3 * s2.kn)
    assert s2.time_unit(1e-3) == pytest.approx(s2.d * np.sqrt(s2.density / (1e-3 * s2.kn)))


def test_split_bottom_spheres_are_a_3d_material(smoke):
    """S3's spheres: diameters uniform in d(1 ± 1/3) (ratio 2), k_n in N/m, p* = p⟨D⟩/k_n (seed 000); a variant
    takes the same grains with its own μ_p."""
    props = smoke["rheometer"]["materials"]["split_bottom"]["properties"]
    m = Material.from_section("split_bottom", props)
    assert m.dim == 3 and not m.frictional and m.kn == smoke["split_bottom"]["contact"]["kn"]
    assert m.d == pytest.approx(smoke["split_bottom"]["grains"]["diameter"])
    assert m.pressure(1e-2) == pytest.approx(1e-2 * m.kn / m.d) and m.modulus == pytest.approx(m.kn / m.d)
    assert an.solid_volume([1.0, 2.0], m.dim) == pytest.approx(4 * np.pi / 3 * 9.0)
    cfg = load("config/smoke.yaml", {"rheometer": {"materials": {"spheres_mu": {
        "scene": "split_bottom", "contact": {"mu": 0.01}, "pressures": [1e-2], "inertial_numbers": [0.3]}},
        "probes": {"variants": {}}}})
    variant = Material.from_section("spheres_mu", cfg["rheometer"]["materials"]["spheres_mu"]["properties"])
    assert variant.frictional and variant.mu == 0.01 and variant.size_law == m.size_law


def test_a_material_needs_a_scene_with_grains():
    from micromacro.config import ConfigError

    with pytest.raises(ConfigError, match="grains the rheometer can shear"):
        load("config/smoke.yaml", {"rheometer": {"materials": {"sand": {"pressures": [1e-3], "inertial_numbers": [0.3]}},
                                                 "probes": {"variants": {}}}})


def test_probe_point_must_be_on_the_grid():
    from micromacro.config import ConfigError

    with pytest.raises(ConfigError, match="not a run"):
        load("config/smoke.yaml", {"rheometer": {"materials": {"inertial_shear": {
            "pressures": [1e-3], "inertial_numbers": [0.3]}},
            "probes": {"material": "inertial_shear", "pstar": 1e-3, "inertial": 0.1, "variants": {"g": {"gain": 0.2}}}}})


def test_mser_finds_the_end_of_an_exponential_transient():
    rng = np.random.default_rng(3)
    n = 2000
    k = np.arange(n)
    y = 1.0 + 2.0 * np.exp(-k / 100.0) + rng.normal(0, 0.05, n)
    cut = an.mser(y)
    assert 250 <= cut <= 700  # where 2 e^(-k/100) has fallen to the noise (k ~ 400)
    assert an.mser(rng.normal(0, 1, n)) < 200  # a stationary record keeps (nearly) everything


def _series(n, rate, area, lx, ly, sxy, syy, rng):
    return {"t": np.arange(1, n + 1) * 0.01, "gamma_dot": np.full(n, rate), "Lx": np.full(n, lx),
            "Ly": np.full(n, ly), "sxx": syy * (1 + rng.normal(0, 0.01, n)), "syy": syy * (1 + rng.normal(0, 0.01, n)),
            "sxy": sxy * (1 + rng.normal(0, 0.01, n)), "syx": np.full(n, sxy), "n_contacts": np.full(n, 600),
            "ke": np.zeros(n)}


def test_strain_and_precision():
    rng = np.random.default_rng(1)
    s = _series(400, 2.0, 0.8, 1.0, 1.0, -0.3, 1.0, rng)
    np.testing.assert_allclose(an.strain(s), 2.0 * s["t"])
    mu, err, window = an.mu_error(s, 0.8, 8)
    assert mu == pytest.approx(0.3, rel=0.01) and 0 < err < 0.003 and window > 3
    assert an.precise_enough(s, 0.8, 8, target=0.02, min_window=3.0, pressure=1.0)
    assert not an.precise_enough(s, 0.8, 8, target=1e-5, min_window=3.0, pressure=1.0)
    assert not an.precise_enough(s, 0.8, 8, target=0.02, min_window=100.0, pressure=1.0)
    assert not an.precise_enough(s, 0.8, 8, target=0.02, min_window=3.0, pressure=1.2)  # sigma_yy not yet at p


def test_profile_linearity_of_a_linear_and_a_banded_profile():
    from types import SimpleNamespace

    y = np.linspace(0, 1, 41)
    linear = SimpleNamespace(grid={"y": y}, data={"velocity": np.column_stack([2.0 * (y - 0.5), 0 * y])})
    out = an.profile_linearity(linear, 2.0)
    assert out["profile_slope"] == pytest.approx(1.0) and out["profile_rms"] < 1e-12
    band = SimpleNamespace(grid={"y": y}, data={"velocity": np.column_stack([np.tanh((y - 0.5) / 0.05), 0 * y])})
    assert an.profile_linearity(band, 2.0)["profile_rms"] > 0.05


def _synthetic_grid(frictionless=False):
    """A grid of (I, p*) points on known laws, with 0.5 % noise."""
    rng = np.random.default_rng(7)
    rows = []
    mu_law, phi_law = get_law("mu_I_soft").func, get_law("phi_mult").func
    for pstar in (1e-2, 1e-3, 1e-4):
        for inertial in (0.3, 0.2, 0.1, 0.03, 0.01, 0.003):
            mu = mu_law(inertial, pstar, 0.1, 0.45, 0.08, 0.5) * (1 + rng.normal(0, 0.005))
            phi = phi_law(inertial, pstar, 0.84, 0.2, 0.9) * (1 + rng.normal(0, 0.001))
            rows.append({"material": "m", "probe": "", "frictional": int(not frictionless), "pstar_nominal": pstar,
                         "pstar": pstar, "I": inertial, "mu": mu, "mu_err": 0.005 * mu, "phi": phi,
                         "phi_err": 0.001 * phi})
    return pd.DataFrame(rows)


def test_fits_recover_known_laws_from_a_synthetic_grid():
    out = material_fits(_synthetic_grid())
    soft = {k: v["value"] for k, v in out["mu_I_soft"]["params"].items()}
    assert soft["mu_s"] == pytest.approx(0.1, abs=0.005) and soft["pstar0"] == pytest.approx(0.5, rel=0.15)
    assert soft["I0"] == pytest.approx(0.08, rel=0.1)
    phi = {k: v["value"] for k, v in out["phi_mult"]["params"].items()}
    assert phi["phi_c"] == pytest.approx(0.84, abs=0.002) and phi["I_phi"] == pytest.approx(0.9, rel=0.05)
    level = {k: v["value"] for k, v in out["levels"]["0.0001"]["mu_I"]["params"].items()}
    assert level["mu_s"] == pytest.approx(0.1 * (1 - np.sqrt(1e-4 / 0.5)), abs=0.005)
    assert "mu_power" not in out["levels"]["0.0001"]  # frictional: seed 000's form only
    assert "nu_power" in material_fits(_synthetic_grid(frictionless=True))["levels"]["0.001"]


def test_too_few_points_give_an_unreliable_fit():
    grid = _synthetic_grid()
    out = material_fits(grid[grid["I"] >= 0.2].iloc[:2])
    assert not out["levels"]["0.01"]["mu_I"]["reliable"]


def test_interpolation_in_log_I():
    level = pd.DataFrame({"I": [0.01, 0.1], "mu": [0.2, 0.4], "mu_err": [0.01, 0.02]})
    value, err = interpolate(level, "mu", np.sqrt(0.001))  # halfway in log I
    assert value == pytest.approx(0.3) and err == pytest.approx(np.hypot(0.005, 0.01))
    assert np.isnan(interpolate(level, "mu", 0.5)[0])


@pytest.mark.parametrize("name,fraction,phi_range", [("inertial_shear", 0.5, (0.7, 0.85)),
                                                      ("split_bottom", 0.3, (0.5, 0.66))])
def test_a_short_run_measures_the_p_star_and_I_it_was_set_at(smoke, name, fraction, phi_range):
    """A 64-grain box (2D disks; 3D spheres) from a loose start at (p*, I) = (1e-2, 0.3): after the detected
    transient the barostat holds sigma_yy at p = p* k_n (3D: p* k_n/d) and the measured I = <U/L_y> d / sqrt(p/rho)
    is the set one (the box ends near square, so U/L_y is the set rate); mu of frictionless grains at I = 0.3 is
    near 0.3-0.4 (the default grids' 0.36-0.40 for disks, 0.30 for spheres)."""
    from micromacro.runner import drive
    from micromacro.scenes.rheometer import scene as sc

    cfg = smoke["rheometer"]
    material = Material.from_section(name, cfg["materials"][name]["properties"])
    start = sc.loose_start(material, 64, fraction, np.random.default_rng(5))
    assert an.snapshot_volume(start) / np.prod(start.box_hi) == pytest.approx(fraction)
    sim = sc.shear_simulation(material, start, 1e-2, 0.3, 0.3, continued=False)
    control = sc.barostat(material, 1e-2, sim, cfg["servo"])
    per_strain = 1.0 / (0.3 / material.time_unit(1e-2) * sim.dt)
    every = control.every * int(per_strain / 20 / control.every)
    out = drive(sim, every * 20 * 12, every, every * 10, sc.series_sample, control=control)
    row = an.steady_state(out.series, out.snapshots, material, 1e-2, 4)
    assert row["transient_strain"] > 1.0  # the compression from the gas was detected, not assumed away
    assert row["pstar"] == pytest.approx(1e-2, abs=3 * row["pstar_err"] + 1e-4)
    assert row["servo_bias"] == pytest.approx(0.0, abs=3 * row["servo_bias_err"] + 0.01)
    assert row["I"] == pytest.approx(0.3, abs=3 * row["I_err"] + 0.03)
    win = slice(-row["samples"], None)
    rate, p = np.mean(out.series["gamma_dot"][win]), np.mean(out.series["syy"][win])
    assert row["I"] == pytest.approx(rate * material.d / np.sqrt(p / material.density), rel=1e-9)
    assert 0.25 < row["mu"] < 0.5 and phi_range[0] < row["phi"] < phi_range[1]


def _sphere_grid():
    """Seed 000's laws (eqs. 7 and 9) and a saturating fabric with β = 0.5 (seed 003 eqs. 19, 23) on a 3 × 8
    (p*, I) grid of 3D rows, 0.3 % noise."""
    from micromacro.papers import seed000

    rng = np.random.default_rng(11)
    mu_law, phi_law, fab = get_law("mu_I_soft").func, get_law("phi_mult").func, get_law("fdev_I_p").func
    rows = []
    for pstar in (1e-1, 1e-2, 1e-3):
        for inertial in np.geomspace(3e-3, 0.3, 8):
            mu = mu_law(inertial, pstar, **seed000.LAWS["mu_I"], pstar0=seed000.LAWS["pstar0"])
            phi = phi_law(inertial, pstar, **seed000.LAWS["phi_mult"])
            f = fab(inertial, pstar, F_r=0.12, p_F=0.5, beta=0.5, F2=0.2, I_F0=0.03)
            rows.append({"material": "spheres", "dim": 3, "probe": "", "frictional": 1, "pstar_nominal": pstar,
                         "pstar": pstar, "I": inertial, "mu": mu * (1 + rng.normal(0, 0.003)), "mu_err": 0.003 * mu,
                         "phi": phi * (1 + rng.normal(0, 0.0005)), "phi_err": 0.0005 * phi,
                         "F_dev": f * (1 + rng.normal(0, 0.003)), "F_dev_err": 0.003 * f})
    return pd.DataFrame(rows)


def test_sphere_rows_agree_on_a_grid_built_from_seed_000s_laws(tmp_path):
    """Known answer for rheometer_vs_paper's sphere rows: a grid drawn from seed 000's own laws (and β = 0.5)
    gives every row 'agree'; the rows belong to the material with S3's grains and μ_p = 0.01."""
    import json

    from micromacro.papers import seed000

    grid = _sphere_grid()
    table, fits = tmp_path / "steady.csv", tmp_path / "laws.json"
    grid.to_csv(table, index=False)
    fits.write_text(json.dumps({"materials": {"spheres": material_fits(grid)}}))
    cfg = {"materials": {"spheres": {"properties": {"scene": "split_bottom", "contact": {"mu": 0.01}}}}}
    assert seed000.paper_spheres(cfg) == "spheres"
    out = seed000.rheometer_vs_paper(table, fits, cfg)
    assert len(out) == 8 and set(out["verdict"]) == {"agree"}, out[["quantity", "measured", "verdict"]]
    cfg["materials"]["spheres"]["properties"]["contact"]["mu"] = 0.0  # S3's own frictionless grains: not seed 000's
    assert seed000.paper_spheres(cfg) is None and len(seed000.rheometer_vs_paper(table, fits, cfg)) == 0


def test_consistency_takes_each_point_at_its_own_I_and_nearest_p_star(tmp_path):
    """S3's band point is compared at the band's median I on the rheometer level nearest its p*; S2's at its
    own I on the level of 1/κ."""
    from micromacro.papers import seed000

    rheo = pd.DataFrame([{"material": m, "probe": "", "pstar_nominal": p, "pstar": p, "I": i, "mu": mu, "mu_err": 0.001}
                         for m in ("split_bottom", "inertial_shear") for p, shift in ((1e-2, 0.0), (1e-4, 0.05))
                         for i, mu in ((0.001, 0.1 + shift), (0.01, 0.2 + shift))]).assign(
                            phi=0.8, phi_err=0.001, delta=0.0, delta_err=0.001)
    table = tmp_path / "rheo.csv"
    rheo.to_csv(table, index=False)
    (tmp_path / "split_bottom").mkdir()
    (tmp_path / "inertial_shear").mkdir()
    pd.DataFrame({"mu_macro": [0.2], "I_band_median": [10 ** -2.5], "pstar_band_median": [5e-3]}).to_csv(
        tmp_path / "split_bottom" / "steady.csv", index=False)
    pd.DataFrame({"mu": [0.2], "mu_err": [0.002], "nu": [0.8], "delta": [0.0], "I": [10 ** -2.5]}).to_csv(
        tmp_path / "inertial_shear" / "steady.csv", index=False)
    cfg = {"materials": {"inertial_shear": {"properties": {"contact": {"kappa": 1e4}}}}}
    out = seed000.consistency(table, None, [tmp_path / "split_bottom" / "steady.csv",
                                            tmp_path / "inertial_shear" / "steady.csv"], cfg)
    s3 = out[out["scene"] == "split_bottom"].iloc[0]
    assert s3["pstar_rheometer"] == 1e-2 and s3["rheometer"] == pytest.approx(0.15)  # halfway in log I, level 1e-2
    s2 = out[(out["scene"] == "inertial_shear") & (out["quantity"] == "mu")].iloc[0]
    assert s2["pstar_scene"] == 1e-4 and s2["rheometer"] == pytest.approx(0.2) and s2["difference"] == pytest.approx(0.0)
