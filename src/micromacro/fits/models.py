"""lmfit models of the laws and the registry of their short, stable names.

This module owns the second layer of the fits (after lmfit's
``lineshapes``/``models`` split): a :class:`Law` row per registered law -- its
function from :mod:`micromacro.fits.laws`, independent variables, formula,
source, parameter bounds, domain and a guess -- and :class:`LawModel`, the thin
``lmfit.Model`` that turns a row into parameter hints and a ``guess(data, x)``.
Guesses use the data only (never the papers' values): linear parameters come
from least squares, nonlinear ones from a scan over a grid spanned by the data
(variable projection), so they are deterministic and need no starting point.
"""
import functools
import inspect
import itertools
from dataclasses import dataclass, field
from typing import Callable, Mapping

import numpy as np

from micromacro.fits import laws

INF = np.inf
POSITIVE = (0.0, INF)
FREE = (-INF, INF)
FRACTION = (0.0, 1.0)
EXPONENTS = np.geomspace(0.05, 4.0, 48)


@dataclass(frozen=True)
class Law:
    """One registered law.

    Attributes
    ----------
    name : str
        Short stable name (``mu_I``), used by the CLI and in reports.
    func : callable
        The pure function of :mod:`micromacro.fits.laws`.
    x : tuple of str
        Names of the independent variables, in the order the CLI's ``--x`` takes them.
    formula, source : str
        Plain-text equation and its source (seed file, equation number).
    bounds : mapping of str to (float, float)
        Parameter bounds (parameter hints).
    domain : mapping of str to (float, float)
        Closed interval of each independent variable on which the law is finite.
    guess : callable
        ``guess(y, *x, **fixed) -> tuple`` of initial values in parameter order.
    fixed : mapping of str to float
        Parameters held fixed by default, making a variant of a law (a caller's
        ``fix`` may set them to other values).
    needs_fix : tuple of str
        Parameters that a single curve cannot separate from the others: a fit
        leaving them free is reported unreliable.
    """

    name: str
    func: Callable
    x: tuple
    formula: str
    source: str
    bounds: Mapping
    domain: Mapping
    guess: Callable
    fixed: Mapping = field(default_factory=dict)
    needs_fix: tuple = ()

    @property
    def params(self):
        """Parameter names, in the order of the function's signature."""
        return tuple(p for p in inspect.signature(self.func).parameters if p not in self.x)

    def model(self):
        """A fresh :class:`LawModel` of this law."""
        return _law_model_class()(self)


@functools.cache
def _law_model_class():
    """:class:`LawModel`, defined on first use: it subclasses ``lmfit.Model``, and importing lmfit costs 0.7 s,
    which every figure job that only reads a law's formula would pay."""
    import lmfit

    class LawModel(lmfit.Model):
        """``lmfit.Model`` of a :class:`Law`: its bounds as hints and a data-driven ``guess``."""

        def __init__(self, law, **kws):
            self.law = law
            super().__init__(law.func, independent_vars=list(law.x), name=law.name, **kws)
            for name in law.params:
                lo, hi = law.bounds[name]
                self.set_param_hint(name, min=lo, max=hi)

        def guess(self, data, x, **fixed):
            """Initial parameters from the data.

            Parameters
            ----------
            data : array_like, shape (n,)
                Dependent variable.
            x : array_like, shape (n,), or sequence of such (one per independent variable)
                Independent variable(s), in the order of ``law.x``.
            **fixed : float
                Known parameter values; they are used as given and inform the others.
            """
            xs = [np.asarray(x, dtype=float)] if len(self.law.x) == 1 else [np.asarray(c, dtype=float) for c in x]
            values = self.law.guess(np.asarray(data, dtype=float), *xs, **fixed)
            params = self.make_params()
            for name, value in zip(self.law.params, values):
                par = params[name]
                par.value = fixed[name] if name in fixed else _inside(value, par.min, par.max)
            return params

    return LawModel


def __getattr__(name):
    """``LawModel`` (module attribute, built on first access: :func:`_law_model_class`)."""
    if name == "LawModel":
        return _law_model_class()
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def _inside(value, lo, hi):
    """``value`` moved strictly inside [lo, hi] (a start on a bound stalls the minimiser)."""
    value = float(value) if np.isfinite(value) else 1.0
    finite = [abs(v) for v in (value, lo, hi) if np.isfinite(v)]
    margin = 1e-3 * (hi - lo if np.isfinite(hi - lo) else max(finite + [1e-3]))
    return float(np.clip(value, lo + margin, hi - margin))


