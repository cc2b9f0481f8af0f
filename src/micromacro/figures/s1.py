"""Figures of scene S1 (seed 002, 2D plane shear of frictional disks), named after the paper's.

Each function reads artifacts (tables, fit reports, runs) and draws; none simulates.
"""
import json

import matplotlib.ticker
import numpy as np
import pandas as pd

from ..fits import get_law
from .style import fit_label, fit_linestyle, new_figure, note_unreliable, save

#: Table 2 of seed 002 (μ_s, μ_g, I₀) for the paper's curves drawn beside ours.
PAPER_TABLE2 = {"mu_prime": (0.2505, 0.7444, 0.3414), "mu_star": (0.2598, 0.7698, 0.3595),
                "mu_e": (0.2629, 0.7777, 0.3373)}
LABELS = {"mu_prime": r"$\mu'$ (top plate)", "mu_e": r"$\mu_e$ (bulk stress)",
          "mu_star": r"$\mu^*$ (anisotropies)"}
COLOURS = {"mu_prime": "C0", "mu_e": "C1", "mu_star": "C2"}


def fig13_mu_I(table_path, fits_path, out_path):
    """Steady μ′, μ_e and μ* against I, their μ(I) fits and the paper's table-2 curves (fig. 13)."""
    table = pd.read_csv(table_path)
    with open(fits_path) as fh:
        reports = json.load(fh)["fits"]
    mu_I = get_law("mu_I").func
    fig, axes = new_figure(1, 1, width=4.2, height=3.2)
    ax = axes[0, 0]
    i_max = max(0.2, 1.2 * table["I"].max())
    grid = np.linspace(1e-3, i_max, 200)
    for name, label in LABELS.items():
        c = COLOURS[name]
        ax.errorbar(table["I"], table[name], yerr=table.get(name + "_err"), xerr=table.get("I_err"), fmt="o",
                    color=c, label=label, capsize=2)
        rep = reports[name]
        values = [rep["params"][k]["value"] for k in ("mu_s", "mu_2", "I0")]
        ax.plot(grid, mu_I(grid, *values), fit_linestyle(rep), color=c, lw=1,
                label=fit_label(rep, "fit: $\\mu_s$={mu_s:.3f}, $\\mu_g$={mu_2:.3f}, $I_0$={I0:.3f}"))
        ax.plot(grid, mu_I(grid, *PAPER_TABLE2[name]), ":", color=c, lw=1, alpha=0.7)
    ax.plot([], [], "k:", lw=1, label="seed 002 table 2")
    ax.set_xlabel("inertial number $I$")
    ax.xaxis.set_major_locator(matplotlib.ticker.MaxNLocator(5))
    ax.set_ylabel("friction coefficient")
    ax.set_xlim(0, i_max)
    lo, hi = np.nanmin(table[list(LABELS)].to_numpy()), np.nanmax(table[list(LABELS)].to_numpy())
    ax.set_ylim(max(0.0, lo - 0.15), hi + 0.15)
    ax.legend(loc="lower right", fontsize=5.5)
    ax.set_title("S1 steady rheology (seed 002 fig. 13)", fontsize=8)
    note_unreliable(fig, reports)
    save(fig, out_path)
