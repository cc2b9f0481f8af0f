"""Scene S3, its physics: the 3D split-bottom ring shear cell (seed 001; seeds 000 and 003 shear the same cell).

Geometry (seed 001, REFERENCE §S3): a ring between an inner cylinder R_i = 0.0147 m and an outer one
R_o = 0.110 m, filled to a height H with spheres under gravity −g e_z, top surface free. The outer
cylinder and the part r > R_s = 0.085 m of the bottom rotate about z at Ω = 2π f (paper f = 0.01 s⁻¹);
the inner cylinder and the bottom r < R_s stand still. A wide shear band starts at the slit and moves
inwards as it rises; at the surface its centre is at R_c = R_s [1 − (H/R_s)^{5/2}]
(Fenistein & van Hecke, Nature 425, 256 (2003); :meth:`SplitBottom.surface_centre`).

Grains (seeds 001, 003 and their MercuryDPM driver): spheres of mean diameter d = 2.2 mm, diameters
uniform in [d_min, 2 d_min] (d(1 ± 1/3); Singh et al., New J. Phys. 17, 043028 (2015) §2, the paper of
seed 003: "homogeneous size distribution", d_max/d_min = 2 -- not in the seed texts, from memory of the
paper, to be checked; with it, 34 518 grains
in a quarter ring fill H = 0.04 m at a solid fraction 0.57, where equal 2.2 mm spheres would need 0.52),
ρ = 2000 kg/m³; linear normal spring k_n = 100 N/m (t_c ≈ 4·10⁻⁴ s for the lightest pair) with a viscous
dashpot set by a restitution e (the seeds name a viscous damping, not its value: e is a parameter);
μ_p = 0 (seed 001) or 0.01 (seed 003) with k_t = (2/7) k_n (Luding's choice; equal normal and
tangential oscillation periods).

Walls (seed 001: "roughened due to some (about 3 per-cent of the total number) attached particles"):
grains of the size law glued into four rigid walls (:class:`micromacro.dem.RigidWall`), each placed by
random sequential addition (:func:`micromacro.packing.sequential_placement`) --

- ``STILL_BOTTOM`` (0) and ``MOVING_BOTTOM`` (1): one random layer resting on the plane z = 0 at
  coverage ``bottom_coverage`` (projected area fraction), split at the slit: a grain of the still part
  has ρ + r ≤ R_s, one of the moving part ρ − r ≥ R_s, so the two never touch as one turns;
- ``INNER_WALL`` (2) and ``OUTER_WALL`` (3): grains touching the cylinders at coverage
  ``side_coverage`` up to the filling height.

The moving bottom and the outer wall rotate at Ω about z (their grains on circles), the others stand
still. Under them the analytic walls keep every grain in: the plane z = 0 (still; it meets the free
grains only through the holes of the bottom layer, counted in the packing's statistics) and the two
cylinders (:class:`micromacro.dem.CylinderWall`, the outer one at Ω). About 3 % of the grains are glued
at the default coverages (the paper's figure; the packing reports its own).

Model choices (DESIGN: model no more than the scene needs):

- A periodic angular wedge 0 ≤ φ < Θ about z (:class:`micromacro.dem.Wedge`; seed 001 uses Θ = π/2).
  The smallest Θ the engine allows has its seams two list cutoffs apart at the innermost grain centre,
  2 r_w sin(Θ/2) = 2 (d_max + skin) with r_w = R_i + r_min/2 (:meth:`SplitBottom.smallest_wedge`):
  25.9° at the paper's R_i. The band's shape is axisymmetric, so Θ enters only through the
  azimuthal correlation length of the flow, which must stay below R_c Θ: measured, the 9.6° wedge
  widens the surface band by ≈ 15 % against 25.9° and leaves its centre within ± 1.5 mm (docs/split_bottom.md).
- The inner wall may be moved outwards (``inner_radius`` > R_i of the paper) into the static zone: the
  smallest wedge narrows with 1/r_w (9.6° at 0.04 m, a third of the grains of the 25.9° wedge at
  R_i = 0.0147 m). The band's own width decides how far: at 0.04 m the wall stands 1.9 W inside the
  measured surface centre (v_φ/(r Ω) = 0.003 there by the erf law), and in the same 25.9° wedge the band
  is the one of the paper's R_i within 1 mm (docs/split_bottom.md).
- No rotational degrees of freedom where μ_p = 0: frictionless spheres feel only central forces, their
  spins are decoupled from everything (``rotation=False``, ``tangential="none"``).
- The rotation rate is a parameter: the slow regime needs I = γ̇ d / sqrt(p/ρ) ≲ 10⁻² in the band
  (seed 003 §3), which sets the fastest Ω (:func:`micromacro.scenes.split_bottom.analysis.band_inertial_number`).

Packing (:func:`pour`, :func:`settle`): the glued walls first, then the free grains placed at random
without overlap in the wedge's ring between them (solid fraction ``loose_fraction``) up to the height
that holds them, all walls still; they fall under gravity and settle until the kinetic energy per free
grain is below ``ke_threshold`` · m̄ g d (m̄ the mean grain mass). The number of free grains fills H at the
expected solid fraction ``solid_fraction`` (the settled pack's own H is measured, :func:`filling_height`).
"""
from dataclasses import dataclass

