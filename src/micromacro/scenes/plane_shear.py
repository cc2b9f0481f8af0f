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

Packing protocol (:mod:`micromacro.packing`): grains on a loose jittered
triangular lattice between the two bonded rows, compressed frictionless by the
top plate to P (friction off so that the packing reaches the dense random state
of the paper's φ ≈ 0.84 rather than a looser frictional one), settled under the
critically damped servo, then relaxed with friction μ_c until the kinetic energy
per grain falls below ``relax_energy`` · P d². The packing is one cached
artifact reused by every shear velocity.
"""
from dataclasses import dataclass

import numpy as np

from .. import packing
from ..dem import ContactModel
from ..packing import BOTTOM, TOP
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


def size_law(scene):
    """Diameters uniform in d(1 ± p) (seed 002 §2.1)."""
    return packing.SizeLaw.polydisperse(scene.d, scene.polydispersity)


def sim_options(scene):
    """Time step, skin and guard of every S1 simulation."""
    return dict(n_c=scene.n_c, skin=scene.skin, max_overlap=scene.max_overlap)


def make_packing(scene, rng, max_time, progress=lambda sim: None):
    """Generate the dense S1 packing (module docstring) and return (simulation, statistics).

    Loose lattice between two bonded rows (:func:`micromacro.packing.loose_cell`), then the
    compression protocol of :func:`micromacro.packing.compress` at P, friction μ_c on at the end.
    """
    wall = packing.BondedRow(scene.d)
    state = packing.loose_cell(rng, size_law(scene).draw(rng, scene.n_grains()), scene.plate_count() * scene.d,
                               bottom=wall, top=wall, rotation=True)
    protocol = packing.Compression(pressure=scene.pressure, max_time=max_time, relax_energy=scene.relax_energy)
    sim, stats = packing.compress(state, scene.density, scene.contact_model(scene.mu), protocol, progress,
                                  **sim_options(scene))
    return sim, dict(packing_summary(sim.snapshot(), scene), **stats)


def plate_gap(snapshot):
    """Height H between the plates' centre lines (m)."""
    return packing.wall_gap(snapshot)


def packing_summary(snapshot, scene):
    """Gap H (m, and in d) and solid fraction φ of the free area between the plates' centre
    lines (:func:`micromacro.packing.solid_fraction`)."""
    gap = plate_gap(snapshot)
    return {"height": gap, "height_d": gap / scene.d, "solid_fraction": packing.solid_fraction(snapshot)}


def shear_simulation(scene, state, paper_velocity):
    """The shear run: the packing at rest, the top plate sliding at the scaled velocity under
    the servo load P·L without damping (constant load, as in the paper)."""
    return packing.cell_simulation(packing.at_rest(state), scene.density, scene.contact_model(scene.mu),
                                   (scene.plate_velocity(paper_velocity), 0.0),
                                   load=scene.pressure * scene.plate_count() * scene.d, **sim_options(scene))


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
