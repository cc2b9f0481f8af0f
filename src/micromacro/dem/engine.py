"""The compiled step loop: K whole steps (integrate, rebuild check, rebuild, forces) per call.

This module owns the order of one time step, written once for 2D and 3D. A chunk starts with
the servo walls' half kick, ``step += 1``, ``t = step * dt`` and
:func:`~micromacro.dem.integrate.first_half` (kick, drift, wrap); then every step is

1. rebuild check (:class:`~micromacro.dem.simulation.Simulation`'s ``rebuild_rule``) -> sort by cell and rebuild the half
   list (on overflow return to Python, which regrows and resumes mid-step);
2. :func:`~micromacro.dem.forces.pair_forces` (parallel region 1) and the overlap guard;
3. :func:`~micromacro.dem.integrate.finish_step` (parallel region 2): analytic walls, second half
   kick, wall force sums and -- except at the chunk's last step -- the next step's kick and drift
   of the free grains;
4. serial: wall forces reduced in chunk order, servo half kicks, the wall grains moved
   (:func:`~micromacro.dem.integrate.move_glued`), guard flags.

Python only runs between chunks (:class:`micromacro.dem.simulation.Simulation`). ``t`` is
recomputed as ``step * dt`` so that trajectories do not depend on the chunk length.
"""
from collections import namedtuple

import numpy as np

from micromacro.dem.walls import reduce_parts, servo_kick
from micromacro.dem.forces import pair_forces, pair_forces_serial
from micromacro.dem.guard import BLOWUP, OK, OUTSIDE, OVERFLOW, OVERLAP
from micromacro.dem.integrate import (FLAG_BLOWUP, finish_step, finish_step_serial, first_half, first_half_serial,
                                      glued_members, move_glued)
from micromacro.dem.neighbours import build_list, offset_at, sort_and_extract
from micromacro.kernels import jit

#: Work buffers: ``fbuf`` [chunks, n, dim], ``tbuf`` [chunks, n, dr] (zero between steps),
#: ``ovp``, ``ovf``, ``dmax`` float64[chunks], ``flags`` int64[chunks].
Bufs = namedtuple("Bufs", "fbuf tbuf ovp ovf dmax flags")
#: Model: ``ids`` int64[5] slot ids, ``par`` float64[N_PAR], ``grav`` float64[dim], ``nv`` the polygons'
#: sides (0: disks and spheres).
Model = namedtuple("Model", "ids par grav nv")


def allocate_bufs(n, dim, dr, chunks):
    return Bufs(np.zeros((chunks, n, dim)), np.zeros((chunks, n, dr)), np.zeros(chunks), np.zeros(chunks),
                np.zeros(chunks), np.zeros(chunks, np.int64))


@jit()
def pair_offset(box, nl, t):
    """Lees–Edwards shift for the pair loop: the shift at the last build continued linearly."""
    return nl.finfo[2] + box.geo[1] * (t - nl.finfo[1])


@jit()
def _forces(par_, ps, nl, box, mdl, bufs, off, dt, record):
    if par_:
        pair_forces(ps, nl, box, mdl.ids, mdl.par, bufs.fbuf, bufs.tbuf, off, dt, record, bufs.ovp, mdl.nv)
    else:
        pair_forces_serial(ps, nl, box, mdl.ids, mdl.par, bufs.fbuf, bufs.tbuf, off, dt, record, bufs.ovp, mdl.nv)


@jit()
def _finish(par_, ps, fl, ws, box, mdl, bufs, dt, record, advance, off):
    if par_:
        finish_step(ps, fl, ws, box, mdl.grav, dt, bufs.fbuf, bufs.tbuf, mdl.ids, mdl.par, record, bufs.ovf,
                    advance, off, bufs.flags, bufs.dmax)
    else:
        finish_step_serial(ps, fl, ws, box, mdl.grav, dt, bufs.fbuf, bufs.tbuf, mdl.ids, mdl.par, record, bufs.ovf,
                           advance, off, bufs.flags, bufs.dmax)


@jit()
def forces_and_kick(ps, box, nl, ws, fl, mdl, bufs, t, dt, hdt, record, par_=False):
    """Forces at a full step t, from the state's (x, v), and the second half kick (``hdt = 0``:
    forces only, nothing moves). The dashpots see ``v`` itself (the predicted velocities ``vd``,
    ``omd``, when present, are set to it: at a full step v is known).

    Returns the largest excess overlap ``delta - max_overlap * (mean diameter)`` of the step
    (> 0: the guard must stop the run).
    """
    if ps.vd.shape[0] > 0:
        ps.vd[:, :] = ps.v
        ps.omd[:, :] = ps.om
    off = offset_at(box, t)
    _forces(par_, ps, nl, box, mdl, bufs, pair_offset(box, nl, t), dt, record)
    _finish(par_, ps, fl, ws, box, mdl, bufs, 2.0 * hdt, record, False, off)
    reduce_parts(ws.part, ws.force)
    reduce_parts(fl.part, fl.force)
    reduce_parts(fl.tpart, fl.torque)
    servo_kick(ws, hdt)
    m = -np.inf
    for c in range(bufs.ovp.shape[0]):
        m = max(m, bufs.ovp[c], bufs.ovf[c])
    return m


