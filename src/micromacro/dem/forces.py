"""Pair-force loop over the half Verlet list, split into fixed chunks for race-free threads.

This module owns the hot loop. The half list (pairs ``i < j``) is cut into the run's number of work
chunks (a :class:`~micromacro.dem.Simulation` setting, :data:`micromacro.kernels.N_CHUNKS` = 2 by default)
of owners ``i`` holding equal numbers of pairs (:func:`micromacro.dem.neighbours.build_list`);
chunk ``c`` accumulates into its own buffers ``fbuf[c]`` [n, dim] and ``tbuf[c]`` [n, dr], which
:func:`micromacro.dem.integrate.second_half` merges in chunk order. The work split does not
depend on the number of threads (a run uses at most as many threads as it has chunks), so the bytes
of every trajectory are the same for any ``NUMBA_NUM_THREADS``. Separate 2D and 3D loops exist because the tangential spring
(scalar vs vector) and the torque (scalar vs vector) differ; geometry, images and the law's
slots are shared (:mod:`micromacro.dem.space`, :mod:`micromacro.dem.contacts`).

The 3D loop is written once (:func:`_pairs_3d_loop`) and compiled in variants specialised on loop
invariants passed as constants: :func:`_pairs_3d_frictional` (spinning grains with springs, forces
not recorded: most steps of a frictional run), :func:`_pairs_3d` (run-time flags: recording steps,
frictionless or non-rotating runs) and :func:`_pairs_3d_wedge` (a periodic wedge: each pair's image
code turns j into i's frame and its force and torque back). :func:`_pair_chunk` picks one per chunk,
so a scene without a wedge runs the same machine code as before the wedge existed.

Polygons (2D, ``nv`` sides) have a loop of their own, :func:`_pairs_poly`: the list and images are
the disks' (bounding circles), the geometry is :func:`micromacro.dem.polygons.pair_points` and the
law, frictionless, is applied per penetrating vertex by :func:`~micromacro.dem.contacts.law_2d`
(module docstring of :mod:`micromacro.dem.polygons`), with the normal effective mass of the
contact point (rotation included, :func:`point_meff`).
"""
import numpy as np
from numba import prange

from micromacro.dem.contacts import as_tuples, law_2d, law_3d
from micromacro.dem.flags import HOT
from micromacro.dem.integrate import dashpot_velocities
from micromacro.dem.polygons import N_Q, Q_D, Q_NX, Q_NY, Q_PX, Q_PY, pair_points
from micromacro.dem.shapes import polygon_constants
from micromacro.dem.space import G_COS, G_SIN, G_WEDGE, rot_z
from micromacro.kernels import jit


