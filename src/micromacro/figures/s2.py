"""Figures of scene S2 (seed 004, inertial shear of frictionless disks), named after the paper's.

Each function reads artifacts (the steady table, fit reports, the polar and
extrapolation records, the RCP record, probe records, fields and runs) and draws;
none simulates or fits. The paper's numbers (:mod:`micromacro.papers.seed004`)
are drawn as comparison only: dotted curves or open symbols.
"""

import matplotlib.ticker
import numpy as np
import pandas as pd

from ..fits import get_law
from ..io.artifact import open_h5, read_json
from ..papers import seed004
from .style import fit_label, fit_linestyle, new_figure, note_unreliable, save

PAPER_STYLE = dict(color="0.45", ls=":", lw=1)


def _title(fig, text):
    """Suptitle ``text`` above panels laid out tightly beneath it (:func:`save` skips the layout of a figure
    with texts)."""
    fig.suptitle(text, fontsize=8)
    fig.tight_layout(rect=(0, 0, 1, 0.93))


def _read_fits(path):
    return read_json(path)["fits"]


def _values(report):
    return {name: p["value"] for name, p in report["params"].items()}


def _i_grid(table):
    return np.logspace(np.log10(table["I"].min() / 3), np.log10(max(0.3, table["I"].max() * 1.3)), 200)


def _log_i(ax):
    ax.set_xscale("log")
    ax.set_xlabel("inertial number $I$")


def fig02_velocity(fields, table, out):
    """Time-averaged vₓ(y)/v_wall across the gap at the smallest and largest I (fig. 2); homogeneity check.

    The dashed line is the homogeneous profile; the legend gives the bulk
    shear rate relative to the nominal v_wall/H.
    """
    from ..cg import fields_from_h5

    table = pd.read_csv(table).sort_values("I_nominal")
    fig, axes = new_figure(1, 1, width=3.6, height=3.2)
    ax = axes[0, 0]
    chosen = {table["I_nominal"].iloc[0], table["I_nominal"].iloc[-1]}
    for path in fields:
        with open_h5(path) as h5:
            profile = fields_from_h5(h5["profile"])
        y, vx = profile.grid["y"], profile.data["velocity"][:, 0]
        v_wall, h = vx[-1], y[-1] - y[0]
        row = table.iloc[np.argmin(np.abs(np.log(table["I_nominal"]) - np.log(_nominal(path))))]
        if row["I_nominal"] not in chosen:
            continue
        ratio = row["gamma_dot"] * h / v_wall
        ax.plot(vx / v_wall, (y - y[0]) / h, "-", lw=1.2,
                label=f"$I$ = {row['I']:.3g}: bulk $\\dot\\gamma H/v_x$ = {ratio:.2f}")
    ax.plot([0, 1], [0, 1], "k--", lw=0.8, label="homogeneous")
    ax.set_xlabel("$v_x / v_{wall}$")
    ax.set_ylabel("$y / H$")
    ax.set_xlim(-0.05, 1.05)
    ax.set_ylim(0, 1)
    ax.legend(fontsize=6, loc="upper left")
    ax.set_title("S2 velocity profiles (seed 004 fig. 2)", fontsize=8)
    save(fig, out)


def _nominal(path):
    """Nominal I of a fields or run file named ``.../I<value>.h5``."""
    return float(str(path).rsplit("/I", 1)[1][:-3])


