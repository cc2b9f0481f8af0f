"""Scene S1: 2D plane shear of frictional disks between rough plates (seed 002).

Geometry (seed 002 §2.1, REFERENCE §S1): polydisperse disks (diameters uniform
in d(1 ± p)) between two rough plates, each a row of bonded monodisperse disks
of diameter d touching one another; periodic in x with width L; no gravity.
The bottom plate is fixed; the top plate slides at V and carries the normal
load P·L through a servo on its height (rigid body of the plate's own mass:
M ÿ = F_y − P L, see :class:`micromacro.dem.RigidWall`).

Model choices, and why:
- 2D disks with rotation: the paper is 2D and frictional (μ_c = 0.4), so spins
  matter; mass per unit thickness ρπr², inertia ½ m r².
- Linear spring–dashpot with a Coulomb-limited tangential spring
  (k_t/k_n = 0.5, e = 0.1), the same law at plate contacts.
- Stiffness from the softness group: k_n = κ P (2D, per unit thickness, both in Pa).

Scaling of the default study against the paper (kept: I, κ, μ_c, e, k_t/k_n,
polydispersity; changed: L and H). The paper shears H = 96 d; a smaller cell of
height H' sheared at V' = V_s H'/H_paper has the same nominal shear rate
V_s/H_paper and hence the same nominal inertial number
I = (V_s/H_paper) d / sqrt(P/ρ). Velocities in the config are therefore the
paper's V_s; :meth:`PlaneShear.plate_velocity` converts them.

Packing protocol: grains on a loose jittered square lattice above the bottom
plate, the top plate placed above them; frictionless compression by the servo
plate at P (friction off so that the packing reaches the dense random state of
the paper's φ ≈ 0.84 rather than a looser frictional one), run until the
kinetic energy per grain falls below ``relax_energy`` · P d², then friction
switched on and relaxed again. The packing is one cached artifact reused by
every shear velocity.
"""
from dataclasses import dataclass

import numpy as np

from ..dem import Box, ContactModel, Particles, RigidWall, Simulation
from ..io.snapshot import Snapshot

BOTTOM, TOP = 0, 1  # wall groups of the plates
PAPER_HEIGHT = 96.0  # H/d of seed 002's cell, the reference of the velocity scaling


@dataclass(frozen=True)
class PlaneShear:
    """Resolved S1 parameters in SI units (lengths in m, P in Pa per unit thickness)."""

    d: float
    polydispersity: float
    density: float
    width: float
    height: float
    solid_fraction: float
    pressure: float
    kappa: float
    kt_ratio: float
    mu: float
    restitution: float
    n_c: float
    skin: float
    max_overlap: float
    relax_energy: float = 1e-7

    @classmethod
    def from_config(cls, cfg):
        """Scene from the validated ``plane_shear`` config section (lengths given in d)."""
        g, c, i = cfg["grains"], cfg["contact"], cfg["integration"]
        d = g["diameter"]
        return cls(
            d=d, polydispersity=g["polydispersity"], density=g["density"],
            width=cfg["width"] * d, height=cfg["height"] * d, solid_fraction=cfg["solid_fraction"],
            pressure=cfg["pressure"], kappa=c["kappa"], kt_ratio=c["kt_ratio"], mu=c["mu"],
            restitution=c["restitution"], n_c=i["n_c"], skin=i["skin"] * d, max_overlap=i["max_overlap"],
        )

    @property
    def kn(self):
        """Normal stiffness k_n = κ P (Pa: N/m per unit thickness)."""
        return self.kappa * self.pressure

    def n_grains(self):
        """N = φ L (H − π d/4) / ⟨π r²⟩: grains filling the free area between the plates'
        centre lines (see :func:`packing_summary`) at solid fraction φ, with ⟨r²⟩ of the
        uniform diameter law, d²(1 + p²/3)/4."""
        mean_area = np.pi * self.d**2 * (1 + self.polydispersity**2 / 3) / 4
        free_area = self.width * (self.height - np.pi * self.d / 4)
        return int(round(self.solid_fraction * free_area / mean_area))

    def plate_velocity(self, paper_velocity):
        """Top-plate velocity (m/s) of this cell with the paper's nominal shear rate V_s/H_paper."""
        return paper_velocity * self.height / (PAPER_HEIGHT * self.d)

    def inertial_number(self, paper_velocity):
        """Nominal I = (V_s/H_paper) d / sqrt(P/ρ) (seed 002 eq. 7)."""
        return paper_velocity / (PAPER_HEIGHT * self.d) * self.d / np.sqrt(self.pressure / self.density)

    def contact_model(self, mu):
        return ContactModel(kn=self.kn, kt_ratio=self.kt_ratio, restitution=self.restitution, mu=mu)

    def plate_count(self):
        """Disks of diameter d per plate; the width is rounded to a whole number of them."""
        return int(round(self.width / self.d))


