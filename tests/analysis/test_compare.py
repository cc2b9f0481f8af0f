"""The verdict rule of every comparison table: each case, on numbers whose answer is known."""
import numpy as np
import pytest

from micromacro.analysis import comparison_row, comparison_table, verdict


@pytest.mark.parametrize("measured, sigma, expected", [
    (1.04, 0.02, "agree"),          # within the bound, σ = bound/2.5
    (1.04, 0.025, "agree"),         # σ exactly bound/2
    (1.04, 0.026, "inconclusive"),  # within the bound, but too noisy to say so
    (1.00, np.nan, "inconclusive"),  # σ not estimated: precision unknown
    (1.06, 0.001, "miss"),          # precise and outside
    (1.06, 0.5, "miss"),            # a noisy measurement outside does not pass by being noisy
    (np.nan, 0.01, "miss"),         # nothing measured
])
def test_verdict_cases(measured, sigma, expected):
    assert verdict(1.0, measured, sigma, 0.05) == expected


def test_unreliable_fit_and_missing_bound():
    assert verdict(1.0, 1.0, 0.0, 0.05, unreliable=True) == "unreliable"
    assert verdict(1.0, 1.0, 0.0, np.nan) == ""
    assert verdict(1.0, 1.0, 0.0, np.nan, unreliable=True) == ""


def test_row_relative_bound_and_ok_column():
    row = comparison_row("Z steady", 2.3, 2.10, 0.02, bound=0.1, relative=True)  # tolerance 0.23
    assert row["bound"] == "10 %" and row["verdict"] == "agree" and row["ok"] is True
    noisy = comparison_row("Z steady", 2.3, 2.10, 0.2, bound=0.1, relative=True)  # σ > 0.115
    assert noisy["verdict"] == "inconclusive" and noisy["ok"] is False
    unbounded = comparison_row("t_S (s)", 27.0, 23.5)
    assert unbounded["verdict"] == "" and unbounded["ok"] == "" and unbounded["bound"] == ""
    fitted = comparison_row("mu_s", 0.25, 0.25, 0.001, bound=0.1, relative=True, unreliable=True)
    assert fitted["verdict"] == "unreliable" and fitted["ok"] is False


def test_table_columns_in_order():
    table = comparison_table([comparison_row("x", 0.0, 0.001, 0.001, 0.01)])
    assert list(table.columns) == ["quantity", "paper", "measured", "uncertainty", "bound", "ok", "verdict"]
    assert table["verdict"].tolist() == ["agree"]
