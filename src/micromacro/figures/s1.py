"""Figures of scene S1 (seed 002, 2D plane shear of frictional disks), named after the paper's.

Each function reads artifacts (tables, fit reports, runs) and draws; none simulates or fits. The paper's
numbers come from :mod:`micromacro.papers.seed002`.
"""
import json

import matplotlib.ticker
import numpy as np
import pandas as pd

from ..io.artifact import open_h5, read_json
from ..papers import seed002
from .style import fit_label, fit_linestyle, new_figure, note_unreliable, save

LABELS = {"mu_prime": r"$\mu'$ (top plate)", "mu_e": r"$\mu_e$ (bulk stress)",
          "mu_star": r"$\mu^*$ (anisotropies)"}
COLOURS = {"mu_prime": "C0", "mu_e": "C1", "mu_star": "C2"}


def fig13_mu_I(table, fits, out):
    """Steady μ′, μ_e and μ* against I, their μ(I) fits and the paper's table-2 curves (fig. 13)."""
    from ..fits import get_law

    table = pd.read_csv(table)
    reports = read_json(fits)["fits"]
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
        ax.plot(grid, mu_I(grid, *seed002.TABLE2[name]), ":", color=c, lw=1, alpha=0.7)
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
    save(fig, out)


# --------------------------------------------------------------------- transient figures (figs. 2, 4–12)
STAGE_COLOURS = {"T": "0.85", "A": "0.93", "S": "white"}


def read_transient(path):
    """A transient artifact (``plane_shear_transient``) as a dict: ``series``, ``profiles``, ``layers``,
    ``polar`` (list of dicts with ``t``), ``stats`` (stages, velocities) and ``pressure`` (Pa)."""
    with open_h5(path) as h5:
        meta = json.loads(h5.attrs["provenance"])
        out = {
            "series": {k: v[()] for k, v in h5["series"].items()},
            "profiles": {k: v[()] for k, v in h5["profiles"].items()},
            "layers": {k: v[()] for k, v in h5["layers"].items()},
            "polar": [dict({k: g[k][()] for k in g}, t=float(g.attrs["t"])) for g in h5["polar"].values()],
            "stats": meta["stats"],
        }
    return out


def _pressure(tr):
    """The servo stress P (Pa): the time mean of the plate's σ_n."""
    return float(np.mean(tr["series"]["sigma_n"]))


def _stages(ax, tr, x="t"):
    """Shade the T and A stages (x = time) or mark their ε̇ᵉₓₓ (x = exx) on ``ax``."""
    s, t = tr["stats"], tr["series"]["t"]
    t_T, t_S = s["t_T"], s["t_S"]
    if x == "t":
        if np.isfinite(t_T):
            ax.axvspan(t[0], t_T, color=STAGE_COLOURS["T"], zorder=0, lw=0)
            ax.text(0.5 * t_T, 0.98, "T", transform=ax.get_xaxis_transform(), ha="center", va="top", fontsize=6)
        if np.isfinite(t_T) and np.isfinite(t_S):
            ax.axvspan(t_T, t_S, color=STAGE_COLOURS["A"], zorder=0, lw=0)
            ax.text(0.5 * (t_T + t_S), 0.98, "A", transform=ax.get_xaxis_transform(), ha="center", va="top",
                    fontsize=6)
        if np.isfinite(t_S):
            ax.text(0.5 * (t_S + t[-1]), 0.98, "S", transform=ax.get_xaxis_transform(), ha="center", va="top",
                    fontsize=6)
    else:
        for key in ("t_T", "t_S"):
            if np.isfinite(s[key]):
                ax.axvline(np.interp(s[key], t, tr["series"]["exx_rate"]), color="0.5", lw=0.6, ls="--")


def _window_mean(values, k, half=2):
    """Mean of ``values`` [snapshots, ...] over snapshots k − ``half`` … k + ``half`` (instantaneous
    profiles of a 40 d cell fluctuate by tens of per cent)."""
    return np.nanmean(values[max(0, k - half): k + half + 1], axis=0)


def _moment_indices(tr):
    """Snapshot indices of the polar moments (stage moments chosen by the transient rule)."""
    t = tr["series"]["t"]
    return [int(np.argmin(np.abs(t - p["t"]))) for p in tr["polar"]]


