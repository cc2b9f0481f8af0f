"""Seed 002 (2D plane shear of frictional disks, REFERENCE §S1): its numbers and the comparison with them.

Every number of the paper that the pipeline compares with or draws lives here; the rows of
``results/tables/s1_vs_paper.csv`` are decided by :func:`micromacro.analysis.verdict`.
"""
import numpy as np

from ..analysis import comparison_row
from ..analysis.steady import steady_mean, window_start
from ..fits.report import unreliable_note

PAPER_HEIGHT = 96.0  # H/d of seed 002's cell, the reference of the velocity scaling
#: Seed 002's table 2: (μ_s, μ_g, I₀) of μ = μ_s + (μ_g − μ_s)/(I₀/I + 1) (eq. 8).
TABLE2 = {"mu_prime": (0.2505, 0.7444, 0.3414), "mu_star": (0.2598, 0.7698, 0.3595),
          "mu_e": (0.2629, 0.7777, 0.3373)}
#: End of transmission t_T and start of stabilisation t_S (s) at V_s = 0.5 m/s, H = 96 d (§3.1).
STAGE_TIMES = {"t_T": 6.5, "t_S": 27.0}
#: Anisotropies at the start of shear and steady at V_s = 0.5 m/s (§4).
INITIAL_ANISOTROPY = {"a_c": 0.0, "a_n": 0.237, "a_t": 0.075}
STEADY_ANISOTROPY = {"a_c": 0.32, "a_n": 0.24, "a_t": 0.06}
#: Steady anisotropies at the lowest and highest I of the paper's range (fig. 13b), and that range of I.
ANISOTROPY_RANGE = {"a_c": (0.34, 0.47), "a_n": (0.23, 0.30), "a_t": (0.06, 0.09)}
I_RANGE = (0.033, 0.133)
#: Seed 002's fastest plate (m/s): its anisotropy range and table-2 curve hold for V_s ≤ 2.5 (I ≤ 0.17);
#: faster runs here only widen the I range that the μ(I) fits see.
PAPER_MAX_VELOCITY = 2.5
#: Bound on the stage times scaled to the paper's H = 96 d by (96 d/H)² (relative): the diffusive scaling
#: ignores the rough plates' boundary layers (≈ 1.5 d each), which make the gap that momentum crosses
#: uncertain by ±15 % at H = 20 d, the time by ±30 % (docs/s1.md).
STAGE_TIME_BOUND = 0.3


def mu_of_I(inertial, params):
    """μ(I) of eq. 8 with table-2 parameters ``params`` = (μ_s, μ_g, I₀)."""
    return params[0] + (params[1] - params[0]) / (params[2] / inertial + 1)


