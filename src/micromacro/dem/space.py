"""Space: the periodic box, Lees–Edwards images and the wrapping of positions.

This module owns the geometry of the domain the grains live in: the box (:class:`Box`, in
kernel form :data:`BoxP`), the minimum-image convention
(periodic on any axis, Lees–Edwards shear of the y-images), wrapping of positions into the box
with the Lees–Edwards velocity remap, and the test of a grain that left the domain on a
non-periodic axis. The kernels take the box as the tuples of :func:`geom` / :func:`wgeom` so that
the hot loops see plain floats.
"""
from collections import namedtuple
from dataclasses import dataclass

import numpy as np

from micromacro.kernels import FASTMATH, jit


#: Box in kernel form: ``lo``, ``L`` float64[3] (third entry 1 in 2D); ``periodic`` int64[3];
#: ``geo`` float64[6] = (le_rate, L_y * le_rate (speed of the image above), skin, max_overlap,
#: list cutoff 2 r_max + skin, 1.0 if displacements are measured about the Lees–Edwards
#: streaming profile else 0.0).
BoxP = namedtuple("BoxP", "lo L periodic geo")



@dataclass
class Box:
    """Axis-aligned simulation box, periodic or not per axis, optionally Lees–Edwards sheared.

    Parameters
    ----------
    lo, hi : array_like [dim]
        Corners (length).
    periodic : tuple of bool [dim]
        Periodicity per axis.
    le_rate : float
        Lees–Edwards shear rate gamma_dot (1/time); 0 for none. Shear along x, gradient along
        y (both must be periodic): the image above (y + L_y) is shifted by ``+offset`` in x with
        ``offset = le_rate * L_y * t (mod L_x)`` and moves at ``+le_rate * L_y``; a grain
        crossing the top gets ``v_x -= le_rate * L_y`` (``+=`` crossing the bottom)
        (Lees & Edwards, J. Phys. C 5, 1921 (1972)).
    """

    lo: tuple
    hi: tuple
    periodic: tuple = (True, True)
    le_rate: float = 0.0

    def __post_init__(self):
        self.lo = np.asarray(self.lo, dtype=np.float64).copy()
        self.hi = np.asarray(self.hi, dtype=np.float64).copy()
        self.periodic = np.asarray(self.periodic, dtype=bool).copy()
        if self.lo.shape != self.hi.shape or self.lo.shape != self.periodic.shape or self.lo.size not in (2, 3):
            raise ValueError("lo, hi, periodic must all have length dim (2 or 3)")
        if np.any(self.hi <= self.lo):
            raise ValueError("box must have hi > lo on every axis")
        self.le_rate = float(self.le_rate)
        if self.le_rate != 0.0 and not (self.periodic[0] and self.periodic[1]):
            raise ValueError("Lees-Edwards needs x and y periodic")

    @property
    def dim(self):
        return self.lo.size

    @property
    def length(self):
        return self.hi - self.lo

    @property
    def volume(self):
        """Area (2D) or volume (3D) of the box."""
        return float(np.prod(self.length))

    def le_offset(self, t):
        """Lees–Edwards x-shift of the image above at time ``t`` (in [0, L_x))."""
        if self.le_rate == 0.0:
            return 0.0
        lx, ly = self.length[0], self.length[1]
        s = self.le_rate * ly * t
        return s - lx * np.floor(s / lx)

    def kernel_form(self, skin, max_overlap, cutoff=0.0, affine=True):
        lo = np.zeros(3)
        L = np.ones(3)
        per = np.zeros(3, np.int64)
        d = self.dim
        lo[:d] = self.lo
        L[:d] = self.length
        per[:d] = self.periodic
        geo = np.array([self.le_rate, self.le_rate * L[1], float(skin), float(max_overlap), float(cutoff),
                        1.0 if (affine and self.le_rate != 0.0) else 0.0])
        return BoxP(lo, L, per, geo)


# --- kernels --------------------------------------------------------------------------------
@jit(fastmath=FASTMATH, inline="always")
def le_offset(t, box):
    """Lees–Edwards x-shift of the image above at time t, in [0, L_x)."""
    s = box.geo[1] * t
    return s - box.L[0] * np.floor(s / box.L[0])