def _scan(y, design, *grids):
    """Variable projection: the grid point whose linear least-squares fit is best.

    ``design(*point)`` returns the (n, k) matrix of the linear parameters at one
    combination of the nonlinear ones; returns ``(point, coefficients)``.
    """
    best = None
    for point in itertools.product(*grids):
        a = design(*point)
        coef = np.linalg.lstsq(a, y, rcond=None)[0]
        sse = float(np.sum((y - a @ coef) ** 2))
        if np.isfinite(sse) and (best is None or sse < best[0]):
            best = (sse, point, coef)
    return best[1], best[2]


def _linear(y, *columns):
    return np.linalg.lstsq(np.column_stack(columns), y, rcond=None)[0]


def _log_grid(x, below=0.1, above=10.0, n=41):
    """Log-spaced grid from ``below`` x the smallest positive x to ``above`` x the largest."""
    pos = x[x > 0]
    return np.geomspace(pos.min() * below, pos.max() * above, n) if pos.size else np.geomspace(1e-3, 1.0, n)


def _recip(c, beyond):
    """1/c for a positive slope; ``beyond`` (a scale past the data) otherwise."""
    return 1.0 / c if c > 0 else beyond


def _angle(c_cos, c_sin):
    """theta0 in [0, pi) of c_cos cos 2 theta + c_sin sin 2 theta = A cos 2(theta - theta0)."""
    return float(np.mod(0.5 * np.arctan2(c_sin, c_cos), np.pi))


def _guess_mu_I(y, I, **_):
    ones = np.ones_like(I)
    (I0,), (lo, hi) = _scan(y, lambda I0: np.column_stack([ones - I / (I + I0), I / (I + I0)]), _log_grid(I))
    return lo, hi, I0


def _guess_mu_I_soft(y, I, pstar, **_):
    pmax = max(pstar.max(), np.finfo(float).tiny)
    root = np.sqrt(pstar / pmax)  # c = (pmax / pstar0)^(1/2) is scanned over (0, 1)
    (I0, c), (lo, hi) = _scan(
        y,
        lambda I0, c: np.column_stack([(1 - I / (I + I0)) * (1 - c * root), I / (I + I0) * (1 - c * root)]),
        _log_grid(I, n=25),
        np.linspace(0.02, 0.98, 25),
    )
    return lo, hi, I0, pmax / c**2


def _guess_power(sign):
    def guess(y, I, **_):
        (alpha,), (base, pref) = _scan(y, lambda e: np.column_stack([np.ones_like(I), sign * I**e]), EXPONENTS)
        return base, pref, alpha

    return guess


def _guess_mu_tail(y, I, mu0=None, **_):
    mu0 = float(y[np.argmax(I)]) if mu0 is None else mu0
    intercept, slope = _linear(y, np.ones_like(I), np.log(I))
    if slope * mu0 <= 0:
        return mu0, 1e-3, I.max()
    alpha = slope / mu0
    return mu0, alpha, float(np.exp(min((1 - intercept / mu0) / alpha, 700.0)))


def _guess_phi(multiplicative):
    def guess(y, I, pstar, **_):
        c0, cp, cI = _linear(y, np.ones_like(I), pstar, I)
        scale = c0 if multiplicative else 1.0
        return c0, scale * _recip(cp, 100 * pstar.max()), scale * _recip(-cI, 100 * I.max())

    return guess


def _guess_nu_p(y, pstar, **_):
    c0, c1 = _linear(y, np.ones_like(pstar), pstar)
    return c0, _recip(c1, 100 * pstar.max())


def _guess_fdev_p(y, pstar, **_):
    (beta,), (F_r, c1) = _scan(y, lambda e: np.column_stack([np.ones_like(pstar), pstar**e]), EXPONENTS)
    ratio = -F_r / c1 if c1 != 0 else -1.0
    return F_r, ratio ** (1 / beta) if ratio > 0 else 10 * pstar.max(), beta


def _guess_fdev_I_p(y, I, pstar, **_):
    pmax = max(pstar.max(), np.finfo(float).tiny)
    (I_F0, p_F, beta), (F_r, F2) = _scan(
        y,
        lambda I_F0, p_F, beta: np.column_stack([(1 - I / (I + I_F0)) * (1 - (pstar / p_F) ** beta), I / (I + I_F0)]),
        _log_grid(I, n=15),
        np.geomspace(1.05 * pmax, 1e4 * pmax, 15),
        EXPONENTS[::3],
    )
    return F_r, p_F, beta, F2, I_F0


