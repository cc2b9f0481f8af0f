"""Seed 004 (inertial shear of frictionless disks and pentagons, REFERENCE §S2): its numbers for disks (S2)
and for pentagons (S2b) and the comparisons with them.

Every number of the paper that the pipeline compares with or draws lives here; the rows of
``results/tables/s2_vs_paper.csv`` and ``s2b_vs_paper.csv`` are decided by
:func:`micromacro.analysis.verdict`.
"""
import numpy as np

from ..analysis import comparison_row, comparison_table
from ..fits.report import unreliable_note
from ..io.artifact import read_json

#: Eq. 10, μ = μ₀ + a I^α, and eq. 11, ν = ν₀ − b I^β, fitted by the paper for disks.
MU = {"mu0": 0.100, "a": 0.54, "alpha": 0.52}
NU = {"nu0": 0.8425, "b": 0.19, "beta": 0.71}
#: sin φ*₀: eq. 10's law fitted to sin φ* = q/p.
SIN_PHI_STAR0 = 0.099
#: Random close packing of the size law (value, error).
RCP = (0.8425, 0.0008)
#: Isostatic coordination z* of rigid frictionless disks, and the paper's z* at its lowest I (fig. 7).
Z_ISOSTATIC = 4.0
Z_STAR_LOWEST = (6.2e-6, 3.993)
#: Contact direction θ_c (deg) at small and at large I (fig. 11), with the I where the figure draws each.
THETA_C = {"small": (1e-5, 136.0), "large": (0.19, 145.2)}
#: Table 1 for disks (I; φ, φ*, θ₁ by eq. 7 and Mohr–Coulomb's θ₁ in degrees; Δ).
TABLE1 = [{"I": 6.2e-6, "phi": 5.7, "phi_star": 5.7, "delta": 0.02, "theta_1_eq7": 140.7, "theta_1_mc": 137.9},
          {"I": 0.19, "phi": 17.1, "phi_star": 17.7, "delta": 0.095, "theta_1_eq7": 143.3, "theta_1_mc": 143.9}]


#: Pentagons (S2b): eq. 10 and eq. 11 as fitted by the paper (μ₀ ± 0.002 from eq. 9; ν₀ ± 0.003; §3).
PENTAGON_MU = {"mu0": 0.180, "a": 0.39, "alpha": 0.52}
PENTAGON_NU = {"nu0": 0.854, "b": 0.19, "beta": 0.65}
#: The pentagons' random close packing (value, error): ν₀, which the paper finds equal to it (§3.2).
PENTAGON_RCP = (0.854, 0.003)
#: z₁*, z₂* (simple, double contacts per non-rattler) at the paper's lowest I, and the isostatic z₁* + 2 z₂* (§4.1).
PENTAGON_Z = {"I": 4.7e-5, "z1_star": 2.97, "z2_star": 1.50, "isostatic": 6.0}
#: θ_c (deg) at small and large I (fig. 11, REFERENCE §S2).
PENTAGON_THETA_C = {"small": (4.7e-5, 136.0), "large": (0.21, 146.0)}
#: Side–side contacts: k_ss at I = 10⁻² (fig. 12); quasistatic X_c (eq. 17), L_ss/N_ss and z₂/X_c (§4.3).
PENTAGON_SS = {"k_ss_at": (1e-2, 0.1), "X_c": 0.77, "loops_per_ss": 0.005, "z2_over_Xc": 1.81}
#: Table 1 for pentagons (I; φ, φ*, θ₁ by eq. 7 and Mohr–Coulomb's θ₁ in degrees; Δ).
PENTAGON_TABLE1 = [
    {"I": 4.7e-5, "phi": 10.2, "phi_star": 10.5, "delta": 0.025, "theta_1_eq7": 138.9, "theta_1_mc": 140.1},
    {"I": 0.21, "phi": 19.7, "phi_star": 20.1, "delta": 0.20, "theta_1_eq7": 149.5, "theta_1_mc": 144.9}]


