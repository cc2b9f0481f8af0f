"""Figures of the rheometer: μ(I, p*) and φ(I, p*) of each material with their fits (seed 000 eqs. 6–9), the
other scenes' steady points on the rheometer's curves, and the cost of its precision. They read artifacts
only (the steady table, the fits, the scenes' steady tables, the runs' perf records)."""
from pathlib import Path

import numpy as np
import pandas as pd

from matplotlib.ticker import NullFormatter

from ..fits.models import get_law
from ..io.artifact import read_json
from ..papers.seed000 import LAWS as PAPER_LAWS
from ..papers.seed000 import SCENE_COLUMNS, error_of, grid_levels, nearest_level, paper_spheres, scene_state
from ..scenes.rheometer.analysis import grid_rows, without_probes
from .style import fit_label, fit_linestyle, new_figure, note_unreliable, save

TITLES = {"inertial_shear": "S2's frictionless disks", "plane_shear": "S1's frictional disks",
          "split_bottom": r"S3's spheres, $\mu_p$ = 0"}


def _grid_rows(table, material):
    return grid_rows(table, material).groupby("pstar_nominal")


def _values(report):
    return {name: p["value"] for name, p in report["params"].items()}


def _i_grid(table):
    return np.geomspace(table["I"].min() / 1.5, table["I"].max() * 1.5, 200)


def _colour(k):
    return f"C{k}"


def _panels(axes, table, reports, materials):
    """Per material, its panel of the row ``axes``: (axis, material, its fit reports, an I grid spanning its
    points, its levels as (k, (p*, rows)))."""
    for col, material in enumerate(materials):
        grid = _i_grid(table[table["material"] == material])
        yield axes[col], material, reports[material], grid, list(enumerate(_grid_rows(table, material)))


def _label(ax, material, ylabel, legend):
    """A material's panel: log I axis, its y label, its title and its legend at ``legend``."""
    _log_i(ax)
    ax.set_ylabel(ylabel)
    ax.set_title(TITLES.get(material, material), fontsize=8)
    ax.legend(fontsize=5, loc=legend)


def _points(ax, rows, column, k, pstar):
    """One p* level's ``column`` against I with its errors, in the level's colour."""
    ax.errorbar(rows["I"], rows[column], yerr=rows[column + "_err"], fmt="o", color=_colour(k), capsize=2, ms=3,
                label=f"$p^*$ = {pstar:g}")


def _log_i(ax):
    """Log I axis, major labels only (a narrow range would crowd the minor ones)."""
    ax.set_xscale("log")
    ax.xaxis.set_minor_formatter(NullFormatter())
    ax.set_xlabel("inertial number $I$")


def _read(table, fits):
    """The steady table and the fit reports by material."""
    return pd.read_csv(table), read_json(fits)["materials"]


