"""Seed 000 (local rheology of the split-bottom cell, REFERENCE §S3): its laws' numbers, and the rheometer's
comparisons — with the papers whose grains it shears (seeds 000, 002, 004) and with the scenes themselves.

Seed 000's μ₀ 0.15, μ_∞ 0.42, I₀ 0.06, p*₀ 0.9, φ_c 0.648, I_φ 0.85, p_φ 0.33 belong to the split-bottom
spheres with the contact friction μ_p = 0.01 of its simulations (seed 000: "the very small coefficient of
particle contact friction µp = 0.01"): the rheometer's material of S3's grains with that μ_p
(:func:`paper_spheres`) carries those rows. The material difference is stated in each row: seed 000 fits
its laws to the cells of a split-bottom band (I ≲ 0.1, p* ≲ 10⁻², gravity-driven), the rheometer shears
the same grains homogeneously over I = 3·10⁻³ … 0.3 and p* = 10⁻³ … 10⁻¹. Seed 003's β of the fabric's
softness law (eq. 19) is compared too (its F_dev and p*_F depend on the fabric's normalisation and the
definition of p*, which the seed does not print). The 2D materials' rows: seed 004's μ₀ and ν₀ for the
frictionless disks (S2's grains), seed 002's table-2 μ_e(I) curve for the frictional disks (S1's grains) at
S1's I values, and seed 004's Δ at I = 0.19, which S2's walled cell misses: measured here without walls, it
says whether the miss follows the walls or the grains and their contact law.
"""
import numpy as np

from ..analysis import comparison_row, comparison_table
from ..fits.report import unreliable_note
from ..io.artifact import read_json
from ..scenes.rheometer.analysis import grid_rows
from . import seed002, seed004

#: Seed 000 eqs. 6–9 fitted to the band of the split-bottom cell (3D spheres).
LAWS = {"mu_I": {"mu_s": 0.15, "mu_2": 0.42, "I0": 0.06}, "pstar0": 0.9,
        "phi_mult": {"phi_c": 0.648, "I_phi": 0.85, "p_phi": 0.33},
        "phi_add": {"phi_c": 0.65, "I_phi": 1.2, "p_phi": 0.48}}
#: Seed 000's contact friction (μ_p of its simulations).
PAPER_MU_P = 0.01
#: Seed 003 eq. 19: the exponent of the fabric's softness law.
FDEV_BETA = 0.5
#: Bounds of the sphere rows, fixed before the μ_p = 0.01 grid's results were seen (a first frictionless
#: level had been run): μ₀ ± 0.02 (S3's μ_macro bound),
#: μ_∞ ± 0.05 and I₀ ± 30 % (the extrapolated and cross-over ends of a fit over I ≤ 0.3), p*₀ ± 50 % (p* ≤ 0.1
#: moves μ by at most a third, so p*₀ is loosely pinned), φ_c ± 0.01, I_φ and p_φ ± 30 %, β ± 0.15.
SPHERE_BOUNDS = {"mu_s": (0.02, False), "mu_2": (0.05, False), "I0": (0.3, True), "pstar0": (0.5, True),
                 "phi_c": (0.01, False), "I_phi": (0.3, True), "p_phi": (0.3, True), "beta": (0.15, False)}
#: What each scene's steady table calls the rheometer's quantities (μ, φ and, where measured, Δ).
SCENE_COLUMNS = {"plane_shear": {"mu": "mu_e", "phi": "phi"},
                 "inertial_shear": {"mu": "mu", "phi": "nu", "delta": "delta"},
                 "split_bottom": {"mu": "mu_macro"}}
#: The columns of a scene's I and p* where they are not ``I`` and 1/κ (S3: the band's median cell).
SCENE_STATE = {"split_bottom": ("I_band_median", "pstar_band_median")}


def error_of(frame, column):
    """The ``<column>_err`` of a steady table, NaN where the table gives no error for it."""
    name = column + "_err"
    return frame[name].to_numpy() if name in frame else np.full(len(frame), np.nan)


