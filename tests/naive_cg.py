"""Slow, obvious reference implementations of the coarse-graining, for the tests.

Written from the definitions with Python loops, ``math`` and ``scipy.integrate.quad``
(no shared code with :mod:`micromacro.cg`), so that each compiled kernel and the
full profile path can be compared against them on small inputs.
"""
import math

import numpy as np
from scipy import integrate


def reach(name, w):
    return 0.5 * w if name == "heaviside" else 3.0 * w


def kernel(name, u, w):
    """1D kernel psi(u) (1/m)."""
    if name == "gaussian":
        if abs(u) >= 3.0 * w:
            return 0.0
        norm = w * math.sqrt(2.0 * math.pi) * math.erf(3.0 / math.sqrt(2.0))
        return math.exp(-u * u / (2.0 * w * w)) / norm
    if name == "lucy":
        c = 3.0 * w
        q = abs(u) / c
        return 5.0 / (4.0 * c) * (1.0 + 3.0 * q) * (1.0 - q) ** 3 if q < 1.0 else 0.0
    if name == "heaviside":
        return 1.0 / w if -0.5 * w < u <= 0.5 * w else 0.0
    raise ValueError(name)


def cumulative(name, u, w):
    """int_{-inf}^u psi by adaptive quadrature."""
    s = reach(name, w)
    if u <= -s:
        return 0.0
    top = min(u, s)
    return integrate.quad(lambda t: kernel(name, t, w), -s, top, points=[p for p in (0.0,) if -s < p < top],
                          epsabs=1e-14, epsrel=1e-13, limit=200)[0]


def line_integral(name, u0, du, w):
    """int_0^1 psi(u0 - s du) ds by adaptive quadrature, with the kernel's kinks as break points."""
    s_max = reach(name, w)
    breaks = []
    if du != 0.0:
        for edge in (-s_max, 0.0, s_max):
            t = (u0 - edge) / du
            if 0.0 < t < 1.0:
                breaks.append(t)
    return integrate.quad(lambda s: kernel(name, u0 - s * du, w), 0.0, 1.0, points=sorted(breaks) or None,
                          epsabs=1e-14, epsrel=1e-12, limit=200)[0]


def deposit_points_1d(pos, vals, shift, grid, name, w, period):
    out = np.zeros((len(grid), vals.shape[1]))
    images = (-1, 0, 1) if period > 0 else (0,)
    for i in range(len(pos)):
        for m in images:
            for k, y in enumerate(grid):
                out[k] += kernel(name, y - (pos[i] + m * period), w) * (vals[i] + m * shift[i])
    return out


def deposit_segments_1d(start, delta, vals, grid, name, w, period):
    out = np.zeros((len(grid), vals.shape[1]))
    images = (-1, 0, 1) if period > 0 else (0,)
    for i in range(len(start)):
        for m in images:
            for k, y in enumerate(grid):
                a = start[i] + m * period
                if abs(y - a) > abs(delta[i]) + reach(name, w):
                    continue
                out[k] += line_integral(name, y - a, delta[i], w) * vals[i]
    return out


def deposit_points_2d(r, z, vals, rgrid, zgrid, name, w):
    out = np.zeros((len(rgrid), len(zgrid), vals.shape[1]))
    for i in range(len(r)):
        for k, rk in enumerate(rgrid):
            for l, zl in enumerate(zgrid):
                out[k, l] += kernel(name, rk - r[i], w) * kernel(name, zl - z[i], w) * vals[i]
    return out


def deposit_segments_axisym(start, vec, tensor, rgrid, zgrid, name, w, n_quad):
    nodes, weights = np.polynomial.legendre.leggauss(n_quad)
    out = np.zeros((len(rgrid), len(zgrid), 3, 3))
    for i in range(len(start)):
        for t, wt in zip((nodes + 1) / 2, weights / 2):
            p = start[i] + t * vec[i]
            phi = math.atan2(p[1], p[0])
            basis = np.array([[math.cos(phi), math.sin(phi), 0.0], [-math.sin(phi), math.cos(phi), 0.0], [0, 0, 1.0]])
            local = basis @ tensor[i] @ basis.T
            rq = math.hypot(p[0], p[1])
            for k, rk in enumerate(rgrid):
                for l, zl in enumerate(zgrid):
                    out[k, l] += wt * kernel(name, rk - rq, w) * kernel(name, zl - p[2], w) * local
    return out.reshape(len(rgrid), len(zgrid), 9)


