"""Boundaries: periodic and Lees–Edwards images, rigid walls of glued grains, flat walls, gravity.

This module owns everything that ties the grains to the outside: the minimum-image
convention (periodic on any axis, Lees–Edwards shear of the y-images), wrapping of positions
with the Lees–Edwards velocity remap, the rigid walls made of glued grains (velocity-driven
or servo-controlled on one axis), and the flat geometric walls with their per-grain
tangential history. New boundary kinds (the split-bottom cell's cylindrical walls, rotating
bottom and periodic angular wedge) are added here as further wall descriptions plus a kernel
called from :func:`micromacro.dem.integrate.second_half` (force) and
:func:`micromacro.dem.integrate.first_half` (motion / wrap), without touching the pair loop.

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
#: servo_mass, servo_damping); ``part`` [N_CHUNKS, nw, dim] per-chunk partial force sums.
WallS = namedtuple("WallS", "vel disp force axis sp part")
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
    return WallS(vel, np.zeros((nw, dim)), np.zeros((nw, dim)), axis, sp, np.zeros((N_CHUNKS, nw, dim)))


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
@jit(fastmath=FASTMATH, inline="always")
def le_offset(t, box):
    """Lees–Edwards x-shift of the image above at time t, in [0, L_x)."""
    s = box.geo[1] * t
    return s - box.L[0] * np.floor(s / box.L[0])


@jit(fastmath=FASTMATH, inline="always")
def image(dx, dy, dz, box, off):
    """Minimum image of a separation ``x_j - x_i``.

    Returns ``(dx, dy, dz, s)`` with ``s`` in {-1, 0, 1}: j's image was taken ``s`` periods up in y,
    so its velocity is ``v_j + s * le_rate * L_y`` along x (Lees–Edwards).
    """
    s = 0
    if box.periodic[1]:
        ly = box.L[1]
        if dy > 0.5 * ly:
            dy -= ly
            dx -= off
            s = -1
        elif dy < -0.5 * ly:
            dy += ly
            dx += off
            s = 1
    if box.periodic[0]:
        lx = box.L[0]
        dx -= lx * np.floor(dx / lx + 0.5)
    if box.periodic[2]:
        lz = box.L[2]
        dz -= lz * np.floor(dz / lz + 0.5)
    return dx, dy, dz, s


@jit(fastmath=FASTMATH, inline="always")
def wrap(x, v, i, box, off, dim):
    """Wrap grain i into the box (Lees–Edwards remap of x and v_x on crossing y)."""
    if box.geo[1] != 0.0:
        y = x[i, 1]
        if y >= box.lo[1] + box.L[1]:
            x[i, 1] = y - box.L[1]
            x[i, 0] -= off
            v[i, 0] -= box.geo[1]
        elif y < box.lo[1]:
            x[i, 1] = y + box.L[1]
            x[i, 0] += off
            v[i, 0] += box.geo[1]
    for d in range(dim):
        if box.periodic[d]:
            u = x[i, d] - box.lo[d]
            if u < 0.0 or u >= box.L[d]:
                u -= box.L[d] * np.floor(u / box.L[d])
                if u >= box.L[d]:  # round-off of a tiny negative u
                    u = 0.0
                x[i, d] = box.lo[d] + u


@jit(inline="always")
def outside(x, i, box, dim):
    """True if grain i left the domain on a non-periodic axis (or its position is not finite)."""
    for d in range(dim):
        u = x[i, d] - box.lo[d]
        if not (u >= 0.0 and u <= box.L[d]):
            if box.periodic[d] == 0 or not (u == u):
                return True
    return False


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


@jit(fastmath=FASTMATH, inline="always")
def flat_wall_force(ps, fl, k, i, model, par, dt, record, dim):
    """Force by flat wall k on grain i (and torque), updating its history; zero if apart.

    Returns ``(f0, f1, f2, t0, t1, t2, overlap_fraction)``; the force on the wall is minus it.
    """
    a = fl.axis[k]
    side = fl.side[k]
    h = (ps.x[i, a] - fl.pos[k]) * side  # distance centre-plane
    r = ps.radius[i]
    if h >= r:
        fl.hist[k, i, :] = 0.0
        if record:
            fl.pf[k, i, :] = 0.0
        return 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
    delta = r - h
    rot = ps.om.shape[1] > 0
    meff = ps.mass[i]
    f0 = 0.0
    f1 = 0.0
    f2 = 0.0
    t0 = 0.0
    t1 = 0.0
    t2 = 0.0
    if dim == 2:
        nx = 0.0
        ny = 0.0
        if a == 0:
            nx = -side
        else:
            ny = -side
        w = r * ps.om[i, 0] if rot else 0.0
        fn, ft = law_2d(nx, ny, delta, -ps.v[i, 0], -ps.v[i, 1], w, meff, fl.hist[k], i, model, par, dt)
        # force on the wall (j): fn n + ft t ; on the grain: minus that
        f0 = -(fn * nx - ft * ny)
        f1 = -(fn * ny + ft * nx)
        t0 = -r * ft
    else:
        n0 = -side if a == 0 else 0.0
        n1 = -side if a == 1 else 0.0
        n2 = -side if a == 2 else 0.0
        wx = r * ps.om[i, 0] if rot else 0.0
        wy = r * ps.om[i, 1] if rot else 0.0
        wz = r * ps.om[i, 2] if rot else 0.0
        fn, ftx, fty, ftz = law_3d(n0, n1, n2, delta, -ps.v[i, 0], -ps.v[i, 1], -ps.v[i, 2],
                                   wx, wy, wz, meff, fl.hist[k], i, model, par, dt)
        f0 = -(fn * n0 + ftx)
        f1 = -(fn * n1 + fty)
        f2 = -(fn * n2 + ftz)
        # tau_i = -r n x f_t
        t0 = -r * (n1 * ftz - n2 * fty)
        t1 = -r * (n2 * ftx - n0 * ftz)
        t2 = -r * (n0 * fty - n1 * ftx)
    if record:
        fl.pf[k, i, 0] = -f0
        fl.pf[k, i, 1] = -f1
        if dim == 3:
            fl.pf[k, i, 2] = -f2
    return f0, f1, f2, t0, t1, t2, delta / (2.0 * r)