def grid_levels(table, material):
    """The rheometer rows of ``material`` (no probes) by p* level, each sorted by I: {p*: rows}."""
    rows = grid_rows(table, material)
    return {pstar: level.sort_values("I") for pstar, level in rows.groupby("pstar_nominal")}


def stiffest_level(table, material):
    """The rheometer rows of ``material`` (no probes) at its stiffest p* level, sorted by I."""
    levels = grid_levels(table, material)
    return levels[min(levels)]


def nearest_level(levels, pstar):
    """Of ``levels`` (:func:`grid_levels`), the one nearest ``pstar`` in log p* (the stiffest where ``pstar`` is
    NaN)."""
    if not np.isfinite(pstar):
        return levels[min(levels)]
    return levels[min(levels, key=lambda p: abs(np.log(p / pstar)))]


def interpolate(level, column, inertial):
    """The rheometer's ``column`` at ``inertial``: linear in log I between its two neighbouring points, with
    the error of that weighted sum; NaN outside the level's I range."""
    i = level["I"].to_numpy()
    if not i[0] <= inertial <= i[-1]:
        return np.nan, np.nan
    k = int(np.clip(np.searchsorted(i, inertial), 1, len(i) - 1))
    w = np.log(inertial / i[k - 1]) / np.log(i[k] / i[k - 1])
    y, e = level[column].to_numpy(), level[column + "_err"].to_numpy()
    return float((1 - w) * y[k - 1] + w * y[k]), float(np.hypot((1 - w) * e[k - 1], w * e[k]))


def scene_state(name, frame, cfg):
    """(I, p*) of every steady point of scene ``name``: its ``I`` and its contact law's 1/κ (S1, S2), or the
    columns of :data:`SCENE_STATE` (S3: the band's median cell)."""
    if name in SCENE_STATE:
        i, p = SCENE_STATE[name]
        return frame[i].to_numpy(), frame[p].to_numpy()
    kappa = cfg["materials"][name]["properties"]["contact"]["kappa"] if cfg else np.nan
    return frame["I"].to_numpy(), np.full(len(frame), 1.0 / kappa)


def consistency(table, fits, scenes, cfg=None):
    """``rheometer_consistency.csv``: every steady point of the scenes whose grains the rheometer shears beside
    the rheometer at the same I, on its p* level nearest the point's own p* (:func:`scene_state`), and their
    difference.

    ``scenes``: the scenes' steady tables (``results/fits/<scene>/steady.csv``). Columns: scene, quantity,
    I, p_star_scene, p_star_rheometer, scene value and error, rheometer value and error, difference, its σ
    and difference/σ.
    """
    import pandas as pd
    from pathlib import Path

    rheo = pd.read_csv(table)
    rows = []
    for path in scenes:
        name = Path(path).parent.name
        scene = pd.read_csv(path)
        inertial, pstar = scene_state(name, scene, cfg)
        levels = grid_levels(rheo, name)
        for quantity, column in SCENE_COLUMNS[name].items():
            errors = error_of(scene, column)
            for k, (_, r) in enumerate(scene.iterrows()):
                level = nearest_level(levels, pstar[k])
                value, err = interpolate(level, quantity, inertial[k])
                diff, sig = r[column] - value, np.hypot(errors[k], err)
                rows.append({"scene": name, "quantity": quantity, "I": inertial[k], "pstar_scene": pstar[k],
                             "pstar_rheometer": float(level["pstar"].mean()), "scene_value": r[column],
                             "scene_err": errors[k], "rheometer": value, "rheometer_err": err,
                             "difference": diff, "difference_err": sig, "z": diff / sig if sig > 0 else np.nan})
    return pd.DataFrame(rows)


def paper_spheres(cfg):
    """The rheometer's material that is seed 000's (S3's spheres with μ_p = :data:`PAPER_MU_P`), or None."""
    for name, grid in cfg["materials"].items():
        props = grid["properties"]
        if props["scene"] == "split_bottom" and props["contact"].get("mu", 0.0) == PAPER_MU_P:
            return name
    return None