def _vs(axes_t, axes_e, tr, curves):
    """Plot ``curves`` (list of (ylabel, [(values, label)])) against time (row ``axes_t``) and ε̇ᵉₓₓ."""
    s = tr["series"]
    for ax_t, ax_e, (ylabel, lines) in zip(axes_t, axes_e, curves):
        for values, label in lines:
            ax_t.plot(s["t"], values, lw=0.8, label=label)
            ax_e.plot(s["exx_rate"], values, ".", ms=2, label=label)
        for ax, x in ((ax_t, "t"), (ax_e, "exx")):
            ax.set_ylabel(ylabel)
            _stages(ax, tr, x)
            if len(lines) > 1:
                ax.legend(fontsize=6)
        ax_t.set_xlabel("t (s)")
        ax_e.set_xlabel(r"$\dot\varepsilon^e_{xx}$")


def fig02_flow(transient, out):
    """Horizontal flow state (seed 002 fig. 2): ε̇ᵉₓₓ(t) with the detected T/A/S stages, the layer
    velocity over time, V_x(y) at the stage moments, DH_F against time and ε̇ᵉₓₓ, V_x(t) of
    representative layers, P(y), ∂V_x/∂y and I(y) (means over the 5 snapshots around each moment)."""
    tr = read_transient(transient)
    s, prof, lay = tr["series"], tr["profiles"], tr["layers"]
    v, d = tr["stats"]["plate_velocity"], _d(tr)
    y_lay = 0.5 * (lay["edges"][1:] + lay["edges"][:-1]) / d
    y0 = lay["edges"][0] / d - 0.5
    fig, axes = new_figure(2, 4, width=2.6, height=2.3)
    ax = axes[0, 0]
    _stages(ax, tr)
    ax.plot(s["t"], s["exx_rate"], "k", lw=0.8)
    ax.axhline(1.0, color="0.5", lw=0.5, ls=":")
    ax.set(xlabel="t (s)", ylabel=r"$\dot\varepsilon^e_{xx}$", title="(a)")
    ax = axes[0, 1]
    mesh = ax.pcolormesh(s["t"], y_lay - y0, (lay["vx"] / v).T, shading="nearest", cmap="viridis", vmin=0, vmax=1)
    fig.colorbar(mesh, ax=ax, label=r"$V_x/V_s$")
    ax.set(xlabel="t (s)", ylabel="y/d", title="(b) layer $V_x$")
    ax = axes[0, 2]
    for k in _moment_indices(tr):
        ax.plot(lay["vx"][k] / v, y_lay - y0, lw=0.8, label=f"t = {s['t'][k]:.3g} s")
    ax.set(xlabel=r"$V_x/V_s$", ylabel="y/d", title="(c)")
    ax.legend(fontsize=5)
    ax = axes[0, 3]
    _stages(ax, tr)
    ax.plot(s["t"], s["dh_f"], "k", lw=0.8, label="vs t")
    ax2 = ax.twiny()
    ax2.plot(s["exx_rate"], s["dh_f"], "C3.", ms=2)
    ax2.set_xlabel(r"$\dot\varepsilon^e_{xx}$ (red)", fontsize=7)
    ax.set(xlabel="t (s)", ylabel=r"$DH_F$ (1 % threshold)", ylim=(0, 1.05))
    ax = axes[1, 0]
    for frac in (0.1, 0.3, 0.5, 0.7, 0.9):
        j = int(frac * (len(y_lay) - 1))
        ax.plot(s["t"], lay["vx"][:, j] / v, lw=0.7, label=f"y = {y_lay[j] - y0:.0f} d")
    _stages(ax, tr)
    ax.set(xlabel="t (s)", ylabel=r"$V_x/V_s$", title="(e)")
    ax.legend(fontsize=5)
    y = (prof["y"] - prof["y"][0]) / d
    inside = (y >= 1) & (y <= y.max() - 1)  # more than d from the plates' centre lines
    y = y[inside]
    height = s["gap"][-1]
    for ax, key, label, scale in ((axes[1, 1], "P", r"$P(y)/P$", _pressure(tr)),
                                  (axes[1, 2], "gdot", r"$\partial V_x/\partial y \cdot H/V_s$", v / height),
                                  (axes[1, 3], "I", "I(y)", 1.0)):
        for k in _moment_indices(tr)[1:]:
            ax.plot(_window_mean(prof[key], k)[inside] / scale, y, lw=0.8, label=f"t = {s['t'][k]:.3g} s")
        ax.set(xlabel=label, ylabel="y/d")
    axes[1, 3].axvline(tr["stats"]["inertial_number"], color="k", ls=":", lw=0.8, label="nominal I")
    axes[1, 3].legend(fontsize=5)
    fig.suptitle(f"S1 flow state, V_s = {tr['stats']['paper_velocity']:g} m/s (seed 002 fig. 2)", fontsize=8)
    fig.tight_layout()
    save(fig, out)


