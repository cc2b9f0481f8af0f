"""Particle state and the simulation box: what a DEM system *is*, before any law acts on it.

This module owns the user-facing description of the grains (:class:`Particles`) and of the
periodic / Lees–Edwards box (:class:`Box`), and the plain-array containers (named tuples)
that the compiled kernels receive instead of objects. Kernels never see these classes; they
see :class:`PState`, :class:`BoxP` and the arrays listed there.

Conventions
-----------
- ``dim`` is 2 (disks) or 3 (spheres). Positions ``x`` [n, dim].
- 2D masses are *per unit thickness*: ``m = rho * pi * r**2`` (``rho`` is then a mass per
  area); 3D ``m = rho * 4/3 * pi * r**3``. Moments of inertia: disk ``I = m r**2 / 2``, sphere
  ``I = 2/5 m r**2``.
- Rotational degrees of freedom: ``omega`` [n, 1] in 2D, [n, 3] in 3D, or [n, 0] when the
  scene carries no rotation (``rotation=False``, e.g. frictionless grains).
- ``group`` [n] int32: -1 for a free grain, ``k >= 0`` for a grain glued to rigid wall ``k``.
"""
from collections import namedtuple
from dataclasses import dataclass

import numpy as np

#: Arrays of the particles, in the engine's *internal* (cell-sorted) order. Shapes: ``x, v, f,
#: disp`` [n, dim]; ``om, tq`` [n, dr] (dr = 1 in 2D, 3 in 3D, 0 without rotation); ``radius,
#: mass, invm, invI, cinvm`` [n] (``cinvm`` is the inverse mass *used in contacts*: 0 for glued
#: grains, which belong to a rigid body heavier than any grain); ``group`` [n] int32; ``order``
#: [n] int64 the external index of each internal slot; ``disp`` the displacement since the last
#: neighbour build; ``vd`` [n, dim], ``omd`` [n, dr] the velocities the dashpots see (the
#: predicted full-step ones, :mod:`micromacro.dem.integrate`), or [0, dim], [0, dr] when the
#: dashpots use the half-step ``v``, ``om`` as LAMMPS does.
PState = namedtuple("PState", "x v om f tq disp radius mass invm invI cinvm group order vd omd")

#: Box in kernel form: ``lo``, ``L`` float64[3] (third entry 1 in 2D); ``periodic`` int64[3];
#: ``geo`` float64[6] = (le_rate, L_y * le_rate (speed of the image above), skin, max_overlap,
#: list cutoff 2 r_max + skin, 1.0 if displacements are measured about the Lees–Edwards
#: streaming profile else 0.0).
BoxP = namedtuple("BoxP", "lo L periodic geo")


def _as_float2d(x, name):
    x = np.ascontiguousarray(x, dtype=np.float64)
    if x.ndim != 2 or x.shape[1] not in (2, 3):
        raise ValueError(f"{name} must have shape [n, 2] or [n, 3], got {x.shape}")
    return x


