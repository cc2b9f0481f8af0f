"""Scene S2 (seed 004): RCP protocol, stress geometry, comparison logic, probes."""
import json

import numpy as np
import pandas as pd
import pytest

from micromacro import pipeline
from micromacro.config import load, stage_params
from micromacro.micro import stress_analysis
from micromacro.papers import seed004
from micromacro.scenes.inertial_shear import analysis, stages
from micromacro.scenes.inertial_shear import scene as s2


def _tiny_config():
    cfg = load(None)
    section = cfg["inertial_shear"]
    section.update(width=6, height=8, contact={"kappa": 1e3, "restitution": 0.05},
                   compression=dict(section["compression"], strain=1e-2, relax=5),
                   strain=0.2, min_time=2, samples=10, snapshots=2,
                   probe=dict(section["probe"], inertial_number=0.1, strain=0.1))
    return cfg


def test_rcp_summary_adds_the_protocol_spread_to_the_statistical_error():
    samples = [{"relax": r, "nu_p": v, "nu_J": v - 0.001} for r, vals in ((10, (0.83, 0.84)), (100, (0.85, 0.86)))
               for v in vals]
    out = s2.rcp_summary(samples)
    assert out["nu_p"] == pytest.approx(0.845) and out["nu_J"] == pytest.approx(0.844)
    # each protocol: standard error 0.005; half spread of the protocol means 0.01
    assert out["nu_p_err"] == pytest.approx(np.hypot(0.005, 0.01))
    assert [p["relax"] for p in out["protocols"]] == [10, 100]
    assert out["protocols"][1]["nu_p"] == pytest.approx(0.855)
    single = s2.rcp_summary([{"relax": 10, "nu_p": 0.84, "nu_J": 0.839}])
    assert single["nu_p"] == 0.84 and single["nu_p_err"] is None


def test_rcp_from_records_on_a_linear_branch():
    p = np.array([0.0, 0.01, 5.0, 30.0, 60.0, 90.0, 120.0])
    nu = np.where(p > 1.0, 0.84 + p / 1e5, np.array([0.80, 0.83, 0, 0, 0, 0, 0]))
    out = s2.rcp_from_records([{"nu": a, "p": b} for a, b in zip(nu, p)], 50.0)
    assert out["nu_p"] == pytest.approx(0.84 + 50 / 1e5)
    assert out["nu_J"] == pytest.approx(0.84)
    assert out["bulk_modulus"] == pytest.approx(1e5)
    with pytest.raises(ValueError, match="compress further"):
        s2.rcp_from_records([{"nu": 0.8, "p": 1.0}, {"nu": 0.81, "p": 2.0}], 50.0)


def test_rcp_protocol_on_a_tiny_system_lies_between_known_bounds():
    """Isotropic frictionless compression of 50 disks: jammed, ν between random loose and hexagonal packing."""
    cfg = _tiny_config()["inertial_shear"]
    scene = s2.InertialShear.from_config(stage_params({"inertial_shear": cfg}, "inertial_shear", "rcp"))
    out = s2.measure_rcp(scene, 50, np.random.default_rng(5), cfg["compression"])
    assert 0.78 < out["nu_J"] <= out["nu_p"] < np.pi / (2 * np.sqrt(3))
    assert out["records"][-1]["p"] >= cfg["compression"]["stop"] * scene.pressure
    assert out["bulk_modulus"] > 0


def test_eq7_is_the_principal_direction_and_mohr_coulomb_its_special_case():
    mu, delta = 0.25, 0.04
    sigma = np.array([[1 + 2 * delta, -mu], [-mu, 1.0]])  # sigma_yy = 1, shear of a top wall moving along +x
    s = stress_analysis(sigma)
    assert float(s.theta_sigma) == pytest.approx(analysis.theta1_eq7(mu, delta))
    assert float(s.sin_phi_star) == pytest.approx(np.hypot(mu, delta) / (1 + delta))  # eq. 8
    assert analysis.theta1_eq7(mu, mu**2) == pytest.approx(analysis.theta1_mohr_coulomb(mu))  # Delta = tan^2 phi


def _row(I, mu, nu, z_star):
    return {"I": I, "mu": mu, "mu_err": 0.002, "nu": nu, "z_star": z_star, "z_star_err": 0.01, "delta": 0.09,
            "delta_err": 0.005, "theta_1": np.radians(143.0), "theta_1_err": 0.02, "theta_c": np.radians(145.0),
            "theta_c_err": 0.01, "mu_harmonic": mu * 1.05, "mu_harmonic_err": 0.1, "sin_phi_star": mu, "theta_1_eq7": np.radians(143.0),
            "theta_1_mc": np.radians(143.5)}


def _report(**values):
    return {"params": {k: {"value": v, "stderr": 0.001} for k, v in values.items()}, "reliable": True, "why": []}


