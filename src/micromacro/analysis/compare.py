"""The verdict of one comparison row, one rule for every scene's ``*_vs_paper.csv``.

A row holds a paper's number, the measured one with its standard error σ, and a
bound fixed before the data are seen (the issue's, else the paper's stated error,
else one written down with its reason in the scene's doc). Its verdict is

- ``agree``: |measured − paper| ≤ bound and σ ≤ bound/2 (precise enough to say so);
- ``inconclusive``: within the bound, but σ > bound/2 or σ not estimated (NaN):
  more statistics are needed before the row can agree;
- ``miss``: |measured − paper| > bound, or nothing was measured (NaN);
- ``unreliable``: the number comes from a fit flagged unreliable (:mod:`micromacro.fits.report`);
- ``""`` (not judged): the row has no bound (the paper gives no number to hold it to).

``ok`` is True only for ``agree``; a noisy measurement never passes by being noisy.
"""
import numpy as np

VERDICTS = ("agree", "inconclusive", "miss", "unreliable")
COLUMNS = ["quantity", "paper", "measured", "uncertainty", "bound", "ok", "verdict"]


def verdict(paper, measured, uncertainty, bound, unreliable=False):
    """The verdict (module docstring) of ``measured ± uncertainty`` against ``paper`` within ``bound``
    (absolute, same units); ``""`` when ``bound`` is not finite."""
    if not np.isfinite(bound):
        return ""
    if unreliable:
        return "unreliable"
    if not np.isfinite(measured) or abs(measured - paper) > bound:
        return "miss"
    if not np.isfinite(uncertainty) or uncertainty > bound / 2:
        return "inconclusive"
    return "agree"


def comparison_row(quantity, paper, measured, uncertainty=np.nan, bound=np.nan, relative=False, unreliable=False):
    """One row of a ``*_vs_paper.csv`` (columns :data:`COLUMNS`).

    Parameters
    ----------
    bound : float
        Largest |measured − paper| that agrees; a fraction of |paper| when ``relative``
        (written ``"10 %"`` in the table). NaN: no bound, the row is not judged.
    unreliable : bool
        The number comes from a fit flagged unreliable.
    """
    paper, measured, uncertainty, bound = (float(v) for v in (paper, measured, uncertainty, bound))
    tolerance = bound * abs(paper) if relative else bound
    decided = verdict(paper, measured, uncertainty, tolerance, unreliable)
    bound_text = "" if not np.isfinite(bound) else (f"{100 * bound:g} %" if relative else f"{bound:g}")
    return {"quantity": quantity, "paper": paper, "measured": measured, "uncertainty": uncertainty,
            "bound": bound_text, "ok": decided == "agree" if decided else "", "verdict": decided}


def comparison_table(rows):
    """The rows of :func:`comparison_row` as a DataFrame with the columns in :data:`COLUMNS` order."""
    import pandas as pd

    return pd.DataFrame(list(rows), columns=COLUMNS)