@jit(**HOT)
def _pairs_2d(c, ps, nl, box, model, par, fb, tb, off, dt, record):
    U = box.geo[1]
    rot = ps.om.shape[1] > 0
    hd = nl.hist.shape[1]
    lx, ly = box.L[0], box.L[1]
    ids, pr = as_tuples(model, par)
    mo = box.geo[3]
    ovmax = -np.inf
    vel, spin = dashpot_velocities(ps)
    for i_ in range(nl.chunk[c], nl.chunk[c + 1]):
        i = np.uint64(i_)
        xi = ps.x[i, 0]
        yi = ps.x[i, 1]
        ri = ps.radius[i]
        vxi = vel[i, 0]
        vyi = vel[i, 1]
        wi = ri * spin[i, 0] if rot else 0.0
        ci = ps.cinvm[i]
        fxi = 0.0
        fyi = 0.0
        ti = 0.0
        for p_ in range(nl.start[i], nl.start[i + 1]):
            p = np.uint64(p_)
            j = np.uint64(nl.j[p])
            ky = np.float64(nl.sh[p, 1])
            dx = ps.x[j, 0] - xi + np.float64(nl.sh[p, 0]) * lx + ky * off
            dy = ps.x[j, 1] - yi + ky * ly
            rj = ps.radius[j]
            rs = ri + rj
            r2 = dx * dx + dy * dy
            if r2 >= rs * rs:
                if hd > 0:
                    nl.hist[p, 0] = 0.0
                if record:
                    nl.pf[p, 0] = 0.0
                    nl.pf[p, 1] = 0.0
                continue
            r = np.sqrt(r2)
            inv = 1.0 / r
            nx = dx * inv
            ny = dy * inv
            delta = rs - r
            dvx = vel[j, 0] - vxi + ky * U
            dvy = vel[j, 1] - vyi
            wsum = wi + rj * spin[j, 0] if rot else 0.0
            sm = ci + ps.cinvm[j]
            if sm > 0.0:
                meff = 1.0 / sm
            else:
                meff = ps.mass[i] * ps.mass[j] / (ps.mass[i] + ps.mass[j])
            xi0 = nl.hist[p, 0] if hd > 0 else 0.0
            fn, ft, xi0 = law_2d(nx, ny, delta, dvx, dvy, wsum, meff, xi0, ids, pr, dt)
            if hd > 0:
                nl.hist[p, 0] = xi0
            fx = fn * nx - ft * ny
            fy = fn * ny + ft * nx
            fb[j, 0] += fx
            fb[j, 1] += fy
            fxi -= fx
            fyi -= fy
            if rot:
                tb[j, 0] -= rj * ft
                ti -= ri * ft
            q = delta - mo * rs
            if q > ovmax:
                ovmax = q
            if record:
                nl.pf[p, 0] = fx
                nl.pf[p, 1] = fy
        fb[i, 0] += fxi
        fb[i, 1] += fyi
        if rot:
            tb[i, 0] += ti
    return ovmax


@jit(inline="always", **HOT)
def point_meff(ci, cj, ii, ij, rix, riy, rjx, rjy, nx, ny, mi, mj):
    """Normal effective mass of a contact point: ``1/m = 1/m_i + 1/m_j + (r_i x n)^2/I_i + (r_j x n)^2/I_j``
    (``ci``, ``cj`` contact inverse masses, ``ii``, ``ij`` inverse inertias, 0 for wall grains; two wall
    grains: ``m_i m_j/(m_i + m_j)`` as for disks)."""
    a = rix * ny - riy * nx
    b = rjx * ny - rjy * nx
    sm = ci + cj + ii * a * a + ij * b * b
    if sm > 0.0:
        return 1.0 / sm
    return mi * mj / (mi + mj)