def nearest_row(table, inertial_number):
    """The row of a steady table whose measured I is nearest ``inertial_number`` in log I."""
    return table.iloc[int(np.argmin(np.abs(np.log(table["I"].to_numpy() / inertial_number))))]


def table1(table, paper_rows=TABLE1):
    """Seed 004 table 1 (``paper_rows``: the disks' or the pentagons') at the measured I nearest each of the
    paper's two (:func:`nearest_row`), beside the paper's.

    Angles in degrees: φ = atan μ (eq. 3), φ* = asin(q/p) (eq. 4), θ₁ measured
    (major principal direction of the bulk stress), by eq. 7 and by
    Mohr–Coulomb (3π/4 + φ/2); Δ (eq. 5).
    """
    import pandas as pd

    rows = []
    for paper in paper_rows:
        r = nearest_row(table, paper["I"])
        rows.append({"source": "measured", "I": r["I"], "phi": np.degrees(np.arctan(r["mu"])),
                     "phi_err": np.degrees(r["mu_err"] / (1 + r["mu"] ** 2)),
                     "phi_star": np.degrees(np.arcsin(r["sin_phi_star"])), "delta": r["delta"],
                     "delta_err": r["delta_err"], "theta_1": np.degrees(r["theta_1"]),
                     "theta_1_eq7": np.degrees(r["theta_1_eq7"]), "theta_1_mc": np.degrees(r["theta_1_mc"])})
        rows.append({"source": "seed 004", **paper})
    return pd.DataFrame(rows)


def _fit_value(report, name):
    p = report["params"][name]
    return p["value"], p["stderr"] if p["stderr"] is not None else np.nan