@jit(inline="always")
def geom(box, off):
    """Geometry tuple of :func:`image`: (L_x, L_y, L_z, per_x, per_y, per_z, LE offset) as floats."""
    return (box.L[0], box.L[1], box.L[2], float(box.periodic[0]), float(box.periodic[1]), float(box.periodic[2]), off)


@jit(inline="always")
def wgeom(box, off):
    """Geometry tuple of :func:`wrap`: (lo x3, L x3, per x3, le_rate L_y, offset, le_rate, y_mid, affine)."""
    return (box.lo[0], box.lo[1], box.lo[2], box.L[0], box.L[1], box.L[2], float(box.periodic[0]),
            float(box.periodic[1]), float(box.periodic[2]), box.geo[1], off, box.geo[0], box.lo[1] + 0.5 * box.L[1],
            box.geo[5])


@jit(fastmath=FASTMATH, inline="always")
def image(dx, dy, dz, g):
    """Minimum image of a separation ``x_j - x_i`` (``g`` from :func:`geom`).

    Returns ``(dx, dy, dz, s)`` with ``s`` in {-1, 0, 1}: j's image was taken ``s`` periods up in y,
    so its velocity is ``v_j + s * le_rate * L_y`` along x (Lees–Edwards).
    """
    s = 0.0
    if g[4] != 0.0:
        ly = g[1]
        if dy > 0.5 * ly:
            dy -= ly
            dx -= g[6]
            s = -1.0
        elif dy < -0.5 * ly:
            dy += ly
            dx += g[6]
            s = 1.0
    if g[3] != 0.0:
        dx -= g[0] * np.floor(dx / g[0] + 0.5)
    if g[5] != 0.0:
        dz -= g[2] * np.floor(dz / g[2] + 0.5)
    return dx, dy, dz, s


@jit(fastmath=FASTMATH, inline="always")
def image_k(dx, dy, dz, g):
    """:func:`image` that also returns the periods added: ``(dx, dy, dz, kx, ky, kz)`` (floats)."""
    ky = 0.0
    if g[4] != 0.0:
        ly = g[1]
        if dy > 0.5 * ly:
            ky = -1.0
        elif dy < -0.5 * ly:
            ky = 1.0
        dy += ky * ly
        dx += ky * g[6]
    kx = 0.0
    if g[3] != 0.0:
        kx = -np.floor(dx / g[0] + 0.5)
        dx += kx * g[0]
    kz = 0.0
    if g[5] != 0.0:
        kz = -np.floor(dz / g[2] + 0.5)
        dz += kz * g[2]
    return dx, dy, dz, kx, ky, kz


@jit(fastmath=FASTMATH, inline="always")
def _wrap1(u, lo, L):
    u -= lo
    if u < 0.0 or u >= L:
        u -= L * np.floor(u / L)
        if u >= L:  # round-off of a tiny negative u
            u = 0.0
    return lo + u


@jit(fastmath=FASTMATH, inline="always")
def wrap(x0, x1, x2, vx, w):
    """Position wrapped into the box and v_x remapped (Lees–Edwards) (``w`` from :func:`wgeom`)."""
    if w[9] != 0.0:
        if x1 >= w[1] + w[4]:
            x1 -= w[4]
            x0 -= w[10]
            vx -= w[9]
        elif x1 < w[1]:
            x1 += w[4]
            x0 += w[10]
            vx += w[9]
    if w[6] != 0.0:
        x0 = _wrap1(x0, w[0], w[3])
    if w[7] != 0.0:
        x1 = _wrap1(x1, w[1], w[4])
    if w[8] != 0.0:
        x2 = _wrap1(x2, w[2], w[5])
    return x0, x1, x2, vx


@jit(inline="always")
def outside(x0, x1, x2, w, dim):
    """True if a position left the domain on a non-periodic axis or is not finite."""
    for d in range(dim):
        u = (x0 if d == 0 else (x1 if d == 1 else x2)) - w[d]
        if not (u >= 0.0 and u <= w[3 + d]):
            if w[6 + d] == 0.0 or not (u == u):
                return True
    return False