def fig03_delta(table, angles, out):
    """Normal-stress difference Δ against I (fig. 3) and θ₁ measured, by eq. 7 and by Mohr–Coulomb (table 1)."""
    table = pd.read_csv(table)
    angles = pd.read_csv(angles)
    fig, axes = new_figure(1, 2, width=3.4, height=2.9)
    ax = axes[0, 0]
    ax.errorbar(table["I"], table["delta"], yerr=table["delta_err"], fmt="o", color="C3", capsize=2,
                label="this study")
    paper = angles[angles["source"] == "seed 004"]
    ax.plot(paper["I"], paper["delta"], "s", mfc="none", color="0.4", label="seed 004 (table 1)")
    ax.axhline(0, color="k", lw=0.5)
    _log_i(ax)
    ax.set_ylabel(r"$\Delta = (\sigma_{xx}-\sigma_{yy})/2\sigma_{yy}$")
    ax.legend(fontsize=6)
    ax = axes[0, 1]
    ax.plot(table["I"], np.degrees(table["theta_1"]), "o", color="C0", label=r"$\theta_1$ (eigenvector)")
    ax.plot(table["I"], np.degrees(table["theta_1_eq7"]), "+", color="k", label=r"$\theta_1$ (eq. 7)")
    ax.plot(table["I"], np.degrees(table["theta_1_mc"]), "^", color="C2", mfc="none",
            label=r"Mohr–Coulomb $3\pi/4+\varphi/2$")
    ax.plot(paper["I"], paper["theta_1_eq7"], "s", mfc="none", color="0.4", label="seed 004 eq. 7")
    ax.plot(paper["I"], paper["theta_1_mc"], "^", mfc="none", color="0.6", label="seed 004 M–C")
    _log_i(ax)
    ax.set_ylabel(r"$\theta_1$ (deg)")
    ax.legend(fontsize=5.5)
    _title(fig, "S2 normal-stress difference and principal direction (seed 004 fig. 3, table 1)")
    save(fig, out)


def fig04_mu_I(table, fits, out):
    """μ = |σ_xy|/σ_yy and sin φ* = q/p against I with μ = μ₀ + a I^α fits (fig. 4), linear and log-linear."""
    table = pd.read_csv(table)
    reports = _read_fits(fits)
    law = get_law("mu_power").func
    grid = _i_grid(table)
    fig, axes = new_figure(1, 2, width=3.4, height=2.9)
    for ax, log in zip(axes[0], (False, True)):
        for name, colour, label in (("mu", "C3", r"$\mu$"), ("sin_phi_star", "C0", r"$\sin\varphi^*$")):
            rep = reports[name]
            ax.errorbar(table["I"], table[name], yerr=table[name + "_err"], fmt="o", color=colour, capsize=2,
                        label=label, ms=3)
            ax.plot(grid, law(grid, **_values(rep)), fit_linestyle(rep), color=colour, lw=1,
                    label=fit_label(rep, "fit: {mu0:.3f} + {a:.2f} $I^{{{alpha:.2f}}}$"))
        ax.plot(grid, law(grid, **seed004.MU), **PAPER_STYLE, label="seed 004: 0.100 + 0.54 $I^{0.52}$")
        ax.set_ylabel("friction coefficient")
        if log:
            _log_i(ax)
        else:
            ax.set_xlabel("inertial number $I$")
            ax.set_xlim(0, grid[-1])
        ax.set_ylim(0, None)
    axes[0, 0].legend(fontsize=5.5, loc="lower right")
    _title(fig, "S2 internal friction (seed 004 fig. 4, eq. 10)")
    note_unreliable(fig, {k: reports[k] for k in ("mu", "sin_phi_star")})
    save(fig, out)


def fig05_nu_I(table, fits, rcp, out):
    """Solid fraction ν against I with ν = ν₀ − b I^β (fig. 5) and the measured RCP band (and the paper's)."""
    table = pd.read_csv(table)
    reports = _read_fits(fits)
    rcp = read_json(rcp)
    law = get_law("nu_power").func
    grid = _i_grid(table)
    rep = reports["nu"]
    fig, axes = new_figure(1, 1, width=4.0, height=3.1)
    ax = axes[0, 0]
    ax.errorbar(table["I"], table["nu"], yerr=table["nu_err"], fmt="o", color="C3", capsize=2, label=r"$\nu$ (bulk)")
    ax.plot(grid, law(grid, **_values(rep)), fit_linestyle(rep), color="C3", lw=1,
            label=fit_label(rep, r"fit: {nu0:.4f} − {b:.2f} $I^{{{beta:.2f}}}$"))
    ax.plot(grid, law(grid, **seed004.NU), **PAPER_STYLE, label=r"seed 004: 0.8425 − 0.19 $I^{0.71}$")
    err = rcp["nu_p_err"] or 0.0
    ax.axhspan(rcp["nu_p"] - err, rcp["nu_p"] + err, color="C0", alpha=0.25, lw=0,
               label=f"RCP measured: {rcp['nu_p']:.4f} ± {err:.4f}")
    ax.axhspan(seed004.RCP[0] - seed004.RCP[1], seed004.RCP[0] + seed004.RCP[1], color="0.5", alpha=0.3, lw=0, hatch="///",
               label="RCP seed 004: 0.8425 ± 0.0008")
    _log_i(ax)
    ax.set_ylabel(r"solid fraction $\nu$")
    ax.legend(fontsize=5.5, loc="lower left")
    ax.set_title("S2 solid fraction (seed 004 fig. 5, eq. 11)", fontsize=8)
    note_unreliable(fig, {"nu": rep})
    save(fig, out)


