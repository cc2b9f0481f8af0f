"""Velocity-Verlet integration of translation and rotation, with the per-step guard checks.

This module owns the two half steps of the velocity-Verlet scheme (Allen & Tildesley,
*Computer Simulation of Liquids*, 2nd ed., sec. 3.2.1; the form of LAMMPS ``fix nve/sphere``):

``first_half``: ``v += dt/2 (F/m + g)``, ``w += dt/2 T/I``, ``x += dt v`` (free grains); glued grains
take their wall's velocity and move with it; positions are wrapped (periodic, Lees–Edwards
remap); the displacement since the last neighbour build is accumulated and checked.

``second_half`` (after the pair loop): merges the per-chunk force buffers in chunk order, adds
the flat-wall contacts, stores ``F`` and ``T``, ``v += dt/2 (F/m + g)``, ``w += dt/2 T/I``, and sums
the contact force on every rigid wall. Velocity-dependent forces (damping) are evaluated with
the half-step velocities, as in LAMMPS.

Both run over ``N_CHUNKS`` fixed grain ranges (``prange``), so they are deterministic for any
thread count. Guard flags per chunk: 1 a speed ``|v| dt`` above half the skin or a non-finite
value (energy blow-up / NaN), 2 a grain outside the domain on a non-periodic axis.
"""
import numpy as np
from numba import prange

from micromacro.dem.boundaries import flat_wall_force, outside, wrap
from micromacro.kernels import FASTMATH, N_CHUNKS, jit

FLAG_BLOWUP = 1
FLAG_OUTSIDE = 2


@jit(fastmath=FASTMATH, parallel=True)
def first_half(ps, box, ws, grav, dt, off, flags, dmax):
    """Half kick + drift + wrap; ``flags``, ``dmax`` [N_CHUNKS] out (guard flag, max |disp|^2)."""
    for c in prange(N_CHUNKS):
        _first_half_chunk(c, ps, box, ws, grav, dt, off, flags, dmax)


@jit(fastmath=FASTMATH)
def _first_half_chunk(c, ps, box, ws, grav, dt, off, flags, dmax):
    n, dim = ps.x.shape
    dr = ps.om.shape[1]
    hdt = 0.5 * dt
    vlim = 0.5 * box.geo[2] / dt
    lim2 = vlim * vlim
    if True:
        i0 = (c * n) // N_CHUNKS
        i1 = ((c + 1) * n) // N_CHUNKS
        m = 0.0
        bad = 0
        for i in range(i0, i1):
            g = ps.group[i]
            s = 0.0
            if g < 0:
                im = ps.invm[i]
                for d in range(dim):
                    vd = ps.v[i, d] + hdt * (ps.f[i, d] * im + grav[d])
                    ps.v[i, d] = vd
                    ps.x[i, d] += dt * vd
                    ps.disp[i, d] += dt * vd
                    s += vd * vd
                ii = ps.invI[i]
                for d in range(dr):
                    ps.om[i, d] += hdt * ps.tq[i, d] * ii
            else:
                for d in range(dim):
                    vd = ws.vel[g, d]
                    ps.v[i, d] = vd
                    ps.x[i, d] += dt * vd
                    ps.disp[i, d] += dt * vd
                    s += vd * vd
                for d in range(dr):
                    ps.om[i, d] = 0.0
            if not (s <= lim2):
                bad = FLAG_BLOWUP
            wrap(ps.x, ps.v, i, box, off, dim)
            if bad == 0 and outside(ps.x, i, box, dim):
                bad = FLAG_OUTSIDE
            q = 0.0
            for d in range(dim):
                q += ps.disp[i, d] * ps.disp[i, d]
            if q > m:
                m = q
        flags[c] = bad
        dmax[c] = m


@jit(fastmath=FASTMATH, parallel=True)
def second_half(ps, fl, ws, grav, hdt, fbuf, tbuf, model, par, dt, record, ovf):
    """Merge forces, add flat walls, half kick; per-chunk wall partial sums; ``ovf`` out."""
    for c in prange(N_CHUNKS):
        _second_half_chunk(c, ps, fl, ws, grav, hdt, fbuf, tbuf, model, par, dt, record, ovf)


@jit(fastmath=FASTMATH)
def _second_half_chunk(c, ps, fl, ws, grav, hdt, fbuf, tbuf, model, par, dt, record, ovf):
    n, dim = ps.x.shape
    dr = ps.om.shape[1]
    nf = fl.axis.shape[0]
    nw = ws.vel.shape[0]
    if True:
        i0 = (c * n) // N_CHUNKS
        i1 = ((c + 1) * n) // N_CHUNKS
        ovm = 0.0
        for k in range(nw):
            for d in range(dim):
                ws.part[c, k, d] = 0.0
        for k in range(nf):
            for d in range(dim):
                fl.part[c, k, d] = 0.0
        for i in range(i0, i1):
            f0 = 0.0
            f1 = 0.0
            f2 = 0.0
            t0 = 0.0
            t1 = 0.0
            t2 = 0.0
            for cc in range(N_CHUNKS):
                f0 += fbuf[cc, i, 0]
                f1 += fbuf[cc, i, 1]
                fbuf[cc, i, 0] = 0.0
                fbuf[cc, i, 1] = 0.0
                if dim == 3:
                    f2 += fbuf[cc, i, 2]
                    fbuf[cc, i, 2] = 0.0
                if dr >= 1:
                    t0 += tbuf[cc, i, 0]
                    tbuf[cc, i, 0] = 0.0
                if dr == 3:
                    t1 += tbuf[cc, i, 1]
                    t2 += tbuf[cc, i, 2]
                    tbuf[cc, i, 1] = 0.0
                    tbuf[cc, i, 2] = 0.0
            for k in range(nf):
                a0, a1, a2, b0, b1, b2, q = flat_wall_force(ps, fl, k, i, model, par, dt, record, dim)
                if q > 0.0:
                    f0 += a0
                    f1 += a1
                    f2 += a2
                    t0 += b0
                    t1 += b1
                    t2 += b2
                    fl.part[c, k, 0] -= a0
                    fl.part[c, k, 1] -= a1
                    if dim == 3:
                        fl.part[c, k, 2] -= a2
                    if q > ovm:
                        ovm = q
            ps.f[i, 0] = f0
            ps.f[i, 1] = f1
            if dim == 3:
                ps.f[i, 2] = f2
            if dr >= 1:
                ps.tq[i, 0] = t0
            if dr == 3:
                ps.tq[i, 1] = t1
                ps.tq[i, 2] = t2
            g = ps.group[i]
            if g < 0:
                im = ps.invm[i]
                ps.v[i, 0] += hdt * (f0 * im + grav[0])
                ps.v[i, 1] += hdt * (f1 * im + grav[1])
                if dim == 3:
                    ps.v[i, 2] += hdt * (f2 * im + grav[2])
                if dr >= 1:
                    ii = ps.invI[i]
                    ps.om[i, 0] += hdt * t0 * ii
                    if dr == 3:
                        ps.om[i, 1] += hdt * t1 * ii
                        ps.om[i, 2] += hdt * t2 * ii
            else:
                ws.part[c, g, 0] += f0
                ws.part[c, g, 1] += f1
                if dim == 3:
                    ws.part[c, g, 2] += f2
        ovf[c] = ovm
