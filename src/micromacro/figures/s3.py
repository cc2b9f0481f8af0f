"""Figures of S3, the split-bottom cell (seed 001's figures 2–5, the band per height and through time, the
kernel-width study and the cost chart). They read artifacts only: the main run's fields, ``band.json``,
``kernels.json``, the steady table and the runs' perf records."""
from pathlib import Path

import numpy as np
import pandas as pd
from matplotlib.colors import LogNorm

from ..io.artifact import read_json
from ..pipeline.common import read_fields
from ..scenes.split_bottom import MAIN
from ..scenes.split_bottom import analysis as an
from .style import fit_label, new_figure, save


class _Scene:
    """What the cell-wise analyses need of the scene, from its ``band.json`` entry."""

    def __init__(self, entry):
        self.omega = 2 * np.pi * entry["frequency"]
        self.d, self.density = entry["d"], entry["density"]


def _entry(band, name=MAIN):
    return next(e for e in read_json(band)["runs"] if e["run"] == name)


def _main(fields, band, table=None):
    """The main run's fields, its band.json entry, a scene stand-in, and its steady row (with ``table``)."""
    f, _ = read_fields(fields)
    entry = _entry(band)
    row = None
    if table is not None:
        frame = pd.read_csv(table)
        row = frame[frame["run"] == MAIN].iloc[0]
    return f, entry, _Scene(entry), row


def _inside(fields, entry):
    """Cells inside the packing: density at least a fifth of the largest, 0 < z ≤ H."""
    rho, z = fields.data["density"], fields.grid["z"]
    return (rho >= 0.2 * np.nanmax(rho)) & (z[None, :] > 0) & (z[None, :] <= entry["filling_height"])


def _band_lines(ax, entry):
    rows = [r for r in entry["heights"] if r["reliable"]]
    z = np.array([r["z"] for r in rows])
    rc, w = np.array([r["Rc"] for r in rows]), np.array([r["W"] for r in rows])
    ax.plot(rc, z, "w-", lw=1.2, label="$R_c$")
    ax.plot(rc - w, z, "w--", lw=0.8, label=r"$R_c \pm W$")
    ax.plot(rc + w, z, "w--", lw=0.8)


def _map(ax, fig, fields, values, mask, label, norm=None, cmap="viridis"):
    r, z = fields.grid["r"], fields.grid["z"]
    shown = np.where(mask, values, np.nan)
    mesh = ax.pcolormesh(r, z, shown.T, shading="nearest", cmap=cmap, norm=norm)
    fig.colorbar(mesh, ax=ax, label=label)
    ax.set_xlabel("$r$ (m)")
    ax.set_ylabel("$z$ (m)")
    ax.set_ylim(0, z[np.any(mask, axis=0)].max() + 0.002 if mask.any() else z[-1])


def strain_rate_map(fields, band, out):
    """Seed 001 fig. 2: the shear rate γ̇ = sqrt(γ̇_r² + γ̇_z²) over (r, z) with the band's centre R_c(z) and
    R_c ± W from the erf fits per height."""
    f, entry, _, _ = _main(fields, band)
    fig, axes = new_figure(1, 1, width=4.6, height=3.0)
    ax = axes[0, 0]
    rate = f.data["shear_rate"]
    mask = _inside(f, entry) & (rate > 0)
    top = np.nanmax(np.where(mask, rate, np.nan))
    _map(ax, fig, f, rate, mask, r"$\dot\gamma$ (1/s)", norm=LogNorm(vmin=top / 300, vmax=top), cmap="magma")
    _band_lines(ax, entry)
    ax.axvline(0.085, color="0.7", lw=0.6, ls=":")
    ax.legend(loc="upper left", fontsize=6, facecolor="0.4")
    ax.set_title(f"main run, window {entry['window']:.3g} s, f = {entry['frequency']:g}/s", fontsize=8)
    save(fig, out)