def frame(ax, snap):
    """The cell's width and the grains' height span, equal aspect, no ticks."""
    ax.set_xlim(snap.box_lo[0], snap.box_hi[0])
    ax.set_ylim(snap.x[:, 1].min() - snap.radius.max(), snap.x[:, 1].max() + snap.radius.max())
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])


def draw_grains(ax, snap, colours):
    """The grains of ``snap`` filled with ``colours`` (one per grain): pentagons from their orientations, disks
    as circles."""
    from matplotlib.collections import EllipseCollection, PolyCollection

    from ..dem.shapes import vertices

    if "sides" in snap.extra:
        ax.add_collection(PolyCollection(vertices(snap.x, snap.extra["theta"], snap.radius, int(snap.extra["sides"])),
                                         facecolors=colours, edgecolors="0.35", linewidths=0.15))
    else:
        d = 2.0 * snap.radius
        ax.add_collection(EllipseCollection(d, d, np.zeros(snap.n), units="xy", offsets=snap.x,
                                            offset_transform=ax.transData, facecolors=colours, edgecolors="0.35",
                                            linewidths=0.15))


def _arms(snap):
    """Segments [2c, 2, 2] from each contact's grain centres to its contact point (the j side through the
    pair's image, ``x_i + branch``; wall contacts have the i side only), and the contact of each segment."""
    c = snap.contacts
    xi = snap.x[c.i]
    to_point = c.point - xi
    length = snap.box_hi[0] - snap.box_lo[0]
    to_point[:, 0] -= length * np.round(to_point[:, 0] / length)  # the wrapped point, in i's image
    pair = np.flatnonzero(c.j >= 0)
    starts = np.concatenate([xi, (xi + c.branch)[pair]])
    ends = np.concatenate([xi + to_point, (xi + to_point)[pair]])
    return np.stack([starts, ends], 1), np.concatenate([np.arange(len(c)), pair])


def draw_network(ax, snap, weighted):
    """Grains (walls yellow, rattlers light grey) and the contact network as red segments from the centres to
    the contact points (fig. 6), their widths proportional to the contact force where ``weighted`` (fig. 8)."""
    from matplotlib.collections import LineCollection

    from ..micro import rattlers

    colours = np.where(snap.group >= 0, "#e8d44d", np.where(rattlers(snap, rule="no_contact"), "0.8", "white"))
    draw_grains(ax, snap, list(colours))
    segments, contact = _arms(snap)
    if weighted:
        f = np.linalg.norm(snap.contacts.force, axis=1)
        widths = 1.2 * f[contact] / max(f.mean(), np.finfo(float).tiny)
    else:
        widths = 0.4
    ax.add_collection(LineCollection(segments, linewidths=widths, colors="r"))
    frame(ax, snap)


def fig06_network(runs, out):
    """Contact networks at the smallest and largest I (fig. 6): the last snapshot of each run."""
    from ..io import runfile

    paths = sorted(runs, key=_nominal)
    chosen = [paths[0], paths[-1]]
    fig, axes = new_figure(1, 2, width=3.0, height=3.4)
    for ax, path in zip(axes[0], chosen):
        snap = runfile.read_snapshots(path)[-1]
        draw_network(ax, snap, weighted=True)
        ax.set_title(f"nominal $I$ = {_nominal(path):g}", fontsize=7)
    _title(fig, "S2 contact networks (seed 004 fig. 6): rattlers light grey, walls yellow, red width ∝ $|f|$")
    save(fig, out)


