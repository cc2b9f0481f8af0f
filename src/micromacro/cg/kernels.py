"""Coarse-graining kernels and the compiled deposition loops.

This module owns the smoothing functions of the coarse-graining (Goldhirsch 2010;
Weinhart, Thornton, Luding & Bokhove 2012) and the four numba loops that spread
particle and contact quantities onto a grid. Everything here works on plain
arrays; :mod:`micromacro.cg.coarse` validates input, builds those arrays from a
snapshot and wraps the results.

Kernels, all normalised to unit integral, of width ``w`` (a length):

- ``"gaussian"``: ``psi(u) = exp(-u^2 / 2w^2) / (sqrt(2 pi) w erf(3/sqrt 2))`` for
  ``|u| < 3w``, else 0 (truncated at 3w and renormalised, so mass is conserved
  exactly);
- ``"lucy"``: ``psi(u) = 5/(4c) (1 + 3q)(1 - q)^3``, ``q = |u|/c < 1``, with cutoff
  ``c = 3w`` (the same support as the Gaussian; its standard deviation is
  ``c sqrt(2/21) = 0.926 w``);
- ``"heaviside"``: ``psi(u) = 1/w`` for ``-w/2 < u <= w/2``: a bin of full width ``w``
  centred on the grid point (the papers' binning when the grid spacing is ``w``).

Two-dimensional (r, z) kernels are products ``psi(dr) psi(dz)`` of the 1D kernel:
square support, exact separability (which makes mass integrals exact under
tensor-product quadrature and the loops cheap); for the Gaussian this differs
from the radial kernel only by the shape of the truncation.

The line integral of the contact stress along a branch (Goldhirsch 2010;
Weinhart et al. 2012), ``int_0^1 psi(y - y_a - s dy) ds``, is exact in 1D: it is
``(Psi(y - y_a) - Psi(y - y_a - dy)) / dy`` with ``Psi`` the kernel's cumulative
function (midpoint value when ``|dy| < 1e-5 w``, where the difference would lose
digits). In (r, z) it is a Gauss-Legendre quadrature along the straight branch in
3D, whose curved image in the (r, z) plane the quadrature follows.

Parallel loops split the items into ``N_CHUNKS`` fixed contiguous slices, each
summing into its own buffer; buffers are merged in chunk order, so the result is
bitwise the same for any thread count.
"""
import math

import numpy as np
from numba import prange

from micromacro.kernels import FASTMATH, N_CHUNKS, jit

GAUSSIAN, LUCY, HEAVISIDE = 0, 1, 2
#: Kernel name -> integer id used inside compiled code.
KERNELS = {"gaussian": GAUSSIAN, "lucy": LUCY, "heaviside": HEAVISIDE}
#: Truncation of the Gaussian and cutoff of Lucy, in units of the width.
CUT = 3.0
#: Below this |dy| / w the branch line integral uses the midpoint value.
SMALL_DY = 1e-5

_ERF_CUT = math.erf(CUT / math.sqrt(2.0))
_GAUSS_NORM = 1.0 / (math.sqrt(2.0 * math.pi) * _ERF_CUT)


@jit(fastmath=FASTMATH)
def support(kind, w):
    """Half-width of the kernel's support (m): 3w, 3w or w/2."""
    if kind == HEAVISIDE:
        return 0.5 * w
    return CUT * w


@jit(fastmath=FASTMATH)
def value(kind, u, w):
    """1D kernel ``psi(u)`` (1/m) at offset ``u`` (m) for width ``w`` (m); formulas in the module docstring."""
    if kind == GAUSSIAN:
        if abs(u) >= CUT * w:
            return 0.0
        q = u / w
        return _GAUSS_NORM * math.exp(-0.5 * q * q) / w
    if kind == LUCY:
        c = CUT * w
        q = abs(u) / c
        if q >= 1.0:
            return 0.0
        p = 1.0 - q
        return 1.25 / c * (1.0 + 3.0 * q) * p * p * p
    if -0.5 * w < u <= 0.5 * w:
        return 1.0 / w
    return 0.0


@jit(fastmath=FASTMATH)
def cumulative(kind, u, w):
    """Cumulative kernel ``Psi(u) = int_{-inf}^u psi`` (dimensionless), exact for each kernel."""
    reach = support(kind, w)
    if u <= -reach:
        return 0.0
    if u >= reach:
        return 1.0
    if kind == GAUSSIAN:
        return 0.5 + 0.5 * math.erf(u / (math.sqrt(2.0) * w)) / _ERF_CUT
    if kind == LUCY:
        q = abs(u) / reach
        q2 = q * q
        g = 1.25 * q * (1.0 - 2.0 * q2 + 2.0 * q2 * q - 0.6 * q2 * q2)
        return 0.5 + g if u >= 0.0 else 0.5 - g
    return (u + 0.5 * w) / w


