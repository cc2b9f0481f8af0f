"""S1 analyses on cases with a known answer: layers, DH_F, stage detection, plate friction, the
comparison table's verdicts, cost variants."""
import numpy as np
import pandas as pd
import pytest

from micromacro.io.snapshot import Snapshot
from micromacro.papers import seed002
from micromacro.scenes.plane_shear import analysis as ps
from micromacro.scenes.plane_shear import scene


def _column(vx_of_y, height=10, d=1.0):
    """Free grains one per layer centre between bonded plate disks at y = 0 and y = height."""
    y = np.arange(height) + 1.0
    x = np.column_stack([np.zeros(height), y])
    plates = np.array([[0.0, 0.5], [0.0, height + 1.5]])
    pos = np.vstack([x, plates])
    v = np.zeros_like(pos)
    v[:height, 0] = vx_of_y(y)
    n = len(pos)
    return Snapshot(t=0.0, x=pos, v=v, omega=np.zeros((n, 1)), radius=np.full(n, d / 2), mass=np.ones(n),
                    group=np.array([-1] * height + [0, 1], np.int32), contacts=None, box_lo=np.array([-5.0, -1.0]),
                    box_hi=np.array([5.0, 20.0]), periodic=np.array([True, False]))


def test_layers_and_flowing_fraction_of_a_known_profile():
    """Vₓ = V (y − 5)/5 above y = 5, zero below: half the layers (those above 5.05, 1 % of V) flow."""
    snap = _column(lambda y: np.clip((y - 5.0) / 5.0, 0.0, None))
    edges = ps.layer_edges(snap, 1.0)
    assert np.allclose(np.diff(edges), 1.0) and len(edges) == 11
    layers = ps.layer_means(snap, edges, snap.v[:, 0])
    assert np.allclose(layers, np.clip((np.arange(10) + 1.0 - 5.0) / 5.0, 0.0, None))
    assert ps.flowing_fraction(layers, 1.0) == pytest.approx(0.5)
    assert ps.flowing_fraction(np.full(4, 0.011), 1.0) == 1.0 and ps.flowing_fraction(np.full(4, 0.009), 1.0) == 0.0
    assert ps.flowing_fraction(np.array([np.nan, 1.0]), 1.0) == 0.5


def test_layer_drift_is_the_mean_displacement_over_the_interval():
    """Grains of the upper half move +0.3 across the periodic seam in 0.5 s (0.6/s); vibrations do not count."""
    before = _column(lambda y: np.zeros_like(y))
    upper = (before.group < 0) & (before.x[:, 1] > 5.0)
    before.x[upper, 0] = 4.9
    after_x = before.x.copy()
    after_x[upper, 0] = 4.9 + 0.3 - 10.0  # crossed the seam at x = 5 (width 10): wrapped to -4.8
    after = Snapshot(**{**before.__dict__, "t": 0.5, "x": after_x, "v": np.full_like(before.v, 7.0)})
    edges = ps.layer_edges(before, 1.0)
    drift = ps.layer_drift(before, after, edges, 10.0)
    assert np.allclose(drift, np.where(edges[:-1] > 5.0, 0.6, 0.0))  # layer k holds the grain at y = k + 1


def test_stage_detection_on_a_synthetic_history():
    """DH_F reaches 1 at t = 2; ε̇ = 1 − exp(−(t/τ)^β) with noise: S from τ (ln 20)^(1/β), whatever t_T is."""
    t = np.linspace(0, 30, 601)
    tau, beta = 4.0, 0.8
    exx = 1 - np.exp(-((t / tau) ** beta)) + np.random.default_rng(0).normal(0, 0.03, t.size)
    t_S = tau * np.log(20.0) ** (1 / beta)
    stages = ps.detect_stages(t, np.minimum(t / 2.0, 1.0), exx)
    assert stages["t_T"] == pytest.approx(2.0, abs=0.05)
    assert stages["t_S"] == pytest.approx(t_S, rel=0.1) and 0 < stages["t_S_err"] < 0.1 * t_S
    assert abs(stages["t_S"] - t_S) < 3 * stages["t_S_err"]
    assert stages["ordered"] and stages["plateau"] == pytest.approx(1.0, abs=0.01)
    assert stages["beta"] == pytest.approx(beta, abs=0.1)
    # the flow reaching the bottom only after the rate has settled: the same t_S, and the order fails
    late = ps.detect_stages(t, np.where(t >= 25.0, 1.0, 0.5), exx)
    assert late["t_T"] == pytest.approx(25.0, abs=0.05) and late["t_S"] == stages["t_S"] and not late["ordered"]