def _plates(scene, y_bottom, y_top):
    """Centres of the two rows of plate disks (touching, spacing d)."""
    n = scene.plate_count()
    xs = (np.arange(n) + 0.5) * scene.d
    bottom = np.column_stack([xs, np.full(n, y_bottom)])
    top = np.column_stack([xs, np.full(n, y_top)])
    return bottom, top


def loose_packing(scene, rng):
    """Grains on a jittered triangular lattice above the bottom plate, plates on both sides.

    Returns positions [n, 2] (grains first, then bottom plate, then top plate),
    diameters [n], groups [n] (-1 grain, 0 bottom, 1 top) and the box bounds.
    Lattice spacing a ≥ d(1 + p)·1.02 (φ ≈ 0.6), and each grain is displaced in a
    random direction by at most 0.9 of its free room (a − d_i)/2, so that no two
    grains and no grain and plate disk overlap.
    The top plate starts just clear of the highest grain.
    """
    n = scene.n_grains()
    d, p, width = scene.d, scene.polydispersity, scene.plate_count() * scene.d
    diam = rng.uniform(d * (1 - p), d * (1 + p), n)
    per_row = int(width // (d * (1 + p) * 1.02))
    a = width / per_row
    ix, iy = np.arange(n) % per_row, np.arange(n) // per_row
    room = (a - diam)[:, None] / 2
    centres = np.column_stack([(ix + 0.5 + 0.5 * (iy % 2)) * a, d + a / 2 + iy * a * np.sqrt(3) / 2])
    angle = rng.uniform(0, 2 * np.pi, n)
    shift = 0.9 * room * rng.uniform(0, 1, n)[:, None]
    grains = centres + shift * np.column_stack([np.cos(angle), np.sin(angle)])
    grains[:, 0] %= width
    y_top = np.max(grains[:, 1] + diam / 2) + d / 2 + 0.01 * d
    bottom, top = _plates(scene, d / 2, y_top)
    x = np.vstack([grains, bottom, top])
    diameters = np.concatenate([diam, np.full(len(bottom) + len(top), d)])
    group = np.concatenate([np.full(n, -1), np.full(len(bottom), BOTTOM), np.full(len(top), TOP)]).astype(np.int32)
    box_lo = np.array([0.0, -d])
    box_hi = np.array([width, 2 * y_top])
    return x, diameters, group, box_lo, box_hi


def servo_damping(scene):
    """Critical damping 2 sqrt(k_eff M) of the top plate on the packing, used while packing only.

    k_eff = k_n L/H is the stiffness of L/d columns of H/d contacts in series,
    M the plate's mass; shear runs use no servo damping (constant load, as in the paper).
    """
    mass = scene.plate_count() * scene.density * np.pi * scene.d**2 / 4
    return 2 * np.sqrt(scene.kn * scene.width / scene.height * mass)


def _simulation(scene, snap, mu, top_velocity, servo=True, damping=0.0):
    """Simulation of the plates and grains of ``snap`` (positions, velocities, spins, radii, groups, box).

    The top plate moves at ``top_velocity`` (vx, vy); with ``servo`` its height is
    instead force-controlled under the load P·L (vy the initial value).
    """
    particles = Particles.create(snap.x, snap.radius, scene.density, rotation=True, group=snap.group,
                                 v=snap.v, omega=snap.omega)
    box = Box(snap.box_lo, snap.box_hi, periodic=(True, False))
    load = scene.pressure * scene.plate_count() * scene.d
    top = (RigidWall(group=TOP, velocity=tuple(top_velocity), servo_axis=1, servo_force=-load, servo_damping=damping)
           if servo else RigidWall(group=TOP, velocity=tuple(top_velocity)))
    walls = (RigidWall(group=BOTTOM, velocity=(0.0, 0.0)), top)
    return Simulation(particles, box, scene.contact_model(mu), walls=walls, n_c=scene.n_c,
                      skin=scene.skin, max_overlap=scene.max_overlap)


def _relax(sim, scene, n_grains, max_time, progress, every, threshold):
    """Run until E_kin per grain < ``threshold`` · P d² (checked every ``every`` steps) or ``max_time``."""
    t_end = sim.t + max_time
    while sim.t < t_end:
        sim.run(every)
        m = sim.measure()
        progress(sim)
        energy = (m["kinetic_energy"] + m["rotational_energy"]) / n_grains
        if energy < threshold * scene.pressure * scene.d**2 and m["n_contacts"] > 0:
            return True
    return False


def make_packing(scene, rng, max_time, progress=lambda sim: None, every=1000, compression_speed=0.2):
    """Generate the dense packing of S1 (module docstring) and return (simulation, statistics).

    Three phases, each stopped at ``max_time`` if not done (reported in the statistics):
    (1) frictionless, the top plate is driven down at ``compression_speed`` ·
    sqrt(P/ρ) (a quasistatic compression rate, no impact) until its contact force
    reaches P·L; (2) frictionless, the plate's height under the servo at P,
    critically damped (:func:`servo_damping`), until E_kin/N < 10⁻⁴ P d²
    (frictionless packings keep rattling; this only settles the compression);
    (3) friction μ_c on, until E_kin/N < ``relax_energy`` · P d².
    """
    x, diameters, group, box_lo, box_hi = loose_packing(scene, rng)
    n = int(np.sum(group < 0))
    start = Snapshot(t=0.0, x=x, v=np.zeros_like(x), omega=np.zeros((len(x), 1)), radius=diameters / 2,
                     mass=None, group=group, contacts=None, box_lo=box_lo, box_hi=box_hi,
                     periodic=np.array([True, False]))
    load = scene.pressure * scene.plate_count() * scene.d
    speed = compression_speed * np.sqrt(scene.pressure / scene.density)
    sim = _simulation(scene, start, 0.0, (0.0, -speed), servo=False)
    compressed = False
    while sim.t < max_time and not compressed:
        sim.run(every)
        progress(sim)
        compressed = sim.measure()["wall_force"][TOP][1] >= load
    steps = sim.step
    damping = servo_damping(scene)
    sim = _simulation(scene, sim.snapshot(), 0.0, (0.0, 0.0), damping=damping)
    relaxed_frictionless = _relax(sim, scene, n, max_time, progress, every, 1e-4)
    steps += sim.step
    sim = _simulation(scene, sim.snapshot(), scene.mu, (0.0, 0.0), damping=damping)
    relaxed = _relax(sim, scene, n, max_time, progress, every, scene.relax_energy)
    stats = dict(packing_summary(sim.snapshot(), scene), compressed=compressed,
                 relaxed_frictionless=relaxed_frictionless, relaxed=relaxed, steps=steps + sim.step, n_grains=n)
    return sim, stats


def plate_gap(snapshot):
    """Height H between the plates' centre lines (m)."""
    y = snapshot.x[:, 1]
    return y[snapshot.group == TOP].mean() - y[snapshot.group == BOTTOM].mean()


def packing_summary(snapshot, scene):
    """Gap and solid fraction of the grains between the plates' centre lines.

    φ = Σ π r_i² / (L H − A_plates) over free grains, with A_plates = L π d/4 the
    area of the plate disks' halves that reach into the gap (one disk area per
    column), i.e. the fraction of the free area between the plates.
    """
    free = snapshot.group < 0
    gap = plate_gap(snapshot)
    area = np.sum(np.pi * snapshot.radius[free] ** 2)
    width = snapshot.box_hi[0] - snapshot.box_lo[0]
    return {"height": gap, "height_d": gap / scene.d,
            "solid_fraction": area / (width * (gap - np.pi * scene.d / 4))}


def shear_simulation(scene, packing, paper_velocity):
    """The shear run: the packing at rest, the top plate sliding at the scaled velocity under the servo."""
    at_rest = Snapshot(**{**packing.__dict__, "v": np.zeros_like(packing.v), "omega": np.zeros_like(packing.omega)})
    return _simulation(scene, at_rest, scene.mu, (scene.plate_velocity(paper_velocity), 0.0))


def series_sample(sim, scene, plate_velocity):
    """Cheap scalars of one instant (seed 002 §3.1):

    - ``gap``: plate distance H_t (m); ``sigma_n``, ``sigma_t``: normal and shear
      stress on the top plate (Pa), σ_n = F_y/L, σ_t = −F_x/L (the grains resist
      the plate's motion), so μ′ = σ_t/σ_n;
    - ``exx_rate``: equivalent shear rate ε̇ᵉₓₓ = (2/N_p) Σ Vₓⁱ / V (→ 1 for a
      linear profile, seed 002 eq. 9);
    - ``z``: contacts per grain, ``kinetic_energy`` (J per unit thickness),
      ``stress`` [2, 2] of the whole cell.
    """
    m = sim.measure()
    snap = sim.snapshot()
    free = snap.group < 0
    width = scene.plate_count() * scene.d
    force = m["wall_force"][TOP]
    return {
        "t": m["t"],
        "gap": plate_gap(snap),
        "sigma_n": force[1] / width,
        "sigma_t": -force[0] / width,
        "exx_rate": 2 * snap.v[free, 0].mean() / plate_velocity,
        "z": m["n_contacts"] / np.count_nonzero(free),
        "kinetic_energy": m["kinetic_energy"] + m["rotational_energy"],
        "stress": m["stress"],
    }


# --------------------------------------------------------------------- analysis
def profile_grid(snapshots, d, spacing):
    """Profile points (m) from the lowest bottom-plate to the highest top-plate centre line of a window."""
    lo = min(s.x[s.group == BOTTOM, 1].mean() for s in snapshots)
    hi = max(s.x[s.group == TOP, 1].mean() for s in snapshots)
    n = int(np.floor((hi - lo) / (spacing * d))) + 1
    return lo + spacing * d * np.arange(n)


def bulk_mask(grid, snapshots, margin):
    """Grid points farther than ``margin`` (m) from both plates' centre lines at every instant."""
    lo = max(s.x[s.group == BOTTOM, 1].mean() for s in snapshots)
    hi = min(s.x[s.group == TOP, 1].mean() for s in snapshots)
    return (grid > lo + margin) & (grid < hi - margin)


def steady_rheology(fields, bulk, snapshots, series, t_from, scene):
    """Steady-state friction definitions and state variables of one run (seed 002 §3.2–3.4).

    Parameters
    ----------
    fields : micromacro.cg.Fields
        Time-averaged profile of the steady window (with standard errors).
    bulk : bool [g]
        Profile points of the bulk (:func:`bulk_mask`).
    snapshots : list of Snapshot
        The window's snapshots (contact anisotropies).
    series : dict of arrays
        The run's series (plate stresses).
    t_from : float
        Start of the steady window (s).

    Returns
    -------
    dict
        ``I`` = γ̇ d/sqrt(σ_yy/ρ) and ``mu_e`` = |σ_xy|/σ_yy averaged over the bulk
        (stress incl. kinetic part, seed 002 eq. 10), with standard errors
        (``*_err``: block errors of the profile, averaged over the bulk);
        ``mu_prime`` = ⟨σ_t⟩/⟨σ_n⟩ at the top plate (eq. 11) and its error from
        the series' scatter (blocks of the window); ``a_c``, ``a_n``, ``a_t``,
        ``mu_star`` = ½(a_c + a_n + a_t) (eq. 6, tensor method, mean over
        snapshots, standard error of the mean); bulk solid fraction ``phi``;
        contacts per grain ``Z``.
    """
    from ..micro import anisotropy_tensor, coordination

    sigma, err = fields.data["stress"][bulk], fields.errors.get("stress")
    gdot = np.abs(fields.data["velocity_gradient"][bulk, 0, 1])
    syy, sxy = sigma[:, 1, 1], sigma[:, 0, 1]
    inertial = gdot * scene.d / np.sqrt(syy / scene.density)
    mu_e = np.abs(sxy) / syy
    row = {"I": inertial.mean(), "mu_e": mu_e.mean()}
    if err is not None and fields.errors.get("velocity_gradient") is not None:
        e = err[bulk]
        g_err = fields.errors["velocity_gradient"][bulk, 0, 1]
        row["mu_e_err"] = np.mean(np.hypot(e[:, 0, 1] / syy, mu_e * e[:, 1, 1] / syy))
        row["I_err"] = np.mean(inertial * np.hypot(g_err / np.maximum(gdot, 1e-300), 0.5 * e[:, 1, 1] / syy))
    steady = series["t"] >= t_from
    sn, st = series["sigma_n"][steady], series["sigma_t"][steady]
    row["mu_prime"] = st.mean() / sn.mean()
    row["mu_prime_err"] = _block_error(st / sn.mean())
    aniso = [anisotropy_tensor(s) for s in snapshots]
    for name in ("a_c", "a_n", "a_t"):
        values = np.array([getattr(a, name) for a in aniso])
        row[name] = values.mean()
        row[name + "_err"] = values.std(ddof=1) / np.sqrt(len(values)) if len(values) > 1 else np.nan
    row["mu_star"] = 0.5 * (row["a_c"] + row["a_n"] + row["a_t"])
    row["mu_star_err"] = 0.5 * np.sqrt(row["a_c_err"] ** 2 + row["a_n_err"] ** 2 + row["a_t_err"] ** 2)
    row["phi"] = fields.data["volume_fraction"][bulk].mean()
    row["Z"] = np.mean([coordination(s).Z for s in snapshots])
    return row


def _block_error(values, n_blocks=5):
    """Standard error of the mean of a correlated series from ``n_blocks`` contiguous block means."""
    n_blocks = min(n_blocks, len(values))
    if n_blocks < 2:
        return np.nan
    means = np.array([b.mean() for b in np.array_split(values, n_blocks)])
    return means.std(ddof=1) / np.sqrt(n_blocks)
