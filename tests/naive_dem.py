"""Slow, obvious reference code for the DEM engine's tests (after stumpy's ``tests/naive.py``).

O(N^2) pair search under the minimum image (periodic and Lees–Edwards) or over the explicit
rotated images of a periodic wedge, and the contact law written plainly with numpy vectors, one
pair at a time. Conventions as the engine's (:mod:`micromacro.dem.contacts`): ``n`` from i to j,
force by i on j, ``v_c = v_j - v_i - (r_i w_i + r_j w_j) x n``.
"""
import numpy as np


def rot_z(a, angle):
    """Vector(s) ``a`` [..., 3] rotated by ``angle`` about the z axis (a plain rotation matrix)."""
    c, s = np.cos(angle), np.sin(angle)
    R = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    return np.asarray(a, float) @ R.T


def wedge_images(xi, xj, angle, lz=None):
    """Every image ``R(k angle) x_j`` (k = -1, 0, 1; z periodic with length ``lz`` if given) as
    (k, separation from x_i)."""
    out = []
    for k in (-1, 0, 1):
        d = rot_z(xj, k * angle) - xi
        if lz is not None:
            d[2] -= lz * np.round(d[2] / lz)
        out.append((k, d))
    return out


def pairs_within_wedge(x, radius, angle, extra=0.0, lz=None):
    """Set of (i, j, k), i < j, with ``|R(k angle) x_j - x_i| < r_i + r_j + extra`` over the explicit images."""
    out = set()
    n = len(x)
    for i in range(n):
        for j in range(i + 1, n):
            for k, d in wedge_images(x[i], x[j], angle, lz):
                if d @ d < (radius[i] + radius[j] + extra) ** 2:
                    out.add((i, j, k))
    return out


def min_image(d, lo, hi, periodic, le_rate=0.0, offset=0.0):
    """Minimum image of separation ``d`` (x_j - x_i) and the LE image index s (j's image s periods up in y)."""
    d = np.array(d, dtype=float)
    L = np.asarray(hi, float) - np.asarray(lo, float)
    s = 0
    if le_rate != 0.0:
        if d[1] > 0.5 * L[1]:
            d[1] -= L[1]
            d[0] -= offset
            s = -1
        elif d[1] < -0.5 * L[1]:
            d[1] += L[1]
            d[0] += offset
            s = 1
    for a in range(len(d)):
        if periodic[a]:
            d[a] -= L[a] * np.round(d[a] / L[a])
    return d, s


def pairs_within(x, radius, lo, hi, periodic, le_rate=0.0, offset=0.0, extra=0.0):
    """Set of (i, j), i < j, with ``|x_j - x_i| < r_i + r_j + extra`` (minimum image), by brute force."""
    out = set()
    n = len(x)
    for i in range(n):
        for j in range(i + 1, n):
            d, _ = min_image(x[j] - x[i], lo, hi, periodic, le_rate, offset)
            if np.dot(d, d) < (radius[i] + radius[j] + extra) ** 2:
                out.add((i, j))
    return out


def forces(x, v, omega, radius, mass, lo, hi, periodic, kn, kt, mu, beta, dt, hist, le_rate=0.0, offset=0.0,
           frictional=True, wedge=None):
    """Contact forces and torques of all touching pairs, restitution damping, Coulomb history.

    Parameters
    ----------
    hist : dict
        ``{(i, j): spring}`` oriented from i to j (scalar along t = (-n_y, n_x) in 2D, 3-vector in
        3D, in i's frame); missing pairs have zero spring.
    wedge : float, optional
        Opening angle of a periodic wedge about z (3D): j is seen through its nearest image
        ``R(k angle) x_j`` (:func:`wedge_images`), with v_j and omega_j turned alike, and the force
        and torque on j turned back by ``-k angle``.

    Returns
    -------
    F : ndarray [n, dim], T : ndarray [n, dr], new_hist : dict
    """
    n, dim = x.shape
    L = np.asarray(hi, float) - np.asarray(lo, float)
    F = np.zeros((n, dim))
    T = np.zeros((n, 1 if dim == 2 else 3))
    rot = omega.shape[1] > 0
    new = {}
    for i in range(n):
        for j in range(i + 1, n):
            k = 0
            vj, wj = v[j], (omega[j] if rot else None)
            if wedge is not None:
                lz = (hi[2] - lo[2]) if periodic[2] else None
                k, d = min(wedge_images(x[i], x[j], wedge, lz), key=lambda kd: kd[1] @ kd[1])
                vj = rot_z(v[j], k * wedge)
                wj = rot_z(omega[j], k * wedge) if rot else None
                s = 0
            else:
                d, s = min_image(x[j] - x[i], lo, hi, periodic, le_rate, offset)
            dist = np.linalg.norm(d)
            if dist >= radius[i] + radius[j]:
                continue
            nrm = d / dist
            delta = radius[i] + radius[j] - dist
            meff = mass[i] * mass[j] / (mass[i] + mass[j])
            dn = 2 * beta * np.sqrt(meff * kn)
            dtc = 2 * beta * np.sqrt(meff * kt)
            vrel = vj - v[i]
            vrel[0] += s * le_rate * L[1]
            vn = vrel @ nrm
            fn = kn * delta - dn * vn
            if dim == 2:
                t = np.array([-nrm[1], nrm[0]])
                w = (radius[i] * omega[i, 0] + radius[j] * omega[j, 0]) if rot else 0.0
                vt = vrel @ t - w
                ft = 0.0
                if frictional:
                    xi = hist.get((i, j), 0.0) + vt * dt
                    ft = -kt * xi - dtc * vt
                    if abs(ft) > mu * abs(fn):
                        ft = np.sign(ft) * mu * abs(fn)
                        xi = -(ft + dtc * vt) / kt
                    new[(i, j)] = xi
                f = fn * nrm + ft * t
                if rot:
                    T[i, 0] -= radius[i] * ft
                    T[j, 0] -= radius[j] * ft
            else:
                w = (radius[i] * omega[i] + radius[j] * wj) if rot else np.zeros(3)
                vc = vrel - np.cross(w, nrm)
                vt = vc - (vc @ nrm) * nrm
                ftv = np.zeros(3)
                if frictional:
                    h = np.array(hist.get((i, j), np.zeros(3)), dtype=float)
                    if h @ h > 0:
                        hp = h - (h @ nrm) * nrm
                        if hp @ hp > 0:
                            hp *= np.linalg.norm(h) / np.linalg.norm(hp)
                        h = hp
                    h = h + vt * dt
                    ftv = -kt * h - dtc * vt
                    if np.linalg.norm(ftv) > mu * abs(fn):
                        ftv *= mu * abs(fn) / np.linalg.norm(ftv)
                        h = -(ftv + dtc * vt) / kt
                    new[(i, j)] = h
                f = fn * nrm + ftv
                if rot:
                    tq = np.cross(nrm, ftv)
                    T[i] -= radius[i] * tq
                    T[j] -= radius[j] * (rot_z(tq, -k * wedge) if k else tq)
            F[j] += rot_z(f, -k * wedge) if k else f
            F[i] -= f
    return F, T, new
