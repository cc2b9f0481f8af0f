"""Rough walls made of grains glued to a rigid body (:class:`micromacro.dem.RigidWall`).

Two kinds, one interface ``wall.build(rng, width, y_lo) -> (x [m, 2], diameters [m], top)``
(the wall's grains filling the band above ``y_lo`` and the band's upper edge):

- :class:`BondedRow` (seed 002): one row of touching monodisperse disks of diameter d,
  centres at y_lo + d/2, spacing d, so the width must be a whole number of d;
- :class:`GluedLayer` (seed 004): grains drawn from the flow's size law on the loose
  lattice of :func:`~micromacro.packing.lattice.lattice_fill`, as many rows as fill
  ``thickness`` (3 d in the paper).
"""
from dataclasses import dataclass

import numpy as np

from .lattice import lattice_fill, rows_for, sites_per_row
from .sizes import SizeLaw


@dataclass(frozen=True)
class BondedRow:
    """One row of touching disks of diameter ``d`` (m)."""

    d: float

    def count(self, width):
        """Disks in a row across ``width`` (m); raises if the width is not a whole number of d."""
        n = int(round(width / self.d))
        if n < 1 or not np.isclose(n * self.d, width, rtol=1e-9):
            raise ValueError(f"a bonded row needs a width of whole diameters: {width:g} m / {self.d:g} m")
        return n

    def build(self, rng, width, y_lo):
        n = self.count(width)
        x = np.column_stack([(np.arange(n) + 0.5) * self.d, np.full(n, y_lo + self.d / 2)])
        return x, np.full(n, self.d), y_lo + self.d


@dataclass(frozen=True)
class GluedLayer:
    """A layer ``thickness`` (m) thick of grains of ``law`` (:class:`~micromacro.packing.sizes.SizeLaw`)."""

    law: SizeLaw
    thickness: float

    def build(self, rng, width, y_lo):
        rows = rows_for(self.thickness, width, self.law.hi)
        diameters = self.law.draw(rng, rows * sites_per_row(width, self.law.hi))
        x, top = lattice_fill(rng, diameters, width, y_lo, d_max=self.law.hi)
        return x, diameters, top
