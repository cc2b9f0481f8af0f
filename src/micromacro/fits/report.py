"""The fit runner: one code path from arrays to a JSON report, for every law.

This module owns the third layer of the fits: input validation (NaNs, shapes,
domains, errors), the least-squares fit of a registered law to one dataset
(:func:`fit`) or to several with shared parameters (:func:`fit_joint`), the
reliability verdict, and the :class:`FitReport` that serialises all of it to
deterministic JSON. An unreliable fit never raises: it is reported with
``reliable: false`` and the reasons in ``why``. Bad input (NaN, a value outside
the law's domain, an unknown parameter) raises ``ValueError`` naming the array.
"""
import re
from dataclasses import dataclass, field
from typing import Mapping, NamedTuple, Optional

import numpy as np

import micromacro
from micromacro.fits.models import get_law
from micromacro.io.atomic import write_json

MAX_CORRELATION = 0.99
BOUND_RTOL = 1e-6
BOUND_ATOL = 1e-9
METHOD = "leastsq"


class Dataset(NamedTuple):
    """One table to fit.

    Attributes
    ----------
    x : array_like, shape (n,), or sequence of such
        Independent variable(s) in the order of the law's ``x``.
    y : array_like, shape (n,)
        Dependent variable.
    yerr : array_like, shape (n,), optional
        One-sigma errors of ``y`` (> 0); the fit weights are 1/yerr.
    label : str, optional
        Name of the dataset in a joint fit (suffix of its own parameters).
    columns : mapping, optional
        Column names the arrays came from (``{"x": [...], "y": ..., "yerr": ...}``),
        used in error messages and the report.
    """

    x: object
    y: object
    yerr: object = None
    label: Optional[str] = None
    columns: Optional[Mapping] = None


def _describe(role, column):
    """How an error message names an array: its column if known, else its role."""
    return f"column {column!r} ({role})" if column else role


def _checked(array, name, n=None):
    a = np.asarray(array, dtype=float)
    if a.ndim != 1 or a.size == 0:
        raise ValueError(f"{name} must be a non-empty 1-D array, got shape {a.shape}")
    if n is not None and a.size != n:
        raise ValueError(f"{name} has {a.size} values, y has {n}")
    bad = np.flatnonzero(~np.isfinite(a))
    if bad.size:
        kind = "NaN" if np.isnan(a[bad[0]]) else "infinite values"
        raise ValueError(f"{name} has {kind} at rows {bad[:5].tolist()}{' ...' if bad.size > 5 else ''}")
    return a


def _prepare(law, data, k):
    """Validated float arrays and the column names of one dataset."""
    data = Dataset(**data) if isinstance(data, Mapping) else Dataset(*data)
    label = str(k) if data.label is None else str(data.label)
    if not re.fullmatch(r"\w+", label):
        raise ValueError(f"dataset label {label!r} must be letters, digits or '_'")
    columns = dict(data.columns or {})
    x_columns = list(columns.get("x") or [None] * len(law.x))
    y = _checked(data.y, _describe("y", columns.get("y")))
    xs = [data.x] if len(law.x) == 1 else list(data.x)
    if len(xs) != len(law.x) or len(x_columns) != len(law.x):
        raise ValueError(f"law {law.name} takes {len(law.x)} x arrays ({', '.join(law.x)}), got {len(xs)}")
    xs = [_checked(c, _describe(f"x ({name})", col), y.size) for name, col, c in zip(law.x, x_columns, xs)]
    for name, col, c in zip(law.x, x_columns, xs):
        lo, hi = law.domain[name]
        out = np.flatnonzero((c < lo) | (c > hi))
        if out.size:
            raise ValueError(f"{_describe(f'x ({name})', col)} is outside the domain of {law.name} "
                             f"({lo:g} <= {name} <= {hi:g}) at rows {out[:5].tolist()}")
    yerr = None
    if data.yerr is not None:
        what = _describe("yerr", columns.get("yerr"))
        yerr = _checked(data.yerr, what, y.size)
        if np.any(yerr <= 0):
            raise ValueError(f"{what} must be > 0 (rows {np.flatnonzero(yerr <= 0)[:5].tolist()})")
    columns.update(x=[col or name for name, col in zip(law.x, x_columns)])
    columns.setdefault("y", "y")
    columns["yerr"] = columns.get("yerr", "yerr") if yerr is not None else None
    return {"label": label, "x": xs, "y": y, "yerr": yerr, "columns": columns}