@jit()
def rebuild(ps, box, nl, fl, ws, t):
    """Sort by cell, carry history, build the list. Returns pairs needed (> capacity: overflow)."""
    sort_and_extract(ps, nl, fl, box, t)
    glued_members(ps, ws)
    return build_list(ps, nl, box)


@jit()
def _flags(bufs):
    bad = 0
    m = 0.0
    for c in range(bufs.flags.shape[0]):
        if bufs.flags[c] != 0 and bad == 0:
            bad = bufs.flags[c]
        m = max(m, bufs.dmax[c])
    if bad != 0:
        return (BLOWUP if bad == FLAG_BLOWUP else OUTSIDE), m
    return OK, m


@jit()
def _after_drift(ps, box, nl, fl, ws, bufs, dt, t):
    """Wall displacement, guard flags and rebuild after a drift to time t. Returns a status."""
    nw, dim = ws.vel.shape
    for k in range(nw):
        for d in range(dim):
            ws.disp[k, d] += dt * ws.vel[k, d]
        ws.angle[k] += dt * ws.spin[k, 0]
    status, m = _flags(bufs)
    if status != OK:
        return status
    if box.geo[5] != 0.0:  # affine rule (nl.finfo[1]: time of the last build)
        extra = abs(box.geo[0]) * (t - nl.finfo[1]) * box.geo[4]
    else:
        extra = abs(box.geo[1] * t - nl.finfo[0])
    if 2.0 * np.sqrt(m) + extra > box.geo[2]:
        need = rebuild(ps, box, nl, fl, ws, t)
        if nl.info[3] != 0:  # a grain came closer to the wedge's axis than r_inner
            return OUTSIDE
        if need > nl.j.shape[0]:
            return OVERFLOW
    return OK


@jit()
def run_chunk(ps, box, nl, ws, fl, mdl, bufs, clock, ctr, nsteps, resume, record_last, par_):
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
    par_ : bool
        Run the chunk loops on numba's threads (``prange``) or serially on the calling thread;
        both run the same fixed chunks, so the bytes are the same either way.

    Returns
    -------
    int
        Steps completed; fewer than ``nsteps`` when ``ctr[1] != OK``.
    """
    dt = clock[1]
    hdt = 0.5 * dt
    ctr[1] = OK
    if nsteps <= 0:
        return 0
    if not resume:
        servo_kick(ws, hdt)
        ctr[0] += 1
        t = ctr[0] * dt
        clock[0] = t
        if par_:
            first_half(ps, box, ws, mdl.grav, dt, offset_at(box, t), bufs.flags, bufs.dmax)
        else:
            first_half_serial(ps, box, ws, mdl.grav, dt, offset_at(box, t), bufs.flags, bufs.dmax)
        status = _after_drift(ps, box, nl, fl, ws, bufs, dt, t)
        if status != OK:
            ctr[1] = status
            return 0
    for s in range(nsteps):
        last = s == nsteps - 1
        record = record_last and last
        _forces(par_, ps, nl, box, mdl, bufs, pair_offset(box, nl, clock[0]), dt, record)
        m = -np.inf
        for c in range(bufs.ovp.shape[0]):
            m = max(m, bufs.ovp[c])
        if m > 0.0:
            ctr[1] = OVERLAP
            return s
        t_next = (ctr[0] + 1) * dt
        off_next = offset_at(box, t_next)
        _finish(par_, ps, fl, ws, box, mdl, bufs, dt, record, not last, off_next)
        reduce_parts(ws.part, ws.force)
        reduce_parts(fl.part, fl.force)
        reduce_parts(fl.tpart, fl.torque)
        servo_kick(ws, hdt)
        for c in range(bufs.ovf.shape[0]):
            m = max(m, bufs.ovf[c])
        if m > 0.0:
            ctr[1] = OVERLAP
            return s + 1
        if last:
            break
        # the free grains already drifted to t_next inside finish_step
        servo_kick(ws, hdt)
        ctr[0] += 1
        clock[0] = t_next
        move_glued(ps, ws, box, dt, off_next, bufs.flags, bufs.dmax)
        status = _after_drift(ps, box, nl, fl, ws, bufs, dt, t_next)
        if status != OK:
            ctr[1] = status
            return s + 1
    return nsteps
