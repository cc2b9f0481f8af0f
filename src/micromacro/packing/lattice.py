"""Loose non-overlapping placement: a jittered triangular lattice filled row by row.

The one placement routine of the package: the loose grains between the walls and the
glued wall layers of polydisperse grains are both made by :func:`lattice_fill`.
"""
import numpy as np

#: Lattice spacing over the largest diameter: the margin that keeps every pair apart.
SPACING = 1.02
#: Fraction of each grain's free room (a − D_i)/2 used by the random shift.
JITTER = 0.9


def sites_per_row(width, d_max, spacing=SPACING):
    """Lattice sites per row, floor(L / (spacing · D_max)); raises if none fits."""
    per_row = int(width // (spacing * d_max))
    if per_row < 1:
        raise ValueError(f"width {width:g} m holds no grain of diameter {d_max:g} m")
    return per_row


def lattice_fill(rng, diameters, width, y_lo, d_max=None, spacing=SPACING, jitter=JITTER):
    """Centres of grains on a jittered triangular lattice from height ``y_lo`` upwards.

    The lattice constant is a = L / floor(L / (spacing · D_max)) ≥ spacing · D_max
    (a whole number of sites per row, so the periodic x images do not overlap);
    rows are a√3/2 apart and alternate rows are shifted by a/2. Each grain is moved
    in a random direction by at most ``jitter`` · (a − D_i)/2, so no two grains
    overlap and every grain stays inside its row's band [y_row − a/2, y_row + a/2].

    Parameters
    ----------
    rng : numpy.random.Generator
    diameters : ndarray [n]
        Diameters (m), filled in order, row by row, left to right.
    width : float
        Periodic width L (m).
    y_lo : float
        Lower edge of the first row's band (m).
    d_max : float, optional
        Largest diameter the lattice is made for (default: the largest of ``diameters``).

    Returns
    -------
    x : ndarray [n, 2]
        Centres (m), x wrapped into [0, L).
    top : float
        Upper edge of the last row's band (m): the next layer may start there.
    """
    diameters = np.asarray(diameters, dtype=np.float64)
    n = diameters.size
    d_max = diameters.max() if d_max is None else d_max
    if diameters.max() > d_max:
        raise ValueError(f"diameter {diameters.max():g} m exceeds the lattice's d_max = {d_max:g} m")
    per_row = sites_per_row(width, d_max, spacing)
    a = width / per_row
    ix, iy = np.arange(n) % per_row, np.arange(n) // per_row
    row_height = a * np.sqrt(3) / 2
    centres = np.column_stack([(ix + 0.5 + 0.5 * (iy % 2)) * a, y_lo + a / 2 + iy * row_height])
    angle = rng.uniform(0, 2 * np.pi, n)
    shift = jitter * 0.5 * (a - diameters) * rng.uniform(0, 1, n)
    x = centres + shift[:, None] * np.column_stack([np.cos(angle), np.sin(angle)])
    x[:, 0] %= width
    top = y_lo + a + (iy.max() if n else 0) * row_height
    return x, top


def rows_for(thickness, width, d_max, spacing=SPACING):
    """Number of whole lattice rows (at least one) whose bands fill ``thickness`` (m)."""
    a = width / sites_per_row(width, d_max, spacing)
    return max(1, int(np.ceil((thickness - a) / (a * np.sqrt(3) / 2))) + 1)