@jit(fastmath=FASTMATH)
def segment(kind, u0, du, w):
    """Exact line integral ``int_0^1 psi(u0 - s du) ds`` (1/m) of the 1D kernel.

    ``u0`` is the offset of the grid point from the segment's start, ``du`` the
    segment's extent along the axis (both m).
    """
    if abs(du) < SMALL_DY * w:
        return value(kind, u0 - 0.5 * du, w)
    return (cumulative(kind, u0, w) - cumulative(kind, u0 - du, w)) / du


@jit(fastmath=FASTMATH)
def _bounds(grid, a, b):
    """Index range [k0, k1) of the sorted ``grid`` inside the closed interval [a, b]."""
    return np.searchsorted(grid, a, side="left"), np.searchsorted(grid, b, side="right")


@jit(fastmath=FASTMATH)
def _chunk(ch, n):
    return ch * n // N_CHUNKS, (ch + 1) * n // N_CHUNKS


@jit(parallel=True, fastmath=FASTMATH)
def deposit_points_1d(pos, vals, shift, grid, kind, w, period):
    """Spread point values onto a 1D grid: ``out[k] = sum_i sum_m psi(y_k - y_i - m L) (vals_i + m shift_i)``.

    Parameters
    ----------
    pos : float64[n]
        Particle coordinates along the profile axis (m).
    vals : float64[n, q]
        Values carried by each particle (any units).
    shift : float64[n, q]
        Change of the values per periodic image ``m`` (the Lees-Edwards momentum
        shift ``m_i le_rate L_y`` of the image above; zeros otherwise).
    grid : float64[g]
        Strictly increasing grid coordinates (m).
    kind : int
        Kernel id (:data:`KERNELS`).
    w : float
        Kernel width (m).
    period : float
        Box length along the axis when periodic (images m = -1, 0, 1), else 0.

    Returns
    -------
    float64[g, q]
        Deposited values per unit length (units of ``vals`` / m).
    """
    n, q = vals.shape
    g = grid.size
    reach = support(kind, w)
    n_img = 1 if period > 0.0 else 0
    buf = np.zeros((N_CHUNKS, g, q))
    for ch in prange(N_CHUNKS):
        i0, i1 = _chunk(ch, n)
        for i in range(i0, i1):
            for m in range(-n_img, n_img + 1):
                y = pos[i] + m * period
                k0, k1 = _bounds(grid, y - reach, y + reach)
                for k in range(k0, k1):
                    wt = value(kind, grid[k] - y, w)
                    if wt != 0.0:
                        for c in range(q):
                            buf[ch, k, c] += wt * (vals[i, c] + m * shift[i, c])
    out = np.zeros((g, q))
    for ch in range(N_CHUNKS):
        out += buf[ch]
    return out


@jit(parallel=True, fastmath=FASTMATH)
def deposit_segments_1d(start, delta, vals, grid, kind, w, period):
    """Spread values along straight segments onto a 1D grid with the exact line integral.

    ``out[k] = sum_c sum_m vals_c int_0^1 psi(y_k - (a_c + m L) - s d_c) ds``.

    Parameters
    ----------
    start, delta : float64[c]
        Segment start coordinate ``a_c`` and extent ``d_c`` along the axis (m).
    vals : float64[c, q]
        Values carried by each segment (e.g. the flattened ``f (x) b``, N m).
    grid, kind, w, period
        As in :func:`deposit_points_1d`.

    Returns
    -------
    float64[g, q]
        Deposited values per unit length.
    """
    n, q = vals.shape
    g = grid.size
    reach = support(kind, w)
    n_img = 1 if period > 0.0 else 0
    buf = np.zeros((N_CHUNKS, g, q))
    for ch in prange(N_CHUNKS):
        i0, i1 = _chunk(ch, n)
        for i in range(i0, i1):
            lo = min(0.0, delta[i])
            hi = max(0.0, delta[i])
            for m in range(-n_img, n_img + 1):
                a = start[i] + m * period
                k0, k1 = _bounds(grid, a + lo - reach, a + hi + reach)
                for k in range(k0, k1):
                    wt = segment(kind, grid[k] - a, delta[i], w)
                    if wt != 0.0:
                        for c in range(q):
                            buf[ch, k, c] += wt * vals[i, c]
    out = np.zeros((g, q))
    for ch in range(N_CHUNKS):
        out += buf[ch]
    return out