@jit(**HOT)
def _pairs_poly(c, ps, nl, box, model, par, fb, tb, off, dt, record, nv):
    """Frictionless polygon pairs of chunk c; returns the largest excess depth ``d - max_overlap (r_i + r_j)``."""
    U = box.geo[1]
    lx, ly = box.L[0], box.L[1]
    ids, pr = as_tuples(model, par)
    mo = box.geo[3]
    k = polygon_constants(nv)
    pts = np.empty((2 * nv, N_Q))
    ovmax = -np.inf
    vel, spin = dashpot_velocities(ps)
    for i_ in range(nl.chunk[c], nl.chunk[c + 1]):
        i = np.uint64(i_)
        xi = ps.x[i, 0]
        yi = ps.x[i, 1]
        ri = ps.radius[i]
        cth = ps.th[i, 1]
        sth = ps.th[i, 2]
        vxi = vel[i, 0]
        vyi = vel[i, 1]
        wi = spin[i, 0]
        ci = ps.cinvm[i]
        ii = ps.invI[i] if ci > 0.0 else 0.0
        fxi = 0.0
        fyi = 0.0
        ti = 0.0
        for p_ in range(nl.start[i], nl.start[i + 1]):
            p = np.uint64(p_)
            j = np.uint64(nl.j[p])
            ky = np.float64(nl.sh[p, 1])
            dx = ps.x[j, 0] - xi + np.float64(nl.sh[p, 0]) * lx + ky * off
            dy = ps.x[j, 1] - yi + ky * ly
            rj = ps.radius[j]
            rs = ri + rj
            cnt = 0
            if dx * dx + dy * dy < rs * rs:
                cnt = pair_points(dx, dy, cth, sth, ri, ps.th[j, 1], ps.th[j, 2], rj, nv, k, pts)
            if cnt == 0:
                if record:
                    nl.pf[p, 0] = 0.0
                    nl.pf[p, 1] = 0.0
                continue
            cj = ps.cinvm[j]
            ij = ps.invI[j] if cj > 0.0 else 0.0
            vxj = vel[j, 0] + ky * U
            vyj = vel[j, 1]
            wj = spin[j, 0]
            fx = 0.0
            fy = 0.0
            tj = 0.0
            for q in range(cnt):
                nx = pts[q, Q_NX]
                ny = pts[q, Q_NY]
                rix = pts[q, Q_PX]
                riy = pts[q, Q_PY]
                rjx = rix - dx
                rjy = riy - dy
                d = pts[q, Q_D]
                # velocity of j's material point at the contact relative to i's
                dvx = vxj - wj * rjy - (vxi - wi * riy)
                dvy = vyj + wj * rjx - (vyi + wi * rix)
                meff = point_meff(ci, cj, ii, ij, rix, riy, rjx, rjy, nx, ny, ps.mass[i], ps.mass[j])
                fn, ft, xi0 = law_2d(nx, ny, d, dvx, dvy, 0.0, meff, 0.0, ids, pr, dt)
                gx = fn * nx
                gy = fn * ny
                fx += gx
                fy += gy
                tj += rjx * gy - rjy * gx
                ti -= rix * gy - riy * gx
                e = d - mo * rs
                if e > ovmax:
                    ovmax = e
            fb[j, 0] += fx
            fb[j, 1] += fy
            tb[j, 0] += tj
            fxi -= fx
            fyi -= fy
            if record:
                nl.pf[p, 0] = fx
                nl.pf[p, 1] = fy
        fb[i, 0] += fxi
        fb[i, 1] += fyi
        tb[i, 0] += ti
    return ovmax


