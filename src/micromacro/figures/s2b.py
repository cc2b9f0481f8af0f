"""Figures of scene S2b (seed 004, inertial shear of frictionless pentagons), named after the paper's.

Each function reads artifacts (S2b's steady table, fit reports, RCP and polar records and, where S2 is
enabled, S2's steady table and fits: the disks drawn beside the pentagons as the paper does) and draws; none
simulates or fits. The paper's numbers (:mod:`micromacro.papers.seed004`) are drawn as comparison only:
dotted curves or open symbols.
"""
import numpy as np
import pandas as pd

from ..fits import get_law
from ..io.artifact import read_json
from ..papers import seed004
from . import s2
from .style import fit_label, fit_linestyle, new_figure, note_unreliable, save

PAPER = dict(color="0.45", ls=":", lw=1)
PENT, DISK = "k", "C3"


def _errorbar(ax, table, x, y, scale=1.0, **kw):
    ax.errorbar(table[x], scale * table[y], yerr=scale * table[y + "_err"], capsize=2, ms=3, **kw)


def _with_disks(disks):
    return None if disks is None else pd.read_csv(disks)


def fig03_delta(table, out, disks=None, disk_fits=None):
    """Δ = (σ_xx − σ_yy)/2σ_yy against I for pentagons beside disks (fig. 3), and θ₁ measured, by eq. 7 and by
    Mohr–Coulomb (table 1), with the paper's pentagon values."""
    table, disks = pd.read_csv(table), _with_disks(disks)
    paper = pd.DataFrame(seed004.PENTAGON_TABLE1)
    fig, axes = new_figure(1, 2, width=3.4, height=2.9)
    ax = axes[0, 0]
    _errorbar(ax, table, "I", "delta", fmt="s", color=PENT, label="pentagons")
    if disks is not None:
        _errorbar(ax, disks, "I", "delta", fmt="o", color=DISK, mfc="none", label="disks (S2)")
    ax.plot(paper["I"], paper["delta"], "D", mfc="none", color="0.4", label="seed 004 pentagons (table 1)")
    ax.axhline(0, color="k", lw=0.5)
    s2._log_i(ax)
    ax.set_ylabel(r"$\Delta = (\sigma_{xx}-\sigma_{yy})/2\sigma_{yy}$")
    ax.legend(fontsize=5.5)
    ax = axes[0, 1]
    ax.plot(table["I"], np.degrees(table["theta_1"]), "s", color=PENT, label=r"$\theta_1$ (eigenvector)")
    ax.plot(table["I"], np.degrees(table["theta_1_eq7"]), "+", color="C0", label=r"$\theta_1$ (eq. 7)")
    ax.plot(table["I"], np.degrees(table["theta_1_mc"]), "^", color="C2", mfc="none", label="Mohr–Coulomb")
    ax.plot(paper["I"], paper["theta_1_eq7"], "D", mfc="none", color="0.4", label="seed 004 eq. 7")
    ax.plot(paper["I"], paper["theta_1_mc"], "^", mfc="none", color="0.6", label="seed 004 M–C")
    s2._log_i(ax)
    ax.set_ylabel(r"$\theta_1$ (deg)")
    ax.legend(fontsize=5.5)
    s2._title(fig, "S2b normal-stress difference and principal direction (seed 004 fig. 3, table 1)")
    save(fig, out)


def _law_panel(ax, table, reports, column, law, paper, disks, disk_reports, template, paper_disk):
    grid = s2._i_grid(table)
    f = get_law(law).func
    rep = reports[column]
    _errorbar(ax, table, "I", column, fmt="s", color=PENT, label="pentagons")
    ax.plot(grid, f(grid, **s2._values(rep)), fit_linestyle(rep), color=PENT, lw=1, label=fit_label(rep, template))
    ax.plot(grid, f(grid, **paper), **PAPER, label="seed 004 pentagons")
    if disks is not None:
        drep = disk_reports[column]
        _errorbar(ax, disks, "I", column, fmt="o", color=DISK, mfc="none", label="disks (S2)")
        ax.plot(grid, f(grid, **s2._values(drep)), fit_linestyle(drep), color=DISK, lw=0.8)
        ax.plot(grid, f(grid, **paper_disk), color=DISK, ls=":", lw=0.8, label="seed 004 disks")
    s2._log_i(ax)


