"""Walls: rigid bodies made of glued grains, and flat geometric walls.

This module owns everything that bounds the grains other than the space itself: the rigid walls
made of glued grains (velocity-driven or servo-controlled on one axis) and the flat geometric
walls with their per-grain tangential history; their forces are added in
:func:`micromacro.dem.integrate.finish_step` and the glued grains moved in
:func:`micromacro.dem.integrate.move_glued`, without touching the pair loop.

Rigid-wall control law (:class:`RigidWall`): every grain of group k moves with the wall
velocity ``V``; axes other than ``servo_axis`` have ``V`` imposed; on ``servo_axis`` ``a`` the wall
is a rigid body obeying ``M dV_a/dt = F_a + F_ext - c V_a``, where ``F_a`` is the total contact
force on the wall's grains, ``F_ext = servo_force`` the applied load (e.g. ``-P L_x`` for a top
plate pressed down with stress P in 2D), ``M = servo_mass`` (default: the total mass of its
grains) and ``c = servo_damping`` (force/velocity; a critical choice for a wall resting on a
packing of stiffness ~k_n is ``c ~ 2 sqrt(M k_n)``, smaller values let the wall ring). In steady
state ``F_a = -F_ext``: the contact force balances the load to the accuracy of the time average.
It is integrated by the same velocity-Verlet half kicks as the grains.
"""
from collections import namedtuple
from dataclasses import dataclass

import numpy as np

from micromacro.dem.contacts import law_2d, law_3d
from micromacro.kernels import FASTMATH, N_CHUNKS, jit

#: Rigid walls: ``vel``, ``disp``, ``force`` [nw, dim] (velocity, displacement since start,
#: contact force on the wall); ``axis`` int64[nw] (servo axis or -1); ``sp`` [nw, 3] (servo_force,
#: servo_mass, servo_damping); ``part`` [N_CHUNKS, nw, dim] per-chunk partial force sums;
#: ``members`` int64[n_glued] internal indices of all glued grains (refreshed at every sort).
WallS = namedtuple("WallS", "vel disp force axis sp part members")
#: Flat walls: ``axis`` int64[nf], ``pos``, ``side`` [nf]; ``hist`` [nf, n, hd] per-grain
#: tangential spring; ``force`` [nf, dim] force of the grains on the wall; ``pf`` [nf, n, dim]
#: recorded per-grain force (by grain on wall, at the last step of a chunk); ``part``
#: [N_CHUNKS, nf, dim] partial sums.
FlatS = namedtuple("FlatS", "axis pos side hist force pf part")


@dataclass
class RigidWall:
    """A wall made of the grains glued to it (``group == k``), moving rigidly (module docstring).

    Parameters
    ----------
    group : int
        Group id k of its grains.
    velocity : sequence of float [dim]
        Imposed velocity (on ``servo_axis`` the initial velocity).
    servo_axis : int or None
        Axis on which the wall is force-controlled.
    servo_force : float
        External load F_ext on the servo axis (force; per unit thickness in 2D).
    servo_mass : float or None
        Inertia M of the servo axis (default: total mass of the wall's grains).
    servo_damping : float
        Viscous coefficient c of the servo axis (force/velocity).
    """

    group: int
    velocity: tuple = (0.0, 0.0)
    servo_axis: int = None
    servo_force: float = 0.0
    servo_mass: float = None
    servo_damping: float = 0.0


@dataclass
class FlatWall:
    """A geometric plane ``x[axis] = position``; grains live on side ``side`` (+1: above).

    Contacts use the same law as grain pairs with ``m_eff = m_i`` and the wall's normal
    ``n = -side e_axis`` (from the grain to the wall); tangential history is kept per grain.
    """

    axis: int
    position: float
    side: int = 1