def _d(tr):
    """Mean diameter (m) of the run (from the layer thickness)."""
    return float(np.mean(np.diff(tr["layers"]["edges"])))


def fig04_dilatancy(transient, out):
    """Vertical flow and dilatancy (seed 002 fig. 4): layer-averaged V_y(y) at the stage moments,
    ε_yy = (H_t − H₀)/H₀ against time and against ε̇ᵉₓₓ."""
    tr = read_transient(transient)
    s, prof = tr["series"], tr["profiles"]
    v, d = tr["stats"]["plate_velocity"], _d(tr)
    fig, axes = new_figure(1, 3, width=2.8, height=2.5)
    y = (prof["y"] - prof["y"][0]) / d
    inside = (y >= 1) & (y <= y.max() - 1)
    for k in _moment_indices(tr)[1:]:
        axes[0, 0].plot(_window_mean(prof["vy"], k)[inside] / v, y[inside], lw=0.8, label=f"t = {s['t'][k]:.3g} s")
    axes[0, 0].set(xlabel=r"$V_y/V_s$", ylabel="y/d", title="(a)")
    axes[0, 0].legend(fontsize=5)
    _vs([axes[0, 1]], [axes[0, 2]], tr, [(r"$\varepsilon_{yy}$", [(s["eps_yy"], "")])])
    fig.suptitle(f"S1 dilatancy, V_s = {tr['stats']['paper_velocity']:g} m/s (seed 002 fig. 4)", fontsize=8)
    fig.tight_layout()
    save(fig, out)


def fig05_plate(transient, out):
    """Boundary friction (seed 002 fig. 5): σ_n/P, σ_t/P, μ′ at the top plate and the bulk φ,
    against time (top row) and ε̇ᵉₓₓ (bottom row)."""
    tr = read_transient(transient)
    s, p = tr["series"], _pressure(tr)
    fig, axes = new_figure(2, 4, width=2.4, height=2.2)
    _vs(axes[0], axes[1], tr, [(r"$\sigma_n/P$", [(s["sigma_n"] / p, "")]), (r"$\sigma_t/P$", [(s["sigma_t"] / p, "")]),
                               (r"$\mu'$", [(s["mu_prime"], "")]), (r"$\phi$ (bulk)", [(s["phi"], "")])])
    fig.suptitle(f"S1 top plate, V_s = {tr['stats']['paper_velocity']:g} m/s (seed 002 fig. 5)", fontsize=8)
    fig.tight_layout()
    save(fig, out)


def fig06_stress(transient, out):
    """Bulk stress (seed 002 fig. 6): σ_xx/P, σ_yy/P, σ_xy/P, σ_xx/σ_yy and μ′ against μ_e = σ_xy/σ_yy,
    against time (top row) and ε̇ᵉₓₓ (bottom row)."""
    tr = read_transient(transient)
    s, p = tr["series"], _pressure(tr)
    fig, axes = new_figure(2, 4, width=2.4, height=2.2)
    _vs(axes[0], axes[1], tr, [
        (r"$\sigma/P$", [(s["sigma_xx"] / p, r"$\sigma_{xx}$"), (s["sigma_yy"] / p, r"$\sigma_{yy}$")]),
        (r"$\sigma_{xy}/P$", [(s["sigma_xy"] / p, "")]),
        (r"$\sigma_{xx}/\sigma_{yy}$", [(s["sigma_xx"] / s["sigma_yy"], "")]),
        ("friction", [(s["mu_prime"], r"$\mu'$"), (s["mu_e"], r"$\mu_e$")])])
    fig.suptitle(f"S1 bulk stress, V_s = {tr['stats']['paper_velocity']:g} m/s (seed 002 fig. 6)", fontsize=8)
    fig.tight_layout()
    save(fig, out)