def fig04_mu_I(table, fits, out, disks=None, disk_fits=None):
    """μ = |σ_xy|/σ_yy against I for pentagons beside disks with the fits of μ = μ₀ + a I^α (fig. 4, eq. 10)."""
    table, reports = pd.read_csv(table), s2._read_fits(fits)
    disks, dreps = _with_disks(disks), (None if disk_fits is None else s2._read_fits(disk_fits))
    fig, axes = new_figure(1, 1, width=4.0, height=3.1)
    ax = axes[0, 0]
    _law_panel(ax, table, reports, "mu", "mu_power", seed004.PENTAGON_MU, disks, dreps,
               "fit: {mu0:.3f} + {a:.2f} $I^{{{alpha:.2f}}}$", seed004.MU)
    ax.set_ylabel(r"$\mu$")
    ax.set_ylim(0, None)
    ax.legend(fontsize=5.5, loc="upper left")
    ax.set_title("S2b friction, pentagons and disks (seed 004 fig. 4)", fontsize=8)
    note_unreliable(fig, {"mu": reports["mu"]})
    save(fig, out)


def fig05_nu_I(table, fits, rcp, out, disks=None, disk_fits=None):
    """Solid fraction ν against I for pentagons beside disks with ν = ν₀ − b I^β (fig. 5, eq. 11) and the
    pentagons' RCP band, measured and the paper's."""
    table, reports, rcp = pd.read_csv(table), s2._read_fits(fits), read_json(rcp)
    disks, dreps = _with_disks(disks), (None if disk_fits is None else s2._read_fits(disk_fits))
    fig, axes = new_figure(1, 1, width=4.0, height=3.1)
    ax = axes[0, 0]
    _law_panel(ax, table, reports, "nu", "nu_power", seed004.PENTAGON_NU, disks, dreps,
               r"fit: {nu0:.4f} − {b:.2f} $I^{{{beta:.2f}}}$", seed004.NU)
    err = rcp["nu_p_err"] or 0.0
    ax.axhspan(rcp["nu_p"] - err, rcp["nu_p"] + err, color="C0", alpha=0.25, lw=0,
               label=f"pentagon RCP measured: {rcp['nu_p']:.4f} ± {err:.4f}")
    v, e = seed004.PENTAGON_RCP
    ax.axhspan(v - e, v + e, color="0.5", alpha=0.3, lw=0, hatch="///", label=f"pentagon RCP seed 004: {v} ± {e}")
    ax.set_ylabel(r"solid fraction $\nu$")
    ax.legend(fontsize=5, loc="lower left")
    ax.set_title("S2b solid fraction, pentagons and disks (seed 004 fig. 5)", fontsize=8)
    note_unreliable(fig, {"nu": reports["nu"]})
    save(fig, out)