import numpy as np

from ... import packing
from ...dem import Box, ContactModel, CylinderWall, FlatWall, Particles, RigidWall, Simulation, Wedge
from ...io.snapshot import Contacts, Snapshot

STILL_BOTTOM, MOVING_BOTTOM, INNER_WALL, OUTER_WALL = range(4)
#: Walls turning with the outer cylinder (at Ω), by group.
ROTATING = (MOVING_BOTTOM, OUTER_WALL)


def size_law(d, ratio):
    """Diameters uniform in [d_min, d_max] with mean d and d_max/d_min = ``ratio``:
    d(1 ± (ratio − 1)/(ratio + 1))."""
    return packing.SizeLaw.polydisperse(d, (ratio - 1.0) / (ratio + 1.0))


def material(section):
    """The cell's spheres as another scene shears them (the rheometer; ``section``: this scene's grains and
    contact keys): (dimension 3, :func:`size_law`, k_n in N/m)."""
    g = section["grains"]
    return 3, size_law(g["diameter"], g["size_ratio"]), section["contact"]["kn"]


@dataclass(frozen=True)
class SplitBottom:
    """Resolved S3 parameters in SI units (lengths m, masses kg, times s); see the module docstring.

    ``wedge_angle`` (rad) is the periodic wedge's opening Θ; ``frequency`` f (1/s) the rotation of the
    outer parts, Ω = 2π f; ``skin`` the Verlet skin (m); ``gravity`` g (m/s², along −z).
    """

    inner_radius: float
    slit_radius: float
    outer_radius: float
    height: float
    wedge_angle: float
    d: float
    size_ratio: float
    density: float
    kn: float
    restitution: float
    mu: float
    kt_ratio: float
    gravity: float
    frequency: float
    bottom_coverage: float
    side_coverage: float
    n_c: float
    skin: float
    max_overlap: float
    solid_fraction: float
    loose_fraction: float

    def __post_init__(self):
        if not 0.0 < self.inner_radius < self.slit_radius < self.outer_radius:
            raise ValueError("split_bottom: need 0 < inner_radius < slit_radius < outer_radius")
        self.wedge().check_range(self.cutoff)

    @classmethod
    def from_config(cls, cfg, **override):
        """From (a stage's part of) the validated ``split_bottom`` section (SI units, the Verlet skin
        ``integration.skin`` in d as in the other scenes; ``frequency`` 0 where the stage does not read it);
        ``cell.wedge_angle`` null takes :meth:`smallest_wedge`; ``override`` replaces fields."""
        cell, g, c, i, p = cfg["cell"], cfg["grains"], cfg["contact"], cfg["integration"], cfg["packing"]
        values = dict(inner_radius=cell["inner_radius"], slit_radius=cell["slit_radius"],
                      outer_radius=cell["outer_radius"], height=cell["filling_height"], wedge_angle=np.nan,
                      d=g["diameter"], size_ratio=g["size_ratio"], density=g["density"], kn=c["kn"],
                      restitution=c["restitution"], mu=c["mu"], kt_ratio=c["kt_ratio"], gravity=cfg["gravity"],
                      frequency=cfg.get("frequency", 0.0), bottom_coverage=cfg["walls"]["bottom_coverage"],
                      side_coverage=cfg["walls"]["side_coverage"], n_c=i["n_c"], skin=i["skin"] * g["diameter"],
                      max_overlap=i["max_overlap"], solid_fraction=p["solid_fraction"],
                      loose_fraction=p["loose_fraction"])
        values.update(override)
        if not np.isfinite(values["wedge_angle"]):
            angle = cell.get("wedge_angle")
            values["wedge_angle"] = angle if angle is not None else cls.smallest_wedge(**values)
        return cls(**values)

    # ------------------------------------------------------------------ grains and contacts
    def size_law(self):
        """The grains' :func:`size_law`."""
        return size_law(self.d, self.size_ratio)

    @property
    def cutoff(self):
        """The neighbour list's cutoff d_max + skin (m): the wedge's seams must be two of it apart."""
        return self.size_law().hi + self.skin

    @staticmethod
    def smallest_wedge(inner_radius, d, size_ratio, skin, **_):
        """The narrowest wedge Θ (rad) the engine allows: 2 r_w sin(Θ/2) = 2 (d_max + skin) at the innermost
        centre r_w = R_i + r_min/2, widened by 10⁻⁹ against round-off."""
        law = size_law(d, size_ratio)
        ratio = (law.hi + skin) / (inner_radius + 0.25 * law.lo)
        if ratio >= 1.0:
            raise ValueError(f"split_bottom: no wedge fits at inner_radius = {inner_radius:g} m")
        return float(2.0 * np.arcsin(ratio) * (1.0 + 1e-9))

    def wedge(self):
        """The periodic wedge: opening Θ, innermost centre R_i + r_min/2 (a grain closer stops the run)."""
        return Wedge(self.wedge_angle, self.inner_radius + 0.25 * self.size_law().lo)

    @property
    def frictional(self):
        return self.mu > 0.0

    def contact_model(self):
        """Linear spring–dashpot of restitution e; Coulomb friction μ_p with k_t = kt_ratio k_n where μ_p > 0
        (:meth:`~micromacro.dem.ContactModel.linear`)."""
        return ContactModel.linear(self.kn, self.restitution, self.mu, self.kt_ratio)

    @property
    def omega(self):
        """Ω = 2π f (rad/s)."""
        return 2.0 * np.pi * self.frequency

    @property
    def grain_mass(self):
        """Mean grain mass m̄ = ρ ⟨π D³/6⟩ (kg)."""
        return self.density * self.size_law().mean_volume()

    # ------------------------------------------------------------------ the cell
    @property
    def bottom_area(self):
        """Area of the wedge's bottom, Θ (R_o² − R_i²)/2 (m²)."""
        return 0.5 * self.wedge_angle * (self.outer_radius**2 - self.inner_radius**2)

    def surface_centre(self, height=None):
        """Band centre at the surface, R_c = R_s [1 − (H/R_s)^{5/2}] (m) (Fenistein & van Hecke 2003)."""
        h = self.height if height is None else height
        return self.slit_radius * (1.0 - (h / self.slit_radius) ** 2.5)

    def box(self, top):
        """Box holding the sector out to R_o and up to ``top`` (m), a largest diameter of margin all round."""
        phi = np.linspace(0.0, self.wedge_angle, 65)
        ring = np.concatenate([r * np.column_stack((np.cos(phi), np.sin(phi))) for r in (self.inner_radius,
                                                                                          self.outer_radius)])
        m = self.size_law().hi
        return Box((*(ring.min(axis=0) - m), -m), (*(ring.max(axis=0) + m), top + m), (False, False, False),
                   wedge=self.wedge())

    def turns(self):
        """The rotations R(±Θ) about z that map a centre onto its periodic images ([3, 3] each)."""
        c, s = np.cos(self.wedge_angle), np.sin(self.wedge_angle)
        return [np.array([[c, -k * s, 0.0], [k * s, c, 0.0], [0.0, 0.0, 1.0]]) for k in (1.0, -1.0)]