def fig07_connectivity(table, out):
    """Connectivity P_c (c = 0 … 6) and coordination z, z* = z/(1 − P₀) against I (fig. 7)."""
    table = pd.read_csv(table)
    fig, axes = new_figure(1, 2, width=3.4, height=2.9)
    ax = axes[0, 0]
    for c in range(7):
        ax.errorbar(table["I"], table[f"P{c}"], yerr=table[f"P{c}_err"], fmt="o-", ms=3, lw=0.8, capsize=1.5,
                    label=f"$P_{c}$")
    _log_i(ax)
    ax.set_ylabel("$P_c$")
    ax.set_ylim(0, 1)
    ax.legend(fontsize=5.5, ncol=2)
    ax = axes[0, 1]
    ax.errorbar(table["I"], table["z"], yerr=table["z_err"], fmt="o-", ms=3, capsize=2, label="$z$")
    ax.errorbar(table["I"], table["z_star"], yerr=table["z_star_err"], fmt="s-", ms=3, capsize=2,
                label=r"$z^* = z/(1-P_0)$")
    ax.axhline(seed004.Z_ISOSTATIC, color="k", lw=0.6, ls=":", label="isostatic 4")
    ax.plot([seed004.Z_STAR_LOWEST[0]], [seed004.Z_STAR_LOWEST[1]], "s", mfc="none", color="0.4", label="seed 004, $I$ = 6.2e-6")
    _log_i(ax)
    ax.set_ylabel("coordination")
    ax.legend(fontsize=5.5)
    _title(fig, "S2 connectivity (seed 004 fig. 7)")
    save(fig, out)


def fig09_polar(polar, out, title="S2 contact and force anisotropy (seed 004 fig. 9, eq. 12)"):
    """Polar diagrams of P(θ) and f_n(θ)/⟨f_n⟩ at the smallest and largest I with their eq. 12 fits (fig. 9),
    from the polar record (contacts pooled over each run's steady window, the fits done by the
    ``inertial_shear_polar`` stage, or S2b's ``polygon_shear_polar``)."""
    records = read_json(polar)["runs"]
    fig, axes = new_figure(1, 2, width=3.0, height=3.0, subplot_kw={"projection": "polar"})
    theta_fine = np.linspace(0, 2 * np.pi, 361)
    contact, normal = get_law("fourier_contact").func, get_law("fourier_normal").func
    for k, rec in enumerate(records):
        theta, density, fn = (np.asarray(rec[key], dtype=float) for key in ("theta", "P", "f_n"))
        fit_c, fit_n = _values(rec["fit_contact"]), _values(rec["fit_normal"])
        colour = f"C{3 * k}"
        both = np.concatenate([theta, theta + np.pi])
        axes[0, 0].plot(both, np.tile(density, 2), "o", ms=2, color=colour,
                        label=f"nominal $I$ = {rec['inertial_number']:g}")
        axes[0, 0].plot(theta_fine, contact(theta_fine, **fit_c), "--", color=colour, lw=0.9,
                        label=f"fit $a_c$ = {fit_c['a_c']:.2f}")
        axes[0, 1].plot(both, np.tile(fn / np.nanmean(fn), 2), "o", ms=2, color=colour)
        axes[0, 1].plot(theta_fine, normal(theta_fine, **fit_n), "--", color=colour, lw=0.9,
                        label=f"fit $a_n$ = {fit_n['a_n']:.2f}")
    axes[0, 0].set_title(r"$P(\theta)$", fontsize=8)
    axes[0, 1].set_title(r"$f_n(\theta)/\langle f_n\rangle$", fontsize=8)
    for ax in axes[0]:
        ax.legend(fontsize=5, loc="lower left", bbox_to_anchor=(-0.15, -0.3))
        ax.tick_params(labelsize=6)
    _title(fig, title)
    save(fig, out)


