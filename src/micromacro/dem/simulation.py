"""The public driver: builds the kernel arrays from the scene's objects and runs chunks.

This module owns the Python side of a run: validating the scene, deriving the time step from
the collision time, allocating every array the compiled code writes (including the neighbour
list's capacity and its regrowth), running compiled chunks of K steps with a callback between
them, turning compiled status codes into :class:`~micromacro.dem.guard.StabilityError`, and
converting the internal (cell-sorted) state to the external order of measurements,
snapshots and checkpoints (:meth:`Simulation.get_state` / :meth:`Simulation.from_state`, which
resume bitwise identically).
"""
import time

import numba
import numpy as np

from micromacro.dem.walls import (CYLINDER, CylinderWall, FlatWall, RigidWall, flat_arrays, rigid_torques, spin_row,
                                  wall_arrays)
from micromacro.dem.contacts import ContactModel
from micromacro.dem.engine import Model, allocate_bufs, forces_and_kick, rebuild, run_chunk
from micromacro.dem.integrate import glued_members
from micromacro.dem.neighbours import offset_at
from micromacro.dem.guard import OK, OVERFLOW, REASONS, StabilityError
from micromacro.dem.measure import (M_EEL, M_KE, M_KEF, M_NC, M_NFC, M_NSS, M_NVV, M_OV, M_RKE, N_MEAS,
                                    collect_contacts, collect_polygon_contacts, count_contacts, count_polygon_points,
                                    measure_kernel)
from micromacro.dem.polygons import N_Q, Q_D, Q_NX, Q_NY, Q_PX, Q_PY
from micromacro.dem.neighbours import allocate, build_list, grid_for, regrow
from micromacro.dem.space import Box, Wedge
from micromacro.kernels import checked_chunks, work_chunks
from micromacro.dem.state import Particles, PState, orientations
from micromacro.io.snapshot import Contacts, Snapshot

#: Systems smaller than this run their chunk loops on the calling thread (same bytes either way).
PARALLEL_MIN = 2000
#: Automatic thread choice: re-time the serial and threaded paths every this many chunks.
AUTO_RETUNE = 50
AUTO_MIN_STEPS = 20  # steps timed on each path (a chunk shorter than that keeps the last choice)
#: Version of the :meth:`Simulation.get_state` layout (checked by :meth:`Simulation.from_state`).
#: 4: wedge (``box_wedge``), rotating rigid walls (``ws_spin``, ``ws_center``, ``ws_angle``), cylinder walls
#: (``cylinder_walls``, ``fl_torque``); 5: polygons (``ps_th``, ``sides``). Versions 3 and 4 (none of
#: these) are still read.
STATE_VERSION = 5
_PS_FIELDS = PState._fields
_NL_SAVED = ("start", "chunk", "info", "finfo")
_WS_SAVED = ("vel", "disp", "force", "sp", "spin", "center", "angle")
_FL_SAVED = ("hist", "force", "pf", "torque")


def _text(v):
    """A string from a state entry (str, bytes or a 0-d array, e.g. read back from HDF5)."""
    if isinstance(v, np.ndarray):
        v = v.item()
    return v.decode() if isinstance(v, bytes) else str(v)


def _lightest_pair(mass, group):
    free = np.sort(mass[group < 0])
    if free.size >= 2:
        return free[0] * free[1] / (free[0] + free[1]), 0.5 * free.mean()
    if free.size == 1:
        return free[0], free[0]
    raise ValueError("the scene has no free grain")