# --------------------------------------------------------------------- placement
def _on_ring(rng, lo, hi, angle):
    """(ρ, φ) uniform in area over the sector lo ≤ ρ ≤ hi, 0 ≤ φ < angle."""
    return np.sqrt(rng.uniform(lo**2, hi**2)), rng.uniform(0.0, angle)


def _xyz(rho, phi, z):
    return np.array([rho * np.cos(phi), rho * np.sin(phi), z])


def glued_walls(scene, rng):
    """The walls' grains (:data:`STILL_BOTTOM` … :data:`OUTER_WALL`), each set by random sequential addition.

    Bottom: n = c_b A / ⟨π D²/4⟩ grains resting on z = 0 (centres at z = r) over the wedge's ring, split at
    the slit (module docstring). Cylinders: n = c_s Θ R H / ⟨π D²/4⟩ grains touching each, 0 < z − r,
    z + r < H. Returns (x [n, 3], radius [n], group [n] int32).
    """
    law, theta = scene.size_law(), scene.wedge_angle
    ri, rs, ro, h = scene.inner_radius, scene.slit_radius, scene.outer_radius, scene.height

    def bottom(rng, r):
        while True:
            rho, phi = _on_ring(rng, ri + r, ro - r, theta)
            if rho + r <= rs or rho - r >= rs:
                return _xyz(rho, phi, r)

    def side(radius_of):
        return lambda rng, r: _xyz(radius_of(r), rng.uniform(0.0, theta), rng.uniform(r, h - r))

    surfaces = [(bottom, scene.bottom_coverage * scene.bottom_area),
                (side(lambda r: ri + r), scene.side_coverage * theta * ri * h),
                (side(lambda r: ro - r), scene.side_coverage * theta * ro * h)]
    xs, rs_, groups = np.zeros((0, 3)), np.zeros(0), []
    for k, (draw, area) in enumerate(surfaces):
        radius = law.draw(rng, int(round(area / law.mean_area()))) / 2
        x = packing.sequential_placement(rng, radius, draw, scene.turns(), fixed=(xs, rs_))
        if k == 0:
            rho = np.hypot(x[:, 0], x[:, 1])
            groups.append(np.where(rho < rs, STILL_BOTTOM, MOVING_BOTTOM))
        else:
            groups.append(np.full(len(x), INNER_WALL if k == 1 else OUTER_WALL))
        xs, rs_ = np.vstack([xs, x]), np.concatenate([rs_, radius])
    return xs, rs_, np.concatenate(groups).astype(np.int32)


