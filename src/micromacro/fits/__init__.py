"""Constitutive-law fits: the papers' laws, fitted with lmfit, with honest uncertainties.

Three layers, as in lmfit: :mod:`~micromacro.fits.laws` (pure numpy functions,
equation and source in each docstring), :mod:`~micromacro.fits.models` (``lmfit.Model``
wrappers with bounds and data-driven guesses, and the registry ``LAWS`` of short
names), :mod:`~micromacro.fits.report` (the runner: :func:`fit`, :func:`fit_joint`
and the JSON :class:`FitReport`). :mod:`~micromacro.fits.cli` is ``micromacro fit``.
"""
from micromacro.fits.models import LAWS, Law, get_law
from micromacro.fits.report import Dataset, FitReport, fit, fit_joint, unreliable_note


def __getattr__(name):
    """``LawModel``, built on first access (:mod:`micromacro.fits.models`: lmfit is imported only when fitting)."""
    if name == "LawModel":
        from micromacro.fits import models

        return models.LawModel
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")

__all__ = ["LAWS", "Law", "LawModel", "get_law", "Dataset", "FitReport", "fit", "fit_joint", "unreliable_note"]
