"""Velocity-Verlet integration of translation and rotation, with the per-step guard checks.

This module owns the two half steps of the velocity-Verlet scheme (Allen & Tildesley,
*Computer Simulation of Liquids*, 2nd ed., sec. 3.2.1; the form of LAMMPS ``fix nve/sphere``):
kick ``v += dt/2 (F/m + g)``, ``w += dt/2 T/I``; drift ``x += dt v`` and, for polygons, ``theta += dt w``
(:func:`_turn_free`; free grains; glued grains take their wall's velocity and spin and move with
it); accumulate the displacement since the last neighbour
build. Positions are *not* wrapped here: they are wrapped (with the Lees–Edwards remap) only at a
neighbour build, so that each listed pair keeps a fixed image code between builds (as LAMMPS does
with its ghost atoms); between builds a grain is at most half a skin outside the box.

Velocity-dependent forces (the dashpots) act at time t + dt, when only the half-step velocity
v(t + dt/2) is known. LAMMPS uses it as it is, which lags by dt/2 and over-damps: the
restitution of a head-on collision with e = 0.1 comes out 8 % low at dt = t_c/50 (averaged
over the contact's start within a step; -4 % at t_c/100: first order in dt). By default the
drift also writes the predicted velocity ``vd = v(t + dt/2) + dt/2 a(t) = v(t) + dt a(t)``
(and ``omd`` likewise) for the dashpots, the modified velocity Verlet of Groot & Warren,
J. Chem. Phys. 107, 4423 (1997) with lambda = 1/2, whose error is second order: e within 0.5 %
at t_c/50. ``ps.vd`` with no rows selects LAMMPS's half-step scheme (``ContactModel(dashpot_velocity="half")``).

:func:`first_half` (kick + drift) starts a chunk; after each pair loop :func:`finish_step` merges
the per-chunk force buffers in chunk order, adds the contacts with the analytic walls (flat and
cylindrical, :mod:`micromacro.dem.walls`), stores ``F`` and ``T``,
kicks, sums the contact force on every rigid wall, and -- unless it is the chunk's last step --
already applies the next step's kick and drift to the free grains in the same parallel region
(two parallel regions per step in all: this one and the pair loop); :func:`move_glued` then
moves the wall grains once the servo walls have been updated (translated by ``V dt``, or, for a
rotating wall, turned about its axis by exactly ``Omega dt``). The two half kicks stay separate
additions, so a trajectory does not depend on where chunks end.

Everything runs over the run's fixed number of grain ranges, its work chunks (``prange``), deterministic for any thread
count. Guard flags: 1 a speed ``|v| dt`` above half the skin or a non-finite value (energy
blow-up / NaN), 2 a grain outside the domain on a non-periodic axis.
"""
import numpy as np
from numba import prange

from micromacro.dem.space import outside, wgeom
from micromacro.dem.walls import CYLINDER, cylinder_gap, cylinder_wall_force, flat_wall_force
from micromacro.dem.contacts import as_tuples
from micromacro.dem.flags import HOT
from micromacro.kernels import FASTMATH, jit

FLAG_BLOWUP = 1
FLAG_OUTSIDE = 2


@jit(inline="always")
def dashpot_velocities(ps):
    """(velocities, spins) the dashpots see: ``ps.vd``, ``ps.omd`` (predicted) or, when they have
    no rows, the half-step ``ps.v``, ``ps.om`` (LAMMPS's scheme; module docstring)."""
    return (ps.vd, ps.omd) if ps.vd.shape[0] > 0 else (ps.v, ps.om)


