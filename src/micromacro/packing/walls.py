"""Rough walls made of grains glued to a rigid body (:class:`micromacro.dem.RigidWall`).

:class:`BondedRow` (seed 002): one row of touching monodisperse disks of diameter d, centres
at y_lo + d/2, spacing d, so the width must be a whole number of d; ``wall.build(rng, width,
y_lo) -> (x [m, 2], diameters [m], top)`` gives the wall's grains and the row's upper edge.
Seed 004's walls, layers of the flow's own grains 3 d thick, are cut out of a dense packing
instead (:func:`micromacro.packing.cell.glue_bands`).
"""
from dataclasses import dataclass

import numpy as np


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