def compare_with_paper(table, fits, rcp, probes, reference, rigid=()):
    """Rows of ``s2_vs_paper.csv`` (:func:`micromacro.analysis.comparison_table`) for every number seed 004
    reports for disks, each decided by :func:`micromacro.analysis.verdict` (uncertainty: one standard error;
    NaN when not estimable, which cannot agree; a number from an unreliable fit is ``unreliable``, and the
    reason is named in the quantity).

    Bounds: the issue's (μ₀ ± 0.01, ν₀ ± 0.005, α ± 0.1, z* ± 0.1), else
    stated per row. Quantities the paper gives at one I are compared at the
    measured I nearest it in log I (:func:`nearest_row`; named in the quantity),
    the isostatic z* at the lowest I reached.
    ``reference``: the study's ``kappa``, ``n_c`` and ``restitution``, whose
    probe the other probes are compared with (:func:`_probe_rows`); ``rigid``:
    the ``inertial_shear_rigid`` records (the lowest continued run repeated at a
    stiffer κ, each with its own reference), compared the same way.
    """
    t = table.sort_values("I")
    low, high = t.iloc[0], nearest_row(t, TABLE1[1]["I"])
    rcp_e = rcp["nu_p_err"] if rcp["nu_p_err"] is not None else np.nan
    nu0, nu0_e = _fit_value(fits["nu"], "nu0")

    def fitted(label, law, name, paper, bound, scale=1.0):
        value, err = _fit_value(fits[law], name)
        return comparison_row(label + unreliable_note(fits[law]), paper, scale * value, scale * err, bound,
                              unreliable=not fits[law]["reliable"])

    harmonic = np.abs(t["mu"] - t["mu_harmonic"]) / t["mu"]
    worst = harmonic.idxmax()
    rows = [
        fitted("mu0 (eq. 10 fit)", "mu", "mu0", MU["mu0"], 0.01),
        fitted("alpha (eq. 10 fit)", "mu", "alpha", MU["alpha"], 0.1),
        fitted("a (eq. 10 fit)", "mu", "a", MU["a"], 0.15),
        fitted("sin phi*_0 (eq. 10 law fitted to sin phi*)", "sin_phi_star", "mu0", SIN_PHI_STAR0, 0.01),
        fitted("nu0 (eq. 11 fit)", "nu", "nu0", NU["nu0"], 0.005),
        fitted("b (eq. 11 fit)", "nu", "b", NU["b"], 0.05),
        fitted("beta (eq. 11 fit)", "nu", "beta", NU["beta"], 0.15),
        comparison_row("nu_RCP (isotropic frictionless compression at sigma_yy)", RCP[0], rcp["nu_p"], rcp_e, 0.005),
        comparison_row("nu0 - nu_RCP (no dilatancy)", 0.0, nu0 - rcp["nu_p"], np.hypot(nu0_e, rcp_e), 0.005),
        _isostatic_row(low, rigid),
        fitted("z*_0 (eq. 11 form fitted to z*/4, times 4)", "z_star", "nu0", Z_ISOSTATIC, 0.1, scale=4.0),
        comparison_row(f"Delta at I = {high['I']:.3g} (paper: I = 0.19)", TABLE1[1]["delta"], high["delta"], high["delta_err"], 0.03),
        comparison_row(f"phi = atan mu at I = {high['I']:.3g} (deg; paper: I = 0.19)", TABLE1[1]["phi"],
                       np.degrees(np.arctan(high["mu"])), np.degrees(high["mu_err"] / (1 + high["mu"] ** 2)), 1.5),
        comparison_row(f"theta_1 at I = {high['I']:.3g} (deg; paper: eq. 7 at I = 0.19)", TABLE1[1]["theta_1_eq7"],
                       np.degrees(high["theta_1"]), np.degrees(high["theta_1_err"]), 3.0),
        comparison_row(f"theta_c at I = {high['I']:.3g} (deg; paper: large I)", THETA_C["large"][1], np.degrees(high["theta_c"]),
                       np.degrees(high["theta_c_err"]), 5.0),
        comparison_row(f"theta_c at I = {low['I']:.3g} (deg; paper: small I)", THETA_C["small"][1], np.degrees(low["theta_c"]),
                       np.degrees(low["theta_c_err"]), 5.0),
        comparison_row(f"|mu - mu_harmonic|/mu, worst I = {t.loc[worst, 'I']:.3g} (eq. 15 holds)", 0.0,
                       harmonic[worst], np.hypot(t.loc[worst, "mu_err"], t.loc[worst, "mu_harmonic_err"])
                       / t.loc[worst, "mu"], 0.15),
    ]
    rows += _probe_rows(probes, reference)
    for r in rigid:
        common = {"status": "ok", "n_c": reference["n_c"], "restitution": reference["restitution"],
                  "inertial_number": r["inertial_number"]}
        rows += _probe_rows([{**r["reference"], **common}, {**r, **common}], reference)
    return comparison_table(rows)


def _isostatic_row(lowest, rigid):
    """z* at the lowest I against the isostatic 4 of rigid grains: from the stiffest rigid-limit repeat of
    that run when there is one (z* of soft grains counts contacts that rigid ones would not close), else
    from the run at the study's κ, which the quantity then says is not the rigid limit."""
    if not rigid:
        return comparison_row(f"z* at the lowest I = {lowest['I']:.3g}, study's kappa (no rigid-limit repeat; "
                              "isostatic)", Z_ISOSTATIC, lowest["z_star"], lowest["z_star_err"], 0.1)
    stiff = max(rigid, key=lambda r: r["kappa"])
    return comparison_row(f"z* at the lowest I = {lowest['I']:.3g}, rigid limit (kappa = {stiff['kappa']:g} "
                          "repeat; isostatic)", Z_ISOSTATIC, stiff["z_star"], stiff["z_star_err"], 0.1)


