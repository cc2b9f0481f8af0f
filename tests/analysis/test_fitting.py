"""Fits of a steady table: errors are weights only when every one is usable; labels name the scaling."""
import numpy as np
import pandas as pd

from micromacro.analysis.fitting import Fit, fit_table, usable_yerr


def test_errors_are_used_only_when_all_are_finite_and_positive():
    assert usable_yerr(None) is None
    assert usable_yerr(np.array([0.1, np.nan])) is None and usable_yerr(np.array([0.1, 0.0])) is None
    assert np.array_equal(usable_yerr(np.array([0.1, 0.2])), [0.1, 0.2])


def test_fit_table_labels_and_weights():
    I = np.array([1e-3, 1e-2, 3e-2, 0.1, 0.2, 0.3])
    mu = 0.1 + 0.5 * I**0.5
    table = pd.DataFrame({"I": I, "mu": mu, "mu_err": np.full(6, 1e-3), "nu": 0.84 - 0.2 * I, "nu_err": 0.0})
    reports = fit_table(table, (Fit("mu", "mu_power"), Fit("nu", "nu_power", 4)))
    assert reports["mu"]["datasets"][0]["y"]["column"] == "mu" and reports["mu"]["weights"] == "1/yerr"
    assert reports["nu"]["datasets"][0]["y"]["column"] == "nu/4" and reports["nu"]["weights"].startswith("none")
    assert abs(reports["mu"]["params"]["mu0"]["value"] - 0.1) < 1e-3