def _fitted(report, name):
    p = report["params"][name]
    return p["value"], p["stderr"] if p["stderr"] is not None else np.nan


def sphere_rows(report, name):
    """Seed 000's laws (eqs. 7 and 9) and seed 003's β (eq. 19) against the fits of material ``name``, seed
    000's spheres (:func:`paper_spheres`), with :data:`SPHERE_BOUNDS`."""
    note = f" ({name}: homogeneous shear; seed 000 fits a split-bottom band)"
    rows = []
    for law, names, paper in (("mu_I_soft", ("mu_s", "mu_2", "I0"), LAWS["mu_I"]),
                              ("mu_I_soft", ("pstar0",), {"pstar0": LAWS["pstar0"]}),
                              ("phi_mult", ("phi_c", "I_phi", "p_phi"), LAWS["phi_mult"]),
                              ("fdev_I_p", ("beta",), {"beta": FDEV_BETA})):
        fitted = report.get(law)
        for param in names:
            bound, relative = SPHERE_BOUNDS[param]
            value, err = _fitted(fitted, param) if fitted else (np.nan, np.nan)
            source = "seed 003 eq. 19" if law == "fdev_I_p" else f"seed 000 eq. {7 if law == 'mu_I_soft' else 9}"
            rows.append(comparison_row(f"spheres mu_p = {PAPER_MU_P:g} {param} ({source}){note}"
                                       + (unreliable_note(fitted) if fitted else " (not fitted)"), paper[param], value,
                                       err, bound, relative=relative, unreliable=not (fitted and fitted["reliable"])))
    return rows


def rheometer_vs_paper(table, fits, cfg):
    """``rheometer_vs_paper.csv`` (module docstring). Bounds: the spheres' :data:`SPHERE_BOUNDS`; those of the
    papers' own tables for the disks: μ₀ ± 0.01 and ν₀ ± 0.005 (s2_vs_paper), μ_e(I) ± 10 % of the table-2 curve
    (s1_vs_paper)."""
    import pandas as pd

    rheo = pd.read_csv(table)
    reports = read_json(fits)["materials"]
    rows = []
    spheres = paper_spheres(cfg)
    if spheres in reports:
        rows += sphere_rows(reports[spheres], spheres)
    if "inertial_shear" in reports:
        levels = reports["inertial_shear"]["levels"]
        stiff = min(levels, key=float)
        for law, name, paper, bound in (("mu_power", "mu0", seed004.MU["mu0"], 0.01),
                                        ("nu_power", "nu0", seed004.NU["nu0"], 0.005)):
            report = levels[stiff][law]
            value, err = _fitted(report, name)
            rows.append(comparison_row(f"frictionless disks {name} (seed 004 eq. {10 if law == 'mu_power' else 11}, "
                                       f"p* = {stiff})" + unreliable_note(report), paper, value, err, bound,
                                       unreliable=not report["reliable"]))
        level = stiffest_level(rheo, "inertial_shear")
        high = level.iloc[int(np.argmin(np.abs(np.log(level["I"].to_numpy() / seed004.TABLE1[1]["I"]))))]
        rows.append(comparison_row(f"frictionless disks Delta at I = {high['I']:.3g} without walls (paper: I = 0.19; "
                                   "s2_vs_paper's bound)", seed004.TABLE1[1]["delta"], high["delta"], high["delta_err"],
                                   0.03))
    if "plane_shear" in reports:
        level = stiffest_level(rheo, "plane_shear")
        for _, r in level.iterrows():
            if not seed002.I_RANGE[0] * 0.5 <= r["I"] <= 0.2:
                continue
            rows.append(comparison_row(f"frictional disks mu at I = {r['I']:.4f} (p* = {r['pstar_nominal']:g}) vs seed 002 "
                                       "table-2 mu_e curve", seed002.mu_of_I(r["I"], seed002.TABLE2["mu_e"]), r["mu"],
                                       r["mu_err"], bound=0.1, relative=True))
    return comparison_table(rows)