def n_free_grains(scene, glued_radius):
    """Free grains that fill H at the expected solid fraction: (φ A H − V_b)/⟨π D³/6⟩, with V_b the bottom
    layer's share of the glued grains' volume (radii ``glued_radius``, m), shared between the bottom and the
    sides in proportion to their covered areas, counted in the fill (the bottom's grains lie below H)."""
    glued = 4.0 / 3.0 * np.pi * np.sum(glued_radius**3)
    side = scene.side_coverage * scene.wedge_angle * (scene.inner_radius + scene.outer_radius) * scene.height
    bottom_share = 1.0 - side / (side + scene.bottom_coverage * scene.bottom_area)
    volume = scene.solid_fraction * scene.bottom_area * scene.height - glued * bottom_share
    return int(round(volume / scene.size_law().mean_volume()))


def pour(scene, rng):
    """The loose start of the packing: the glued walls (:func:`glued_walls`) and the free grains placed at
    random without overlap in the wedge's ring above z = 0, at solid fraction ``loose_fraction`` over the
    height that holds them. A :class:`~micromacro.io.snapshot.Snapshot` at rest, free grains first."""
    xg, rg, group = glued_walls(scene, rng)
    law, theta = scene.size_law(), scene.wedge_angle
    n = n_free_grains(scene, rg)
    top = n * law.mean_volume() / (scene.loose_fraction * scene.bottom_area)
    ri, ro = scene.inner_radius, scene.outer_radius

    def draw(rng, r):
        rho, phi = _on_ring(rng, ri + r, ro - r, theta)
        return _xyz(rho, phi, rng.uniform(r, top - r))

    radius = law.draw(rng, n) / 2
    x = np.vstack([packing.sequential_placement(rng, radius, draw, scene.turns(), fixed=(xg, rg)), xg])
    radius = np.concatenate([radius, rg])
    group = np.concatenate([np.full(n, -1, np.int32), group])
    box = scene.box(top)
    dr = 3 if scene.frictional else 0
    return Snapshot(t=0.0, x=x, v=np.zeros_like(x), omega=np.zeros((len(x), dr)), radius=radius,
                    mass=scene.density * 4.0 / 3.0 * np.pi * radius**3, group=group, contacts=Contacts.empty(3),
                    box_lo=box.lo, box_hi=box.hi, periodic=box.periodic)