def fig07_connectivity(table, out):
    """Connectivity P_c of the pentagons (fig. 7b) and z₁*, z₂* (simple, side–side contacts per non-rattler)
    with z₁* + 2 z₂* against the isostatic 6 (§4.1)."""
    table = pd.read_csv(table)
    fig, axes = new_figure(1, 2, width=3.4, height=2.9)
    ax = axes[0, 0]
    for c in range(7):
        _errorbar(ax, table, "I", f"P{c}", fmt="o-", lw=0.8, label=f"$P_{c}$")
    s2._log_i(ax)
    ax.set_ylabel("$P_c$")
    ax.set_ylim(0, 1)
    ax.legend(fontsize=5.5, ncol=2)
    ax = axes[0, 1]
    _errorbar(ax, table, "I", "z1_star", fmt="o-", label=r"$z_1^*$ (simple)")
    _errorbar(ax, table, "I", "z2_star", fmt="s-", label=r"$z_2^*$ (side–side)")
    ax.plot(table["I"], table["z12"], "k^-", ms=3, label=r"$z_1^* + 2 z_2^*$")
    ax.axhline(seed004.PENTAGON_Z["isostatic"], color="k", lw=0.6, ls=":", label="isostatic 6")
    z = seed004.PENTAGON_Z
    ax.plot([z["I"], z["I"]], [z["z1_star"], z["z2_star"]], "D", mfc="none", color="0.4",
            label=f"seed 004, $I$ = {z['I']:g}")
    s2._log_i(ax)
    ax.set_ylabel("coordination")
    ax.legend(fontsize=5)
    s2._title(fig, "S2b connectivity of pentagons (seed 004 fig. 7b, §4.1)")
    save(fig, out)


def fig09_polar(polar, out):
    """Polar diagrams of P(θ) and f_n(θ) of the pentagons at the smallest and largest I (fig. 9)."""
    s2.fig09_polar(polar, out, title="S2b contact and force anisotropy of pentagons (seed 004 fig. 9, eq. 12)")


def fig11_anisotropy(table, out, disks=None, disk_fits=None):
    """a_c, a_n (fig. 11) and μ beside its eq. 15 estimate for pentagons (and disks), against I."""
    table, disks = pd.read_csv(table), _with_disks(disks)
    fig, axes = new_figure(1, 2, width=3.4, height=2.9)
    ax = axes[0, 0]
    _errorbar(ax, table, "I", "a_c", fmt="s-", color="C0", label="$a_c$ pentagons")
    _errorbar(ax, table, "I", "a_n", fmt="s-", color="C1", label="$a_n$ pentagons")
    if disks is not None:
        _errorbar(ax, disks, "I", "a_c", fmt="o--", color="C0", mfc="none", label="$a_c$ disks")
        _errorbar(ax, disks, "I", "a_n", fmt="o--", color="C1", mfc="none", label="$a_n$ disks")
    s2._log_i(ax)
    ax.set_ylabel("anisotropy")
    ax.legend(fontsize=5)
    ax = axes[0, 1]
    _errorbar(ax, table, "I", "mu", fmt="s", color=PENT, label=r"$\mu$")
    _errorbar(ax, table, "I", "mu_harmonic", fmt="^--", color="C2", mfc="none", label="eq. 15")
    s2._log_i(ax)
    ax.set_ylabel("friction coefficient")
    ax.legend(fontsize=5.5)
    s2._title(fig, "S2b anisotropies and eq. 15 for pentagons (seed 004 figs. 10-11)")
    save(fig, out)


def fig12_side_side(table, out):
    """Share k_ss of side–side contacts (and k_vv of vertex–vertex ones) among the contacts between free
    grains against I (fig. 12), with the paper's k_ss = 0.1 at I = 10⁻²."""
    table = pd.read_csv(table)
    fig, axes = new_figure(1, 1, width=3.6, height=2.9)
    ax = axes[0, 0]
    _errorbar(ax, table, "I", "k_ss", fmt="s-", color=PENT, label=r"$k_{ss}$")
    _errorbar(ax, table, "I", "k_vv", fmt="o-", color="C0", mfc="none", label=r"$k_{vv}$ (counted as simple)")
    ax.plot(*seed004.PENTAGON_SS["k_ss_at"], "D", mfc="none", color="0.4", label="seed 004")
    s2._log_i(ax)
    ax.set_ylabel("share of contacts")
    ax.set_ylim(0, None)
    ax.legend(fontsize=6)
    ax.set_title("S2b side–side contacts (seed 004 fig. 12)", fontsize=8)
    save(fig, out)


