"""Constitutive fits of a steady table: one law per column, errors used only where they are usable."""
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Fit:
    """A law fitted to one column of a steady table against ``I``.

    ``scale``: the column is fitted divided by it (labelled ``column/scale``); None fits it as is.
    """

    column: str
    law: str
    scale: float | None = None


def usable_yerr(err):
    """``err`` as weights of a fit when every one is finite and positive, else None (an unweighted fit)."""
    if err is None:
        return None
    err = np.asarray(err)
    return err if np.all(np.isfinite(err)) and np.all(err > 0) else None


def fit_table(table, fits, logger=None):
    """Fit reports (dicts, by column) of the ``fits`` (:class:`Fit`) of ``table`` against its ``I`` column."""
    from ..fits import fit

    reports = {}
    for spec in fits:
        scale = 1 if spec.scale is None else spec.scale
        err = table.get(spec.column + "_err")
        yerr = usable_yerr(None if err is None else err.to_numpy() / scale)
        label = spec.column if spec.scale is None else f"{spec.column}/{spec.scale}"
        report = fit(spec.law, table["I"].to_numpy(), table[spec.column].to_numpy() / scale, yerr=yerr,
                     columns={"x": ["I"], "y": label, "yerr": None if yerr is None else spec.column + "_err"})
        if logger is not None:
            logger.info("%s: %s", spec.column, report.summary())
        reports[spec.column] = report.to_dict()
    return reports