def wall_arrays(walls, dim, mass, group):
    """Kernel arrays :data:`WallS` of the rigid walls (``mass``, ``group`` external order)."""
    nw = len(walls)
    vel = np.zeros((nw, dim))
    axis = np.full(nw, -1, np.int64)
    sp = np.zeros((nw, 3))
    for k, w in enumerate(walls):
        if w.group != k:
            raise ValueError(f"walls[{k}].group must be {k} (walls are indexed by their group)")
        v = np.asarray(w.velocity, dtype=np.float64)
        if v.shape != (dim,):
            raise ValueError(f"wall {k}: velocity must have {dim} components")
        vel[k] = v
        m = mass[group == k].sum()
        if m == 0:
            raise ValueError(f"wall {k} has no grains")
        if w.servo_axis is not None:
            if not 0 <= w.servo_axis < dim:
                raise ValueError("servo_axis out of range")
            axis[k] = w.servo_axis
            sp[k] = (w.servo_force, m if w.servo_mass is None else w.servo_mass, w.servo_damping)
            if not sp[k, 1] > 0:
                raise ValueError("servo_mass must be positive")
    if np.any(group >= nw):
        raise ValueError("a grain is glued to a wall that is not declared")
    members = np.nonzero(group >= 0)[0].astype(np.int64)
    return WallS(vel, np.zeros((nw, dim)), np.zeros((nw, dim)), axis, sp, np.zeros((N_CHUNKS, nw, dim)), members)


def flat_arrays(flat_walls, dim, n, hd):
    """Kernel arrays :data:`FlatS` of the flat walls."""
    nf = len(flat_walls)
    axis = np.array([w.axis for w in flat_walls], np.int64)
    if np.any((axis < 0) | (axis >= dim)):
        raise ValueError("flat wall axis out of range")
    pos = np.array([w.position for w in flat_walls], np.float64)
    side = np.array([np.sign(w.side) for w in flat_walls], np.float64)
    if np.any(side == 0):
        raise ValueError("flat wall side must be +1 or -1")
    return FlatS(axis, pos, side, np.zeros((nf, n, hd)), np.zeros((nf, dim)), np.zeros((nf, n, dim)),
                 np.zeros((N_CHUNKS, nf, dim)))


# --- kernels --------------------------------------------------------------------------------
@jit()
def servo_kick(ws, hdt):
    """Half kick of the servo axes: ``V_a += hdt (F_a + F_ext - c V_a) / M``."""
    for k in range(ws.axis.shape[0]):
        a = ws.axis[k]
        if a >= 0:
            f = ws.force[k, a] + ws.sp[k, 0] - ws.sp[k, 2] * ws.vel[k, a]
            ws.vel[k, a] += hdt * f / ws.sp[k, 1]


@jit()
def reduce_parts(part, out):
    """``out = sum_c part[c]`` in fixed chunk order (deterministic for any thread count)."""
    out[:] = 0.0
    for c in range(part.shape[0]):
        for k in range(part.shape[1]):
            for d in range(part.shape[2]):
                out[k, d] += part[c, k, d]


@jit(fastmath=FASTMATH)
def flat_wall_force(a, side, h, r, m, v0, v1, v2, w0, w1, w2, h0, h1, h2, ids, pr, dt, dim):
    """Force by a flat wall (normal axis ``a``, grains on ``side``) on a grain at distance ``h < r``.

    ``v*`` the grain's velocity, ``w*`` its angular velocity (zeros without rotation), ``h*`` its
    tangential spring with this wall. Returns ``(f0, f1, f2, t0, t1, t2, h0, h1, h2)``: force and
    torque on the grain and the updated spring; the force on the wall is minus the force.
    """
    delta = r - h
    f0 = 0.0
    f1 = 0.0
    f2 = 0.0
    t0 = 0.0
    t1 = 0.0
    t2 = 0.0
    n0 = -side if a == 0 else 0.0
    n1 = -side if a == 1 else 0.0
    n2 = -side if a == 2 else 0.0
    if dim == 2:
        fn, ft, h0 = law_2d(n0, n1, delta, -v0, -v1, r * w0, m, h0, ids, pr, dt)
        # force on the wall (j): fn n + ft t with t = (-n_y, n_x); on the grain: minus that
        f0 = -(fn * n0 - ft * n1)
        f1 = -(fn * n1 + ft * n0)
        t0 = -r * ft
    else:
        fn, ftx, fty, ftz, h0, h1, h2 = law_3d(n0, n1, n2, delta, -v0, -v1, -v2, r * w0, r * w1, r * w2, m,
                                               h0, h1, h2, ids, pr, dt)
        f0 = -(fn * n0 + ftx)
        f1 = -(fn * n1 + fty)
        f2 = -(fn * n2 + ftz)
        # tau_i = -r n x f_t
        t0 = -r * (n1 * ftz - n2 * fty)
        t1 = -r * (n2 * ftx - n0 * ftz)
        t2 = -r * (n0 * fty - n1 * ftx)
    return f0, f1, f2, t0, t1, t2, h0, h1, h2