def fig10_mu_anisotropy(table, out):
    """μ and its harmonic estimate ½(a_c|sin 2θ_c| + a_n|sin 2θ_n|) (eq. 15) against I and against each other
    (fig. 10)."""
    table = pd.read_csv(table)
    fig, axes = new_figure(1, 2, width=3.4, height=2.9)
    ax = axes[0, 0]
    ax.errorbar(table["I"], table["mu"], yerr=table["mu_err"], fmt="o", color="C3", capsize=2, label=r"$\mu$")
    ax.errorbar(table["I"], table["mu_harmonic"], yerr=table["mu_harmonic_err"], fmt="s--", color="k", ms=3,
                capsize=2, mfc="none", label=r"$\frac{1}{2}(a_c|\sin 2\theta_c| + a_n|\sin 2\theta_n|)$")
    _log_i(ax)
    ax.set_ylabel("friction coefficient")
    ax.legend(fontsize=6)
    ax = axes[0, 1]
    ax.errorbar(table["mu_harmonic"], table["mu"], xerr=table["mu_harmonic_err"], yerr=table["mu_err"], fmt="o",
                color="C3", capsize=2)
    top = 1.1 * np.nanmax(np.r_[table["mu"], table["mu_harmonic"]])
    ax.plot([0, top], [0, top], "k:", lw=0.8, label="equality (eq. 15)")
    ax.set_xlabel(r"$\frac{1}{2}(a_c|\sin 2\theta_c| + a_n|\sin 2\theta_n|)$")
    ax.set_ylabel(r"$\mu$")
    ax.legend(fontsize=6)
    _title(fig, "S2 friction from the anisotropies (seed 004 fig. 10, eq. 15)")
    save(fig, out)


def fig11_anisotropy(table, out):
    """Contact and force anisotropies a_c, a_n and their directions θ_c, θ_n (with θ₁) against I (fig. 11)."""
    table = pd.read_csv(table)
    fig, axes = new_figure(1, 2, width=3.4, height=2.9)
    ax = axes[0, 0]
    ax.errorbar(table["I"], table["a_c"], yerr=table["a_c_err"], fmt="o-", ms=3, capsize=2, label="$a_c$")
    ax.errorbar(table["I"], table["a_n"], yerr=table["a_n_err"], fmt="s-", ms=3, capsize=2, label="$a_n$")
    _log_i(ax)
    ax.set_ylabel("anisotropy")
    ax.legend(fontsize=6)
    ax = axes[0, 1]
    ax.errorbar(table["I"], np.degrees(table["theta_c"]), yerr=np.degrees(table["theta_c_err"]), fmt="o-", ms=3,
                capsize=2, label=r"$\theta_c$")
    ax.errorbar(table["I"], np.degrees(table["theta_n"]), yerr=np.degrees(table["theta_n_err"]), fmt="s-", ms=3,
                capsize=2, label=r"$\theta_n$")
    ax.plot(table["I"], np.degrees(table["theta_1"]), "k+", label=r"$\theta_1$ (stress)")
    ax.plot(*zip(*seed004.THETA_C.values()), "D", mfc="none", color="0.4", label=r"seed 004 $\theta_c$")
    _log_i(ax)
    ax.set_ylabel("direction (deg)")
    ax.legend(fontsize=6)
    _title(fig, "S2 anisotropies (seed 004 fig. 11, eq. 12)")
    save(fig, out)


def cost_accuracy(table, perf, extrapolation, out, scene="S2", mu0=seed004.MU["mu0"], nu0=seed004.NU["nu0"]):
    """Cost of each I point and the error of μ₀ and ν₀ against the total CPU time, adding lower-I points.

    CPU time = wall time × threads from each run's ``.perf.json`` (measured,
    so this figure is the one artifact that differs between two builds).
    Points are added from the largest I down; each cumulative set's fits of
    eqs. 10–11 (at least three points; the ``inertial_shear_extrapolation`` stage) are drawn on log axes: the fits'
    standard errors (open markers) and the distances to seed 004's
    μ₀ = 0.100 and ν₀ = 0.8425 (filled; ``mu0``, ``nu0``: the paper's values for another scene's grains,
    named with it in the title by ``scene``); dashed: the bounds 0.01 and 0.005.
    """
    table = pd.read_csv(table).sort_values("I_nominal", ascending=False)
    cpu = {}
    for path in perf:
        record = read_json(path)
        cpu[_nominal(path.replace(".perf.json", ".h5"))] = record["wall_time_s"] * record["threads"]
    sets = read_json(extrapolation)["sets"]
    table["cpu"] = [cpu[i] for i in table["I_nominal"]]
    fig, axes = new_figure(1, 2, width=3.4, height=2.9)
    ax = axes[0, 0]
    ax.loglog(table["I"], table["cpu"], "o-", color="C0")
    ax.set_xlabel("inertial number $I$")
    ax.set_ylabel("CPU time per run (s)")
    ax = axes[0, 1]
    total = table["cpu"].cumsum().to_numpy()
    rows = [(total[s["n_points"] - 1], s["I_min"], s["mu0"], s["mu0_err"], s["nu0"], s["nu0_err"]) for s in sets]
    if rows:
        r = np.array(rows, dtype=float)
        ax.plot(r[:, 0], np.abs(r[:, 2] - mu0), "o-", color="C3", label=rf"$|\mu_0 - {mu0:.3f}|$")
        ax.plot(r[:, 0], r[:, 3], "o:", color="C3", mfc="none", label=r"std. error of $\mu_0$")
        ax.plot(r[:, 0], np.abs(r[:, 4] - nu0), "s-", color="C0", label=rf"$|\nu_0 - {nu0:g}|$")
        ax.plot(r[:, 0], r[:, 5], "s:", color="C0", mfc="none", label=r"std. error of $\nu_0$")
        for t, i_min in zip(r[:, 0], r[:, 1]):
            ax.annotate(f"{i_min:.2g}", (t, 0), textcoords="offset points", xytext=(0, 3), fontsize=5, ha="center",
                        va="bottom", rotation=90, xycoords=("data", "axes fraction"))
    ax.axhline(0.01, color="C3", lw=0.6, ls="--")
    ax.axhline(0.005, color="C0", lw=0.6, ls="--")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    ax.set_xlabel("total CPU time (s), lowest $I$ annotated")
    ax.set_ylabel("error of the extrapolation")
    ax.legend(fontsize=6)
    _title(fig, f"{scene} cost and accuracy")
    save(fig, out)