def fig13_partial_friction(table, out):
    """μ and the partial frictions μ_ss, μ_sv carried by side–side and simple contacts (eq. 16, fig. 13)."""
    table = pd.read_csv(table)
    fig, axes = new_figure(1, 1, width=3.6, height=2.9)
    ax = axes[0, 0]
    _errorbar(ax, table, "I", "mu", fmt="s-", color=PENT, label=r"$\mu$")
    _errorbar(ax, table, "I", "mu_ss", fmt="o-", color="C3", label=r"$\mu_{ss}$")
    _errorbar(ax, table, "I", "mu_sv", fmt="^-", color="C0", label=r"$\mu_{sv}$")
    ax.axhline(0, color="k", lw=0.5)
    s2._log_i(ax)
    ax.set_ylabel("friction coefficient")
    ax.legend(fontsize=6)
    ax.set_title("S2b partial frictions (seed 004 fig. 13, eq. 16)", fontsize=8)
    save(fig, out)


def fig15_clusters(table, out):
    """Clusters of side–side contacts against I (figs. 15, eqs. 17–19): clusters per grain N_c/N, the number-
    and mass-averaged sizes, X_c, L_ss/N_ss and the largest cluster's share, with the paper's quasistatic
    X_c and L_ss/N_ss."""
    table = pd.read_csv(table)
    fig, axes = new_figure(1, 2, width=3.4, height=2.9)
    ax = axes[0, 0]
    _errorbar(ax, table, "I", "size_n", fmt="s-", color=PENT, label=r"$\langle N_p\rangle_n$")
    _errorbar(ax, table, "I", "size_w", fmt="o-", color="C3", label=r"$\langle N_p\rangle_w$")
    s2._log_i(ax)
    ax.set_ylabel("cluster size (grains)")
    ax.legend(fontsize=6)
    ax = axes[0, 1]
    _errorbar(ax, table, "I", "X_c", fmt="s-", color=PENT, label="$X_c$")
    _errorbar(ax, table, "I", "clusters_per_grain", fmt="o-", color="C0", label="$N_c/N$")
    _errorbar(ax, table, "I", "loops_per_ss", fmt="^-", color="C2", label=r"$L_{ss}/N_{ss}$")
    _errorbar(ax, table, "I", "largest_fraction", fmt="v-", color="C4", label="largest / N")
    ss = seed004.PENTAGON_SS
    ax.plot([table["I"].min()] * 2, [ss["X_c"], ss["loops_per_ss"]], "D", mfc="none", color="0.4",
            label="seed 004 (quasistatic)")
    s2._log_i(ax)
    ax.set_ylabel("fraction")
    ax.legend(fontsize=5)
    s2._title(fig, "S2b clusters of side–side contacts (seed 004 figs. 14-15, eqs. 17-19)")
    save(fig, out)


def stability(probes, cfg, out):
    """S2b's probes (μ, ν, z*) against κ, dt/t_c and e at a fixed I (:func:`micromacro.figures.s2.stability`)."""
    s2.stability(probes, cfg, out, scene="S2b (pentagons)")


def cost_accuracy(table, perf, extrapolation, out):
    """S2b's cost per I point and the distance of μ₀, ν₀ to the paper's pentagon values (0.180, 0.854) against
    CPU time (:func:`micromacro.figures.s2.cost_accuracy`)."""
    s2.cost_accuracy(table, perf, extrapolation, out, scene="S2b (pentagons)", mu0=seed004.PENTAGON_MU["mu0"],
                     nu0=seed004.PENTAGON_NU["nu0"])


def _nearest_run(paths, inertial):
    """The run of ``paths`` whose nominal I is nearest ``inertial`` in log I."""
    return min(paths, key=lambda p: abs(np.log(s2._nominal(p) / inertial)))