def mu_I(table, fits, out, cfg=None):
    """μ against I for every p* level of each material with the μ(I) fit of each level (eq. 6), and the
    collapse μ/(1 − (p*/p*₀)^½) against I with the joint fit of eq. 7 (where the grid has two levels); on the
    collapse of seed 000's spheres (:func:`micromacro.papers.seed000.paper_spheres`), seed 000's own μ(I)."""
    table, reports = _read(table, fits)
    spheres = paper_spheres(cfg) if cfg else None
    materials = list(reports)
    fig, axes = new_figure(2, len(materials), width=3.4, height=3.4)
    unreliable = {}
    for col, material in enumerate(materials):
        ax, collapse = axes[0, col], axes[1, col]
        rep = reports[material]
        grid = _i_grid(table[table["material"] == material])
        for k, (pstar, rows) in enumerate(_grid_rows(table, material)):
            level = rep["levels"][f"{pstar:g}"]["mu_I"]
            _points(ax, rows, "mu", k, pstar)
            ax.plot(grid, get_law("mu_I").func(grid, **_values(level)), fit_linestyle(level), color=_colour(k), lw=1,
                    label=fit_label(level, r"{mu_s:.3f} + ({mu_2:.2f} − {mu_s:.3f})/(1 + {I0:.3f}/I)"))
            unreliable[f"{material} p*={pstar:g} mu_I"] = level
            if "mu_I_soft" in rep:
                soft = rep["mu_I_soft"]
                scale = 1.0 - np.sqrt(rows["pstar"] / _values(soft)["pstar0"])
                collapse.errorbar(rows["I"], rows["mu"] / scale, yerr=rows["mu_err"] / scale, fmt="o", color=_colour(k),
                                  capsize=2, ms=3, label=f"$p^*$ = {pstar:g}")
        if "mu_I_soft" in rep:
            soft = _values(rep["mu_I_soft"])
            collapse.plot(grid, get_law("mu_I").func(grid, soft["mu_s"], soft["mu_2"], soft["I0"]),
                          fit_linestyle(rep["mu_I_soft"]), color="k", lw=1,
                          label=fit_label(rep["mu_I_soft"], r"eq. 7: $p^*_0$ = {pstar0:.3g}"))
            unreliable[f"{material} mu_I_soft"] = rep["mu_I_soft"]
            if material == spheres:
                collapse.plot(grid, get_law("mu_I").func(grid, **PAPER_LAWS["mu_I"]), ":", color="0.4", lw=1,
                              label="seed 000: {mu_s:.2f} + ({mu_2:.2f} − {mu_s:.2f})/(1 + {I0:.2f}/I)".format(
                                  **PAPER_LAWS["mu_I"]))
        else:
            collapse.text(0.5, 0.5, "one p* level: no softness fit", transform=collapse.transAxes, ha="center")
            collapse.set_axis_off()
        for a in (ax, collapse) if "mu_I_soft" in rep else (ax,):
            _log_i(a)
            a.legend(fontsize=5, loc="upper left")
        ax.set_ylabel(r"$\mu = -\sigma_{xy}/\sigma_{yy}$")
        collapse.set_ylabel(r"$\mu / [1 - (p^*/p^*_0)^{1/2}]$")
        ax.set_title(TITLES.get(material, material), fontsize=8)
    note_unreliable(fig, unreliable)
    save(fig, out)


def phi_I(table, fits, out):
    """φ against I for every p* level of each material with the multiplicative (eq. 9, solid) and additive
    (eq. 8, dotted) forms fitted over the grid."""
    table, reports = _read(table, fits)
    materials = list(reports)
    fig, axes = new_figure(1, len(materials), width=3.4, height=2.9)
    unreliable = {}
    for ax, material, rep, grid, levels in _panels(axes[0], table, reports, materials):
        for k, (pstar, rows) in levels:
            _points(ax, rows, "phi", k, pstar)
            for law, style in (("phi_mult", "-"), ("phi_add", ":")):
                if law in rep:
                    p = np.full_like(grid, rows["pstar"].mean())
                    ax.plot(grid, get_law(law).func(grid, p, **_values(rep[law])), style, color=_colour(k), lw=1)
        for law, text in (("phi_mult", r"eq. 9 (—): $\varphi_c$ = {phi_c:.4f}, $I_\varphi$ = {I_phi:.2f}, $p_\varphi$ = {p_phi:.3g}"),
                          ("phi_add", r"eq. 8 (···): $\varphi_c$ = {phi_c:.4f}, $I_\varphi$ = {I_phi:.2f}, $p_\varphi$ = {p_phi:.3g}")):
            if law in rep:
                ax.plot([], [], "k" + ("-" if law == "phi_mult" else ":"), lw=1, label=fit_label(rep[law], text))
                unreliable[f"{material} {law}"] = rep[law]
        _label(ax, material, r"solid fraction $\varphi$", "lower left")
    note_unreliable(fig, unreliable)
    save(fig, out)


#: The scenes' points in the consistency figure.
SCENE_LABELS = {"plane_shear": "S1 bulk (plates)", "inertial_shear": "S2 bulk (walls)",
                "split_bottom": r"S3 band: $\mu_{macro}$ at its median $I$"}