@jit(parallel=True, fastmath=FASTMATH)
def deposit_points_2d(r, z, vals, rgrid, zgrid, kind, w):
    """Spread point values onto an (r, z) grid with the product kernel ``psi(r_k - r_i) psi(z_l - z_i)``.

    Parameters
    ----------
    r, z : float64[n]
        Particle coordinates (m).
    vals : float64[n, q]
        Values carried by each particle.
    rgrid, zgrid : float64[gr], float64[gz]
        Strictly increasing grid coordinates (m).
    kind, w
        Kernel id and width (m).

    Returns
    -------
    float64[gr, gz, q]
        Deposited values per unit area of the (r, z) plane (the caller divides by
        the wedge's arc length ``Theta r_k``).
    """
    n, q = vals.shape
    gr, gz = rgrid.size, zgrid.size
    reach = support(kind, w)
    buf = np.zeros((N_CHUNKS, gr, gz, q))
    for ch in prange(N_CHUNKS):
        wr = np.empty(gr)
        wz = np.empty(gz)
        i0, i1 = _chunk(ch, n)
        for i in range(i0, i1):
            a0, a1 = _bounds(rgrid, r[i] - reach, r[i] + reach)
            b0, b1 = _bounds(zgrid, z[i] - reach, z[i] + reach)
            for k in range(a0, a1):
                wr[k] = value(kind, rgrid[k] - r[i], w)
            for l in range(b0, b1):
                wz[l] = value(kind, zgrid[l] - z[i], w)
            for k in range(a0, a1):
                if wr[k] != 0.0:
                    for l in range(b0, b1):
                        wt = wr[k] * wz[l]
                        if wt != 0.0:
                            for c in range(q):
                                buf[ch, k, l, c] += wt * vals[i, c]
    out = np.zeros((gr, gz, q))
    for ch in range(N_CHUNKS):
        out += buf[ch]
    return out


@jit(parallel=True, fastmath=FASTMATH)
def deposit_segments_axisym(start, vec, tensor, rgrid, zgrid, kind, w, nodes, weights):
    """Spread contact tensors along 3D branch segments onto an (r, z) grid in the local cylindrical basis.

    For each segment ``x(s) = start + s vec`` and Gauss-Legendre node ``s_q`` with
    weight ``W_q`` (``sum W_q = 1``), the Cartesian tensor ``T`` is rotated into the
    basis ``(e_r, e_phi, e_z)`` at ``x(s_q)`` and deposited with the product kernel:
    ``out[k, l] += W_q psi(r_k - r(s_q)) psi(z_l - z(s_q)) R T R^T``.

    Parameters
    ----------
    start, vec : float64[c, 3]
        Segment start (m, cylinder axis = z axis through the origin) and vector (m).
    tensor : float64[c, 3, 3]
        Cartesian tensor per segment (e.g. ``f (x) b``, N m).
    rgrid, zgrid, kind, w
        As in :func:`deposit_points_2d`.
    nodes, weights : float64[nq]
        Quadrature nodes on [0, 1] and weights summing to 1.

    Returns
    -------
    float64[gr, gz, 9]
        Deposited tensors (row-major (r, phi, z) components) per unit area of the
        (r, z) plane.
    """
    n = start.shape[0]
    gr, gz = rgrid.size, zgrid.size
    nq = nodes.size
    reach = support(kind, w)
    buf = np.zeros((N_CHUNKS, gr, gz, 9))
    for ch in prange(N_CHUNKS):
        wr = np.empty(gr)
        wz = np.empty(gz)
        rot = np.zeros((3, 3))
        tc = np.empty(9)
        rot[2, 2] = 1.0
        i0, i1 = _chunk(ch, n)
        for i in range(i0, i1):
            for p in range(nq):
                x = start[i, 0] + nodes[p] * vec[i, 0]
                y = start[i, 1] + nodes[p] * vec[i, 1]
                zq = start[i, 2] + nodes[p] * vec[i, 2]
                rq = math.sqrt(x * x + y * y)
                cs = x / rq if rq > 0.0 else 1.0
                sn = y / rq if rq > 0.0 else 0.0
                rot[0, 0] = cs
                rot[0, 1] = sn
                rot[1, 0] = -sn
                rot[1, 1] = cs
                for a in range(3):
                    for b in range(3):
                        acc = 0.0
                        for al in range(3):
                            for be in range(3):
                                acc += rot[a, al] * rot[b, be] * tensor[i, al, be]
                        tc[3 * a + b] = acc * weights[p]
                a0, a1 = _bounds(rgrid, rq - reach, rq + reach)
                b0, b1 = _bounds(zgrid, zq - reach, zq + reach)
                for k in range(a0, a1):
                    wr[k] = value(kind, rgrid[k] - rq, w)
                for l in range(b0, b1):
                    wz[l] = value(kind, zgrid[l] - zq, w)
                for k in range(a0, a1):
                    if wr[k] != 0.0:
                        for l in range(b0, b1):
                            wt = wr[k] * wz[l]
                            if wt != 0.0:
                                for c in range(9):
                                    buf[ch, k, l, c] += wt * tc[c]
    out = np.zeros((gr, gz, 9))
    for ch in range(N_CHUNKS):
        out += buf[ch]
    return out