def _guess_mu_fabric(y, F_dev, **_):
    return tuple(_linear(y, np.ones_like(F_dev), F_dev))


def _guess_stretched_exp(y, l, **_):
    def design(alpha):
        decay = np.exp(-(l**alpha))
        return np.column_stack([1 - decay, decay])

    (alpha,), (mu, s0) = _scan(y, design, EXPONENTS)
    return mu, s0, alpha


def _guess_erf_band(y, r, **_):
    span = max(np.ptp(r), np.finfo(float).tiny)
    (Rc, W), _ = _scan(
        y,
        lambda Rc, W: laws.erf_band(r, Rc, W)[:, None],
        np.linspace(r.min(), r.max(), 41),
        np.geomspace(span / 200, span, 25),
    )
    return Rc, W


def _guess_force_pdf(y, f, **_):
    (f0, omega), (amplitude,) = _scan(
        y, lambda f0, w: laws.force_pdf(f, f0, w, 1.0)[:, None], _log_grid(f, 0.5, 2.0, 30), EXPONENTS
    )
    return f0, omega, amplitude


def _guess_fourier_contact(y, theta, **_):
    c0, cc, cs = _linear(y, np.ones_like(theta), np.cos(2 * theta), np.sin(2 * theta)) * (2 * np.pi)
    return np.hypot(cc, cs) / c0, _angle(cc, cs)


def _guess_fourier_normal(y, theta, **_):
    c0, cc, cs = _linear(y, np.ones_like(theta), np.cos(2 * theta), np.sin(2 * theta))
    return c0, np.hypot(cc, cs) / c0, _angle(cc, cs)


def _guess_fourier_tangential(y, theta, fbar=None, **_):
    cs, cc = _linear(y, np.sin(2 * theta), np.cos(2 * theta))
    amplitude = np.hypot(cs, cc)
    fbar = amplitude if fbar is None else fbar
    return fbar, amplitude / fbar, _angle(-cs, cc)


_I = {"I": (0.0, INF)}
_P = {"pstar": (0.0, INF)}
_ANGLE = {"theta": FREE}
_MU_I = "mu_s + (mu_2 - mu_s) / (1 + I0/I)"