def _probe_rows(probes, reference):
    """Rigid-limit, time-step and restitution checks: differences between a probe and the reference probe
    (the study's κ, n_c, e) that the paper's model (rigid grains, e = 0, exact dynamics) says vanish, for the
    probes that vary one of them towards that model (stiffer κ, smaller dt) or e at either side. Each difference
    is held to the precision the issue asks of that quantity (μ₀ ± 0.01, ν₀ ± 0.005, z* ± 0.1; polygons' probes
    also k_ss ± 0.03 and z₁* + 2 z₂* ± 0.2, S2b's bounds on them)."""
    ok = [p for p in probes if p["status"] == "ok"]
    keys = ("kappa", "n_c", "restitution")
    ref = next((p for p in ok if all(p[k] == reference[k] for k in keys)), None)
    if ref is None:
        return []
    rows = []
    for p in ok:
        varied = [k for k in keys if p[k] != ref[k]]
        if len(varied) != 1 or (varied[0] in ("kappa", "n_c") and p[varied[0]] < ref[varied[0]]):
            continue
        key = varied[0]
        checks = (("mu", 0.01), ("nu", 0.005), ("z_star", 0.1))  # the bounds on mu0, nu0, z*
        checks += (("k_ss", 0.03), ("z12", 0.2)) if "k_ss" in p and "k_ss" in ref else ()  # polygons: S2b's bounds
        for name, bound in checks:
            rows.append(comparison_row(
                f"{name}({key} = {p[key]:g}) - {name}({key} = {ref[key]:g}) at I = {p['inertial_number']:g}",
                0.0, p[name] - ref[name], np.hypot(p[name + "_err"], ref[name + "_err"]), bound))
    return rows


def s2_vs_paper(table, fits, rcp, probes, cfg, rigid=()):
    """``s2_vs_paper.csv`` from the artifacts: the steady table, its fits, the RCP record, the probes and the
    rigid-limit repeats; ``cfg``: the ``inertial_shear`` keys naming the reference probe (``contact``,
    ``integration``)."""
    import pandas as pd

    from ..scenes.inertial_shear import reference

    reports, record = read_json(fits)["fits"], read_json(rcp)
    probes, rigid = [read_json(p) for p in probes], [read_json(p) for p in rigid]
    return compare_with_paper(pd.read_csv(table), reports, record, probes, reference(cfg), rigid)


def s2_table1_angles(table):
    """``s2_table1_angles.csv``: :func:`table1` of the steady table."""
    import pandas as pd

    return table1(pd.read_csv(table))


def s2b_table1_angles(table):
    """``s2b_table1_angles.csv``: :func:`table1` of S2b's steady table against the pentagons' table 1."""
    import pandas as pd

    return table1(pd.read_csv(table), PENTAGON_TABLE1)