def consistency(table, fits, scenes, out, cfg=None):
    """For each material, the rheometer's points on its p* level nearest the scene's own (S1, S2: 1/κ; S3: the
    band's median cell) with the steady points of the scene whose grains they are: μ (and φ, and Δ for S2)
    against I, walls, plates and a banded flow against none."""
    table = pd.read_csv(table)
    names = [Path(p).parent.name for p in scenes]
    quantities = sorted({q for n in names for q in SCENE_COLUMNS[n]}, key=["mu", "phi", "delta"].index)
    fig, axes = new_figure(len(quantities), len(names), width=3.3, height=2.4)
    labels = {"mu": r"$\mu$", "phi": r"$\varphi$", "delta": r"$\Delta = (\sigma_{xx}-\sigma_{yy})/2\sigma_{yy}$"}
    for col, (name, path) in enumerate(zip(names, scenes)):
        scene = pd.read_csv(path)
        inertial, pstar = scene_state(name, scene, cfg)
        level = nearest_level(grid_levels(table, name), float(np.median(pstar)))
        for row, quantity in enumerate(quantities):
            ax = axes[row, col]
            column = SCENE_COLUMNS[name].get(quantity)
            if column is None:
                ax.set_visible(False)
                continue
            ax.errorbar(level["I"], level[quantity], yerr=level[quantity + "_err"], fmt="o-", color="C0", capsize=2,
                        ms=3, lw=0.8, label=f"rheometer, $p^*$ = {level['pstar_nominal'].iloc[0]:g}")
            ax.errorbar(inertial, scene[column], yerr=error_of(scene, column), fmt="s", color="C3", capsize=2, ms=3,
                        mfc="none", label=SCENE_LABELS[name] + (f", $p^*$ ≈ {np.median(pstar):.2g}"
                                                                if np.all(np.isfinite(pstar)) else ""))
            _log_i(ax)
            ax.set_ylabel(labels[quantity])
            ax.legend(fontsize=5)
            if row == 0:
                ax.set_title(TITLES.get(name, name), fontsize=8)
    save(fig, out)


def fabric(table, fits, out):
    """The contact fabric's deviator F_dev = sqrt(3/2 F':F') of the 3D materials against I for each p* level, with
    seed 003's table-3 form per level (dotted) and its form with eq. 19's F⁰(p*) over the grid (solid; dashed
    where unreliable)."""
    table, reports = _read(table, fits)
    materials = [m for m in reports if "fdev_I_p" in reports[m] or any("fdev_I" in lv for lv in reports[m]["levels"].values())]
    fig, axes = new_figure(1, max(1, len(materials)), width=3.4, height=2.9)
    unreliable = {}
    for ax, material, rep, grid, levels in _panels(axes[0], table, reports, materials):
        for k, (pstar, rows) in levels:
            _points(ax, rows, "F_dev", k, pstar)
            level = rep["levels"][f"{pstar:g}"].get("fdev_I")
            if level:
                ax.plot(grid, get_law("fdev_I").func(grid, **_values(level)), ":", color=_colour(k), lw=0.8)
                unreliable[f"{material} p*={pstar:g} fdev_I"] = level
            if "fdev_I_p" in rep:
                ax.plot(grid, get_law("fdev_I_p").func(grid, np.full_like(grid, rows["pstar"].mean()),
                                                       **_values(rep["fdev_I_p"])),
                        fit_linestyle(rep["fdev_I_p"]), color=_colour(k), lw=1)
        if "fdev_I_p" in rep:
            ax.plot([], [], "k-", lw=1, label=fit_label(rep["fdev_I_p"], r"eqs. 19+23: $\beta$ = {beta:.2f}, "
                                                        r"$F^{{(2)}}$ = {F2:.3f}, $I_{{F0}}$ = {I_F0:.3g}"))
            unreliable[f"{material} fdev_I_p"] = rep["fdev_I_p"]
        _label(ax, material, r"$F_{dev}$ of the contact normals", "best")
    note_unreliable(fig, unreliable)
    save(fig, out)