LAWS = {
    law.name: law
    for law in (
        Law("mu_I", laws.mu_I, ("I",), f"mu = {_MU_I}", "seed 000 eq. 6; seed 002 eq. 8; seed 003 eq. 21",
            {"mu_s": POSITIVE, "mu_2": POSITIVE, "I0": POSITIVE}, _I, _guess_mu_I),
        Law("mu_power", laws.mu_power, ("I",), "mu = mu0 + a I^alpha", "seed 004 eq. 10",
            {"mu0": POSITIVE, "a": POSITIVE, "alpha": POSITIVE}, _I, _guess_power(1.0)),
        Law("nu_power", laws.nu_power, ("I",), "nu = nu0 - b I^beta", "seed 004 eq. 11",
            {"nu0": FRACTION, "b": POSITIVE, "beta": POSITIVE}, _I, _guess_power(-1.0)),
        Law("mu_I_soft", laws.mu_I_soft, ("I", "pstar"), f"mu = [{_MU_I}] [1 - (p*/pstar0)^(1/2)]",
            "seed 000 eq. 7 (with eq. 6)",
            {"mu_s": POSITIVE, "mu_2": POSITIVE, "I0": POSITIVE, "pstar0": POSITIVE}, {**_I, **_P},
            _guess_mu_I_soft),
        Law("mu_tail", laws.mu_tail, ("I",), "mu = mu0 [1 - alpha ln(Istar/I)]  (I < Istar)", "seed 003 eq. 22",
            {"mu0": POSITIVE, "alpha": POSITIVE, "Istar": POSITIVE}, {"I": (np.finfo(float).tiny, INF)},
            _guess_mu_tail, needs_fix=("mu0",)),
        Law("phi_add", laws.phi_add, ("I", "pstar"), "phi = phi_c + p*/p_phi - I/I_phi", "seed 000 eq. 8",
            {"phi_c": FRACTION, "p_phi": POSITIVE, "I_phi": POSITIVE}, {**_I, **_P}, _guess_phi(False)),
        Law("phi_mult", laws.phi_mult, ("I", "pstar"), "phi = phi_c (1 + p*/p_phi) (1 - I/I_phi)", "seed 000 eq. 9",
            {"phi_c": FRACTION, "p_phi": POSITIVE, "I_phi": POSITIVE}, {**_I, **_P}, _guess_phi(True)),
        Law("nu_p", laws.nu_p, ("pstar",), "nu = nu_c + p*/p_nu", "seed 003 eq. 18",
            {"nu_c": FRACTION, "p_nu": POSITIVE}, _P, _guess_nu_p),
        Law("fdev_p", laws.fdev_p, ("pstar",), "F_dev = F_r [1 - (p*/p_F)^beta]", "seed 003 eq. 19",
            {"F_r": POSITIVE, "p_F": POSITIVE, "beta": POSITIVE}, _P, _guess_fdev_p),
        Law("fdev_I", laws.fdev_I, ("I",), "F_dev = F0 + (F2 - F0) / (1 + I_F0/I)", "seed 003 eq. 23",
            {"F0": POSITIVE, "F2": POSITIVE, "I_F0": POSITIVE}, _I, _guess_mu_I),
        Law("fdev_I_p", laws.fdev_I_p, ("I", "pstar"),
            "F_dev = F0 + (F2 - F0) / (1 + I_F0/I), F0 = F_r [1 - (p*/p_F)^beta]", "seed 003 eqs. 19 and 23",
            {"F_r": POSITIVE, "p_F": POSITIVE, "beta": POSITIVE, "F2": POSITIVE, "I_F0": POSITIVE}, {**_I, **_P},
            _guess_fdev_I_p),
        Law("mu_fabric", laws.mu_fabric, ("F_dev",), "mu = mu_iso + b F_dev", "seed 003 eq. 20",
            {"mu_iso": FREE, "b": FREE}, {"F_dev": FREE}, _guess_mu_fabric),
        Law("stretched_exp", laws.stretched_exp, ("l",), "s_D = mu - (mu - s0) exp(-l^alpha)",
            "seed 001 eqs. 8-9 (alpha = 1: eq. 7)",
            {"mu": POSITIVE, "s0": POSITIVE, "alpha": POSITIVE}, {"l": (0.0, INF)}, _guess_stretched_exp),
        Law("stretched_exp_lower", laws.stretched_exp, ("l",), "s_D >= mu [1 - exp(-l^alpha)]  (s0 = 0)",
            "seed 001 eq. 6",
            {"mu": POSITIVE, "s0": POSITIVE, "alpha": POSITIVE}, {"l": (0.0, INF)}, _guess_stretched_exp,
            fixed={"s0": 0.0}),
        Law("erf_band", laws.erf_band, ("r",), "v_phi/(r Omega) = [1 + erf((r - Rc)/W)] / 2",
            "seed 001 (velocity field, Fig. 2)", {"Rc": FREE, "W": POSITIVE}, {"r": FREE}, _guess_erf_band),
        Law("force_pdf", laws.force_pdf, ("f",), "P(f*) = amplitude exp(-(f*/f0)^omega)",
            "seed 003 eq. 9 (cohesive split bottom)",
            {"f0": POSITIVE, "omega": POSITIVE, "amplitude": POSITIVE}, {"f": (0.0, INF)}, _guess_force_pdf),
        Law("fourier_contact", laws.fourier_contact, ("theta",),
            "P(theta) = [1 + a_c cos 2(theta - theta_c)] / (2 pi)", "seed 002 eq. 5a; seed 004 eq. 12",
            {"a_c": FRACTION, "theta_c": FREE}, _ANGLE, _guess_fourier_contact),
        Law("fourier_normal", laws.fourier_normal, ("theta",),
            "f_n(theta) = fbar [1 + a_n cos 2(theta - theta_n)]", "seed 002 eq. 5b; seed 004 eq. 12",
            {"fbar": POSITIVE, "a_n": POSITIVE, "theta_n": FREE}, _ANGLE, _guess_fourier_normal),
        Law("fourier_tangential", laws.fourier_tangential, ("theta",),
            "f_t(theta) = -fbar a_t sin 2(theta - theta_t)", "seed 002 eq. 5c",
            {"fbar": POSITIVE, "a_t": POSITIVE, "theta_t": FREE}, _ANGLE, _guess_fourier_tangential,
            needs_fix=("fbar",)),
    )
}


def get_law(name):
    """The registered :class:`Law` called ``name``; ValueError naming it and the known ones otherwise."""
    if isinstance(name, Law):
        return name
    try:
        return LAWS[name]
    except KeyError:
        raise ValueError(f"unknown law {name!r}; registered laws: {', '.join(LAWS)}") from None
