"""Walls: rigid bodies made of glued grains, and analytic flat and cylindrical walls.

This module owns everything that bounds the grains other than the space itself: the rigid walls
made of glued grains (translating, servo-controlled on one axis, or rotating about an axis parallel
to z) and the analytic walls -- planes ``x[axis] = const`` and cylinders about the z axis,
optionally rotating -- with their per-grain tangential history. Their forces are added in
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

A rigid wall may also rotate at a fixed angular velocity ``Omega`` (rad/time) about the axis
parallel to z through its centre ``c`` (which moves with ``V``): each step its grains are turned
about ``c`` by exactly ``Omega dt`` (a rotation, not a drift along the tangent, so their distance
from the axis does not creep), their velocity is ``V + Omega e_z x (x - c)`` and, where grains
rotate, their spin is ``Omega e_z``; the wall velocity a contact sees at the grain surface is then
``V + Omega e_z x (x_c - c)``. The torque on the wall about ``c`` (:func:`rigid_torques`) is
``sum_i (x_i - c) x F_i + T_i`` over its grains (contact force and torque on each).

Analytic walls (:class:`FlatWall`, :class:`CylinderWall`) use the same contact law as grain pairs
with ``m_eff = m_i``, the wall playing grain j: the normal ``n`` points from the grain to the wall,
the overlap is ``delta = r - h`` with ``h`` the distance of the grain centre from the surface, the
relative velocity is ``u_w - v_i`` with ``u_w`` the wall velocity at its surface point
``x_w = x_i + h n`` (``Omega e_z x x_w`` for a rotating cylinder, zero for a plane), and the lever
arm of the grain is its radius. Force on the grain ``-f``, torque ``-r n x f_t`` (``f`` the force by
the grain on the wall). The torque of the grains on a cylinder about the z axis is
``sum ((x_i + r n) x f)_z``, taken at the grain's lever-arm point, so that it is exactly minus the
axial torque the grains receive from it.
"""
from collections import namedtuple
from dataclasses import dataclass

import numpy as np

from micromacro.dem.contacts import law_2d, law_3d
from micromacro.kernels import FASTMATH, jit