@jit(**HOT)
def _drift_range(ps, grav, dt, w, lim2, i0, i1):
    """Kick + drift + wrap of the free grains among i0..i1-1. Returns (flag, max |disp|^2).

    Straight-line code per dimension (a loop over a run-time ``dim`` cost 3x more); every drift
    of a free grain goes through this one function, so results do not depend on chunking.
    """
    dim = ps.x.shape[1]
    dr = ps.om.shape[1]
    hdt = 0.5 * dt
    m = 0.0
    bad = 0
    # displacement about the Lees-Edwards streaming profile (w[11] = le_rate, w[12] = y_mid)
    aff = w[13] != 0.0
    rate = w[11]
    ymid = w[12]
    x, v, f, disp, om, tq, vd, omd = ps.x, ps.v, ps.f, ps.disp, ps.om, ps.tq, ps.vd, ps.omd
    pred = vd.shape[0] > 0
    g0 = grav[0]
    g1 = grav[1]
    g2 = grav[2] if dim == 3 else 0.0
    walled = w[6] == 0.0 or w[7] == 0.0 or (dim == 3 and w[8] == 0.0)  # a non-periodic axis
    for i_ in range(i0, i1):
        i = np.uint64(i_)
        if ps.group[i] >= 0:
            continue
        im = ps.invm[i]
        vx = v[i, 0] + hdt * (f[i, 0] * im + g0)
        vy = v[i, 1] + hdt * (f[i, 1] * im + g1)
        y0 = x[i, 1]
        x0 = x[i, 0] + dt * vx
        x1 = y0 + dt * vy
        d0 = disp[i, 0] + dt * vx
        d1 = disp[i, 1] + dt * vy
        if aff:
            d0 -= dt * rate * (0.5 * (y0 + x1) - ymid)
        s = vx * vx + vy * vy
        q = d0 * d0 + d1 * d1
        if dim == 3:
            vz = v[i, 2] + hdt * (f[i, 2] * im + g2)
            x2 = x[i, 2] + dt * vz
            d2 = disp[i, 2] + dt * vz
            s += vz * vz
            q += d2 * d2
            v[i, 2] = vz
            disp[i, 2] = d2
        else:
            x2 = 0.0
            vz = 0.0
        ii = 0.0
        if dr > 0:
            ii = ps.invI[i]
            om[i, 0] += hdt * tq[i, 0] * ii
            if dr == 3:
                om[i, 1] += hdt * tq[i, 1] * ii
                om[i, 2] += hdt * tq[i, 2] * ii
        if pred:
            vd[i, 0] = vx + hdt * (f[i, 0] * im + g0)
            vd[i, 1] = vy + hdt * (f[i, 1] * im + g1)
            if dim == 3:
                vd[i, 2] = vz + hdt * (f[i, 2] * im + g2)
            for d in range(dr):
                omd[i, d] = om[i, d] + hdt * tq[i, d] * ii
        if not (s <= lim2):
            bad = FLAG_BLOWUP
        x[i, 0] = x0
        x[i, 1] = x1
        if dim == 3:
            x[i, 2] = x2
        v[i, 0] = vx
        v[i, 1] = vy
        disp[i, 0] = d0
        disp[i, 1] = d1
        if walled and bad == 0 and outside(x0, x1, x2, w, dim):
            bad = FLAG_OUTSIDE
        if q > m:
            m = q
    return bad, m


@jit(inline="always", **HOT)
def turn(th, i, a):
    """Turn polygon i by ``a`` (rad): ``th[i] = (theta, cos theta, sin theta)``."""
    t = th[i, 0] + a
    th[i, 0] = t
    th[i, 1] = np.cos(t)
    th[i, 2] = np.sin(t)


@jit(**HOT)
def _turn_free(ps, dt):
    """Polygon orientations of the free grains after their drift: ``theta += dt w`` (w at the half step).
    A serial pass of its own, outside the chunk loops, so that the disks' drift compiles as before."""
    for i_ in range(ps.x.shape[0]):
        i = np.uint64(i_)
        if ps.group[i] < 0:
            turn(ps.th, i, dt * ps.om[i, 0])