def _split_fix(law, fix, names):
    """Fixed values per full parameter name; keys are base names (every copy) or full names (one copy)."""
    fixed = {full: value for (k, base), full in names.items() for key, value in fix.items() if key == base}
    full_names = set(names.values())
    for key, value in fix.items():
        if key in full_names:
            fixed[key] = value
        elif key not in law.params:
            raise ValueError(f"cannot fix {key!r}: {law.name} has parameters {', '.join(law.params)}")
    return {name: float(value) for name, value in fixed.items()}


def _parameters(law, sets, names, fixed):
    """lmfit Parameters: bounds from the law's hints, start values from each dataset's guess.

    A shared parameter starts at the median of the datasets' guesses.
    """
    import lmfit  # here, not at the top: importing lmfit costs 0.7 s, which every figure job would pay

    model = law.model()
    guesses = []
    for k, s in enumerate(sets):
        own = {p: fixed[names[k, p]] for p in law.params if names[k, p] in fixed}
        guesses.append(model.guess(s["y"], s["x"][0] if len(law.x) == 1 else s["x"], **own))
    params = lmfit.Parameters()
    for p in law.params:
        lo, hi = guesses[0][p].min, guesses[0][p].max
        for full in dict.fromkeys(names[k, p] for k in range(len(sets))):
            value = fixed.get(full, float(np.median([g[p].value for k, g in enumerate(guesses) if names[k, p] == full])))
            if not lo <= value <= hi:
                raise ValueError(f"fixed {full} = {value:g} is outside its bounds [{lo:g}, {hi:g}]")
            params.add(full, value=value, min=lo, max=hi, vary=full not in fixed)
    if not any(p.vary for p in params.values()):
        raise ValueError(f"nothing to fit: every parameter of {law.name} is fixed")
    return params


def fit_joint(law, datasets, shared=(), fix=None):
    """Fit one law to several datasets at once, some parameters shared.

    Parameters
    ----------
    law : str or Law
        Registered law name (see :data:`micromacro.fits.models.LAWS`).
    datasets : sequence of Dataset (or tuples / mappings of its fields)
        The tables. A parameter not in ``shared`` gets one copy per dataset,
        named ``<param>_<label>`` (label: the dataset's, else its index).
    shared : sequence of str
        Parameters common to all datasets. With one dataset every parameter is.
    fix : mapping of str to float, optional
        Values to hold fixed, by parameter name (every copy) or full name (one
        copy). Merged over the law's own ``fixed`` variant values.

    Returns
    -------
    FitReport
    """
    import lmfit

    law = get_law(law)
    sets = [_prepare(law, d, k) for k, d in enumerate(datasets)]
    if not sets:
        raise ValueError("no dataset to fit")
    labels = [s["label"] for s in sets]
    if len(set(labels)) != len(labels):
        raise ValueError(f"dataset labels must be unique, got {labels}")
    weighted = {s["yerr"] is not None for s in sets}
    if len(weighted) > 1:
        raise ValueError("give yerr for every dataset or for none")
    weighted = weighted.pop()
    shared = [shared] if isinstance(shared, str) else list(shared)
    unknown = [p for p in shared if p not in law.params]
    if unknown:
        raise ValueError(f"cannot share {unknown}: {law.name} has parameters {', '.join(law.params)}")
    shared = law.params if len(sets) == 1 else tuple(p for p in law.params if p in shared)
    names = {(k, p): p if p in shared else f"{p}_{s['label']}" for k, s in enumerate(sets) for p in law.params}
    fixed = _split_fix(law, {**law.fixed, **(fix or {})}, names)

    params = _parameters(law, sets, names, fixed)
    init = {name: p.value for name, p in params.items()}

    def residual(pars):
        parts = []
        for k, s in enumerate(sets):
            r = law.func(*s["x"], **{p: pars[names[k, p]].value for p in law.params}) - s["y"]
            parts.append(r / s["yerr"] if weighted else r)
        return np.concatenate(parts)

    n, nvarys = sum(s["y"].size for s in sets), sum(p.vary for p in params.values())
    if n < nvarys:  # leastsq refuses; report the guess as not fitted
        result = lmfit.minimizer.MinimizerResult(
            params=params, ndata=n, nvarys=nvarys, nfev=0, success=False, redchi=None,
            chisqr=float(np.sum(residual(params) ** 2)), message="not fitted: fewer points than free parameters")
    else:
        result = lmfit.Minimizer(residual, params, scale_covar=not weighted, nan_policy="raise").minimize(METHOD)
    return FitReport(law, result, sets, shared, names, init, weighted)