def test_stage_detection_reports_missing_stages():
    t = np.linspace(0, 1, 100)
    stages = ps.detect_stages(t, np.full(100, 0.5), t)
    assert np.isnan(stages["t_T"]) and not stages["ordered"]


def test_plate_friction_averages_between_snapshots():
    series = {"t": np.arange(1.0, 11.0), "sigma_n": np.full(10, 2.0), "sigma_t": np.arange(1.0, 11.0)}
    out = ps.plate_friction(series, np.array([1.0, 5.0, 10.0]))
    assert np.allclose(out["sigma_t"], [1.0, 3.5, 8.0])  # samples (1), (2..5), (6..10)
    assert np.allclose(out["mu_prime"], out["sigma_t"] / 2.0)


def test_compare_with_paper_covers_the_reference_numbers():
    n = 40
    t = np.linspace(0, 2, n)
    series = {"t": t, "exx_rate": np.full(n, 1.0), "eps_yy": np.full(n, 0.05), "Z": np.full(n, 2.3),
              "R_s": np.full(n, 0.37), "B_s": np.full(n, 0.73), "a_c": np.full(n, 0.32), "a_n": np.full(n, 0.24),
              "a_t": np.full(n, 0.06), "mu_prime": np.full(n, 0.3), "mu_e": np.full(n, 0.3), "mu_star": np.full(n, 0.3)}
    stages = {"t_T": 0.4, "t_S": 1.4, "ordered": True}
    law = lambda i, p: p[0] + (p[1] - p[0]) / (p[2] / i + 1)  # noqa: E731
    I = np.array([0.033, 0.07, 0.13])
    steady = pd.DataFrame({"V_s": [0.5, 1.0, 2.0], "I": I, "mu_e": law(I, seed002.TABLE2["mu_e"]),
                           "a_c": [0.34, 0.4, 0.47], "a_n": [0.23, 0.26, 0.3], "a_t": [0.06, 0.07, 0.09],
                           "exx_rate": [0.97, 1.0, 1.03]})
    for key in ("a_c", "a_n", "a_t", "I", "mu_e", "exx_rate"):
        steady[key + "_err"] = 0.0
    # a run faster than the paper's fastest widens the fits' I range but is not held to the paper's ranges
    steady = pd.concat([steady, pd.DataFrame([dict(steady.iloc[-1], V_s=6.0, I=0.4, a_c=0.9, mu_e=0.9)])],
                       ignore_index=True)
    fits = {name: {"params": {k: {"value": v, "stderr": None} for k, v in zip(("mu_s", "mu_2", "I0"), p)},
                   "reliable": True, "why": []}
            for name, p in seed002.TABLE2.items()}
    rows = pd.DataFrame(seed002.compare_with_paper(series, stages, steady, fits, 24.0, 1.0))
    assert list(rows.columns) == ["quantity", "paper", "measured", "uncertainty", "bound", "ok", "verdict"]
    decided = rows[rows["verdict"] != ""].groupby("verdict")["quantity"].apply(list).to_dict()
    # constant series: the initial values are the steady ones, and mu' never exceeds mu_e
    assert decided["miss"] == ["Z initial (indicative 10 %)", "B_f^s initial (indicative 0.03)", "a_c initial",
                               "fraction of T+A snapshots with mu' > mu_e (indicative 0.5)"]
    # within their bounds, but a single run, a single snapshot or a fit without standard errors has no uncertainty
    assert decided["inconclusive"] == ["t_T x (96 d/H)^2 (s; one run, scatter not estimated)",
                                       "t_S x (96 d/H)^2 (s)", "a_n initial", "a_t initial"] + [
        q for q in rows["quantity"] if q.startswith("table 2")]
    scaled = rows.set_index("quantity").loc["t_T x (96 d/H)^2 (s; one run, scatter not estimated)", "measured"]
    assert scaled == pytest.approx(0.4 * 16)
    disordered = pd.DataFrame(seed002.compare_with_paper(series, dict(stages, t_S_err=0.01, ordered=False), steady, fits,
                                                    24.0, 1.0)).set_index("quantity")["verdict"]
    assert disordered["stages ordered T < A < S (1 = yes; each from its own criterion)"] == "miss"
    assert disordered["t_S x (96 d/H)^2 (s)"] == "agree"  # 22.4 ± 0.16 against 27 ± 8.1
    # one equivalent-shear-rate row per velocity, and their mean
    exx = rows[rows["quantity"].str.startswith("exx_rate steady at V_s")]
    assert list(exx["measured"]) == [0.97, 1.0, 1.03, 1.03]
    assert rows.set_index("quantity").loc["a_c steady at highest I", "measured"] == 0.47
    assert not rows["quantity"].str.contains("V_s = 6\\)").any()  # no table-2 curve row beyond the paper's range
    assert rows.set_index("quantity").loc["exx_rate steady, mean over the V_s", "measured"] == pytest.approx(1.0075)
    assert (rows["quantity"].str.startswith("table 2")).sum() == 9
    # the same numbers from an unreliable fit fail, and the row says why
    fits["mu_e"] = dict(fits["mu_e"], reliable=False, why=["5 points for 3 free parameters"])
    rows = pd.DataFrame(seed002.compare_with_paper(series, stages, steady, fits, 24.0, 1.0))
    table2 = rows[rows["quantity"].str.startswith("table 2 mu_e")]
    assert len(table2) == 3 and not table2["ok"].any() and (table2["verdict"] == "unreliable").all()
    assert table2["quantity"].str.contains("fit unreliable: 5 points").all()