def stability(probes, cfg, out, scene="S2"):
    """Probe results (μ, ν, z*) against κ, dt/t_c and e at a fixed I; refused runs marked ✕ at their value.

    ``cfg`` names the reference (the study's ``kappa``, ``n_c``, ``restitution``); each panel
    varies one of them, the others at the reference. Shaded: the reference
    run's μ ± 2 standard errors (drift = a point outside it). ``scene``: its name in the title.
    """
    from ..scenes.inertial_shear import reference as study_reference

    reference = study_reference(cfg)
    probes = [read_json(path) for path in probes]
    keys = {"kappa": r"$\kappa = k_n/\sigma_{yy}$", "n_c": r"$dt/t_c = 1/n_c$", "restitution": "restitution $e$"}
    ref = next((p for p in probes if p["status"] == "ok" and all(p[k] == reference[k] for k in keys)), None)
    fig, axes = new_figure(3, 3, width=2.5, height=2.0, sharey="row")
    for col, (key, label) in enumerate(keys.items()):
        group = sorted((p for p in probes if all(p[k] == reference[k] for k in keys if k != key)), key=lambda p: p[key])
        x_of = (lambda p: 1.0 / p["n_c"]) if key == "n_c" else (lambda p: p[key])
        for row, (name, ylabel) in enumerate((("mu", r"$\mu$ (top wall)"), ("nu", r"$\nu$"), ("z_star", "$z^*$"))):
            ax = axes[row, col]
            ok = [p for p in group if p["status"] == "ok"]
            ax.errorbar([x_of(p) for p in ok], [p[name] for p in ok], yerr=[p[name + "_err"] for p in ok], fmt="o-",
                        color="C0", capsize=2, ms=3)
            if ref is not None:
                ax.axhspan(ref[name] - 2 * ref[name + "_err"], ref[name] + 2 * ref[name + "_err"], color="C0",
                           alpha=0.15, lw=0)
            refused = [x_of(p) for p in group if p["status"] != "ok"]
            for x in refused:
                ax.axvline(x, color="C3", lw=0.8, ls="--")
            if refused:
                ax.plot(refused, [0.5] * len(refused), "x", color="C3", ms=7, transform=ax.get_xaxis_transform(),
                        label="refused")
            ax.set_xscale("linear" if key == "n_c" else "log")
            if row == 2:
                ax.set_xlabel(label)
            if col == 0:
                ax.set_ylabel(ylabel)
            if row == 0 and any(p["status"] != "ok" for p in group):
                ax.legend(fontsize=6)
    i_probe = probes[0]["inertial_number"] if probes else float("nan")
    _title(fig, f"{scene} stability probes at nominal I = {i_probe:g}: one parameter varied, shaded = reference ± 2σ")
    save(fig, out)