def draw_network(ax, snap, title):
    """Force-network picture: a segment between the centres of each grain–grain contact, its width ∝ f/⟨f⟩."""
    from matplotlib.collections import LineCollection

    c = snap.contacts
    keep = (c.j >= 0) & (snap.group[c.i] < 0) & (snap.group[np.maximum(c.j, 0)] < 0)
    f = np.linalg.norm(c.force[keep], axis=1)
    start = snap.x[c.i[keep]]
    seg = np.stack([start, start + c.branch[keep]], axis=1) / (2 * snap.radius.mean())
    ax.add_collection(LineCollection(seg, linewidths=1.2 * f / f.mean(), colors="k"))
    walls = snap.group >= 0
    ax.plot(snap.x[walls, 0] / (2 * snap.radius.mean()), snap.x[walls, 1] / (2 * snap.radius.mean()), ".", ms=1,
            color="0.6")
    ax.set_aspect("equal")
    ax.autoscale_view()
    ax.set_title(title, fontsize=7)
    ax.set_xticks([])
    ax.set_yticks([])
    ax.grid(False)


def fig07_network(transient, run, out):
    """Contact network (seed 002 fig. 7): force-network pictures at the stage moments, and N_c with
    Z, N_cˢ with R_cˢ, N_cʷ with R_cʷ, B_fˢ with B_fʷ against ε̇ᵉₓₓ."""
    from ..io import runfile

    tr = read_transient(transient)
    s = tr["series"]
    times = [p["t"] for p in tr["polar"]][:4]
    snaps = [sn for sn in runfile.read_snapshots(run) if any(np.isclose(sn.t, t) for t in times)]
    fig, axes = new_figure(2, 4, width=2.6, height=2.2)
    for ax, snap in zip(axes[0], snaps):
        draw_network(ax, snap, f"t = {snap.t:.3g} s")
    e = s["exx_rate"]
    for ax, (a, la), (b, lb) in zip(axes[1], [(s["N_c"], "$N_c$"), (s["N_s"], r"$N_c^s$"), (s["N_w"], r"$N_c^w$"),
                                              (s["B_s"], r"$B_f^s$")],
                                    [(s["Z"], "Z"), (s["R_s"], r"$R_c^s$"), (1 - s["R_s"], r"$R_c^w$"),
                                     (1 - s["B_s"], r"$B_f^w$")]):
        ax.plot(e, a, "C0.", ms=2)
        ax.set_ylabel(la, color="C0")
        ax2 = ax.twinx()
        ax2.plot(e, b, "C3.", ms=2)
        ax2.set_ylabel(lb, color="C3")
        ax.set_xlabel(r"$\dot\varepsilon^e_{xx}$")
        _stages(ax, tr, "exx")
    fig.suptitle(f"S1 contact network, V_s = {tr['stats']['paper_velocity']:g} m/s (seed 002 fig. 7)", fontsize=8)
    fig.tight_layout()
    save(fig, out)


def fig08_anisotropy(transient, out):
    """Fabric and force anisotropy (seed 002 fig. 8): polar P(θ), f_n(θ), f_t(θ) at the stage
    moments, a_c, a_n, a_t, and μ* = ½(a_c + a_n + a_t) with μ_e, against ε̇ᵉₓₓ."""
    import matplotlib.pyplot as plt

    tr = read_transient(transient)
    s = tr["series"]
    with plt.rc_context():
        fig = plt.figure(figsize=(10.4, 4.6))
    for col, (key, label) in enumerate((("P", r"$P(\theta)$"), ("f_n", r"$f_n(\theta)/\bar f$"),
                                        ("f_t", r"$|f_t(\theta)|/\bar f$"))):
        ax = fig.add_subplot(2, 4, col + 1, projection="polar")
        for p in tr["polar"]:
            theta = np.concatenate([p["theta"], p["theta"] + np.pi, p["theta"][:1]])
            val = p[key] if key == "P" else np.abs(p[key]) / np.nanmean(p["f_n"])
            ax.plot(theta, np.concatenate([val, val, val[:1]]), lw=0.8, label=f"{p['t']:.3g} s")
        ax.set_title(label, fontsize=8)
        ax.tick_params(labelsize=5)
    fig.axes[0].legend(fontsize=5, loc="lower left", bbox_to_anchor=(-0.4, -0.3))
    e = s["exx_rate"]
    for col, (key, label) in enumerate((("a_c", "$a_c$"), ("a_n", "$a_n$"), ("a_t", "$a_t$"))):
        ax = fig.add_subplot(2, 4, 5 + col)
        ax.plot(e, s[key], ".", ms=2)
        _stages(ax, tr, "exx")
        ax.set(xlabel=r"$\dot\varepsilon^e_{xx}$", ylabel=label)
    ax = fig.add_subplot(2, 4, 8)
    ax.plot(e, s["mu_star"], ".", ms=2, label=r"$\mu^*$")
    ax.plot(e, s["mu_e"], ".", ms=2, label=r"$\mu_e$")
    _stages(ax, tr, "exx")
    ax.set(xlabel=r"$\dot\varepsilon^e_{xx}$", ylabel="friction")
    ax.legend(fontsize=6)
    fig.suptitle(f"S1 anisotropies, V_s = {tr['stats']['paper_velocity']:g} m/s (seed 002 fig. 8)", fontsize=8)
    fig.tight_layout()
    save(fig, out)