def compare_pentagons(table, fits, rcp, disks=None, disk_fits=None, probes=(), reference=None):
    """Rows of ``s2b_vs_paper.csv`` for the numbers seed 004 reports for pentagons (verdicts as
    :func:`compare_with_paper`).

    Bounds, fixed before the data: S2's for the laws (μ₀ ± 0.01, α ± 0.1, a ± 0.15, ν₀ ± 0.005, b ± 0.05,
    β ± 0.15), Δ ± 0.03, φ ± 1.5°, θ₁ ± 3°, θ_c ± 5°, eq. 15 within 15 %; z₁* ± 0.2, z₂* ± 0.1 and
    z₁* + 2 z₂* ± 0.2 (S2's z* ± 0.1 per constraint); k_ss ± 0.03; X_c ± 0.1; L_ss/N_ss ± 0.005;
    z₂/X_c ± 0.15; μ_sv/μ ± 0.15 (the paper: μ_sv ≈ 0 below I = 10⁻³); eq. 18 on every snapshot exactly, and
    no snapshot with a cluster winding round the cell (the paper: none spans the packing).
    Quantities given at one I are compared at the measured I nearest it in log I (named in the quantity);
    the quasistatic ones at the lowest I reached, which the quantity names. ``disks``, ``disk_fits``: S2's
    steady table and fit reports, for the comparisons of pentagons with disks (μ₀ larger by 0.08 ± 0.02;
    μ and ν nearly equal at I ≈ 0.2: ± 0.03 and ± 0.01). ``probes``, ``reference``: S2b's stability probes
    and the study's κ, n_c, e, compared as S2's (:func:`_probe_rows`).
    """
    t = table.sort_values("I")
    low, high = t.iloc[0], nearest_row(t, PENTAGON_TABLE1[1]["I"])
    mid = nearest_row(t, PENTAGON_SS["k_ss_at"][0])
    rcp_e = rcp["nu_p_err"] if rcp["nu_p_err"] is not None else np.nan
    nu0, nu0_e = _fit_value(fits["nu"], "nu0")
    at_low = f"at the lowest I = {low['I']:.3g} (paper: quasistatic)"

    def fitted(label, law, name, paper, bound):
        value, err = _fit_value(fits[law], name)
        return comparison_row(label + unreliable_note(fits[law]), paper, value, err, bound,
                              unreliable=not fits[law]["reliable"])

    def measured(label, paper, row, name, bound, scale=1.0):
        return comparison_row(label, paper, scale * row[name], scale * row[name + "_err"], bound)

    harmonic = np.abs(t["mu"] - t["mu_harmonic"]) / t["mu"]
    worst = harmonic.idxmax()
    z12_err = np.hypot(low["z1_star_err"], 2 * low["z2_star_err"])
    rows = [
        fitted("mu0 (eq. 10 fit)", "mu", "mu0", PENTAGON_MU["mu0"], 0.01),
        fitted("alpha (eq. 10 fit)", "mu", "alpha", PENTAGON_MU["alpha"], 0.1),
        fitted("a (eq. 10 fit)", "mu", "a", PENTAGON_MU["a"], 0.15),
        fitted("nu0 (eq. 11 fit)", "nu", "nu0", PENTAGON_NU["nu0"], 0.005),
        fitted("b (eq. 11 fit)", "nu", "b", PENTAGON_NU["b"], 0.05),
        fitted("beta (eq. 11 fit)", "nu", "beta", PENTAGON_NU["beta"], 0.15),
        comparison_row("nu_RCP of pentagons (isotropic frictionless compression at sigma_yy)", PENTAGON_RCP[0],
                       rcp["nu_p"], rcp_e, 0.005),
        comparison_row("nu0 - nu_RCP (no dilatancy)", 0.0, nu0 - rcp["nu_p"], np.hypot(nu0_e, rcp_e), 0.005),
        measured(f"z1* {at_low}", PENTAGON_Z["z1_star"], low, "z1_star", 0.2),
        measured(f"z2* {at_low}", PENTAGON_Z["z2_star"], low, "z2_star", 0.1),
        comparison_row(f"z1* + 2 z2* {at_low}, isostatic", PENTAGON_Z["isostatic"], low["z12"], z12_err, 0.2),
        measured(f"Delta at I = {high['I']:.3g} (paper: I = 0.21)", PENTAGON_TABLE1[1]["delta"], high, "delta", 0.03),
        comparison_row(f"phi = atan mu at I = {high['I']:.3g} (deg; paper: I = 0.21)", PENTAGON_TABLE1[1]["phi"],
                       np.degrees(np.arctan(high["mu"])), np.degrees(high["mu_err"] / (1 + high["mu"] ** 2)), 1.5),
        measured(f"theta_1 at I = {high['I']:.3g} (deg; paper: eq. 7 at I = 0.21)", PENTAGON_TABLE1[1]["theta_1_eq7"],
                 high, "theta_1", 3.0, np.degrees(1.0)),
        measured(f"theta_c at I = {high['I']:.3g} (deg; paper: large I)", PENTAGON_THETA_C["large"][1], high, "theta_c",
                 5.0, np.degrees(1.0)),
        measured(f"theta_c {at_low} (deg; paper: small I)", PENTAGON_THETA_C["small"][1], low, "theta_c", 5.0,
                 np.degrees(1.0)),
        comparison_row(f"|mu - mu_harmonic|/mu, worst I = {t.loc[worst, 'I']:.3g} (eq. 15 holds)", 0.0,
                       harmonic[worst], np.hypot(t.loc[worst, "mu_err"], t.loc[worst, "mu_harmonic_err"])
                       / t.loc[worst, "mu"], 0.15),
        measured(f"k_ss at I = {mid['I']:.3g} (paper: 0.1 at I = 0.01)", PENTAGON_SS["k_ss_at"][1], mid, "k_ss", 0.03),
        comparison_row(f"mu_sv/mu {at_low} (paper: mu_sv ~ 0 below I = 1e-3)", 0.0, low["mu_sv"] / low["mu"],
                       low["mu_sv_err"] / low["mu"], 0.15),
        measured(f"X_c {at_low} (eq. 17)", PENTAGON_SS["X_c"], low, "X_c", 0.1),
        measured(f"L_ss/N_ss {at_low} (eq. 19)", PENTAGON_SS["loops_per_ss"], low, "loops_per_ss", 0.005),
        measured(f"z2/X_c {at_low} (side-side contacts per clustered grain)", PENTAGON_SS["z2_over_Xc"], low,
                 "z2_over_Xc", 0.15),
        comparison_row("runs where N_ss + L_ss = N_b + N_c failed on a snapshot (eq. 18)", 0.0,
                       float(np.sum(~t["identity_ok"].astype(bool))), 0.0, 0.5),
        comparison_row("snapshots with a side-side cluster winding round the cell (paper: no cluster spans the packing)",
                       0.0, float(t["spanning_snapshots"].sum()), 0.0, 0.5),
    ]
    if disks is not None:
        d = disks.sort_values("I")
        mu0_d, mu0_d_e = _fit_value(disk_fits["mu"], "mu0")
        mu0_p, mu0_p_e = _fit_value(fits["mu"], "mu0")
        dh = nearest_row(d, high["I"])
        rows += [
            comparison_row("mu0(pentagons) - mu0(disks) (eq. 10 fits)", PENTAGON_MU["mu0"] - MU["mu0"], mu0_p - mu0_d,
                           np.hypot(mu0_p_e, mu0_d_e), 0.02, unreliable=not (fits["mu"]["reliable"]
                                                                              and disk_fits["mu"]["reliable"])),
            comparison_row(f"mu(pentagons, I = {high['I']:.3g}) - mu(disks, I = {dh['I']:.3g}) (paper: nearly equal "
                           "at I ~ 0.2)", 0.0, high["mu"] - dh["mu"], np.hypot(high["mu_err"], dh["mu_err"]), 0.03),
            comparison_row(f"nu(pentagons, I = {high['I']:.3g}) - nu(disks, I = {dh['I']:.3g}) (paper: nearly equal "
                           "for I >= 1e-2)", 0.0, high["nu"] - dh["nu"], np.hypot(high["nu_err"], dh["nu_err"]), 0.01),
        ]
    if reference is not None:
        rows += _probe_rows(list(probes), reference)
    return comparison_table(rows)


def s2b_vs_paper(table, fits, rcp, probes, cfg, disks=None, disk_fits=None):
    """``s2b_vs_paper.csv`` from the artifacts: S2b's steady table, its fits, RCP record and probes, and (where
    S2 is enabled) S2's steady table and fits (:func:`compare_pentagons`); ``cfg``: the ``polygon_shear`` keys
    naming the reference probe."""
    import pandas as pd

    from ..scenes.inertial_shear import reference

    return compare_pentagons(pd.read_csv(table), read_json(fits)["fits"], read_json(rcp),
                             None if disks is None else pd.read_csv(disks),
                             None if disk_fits is None else read_json(disk_fits)["fits"],
                             [read_json(p) for p in probes], reference(cfg))
