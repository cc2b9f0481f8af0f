"""Coarse-graining: continuum fields from particle data (kernels, geometries, time averages, HDF5 form).

Public API: :func:`profile`, :func:`axisymmetric`, :func:`cell` (one snapshot ->
:class:`Fields`), :func:`time_average` (a window of snapshots), :func:`block_error` (the error of a
quantity derived from averaged fields), :func:`sample`
(a field at arbitrary positions), :func:`fields_to_h5` / :func:`fields_from_h5`
(an open h5py group). Kernels and conventions: :mod:`micromacro.cg.kernels`,
:mod:`micromacro.cg.coarse`.
"""
from micromacro.cg.average import block_error, time_average
from micromacro.cg.coarse import axisymmetric, cell, profile
from micromacro.cg.fields import Fields, fields_from_h5, fields_to_h5, sample
from micromacro.cg.kernels import KERNELS

__all__ = ["Fields", "KERNELS", "axisymmetric", "block_error", "cell", "fields_from_h5", "fields_to_h5", "profile", "sample",
           "time_average"]