#: Rigid walls: ``vel``, ``disp``, ``force`` [nw, dim] (velocity, displacement since start,
#: contact force on the wall); ``axis`` int64[nw] (servo axis or -1); ``sp`` [nw, 3] (servo_force,
#: servo_mass, servo_damping); ``part`` [chunks, nw, dim] per-chunk partial force sums;
#: ``members`` int64[n_glued] internal indices of all glued grains (refreshed at every sort);
#: ``spin`` [nw, 3] (Omega, cos(Omega dt), sin(Omega dt)); ``center`` [nw, 3] the rotation centre at
#: the start (now ``center + disp``); ``angle`` [nw] the angle turned since the start.
WallS = namedtuple("WallS", "vel disp force axis sp part members spin center angle")
#: Analytic walls, flat ones first then cylinders: ``kind`` int64[na] (:data:`FLAT`, :data:`CYLINDER`);
#: ``axis`` int64[na] (flat: normal axis; cylinder: 2); ``pos`` [na] (flat: position; cylinder:
#: radius R); ``side`` [na] (flat: +1 grains above; cylinder: +1 grains outside, r > R, -1 inside);
#: ``omega`` [na] (cylinder's angular velocity about z); ``hist`` [na, n, hd] per-grain tangential
#: spring; ``force`` [na, dim] force of the grains on the wall; ``torque`` [na, 1] their torque on it
#: about the z axis (cylinders; 0 for planes); ``pf`` [na, n, dim] recorded per-grain force (by
#: grain on wall, at the last step of a chunk); ``part`` [chunks, na, dim], ``tpart``
#: [chunks, na, 1] partial sums.
FlatS = namedtuple("FlatS", "kind axis pos side omega hist force torque pf part tpart")
FLAT, CYLINDER = 0, 1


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
    omega : float
        Angular velocity Omega about the axis parallel to z through ``center`` (rad/time; 0: no
        rotation). Between chunks it can be changed with ``Simulation.set_wall_omega``.
    center : sequence of float [dim], optional
        A point of the rotation axis at the start (default the origin); it moves with the wall's
        velocity.
    """

    group: int
    velocity: tuple = (0.0, 0.0)
    servo_axis: int = None
    servo_force: float = 0.0
    servo_mass: float = None
    servo_damping: float = 0.0
    omega: float = 0.0
    center: tuple = None


@dataclass
class FlatWall:
    """A geometric plane ``x[axis] = position``; grains live on side ``side`` (+1: above).

    Contacts use the same law as grain pairs with ``m_eff = m_i`` and the wall's normal
    ``n = -side e_axis`` (from the grain to the wall); tangential history is kept per grain.
    """

    axis: int
    position: float
    side: int = 1


@dataclass
class CylinderWall:
    """A geometric cylinder ``x^2 + y^2 = R^2`` about the z axis, optionally rotating about it.

    ``side=+1``: grains live outside (``r > R``, an inner cylinder); ``side=-1``: inside (``r < R``,
    an outer cylinder). ``omega``: angular velocity about z (rad/time); the wall surface moves at
    ``omega e_z x x_w``. Same contact law as :class:`FlatWall` (module docstring).
    """

    radius: float
    side: int
    omega: float = 0.0


def wall_arrays(walls, dim, mass, group, dt, chunks):
    """Kernel arrays :data:`WallS` of the rigid walls (``mass``, ``group`` external order; ``dt`` the step;
    partial sums per work chunk)."""
    nw = len(walls)
    vel = np.zeros((nw, dim))
    axis = np.full(nw, -1, np.int64)
    sp = np.zeros((nw, 3))
    spin = np.zeros((nw, 3))
    center = np.zeros((nw, 3))
    for k, w in enumerate(walls):
        spin[k] = spin_row(w.omega, dt)
        if w.center is not None:
            c = np.asarray(w.center, dtype=np.float64)
            if c.shape != (dim,):
                raise ValueError(f"wall {k}: center must have {dim} components")
            center[k, :dim] = c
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
    return WallS(vel, np.zeros((nw, dim)), np.zeros((nw, dim)), axis, sp, np.zeros((chunks, nw, dim)), members,
                 spin, center, np.zeros(nw))


def spin_row(omega, dt):
    """(Omega, cos(Omega dt), sin(Omega dt)) of a rotating rigid wall."""
    omega = float(omega)
    if not np.isfinite(omega):
        raise ValueError("wall omega must be finite")
    return np.array([omega, np.cos(omega * dt), np.sin(omega * dt)])


def flat_arrays(flat_walls, dim, n, hd, cylinder_walls, chunks):
    """Kernel arrays :data:`FlatS` of the analytic walls: the flat ones, then the cylinders."""
    nf, nc = len(flat_walls), len(cylinder_walls)
    axis = np.array([w.axis for w in flat_walls] + [2] * nc, np.int64)
    if np.any((axis[:nf] < 0) | (axis[:nf] >= dim)):
        raise ValueError("flat wall axis out of range")
    pos = np.array([w.position for w in flat_walls] + [w.radius for w in cylinder_walls], np.float64)
    side = np.array([np.sign(w.side) for w in flat_walls] + [np.sign(w.side) for w in cylinder_walls], np.float64)
    if np.any(side == 0):
        raise ValueError("flat and cylinder wall side must be +1 or -1")
    if np.any(~(pos[nf:] > 0)):
        raise ValueError("cylinder radius must be positive")
    omega = np.array([0.0] * nf + [float(w.omega) for w in cylinder_walls], np.float64)
    if not np.all(np.isfinite(omega)):
        raise ValueError("cylinder omega must be finite")
    kind = np.array([FLAT] * nf + [CYLINDER] * nc, np.int64)
    na = nf + nc
    return FlatS(kind, axis, pos, side, omega, np.zeros((na, n, hd)), np.zeros((na, dim)), np.zeros((na, 1)),
                 np.zeros((na, n, dim)), np.zeros((chunks, na, dim)), np.zeros((chunks, na, 1)))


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


@jit(fastmath=FASTMATH, inline="always")
def wall_contact(n0, n1, n2, delta, r, m, u0, u1, u2, w0, w1, w2, h0, h1, h2, ids, pr, dt, dim):
    """The law of one grain--analytic-wall contact: the wall is grain j with ``m_eff = m`` (the grain's mass).

    ``n*`` unit normal from the grain to the wall, ``delta`` the overlap, ``u*`` the velocity of the
    wall surface relative to the grain (``u_w - v_i``), ``w*`` the grain's angular velocity, ``h*``
    its spring with this wall. Returns ``(f0, f1, f2, t0, t1, t2, h0, h1, h2)``: force and torque on
    the grain (torque ``-r n x f_t``) and the updated spring; the force on the wall is minus the force.
    """
    f0 = 0.0
    f1 = 0.0
    f2 = 0.0
    t0 = 0.0
    t1 = 0.0
    t2 = 0.0
    if dim == 2:
        fn, ft, h0 = law_2d(n0, n1, delta, u0, u1, r * w0, m, h0, ids, pr, dt)
        # force on the wall (j): fn n + ft t with t = (-n_y, n_x); on the grain: minus that
        f0 = -(fn * n0 - ft * n1)
        f1 = -(fn * n1 + ft * n0)
        t0 = -r * ft
    else:
        fn, ftx, fty, ftz, h0, h1, h2 = law_3d(n0, n1, n2, delta, u0, u1, u2, r * w0, r * w1, r * w2, m,
                                               h0, h1, h2, ids, pr, dt)
        f0 = -(fn * n0 + ftx)
        f1 = -(fn * n1 + fty)
        f2 = -(fn * n2 + ftz)
        # tau_i = -r n x f_t
        t0 = -r * (n1 * ftz - n2 * fty)
        t1 = -r * (n2 * ftx - n0 * ftz)
        t2 = -r * (n0 * fty - n1 * ftx)
    return f0, f1, f2, t0, t1, t2, h0, h1, h2


@jit(fastmath=FASTMATH)
def flat_wall_force(a, side, h, r, m, v0, v1, v2, w0, w1, w2, h0, h1, h2, ids, pr, dt, dim):
    """Force by a flat wall (normal axis ``a``, grains on ``side``) on a grain at distance ``h < r``.

    ``v*`` the grain's velocity, ``w*`` its angular velocity (zeros without rotation), ``h*`` its
    tangential spring with this wall. Returns ``(f0, f1, f2, t0, t1, t2, h0, h1, h2)``: force and
    torque on the grain and the updated spring; the force on the wall is minus the force.
    """
    delta = r - h
    n0 = -side if a == 0 else 0.0
    n1 = -side if a == 1 else 0.0
    n2 = -side if a == 2 else 0.0
    return wall_contact(n0, n1, n2, delta, r, m, -v0, -v1, -v2, w0, w1, w2, h0, h1, h2, ids, pr, dt, dim)


@jit(fastmath=FASTMATH, inline="always")
def cylinder_gap(x0, x1, R, side):
    """Distance h of a grain centre (x0, x1) from the cylinder of radius R about z (grains on ``side``:
    +1 outside, -1 inside) and the unit normal (n0, n1) from the grain to the wall."""
    rho = np.sqrt(x0 * x0 + x1 * x1)
    h = side * (rho - R)
    inv = 1.0 / rho
    return h, -side * x0 * inv, -side * x1 * inv


@jit(fastmath=FASTMATH)
def cylinder_wall_force(x0, x1, side, R, om, h, n0, n1, r, m, v0, v1, v2, w0, w1, w2, h0, h1, h2, ids, pr, dt,
                        dim):
    """Force by a cylinder about z (radius R, grains on ``side``, angular velocity ``om``) on a grain at
    (x0, x1) whose centre is at distance ``h < r`` from it along the normal (n0, n1, 0) (:func:`cylinder_gap`).

    The wall's surface point ``x_w = x + h n`` moves at ``om e_z x x_w``. Returns the force and torque
    on the grain, the updated spring and the torque of the grain on the wall about z,
    ``((x + r n) x f_wall)_z``: ``(f0, f1, f2, t0, t1, t2, h0, h1, h2, tz)``.
    """
    xw0 = x0 + h * n0
    xw1 = x1 + h * n1
    f0, f1, f2, t0, t1, t2, h0, h1, h2 = wall_contact(n0, n1, 0.0, r - h, r, m, -om * xw1 - v0, om * xw0 - v1, -v2,
                                                      w0, w1, w2, h0, h1, h2, ids, pr, dt, dim)
    # the force on the wall is (-f0, -f1), applied at the grain's lever-arm point x + r n
    tz = -((x0 + r * n0) * f1 - (x1 + r * n1) * f0)
    return f0, f1, f2, t0, t1, t2, h0, h1, h2, tz


@jit()
def rigid_torques(ps, ws, out):
    """Torque on each rigid wall about its current centre ``c = center + disp`` from the last step's forces:
    ``out[k] = sum_i (x_i - c) x F_i + T_i`` over its grains ([nw, 3]; in 2D only the z entry)."""
    n, dim = ps.x.shape
    dr = ps.om.shape[1]
    out[:, :] = 0.0
    for i in range(n):
        g = ps.group[i]
        if g < 0:
            continue
        a0 = ps.x[i, 0] - (ws.center[g, 0] + ws.disp[g, 0])
        a1 = ps.x[i, 1] - (ws.center[g, 1] + ws.disp[g, 1])
        f0 = ps.f[i, 0]
        f1 = ps.f[i, 1]
        if dim == 3:
            a2 = ps.x[i, 2] - (ws.center[g, 2] + ws.disp[g, 2])
            f2 = ps.f[i, 2]
            out[g, 0] += a1 * f2 - a2 * f1
            out[g, 1] += a2 * f0 - a0 * f2
            if dr == 3:
                out[g, 0] += ps.tq[i, 0]
                out[g, 1] += ps.tq[i, 1]
        out[g, 2] += a0 * f1 - a1 * f0
        if dr > 0:
            out[g, 2] += ps.tq[i, dr - 1]
