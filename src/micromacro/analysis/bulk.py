"""The bulk of a wall-bounded shear cell: its profile grid across the gap and the grains away from the walls.

Walls are the grains of groups ``BOTTOM`` and ``TOP`` (:mod:`micromacro.packing`);
heights are their mean centre heights.
"""
import numpy as np

from ..io.snapshot import Snapshot
from ..packing import BOTTOM, TOP


def profile_grid(snapshots, d, spacing):
    """Profile points (m) from the lowest bottom-wall to the highest top-wall centre line of a window."""
    lo = min(s.x[s.group == BOTTOM, 1].mean() for s in snapshots)
    hi = max(s.x[s.group == TOP, 1].mean() for s in snapshots)
    n = int(np.floor((hi - lo) / (spacing * d))) + 1
    return lo + spacing * d * np.arange(n)


def bulk_mask(grid, snapshots, margin):
    """Grid points farther than ``margin`` (m) from both walls' centre lines at every instant."""
    lo = max(s.x[s.group == BOTTOM, 1].mean() for s in snapshots)
    hi = min(s.x[s.group == TOP, 1].mean() for s in snapshots)
    return (grid > lo + margin) & (grid < hi - margin)


def bulk_band(snapshot, wall_thickness, d):
    """y range (m) of the bulk between walls of glued grains: from wall_thickness/2 + 2 d above the bottom
    wall's mean height to as far below the top wall's (wall grains reach ≈ t_w/2 + D_max/2 beyond it)."""
    y = snapshot.x[:, 1]
    margin = wall_thickness / 2 + 2 * d
    return y[snapshot.group == BOTTOM].mean() + margin, y[snapshot.group == TOP].mean() - margin


def bulk_only(snapshot, band):
    """``snapshot`` with its free grains outside ``band`` (y range, m) relabelled as wall grains.

    Statistics of free grains (coordination) then cover the bulk only, their contacts
    with the relabelled grains counting as wall contacts; fabric statistics, which
    exclude wall contacts, keep the contacts between bulk grains.
    """
    y = snapshot.x[:, 1]
    group = snapshot.group.copy()
    outside = (group < 0) & ((y < band[0]) | (y >= band[1]))
    group[outside & (y < band[0])] = BOTTOM
    group[outside & (y >= band[1])] = TOP
    return Snapshot(**{**snapshot.__dict__, "group": group})


def gap_profile(snapshots, cfg, logger, meta=None):
    """Time average (with block errors) of the coarse-grained profiles across the gap of ``snapshots``
    (:func:`micromacro.cg.profile` along y on :func:`profile_grid`); ``cfg``: ``grains`` and ``coarse_grain``
    (the run's provenance ``meta`` is not needed)."""
    from .. import cg

    d, opts = cfg["grains"]["diameter"], cfg["coarse_grain"]
    grid = profile_grid(snapshots, d, opts["spacing"])
    logger.info("%d snapshots in t = [%.4g, %.4g] s, %d profile points, %s kernel w = %g d",
                len(snapshots), snapshots[0].t, snapshots[-1].t, grid.size, opts["kernel"], opts["width"])
    profiles = [cg.profile(s, grid, axis=1, kernel=opts["kernel"], width=opts["width"] * d) for s in snapshots]
    return cg.time_average(profiles, n_blocks=min(opts["blocks"], len(profiles)) if len(profiles) > 1 else None)