@dataclass
class Particles:
    """Grains of one scene (external order = the order given by the user).

    Attributes
    ----------
    x : ndarray [n, dim]
        Positions.
    v : ndarray [n, dim]
        Velocities.
    omega : ndarray [n, dr]
        Angular velocities; dr = 1 (2D), 3 (3D) or 0 without rotation.
    radius, mass, inertia : ndarray [n]
        Radius, mass (2D: per unit thickness) and moment of inertia (0 without rotation).
    group : ndarray [n] int32
        -1 for free grains, k for grains glued to :class:`~micromacro.dem.RigidWall` k.
    """

    x: np.ndarray
    v: np.ndarray
    omega: np.ndarray
    radius: np.ndarray
    mass: np.ndarray
    inertia: np.ndarray
    group: np.ndarray

    @property
    def n(self):
        return self.x.shape[0]

    @property
    def dim(self):
        return self.x.shape[1]

    @property
    def rotation(self):
        return self.omega.shape[1] > 0

    @classmethod
    def create(cls, x, radius, density, rotation=True, group=None, v=None, omega=None):
        """Grains from positions, radii and a material density.

        Parameters
        ----------
        x : array_like [n, dim]
            Positions (dim 2 or 3).
        radius : array_like [n] or float
            Radii (length).
        density : array_like [n] or float
            Mass per area (2D, per unit thickness) or per volume (3D).
        rotation : bool
            False: no rotational degrees of freedom at all (``omega`` [n, 0]).
        group : array_like [n] int, optional
            -1 free, k >= 0 glued to rigid wall k. Default all free.
        v, omega : array_like, optional
            Initial velocities [n, dim] and angular velocities [n, dr]; default zero.
        """
        x = _as_float2d(x, "x")
        n, dim = x.shape
        r = np.broadcast_to(np.asarray(radius, dtype=np.float64), (n,)).copy()
        if np.any(~(r > 0)):
            raise ValueError("radii must be positive")
        rho = np.broadcast_to(np.asarray(density, dtype=np.float64), (n,))
        if dim == 2:
            mass = rho * np.pi * r**2
            inertia = 0.5 * mass * r**2
        else:
            mass = rho * (4.0 / 3.0) * np.pi * r**3
            inertia = 0.4 * mass * r**2
        dr = (1 if dim == 2 else 3) if rotation else 0
        if not rotation:
            inertia = np.zeros(n)
        g = np.full(n, -1, np.int32) if group is None else np.asarray(group, dtype=np.int32).copy()
        if g.shape != (n,):
            raise ValueError("group must have shape [n]")
        vv = np.zeros((n, dim)) if v is None else _as_float2d(v, "v").copy()
        om = np.zeros((n, dr)) if omega is None else np.ascontiguousarray(omega, dtype=np.float64).reshape(n, dr).copy()
        return cls(x.copy(), vv, om, r, mass, inertia, g)


@dataclass
class Box:
    """Axis-aligned simulation box, periodic or not per axis, optionally Lees–Edwards sheared.

    Parameters
    ----------
    lo, hi : array_like [dim]
        Corners (length).
    periodic : tuple of bool [dim]
        Periodicity per axis.
    le_rate : float
        Lees–Edwards shear rate gamma_dot (1/time); 0 for none. Shear along x, gradient along
        y (both must be periodic): the image above (y + L_y) is shifted by ``+offset`` in x with
        ``offset = le_rate * L_y * t (mod L_x)`` and moves at ``+le_rate * L_y``; a grain
        crossing the top gets ``v_x -= le_rate * L_y`` (``+=`` crossing the bottom)
        (Lees & Edwards, J. Phys. C 5, 1921 (1972)).
    """

    lo: tuple
    hi: tuple
    periodic: tuple = (True, True)
    le_rate: float = 0.0

    def __post_init__(self):
        self.lo = np.asarray(self.lo, dtype=np.float64).copy()
        self.hi = np.asarray(self.hi, dtype=np.float64).copy()
        self.periodic = np.asarray(self.periodic, dtype=bool).copy()
        if self.lo.shape != self.hi.shape or self.lo.shape != self.periodic.shape or self.lo.size not in (2, 3):
            raise ValueError("lo, hi, periodic must all have length dim (2 or 3)")
        if np.any(self.hi <= self.lo):
            raise ValueError("box must have hi > lo on every axis")
        self.le_rate = float(self.le_rate)
        if self.le_rate != 0.0 and not (self.periodic[0] and self.periodic[1]):
            raise ValueError("Lees-Edwards needs x and y periodic")

    @property
    def dim(self):
        return self.lo.size

    @property
    def length(self):
        return self.hi - self.lo

    @property
    def volume(self):
        """Area (2D) or volume (3D) of the box."""
        return float(np.prod(self.length))

    def le_offset(self, t):
        """Lees–Edwards x-shift of the image above at time ``t`` (in [0, L_x))."""
        if self.le_rate == 0.0:
            return 0.0
        lx, ly = self.length[0], self.length[1]
        s = self.le_rate * ly * t
        return s - lx * np.floor(s / lx)

    def kernel_form(self, skin, max_overlap, cutoff=0.0, affine=True):
        lo = np.zeros(3)
        L = np.ones(3)
        per = np.zeros(3, np.int64)
        d = self.dim
        lo[:d] = self.lo
        L[:d] = self.length
        per[:d] = self.periodic
        geo = np.array([self.le_rate, self.le_rate * L[1], float(skin), float(max_overlap), float(cutoff),
                        1.0 if (affine and self.le_rate != 0.0) else 0.0])
        return BoxP(lo, L, per, geo)