def field_maps(fields, band, out):
    """The time-averaged fields of the main run: volume fraction, v_φ/(rΩ), pressure p and the fabric's
    deviator F_dev, with the band's centre."""
    f, entry, scene, _ = _main(fields, band)
    mask = _inside(f, entry)
    cells = an.cell_analysis(f, scene)
    fig, axes = new_figure(2, 2, width=3.6, height=2.6)
    r = f.grid["r"][:, None]
    panels = [(f.data["volume_fraction"], r"volume fraction $\phi$", "viridis"),
              (f.data["velocity"][..., 1] / (r * scene.omega), r"$v_\phi/(r\Omega)$", "coolwarm"),
              (cells["p"], "$p$ (Pa)", "viridis"), (cells["fabric_deviator"], r"$F_{dev}$", "viridis")]
    for ax, (values, label, cmap) in zip(axes.flat, panels):
        _map(ax, fig, f, values, mask, label, cmap=cmap)
        _band_lines(ax, entry)
    save(fig, out)


def _loaded(f, entry, scene):
    """The cells' analysis, the band's cells and every cell at p ≥ the analyses' least pressure."""
    cells = an.cell_analysis(f, scene)
    mask = an.band_cells(f, entry["heights"], cells["p"], entry["min_pressure"])
    return cells, mask, _inside(f, entry) & (cells["p"] >= entry["min_pressure"])


def stress_against_pressure(fields, band, table, out):
    """Seed 001 figs. 3–4: |τ| and σ_D against p in the band's cells (colour: γ̇) with the yield line
    μ_macro p, and |τ|/p, s_D = σ_D/p against p; grey: every other cell with p at least the analyses' least
    pressure (seed 001: 100 Pa)."""
    f, entry, scene, row = _main(fields, band, table)
    cells, band_mask, loaded = _loaded(f, entry, scene)
    other = loaded & ~band_mask
    fig, axes = new_figure(1, 3, width=3.1, height=2.7)
    p = cells["p"]
    for ax, (key, label) in zip(axes[0, :2], (("tau", r"$|\tau|$"), ("sigma_D", r"$\sigma_D$"))):
        ax.plot(p[other], cells[key][other], ".", color="0.75", ms=2, label="other cells")
        sc = ax.scatter(p[band_mask], cells[key][band_mask], c=cells["shear_rate"][band_mask], s=8, cmap="magma",
                        norm=LogNorm(), label=r"band, $|r - R_c| \leq W$")
        grid = np.linspace(0, np.nanmax(p[loaded]), 20)
        ax.plot(grid, row["mu_macro"] * grid, "k-", lw=1,
                label=rf"$\mu_{{macro}} p$, $\mu_{{macro}}$ = {row['mu_macro']:.3f} ± {row['mu_macro_err']:.3f}")
        ax.plot(grid, 0.15 * grid, "k:", lw=0.8, label="seed 001: 0.15 p")
        ax.set_xlabel("$p$ (Pa)")
        ax.set_ylabel(f"{label} (Pa)")
        ax.legend(fontsize=5)
    fig.colorbar(sc, ax=axes[0, 1], label=r"$\dot\gamma$ (1/s)")
    ax = axes[0, 2]
    ax.plot(p[band_mask], cells["tau"][band_mask] / p[band_mask], "o", ms=3, mfc="none", label=r"$|\tau|/p$, band")
    ax.plot(p[band_mask], cells["s_D"][band_mask], "s", ms=3, mfc="none", label="$s_D$, band")
    ax.axhline(row["mu_macro"], color="k", lw=1)
    ax.set_xlabel("$p$ (Pa)")
    ax.set_ylabel("stress ratio")
    ax.legend(fontsize=5)
    save(fig, out)