@jit(**HOT)
def _first_chunk(c, ps, grav, dt, w, lim2, flags, dmax):
    n = ps.x.shape[0]
    k = flags.shape[0]
    bad, m = _drift_range(ps, grav, dt, w, lim2, (c * n) // k, ((c + 1) * n) // k)
    flags[c] = bad
    dmax[c] = m


@jit(fastmath=FASTMATH, parallel=True)
def first_half(ps, box, ws, grav, dt, off, flags, dmax):
    """Kick + drift of all grains; ``flags``, ``dmax`` [chunks] out (guard flag, max |disp|^2)."""
    vlim = 0.5 * box.geo[2] / dt
    w = wgeom(box, off)
    for c in prange(flags.shape[0]):
        _first_chunk(c, ps, grav, dt, w, vlim * vlim, flags, dmax)
    if ps.th.shape[1] > 0:
        _turn_free(ps, dt)
    move_glued(ps, ws, box, dt, off, flags, dmax)


@jit(fastmath=FASTMATH)
def first_half_serial(ps, box, ws, grav, dt, off, flags, dmax):
    """:func:`first_half` on the calling thread (same chunks, same bytes)."""
    vlim = 0.5 * box.geo[2] / dt
    w = wgeom(box, off)
    for c in range(flags.shape[0]):
        _first_chunk(c, ps, grav, dt, w, vlim * vlim, flags, dmax)
    if ps.th.shape[1] > 0:
        _turn_free(ps, dt)
    move_glued(ps, ws, box, dt, off, flags, dmax)


@jit(fastmath=FASTMATH)
def move_glued(ps, ws, box, dt, off, flags, dmax):
    """Drift of the wall grains ``ws.members`` with their wall's velocity (serial; after the servo kick).

    Folds its guard flag and max |disp|^2 into ``flags[0]``, ``dmax[0]``.
    """
    dim = ps.x.shape[1]
    dr = ps.om.shape[1]
    w = wgeom(box, off)
    pred = ps.vd.shape[0] > 0
    for k in range(ws.members.shape[0]):
        i = ws.members[k]
        g = ps.group[i]
        q = 0.0
        if ws.spin[g, 0] != 0.0:
            _turn_glued(ps, ws, i, g, dt, pred)
            for d in range(dim):
                q += ps.disp[i, d] * ps.disp[i, d]
        else:
            for d in range(dim):
                u = ws.vel[g, d]
                ps.v[i, d] = u
                if pred:
                    ps.vd[i, d] = u
                ps.x[i, d] += dt * u
                ps.disp[i, d] += dt * u
                q += ps.disp[i, d] * ps.disp[i, d]
            for d in range(dr):
                ps.om[i, d] = 0.0
                if pred:
                    ps.omd[i, d] = 0.0
        if ps.th.shape[1] > 0:  # a polygon turns with its wall
            turn(ps.th, i, dt * ps.om[i, 0])
        x2 = ps.x[i, 2] if dim == 3 else 0.0
        if flags[0] == 0 and outside(ps.x[i, 0], ps.x[i, 1], x2, w, dim):
            flags[0] = FLAG_OUTSIDE
        if q > dmax[0]:
            dmax[0] = q


@jit(fastmath=FASTMATH, inline="always")
def _turn_glued(ps, ws, i, g, dt, pred):
    """Move glued grain i of rotating wall g one step: ``x' = c' + R(Omega dt)(x - c)`` with ``c' = c + V dt``
    (an exact rotation about the moving centre), ``v' = V + Omega e_z x (x' - c')``, spin ``Omega e_z``.

    The distance from the axis changes only by round-off (a few 1e-17 relative per step; a drift along
    the tangent, ``x += v dt``, would add ``(Omega dt)^2 / 2`` per step, ~1e-8 at Omega dt = 1e-4)."""
    dim = ps.x.shape[1]
    dr = ps.om.shape[1]
    om, cs, sn = ws.spin[g, 0], ws.spin[g, 1], ws.spin[g, 2]
    c0 = ws.center[g, 0] + ws.disp[g, 0]
    c1 = ws.center[g, 1] + ws.disp[g, 1]
    a0 = ps.x[i, 0] - c0
    a1 = ps.x[i, 1] - c1
    b0 = cs * a0 - sn * a1
    b1 = sn * a0 + cs * a1
    u0 = ws.vel[g, 0]
    u1 = ws.vel[g, 1]
    x0 = c0 + dt * u0 + b0
    x1 = c1 + dt * u1 + b1
    ps.disp[i, 0] += x0 - ps.x[i, 0]
    ps.disp[i, 1] += x1 - ps.x[i, 1]
    ps.x[i, 0] = x0
    ps.x[i, 1] = x1
    ps.v[i, 0] = u0 - om * b1
    ps.v[i, 1] = u1 + om * b0
    if dim == 3:
        u2 = ws.vel[g, 2]
        ps.x[i, 2] += dt * u2
        ps.disp[i, 2] += dt * u2
        ps.v[i, 2] = u2
    for d in range(dr):
        ps.om[i, d] = om if d == dr - 1 else 0.0
    if pred:
        for d in range(dim):
            ps.vd[i, d] = ps.v[i, d]
        for d in range(dr):
            ps.omd[i, d] = ps.om[i, d]


@jit()
def glued_members(ps, ws):
    """Refill ``ws.members`` with the internal indices of the glued grains (after a sort)."""
    k = 0
    for i in range(ps.group.shape[0]):
        if ps.group[i] >= 0:
            ws.members[k] = i
            k += 1


@jit(**HOT)
def _finish_chunk(c, ps, fl, ws, grav, dt, fbuf, tbuf, model, par, record, ovf, advance, w, lim2, mo, flags, dmax):
    n = ps.x.shape[0]
    k = flags.shape[0]
    i0 = (c * n) // k
    i1 = ((c + 1) * n) // k
    ovf[c] = _finish_range(c, i0, i1, ps, fl, ws, grav, 0.5 * dt, fbuf, tbuf, model, par, dt, record, mo)
    if advance:
        bad, m = _drift_range(ps, grav, dt, w, lim2, i0, i1)
        flags[c] = bad
        dmax[c] = m
    else:
        flags[c] = 0
        dmax[c] = 0.0


@jit(fastmath=FASTMATH, parallel=True)
def finish_step(ps, fl, ws, box, grav, dt, fbuf, tbuf, model, par, record, ovf, advance, off, flags, dmax):
    """Merge forces, add flat walls, second half kick; then, if ``advance``, kick + drift of the free grains.

    ``ovf`` [chunks] out: largest excess overlap ``delta - max_overlap 2 r`` of flat-wall
    contacts; ``flags``, ``dmax`` as :func:`first_half` (free grains only); ``off`` is the
    Lees–Edwards shift at the time reached by the drift. With ``dt = 0`` nothing moves (forces
    only).
    """
    vlim = 0.5 * box.geo[2] / dt if dt > 0 else np.inf
    w = wgeom(box, off)
    for c in prange(flags.shape[0]):
        _finish_chunk(c, ps, fl, ws, grav, dt, fbuf, tbuf, model, par, record, ovf, advance, w, vlim * vlim,
                      box.geo[3], flags, dmax)
    if advance and ps.th.shape[1] > 0:
        _turn_free(ps, dt)


@jit(fastmath=FASTMATH)
def finish_step_serial(ps, fl, ws, box, grav, dt, fbuf, tbuf, model, par, record, ovf, advance, off, flags, dmax):
    """:func:`finish_step` on the calling thread (same chunks, same bytes)."""
    vlim = 0.5 * box.geo[2] / dt if dt > 0 else np.inf
    w = wgeom(box, off)
    for c in range(flags.shape[0]):
        _finish_chunk(c, ps, fl, ws, grav, dt, fbuf, tbuf, model, par, record, ovf, advance, w, vlim * vlim,
                      box.geo[3], flags, dmax)
    if advance and ps.th.shape[1] > 0:
        _turn_free(ps, dt)


@jit(**HOT)
def _cylinder_rows(c, k, i0, i1, ps, fl, vc, wc, ids, pr, dt, record, mo, ovm):
    """Contacts of grains i0..i1-1 with cylinder wall k (:func:`micromacro.dem.walls.cylinder_wall_force`):
    forces and torques added to the grains, minus the force and the axial torque to the wall's chunk sums.
    Returns the largest excess overlap so far. A call of its own (not inlined), so that the flat-wall and
    merge loops of :func:`_finish_range` compile as they did before cylinders existed."""
    dim = ps.x.shape[1]
    dr = ps.om.shape[1]
    hd = fl.hist.shape[2]
    rot = dr > 0
    R = fl.pos[k]
    side = fl.side[k]
    om = fl.omega[k]
    for i_ in range(i0, i1):
        i = np.uint64(i_)
        x0 = ps.x[i, 0]
        x1 = ps.x[i, 1]
        r = ps.radius[i]
        h, n0, n1 = cylinder_gap(x0, x1, R, side)
        if h >= r:
            for d in range(hd):
                fl.hist[k, i, d] = 0.0
            if record:
                for d in range(dim):
                    fl.pf[k, i, d] = 0.0
            continue
        h0 = fl.hist[k, i, 0] if hd > 0 else 0.0
        h1 = fl.hist[k, i, 1] if hd == 3 else 0.0
        h2 = fl.hist[k, i, 2] if hd == 3 else 0.0
        a0, a1, a2, b0, b1, b2, h0, h1, h2, tz = cylinder_wall_force(
            x0, x1, side, R, om, h, n0, n1, r, ps.mass[i], vc[i, 0], vc[i, 1], vc[i, 2] if dim == 3 else 0.0,
            wc[i, 0] if rot else 0.0, wc[i, 1] if dr == 3 else 0.0, wc[i, 2] if dr == 3 else 0.0,
            h0, h1, h2, ids, pr, dt, dim)
        if hd > 0:
            fl.hist[k, i, 0] = h0
        if hd == 3:
            fl.hist[k, i, 1] = h1
            fl.hist[k, i, 2] = h2
        if record:
            fl.pf[k, i, 0] = -a0
            fl.pf[k, i, 1] = -a1
            if dim == 3:
                fl.pf[k, i, 2] = -a2
        ps.f[i, 0] += a0
        ps.f[i, 1] += a1
        fl.part[c, k, 0] -= a0
        fl.part[c, k, 1] -= a1
        fl.tpart[c, k, 0] += tz
        if dim == 3:
            ps.f[i, 2] += a2
            fl.part[c, k, 2] -= a2
        if dr >= 1:
            if dr == 3:
                ps.tq[i, 0] += b0
                ps.tq[i, 1] += b1
                ps.tq[i, 2] += b2
            else:
                ps.tq[i, 0] += b0
        q = (r - h) - mo * 2.0 * r
        if q > ovm:
            ovm = q
    return ovm


@jit(**HOT)
def _finish_range(c, i0, i1, ps, fl, ws, grav, hdt, fbuf, tbuf, model, par, dt, record, mo):
    n, dim = ps.x.shape
    dr = ps.om.shape[1]
    nf = fl.axis.shape[0]
    nw = ws.vel.shape[0]
    hd = fl.hist.shape[2]
    rot = dr > 0
    ids, pr = as_tuples(model, par)
    ovm = -np.inf
    f, tq, v, om = ps.f, ps.tq, ps.v, ps.om
    vc, wc = dashpot_velocities(ps)
    for k in range(nw):
        for d in range(dim):
            ws.part[c, k, d] = 0.0
    for k in range(nf):
        for d in range(dim):
            fl.part[c, k, d] = 0.0
        fl.tpart[c, k, 0] = 0.0
    # 1. merge the chunk buffers in chunk order
    for i_ in range(i0, i1):
        i = np.uint64(i_)
        f0 = 0.0
        f1 = 0.0
        for cc in range(fbuf.shape[0]):
            f0 += fbuf[cc, i, 0]
            f1 += fbuf[cc, i, 1]
            fbuf[cc, i, 0] = 0.0
            fbuf[cc, i, 1] = 0.0
        f[i, 0] = f0
        f[i, 1] = f1
        if dim == 3:
            f2 = 0.0
            for cc in range(fbuf.shape[0]):
                f2 += fbuf[cc, i, 2]
                fbuf[cc, i, 2] = 0.0
            f[i, 2] = f2
        if dr >= 1:
            t0 = 0.0
            for cc in range(fbuf.shape[0]):
                t0 += tbuf[cc, i, 0]
                tbuf[cc, i, 0] = 0.0
            tq[i, 0] = t0
            if dr == 3:
                t1 = 0.0
                t2 = 0.0
                for cc in range(fbuf.shape[0]):
                    t1 += tbuf[cc, i, 1]
                    t2 += tbuf[cc, i, 2]
                    tbuf[cc, i, 1] = 0.0
                    tbuf[cc, i, 2] = 0.0
                tq[i, 1] = t1
                tq[i, 2] = t2
    # 2. analytic walls
    for k in range(nf):
        if fl.kind[k] == CYLINDER:
            ovm = _cylinder_rows(c, k, i0, i1, ps, fl, vc, wc, ids, pr, dt, record, mo, ovm)
            continue
        a = fl.axis[k]
        for i_ in range(i0, i1):
            i = np.uint64(i_)
            h = (ps.x[i, a] - fl.pos[k]) * fl.side[k]
            r = ps.radius[i]
            if h >= r:
                for d in range(hd):
                    fl.hist[k, i, d] = 0.0
                if record:
                    for d in range(dim):
                        fl.pf[k, i, d] = 0.0
                continue
            h0 = fl.hist[k, i, 0] if hd > 0 else 0.0
            h1 = fl.hist[k, i, 1] if hd == 3 else 0.0
            h2 = fl.hist[k, i, 2] if hd == 3 else 0.0
            a0, a1, a2, b0, b1, b2, h0, h1, h2 = flat_wall_force(
                a, fl.side[k], h, r, ps.mass[i], vc[i, 0], vc[i, 1], vc[i, 2] if dim == 3 else 0.0,
                wc[i, 0] if rot else 0.0, wc[i, 1] if dr == 3 else 0.0, wc[i, 2] if dr == 3 else 0.0,
                h0, h1, h2, ids, pr, dt, dim)
            if hd > 0:
                fl.hist[k, i, 0] = h0
            if hd == 3:
                fl.hist[k, i, 1] = h1
                fl.hist[k, i, 2] = h2
            if record:
                fl.pf[k, i, 0] = -a0
                fl.pf[k, i, 1] = -a1
                if dim == 3:
                    fl.pf[k, i, 2] = -a2
            f[i, 0] += a0
            f[i, 1] += a1
            fl.part[c, k, 0] -= a0
            fl.part[c, k, 1] -= a1
            if dim == 3:
                f[i, 2] += a2
                fl.part[c, k, 2] -= a2
            if dr >= 1:
                tq[i, 0] += b0
                if dr == 3:
                    tq[i, 1] += b1
                    tq[i, 2] += b2
            q = (r - h) - mo * 2.0 * r
            if q > ovm:
                ovm = q
    # 3. second half kick (free grains) and the force on each rigid wall
    g0 = grav[0]
    g1 = grav[1]
    g2 = grav[2] if dim == 3 else 0.0
    for i_ in range(i0, i1):
        i = np.uint64(i_)
        g = ps.group[i]
        if g < 0:
            im = ps.invm[i]
            v[i, 0] += hdt * (f[i, 0] * im + g0)
            v[i, 1] += hdt * (f[i, 1] * im + g1)
            if dim == 3:
                v[i, 2] += hdt * (f[i, 2] * im + g2)
            if dr >= 1:
                ii = ps.invI[i]
                om[i, 0] += hdt * tq[i, 0] * ii
                if dr == 3:
                    om[i, 1] += hdt * tq[i, 1] * ii
                    om[i, 2] += hdt * tq[i, 2] * ii
        else:
            ws.part[c, g, 0] += f[i, 0]
            ws.part[c, g, 1] += f[i, 1]
            if dim == 3:
                ws.part[c, g, 2] += f[i, 2]
    return ovm