@jit(inline="always", **HOT)
def _pairs_3d_loop(c, ps, nl, box, model, par, fb, tb, off, dt, record, rot, hist, wedge):
    """The 3D pair loop; ``record``, ``rot`` (rotational DOF) and ``hist`` (tangential springs) are
    loop invariants, passed as constants by :func:`_pairs_3d_frictional` so that LLVM drops their
    branches from the common case (≈ 5 % of R3's pair loop). ``wedge`` (always a constant) compiles
    the periodic-wedge variant: the image code ``k = sh[p, 0]`` turns ``x_j``, ``v_j``, ``omega_j`` by
    ``R(k Theta)`` into i's frame, and the force and torque on j are turned back by ``R(-k Theta)``
    (:mod:`micromacro.dem.space`); springs and recorded forces stay in i's frame."""
    U = box.geo[1]
    lx, ly, lz = box.L[0], box.L[1], box.L[2]
    cT = box.geo[G_COS]
    sT = box.geo[G_SIN]
    ids, pr = as_tuples(model, par)
    mo = box.geo[3]
    ovmax = -np.inf
    vel, spin = dashpot_velocities(ps)
    for i_ in range(nl.chunk[c], nl.chunk[c + 1]):
        i = np.uint64(i_)
        xi = ps.x[i, 0]
        yi = ps.x[i, 1]
        zi = ps.x[i, 2]
        ri = ps.radius[i]
        vxi = vel[i, 0]
        vyi = vel[i, 1]
        vzi = vel[i, 2]
        if rot:
            wxi = ri * spin[i, 0]
            wyi = ri * spin[i, 1]
            wzi = ri * spin[i, 2]
        else:
            wxi = 0.0
            wyi = 0.0
            wzi = 0.0
        ci = ps.cinvm[i]
        fxi = 0.0
        fyi = 0.0
        fzi = 0.0
        txi = 0.0
        tyi = 0.0
        tzi = 0.0
        for p_ in range(nl.start[i], nl.start[i + 1]):
            p = np.uint64(p_)
            j = np.uint64(nl.j[p])
            cw = 1.0
            sw = 0.0
            if wedge:
                kw = np.float64(nl.sh[p, 0])
                cw = cT if kw != 0.0 else 1.0
                sw = kw * sT
                xj0, xj1 = rot_z(ps.x[j, 0], ps.x[j, 1], cw, sw)
                ky = 0.0
                dx = xj0 - xi
                dy = xj1 - yi
            else:
                ky = np.float64(nl.sh[p, 1])
                dx = ps.x[j, 0] - xi + np.float64(nl.sh[p, 0]) * lx + ky * off
                dy = ps.x[j, 1] - yi + ky * ly
            dz = ps.x[j, 2] - zi + np.float64(nl.sh[p, 2]) * lz
            rj = ps.radius[j]
            rs = ri + rj
            r2 = dx * dx + dy * dy + dz * dz
            if r2 >= rs * rs:
                if hist:
                    nl.hist[p, 0] = 0.0
                    nl.hist[p, 1] = 0.0
                    nl.hist[p, 2] = 0.0
                if record:
                    nl.pf[p, 0] = 0.0
                    nl.pf[p, 1] = 0.0
                    nl.pf[p, 2] = 0.0
                continue
            r = np.sqrt(r2)
            inv = 1.0 / r
            nx = dx * inv
            ny = dy * inv
            nz = dz * inv
            delta = rs - r
            if wedge:
                vj0, vj1 = rot_z(vel[j, 0], vel[j, 1], cw, sw)
                dvx = vj0 - vxi
                dvy = vj1 - vyi
            else:
                dvx = vel[j, 0] - vxi + ky * U
                dvy = vel[j, 1] - vyi
            dvz = vel[j, 2] - vzi
            if rot:
                if wedge:
                    sj0, sj1 = rot_z(spin[j, 0], spin[j, 1], cw, sw)
                else:
                    sj0 = spin[j, 0]
                    sj1 = spin[j, 1]
                wx = wxi + rj * sj0
                wy = wyi + rj * sj1
                wz = wzi + rj * spin[j, 2]
            else:
                wx = 0.0
                wy = 0.0
                wz = 0.0
            sm = ci + ps.cinvm[j]
            if sm > 0.0:
                meff = 1.0 / sm
            else:
                meff = ps.mass[i] * ps.mass[j] / (ps.mass[i] + ps.mass[j])
            if hist:
                hx = nl.hist[p, 0]
                hy = nl.hist[p, 1]
                hz = nl.hist[p, 2]
            else:
                hx = 0.0
                hy = 0.0
                hz = 0.0
            fn, ftx, fty, ftz, hx, hy, hz = law_3d(nx, ny, nz, delta, dvx, dvy, dvz, wx, wy, wz, meff, hx, hy, hz,
                                                   ids, pr, dt)
            if hist:
                nl.hist[p, 0] = hx
                nl.hist[p, 1] = hy
                nl.hist[p, 2] = hz
            fx = fn * nx + ftx
            fy = fn * ny + fty
            fz = fn * nz + ftz
            if wedge:
                fj0, fj1 = rot_z(fx, fy, cw, -sw)
            else:
                fj0 = fx
                fj1 = fy
            fb[j, 0] += fj0
            fb[j, 1] += fj1
            fb[j, 2] += fz
            fxi -= fx
            fyi -= fy
            fzi -= fz
            if rot:
                # tau = -r n x f_t for both grains
                cx = ny * ftz - nz * fty
                cy = nz * ftx - nx * ftz
                cz = nx * fty - ny * ftx
                if wedge:
                    cj0, cj1 = rot_z(cx, cy, cw, -sw)
                else:
                    cj0 = cx
                    cj1 = cy
                tb[j, 0] -= rj * cj0
                tb[j, 1] -= rj * cj1
                tb[j, 2] -= rj * cz
                txi -= ri * cx
                tyi -= ri * cy
                tzi -= ri * cz
            q = delta - mo * rs
            if q > ovmax:
                ovmax = q
            if record:
                nl.pf[p, 0] = fx
                nl.pf[p, 1] = fy
                nl.pf[p, 2] = fz
        fb[i, 0] += fxi
        fb[i, 1] += fyi
        fb[i, 2] += fzi
        if rot:
            tb[i, 0] += txi
            tb[i, 1] += tyi
            tb[i, 2] += tzi
    return ovmax