# --------------------------------------------------------------------- simulation
def simulation(scene, state, omega=0.0, max_overlap=None):
    """The cell as a :class:`~micromacro.dem.Simulation` from ``state`` (a Snapshot of this scene), the
    rotating parts (:data:`ROTATING`, the outer cylinder) at ``omega`` (rad/s), the rest still; the run
    stops at overlaps above ``max_overlap`` (default the scene's) of a pair's mean diameter.

    Free grains keep the state's velocities and spins (none where μ_p = 0; zero spins from a state without
    them); the glued ones move with their walls. The box is the state's (its top holds the loose start).
    """
    spin = state.omega if scene.frictional and state.omega.shape[1] == 3 else None
    particles = Particles.create(state.x, state.radius, scene.density, rotation=scene.frictional, group=state.group,
                                 v=state.v, omega=spin)
    walls = [RigidWall(k, (0.0, 0.0, 0.0), omega=omega if k in ROTATING else 0.0) for k in range(4)]
    cylinders = [CylinderWall(scene.inner_radius, +1), CylinderWall(scene.outer_radius, -1, omega)]
    box = Box(state.box_lo, state.box_hi, (False, False, False), wedge=scene.wedge())
    return Simulation(particles, box, scene.contact_model(), walls=walls, flat_walls=[FlatWall(2, 0.0, +1)],
                      gravity=(0.0, 0.0, -scene.gravity), n_c=scene.n_c, skin=scene.skin,
                      max_overlap=scene.max_overlap if max_overlap is None else max_overlap, cylinder_walls=cylinders)


def settle(scene, sim, n_free, threshold, check_every, max_time, progress=lambda sim, ke: None):
    """Run ``sim`` until the kinetic energy per free grain is below ``threshold`` m̄ g d, checked every
    ``check_every`` s of simulated time; at most ``max_time`` s (RuntimeError beyond). Returns the last
    E_kin/(N m̄ g d)."""
    unit = n_free * scene.grain_mass * scene.gravity * scene.d
    chunk = max(1, int(round(check_every / sim.dt)))
    while True:
        sim.run(chunk)
        ke = sim.measure()["kinetic_energy"] / unit
        progress(sim, ke)
        if ke < threshold:
            return ke
        if sim.t >= max_time:
            raise RuntimeError(f"split_bottom: E_kin/(N m g d) = {ke:.3g} > {threshold:g} after {sim.t:.3g} s of "
                               "settling (raise split_bottom.packing.max_time)")


def volume_fraction_profile(snap, area, dz):
    """Solid fraction φ(z) of all grains (free and glued) in slabs of thickness ``dz`` over the bottom area
    ``area`` (m²), each sphere sliced exactly: (slab centres [k], φ [k])."""
    top = float(np.max(snap.x[:, 2] + snap.radius))
    edges = np.arange(0.0, top + dz, dz)
    z, r = snap.x[:, 2][:, None], snap.radius[:, None]

    def cap(u):  # π ∫_{-r}^{u} (r² − s²) ds, u clipped to [-r, r]
        u = np.clip(u, -r, r)
        return np.pi * (r**2 * (u + r) - (u**3 + r**3) / 3.0)

    volume = np.diff(cap(edges[None, :] - z), axis=1).sum(axis=0)
    return 0.5 * (edges[1:] + edges[:-1]), volume / (area * dz)


def filling_height(snap, scene):
    """Height of the free surface (m): where φ(z) (:func:`volume_fraction_profile`, slabs of d/4) falls to
    half the bulk φ (its median over 2 d < z < top − 4 d); and that bulk φ."""
    z, phi = volume_fraction_profile(snap, scene.bottom_area, 0.25 * scene.d)
    bulk = float(np.median(phi[(z > 2 * scene.d) & (z < z[-1] - 4 * scene.d)]))
    k = np.nonzero(phi >= 0.5 * bulk)[0][-1]
    if k + 1 == len(z):
        return float(z[-1]), bulk
    return float(z[k] + (phi[k] - 0.5 * bulk) / (phi[k] - phi[k + 1]) * (z[k + 1] - z[k])), bulk


def vertical_balance(sim, free_mass):
    """Vertical forces of the grains on the walls against the weight M g of the free grains (mass M, kg):
    the bottom's share (its two glued parts and the plane) and the side walls' (their glued grains and the
    cylinders), as fractions of M g (down positive)."""
    m = sim.measure()
    weight = -free_mass * sim.gravity[2]
    f = m["wall_force"][:, 2]
    bottom = f[STILL_BOTTOM] + f[MOVING_BOTTOM] + m["flat_wall_force"][0, 2]
    side = f[INNER_WALL] + f[OUTER_WALL] + np.sum(m["cylinder_wall_force"][:, 2])
    return {"bottom": -float(bottom) / weight, "side": -float(side) / weight, "weight": float(weight)}


