"""The plane-shear cell: grains between a bottom and a top wall, periodic in x, and its simulation.

Wall groups: grains glued to the bottom wall have ``group == BOTTOM`` (fixed), those of the
top wall ``group == TOP`` (velocity-driven, or servo-controlled in y under the load P·L);
free grains ``-1``. :func:`loose_cell` assembles the initial state between two bonded rows,
:func:`glue_bands` makes the walls out of the top and bottom layers of a dense periodic packing,
and :func:`cell_simulation` turns any state of the cell into a :class:`micromacro.dem.Simulation`
(used by the compression protocol and by the scenes' shear runs alike).
"""
import numpy as np

from ..dem import Box, Particles, RigidWall, Simulation
from ..dem.shapes import polygon_area
from ..io.snapshot import Snapshot
from .placement import random_placement

BOTTOM, TOP = 0, 1  # wall groups


def loose_cell(rng, diameters, width, bottom, top, rotation=True, solid_fraction=0.5, gap=0.01):
    """Grains placed at random between two walls: the starting state of a compression.

    Parameters
    ----------
    rng : numpy.random.Generator
    diameters : ndarray [n]
        Diameters of the free grains (m).
    width : float
        Periodic width L (m).
    bottom, top : BondedRow
        Wall kinds (:mod:`micromacro.packing.walls`).
    rotation : bool
        Give the state a rotational degree of freedom (``omega`` [n, 1]) or none ([n, 0]).
    solid_fraction : float
        Solid fraction of the free grains' band (random sequential addition,
        :func:`~micromacro.packing.placement.random_placement`; at most ≈ 0.5).
    gap : float
        Clearance between the band and each wall, in units of the largest grain diameter.

    Returns
    -------
    Snapshot
        At rest, without contacts: free grains first, then the bottom then the top wall's
        grains; box y from ``-max D`` below the bottom wall to twice the top wall's height
        (room for dilation; y is not periodic).
    """
    diameters = np.asarray(diameters, dtype=float)
    clearance = gap * np.max(diameters)
    xb, db, y = bottom.build(rng, width, 0.0)
    band = np.sum(np.pi * diameters**2 / 4) / (solid_fraction * width)
    xg = random_placement(rng, diameters / 2, (width, band), periodic_y=False)
    xg[:, 1] += y + clearance
    xt, dt, y_top = top.build(rng, width, y + band + 2 * clearance)
    x = np.vstack([xg, xb, xt])
    diam = np.concatenate([diameters, db, dt])
    group = np.concatenate([np.full(len(xg), -1), np.full(len(xb), BOTTOM), np.full(len(xt), TOP)]).astype(np.int32)
    n = len(x)
    return Snapshot(t=0.0, x=x, v=np.zeros_like(x), omega=np.zeros((n, 1 if rotation else 0)), radius=diam / 2,
                    mass=None, group=group, contacts=None, box_lo=np.array([0.0, -np.max(diam)]),
                    box_hi=np.array([width, 2 * y_top]), periodic=np.array([True, False]))


def glue_bands(x, radius, length, thickness, density, rotation=False, sides=0, theta=None):
    """A cell whose walls are the bottom and top layers of a dense doubly periodic packing (seed 004 §2.2).

    The grains with centres in the lowest ``thickness`` of the box [0, L_x) × [0, L_y) are glued
    to wall BOTTOM, those in the highest ``thickness`` to wall TOP; y becomes non-periodic, with
    room above for dilation (box y from −r_max to 1.5 L_y).

    Parameters
    ----------
    x : ndarray [n, 2]
        Centres (m) of the periodic packing, y in [0, L_y).
    radius : ndarray [n]
        Radii (m).
    length : (float, float)
        Box lengths (m).
    thickness : float
        Wall thickness t_w (m; 3 d in seed 004).
    density : float
        ρ (kg/m³), for the 2D masses ρπr².
    rotation : bool
        Rotational degree of freedom (``omega`` [n, 1]) or none.
    sides, theta : int, ndarray [n], optional
        Regular ``sides``-gons of circumradius ``radius`` at angles ``theta`` (rad) instead of disks: they
        rotate, their masses are ρ × polygon area, and the snapshot's ``extra`` carries ``sides`` and
        ``theta`` (as the engine's snapshots do), which :func:`cell_simulation` reads back.

    Returns
    -------
    Snapshot
        At rest, groups −1 (free), BOTTOM, TOP; periodic in x only.
    """
    n = len(radius)
    group = np.full(n, -1, np.int32)
    group[x[:, 1] < thickness] = BOTTOM
    group[x[:, 1] >= length[1] - thickness] = TOP
    radius = np.asarray(radius, dtype=float)
    if sides:
        mass, rotation = density * polygon_area(radius, sides), True
        extra = {"sides": int(sides), "theta": np.asarray(theta, dtype=float).copy()}
    else:
        mass, extra = density * np.pi * radius ** 2, {}
    return Snapshot(t=0.0, x=np.array(x, dtype=float), v=np.zeros((n, 2)), omega=np.zeros((n, 1 if rotation else 0)),
                    radius=radius, mass=mass, group=group,
                    contacts=None, box_lo=np.array([0.0, -np.max(radius)]), box_hi=np.array([length[0], 1.5 * length[1]]),
                    periodic=np.array([True, False]), extra=extra)