def test_comparison_table_verdicts_and_probe_rows():
    table = pd.DataFrame([_row(1e-3, 0.115, 0.84, 3.95), _row(0.19, 0.31, 0.77, 1.0), _row(0.26, 0.4, 0.75, 0.8)])
    fits = {"mu": _report(mu0=0.105, a=0.6, alpha=0.7), "sin_phi_star": _report(mu0=0.1, a=0.5, alpha=0.5),
            "nu": _report(nu0=0.838, b=0.2, beta=0.7),
            "z_star": dict(_report(nu0=1.0, b=0.5, beta=0.4), reliable=False, why=["nu0 = 1 sits at its bound 1"])}
    rcp = {"nu_p": 0.836, "nu_p_err": 0.001}
    ref = {"kappa": 1e4, "n_c": 25, "restitution": 0.05, "status": "ok", "inertial_number": 0.01,
           "mu": 0.12, "mu_err": 0.003, "nu": 0.836, "nu_err": 0.0005, "z_star": 3.1, "z_star_err": 0.02}
    probes = [ref, dict(ref, kappa=1e5, mu=0.125), dict(ref, kappa=1e2, mu=0.2, nu=0.86),
              dict(ref, n_c=2, status="refused"), dict(ref, restitution=0.2, mu=0.16)]
    rigid = [{"inertial_number": 1e-4, "kappa": 1e5, "mu": 0.1, "mu_err": 0.003, "nu": 0.845, "nu_err": 0.001,
              "z_star": 3.7, "z_star_err": 0.02, "reference": {"kappa": 1e4, "mu": 0.1, "mu_err": 0.003, "nu": 0.845,
                                                               "nu_err": 0.001, "z_star": 3.92, "z_star_err": 0.01}}]
    out = seed004.compare_with_paper(table, fits, rcp, probes, {"kappa": 1e4, "n_c": 25, "restitution": 0.05}, rigid)
    assert list(out.columns) == ["quantity", "paper", "measured", "uncertainty", "bound", "ok", "verdict"]
    assert (out["ok"] == (out["verdict"] == "agree")).all()
    verdict = dict(zip(out["quantity"], out["ok"]))
    decided = dict(zip(out["quantity"], out["verdict"]))
    assert decided["|mu - mu_harmonic|/mu, worst I = 0.001 (eq. 15 holds)"] == "inconclusive"  # 0.05 ± 0.87
    assert decided["alpha (eq. 10 fit)"] == "miss"
    assert verdict["mu0 (eq. 10 fit)"] and not verdict["alpha (eq. 10 fit)"]  # 0.7 - 0.52 > 0.1
    assert verdict["nu0 (eq. 11 fit)"] and not verdict["nu_RCP (isotropic frictionless compression at sigma_yy)"]
    # the isostatic row takes the rigid-limit repeat's z* (3.7: a miss), not the soft run's 3.95
    assert decided["z* at the lowest I = 0.001, rigid limit (kappa = 100000 repeat; isostatic)"] == "miss"
    no_repeat = seed004.compare_with_paper(table, fits, rcp, probes, {"kappa": 1e4, "n_c": 25, "restitution": 0.05})
    assert dict(zip(no_repeat["quantity"], no_repeat["verdict"]))[
        "z* at the lowest I = 0.001, study's kappa (no rigid-limit repeat; isostatic)"] == "agree"
    assert verdict["phi = atan mu at I = 0.19 (deg; paper: I = 0.19)"]  # the row nearest the paper's I, not the last
    angles = seed004.table1(table)
    assert list(angles.loc[angles["source"] == "measured", "I"]) == [1e-3, 0.19]
    assert decided["z*_0 (eq. 11 form fitted to z*/4, times 4) [fit unreliable: nu0 = 1 sits at its bound 1]"] \
        == "unreliable"
    kappa_rows = [q for q in out["quantity"] if q.startswith("mu(kappa") and q.endswith("I = 0.01")]
    assert kappa_rows == ["mu(kappa = 100000) - mu(kappa = 10000) at I = 0.01"]  # softer and refused: not rows
    assert verdict[kappa_rows[0]]
    assert not verdict["mu(restitution = 0.2) - mu(restitution = 0.05) at I = 0.01"]  # 0.04 > 0.01
    assert verdict["mu(kappa = 100000) - mu(kappa = 10000) at I = 0.0001"]  # the rigid-limit repeat, its own reference
    assert not verdict["z_star(kappa = 100000) - z_star(kappa = 10000) at I = 0.0001"]  # 0.22 > 0.1


@pytest.fixture(scope="module")
def tiny_packing(tmp_path_factory):
    """A tiny S2 packing written by the packing rule function."""
    tmp = tmp_path_factory.mktemp("s2")
    cfg = _tiny_config()
    out = {"packing": str(tmp / "packing.h5"), "perf": str(tmp / "packing.perf.json")}
    pipeline.stages.packing({}, out, {"scene": stage_params(cfg, "inertial_shear", "packing"), "seed": 3},
                            {"scene": "inertial_shear"})
    return cfg, out["packing"], tmp


def test_packing_glues_layers_of_the_dense_packing(tiny_packing):
    from micromacro.io import runfile
    from micromacro.packing import BOTTOM, TOP, wall_gap

    cfg, path, _ = tiny_packing
    (snap,) = runfile.read_snapshots(path)
    assert snap.omega.shape[1] == 0  # no rotational degree of freedom
    assert np.sum(snap.group == BOTTOM) > 0 and np.sum(snap.group == TOP) > 0
    y = snap.x[:, 1]
    assert y[snap.group == BOTTOM].max() < y[snap.group < 0].min() + 1e-3
    assert wall_gap(snap) / 1e-3 == pytest.approx(cfg["inertial_shear"]["height"], rel=0.1)


@pytest.mark.parametrize("nc, status", [(2, "refused"), (25, "ok")])
def test_probe_records_a_refusal_as_data(tiny_packing, nc, status):
    cfg, path, tmp = tiny_packing
    out = {"probe": str(tmp / f"probe{nc}.json"), "perf": str(tmp / f"probe{nc}.perf.json")}
    stages.probe({"packing": path}, out, {"scene": stage_params(cfg, "inertial_shear", "probe")},
                                  {"kappa": "1000", "nc": str(nc), "e": "0.05"})
    record = json.loads(open(out["probe"]).read())
    assert record["status"] == status and record["n_c"] == nc
    if status == "refused":
        assert "t_c/2" in record["reason"] and record["dt_over_tc"] == pytest.approx(0.5)
    else:
        assert 0 < record["mu"] < 1 and 0.6 < record["nu"] < 0.9 and record["steps"] > 0