def fig06_contact_network(runs, out, disks=None):
    """The contact network in the last snapshot of S2's disks at I ≈ 0.1 and of the pentagons at I ≈ 0.25
    (seed 004 fig. 6; the pentagons' run nearest in log I where the grid stops short): rattlers light grey,
    red segments join the centres to the contact points."""
    from ..io import runfile
    from ..micro import rattlers

    panels = ([(_nearest_run(disks, 0.1), "disks")] if disks else []) + [(_nearest_run(runs, 0.25), "pentagons")]
    fig, axes = new_figure(1, len(panels), width=3.0, height=3.4)
    for ax, (path, kind) in zip(axes[0], panels):
        snap = runfile.read_last_snapshot(path)
        s2.draw_network(ax, snap, weighted=False)
        ax.set_title(f"{kind}, nominal $I$ = {s2._nominal(path):g}: rattlers {np.mean(rattlers(snap, rule='no_contact')[snap.group < 0]):.0%}",
                     fontsize=6)
    s2._title(fig, "S2b contact networks (seed 004 fig. 6): centre-to-contact segments red, rattlers grey")
    save(fig, out)


def fig08_force_network(runs, out):
    """The force network of the pentagons in the last snapshot at the smallest and the largest nominal I (seed
    004 fig. 8): segments from the centres to the contact points, widths proportional to the contact force
    (1.2 points at the snapshot's mean force)."""
    from ..io import runfile

    paths = sorted(runs, key=s2._nominal)
    fig, axes = new_figure(1, 2, width=3.0, height=3.4)
    for ax, path in zip(axes[0], (paths[0], paths[-1])):
        s2.draw_network(ax, runfile.read_last_snapshot(path), weighted=True)
        ax.set_title(f"nominal $I$ = {s2._nominal(path):g}", fontsize=6)
    s2._title(fig, "S2b force networks (seed 004 fig. 8): width proportional to the contact force")
    save(fig, out)


def _draw_clusters(ax, snap):
    """Pentagons (walls yellow, grains in no cluster grey, each side–side cluster in a colour of its own) and
    their side–side bonds as red segments joining the centres (fig. 14)."""
    from matplotlib.collections import LineCollection

    from ..scenes.inertial_shear.analysis import side_side_clusters

    free = snap.group < 0
    cl = side_side_clusters(snap)
    label = np.full(snap.n, -1)
    label[free] = cl["label"]
    palette = ("#2ca02c", "#ff7f0e", "#9467bd", "#c41e3a")
    colours = [("#e8d44d" if g >= 0 else "0.75" if k < 0 else palette[k % len(palette)])
               for g, k in zip(snap.group, label)]
    s2.draw_grains(ax, snap, colours)
    c = snap.contacts
    j = np.maximum(c.j, 0)
    bond = (label[c.i] >= 0) & (c.j >= 0) & (label[j] == label[c.i]) & free[j]
    xi = snap.x[c.i[bond]]
    ax.add_collection(LineCollection(np.stack([xi, xi + c.branch[bond]], 1), linewidths=0.8, colors="r"))
    s2.frame(ax, snap)
    return cl


def fig14_clusters(runs, out):
    """Clusters of side–side contacts in the last snapshot of the runs at the smallest and the largest nominal
    I (fig. 14): disjoint clusters in different colours, side–side bonds in red."""
    from ..io import runfile

    paths = sorted(runs, key=s2._nominal)
    fig, axes = new_figure(1, 2, width=3.0, height=3.4)
    for ax, path in zip(axes[0], (paths[0], paths[-1])):
        cl = _draw_clusters(ax, runfile.read_last_snapshot(path))
        ax.set_title(f"nominal $I$ = {s2._nominal(path):g}: $X_c$ = {cl['X_c']:.2f}, "
                     f"$\\langle N_p\\rangle_n$ = {cl['size_n']:.1f}", fontsize=6)
    s2._title(fig, "S2b clusters of side–side contacts (seed 004 fig. 14): walls yellow, bonds red")
    save(fig, out)
