"""Contact-direction and force distributions of grain–grain contacts pooled over snapshots."""
import numpy as np


def pooled_contacts(snapshots):
    """Unit normals [c, dim] and forces [c, dim] of the grain–grain contacts of ``snapshots``, concatenated
    (:func:`micromacro.micro.select_contacts`)."""
    from ..micro import select_contacts

    contacts = [select_contacts(s) for s in snapshots]
    return np.concatenate([c.normal for c in contacts]), np.concatenate([c.force for c in contacts])


def pooled_histogram(snapshots, n_bins):
    """:func:`micromacro.micro.anisotropy_histogram` of the contacts of ``snapshots`` pooled into ``n_bins``
    angular bins over [0, π): ``histograms`` ``theta`` (rad), ``P`` (1/rad), ``f_n``, ``f_t`` and the fit."""
    from ..micro import anisotropy_histogram

    return anisotropy_histogram(*pooled_contacts(snapshots), n_bins=n_bins)
