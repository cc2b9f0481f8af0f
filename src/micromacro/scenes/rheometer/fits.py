"""The rheometer, its fits: the constitutive laws of one material's grid of steady runs (lmfit, with reliability).

Per p* level and over all levels at once: seed 000 eq. 6, μ(I) = μ_s + (μ₂ − μ_s)/(1 + I₀/I); per level, for
frictionless grains, seed 004's eqs. 10–11 (μ = μ₀ + a I^α, ν = ν₀ − b I^β; ν is the solid fraction φ).
Over the grid: the softness
correction μ(I, p*) = μ(I)[1 − (p*/p*₀)^½] (eq. 7) and φ(I, p*) in the multiplicative and additive forms
(eqs. 9 and 8). For 3D materials (the split-bottom spheres), seed 003's fabric laws: per level the deviator
F_dev(I) = F⁰ + (F⁽²⁾ − F⁰)/(1 + I_F0/I) (table 3's form), and over the grid that form with the softness
law F⁰(p*) = F^r[1 − (p*/p*_F)^β] (eq. 19) in it. Every fit is weighted by the points' standard errors where all are usable
(:func:`micromacro.analysis.fitting.usable_yerr`) and reports its own reliability.
"""
import numpy as np

from ...analysis.fitting import usable_yerr
from ...fits import fit


def _fit(law, frame, x, y, logger, label):
    yerr = usable_yerr(frame[y + "_err"].to_numpy())
    xs = tuple(frame[c].to_numpy() for c in x)
    report = fit(law, xs if len(xs) > 1 else xs[0], frame[y].to_numpy(), yerr=yerr,
                 columns={"x": list(x), "y": y, "yerr": None if yerr is None else y + "_err"})
    if logger is not None:
        logger.info("%s %s: %s", label, law, report.summary())
    return report.to_dict()


def material_fits(table, logger=None):
    """Fit reports of one material's rows of the steady table (module docstring): ``levels`` (p* -> law ->
    report), ``mu_I`` over every level at once (softness ignored) and, with two levels or more,
    ``mu_I_soft``, ``phi_mult``, ``phi_add`` over the whole grid; for spheres ``fdev_I`` per level and, with two
    levels or more, ``fdev_I_p`` over the grid."""
    frictionless = bool(np.all(table["frictional"] == 0)) if "frictional" in table else False
    spheres = bool(np.all(table["dim"] == 3)) if "dim" in table else False
    out = {"levels": {}}
    for pstar, level in table.groupby("pstar_nominal"):
        level = level.sort_values("I")
        laws = {"mu_I": _fit("mu_I", level, ("I",), "mu", logger, f"p* = {pstar:g}")}
        if frictionless:
            laws["mu_power"] = _fit("mu_power", level, ("I",), "mu", logger, f"p* = {pstar:g}")
            laws["nu_power"] = _fit("nu_power", level, ("I",), "phi", logger, f"p* = {pstar:g}")
        if spheres:
            laws["fdev_I"] = _fit("fdev_I", level, ("I",), "F_dev", logger, f"p* = {pstar:g}")
        out["levels"][f"{pstar:g}"] = laws
    out["mu_I"] = _fit("mu_I", table.sort_values("I"), ("I",), "mu", logger, "all levels")
    if table["pstar_nominal"].nunique() >= 2:
        out["mu_I_soft"] = _fit("mu_I_soft", table, ("I", "pstar"), "mu", logger, "grid")
        out["phi_mult"] = _fit("phi_mult", table, ("I", "pstar"), "phi", logger, "grid")
        out["phi_add"] = _fit("phi_add", table, ("I", "pstar"), "phi", logger, "grid")
        if spheres:
            out["fdev_I_p"] = _fit("fdev_I_p", table, ("I", "pstar"), "F_dev", logger, "grid")
    return out