def _interp_periodic(grid, values, y, period, jump):
    """Linear interpolation of values [g, D] at y on a periodic grid, the image above shifted by jump."""
    g = len(grid)
    ext_y = np.concatenate(([grid[-1] - period], grid, [grid[0] + period]))
    ext_v = np.concatenate((values[-1:] - jump, values, values[:1] + jump))
    y = grid[0] + (y - grid[0]) % period
    return np.array([np.interp(y, ext_y, ext_v[:, a]) for a in range(values.shape[1])]) if g else None


def profile_fields(snap, points, axis, name, w, include_walls=False):
    """Density, momentum, kinetic stress, contact stress and fabric profiles, straight from the definitions."""
    dim = snap.dim
    extent = snap.box_hi - snap.box_lo
    area = float(np.prod(np.delete(extent, axis)))
    period = float(extent[axis]) if snap.periodic[axis] else 0.0
    jump = np.zeros(dim)
    if period > 0 and axis == 1:
        jump[0] = snap.le_rate * period
    images = (-1, 0, 1) if period > 0 else (0,)
    deposited = [k for k in range(snap.n) if include_walls or snap.group[k] < 0]
    vol = np.pi * snap.radius**2 if dim == 2 else 4.0 / 3.0 * np.pi * snap.radius**3
    g = len(points)
    rho = np.zeros(g)
    mom = np.zeros((g, dim))
    fabric = np.zeros((g, dim, dim))
    per_particle_fabric = np.zeros((snap.n, dim, dim))
    c = snap.contacts
    for k in range(len(c)):
        nn = np.outer(c.normal[k], c.normal[k])
        per_particle_fabric[c.i[k]] += nn
        if c.j[k] >= 0:
            per_particle_fabric[c.j[k]] += nn
    for p in deposited:
        for m in images:
            for k, y in enumerate(points):
                psi = kernel(name, y - (snap.x[p, axis] + m * period), w) / area
                rho[k] += psi * snap.mass[p]
                mom[k] += psi * snap.mass[p] * (snap.v[p] + m * jump)
                fabric[k] += psi * vol[p] * per_particle_fabric[p]
    with np.errstate(invalid="ignore"):
        vel = mom / rho[:, None]
    kinetic = np.zeros((g, dim, dim))
    for p in deposited:
        if period > 0:
            v_at = _interp_periodic(points, vel, snap.x[p, axis], period, jump)
        else:
            v_at = np.array([np.interp(snap.x[p, axis], points, vel[:, a]) for a in range(dim)])
        dv = snap.v[p] - v_at
        for m in images:
            for k, y in enumerate(points):
                psi = kernel(name, y - (snap.x[p, axis] + m * period), w) / area
                kinetic[k] += psi * snap.mass[p] * np.outer(dv, dv)
    contact = np.zeros((g, dim, dim))
    is_dep = np.zeros(snap.n, dtype=bool)
    is_dep[deposited] = True
    for k in range(len(c)):
        i, j = c.i[k], c.j[k]
        if j < 0:
            if not is_dep[i]:
                continue
            start, vec, f = snap.x[i], c.branch[k], c.force[k]
        elif is_dep[i] and is_dep[j]:
            start, vec, f = snap.x[i], c.branch[k], c.force[k]
        elif is_dep[i]:
            start, vec, f = snap.x[i], (snap.radius[i] - c.overlap[k] / 2) * c.normal[k], c.force[k]
        elif is_dep[j]:
            start, vec, f = snap.x[j], -(snap.radius[j] - c.overlap[k] / 2) * c.normal[k], -c.force[k]
        else:
            continue
        for m in images:
            for q, y in enumerate(points):
                a = start[axis] + m * period
                if abs(y - a) > abs(vec[axis]) + reach(name, w):
                    continue
                contact[q] += line_integral(name, y - a, vec[axis], w) / area * np.outer(f, vec)
    return {"density": rho, "momentum": mom, "velocity": vel, "kinetic_stress": kinetic,
            "contact_stress": contact, "fabric": fabric}