def anisotropy_against_shear_path(fields, band, table, out):
    """Seed 001 fig. 5: |τ|/p and s_D = σ_D/p of every cell with p ≥ 100 Pa (the analyses' least) against the
    shear path l_γ = Δt γ̇; the envelope (a low quantile per bin of l_γ) with the lower bound
    μ_macro[1 − exp(−l_γ^α)] fitted to it (α free: solid; α = 1: dashed), and eq. 8 fitted to every cell
    (dotted)."""
    from ..fits.laws import stretched_exp

    f, entry, scene, row = _main(fields, band, table)
    cells, _, loaded = _loaded(f, entry, scene)
    l = an.shear_path(f, entry["window"])
    fig, axes = new_figure(1, 2, width=3.4, height=2.8)
    for ax, key, label in ((axes[0, 0], "tau", r"$|\tau|/p$"), (axes[0, 1], "s_D", r"$s_D = \sigma_D/p$")):
        values = cells[key] / cells["p"] if key == "tau" else cells[key]
        ax.plot(l[loaded], values[loaded], ".", color="C0", ms=2, alpha=0.6,
                label=f"cells, $p \\geq$ {entry['min_pressure']:g} Pa")
        ax.axhline(row["mu_macro"], color="k", lw=0.8)
        ax.set_xscale("log")
        ax.set_xlabel(r"shear path $l_\gamma = \Delta t\,\dot\gamma$")
        ax.set_ylabel(label)
    ax = axes[0, 1]
    env = entry["envelope"]
    ax.errorbar(env["l"], env["s_D"], env["err"], fmt="ks", ms=3, mfc="none", label="envelope (10 % quantile)")
    grid = np.geomspace(max(np.nanmin(l[loaded]), 1e-4), np.nanmax(l[loaded]), 200)
    fits = entry["fits"]
    ax.plot(grid, stretched_exp(grid, row["mu_macro"], 0.0, 1.0), "r--", lw=1, label=r"$\alpha$ = 1")
    for key, style, text in (("envelope", "-", r"$\alpha$ = {alpha:.2f}"),
                             ("relaxation", ":", r"eq. 8, $\alpha$ = {alpha:.2f}")):
        if key not in fits:
            continue
        values = {k: v["value"] for k, v in fits[key]["params"].items()}
        ax.plot(grid, stretched_exp(grid, **values), "r" + style, lw=1, label=fit_label(fits[key], text))
    ax.legend(fontsize=5)
    save(fig, out)


def band_by_height(band, kernels, table, out):
    """The band per height for every run (R_c(z), W(z); the main run's W corrected for the kernel,
    sqrt(W² − 2w²) from the kernel-width study), the 5/2 law's surface centre, and the surface band through
    the main run with its steady window shaded."""
    entries = read_json(band)["runs"]
    kern = read_json(kernels)
    frame = pd.read_csv(table)
    fig, axes = new_figure(1, 3, width=3.1, height=2.8)
    for k, e in enumerate(entries):
        rows = [r for r in e["heights"] if r["reliable"]]
        z = [r["z"] for r in rows]
        label = f"{e['run']}: f = {e['frequency']:g}/s, {np.degrees(e['wedge_angle']):.3g} deg"
        axes[0, 0].errorbar([r["Rc"] for r in rows], z, xerr=[r["Rc_err"] for r in rows], fmt="o-", ms=3, lw=0.8,
                            color=f"C{k}", label=label)
        axes[0, 1].errorbar([r["W"] for r in rows], z, xerr=[r["W_err"] for r in rows], fmt="o-", ms=3, lw=0.8,
                            color=f"C{k}", label=label)
        row = frame[frame["run"] == e["run"]].iloc[0]
        axes[0, 0].errorbar([row["Rc"]], [row["filling_height"]], xerr=[row["Rc_err"]], fmt="*", ms=8, color=f"C{k}")
    main = frame[frame["run"] == MAIN].iloc[0]
    axes[0, 0].plot([main["Rc_law"]], [main["filling_height"]], "kx", ms=8, label=r"$R_s[1-(H/R_s)^{5/2}]$")
    corrected = [c for c in kern["corrected"] if np.isfinite(c["W0"])]
    axes[0, 1].errorbar([c["W0"] for c in corrected], [c["z"] for c in corrected],
                        xerr=[c["W0_err"] for c in corrected], fmt="k^--", ms=3, lw=0.8, label="main, kernel-corrected")
    for ax, name in zip(axes[0, :2], ("$R_c$ (m)", "$W$ (m)")):
        ax.set_xlabel(name)
        ax.set_ylabel("$z$ (m)")
        ax.legend(fontsize=5)
    ax = axes[0, 2]
    e = next(e for e in entries if e["run"] == MAIN)
    t = [b["t"] for b in e["record"]]
    ax.errorbar(t, [b["Rc"] for b in e["record"]], [b["Rc_err"] for b in e["record"]], fmt="o-", ms=3, lw=0.8,
                label="$R_c$")
    ax.errorbar(t, [0.05 + b["W"] for b in e["record"]], [b["W_err"] for b in e["record"]], fmt="s-", ms=3, lw=0.8,
                label="0.05 m + $W$")
    ax.axhline(main["Rc_law"], color="k", ls=":", lw=0.8, label="5/2 law")
    ax.axvspan(e["t_from"], e["duration"], color="0.9", label="steady window")
    ax.set_xlabel("$t$ (s)")
    ax.set_ylabel("surface band (m)")
    ax.legend(fontsize=5)
    save(fig, out)