def compare_with_paper(transient, stages, steady, fits, height_d, t_from):
    """Every number of REFERENCE §S1 beside its measurement (rows of ``s1_vs_paper.csv``).

    Parameters
    ----------
    transient : dict of arrays
        Series of the V_s = 0.5 m/s transient (:func:`micromacro.scenes.plane_shear.analysis.transient_state`).
    stages : dict
        the stages detected in that run (``detect_stages``).
    steady : pandas.DataFrame
        The steady table of every velocity (rule ``steady``).
    fits : dict
        μ(I) fit reports by friction name.
    height_d : float
        H/d of the cell: the stage times are also given scaled to the paper's H = 96 d by
        (96 d/H)², the diffusive scaling of the momentum transfer (t ∝ H²/(γ̇ d²)).
    t_from : float
        Start of the steady window of the transient run (s).

    Returns
    -------
    list of dict
        :func:`micromacro.analysis.comparison_row` rows (``quantity, paper, measured, uncertainty,
        bound, ok, verdict``). Bounds: the issue's (ε̇ᵉₓₓ ± 0.05, anisotropies ± 0.05, Z and μ_e(I)
        ± 10 %), elsewhere an indicative one named in the quantity; not judged where the paper
        gives no number to bound (stage times).
    """
    s = transient
    m = lambda key: steady_mean(s, key, t_from)  # noqa: E731
    scale = (PAPER_HEIGHT / height_d) ** 2
    rows = [comparison_row("exx_rate steady", 1.0, *m("exx_rate"), bound=0.05)]
    rows += [comparison_row(f"exx_rate steady at V_s = {r['V_s']:g} (run series)", 1.0, r["exx_rate"], r["exx_rate_err"], bound=0.05)
             for _, r in steady.iterrows()]
    mean_exx = steady["exx_rate"].mean()
    rows.append(comparison_row("exx_rate steady, mean over the V_s", 1.0, mean_exx,
                     np.sqrt(np.sum(steady["exx_rate_err"] ** 2)) / len(steady), bound=0.05))
    t_S_err = stages.get("t_S_err", np.nan)
    t_T, t_S = STAGE_TIMES["t_T"], STAGE_TIMES["t_S"]
    rows += [comparison_row("t_T (s), T ends at DH_F = 1", t_T, stages["t_T"]),
             comparison_row("t_T x (96 d/H)^2 (s; one run, scatter not estimated)", t_T, stages["t_T"] * scale,
                            bound=STAGE_TIME_BOUND, relative=True),
             comparison_row("t_S (s), S starts", t_S, stages["t_S"], t_S_err),
             comparison_row("t_S x (96 d/H)^2 (s)", t_S, stages["t_S"] * scale, t_S_err * scale,
                            bound=STAGE_TIME_BOUND, relative=True),
             comparison_row("stages ordered T < A < S (1 = yes; each from its own criterion)", 1.0,
                            float(stages["ordered"]), 0.0, bound=0.0)]
    eps, eps_err = m("eps_yy")
    rows.append(comparison_row("eps_yy steady (indicative bound 50 %)", 0.05, eps, eps_err, bound=0.5, relative=True))
    rows.append(comparison_row("Z initial (indicative 10 %)", 3.6, s["Z"][0], bound=0.1, relative=True))
    rows.append(comparison_row("Z steady", 2.3, *m("Z"), bound=0.1, relative=True))
    rows.append(comparison_row("R_c^s (indicative 0.03)", 0.37, *m("R_s"), bound=0.03))
    rows.append(comparison_row("B_f^s initial (indicative 0.03)", 0.68, s["B_s"][0], bound=0.03))
    rows.append(comparison_row("B_f^s steady (indicative 0.03)", 0.73, *m("B_s"), bound=0.03))
    for key, paper in INITIAL_ANISOTROPY.items():
        rows.append(comparison_row(f"{key} initial", paper, s[key][0], bound=0.05))
    for key, paper in STEADY_ANISOTROPY.items():
        rows.append(comparison_row(f"{key} steady V_s = 0.5", paper, *m(key), bound=0.05))
    paper_range = steady[steady["V_s"] <= PAPER_MAX_VELOCITY].reset_index(drop=True)
    lo, hi = paper_range.iloc[paper_range["I"].idxmin()], paper_range.iloc[paper_range["I"].idxmax()]
    for key, (p_lo, p_hi) in ANISOTROPY_RANGE.items():
        rows.append(comparison_row(f"{key} steady at lowest I", p_lo, lo[key], lo[key + "_err"], bound=0.05))
        rows.append(comparison_row(f"{key} steady at highest I", p_hi, hi[key], hi[key + "_err"], bound=0.05))
    transient_part = s["t"] < (stages["t_S"] if np.isfinite(stages["t_S"]) else t_from)
    above = np.mean(s["mu_prime"][transient_part][1:] > s["mu_e"][transient_part][1:])
    rows.append(comparison_row("fraction of T+A snapshots with mu' > mu_e (indicative 0.5)", 1.0, float(above), bound=0.5))
    mp, mp_err = m("mu_prime")
    me, me_err = m("mu_e")
    ms, ms_err = m("mu_star")
    rows.append(comparison_row("mu'/mu_e steady (indicative 10 %)", 1.0, mp / me, np.hypot(mp_err / me, mp * me_err / me**2),
                     bound=0.1, relative=True))
    rows.append(comparison_row("mu*/mu_e steady (indicative 10 %)", 1.0, ms / me, np.hypot(ms_err / me, ms * me_err / me**2),
                     bound=0.1, relative=True))
    slow = steady.iloc[(steady["V_s"] - 0.5).abs().idxmin()]
    rows.append(comparison_row(f"bulk I at V_s = {slow['V_s']:g} (indicative 10 %)", I_RANGE[0], slow["I"], slow.get("I_err", np.nan),
                     bound=0.1, relative=True))
    for _, r in paper_range.iterrows():
        rows.append(comparison_row(f"mu_e at I = {r['I']:.4f} (V_s = {r['V_s']:g}) vs table-2 curve", mu_of_I(r["I"], TABLE2["mu_e"]),
                         r["mu_e"], r.get("mu_e_err", np.nan), bound=0.1, relative=True))
    for name, paper in TABLE2.items():
        report = fits[name]
        params = report["params"]
        for key, value in zip(("mu_s", "mu_2", "I0"), paper):
            label = {"mu_s": "mu_s", "mu_2": "mu_g", "I0": "I_0"}[key]
            rows.append(comparison_row(f"table 2 {name} {label} (indicative 10 %)" + unreliable_note(report), value,
                                       params[key]["value"], params[key].get("stderr") or np.nan, bound=0.1,
                                       relative=True, unreliable=not report["reliable"]))
    return rows


def s1_vs_paper(transient, table, fits, cfg):
    """``s1_vs_paper.csv`` from the artifacts: the transient of V_s = ``transient_velocity``, the steady
    table and its μ(I) fits; ``cfg``: the ``plane_shear`` keys of the comparison (``height``, ``coarse_grain``)."""
    import pandas as pd

    from ..io.artifact import open_h5, read_json
    from ..io.provenance import read as read_provenance

    with open_h5(transient) as h5:
        series = {k: v[()] for k, v in h5["series"].items()}
        stages = read_provenance(h5)["stats"]
    reports = read_json(fits)["fits"]
    t_from = window_start(series["t"], cfg["coarse_grain"]["steady_from"])
    return pd.DataFrame(compare_with_paper(series, stages, pd.read_csv(table), reports, cfg["height"], t_from))
