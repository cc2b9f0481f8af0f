"""Slow, obvious reference code for the DEM engine's tests (after stumpy's ``tests/naive.py``).

O(N^2) pair search under the minimum image (periodic and Lees–Edwards) or over the explicit
rotated images of a periodic wedge, the contact law written plainly with numpy vectors one contact
at a time, and one velocity-Verlet step written out. No
code is shared with :mod:`micromacro.dem`. Conventions as the engine's
(:mod:`micromacro.dem.contacts`): ``n`` from i to j, force by i on j, ``v_c = v_j - v_i -
(r_i w_i + r_j w_j) x n``; a flat wall k is contact partner ``j = -1 - k`` with ``n = -side e_axis``.
"""
from dataclasses import dataclass

import numpy as np


def rot_z(a, angle):
    """Vector(s) ``a`` [..., 3] rotated by ``angle`` about the z axis (a plain rotation matrix)."""
    c, s = np.cos(angle), np.sin(angle)
    R = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    return np.asarray(a, float) @ R.T


def wedge_images(xi, xj, angle, lz=None):
    """Every image ``R(k angle) x_j`` (k = -1, 0, 1; z periodic with length ``lz`` if given) as
    (k, separation from x_i); ``xj`` may be [..., 3]."""
    out = []
    for k in (-1, 0, 1):
        d = rot_z(xj, k * angle) - xi
        if lz is not None:
            d[..., 2] -= lz * np.round(d[..., 2] / lz)
        out.append((k, d))
    return out


def _wedge_lz(lo, hi, periodic):
    return float(hi[2] - lo[2]) if periodic[2] else None


def min_image(d, lo, hi, periodic, le_rate=0.0, offset=0.0):
    """Minimum image of separations ``d`` [..., dim] (x_j - x_i) and the LE image index s [...] (j's image s
    periods up in y)."""
    d = np.array(d, dtype=float)
    L = np.asarray(hi, float) - np.asarray(lo, float)
    s = np.zeros(d.shape[:-1], int)
    if le_rate != 0.0:
        s = np.where(d[..., 1] > 0.5 * L[1], -1, np.where(d[..., 1] < -0.5 * L[1], 1, 0))
        d[..., 1] += s * L[1]
        d[..., 0] += s * offset
    for a in range(d.shape[-1]):
        if periodic[a]:
            d[..., a] -= L[a] * np.round(d[..., a] / L[a])
    return d, s


def pairs_within(x, radius, lo, hi, periodic, le_rate=0.0, offset=0.0, extra=0.0, wedge=None):
    """Set of (i, j), i < j, with ``|x_j - x_i| < r_i + r_j + extra`` (minimum image), by brute force.

    With ``wedge`` (the opening angle of a periodic wedge about z, 3D): the set of (i, j, k), i < j,
    with ``|R(k wedge) x_j - x_i| < r_i + r_j + extra`` over the explicit images (:func:`wedge_images`).
    """
    out = set()
    if wedge is not None:
        lz = _wedge_lz(lo, hi, periodic)
        for i in range(len(x)):
            for k, d in wedge_images(x[i], x[i + 1:], wedge, lz):
                near = np.nonzero((d * d).sum(1) < (radius[i] + radius[i + 1:] + extra) ** 2)[0]
                out.update((i, i + 1 + int(m), k) for m in near)
        return out
    for i in range(len(x)):
        d, _ = min_image(x[i + 1:] - x[i], lo, hi, periodic, le_rate, offset)
        near = np.nonzero((d * d).sum(1) < (radius[i] + radius[i + 1:] + extra) ** 2)[0]
        out.update((i, i + 1 + int(k)) for k in near)
    return out