def fit(law, x, y, yerr=None, fix=None, columns=None):
    """Fit a registered law to one dataset.

    Parameters
    ----------
    law : str or Law
        Registered law name, e.g. ``"mu_I"``.
    x : array_like, shape (n,), or sequence of such
        Independent variable(s), in the order of the law's ``x`` (``mu_I_soft``: I then p*).
    y : array_like, shape (n,)
        Dependent variable.
    yerr : array_like, shape (n,), optional
        One-sigma errors of y: weights 1/yerr and standard errors taken as
        absolute. Without it the weights are 1 and standard errors are scaled
        by the square root of the reduced chi-square.
    fix : mapping of str to float, optional
        Parameters held at the given values (``{"alpha": 1.0}``).
    columns : mapping, optional
        Column names of the arrays (see :class:`Dataset`), for messages and the report.

    Returns
    -------
    FitReport
    """
    return fit_joint(law, [Dataset(x, y, yerr, None, columns)], fix=fix)


def _at_bound(par):
    return [b for b in (par.min, par.max)
            if np.isfinite(b) and abs(par.value - b) <= max(BOUND_RTOL * max(abs(b), abs(par.value)), BOUND_ATOL)]


def _num(value):
    """A float for JSON, None where it is undefined or infinite."""
    return float(value) if value is not None and np.isfinite(value) else None


def _verdict(law, result, names):
    """Reasons a fit is unreliable (empty when it is reliable)."""
    free = [p for p in result.params.values() if p.vary]
    n, why = result.ndata, []
    if n < 2 * len(free):
        why.append(f"{n} points for {len(free)} free parameters (need at least {2 * len(free)})")
    if not result.success:
        why.append(f"minimiser did not converge: {result.message}" if result.nfev else str(result.message))
    for p in free:
        for b in _at_bound(p):
            why.append(f"{p.name} = {p.value:.6g} sits at its bound {b:g}")
    missing = [p.name for p in free if _num(p.stderr) is None]
    if missing:
        why.append(f"standard error not estimable for {', '.join(missing)} (singular covariance)")
    for p in free:
        if _num(p.stderr) is not None and p.stderr > abs(p.value):
            why.append(f"stderr of {p.name} ({p.stderr:.3g}) exceeds |value| ({abs(p.value):.3g})")
    for i, a in enumerate(free):
        for b in free[i + 1:]:
            r = (a.correl or {}).get(b.name)
            if r is not None and abs(r) > MAX_CORRELATION:
                why.append(f"{a.name} and {b.name} correlate at {r:+.4f}")
    for p in law.needs_fix:
        if any(result.params[full].vary for (_, base), full in names.items() if base == p):
            why.append(f"{p} is free but {law.name} cannot separate it from the other parameters: fix it")
    return why