class Simulation:
    """A DEM run of disks or regular convex polygons (2D) or spheres (3D).

    Polygons (``Particles.create(..., sides=n)``): frictionless (``tangential="none"``), with rigid
    walls of glued polygons only (no analytic flat or cylinder walls), and the collision time
    t_c of the lightest pair taken at half its effective mass: a side–side contact puts two
    springs in parallel, and no contact point of a regular pentagon pair is softer than that
    (``1/m_eff <= 2/m + 2 (R sin 36deg)^2 / I = 3.8/m`` for two equal pentagons).

    Parameters
    ----------
    particles : Particles
    box : Box
    model : ContactModel
    walls : sequence of RigidWall
        ``walls[k]`` moves the grains with ``group == k``.
    flat_walls : sequence of FlatWall
    gravity : array_like [dim], optional
        Acceleration on free grains (length/time^2).
    n_c : float
        ``dt = t_c / n_c`` with t_c the collision time of the lightest pair of free grains
        (:func:`~micromacro.dem.collision_time`); must exceed 2.
    dt : float, optional
        Explicit time step (must be < t_c / 2).
    skin : float
        Verlet skin (absolute length).
    max_overlap : float
        Stop when an overlap exceeds this fraction of the pair's mean diameter.
    measure_kinetic : bool
        Include the kinetic part in :meth:`measure`'s stress.
    rebuild_rule : {"affine", "absolute"}
        Neighbour-list rebuild trigger. ``"absolute"``: ``2 max|disp| + |Delta LE shift| > skin``
        (LAMMPS's rule with a deforming box). ``"affine"`` (default; same as absolute without
        Lees–Edwards shear): displacements are measured about the streaming profile
        ``u_x = le_rate (y - y_mid)`` and the trigger is ``2 max|disp| + |le_rate| Delta t r_c > skin``
        (r_c = 2 r_max + skin): two grains that can come into contact are never more than r_c
        apart in y, so the affine flow moves them by at most ``|le_rate| Delta t r_c`` relative to
        each other -- also across the sheared boundary. It rebuilds ~10x less often in steady
        shear.
    cylinder_walls : sequence of CylinderWall
    chunks : int, optional
        Work chunks of the parallel kernels (default :func:`micromacro.kernels.work_chunks`, 2): the
        run uses at most this many threads, and its bytes depend on ``chunks`` only, never on the
        threads it is given.

    Attributes
    ----------
    t, step, dt, t_c : float, int, float, float
    parallel : bool or None
        Run the chunk loops on numba's threads (True), on the calling thread (False), or let the
        run time both and keep the faster (None, the default; see ``_parallel``). The work split
        is fixed, so the result is the same either way.
    """

    def __init__(self, particles, box, model, walls=(), flat_walls=(), gravity=None, n_c=50, dt=None, skin=0.2,
                 max_overlap=0.1, measure_kinetic=True, rebuild_rule="affine", cylinder_walls=(), chunks=None):
        self._configure(particles, box, model, walls, flat_walls, gravity, n_c, dt, skin, max_overlap, measure_kinetic,
                        rebuild_rule, cylinder_walls, chunks)
        self._initial_build()

    # ------------------------------------------------------------------ setup
    def _configure(self, p, box, model, walls, flat_walls, gravity, n_c, dt, skin, max_overlap, measure_kinetic,
                   rebuild_rule="affine", cylinder_walls=(), chunks=None):
        if not isinstance(p, Particles) or not isinstance(box, Box) or not isinstance(model, ContactModel):
            raise TypeError("Simulation(particles: Particles, box: Box, model: ContactModel, ...)")
        n, dim = p.x.shape
        if box.dim != dim:
            raise ValueError(f"box is {box.dim}D but particles are {dim}D")
        self.box, self.model = box, model
        self.walls = tuple(walls)
        self.flat_walls = tuple(flat_walls)
        self.cylinder_walls = tuple(cylinder_walls)
        if not all(isinstance(w, CylinderWall) for w in self.cylinder_walls):
            raise TypeError("cylinder_walls must be CylinderWall")
        for k, w in enumerate(self.walls):
            if w.omega != 0.0 and (box.periodic[0] or box.periodic[1]):
                raise ValueError(f"rigid wall {k} rotates about z: x and y must not be periodic")
        self.skin, self.max_overlap, self.measure_kinetic, self.n_c = float(skin), float(max_overlap), bool(measure_kinetic), n_c
        if not self.skin > 0:
            raise ValueError("skin must be positive")
        self.sides = int(p.sides)
        if self.sides:
            if model.frictional:
                raise ValueError("polygons are frictionless here: use tangential='none'")
            if flat_walls or cylinder_walls:
                raise ValueError("polygons have no analytic walls yet: build walls of glued polygons (RigidWall)")
        m_min, m_mean = _lightest_pair(p.mass, p.group)
        self._m_ref = m_mean
        self.t_c = model.collision_time(0.5 * m_min if self.sides else m_min, m_mean)
        if dt is None:
            if not n_c > 2:
                raise StabilityError(f"n_c = {n_c} <= 2: dt = t_c/n_c >= t_c/2 is unstable, refused", dt_over_tc=1.0 / n_c)
            dt = self.t_c / n_c
        if not 0 < dt < 0.5 * self.t_c:
            raise StabilityError(f"dt = {dt:g} >= t_c/2 = {0.5 * self.t_c:g}: refused", dt_over_tc=dt / self.t_c)
        self.dt = float(dt)
        if rebuild_rule not in ("affine", "absolute"):
            raise ValueError("rebuild_rule must be 'affine' or 'absolute'")
        self.rebuild_rule = rebuild_rule
        self._boxp = box.kernel_form(self.skin, self.max_overlap, 2.0 * p.radius.max() + self.skin,
                                     rebuild_rule == "affine")
        dr = p.omega.shape[1]
        hd = ((1 if dim == 2 else 3) if model.frictional else 0)
        x = p.x.copy()
        v0, om0 = p.v.copy(), p.omega.copy()
        if box.wedge is not None:
            x, v0, om0 = self._into_wedge(box.wedge, x, v0, om0)
        for d in range(dim):
            if box.periodic[d]:
                x[:, d] = box.lo[d] + np.mod(x[:, d] - box.lo[d], box.length[d])
            elif np.any((x[:, d] < box.lo[d]) | (x[:, d] > box.hi[d])):
                raise ValueError(f"grains outside the box on non-periodic axis {d}")
        glued = p.group >= 0
        invI = np.where(p.inertia > 0, 1.0 / np.where(p.inertia > 0, p.inertia, 1.0), 0.0)
        self._ps = PState(x, v0, om0, np.zeros((n, dim)), np.zeros((n, dr)), np.zeros((n, dim)),
                          p.radius.copy(), p.mass.copy(), 1.0 / p.mass, invI, np.where(glued, 0.0, 1.0 / p.mass),
                          p.group.astype(np.int32).copy(), np.arange(n, dtype=np.int64),
                          *((v0.copy(), om0.copy()) if model.dashpot_velocity == "predicted"
                            else (np.zeros((0, dim)), np.zeros((0, dr)))), orientations(p.theta))
        chunks = work_chunks() if chunks is None else checked_chunks(chunks)
        self._ws = wall_arrays(self.walls, dim, p.mass, p.group, self.dt, chunks)
        self._fl = flat_arrays(self.flat_walls, dim, n, hd, self.cylinder_walls, chunks)
        g = np.zeros(dim) if gravity is None else np.asarray(gravity, dtype=np.float64).reshape(dim).copy()
        self.gravity = g
        self._mdl = Model(model.ids(), model.params(m_mean), g, self.sides)
        nc, cs = grid_for(self._boxp, p.radius.max(), self.skin)
        rc = 2 * p.radius.mean() + self.skin
        vol_rc = np.pi * rc**2 if dim == 2 else 4.0 / 3.0 * np.pi * rc**3
        cap = int(1.3 * 0.5 * n * (n / box.volume) * vol_rc) + 64
        self._nl = allocate(n, dim, hd, cap, nc, cs, chunks)
        self._bufs = allocate_bufs(n, dim, dr, chunks)
        self._clock = np.array([0.0, self.dt])
        self._ctr = np.zeros(4, np.int64)
        self.n, self.dim = n, dim
        self.parallel = None  # None: automatic (see _parallel); True / False to force
        self._auto_par, self._auto_left = None, 0

    @property
    def chunks(self):
        """The run's number of work chunks (the neighbour list's split)."""
        return self._nl.chunk.shape[0] - 1

    def _into_wedge(self, wedge, x, v, om):
        """Check a wedge scene and turn grains given within one turn of the sector into it."""
        wedge.check_range(self._boxp.geo[4])
        if any(w.axis != 2 for w in self.flat_walls):
            raise ValueError("in a wedge, flat walls must be normal to z (the axis)")
        for k, w in enumerate(self.walls):
            if np.any(np.asarray(w.velocity, dtype=np.float64)[:2] != 0.0) or w.servo_axis not in (None, 2):
                raise ValueError(f"in a wedge, rigid wall {k} may translate and be servo-controlled along z only")
            if w.center is not None and np.any(np.asarray(w.center, dtype=np.float64)[:2] != 0.0):
                raise ValueError(f"in a wedge, rigid wall {k} rotates about the wedge's axis (center x = y = 0)")
        k = wedge.turns(x)
        x, v = wedge.rotate(x, k), wedge.rotate(v, k)
        if om.shape[1] == 3:
            om = wedge.rotate(om, k)
        if not np.all(wedge.inside(x, 1e-12)):
            raise ValueError("grains outside the wedge (more than one turn away from its sector)")
        if np.any(np.hypot(x[:, 0], x[:, 1]) < wedge.r_inner):
            raise ValueError(f"grains closer to the wedge's axis than r_inner = {wedge.r_inner:g}")
        return x, v, om

    def _grow(self, needed):
        self._nl = regrow(self._nl, int(needed * 1.25) + 64)

    def _rebuild(self, t):
        """Sort, carry history and build the neighbour list now, regrowing it until every pair fits."""
        need = rebuild(self._ps, self._boxp, self._nl, self._fl, self._ws, t)
        while need > self._nl.j.shape[0]:
            self._grow(need)
            need = build_list(self._ps, self._nl, self._boxp)

    def _glued_motion(self, x, group):
        """Velocities [n, dim] and spins [n, dr] of the glued grains at positions ``x`` (others zero):
        ``V + Omega e_z x (x - c)`` and ``Omega e_z``."""
        ws, dim, dr = self._ws, x.shape[1], self._ps.om.shape[1]
        v, om = np.zeros_like(x), np.zeros((x.shape[0], dr))
        for k in range(ws.vel.shape[0]):
            g = group == k
            v[g] = ws.vel[k]
            if ws.spin[k, 0] != 0.0:
                c = ws.center[k, :dim] + ws.disp[k]
                v[g, 0] -= ws.spin[k, 0] * (x[g, 1] - c[1])
                v[g, 1] += ws.spin[k, 0] * (x[g, 0] - c[0])
                if dr:
                    om[g, dr - 1] = ws.spin[k, 0]
        return v, om

    def _initial_build(self):
        ps, ws = self._ps, self._ws
        for k in range(ws.vel.shape[0]):
            ps.v[ps.group == k] = ws.vel[k]
        if np.any(ws.spin[:, 0] != 0.0):
            glued = ps.group >= 0
            v, om = self._glued_motion(ps.x, ps.group)
            ps.v[glued], ps.om[glued] = v[glued], om[glued]
            if ps.vd.shape[0]:
                ps.vd[glued], ps.omd[glued] = v[glued], om[glued]
        self._rebuild(0.0)
        forces_and_kick(ps, self._boxp, self._nl, self._ws, self._fl, self._mdl, self._bufs, 0.0, self.dt, 0.0, True)

    # ------------------------------------------------------------------ running
    @property
    def t(self):
        return float(self._clock[0])

    @property
    def step(self):
        return int(self._ctr[0])

    @property
    def le_offset(self):
        return float(offset_at(self._boxp, self.t))

    @property
    def n_builds(self):
        """Neighbour-list builds so far."""
        return int(self._nl.info[1])

    def run(self, nsteps, every=None, callback=None):
        """Advance ``nsteps`` steps in compiled chunks of ``every`` steps, ``callback(self)`` after each.

        Raises
        ------
        StabilityError
            When the guard stops the run (the state is left at the failing step).
        """
        nsteps = int(nsteps)
        every = nsteps if every is None else int(every)
        if every <= 0:
            raise ValueError("every must be positive")
        left = nsteps
        while left > 0:
            k = min(every, left)
            par = self._parallel()
            if par is None and k < AUTO_MIN_STEPS:
                par = bool(self._auto_par)
            if par is None:  # let the machine decide: time both paths on a few steps of this chunk
                k1 = min(k // 2, AUTO_MIN_STEPS)
                t0 = time.perf_counter()
                self._advance(k1, True)
                t1 = time.perf_counter()
                self._advance(k1, False)
                t2 = time.perf_counter()
                self._auto_par = (t1 - t0) < (t2 - t1)
                self._auto_left = AUTO_RETUNE
                if k > 2 * k1:
                    self._advance(k - 2 * k1, self._auto_par)
            else:
                self._advance(k, par)
                self._auto_left -= 1
            left -= k
            if callback is not None:
                callback(self)
        return self

    def _advance(self, k, par):
        """Exactly ``k`` steps in one compiled chunk (regrowing the list on overflow)."""
        done, resume = 0, False
        while True:
            done += run_chunk(self._ps, self._boxp, self._nl, self._ws, self._fl, self._mdl, self._bufs,
                              self._clock, self._ctr, k - done, resume, True, par)
            status = int(self._ctr[1])
            if status == OVERFLOW:
                self._grow(self._nl.info[2])
                build_list(self._ps, self._nl, self._boxp)
                resume = True
                continue
            if status != OK:
                self._fail(status)
            return

    def _parallel(self):
        """Use numba's threads for the next chunk? True / False, or None: time both on this chunk.

        Forced by :attr:`parallel`; otherwise serial below ``PARALLEL_MIN`` grains or with one
        thread, and for larger systems whichever path was faster when last timed on
        ``AUTO_MIN_STEPS`` steps each (re-timed every ``AUTO_RETUNE`` chunks): starting a parallel region
        twice a step costs microseconds on an idle machine but milliseconds when the cores are
        shared with other jobs. Both paths give the same bytes, so the choice never changes a
        result.
        """
        if numba.get_num_threads() < 2:
            return False
        if self.parallel is not None:
            return bool(self.parallel)
        if self.n < PARALLEL_MIN:
            return False
        if self._auto_par is None or self._auto_left <= 0:
            return None
        return self._auto_par

    def _fail(self, status):
        m = self._measure_raw()[0]
        raise StabilityError(REASONS.get(status, f"status {status}"), max_overlap=m[M_OV], dt_over_tc=self.dt / self.t_c,
                             step=self.step, time=self.t)

    # ------------------------------------------------------------------ wall control between chunks
    def set_wall_velocity(self, k, velocity):
        """Impose rigid wall k's velocity [dim] (its servo axis keeps integrating from this value)."""
        self._ws.vel[k] = np.asarray(velocity, dtype=np.float64)

    def set_servo_force(self, k, force):
        """Change rigid wall k's external load F_ext on its servo axis."""
        self._ws.sp[k, 0] = float(force)

    def set_wall_omega(self, k, omega):
        """Change rigid wall k's angular velocity about its axis (from the next step on; a wall that did not
        rotate must not be in a box periodic in x or y, as at construction)."""
        if omega != 0.0 and (self.box.periodic[0] or self.box.periodic[1]):
            raise ValueError("a rotating rigid wall needs x and y not periodic")
        self._ws.spin[k] = spin_row(omega, self.dt)

    # ------------------------------------------------------------------ box deformation between chunks
    def scale_box(self, axis, factor):
        """Strain the periodic box affinely along ``axis`` by ``factor`` (> 0), about its lower corner.

        Positions go to ``lo + factor (x - lo)`` (velocities are kept), the box length to
        ``factor * L``; the grains' moves count towards the next neighbour-list rebuild, and the
        cell grid follows the box (a rebuild now when its cell counts change). Along y of a
        Lees–Edwards box the image speed ``U = le_rate L_y`` is kept and ``le_rate`` becomes
        ``U / L_y``: the offset ``U t`` stays continuous and the streaming profile
        ``le_rate (y - y_mid)`` is unchanged at every reduced height ``(y - lo)/L_y``. The
        barostat of :mod:`micromacro.dem.barostat` calls it; only fully periodic axes of boxes
        without walls or wedge deform.
        """
        box, bp, nl = self.box, self._boxp, self._nl
        factor = float(factor)
        if not (factor > 0.0 and np.isfinite(factor)):
            raise ValueError(f"scale_box: factor {factor!r} must be positive and finite")
        if not (0 <= axis < self.dim and box.periodic[axis]):
            raise ValueError(f"scale_box: axis {axis} must be a periodic axis of the box")
        if box.wedge is not None or self.walls or self.flat_walls or self.cylinder_walls:
            raise ValueError("scale_box: only a box without walls or wedge deforms")
        if axis == 0 and box.le_rate != 0.0:
            raise ValueError("scale_box: the flow direction of a Lees-Edwards box does not deform")
        lo = box.lo[axis]
        moved = (factor - 1.0) * (self._ps.x[:, axis] - lo)
        self._ps.x[:, axis] += moved
        self._ps.disp[:, axis] += moved
        box.hi[axis] = lo + factor * (box.hi[axis] - lo)
        bp.L[axis] = box.hi[axis] - lo
        if axis == 1 and box.le_rate != 0.0:
            box.le_rate = bp.geo[1] / bp.L[1]
            bp.geo[0] = box.le_rate
        nc, cs = grid_for(bp, self._ps.radius.max(), self.skin)
        if np.array_equal(nc, nl.nc):
            nl.cs[:] = cs
            return
        self._nl = nl._replace(nc=nc, cs=cs, cell_start=np.zeros(int(np.prod(nc)) + 1, np.int64))
        self._rebuild(self.t)

    # ------------------------------------------------------------------ measurements
    def _measure_raw(self):
        out = np.zeros(N_MEAS)
        sig = np.zeros((self.dim, self.dim))
        measure_kernel(self._ps, self._nl, self._boxp, self._fl, self._mdl.par, self.le_offset, out, sig, self.sides)
        return out, sig

    def measure(self):
        """Observables of the current state (end of the last chunk).

        Returns
        -------
        dict
            ``t``, ``step``; ``kinetic_energy`` (free grains, lab frame), ``kinetic_energy_fluct``
            (about the Lees–Edwards profile), ``rotational_energy``, ``elastic_energy`` (normal and
            tangential springs); ``n_contacts`` (touching grain pairs, wall grains included),
            ``n_flat_contacts``; ``max_overlap`` (fraction of the pair's mean diameter);
            ``stress`` [dim, dim] (contact + kinetic, compressive positive, over the box volume;
            see :mod:`micromacro.dem.measure`), ``stress_contact``, ``stress_kinetic``;
            ``wall_position`` [nwalls, dim] (displacement of each rigid wall since the start),
            ``wall_velocity``, ``wall_force`` [nwalls, dim] (contact force on each wall),
            ``wall_torque`` [nwalls, 3] (3D; [nwalls, 1], the z component, in 2D: torque on each wall
            about its current centre, :func:`~micromacro.dem.walls.rigid_torques`), ``wall_omega``,
            ``wall_angle`` [nwalls] (angular velocity and angle turned about z since the start);
            ``flat_wall_force`` [nflat, dim] (force of the grains on each flat wall);
            ``cylinder_wall_force`` [ncyl, dim] and ``cylinder_wall_torque`` [ncyl] (force of the grains on
            each cylinder wall and their torque on it about the z axis); ``le_offset``.
            ``n_flat_contacts`` counts the contacts with all analytic walls (flat and cylindrical).
            In a periodic wedge only the z components of wall forces and torques are independent of
            where the wedge sits; x and y components are those of the sector as placed.
            Polygons: ``n_contacts`` counts touching pairs once, ``elastic_energy`` is
            ``sum k_n d_v^2/2`` over the penetrating vertices, ``max_overlap`` the largest depth over
            ``r_i + r_j``; extra keys ``n_side_side``, ``n_vertex_vertex`` (pairs of those classes,
            :mod:`micromacro.dem.polygons`).
        """
        out, sig = self._measure_raw()
        # split kinetic and contact parts: recompute kinetic separately
        kin = np.zeros((self.dim, self.dim))
        ps = self._ps
        free = ps.group < 0
        v = ps.v[free].copy()
        if self.box.le_rate != 0.0:
            ymid = self.box.lo[1] + 0.5 * self.box.length[1]
            v[:, 0] -= self.box.le_rate * (ps.x[free, 1] - ymid)
        kin = (ps.mass[free, None] * v).T @ v
        con = sig - kin
        vol = self.box.volume
        nf = len(self.flat_walls)
        stress = (con + (kin if self.measure_kinetic else 0.0)) / vol
        res = {
            "t": self.t, "step": self.step,
            "kinetic_energy": float(out[M_KE]), "kinetic_energy_fluct": float(out[M_KEF]),
            "rotational_energy": float(out[M_RKE]), "elastic_energy": float(out[M_EEL]),
            "n_contacts": int(out[M_NC]), "n_flat_contacts": int(out[M_NFC]), "max_overlap": float(out[M_OV]),
            "stress": stress, "stress_contact": con / vol, "stress_kinetic": kin / vol,
            "wall_position": self._ws.disp.copy(), "wall_velocity": self._ws.vel.copy(),
            "wall_force": self._ws.force.copy(), "wall_torque": self._wall_torques(),
            "wall_omega": self._ws.spin[:, 0].copy(), "wall_angle": self._ws.angle.copy(),
            "flat_wall_force": self._fl.force[:nf].copy(), "cylinder_wall_force": self._fl.force[nf:].copy(),
            "cylinder_wall_torque": self._fl.torque[nf:, 0].copy(),
            "le_offset": self.le_offset,
        }
        if self.sides:
            res.update(n_side_side=int(out[M_NSS]), n_vertex_vertex=int(out[M_NVV]))
        return res

    def _wall_torques(self):
        t = np.zeros((self._ws.vel.shape[0], 3))
        rigid_torques(self._ps, self._ws, t)
        return t if self.dim == 3 else t[:, 2:]

    # ------------------------------------------------------------------ external views
    def _external(self, a):
        out = np.empty_like(a)
        out[self._ps.order] = a
        return out

    def _wrap_grains(self, x, v):
        """Wrap positions into the box in place (the engine wraps only at neighbour builds), with
        the Lees–Edwards remap of ``v_x``."""
        box = self.box
        if box.le_rate != 0.0:
            ly, u = box.length[1], box.le_rate * box.length[1]
            up = x[:, 1] >= box.hi[1]
            dn = x[:, 1] < box.lo[1]
            x[up, 1] -= ly
            x[up, 0] -= self.le_offset
            v[up, 0] -= u
            x[dn, 1] += ly
            x[dn, 0] += self.le_offset
            v[dn, 0] += u
        for d in range(self.dim):
            if box.periodic[d]:
                x[:, d] = box.lo[d] + np.mod(x[:, d] - box.lo[d], box.length[d])
        return x, v

    def _wrap_points(self, pts):
        box = self.box
        if box.le_rate != 0.0:
            ly = box.length[1]
            up = pts[:, 1] >= box.hi[1]
            dn = pts[:, 1] < box.lo[1]
            pts[up, 1] -= ly
            pts[up, 0] -= self.le_offset
            pts[dn, 1] += ly
            pts[dn, 0] += self.le_offset
        for d in range(self.dim):
            if box.periodic[d]:
                pts[:, d] = box.lo[d] + np.mod(pts[:, d] - box.lo[d], box.length[d])
        return pts

    def _polygon_contacts(self):
        """Touching polygon pairs (internal indices) and their points, :func:`~micromacro.dem.measure.collect_polygon_contacts`."""
        ps, nl, box, off = self._ps, self._nl, self._boxp, self.le_offset
        nc, m = count_polygon_points(ps, nl, box, off, self.sides)
        ci, cj, cls, qpair = (np.zeros(nc, np.int64), np.zeros(nc, np.int64), np.zeros(nc, np.int64),
                              np.zeros(m, np.int64))
        br, fo, pt, nrm = (np.zeros((nc, 2)) for _ in range(4))
        ov, qrow = np.zeros(nc), np.zeros((m, N_Q))
        collect_polygon_contacts(ps, nl, box, off, self.sides, ci, cj, br, fo, ov, pt, nrm, cls, qpair, qrow)
        return ci, cj, br, fo, ov, pt, nrm, cls, qpair, qrow

    def contact_points(self):
        """Every penetrating vertex of the polygon pairs (external indices, pair i < j).

        Returns
        -------
        dict
            ``i``, ``j`` [m]; ``point`` [m, 2] (wrapped); ``normal`` [m, 2] unit, from i to j (the
            host edge's normal); ``depth`` [m]; ``branch`` [m, 2] ``x_j - x_i`` (minimum image);
            ``class`` [m] the pair's class (:mod:`micromacro.dem.polygons`); ``elastic`` [m, 2] the
            elastic force ``k_n d n`` by i on j at the point.
        """
        if not self.sides:
            raise ValueError("contact points are for polygons")
        ps = self._ps
        ci, cj, br, fo, ov, pt, nrm, cls, qp, q = self._polygon_contacts()
        x, _ = self._wrap_grains(self._external(ps.x), self._external(ps.v))
        a, b = ps.order[ci[qp]], ps.order[cj[qp]]
        flip = a > b
        sgn = np.where(flip, -1.0, 1.0)[:, None]
        n = q[:, [Q_NX, Q_NY]] * sgn
        point = self._wrap_points(x[a] + q[:, [Q_PX, Q_PY]])
        kn = self.model.kn
        return {"i": np.where(flip, b, a), "j": np.where(flip, a, b), "point": point, "normal": n,
                "depth": q[:, Q_D].copy(), "branch": br[qp] * sgn, "class": cls[qp],
                "elastic": kn * q[:, Q_D, None] * n}

    def snapshot(self):
        """The current state as a :class:`micromacro.io.snapshot.Snapshot` (external order, all contacts)."""
        ps, dim = self._ps, self.dim
        wedge = self.box.wedge
        xs, vs, oms = ps.x, ps.v, ps.om
        if wedge is not None:  # grains outside the sector since the last build, turned in (as at a build)
            turn = wedge.turns(ps.x)
            xs, vs = wedge.rotate(ps.x, turn), wedge.rotate(ps.v, turn)
            oms = wedge.rotate(ps.om, turn) if ps.om.shape[1] == 3 else ps.om
        x, v = self._external(xs), self._external(vs)
        self._wrap_grains(x, v)
        group = self._external(ps.group)
        for k in range(self._ws.vel.shape[0]):
            v[group == k] = self._ws.vel[k]
        if np.any(self._ws.spin[:, 0] != 0.0):  # rotating walls: V + Omega e_z x (x - c)
            glued = group >= 0
            v[glued] = self._glued_motion(x, group)[0][glued]
        extra = {"step": self.step, "dt": self.dt, "t_c": self.t_c}
        if self.sides:
            ci, cj, br, fo, ov, pt, nrm, cls, _, _ = self._polygon_contacts()
            code = np.zeros(ci.size, np.int64)
        else:
            nc = count_contacts(ps, self._nl, self._boxp, self.le_offset)
            ci, cj = np.zeros(nc, np.int64), np.zeros(nc, np.int64)
            br, fo, ov = np.zeros((nc, dim)), np.zeros((nc, dim)), np.zeros(nc)
            code = np.zeros(nc, np.int64)
            collect_contacts(ps, self._nl, self._boxp, self.le_offset, ci, cj, br, fo, ov, code)
        ei, ej = ps.order[ci], ps.order[cj]
        flip = ei > ej
        ei, ej = np.where(flip, ej, ei), np.where(flip, ei, ej)
        br[flip] *= -1.0
        fo[flip] *= -1.0
        if wedge is not None:
            # vectors of a pair are in its owner's frame: a flipped pair's go to j's frame (turn by
            # -k), then every contact turns with its (new) first grain
            own = np.where(flip, cj, ci)
            k = np.where(flip, -code, 0) + turn[own]
            br, fo = wedge.rotate(br, k), wedge.rotate(fo, k)
        xi = x[ei]
        rad = self._external(ps.radius)
        if self.sides:  # point and normal as seen from i (the internal owner), the rows' i after the flip
            sgn = np.where(flip, -1.0, 1.0)[:, None]
            normal = nrm * sgn
            point = x[ps.order[ci]] + pt
        else:
            normal = br / np.linalg.norm(br, axis=1)[:, None]
            point = xi + (rad[ei] - 0.5 * ov)[:, None] * normal
        parts = [(ei, ej, br, normal, fo, ov, point)]
        fl = self._fl
        for k in range(fl.axis.shape[0]):
            a, side = fl.axis[k], fl.side[k]
            if fl.kind[k] == CYLINDER:
                rho = np.hypot(xs[:, 0], xs[:, 1])
                h = side * (rho - fl.pos[k])
                touch = np.nonzero(h < ps.radius)[0]
                nrm = np.zeros((touch.size, dim))
                nrm[:, :2] = -side * xs[touch, :2] / rho[touch, None]
            else:
                h = (ps.x[:, a] - fl.pos[k]) * side
                touch = np.nonzero(h < ps.radius)[0]
                nrm = np.zeros((touch.size, dim))
                nrm[:, a] = -side
            m = touch.size
            b = nrm * h[touch, None]
            pf = fl.pf[k, touch].copy()
            if wedge is not None:
                pf = wedge.rotate(pf, turn[touch])
            parts.append((ps.order[touch], np.full(m, -1 - k, np.int64), b, nrm, pf,
                          ps.radius[touch] - h[touch], xs[touch] + b))
        cat = [np.concatenate([q[f] for q in parts]) for f in range(7)]
        ci_, cj_, br_, nr_, fo_, ov_, pt_ = cat
        order = np.lexsort((cj_, ci_))
        ci_, cj_, br_, nr_, fo_, ov_, pt_ = (c[order] for c in cat)
        if self.sides:
            extra.update(sides=self.sides, theta=self._external(ps.th)[:, 0].copy(), contact_class=cls[order])
        fn = np.einsum("cd,cd->c", fo_, nr_)
        contacts = Contacts(ci_.astype(np.int32), cj_.astype(np.int32), br_, nr_, fo_, fn, fo_ - fn[:, None] * nr_,
                            self._wrap_points(pt_), ov_)
        return Snapshot(t=self.t, x=x, v=v, omega=self._external(oms), radius=rad, mass=self._external(ps.mass),
                        group=group, contacts=contacts, box_lo=self.box.lo.copy(), box_hi=self.box.hi.copy(),
                        periodic=self.box.periodic.copy(), le_offset=self.le_offset, le_rate=self.box.le_rate,
                        extra=extra)

    # ------------------------------------------------------------------ checkpoints
    def get_state(self):
        """Everything needed to resume bitwise identically: dict of numpy arrays and scalars.

        Arrays are in the engine's internal order (``order`` maps them to external indices).
        """
        s = {f"ps_{f}": getattr(self._ps, f).copy() for f in _PS_FIELDS}
        nl = self._nl
        npair = int(nl.info[0])
        s.update({f"nl_{f}": getattr(nl, f).copy() for f in _NL_SAVED})
        s["nl_j"], s["nl_hist"], s["nl_pf"] = nl.j[:npair].copy(), nl.hist[:npair].copy(), nl.pf[:npair].copy()
        s["nl_sh"] = nl.sh[:npair].copy()
        for f in _WS_SAVED:
            s[f"ws_{f}"] = getattr(self._ws, f).copy()
        for f in _FL_SAVED:
            s[f"fl_{f}"] = getattr(self._fl, f).copy()
        s["clock"], s["ctr"] = self._clock.copy(), self._ctr.copy()
        s["box_lo"], s["box_hi"], s["box_periodic"] = self.box.lo.copy(), self.box.hi.copy(), self.box.periodic.copy()
        s["box_le_rate"] = self.box.le_rate
        s["box_le_shift"] = self.box.le_shift
        s["box_le_speed"] = self._boxp.geo[1]  # U itself: le_rate * L_y may differ from it in the last bit
        w = self.box.wedge
        s["box_wedge"] = np.zeros(0) if w is None else np.array([w.angle, w.r_inner])
        for k, val in self.model.to_dict().items():
            s[f"model_{k}"] = np.nan if val is None else val
        s["walls"] = np.array([[w.group, w.servo_axis if w.servo_axis is not None else -1, w.servo_force,
                                np.nan if w.servo_mass is None else w.servo_mass, w.servo_damping] for w in self.walls]).reshape(-1, 5)
        s["flat_walls"] = np.array([[w.axis, w.position, w.side] for w in self.flat_walls]).reshape(-1, 3)
        s["cylinder_walls"] = np.array([[w.radius, w.side, w.omega] for w in self.cylinder_walls]).reshape(-1, 3)
        s["gravity"] = self.gravity.copy()
        s["sides"] = self.sides
        s["rebuild_rule"] = self.rebuild_rule
        s["state_version"] = STATE_VERSION
        s.update(dt=self.dt, t_c=self.t_c, n_c=float(self.n_c) if self.n_c is not None else np.nan, skin=self.skin,
                 max_overlap=self.max_overlap, measure_kinetic=self.measure_kinetic, rotation=self._ps.om.shape[1] > 0)
        return s

    @classmethod
    def from_state(cls, state):
        """Rebuild a :class:`Simulation` from :meth:`get_state`'s dict; it continues bitwise identically."""
        s = state
        version = int(s.get("state_version", 0))
        if version not in (3, 4, STATE_VERSION):
            raise ValueError(f"state has layout version {version}, this engine reads 3 to {STATE_VERSION}")
        if version == 3:  # before wedges, rotating and cylindrical walls: none of them
            s = dict(s)
            nw, dim = np.shape(s["ws_vel"])
            s.update(ws_spin=np.zeros((nw, 3)), ws_center=np.zeros((nw, 3)), ws_angle=np.zeros(nw),
                     fl_torque=np.zeros((np.shape(s["fl_force"])[0], 1)), cylinder_walls=np.zeros((0, 3)))
        if version < 5:  # before polygons: round grains
            s = dict(s)
            s.update(ps_th=np.zeros((len(s["ps_order"]), 0)), sides=0)
        order = np.asarray(s["ps_order"])
        def ext(a):
            out = np.empty_like(a)
            out[order] = a
            return out
        inertia = np.where(s["ps_invI"] > 0, 1.0 / np.where(s["ps_invI"] > 0, s["ps_invI"], 1.0), 0.0)
        p = Particles(ext(s["ps_x"]), ext(s["ps_v"]), ext(s["ps_om"]), ext(s["ps_radius"]), ext(s["ps_mass"]),
                      ext(inertia), ext(s["ps_group"]).astype(np.int32), ext(np.asarray(s["ps_th"]))[:, :1], int(s["sides"]))
        bw = np.asarray(s.get("box_wedge", np.zeros(0)), dtype=np.float64)
        box = Box(s["box_lo"], s["box_hi"], tuple(bool(b) for b in s["box_periodic"]), float(s["box_le_rate"]),
                  Wedge(bw[0], bw[1]) if bw.size else None, float(s.get("box_le_shift", 0.0)))
        mk = {k[6:]: s[k] for k in s if k.startswith("model_")}
        mk = {k: (None if isinstance(v, float) and np.isnan(v) else (v.item() if isinstance(v, np.generic) else v))
              for k, v in mk.items()}
        mk = {k: (_text(v) if k in ("normal", "damping", "tangential", "rolling", "cohesion", "dashpot_velocity") else v)
              for k, v in mk.items()}
        model = ContactModel(**mk)
        dim = p.x.shape[1]
        walls = [RigidWall(int(w[0]), tuple(s["ws_vel"][k]), None if w[1] < 0 else int(w[1]), float(w[2]),
                           None if np.isnan(w[3]) else float(w[3]), float(w[4]), float(s["ws_spin"][k][0]),
                           tuple(s["ws_center"][k][:dim])) for k, w in enumerate(s["walls"])]
        flats = [FlatWall(int(w[0]), float(w[1]), int(w[2])) for w in s["flat_walls"]]
        cyls = [CylinderWall(float(w[0]), int(w[1]), float(w[2])) for w in s["cylinder_walls"]]
        self = cls.__new__(cls)
        grav = np.asarray(s["gravity"])
        self._configure(p, box, model, walls, flats, grav, float(s["n_c"]), float(s["dt"]), float(s["skin"]),
                        float(s["max_overlap"]), bool(s["measure_kinetic"]), _text(s.get("rebuild_rule", "affine")),
                        cyls, len(s["nl_chunk"]) - 1)
        if "box_le_speed" in s:  # a box strained by scale_box keeps its image speed exactly
            self._boxp.geo[1] = float(s["box_le_speed"])
        for f in _PS_FIELDS:
            getattr(self._ps, f)[...] = s[f"ps_{f}"]
        npair = len(s["nl_j"])
        if npair > self._nl.j.shape[0]:
            self._grow(npair)
        nl = self._nl
        for f in _NL_SAVED:
            getattr(nl, f)[...] = s[f"nl_{f}"]
        nl.j[:npair], nl.hist[:npair], nl.pf[:npair] = s["nl_j"], s["nl_hist"], s["nl_pf"]
        nl.sh[:npair] = s["nl_sh"]
        for f in _WS_SAVED:
            getattr(self._ws, f)[...] = s[f"ws_{f}"]
        glued_members(self._ps, self._ws)  # the walls' members were listed in external order by _configure
        for f in _FL_SAVED:
            getattr(self._fl, f)[...] = s[f"fl_{f}"]
        self._clock[...] = s["clock"]
        self._ctr[...] = s["ctr"]
        return self