def make_packing(scene, rng, opts, progress=lambda sim, ke: None):
    """The settled packing of the cell (module docstring) and its statistics.

    ``opts``: the ``packing`` config keys ``ke_threshold`` (E_kin/(N m̄ g d)), ``check_every`` and
    ``max_time`` (s), ``max_overlap`` (the guard while grains land: the top ones fall
    H (φ/φ_loose − 1) and hit at ~0.8 m/s, overlapping by ~0.15 d at k_n = 100 N/m for an instant).

    Returns
    -------
    Snapshot
        At rest (walls still), free grains first, with contacts.
    dict
        ``steps``, ``time`` (s), ``n_grains`` (free), ``n_wall`` [4] (per group), ``attached`` (glued share
        of all grains), ``filling_height`` (m, :func:`filling_height`), ``solid_fraction`` (bulk φ),
        ``ke`` (E_kin/(N m̄ g d) at the end), ``max_overlap`` (of the settled pack), ``bottom_share`` and
        ``side_share`` of the weight (:func:`vertical_balance`), ``on_plane`` (free grains touching z = 0).
    """
    start = pour(scene, rng)
    sim = simulation(scene, start, max_overlap=opts["max_overlap"])
    n_free = int(np.sum(start.group < 0))
    ke = settle(scene, sim, n_free, opts["ke_threshold"], opts["check_every"], opts["max_time"], progress)
    snap = sim.snapshot()
    height, phi = filling_height(snap, scene)
    balance = vertical_balance(sim, float(np.sum(snap.mass[snap.group < 0])))
    stats = {"steps": sim.step, "time": sim.t, "n_grains": n_free,
             "n_wall": [int(np.sum(snap.group == k)) for k in range(4)],
             "attached": float(np.mean(snap.group >= 0)), "filling_height": height, "solid_fraction": phi,
             "ke": float(ke), "max_overlap": sim.measure()["max_overlap"], "bottom_share": balance["bottom"],
             "side_share": balance["side"], "on_plane": int(np.sum(snap.contacts.j == -1))}
    return snap, stats


def series_sample(sim):
    """One series entry of a shear run: ``t`` (s), ``ke`` (J, free grains), ``torque`` [4] (N m: the axial
    torque on each glued wall, by group), ``cylinder_torque`` [2] (N m: on the inner and outer cylinder),
    ``load`` [4] (N: the downward force of the grains on each glued wall, by group), ``plane_load`` and
    ``cylinder_load`` [2] (N: on the plane z = 0 and the cylinders), ``max_overlap`` (of a pair's mean
    diameter). In steady state the torques on the still parts (groups 0, 2, the inner cylinder) balance those
    on the moving ones, and the loads add up to the free grains' weight."""
    m = sim.measure()
    return {"t": sim.t, "ke": m["kinetic_energy"], "torque": m["wall_torque"][:, 2].copy(),
            "cylinder_torque": m["cylinder_wall_torque"].copy(), "load": -m["wall_force"][:, 2],
            "plane_load": -float(m["flat_wall_force"][0, 2]), "cylinder_load": -m["cylinder_wall_force"][:, 2],
            "max_overlap": m["max_overlap"]}


def shear(scene, packed, duration, series_every, snapshot_every, max_overlap=None, progress=None, checkpoint=None,
          key=""):
    """The shear run: from the settled ``packed`` state, the moving bottom, the outer wall and the outer
    cylinder at Ω (:func:`simulation`) for ``duration`` s, the series every ``series_every`` s and a snapshot
    every ``snapshot_every`` s (:func:`micromacro.runner.drive`, resumable from ``checkpoint`` under ``key``);
    ``progress(total_steps, n_particles)`` makes its :class:`~micromacro.progress.Progress`. Returns its
    :class:`~micromacro.runner.RunOutput`."""
    from ...runner import drive

    sim = simulation(scene, packed, omega=scene.omega, max_overlap=max_overlap)
    every = max(1, int(round(series_every / sim.dt)))
    snaps = every * max(1, int(round(snapshot_every / (every * sim.dt))))
    total = snaps * int(round(duration / (snaps * sim.dt)))
    return drive(sim, total, every, snaps, series_sample, progress and progress(total, sim.n),
                 checkpoint=checkpoint, key=key)