@dataclass
class Law:
    """Hookean spring-dashpot, Coulomb-limited tangential spring (Cundall & Strack).

    Dashpots ``d_n, d_t``: ``restitution``: ``2 beta sqrt(m_eff k)`` with ``beta = -ln e / sqrt(pi^2 +
    ln^2 e)``; ``rate``: ``m_eff gamma``; ``none``: 0.
    """

    kn: float
    kt: float
    mu: float
    damping: str = "restitution"
    restitution: float = 1.0
    gamma_n: float = 0.0
    gamma_t: float = 0.0
    frictional: bool = True

    def dashpots(self, meff):
        if self.damping == "restitution":
            le = np.log(self.restitution)
            beta = -le / np.sqrt(np.pi**2 + le**2)
            return 2 * beta * np.sqrt(meff * self.kn), 2 * beta * np.sqrt(meff * self.kt)
        if self.damping == "rate":
            return meff * self.gamma_n, meff * self.gamma_t
        return 0.0, 0.0

    def contact(self, nrm, delta, vrel, w, meff, spring, dt):
        """Force by i on j of one contact, its tangential part and the new spring.

        ``f_n = k_n delta - d_n v_n``; ``xi += v_t dt`` (3D: ``xi`` first turned into the tangent
        plane, length kept), ``f_t = -k_t xi - d_t v_t``, Coulomb ``|f_t| <= mu |f_n|`` with
        ``xi = -(f_t + d_t v_t) / k_t`` at the limit. 2D: ``w`` the scalar ``r_i w_i + r_j w_j``,
        ``xi`` a scalar along ``t = (-n_y, n_x)``; 3D: vectors.
        """
        dn, dtc = self.dashpots(meff)
        vn = vrel @ nrm
        fn = self.kn * delta - dn * vn
        if len(nrm) == 2:
            t = np.array([-nrm[1], nrm[0]])
            vt = vrel @ t - w
            ft = 0.0
            if self.frictional:
                spring = spring + vt * dt
                ft = -self.kt * spring - dtc * vt
                if abs(ft) > self.mu * abs(fn):
                    ft = np.sign(ft) * self.mu * abs(fn)
                    spring = -(ft + dtc * vt) / self.kt
            return fn * nrm + ft * t, ft * t, spring
        vc = vrel - np.cross(w, nrm)
        vt = vc - (vc @ nrm) * nrm
        ftv = np.zeros(3)
        if self.frictional:
            h = np.array(spring, dtype=float)
            if h @ h > 0:
                hp = h - (h @ nrm) * nrm
                if hp @ hp > 0:
                    hp *= np.linalg.norm(h) / np.linalg.norm(hp)
                h = hp
            spring = h + vt * dt
            ftv = -self.kt * spring - dtc * vt
            if np.linalg.norm(ftv) > self.mu * abs(fn):
                ftv *= self.mu * abs(fn) / np.linalg.norm(ftv)
                spring = -(ftv + dtc * vt) / self.kt
        return fn * nrm + ftv, ftv, spring


def _torque(r, nrm, ftv):
    """Torque ``-r n x f_t`` (the z component in 2D)."""
    if len(nrm) == 2:
        return -r * np.array([nrm[0] * ftv[1] - nrm[1] * ftv[0]])
    return -r * np.cross(nrm, ftv)


def forces(x, v, omega, radius, mass, lo, hi, periodic, law, dt, hist, le_rate=0.0, offset=0.0, group=None,
           flat=(), wedge=None):
    """Contact forces and torques of all touching pairs and flat-wall contacts.

    Parameters
    ----------
    v, omega : ndarray
        The velocities the contact law sees (the engine's dashpot velocities).
    law : Law
    hist : dict
        ``{(i, j): spring}`` oriented from i to j (j = -1 - k for flat wall k), in i's frame; missing: zero.
    group : ndarray [n], optional
        Glued grains (``>= 0``) have infinite mass in contacts (``m_eff = m_free``; the plain
        ``m_i m_j / (m_i + m_j)`` between two walls) and no contacts within their own wall.
    flat : sequence of (axis, position, side)
        Flat walls; the wall contact sees ``v_j = 0``, ``m_eff = m_i``.
    wedge : float, optional
        Opening angle of a periodic wedge about z (3D): j is seen through its image ``R(k wedge)
        x_j`` (:func:`pairs_within`), with v_j and omega_j turned alike, and the force and torque on
        j turned back by ``-k wedge``.

    Returns
    -------
    F : ndarray [n, dim], T : ndarray [n, dr] (dr = omega's), new_hist : dict, pair_force : dict
        ``pair_force[(i, j)]``: the force by i on j (by the grain on the wall for flat walls), in i's frame.
    """
    n, dim = x.shape
    L = np.asarray(hi, float) - np.asarray(lo, float)
    group = np.full(n, -1) if group is None else np.asarray(group)
    inv = np.where(group >= 0, 0.0, 1.0 / mass)
    F = np.zeros((n, dim))
    T = np.zeros((n, omega.shape[1]))
    rot = omega.shape[1] > 0
    new, pf = {}, {}
    if wedge is None:
        pairs = [(i, j, 0) for i, j in pairs_within(x, radius, lo, hi, periodic, le_rate, offset)]
    else:
        pairs = pairs_within(x, radius, lo, hi, periodic, wedge=wedge)
    for i, j, k in sorted(pairs):
        if group[i] >= 0 and group[i] == group[j]:
            continue
        if wedge is None:
            d, s = min_image(x[j] - x[i], lo, hi, periodic, le_rate, offset)
            vj, wj = v[j], omega[j]
        else:
            d, s = dict(wedge_images(x[i], x[j], wedge, _wedge_lz(lo, hi, periodic)))[k], 0
            vj, wj = rot_z(v[j], k * wedge), (rot_z(omega[j], k * wedge) if rot else omega[j])
        dist = np.linalg.norm(d)
        nrm = d / dist
        meff = 1.0 / (inv[i] + inv[j]) if inv[i] + inv[j] > 0 else mass[i] * mass[j] / (mass[i] + mass[j])
        vrel = vj - v[i]
        vrel[0] += s * le_rate * L[1]
        w = radius[i] * omega[i] + radius[j] * wj if rot else np.zeros(1 if dim == 2 else 3)
        f, ftv, new[(i, j)] = law.contact(nrm, radius[i] + radius[j] - dist, vrel, w[0] if dim == 2 else w,
                                          meff, hist.get((i, j), 0.0 if dim == 2 else np.zeros(3)), dt)
        F[j] += rot_z(f, -k * wedge) if k else f
        F[i] -= f
        pf[(i, j)] = f
        if rot:
            T[i] += _torque(radius[i], nrm, ftv)
            tj = _torque(radius[j], nrm, ftv)
            T[j] += rot_z(tj, -k * wedge) if k else tj
    for k, (axis, position, side) in enumerate(flat):
        for i in range(n):
            h = (x[i, axis] - position) * side
            if h >= radius[i]:
                continue
            nrm = np.zeros(dim)
            nrm[axis] = -side
            w = radius[i] * omega[i] if rot else np.zeros(1 if dim == 2 else 3)
            key = (i, -1 - k)
            f, ftv, new[key] = law.contact(nrm, radius[i] - h, -v[i], w[0] if dim == 2 else w, mass[i],
                                           hist.get(key, 0.0 if dim == 2 else np.zeros(3)), dt)
            F[i] -= f
            pf[key] = f
            if rot:
                T[i] += _torque(radius[i], nrm, ftv)
    return F, T, new, pf