def kernel_width(kernels, out):
    """The kernel-width study: W² against w² per height (the band per height at each kernel width), the
    weighted line through them, its intercept W₀² and slope c (2 for a Gaussian kernel on an erf profile)."""
    kern = read_json(kernels)
    d = kern["d"]
    widths = np.array([s["width"] * d for s in kern["studies"]])
    fig, axes = new_figure(1, 2, width=3.4, height=2.8)
    ax = axes[0, 0]
    rows = kern["corrected"]
    for k, c in enumerate(rows[:: max(1, len(rows) // 6)]):
        W = np.array(c["W"])
        ax.plot(widths**2 * 1e6, W**2 * 1e6, "o", color=f"C{k}", ms=3, label=f"z = {1e3 * c['z']:.1f} mm")
        grid = np.linspace(0, widths.max() ** 2, 10)
        if np.isfinite(c["W0"]):
            ax.plot(grid * 1e6, (c["W0"] ** 2 + c["c"] * grid) * 1e6, "-", color=f"C{k}", lw=0.8)
    ax.set_xlabel("$w^2$ (mm$^2$)")
    ax.set_ylabel("$W^2$ (mm$^2$)")
    ax.legend(fontsize=5)
    ax = axes[0, 1]
    z = [c["z"] for c in rows]
    ax.errorbar([c["c"] for c in rows], z, xerr=[c["c_err"] for c in rows], fmt="o", ms=3)
    ax.axvline(2.0, color="k", ls=":", lw=0.8, label="Gaussian on erf: 2")
    ax.set_xlabel("slope $c$ of $W^2 = W_0^2 + c\\,w^2$")
    ax.set_ylabel("$z$ (m)")
    ax.legend(fontsize=5)
    save(fig, out)


def cost_accuracy(band, table, perf, out):
    """Speed against accuracy: R_c and W at the surface, μ_macro and α against the CPU seconds spent, along the
    main run's window (its first k of the blocks: CPU up to the block's end) and for the probes (rate, wedge)."""
    entries = {e["run"]: e for e in read_json(band)["runs"]}
    frame = pd.read_csv(table).set_index("run")
    seconds = {}
    for path in perf:
        record = read_json(path)
        seconds[Path(path).name.removesuffix(".perf.json")] = record.get("cpu_time_s", record["wall_time_s"])
    fig, axes = new_figure(1, 4, width=2.6, height=2.6)
    main = entries[MAIN]
    cpu = [seconds[MAIN] * s["t_end"] / main["duration"] for s in main["sub_windows"]]
    for ax, key, label in zip(axes[0, :3], ("Rc", "W", "mu_macro"), ("$R_c$ (m)", "$W$ (m)", r"$\mu_{macro}$")):
        ax.plot(cpu, [s[key] for s in main["sub_windows"]], "o-", ms=3, lw=0.8, label="main, growing window")
        ax.set_ylabel(label)
    for k, (name, e) in enumerate(entries.items()):
        row = frame.loc[name]
        for ax, key in zip(axes[0], ("Rc", "W", "mu_macro", "alpha")):
            ax.errorbar([seconds[name]], [row[key]], [row[f"{key}_err"]], fmt="s", color=f"C{k + 1}", ms=4,
                        label=f"{name}: {np.degrees(e['wedge_angle']):.3g} deg, f = {e['frequency']:g}/s")
    axes[0, 3].set_ylabel(r"$\alpha$ (envelope)")
    for ax in axes[0]:
        ax.set_xscale("log")
        ax.set_xlabel("CPU s")
    axes[0, 0].legend(fontsize=4.5)
    save(fig, out)
