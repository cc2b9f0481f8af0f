"""Packing generation for the 2D plane-shear cells (scenes S1, seed 002, and S2, seed 004).

This package owns the making of a dense packing between two rough walls: grain-size laws,
the walls' grains, the loose non-overlapping start, and the compression to the target
normal stress. Scenes pick the pieces; the engine (:mod:`micromacro.dem`) runs them.

API::

    from micromacro.packing import (SizeLaw, BondedRow, GluedLayer, loose_cell, Compression,
                                    compress, cell_simulation, servo_damping, solid_fraction,
                                    wall_gap, at_rest, BOTTOM, TOP)

    law = SizeLaw.polydisperse(d, 0.2)           # S1: D ~ U(d(1-p), d(1+p))
    law = SizeLaw.uniform_area(d_min, 2.0)       # S2: D^2 ~ U(d_min^2, 4 d_min^2)
    law.draw(rng, n); law.mean_diameter(); law.mean_area()    # m, m^2 (n from phi: phi*A/mean_area)

    wall = BondedRow(d)                          # S1: one row of touching disks of diameter d
    wall = GluedLayer(law, 3 * d)                # S2: grains of the flow's law, 3 d thick

    state = loose_cell(rng, law.draw(rng, n), width, bottom=wall, top=wall, rotation=True)
    sim, stats = compress(state, density, model, Compression(pressure=P, max_time=0.5),
                          progress=lambda sim: None, n_c=50, skin=0.2 * d, max_overlap=0.1)
    packing = sim.snapshot()                     # Snapshot, groups -1 free, BOTTOM = 0, TOP = 1
    solid_fraction(packing); wall_gap(packing)   # phi between the walls' mean heights, H (m)

    # a shear run of the same cell: bottom fixed, top at V under the servo load P L
    sim = cell_simulation(at_rest(packing), density, model, (V, 0.0), load=P * width,
                          damping=0.0, n_c=50, skin=0.2 * d, max_overlap=0.1)

- ``loose_cell``: bottom wall, free grains, top wall, each on a jittered triangular lattice
  (:func:`~micromacro.packing.lattice.lattice_fill`, spacing 1.02 D_max, no overlaps), x
  periodic (width L must be a whole number of d for a ``BondedRow``), y bounded; ``rotation``
  gives ``omega`` one column (frictional disks) or none (frictionless: no rotational DOF).
- ``compress`` (:mod:`micromacro.packing.compress`): (1) frictionless, the top wall driven
  down at 0.2 sqrt(P/ρ) until its contact force reaches P L; (2) frictionless, servo at P,
  critically damped (``servo_damping``: 2 sqrt(k_n L/H M)), until E_kin/N < 1e-4 P ⟨D⟩²;
  (3) if ``model.mu > 0``, friction on, until E_kin/N < 1e-7 P ⟨D⟩². ``stats`` says which
  phases finished before ``max_time``, and the steps taken.
- ``cell_simulation``: any state of the cell (its ``omega`` shape sets rotation on/off) as a
  :class:`micromacro.dem.Simulation` with the top wall velocity-driven or servo-loaded.
"""
from .cell import BOTTOM, TOP, at_rest, cell_simulation, loose_cell, servo_damping, solid_fraction, wall_gap, width_of
from .compress import Compression, compress
from .lattice import lattice_fill
from .sizes import SizeLaw
from .walls import BondedRow, GluedLayer

__all__ = ["SizeLaw", "BondedRow", "GluedLayer", "lattice_fill", "loose_cell", "Compression", "compress",
           "cell_simulation", "servo_damping", "solid_fraction", "wall_gap", "width_of", "at_rest", "BOTTOM", "TOP"]