@dataclass
class Wall:
    """A rigid wall of glued grains: velocity ``V``; on ``axis`` (-1: none) ``M dV/dt = F_w + F_ext - c V``."""

    velocity: np.ndarray
    axis: int = -1
    load: float = 0.0
    mass: float = 1.0
    damping: float = 0.0
    force: np.ndarray = None


def _servo(walls, hdt):
    for w in walls:
        if w.axis >= 0:
            a = w.axis
            w.velocity[a] += hdt * (w.force[a] + w.load - w.damping * w.velocity[a]) / w.mass


def verlet_step(x, v, omega, f, torque, mass, inertia, group, walls, dt, gravity, predicted, forces_at):
    """One step of velocity Verlet from a full step (Allen & Tildesley 2nd ed., sec. 3.2.1), written out.

    walls:  ``V += dt/2 (F_w + F_ext - c V) / M`` on the servo axis (before and after the forces);
    free grains: ``v' = v + dt/2 (f/m + g)``, ``x1 = x + dt v'``, ``w' = w + dt/2 T/I``;
    glued grains: ``v' = V``, ``x1 = x + dt V``, ``w' = 0``;
    forces at ``x1`` seen with ``u = v' + dt/2 (f/m + g)``, ``w' + dt/2 T/I`` (``predicted``,
    Groot & Warren 1997, lambda = 1/2; glued: ``V``, 0) or ``v'``, ``w'`` (half step);
    free grains: ``v1 = v' + dt/2 (F1/m + g)``, ``w1 = w' + dt/2 T1/I``; ``F_w`` = sum of F1 on the
    wall's grains.

    ``forces_at(x1, u, w_u)`` returns ``(F1, T1, ...)``. ``walls`` (list of :class:`Wall`) are
    advanced in place. Returns ``(x1, v1, w1, u, forces_at's result)``.
    """
    hdt = 0.5 * dt
    free = group < 0
    a0 = f / mass[:, None] + gravity
    rot = omega.shape[1] > 0
    alpha0 = torque / inertia[:, None] if rot else omega
    _servo(walls, hdt)
    vh = np.where(free[:, None], v + hdt * a0, 0.0)
    wh = np.where(free[:, None], omega + hdt * alpha0, 0.0)
    for k, w in enumerate(walls):
        vh[group == k] = w.velocity
    x1 = x + dt * vh
    u = np.where(free[:, None], vh + hdt * a0, vh) if predicted else vh
    wu = np.where(free[:, None], wh + hdt * alpha0, 0.0) if predicted else wh
    out = forces_at(x1, u, wu)
    F1, T1 = out[0], out[1]
    v1 = np.where(free[:, None], vh + hdt * (F1 / mass[:, None] + gravity), vh)
    w1 = np.where(free[:, None], wh + hdt * T1 / inertia[:, None], 0.0) if rot else wh
    for k, w in enumerate(walls):
        w.force = F1[group == k].sum(0)
    _servo(walls, hdt)
    return x1, v1, w1, u, out
