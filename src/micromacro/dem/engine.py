"""The compiled step loop: K whole steps (integrate, rebuild check, rebuild, forces) per call.

This module owns the order of one time step, written once for 2D and 3D:

1. servo walls: half kick with the last forces; ``step += 1``, ``t = step * dt``;
2. :func:`~micromacro.dem.integrate.first_half` (kick, drift, wrap, guard flags);
3. if ``2 max|disp| + |Delta LE shift| > skin``: sort by cell and rebuild the half list
   (return to Python on overflow, which regrows and resumes mid-step);
4. :func:`~micromacro.dem.forces.pair_forces`, then
   :func:`~micromacro.dem.integrate.second_half` (flat walls, kick, wall sums), servo half kick;
5. overlap guard.

Python only runs between chunks (:class:`micromacro.dem.simulation.Simulation`). ``t`` is
recomputed as ``step * dt`` so that trajectories do not depend on the chunk length.
"""
from collections import namedtuple

import numpy as np

from micromacro.dem.boundaries import le_offset, reduce_parts, servo_kick
from micromacro.dem.forces import pair_forces
from micromacro.dem.guard import BLOWUP, OK, OUTSIDE, OVERFLOW, OVERLAP
from micromacro.dem.integrate import FLAG_BLOWUP, first_half, second_half
from micromacro.dem.neighbours import build_list, sort_and_extract
from micromacro.kernels import N_CHUNKS, jit

#: Work buffers: ``fbuf`` [N_CHUNKS, n, dim], ``tbuf`` [N_CHUNKS, n, dr] (zero between steps),
#: ``ovp``, ``ovf``, ``dmax`` float64[N_CHUNKS], ``flags`` int64[N_CHUNKS].
Bufs = namedtuple("Bufs", "fbuf tbuf ovp ovf dmax flags")
#: Model: ``ids`` int64[5] slot ids, ``par`` float64[N_PAR], ``grav`` float64[dim].
Model = namedtuple("Model", "ids par grav")


def allocate_bufs(n, dim, dr):
    return Bufs(np.zeros((N_CHUNKS, n, dim)), np.zeros((N_CHUNKS, n, dr)), np.zeros(N_CHUNKS), np.zeros(N_CHUNKS),
                np.zeros(N_CHUNKS), np.zeros(N_CHUNKS, np.int64))


@jit()
def offset_at(box, t):
    if box.geo[1] != 0.0:
        return le_offset(t, box)
    return 0.0


@jit()
def forces_and_kick(ps, box, nl, ws, fl, mdl, bufs, t, dt, hdt, record):
    """Forces at time t and the second half kick with ``hdt`` (0: forces only).

    Returns the largest overlap fraction of the step.
    """
    off = offset_at(box, t)
    pair_forces(ps, nl, box, mdl.ids, mdl.par, bufs.fbuf, bufs.tbuf, off, dt, record, bufs.ovp)
    second_half(ps, fl, ws, mdl.grav, hdt, bufs.fbuf, bufs.tbuf, mdl.ids, mdl.par, dt, record, bufs.ovf)
    reduce_parts(ws.part, ws.force)
    reduce_parts(fl.part, fl.force)
    servo_kick(ws, hdt)
    m = 0.0
    for c in range(N_CHUNKS):
        m = max(m, bufs.ovp[c], bufs.ovf[c])
    return m


@jit()
def rebuild(ps, box, nl, fl, t):
    """Sort by cell, carry history, build the list. Returns pairs needed (> capacity: overflow)."""
    sort_and_extract(ps, nl, fl, box, t)
    return build_list(ps, nl, box, offset_at(box, t))


@jit()
def run_chunk(ps, box, nl, ws, fl, mdl, bufs, clock, ctr, nsteps, resume, record_last):
    """Advance ``nsteps`` steps.

    Parameters
    ----------
    clock : float64[2]
        (t, dt); ``t`` is updated.
    ctr : int64[4]
        (step, status, -, -); ``status`` is set to a :mod:`~micromacro.dem.guard` code.
    resume : bool
        The first step is a pending one whose drift and rebuild are done (after an overflow).
    record_last : bool
        Record pair forces at the last step (for measurements and snapshots).

    Returns
    -------
    int
        Steps completed; fewer than ``nsteps`` when ``ctr[1] != OK``.
    """
    dt = clock[1]
    hdt = 0.5 * dt
    cap = nl.j.shape[0]
    mo = box.geo[3]
    ctr[1] = OK
    for s in range(nsteps):
        if not (s == 0 and resume):
            servo_kick(ws, hdt)
            ctr[0] += 1
            t = ctr[0] * dt
            clock[0] = t
            first_half(ps, box, ws, mdl.grav, dt, offset_at(box, t), bufs.flags, bufs.dmax)
            nw, dim = ws.vel.shape
            for k in range(nw):
                for d in range(dim):
                    ws.disp[k, d] += dt * ws.vel[k, d]
            bad = 0
            m = 0.0
            for c in range(N_CHUNKS):
                if bufs.flags[c] != 0 and bad == 0:
                    bad = bufs.flags[c]
                m = max(m, bufs.dmax[c])
            if bad != 0:
                ctr[1] = BLOWUP if bad == FLAG_BLOWUP else OUTSIDE
                return s
            if 2.0 * np.sqrt(m) + abs(box.geo[1] * t - nl.finfo[0]) > box.geo[2]:
                if rebuild(ps, box, nl, fl, t) > cap:
                    ctr[1] = OVERFLOW
                    return s
        record = record_last and s == nsteps - 1
        ov = forces_and_kick(ps, box, nl, ws, fl, mdl, bufs, clock[0], dt, hdt, record)
        if ov > mo:
            ctr[1] = OVERLAP
            return s + 1
    return nsteps