def cell_simulation(state, density, model, top_velocity, load=None, damping=0.0, **options):
    """A simulation of the cell in ``state``: bottom wall fixed, top wall moving.

    Parameters
    ----------
    state : Snapshot
        Positions, velocities, spins (their shape sets rotation on/off), radii, groups, box; regular
        polygons where ``state.extra`` has ``sides`` (and their angles ``theta``).
    density : float
        ρ (kg/m³; 2D mass per unit thickness ρπr²).
    model : micromacro.dem.ContactModel
    top_velocity : (float, float)
        Top wall velocity (m/s); with ``load`` its y component is the initial value only.
    load : float, optional
        Force per unit thickness (N/m) pressing the top wall down (P·L): its height is then
        servo-controlled, M ÿ = F_y − load − c ẏ (:class:`micromacro.dem.RigidWall`).
    damping : float
        Servo damping c (N s/m², per unit thickness); see :func:`servo_damping`.
    **options
        ``n_c``, ``skin``, ``max_overlap`` of :class:`micromacro.dem.Simulation`.
    """
    sides = int(state.extra.get("sides", 0))
    polygon = dict(sides=sides, theta=state.extra["theta"]) if sides else {}
    particles = Particles.create(state.x, state.radius, density, rotation=state.omega.shape[1] > 0,
                                 group=state.group, v=state.v, omega=state.omega, **polygon)
    box = Box(state.box_lo, state.box_hi, periodic=(True, False))
    servo = {} if load is None else dict(servo_axis=1, servo_force=-load, servo_damping=damping)
    walls = (RigidWall(group=BOTTOM, velocity=(0.0, 0.0)), RigidWall(group=TOP, velocity=tuple(top_velocity), **servo))
    return Simulation(particles, box, model, walls=walls, **options)


def width_of(state):
    """Periodic width L (m)."""
    return float(state.box_hi[0] - state.box_lo[0])


def wall_gap(state):
    """Distance between the mean heights of the two walls' grains (m)."""
    y = state.x[:, 1]
    return float(y[state.group == TOP].mean() - y[state.group == BOTTOM].mean())


def servo_damping(state, density, kn):
    """Critical damping c = 2 sqrt(k_eff M) of the top wall resting on the packing (N s/m²).

    k_eff = k_n L/H is the stiffness of L/⟨D⟩ columns of H/⟨D⟩ contacts in series
    (H = :func:`wall_gap`), M the mass of the top wall's grains.
    """
    top = state.group == TOP
    mass = np.sum(density * np.pi * state.radius[top] ** 2)
    return 2 * np.sqrt(kn * width_of(state) / wall_gap(state) * mass)


def at_rest(state):
    """``state`` with every velocity and spin set to zero."""
    return Snapshot(**{**state.__dict__, "v": np.zeros_like(state.v), "omega": np.zeros_like(state.omega)})


def _area_below(y_centre, radius, h):
    """Area (m²) of the disks' parts below the line y = h."""
    u = np.clip((h - y_centre) / radius, -1.0, 1.0)
    return radius**2 * (u * np.sqrt(1 - u**2) + np.arcsin(u) + np.pi / 2)


def solid_fraction(state):
    """Solid fraction of the free grains between the walls' mean heights.

    φ = Σ_free π r_i² / (L H − A_walls), with H = :func:`wall_gap` and A_walls the area of
    the wall grains' parts that reach between the two mean heights (for bonded rows of
    diameter d: L π d/4, one disk per column), i.e. the fraction of the free area.
    Regular polygons (``state.extra["sides"]``): each grain's part between the lines is its bounding
    disk's times the polygon's share of that disk's area (exact for grains wholly between the lines; the
    orientation of the few grains the lines cut is not followed).
    """
    y, r = state.x[:, 1], state.radius
    lo, hi = y[state.group == BOTTOM].mean(), y[state.group == TOP].mean()
    inside = _area_below(y, r, hi) - _area_below(y, r, lo)
    sides = int(state.extra.get("sides", 0))
    if sides:
        inside = inside * (polygon_area(1.0, sides) / np.pi)
    free = state.group < 0
    return float(inside[free].sum() / (width_of(state) * (hi - lo) - inside[~free].sum()))