@jit(**HOT)
def _pairs_3d(c, ps, nl, box, model, par, fb, tb, off, dt, record):
    return _pairs_3d_loop(c, ps, nl, box, model, par, fb, tb, off, dt, record, ps.om.shape[1] > 0,
                          nl.hist.shape[1] > 0, False)


@jit(**HOT)
def _pairs_3d_frictional(c, ps, nl, box, model, par, fb, tb, off, dt):
    """:func:`_pairs_3d` for spinning grains with tangential springs, forces not recorded (most steps)."""
    return _pairs_3d_loop(c, ps, nl, box, model, par, fb, tb, off, dt, False, True, True, False)


@jit(**HOT)
def _pairs_3d_wedge(c, ps, nl, box, model, par, fb, tb, off, dt, record):
    """:func:`_pairs_3d` in a periodic wedge (pairs across a seam seen through the turned image)."""
    return _pairs_3d_loop(c, ps, nl, box, model, par, fb, tb, off, dt, record, ps.om.shape[1] > 0,
                          nl.hist.shape[1] > 0, True)


@jit()
def _pair_chunk(c, ps, nl, box, model, par, fbuf, tbuf, off, dt, record, ovmax, nv):
    if nv > 0:
        ovmax[c] = _pairs_poly(c, ps, nl, box, model, par, fbuf[c], tbuf[c], off, dt, record, nv)
    elif ps.x.shape[1] == 2:
        ovmax[c] = _pairs_2d(c, ps, nl, box, model, par, fbuf[c], tbuf[c], off, dt, record)
    elif box.geo[G_WEDGE] != 0.0:
        ovmax[c] = _pairs_3d_wedge(c, ps, nl, box, model, par, fbuf[c], tbuf[c], off, dt, record)
    elif not record and ps.om.shape[1] > 0 and nl.hist.shape[1] > 0:
        ovmax[c] = _pairs_3d_frictional(c, ps, nl, box, model, par, fbuf[c], tbuf[c], off, dt)
    else:
        ovmax[c] = _pairs_3d(c, ps, nl, box, model, par, fbuf[c], tbuf[c], off, dt, record)


@jit(parallel=True)
def pair_forces(ps, nl, box, model, par, fbuf, tbuf, off, dt, record, ovmax, nv):
    """Accumulate all pair forces into the per-chunk buffers (which must be zero on entry).

    Parameters
    ----------
    fbuf : ndarray [chunks, n, dim]
    tbuf : ndarray [chunks, n, dr]
    off : float
        Lees–Edwards shift now, continued from its value at the last build (not reduced mod
        L_x: each pair's stored image code ``nl.sh`` was computed with the shift at the build).
    record : bool
        Also store each pair's force (by i on j) in ``nl.pf``.
    ovmax : ndarray [chunks]
        Out: largest excess overlap ``delta - max_overlap (r_i + r_j)`` of each chunk (> 0: the
        guard stops the run; -inf without contacts; polygons: the largest vertex depth).
    nv : int
        Sides of the polygons, 0 for disks and spheres.
    """
    for c in prange(fbuf.shape[0]):
        _pair_chunk(c, ps, nl, box, model, par, fbuf, tbuf, off, dt, record, ovmax, nv)


@jit()
def pair_forces_serial(ps, nl, box, model, par, fbuf, tbuf, off, dt, record, ovmax, nv):
    """:func:`pair_forces` on the calling thread (same chunks, same bytes; no thread start-up)."""
    for c in range(fbuf.shape[0]):
        _pair_chunk(c, ps, nl, box, model, par, fbuf, tbuf, off, dt, record, ovmax, nv)