@dataclass
class FitReport:
    """The outcome of :func:`fit` or :func:`fit_joint`, with its reliability verdict."""

    law: object
    result: object
    datasets: list
    shared: tuple
    names: dict
    init: dict
    weighted: bool
    free: list = field(init=False, repr=False)
    why: list = field(init=False)

    def __post_init__(self):
        self.free = [p for p in self.result.params.values() if p.vary]
        self.why = _verdict(self.law, self.result, self.names)

    @property
    def reliable(self):
        """True when no reason in :attr:`why` applies."""
        return not self.why

    @property
    def values(self):
        """Best-fit value of every parameter, by full name."""
        return {name: p.value for name, p in self.result.params.items()}

    @property
    def stderr(self):
        """Standard error of every parameter by full name (None when fixed or not estimable)."""
        return {name: _num(p.stderr) if p.vary else None for name, p in self.result.params.items()}

    def eval(self, *x, dataset=0):
        """The fitted law at ``x`` (one array per independent variable) for one dataset."""
        values = {p: self.result.params[self.names[dataset, p]].value for p in self.law.params}
        return self.law.func(*x, **values)

    def _data(self, k, s):
        columns = s["columns"]
        return {
            "label": s["label"] if len(self.datasets) > 1 else None,
            "n_points": int(s["y"].size),
            "x": {name: {"column": col, "min": float(c.min()), "max": float(c.max())}
                  for name, col, c in zip(self.law.x, columns["x"], s["x"])},
            "y": {"column": columns["y"], "min": float(s["y"].min()), "max": float(s["y"].max())},
            "yerr": columns["yerr"],
            "params": {p: self.names[k, p] for p in self.law.params},
        }

    def to_dict(self):
        """The report as a JSON-ready dict (see the package README for the keys)."""
        import lmfit

        res, free, why, stderr = self.result, self.free, self.why, self.stderr
        return {
            "model": self.law.name,
            "formula": self.law.formula,
            "source": self.law.source,
            "independent": list(self.law.x),
            "params": {
                name: {"value": float(p.value), "stderr": stderr[name], "init": float(self.init[name]),
                       "bounds": [_num(p.min), _num(p.max)], "vary": bool(p.vary)}
                for name, p in res.params.items()
            },
            "correlations": {a.name: {b.name: float(r) for b in free if b is not a
                                      and (r := (a.correl or {}).get(b.name)) is not None}
                             for a in free},
            "shared": list(self.shared),
            "datasets": [self._data(k, s) for k, s in enumerate(self.datasets)],
            "n_points": int(res.ndata),
            "n_free": len(free),
            "chisqr": _num(res.chisqr),
            "redchi": _num(res.redchi),
            "weights": "1/yerr" if self.weighted else "none (unit weights)",
            "stderr_from": "yerr (absolute)" if self.weighted else "residual scatter (scaled by sqrt(redchi))",
            "method": METHOD,
            "converged": bool(res.success),
            "message": str(res.message),
            "nfev": int(res.nfev),
            "reliable": not why,
            "why": why,
            "software": {"micromacro": micromacro.__version__, "lmfit": lmfit.__version__},
        }

    def write(self, path):
        """Write :meth:`to_dict` as sorted JSON, atomically; returns the dict."""
        report = self.to_dict()
        write_json(path, report)
        return report

    def summary(self):
        """Human-readable lines: the parameters with errors and the verdict."""
        lines = [f"{self.law.name}: {self.law.formula}   [{self.law.source}]"]
        width = max(len(n) for n in self.result.params)
        for name, p in self.result.params.items():
            if not p.vary:
                text = f"{p.value:.6g} (fixed)"
            else:
                s = _num(p.stderr)
                text = f"{p.value:.6g} +/- {s:.2g}" if s is not None else f"{p.value:.6g} +/- ?"
            lines.append(f"  {name:<{width}}  {text}")
        redchi = _num(self.result.redchi)
        lines.append(f"  {self.result.ndata} points, reduced chi-square "
                     f"{'n/a' if redchi is None else format(redchi, '.4g')}, "
                     f"weights {'1/yerr' if self.weighted else 'none'}")
        lines.append("  reliable: yes" if self.reliable else "  reliable: NO")
        lines += [f"    - {reason}" for reason in self.why]
        return "\n".join(lines)


def unreliable_note(report):
    """Suffix for a table row from a fit report dict: empty when reliable, else ``" [fit unreliable: <why>]"``."""
    return "" if report["reliable"] else " [fit unreliable: " + "; ".join(report["why"]) + "]"