def fig10_velocities(transients, out):
    """Shear-velocity dependence of the transient (seed 002 fig. 10): σ_n/P, σ_t/P, μ′ at the plate
    and σ_yy/P, σ_xy/P, μ_e in the bulk against ε̇ᵉₓₓ, one colour per V_s."""
    fig, axes = new_figure(2, 3, width=2.8, height=2.3)
    for path in transients:
        tr = read_transient(path)
        s, p, label = tr["series"], _pressure(tr), f"{tr['stats']['paper_velocity']:g} m/s"
        for ax, values in zip(axes.flat, (s["sigma_n"] / p, s["sigma_t"] / p, s["mu_prime"], s["sigma_yy"] / p,
                                          s["sigma_xy"] / p, s["mu_e"])):
            ax.plot(s["exx_rate"], values, ".", ms=2, label=label)
    for ax, label in zip(axes.flat, (r"$\sigma_n/P$", r"$\sigma_t/P$", r"$\mu'$", r"$\sigma_{yy}/P$",
                                     r"$\sigma_{xy}/P$", r"$\mu_e$")):
        ax.set(xlabel=r"$\dot\varepsilon^e_{xx}$", ylabel=label)
    axes[0, 0].legend(fontsize=5, markerscale=3)
    fig.suptitle("S1 transient against V_s (seed 002 fig. 10)", fontsize=8)
    fig.tight_layout()
    save(fig, out)


def fig11_anisotropy_velocities(transients, table, out):
    """Anisotropies against V_s (seed 002 figs. 11 and 13b): a_c, a_n, a_t, μ* over the transient
    (against ε̇ᵉₓₓ, one colour per V_s) and their steady values against I with the paper's ranges."""
    table = pd.read_csv(table)
    fig, axes = new_figure(1, 5, width=2.3, height=2.3)
    for path in transients:
        tr = read_transient(path)
        s = tr["series"]
        for ax, key in zip(axes[0], ("a_c", "a_n", "a_t", "mu_star")):
            ax.plot(s["exx_rate"], s[key], ".", ms=2, label=f"{tr['stats']['paper_velocity']:g} m/s")
    for ax, label in zip(axes[0], ("$a_c$", "$a_n$", "$a_t$", r"$\mu^*$")):
        ax.set(xlabel=r"$\dot\varepsilon^e_{xx}$", ylabel=label)
    axes[0, 0].legend(fontsize=5, markerscale=3)
    ax = axes[0, 4]
    for (key, (lo, hi)), c in zip(seed002.ANISOTROPY_RANGE.items(), ("C0", "C1", "C2")):
        ax.errorbar(table["I"], table[key], yerr=table.get(key + "_err"), fmt="o", color=c, label=key, capsize=2)
        ax.plot(seed002.I_RANGE, [lo, hi], ":", color=c, lw=1)
    ax.plot([], [], "k:", label="seed 002 (range)")
    ax.set(xlabel="I", ylabel="steady anisotropy")
    ax.legend(fontsize=5)
    fig.suptitle("S1 anisotropies against V_s and I (seed 002 figs. 11, 13b)", fontsize=8)
    fig.tight_layout()
    save(fig, out)


