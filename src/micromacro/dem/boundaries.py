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
@jit(fastmath=FASTMATH, inline="always")
def le_offset(t, box):
    """Lees–Edwards x-shift of the image above at time t, in [0, L_x)."""
    s = box.geo[1] * t
    return s - box.L[0] * np.floor(s / box.L[0])


@jit(inline="always")
def geom(box, off):
    """Geometry tuple of :func:`image`: (L_x, L_y, L_z, per_x, per_y, per_z, LE offset) as floats."""
    return (box.L[0], box.L[1], box.L[2], float(box.periodic[0]), float(box.periodic[1]), float(box.periodic[2]), off)


@jit(inline="always")
def wgeom(box, off):
    """Geometry tuple of :func:`wrap`: (lo x3, L x3, per x3, le_rate L_y, offset, le_rate, y_mid, affine)."""
    return (box.lo[0], box.lo[1], box.lo[2], box.L[0], box.L[1], box.L[2], float(box.periodic[0]),
            float(box.periodic[1]), float(box.periodic[2]), box.geo[1], off, box.geo[0], box.lo[1] + 0.5 * box.L[1],
            box.geo[5])


@jit(fastmath=FASTMATH, inline="always")
def image(dx, dy, dz, g):
    """Minimum image of a separation ``x_j - x_i`` (``g`` from :func:`geom`).

    Returns ``(dx, dy, dz, s)`` with ``s`` in {-1, 0, 1}: j's image was taken ``s`` periods up in y,
    so its velocity is ``v_j + s * le_rate * L_y`` along x (Lees–Edwards).
    """
    s = 0.0
    if g[4] != 0.0:
        ly = g[1]
        if dy > 0.5 * ly:
            dy -= ly
            dx -= g[6]
            s = -1.0
        elif dy < -0.5 * ly:
            dy += ly
            dx += g[6]
            s = 1.0
    if g[3] != 0.0:
        dx -= g[0] * np.floor(dx / g[0] + 0.5)
    if g[5] != 0.0:
        dz -= g[2] * np.floor(dz / g[2] + 0.5)
    return dx, dy, dz, s


@jit(fastmath=FASTMATH, inline="always")
def image_k(dx, dy, dz, g):
    """:func:`image` that also returns the periods added: ``(dx, dy, dz, kx, ky, kz)`` (floats)."""
    ky = 0.0
    if g[4] != 0.0:
        ly = g[1]
        if dy > 0.5 * ly:
            ky = -1.0
        elif dy < -0.5 * ly:
            ky = 1.0
        dy += ky * ly
        dx += ky * g[6]
    kx = 0.0
    if g[3] != 0.0:
        kx = -np.floor(dx / g[0] + 0.5)
        dx += kx * g[0]
    kz = 0.0
    if g[5] != 0.0:
        kz = -np.floor(dz / g[2] + 0.5)
        dz += kz * g[2]
    return dx, dy, dz, kx, ky, kz


@jit(fastmath=FASTMATH, inline="always")
def _wrap1(u, lo, L):
    u -= lo
    if u < 0.0 or u >= L:
        u -= L * np.floor(u / L)
        if u >= L:  # round-off of a tiny negative u
            u = 0.0
    return lo + u


@jit(fastmath=FASTMATH, inline="always")
def wrap(x0, x1, x2, vx, w):
    """Position wrapped into the box and v_x remapped (Lees–Edwards) (``w`` from :func:`wgeom`)."""
    if w[9] != 0.0:
        if x1 >= w[1] + w[4]:
            x1 -= w[4]
            x0 -= w[10]
            vx -= w[9]
        elif x1 < w[1]:
            x1 += w[4]
            x0 += w[10]
            vx += w[9]
    if w[6] != 0.0:
        x0 = _wrap1(x0, w[0], w[3])
    if w[7] != 0.0:
        x1 = _wrap1(x1, w[1], w[4])
    if w[8] != 0.0:
        x2 = _wrap1(x2, w[2], w[5])
    return x0, x1, x2, vx


@jit(inline="always")
def outside(x0, x1, x2, w, dim):
    """True if a position left the domain on a non-periodic axis or is not finite."""
    for d in range(dim):
        u = (x0 if d == 0 else (x1 if d == 1 else x2)) - w[d]
        if not (u >= 0.0 and u <= w[3 + d]):
            if w[6 + d] == 0.0 or not (u == u):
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
