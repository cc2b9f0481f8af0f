"""Seed 001 (the split-bottom ring shear cell, frictionless spheres; REFERENCE §S3): its numbers and the S3
comparisons.

The paper reports μ_macro ≈ 0.15 in the band (fig. 3), σ_D ≳ |τ| (figs. 3–4), the anisotropy's stretched-
exponential lower bound with α ≈ 0.5 (eq. 6, fig. 5) and a band whose centre at the surface follows the
Fenistein–van Hecke law R_c = R_s[1 − (H/R_s)^{5/2}]. Bounds (fixed before the data, issue 15): μ_macro ± 0.02,
α ± 0.15, R_c within 10 % of R_s − R_c(law) of the law, σ_D/|τ| within 0.1 of 1 (the paper's "≳": a ratio
below 0.9 or above 1.1 is a miss).
"""
import numpy as np

from ..analysis import comparison_row, comparison_table

MU_MACRO = 0.15
ALPHA = 0.5
#: The comparison's bounds (module docstring).
BOUNDS = {"mu_macro": 0.02, "alpha": 0.15, "sigmaD_over_tau": 0.1, "Rc_fraction": 0.1}
#: The checks' bounds, fixed with them: the torques on the still and the moving parts balance to 2 % of the
#: still one's, the coarse-grained torque through r = R_s (a narrow kernel at the slit) matches it to 5 %, the
#: walls carry the free grains' weight to 1 %; over the window R_c moves by less than the comparison's bound
#: (1.3 mm at the default H), W by less than 10 % and the torque by less than 5 %.
CHECKS = {"torque_balance": 0.02, "torque_cg": 0.05, "load": 0.01, "W_drift": 0.1, "torque_drift": 0.05}


def s3_vs_paper(table, cfg=None):
    """``s3_vs_paper.csv``: the main run's μ_macro, σ_D/|τ|, α (the envelope fit, eq. 6) and surface R_c
    against the 5/2 law of its own H (bound 10 % of R_s − R_c(law)); the surface W against the paper scale's
    own run is not judged until that run exists (no bound)."""
    import pandas as pd

    from ..scenes.split_bottom import MAIN

    frame = pd.read_csv(table)
    row = frame[frame["run"] == MAIN].iloc[0]
    rc_bound = BOUNDS["Rc_fraction"] * (row["slit_radius"] - row["Rc_law"])
    rows = [
        comparison_row("mu_macro in the band (fig. 3)", MU_MACRO, row["mu_macro"], row["mu_macro_err"],
                       BOUNDS["mu_macro"]),
        comparison_row("sigma_D/|tau| in the band (figs. 3-4)", 1.0, row["sigmaD_over_tau"],
                       row["sigmaD_over_tau_err"], BOUNDS["sigmaD_over_tau"]),
        comparison_row("alpha, lower bound of s_D(l_gamma) (eq. 6, fig. 5)", ALPHA, row["alpha"], row["alpha_err"],
                       BOUNDS["alpha"], unreliable=not bool(row["alpha_reliable"])),
        comparison_row("R_c at the surface (m) vs R_s[1 - (H/R_s)^(5/2)]", row["Rc_law"], row["Rc"], row["Rc_err"],
                       rc_bound),
        comparison_row("W at the surface (m), paper scale's own run (not run here)", np.nan, row["W"], row["W_err"]),
    ]
    return comparison_table(rows)


def s3_checks(table, cfg=None):
    """``s3_checks.csv``: every run's balances and steadiness against :data:`CHECKS` (expected 0 each, the
    verdict of :func:`micromacro.analysis.compare.verdict`): the still and moving torques' sum over the still
    one, the coarse-grained torque through r = R_s over the still one minus 1, the walls' load over the weight
    minus 1, and the changes of R_c (bound: the R_c comparison's), W and the still torque across the window."""
    import pandas as pd

    frame = pd.read_csv(table)
    rows = []
    for _, r in frame.iterrows():
        still = r["torque_still"]
        checks = [
            ("torque: (still + moving)/still", r["torque_sum"] / still, r["torque_sum_err"] / abs(still),
             CHECKS["torque_balance"]),
            ("torque through r = R_s of the coarse-grained stress / still - 1", r["torque_cg"] / still - 1.0,
             np.hypot(r["torque_cg_err"] / still, r["torque_cg"] * r["torque_still_err"] / still**2),
             CHECKS["torque_cg"]),
            ("load on the walls / weight - 1", r["load"] - 1.0, r["load_err"], CHECKS["load"]),
            ("R_c change across the window (m)", r["Rc_drift"], r["Rc_drift_err"],
             BOUNDS["Rc_fraction"] * (r["slit_radius"] - r["Rc_law"])),
            ("W change across the window / W", r["W_drift"] / r["W"], r["W_drift_err"] / r["W"], CHECKS["W_drift"]),
            ("still torque change across the window / torque", r["torque_still_drift"] / still,
             r["torque_still_drift_err"] / abs(still), CHECKS["torque_drift"]),
        ]
        for quantity, value, err, bound in checks:
            rows.append({"run": r["run"], **comparison_row(quantity, 0.0, value, err, bound)})
    return pd.DataFrame(rows)