def cost_accuracy(table, cost, perf, out):
    """Speed against accuracy. (a) μ's relative error against CPU seconds along the runs at I ≈ 0.01 and 0.1
    as their steady window grows, and over box size (the box-size probes); (b) the relative error every grid
    run reached against its CPU seconds, with the precision targets; (c) the CPU seconds of each run against I
    (a run stops once its target is reached, or at its cap)."""
    from ..scenes.rheometer import run_name

    table = pd.read_csv(table)
    records = read_json(cost)["records"]
    grid = without_probes(table).copy()
    seconds = {}
    for path in perf:
        record = read_json(path)
        seconds[Path(path).name.removesuffix(".perf.json")] = record.get("cpu_time_s", record["wall_time_s"])
    grid["seconds"] = [seconds.get(run_name(r.material, r.pstar_nominal, r.I_nominal), np.nan) for r in grid.itertuples()]
    for r in records:  # CPU seconds up to each point: its share of the run's measured CPU time
        for p in r["points"]:
            p["cpu_s"] = p["cost_share"] * seconds.get(r["run"], np.nan)
    fig, axes = new_figure(1, 3, width=3.2, height=2.8)
    ax = axes[0, 0]
    sizes = [r for r in records if r["kind"] == "size"]
    for k, r in enumerate(r for r in records if r["kind"] == "window"):
        pts = r["points"]
        ax.plot([p["cpu_s"] for p in pts], [p["mu_err"] / p["mu"] for p in pts], "o-", color=_colour(k), ms=3, lw=0.8,
                label=f"window, I = {r['params']['inertial']:g}, N = {r['grains']}")
    if sizes:
        ax.plot([r["points"][0]["cpu_s"] for r in sizes], [r["points"][0]["mu_err"] / r["points"][0]["mu"] for r in sizes],
                "s", color="k", mfc="none", label=f"box size, I = {sizes[0]['params']['inertial']:g}")
        for r in sizes:
            ax.annotate(f"N={r['grains']}", (r["points"][0]["cpu_s"], r["points"][0]["mu_err"] / r["points"][0]["mu"]),
                        fontsize=5, xytext=(3, 3), textcoords="offset points")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("CPU s")
    ax.set_ylabel(r"$\sigma_\mu / \mu$")
    ax.legend(fontsize=5)
    markers = {"inertial_shear": "o", "plane_shear": "s", "split_bottom": "^"}
    for k, (pstar, rows) in enumerate(grid.groupby("pstar_nominal")):
        for material, sub in rows.groupby("material"):
            sc = axes[0, 1].scatter(sub["seconds"], sub["mu_err"] / sub["mu"], c=np.log10(sub["I"]), cmap="viridis",
                                    vmin=-2.6, vmax=-0.5, marker=markers.get(material, "o"), edgecolors=_colour(k),
                                    s=18)
            axes[0, 2].plot(sub["I"], sub["seconds"], markers.get(material, "o") + "-", color=_colour(k), ms=3, lw=0.8,
                            label=f"{material}, $p^*$ = {pstar:g}")
    for target in sorted(set(grid["target"])):
        axes[0, 1].axhline(target, color="0.5", lw=0.8, ls="--")
    fig.colorbar(sc, ax=axes[0, 1], label=r"$\log_{10} I$")
    axes[0, 1].set_xscale("log")
    axes[0, 1].set_yscale("log")
    axes[0, 1].set_xlabel("CPU s per run")
    axes[0, 1].set_ylabel(r"$\sigma_\mu / \mu$ reached")
    _log_i(axes[0, 2])
    axes[0, 2].set_yscale("log")
    axes[0, 2].set_ylabel("CPU s per run")
    axes[0, 2].legend(fontsize=5)
    save(fig, out)