def test_variant_config_applies_overrides_only():
    cfg = {"height": 20, "width": 40, "duration": 2.5, "min_strain": 40, "contact": {"kappa": 1e4},
           "integration": {"n_c": 50}}
    out = scene.variant_config(cfg, {"height": 12, "kappa": 1e3})
    assert out["min_strain"] == 0 and cfg["min_strain"] == 40
    assert out["height"] == 12 and out["width"] == 40 and out["contact"]["kappa"] == 1e3
    assert out["integration"]["n_c"] == 50 and cfg["height"] == 20 and cfg["contact"]["kappa"] == 1e4


def test_slow_plates_run_to_the_minimum_strain():
    cell = scene.PlaneShear.from_config({"grains": {"diameter": 1e-3, "polydispersity": 0.2, "density": 2210.0},
                                      "contact": {"kappa": 1e4, "kt_ratio": 0.5, "mu": 0.4, "restitution": 0.1},
                                      "integration": {"n_c": 50, "skin": 0.2, "max_overlap": 0.1}, "width": 40,
                                      "height": 20, "solid_fraction": 0.84, "pressure": 50.0})
    # plate 0.5 * 20/96 m/s across H = 20 mm: strain 40 takes 7.68 s; at 2.5 m/s strain 40 needs only 1.54 s
    assert cell.run_duration(0.5, 2.5, 40) == pytest.approx(40 * 0.02 / (0.5 * 20 / 96))
    assert cell.run_duration(2.5, 2.5, 40) == 2.5 and cell.run_duration(0.5, 2.5, 0) == 2.5