def fig12_network_velocities(table, runs, out):
    """Steady contact network against V_s (seed 002 fig. 12): the last snapshot's force network of
    each run, steady N_cˢ and N_cʷ, and B_fˢ and B_fʷ against V_s."""
    from ..io import runfile

    table = pd.read_csv(table)
    n = len(runs)
    fig, axes = new_figure(1, n + 2, width=2.2, height=2.4)
    for ax, path, v in zip(axes[0], runs, table["V_s"]):
        times = runfile.snapshot_times(path)
        (snap,) = runfile.read_snapshots(path, t_min=times[-1])
        draw_network(ax, snap, f"V_s = {v:g} m/s")
    ax = axes[0, n]
    ax.errorbar(table["V_s"], table["N_s"], yerr=table["N_s_err"], fmt="o-", label=r"$N_c^s$", capsize=2)
    ax.errorbar(table["V_s"], table["N_w"], yerr=table["N_w_err"], fmt="s-", label=r"$N_c^w$", capsize=2)
    ax.set(xlabel="$V_s$ (m/s)", ylabel="contacts")
    ax.legend(fontsize=6)
    ax = axes[0, n + 1]
    ax.errorbar(table["V_s"], table["B_s"], yerr=table["B_s_err"], fmt="o-", label=r"$B_f^s$", capsize=2)
    ax.errorbar(table["V_s"], 1 - table["B_s"], yerr=table["B_s_err"], fmt="s-", label=r"$B_f^w$", capsize=2)
    ax.set(xlabel="$V_s$ (m/s)", ylabel="force-bearing ratio")
    ax.legend(fontsize=6)
    fig.suptitle("S1 steady network against V_s (seed 002 fig. 12)", fontsize=8)
    fig.tight_layout()
    save(fig, out)


def cost_accuracy(summaries, perfs, transient, perf, cfg, out):
    """Speed against accuracy of S1 at one V_s: steady μ_e, steady a_c and the stage times scaled to
    the paper's height, (96 d/H)² t, against the CPU seconds of the shear run, for the cost variants
    (system size, κ, dt = t_c/n_c) and the default run; the paper's values dotted."""
    from ..scenes.plane_shear.analysis import cost_summary

    points = []
    for s_path, p_path in zip(summaries, perfs):
        summary, record = read_json(s_path), read_json(p_path)
        points.append((summary["variant"], summary, record))
    tr = read_transient(transient)
    record = read_json(perf)
    default = cost_summary(tr["series"], tr["stats"], cfg["coarse_grain"]["steady_from"] * tr["series"]["t"][-1],
                           cfg["height"])
    points.append((f"default H{cfg['height']:g}", default, record))
    velocity = cfg["cost"]["velocity"]
    nominal_i = velocity / (seed002.PAPER_HEIGHT * cfg["grains"]["diameter"]) * cfg["grains"]["diameter"] / np.sqrt(
        cfg["pressure"] / cfg["grains"]["density"])
    fig, axes = new_figure(1, 3, width=3.0, height=2.7)
    for name, summary, record in points:
        cpu = record.get("cpu_time_s", record["wall_time_s"] * record["threads"])
        marker = "*" if name.startswith("default") else "o"
        for ax, key in ((axes[0, 0], "mu_e"), (axes[0, 1], "a_c")):
            ax.errorbar(cpu, summary[key], yerr=summary[key + "_err"], fmt=marker, capsize=2, ms=6)
            ax.annotate(name, (cpu, summary[key]), fontsize=5, xytext=(3, 3), textcoords="offset points")
        ax = axes[0, 2]
        ax.plot(cpu, summary["t_T_scaled"], "C0" + marker, ms=6)
        ax.plot(cpu, summary["t_S_scaled"], "C3" + marker, ms=6)
        ax.annotate(name, (cpu, summary["t_S_scaled"]), fontsize=5, xytext=(3, 3), textcoords="offset points")
    axes[0, 0].axhline(seed002.mu_of_I(nominal_i, seed002.TABLE2["mu_e"]), color="k", ls=":", lw=1,
                       label="table 2 at nominal I")
    axes[0, 1].axhline(seed002.STEADY_ANISOTROPY["a_c"], color="k", ls=":", lw=1, label="seed 002 (V_s = 0.5)")
    axes[0, 2].axhline(seed002.STAGE_TIMES["t_T"], color="C0", ls=":", lw=1, label="paper $t_T$")
    axes[0, 2].axhline(seed002.STAGE_TIMES["t_S"], color="C3", ls=":", lw=1, label="paper $t_S$")
    for ax, label in zip(axes[0], (r"steady $\mu_e$", r"steady $a_c$", r"$(96d/H)^2\,t$ (s): $t_T$ blue, $t_S$ red")):
        ax.set(xscale="log", xlabel="CPU seconds (shear run)", ylabel=label)
        ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
        ax.legend(fontsize=5)
    fig.suptitle(f"S1 speed against accuracy at V_s = {velocity:g} m/s", fontsize=8)
    fig.tight_layout()
    save(fig, out)
