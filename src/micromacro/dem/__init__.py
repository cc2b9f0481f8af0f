"""The DEM engine: soft-particle dynamics of 2D disks, 2D regular convex polygons and 3D spheres.

Public API::

    from micromacro.dem import (Particles, Box, Wedge, ContactModel, RigidWall, FlatWall, CylinderWall,
                                Simulation, StabilityError, collision_time)
    p = Particles.create(x, radius, density, rotation=True, group=None)
    pent = Particles.create(x, circumradius, density, sides=5, theta=theta)   # frictionless pentagons
    box = Box(lo, hi, periodic=(True, False), le_rate=0.0)
    ring = Box(lo3, hi3, (False, False, True), wedge=Wedge(angle, r_inner))   # periodic wedge about z
    cm = ContactModel(kn, kt_ratio=0.5, restitution=0.1, mu=0.4, normal="hooke",
                      damping="restitution", tangential="coulomb_history")
    sim = Simulation(p, box, cm, walls=(RigidWall(0, (V, 0), servo_axis=1, servo_force=-P * Lx),),
                     flat_walls=(), gravity=None, n_c=50, dt=None, skin=0.2, max_overlap=0.1,
                     cylinder_walls=())
    RigidWall(k, (0, 0, 0), omega=Omega, center=(0, 0, 0))     # glued grains rotating about z
    CylinderWall(R, side=-1, omega=Omega)                        # grains inside r < R (+1: outside)
    sim.run(nsteps, every=K, callback=f)      # compiled chunks of K steps, f(sim) between them
    sim.measure(); sim.snapshot(); state = sim.get_state(); Simulation.from_state(state)

Conventions: 2D masses per unit thickness (``rho pi r^2``), inertia ``m r^2/2`` (disk) and
``2/5 m r^2`` (sphere), regular n-gons of circumradius R ``m R^2 (1 + 2 cos^2(pi/n))/6``
(:mod:`.shapes`, the one home of these constants); rotation=False removes the rotational degrees of freedom (``omega``
[n, 0]). Contacts follow :mod:`micromacro.io.snapshot` (force by i on j, branch ``x_j - x_i``
minimum image, analytic-wall contacts ``j = -1 - k`` with k over the flat walls, then the cylinder
walls; in a wedge a contact across a seam is given in its first grain's frame). Stress
compressive positive.

Modules, one per concern: :mod:`.state` (particles and their kernel container), :mod:`.shapes`
(areas, inertia, bounding radii, vertices), :mod:`.polygons` (the polygon pair geometry and
contact classes, shared by forces, measurements and snapshots), :mod:`.space`
(box, periodic and Lees–Edwards images, the periodic angular wedge, wrapping), :mod:`.walls`
(rigid walls of glued grains -- translating, servo, rotating -- and analytic flat and cylindrical
walls), :mod:`.contacts` (slot sub-models, registry, the law of one contact),
:mod:`.neighbours` (cell list, half Verlet list, history carry), :mod:`.forces` (the chunked pair
loop), :mod:`.integrate` (velocity Verlet, gravity), :mod:`.measure` (observables), :mod:`.guard` (stability), :mod:`.engine` (the compiled step
loop), :mod:`.simulation` (the driver), :mod:`.barostat` (a normal stress held by straining a periodic
box between chunks), :mod:`.prepare` (dense random packings for tests and benchmarks).

Beyond the agreed API: ``Particles.create(..., v=, omega=)``; ``ContactModel(damping="rate",
gamma_n=, gamma_t=, m_ref=)`` (LAMMPS's per-effective-mass damping, used by the benchmark);
``Simulation(..., rebuild_rule="affine"|"absolute")``; ``Box(..., le_shift=)`` (the Lees–Edwards offset at
t = 0: a run continuing a sheared state); ``Simulation.scale_box(axis, factor)`` (affine strain of a periodic
axis, the image speed kept); ``Simulation.contact_points()`` (polygons:
every penetrating vertex); ``snapshot().extra["theta"|"sides"|"contact_class"]`` (polygons);
``Simulation.parallel`` (None = automatic
choice between numba's threads and the calling thread, timed on the run; same bytes either
way); ``Simulation.set_wall_velocity``,
``set_servo_force``, ``set_wall_omega``, ``n_builds``, ``le_offset``; extra keys of ``measure()``
(``kinetic_energy_fluct``, ``elastic_energy``, ``n_flat_contacts``, ``stress_contact``,
``stress_kinetic``, ``flat_wall_force``, ``cylinder_wall_force``, ``cylinder_wall_torque``,
``wall_torque``, ``wall_omega``, ``wall_angle``; polygons: ``n_side_side``, ``n_vertex_vertex``);
``micromacro.dem.simulation.STATE_VERSION``.

Notes for users of the internals: the engine keeps grains in cell-sorted order and wraps
positions into the periodic box (or turns them into the wedge's sector) only at neighbour-list
builds (between builds a grain may sit up to half a skin outside, with its Lees–Edwards velocity
remap or its wedge turn pending); ``snapshot()`` and
``measure()`` are the supported views and return wrapped, externally ordered data. Kernels are
cached on disk under ``NUMBA_CACHE_DIR/dem-<hash of the engine's sources>`` (numba alone checks
only the source file of each entry point, not the modules whose functions it inlined).
"""
import hashlib as _hashlib
from pathlib import Path as _Path

import numba as _numba


def _source_key():
    """Hash of the engine's sources: the kernels of one version never load another's cache."""
    h = _hashlib.sha256()
    here = _Path(__file__).resolve().parent
    for f in sorted(here.glob("*.py")) + [here.parent / "kernels.py"]:
        h.update(f.name.encode() + f.read_bytes())
    return h.hexdigest()[:12]


# numba re-validates a cached kernel against its own file only, not against the files of the
# functions it inlined; keying the cache folder on all engine sources closes that gap.
_saved_cache_dir = _numba.config.CACHE_DIR
if _saved_cache_dir:
    _numba.config.CACHE_DIR = str(_Path(_saved_cache_dir) / f"dem-{_source_key()}")
try:
    from micromacro.dem.contacts import REGISTRY, ContactModel, collision_time
    from micromacro.dem.guard import StabilityError
    from micromacro.dem.simulation import Simulation
    from micromacro.dem.space import Box, Wedge
    from micromacro.dem.state import Particles
    from micromacro.dem.walls import CylinderWall, FlatWall, RigidWall
finally:
    _numba.config.CACHE_DIR = _saved_cache_dir

__all__ = ["Particles", "Box", "Wedge", "ContactModel", "RigidWall", "FlatWall", "CylinderWall", "Simulation",
           "StabilityError", "collision_time", "REGISTRY"]
