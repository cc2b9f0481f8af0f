"""Scene S1, its physics: 2D plane shear of frictional disks between rough plates (seed 002).

Geometry (seed 002 §2.1, REFERENCE §S1): polydisperse disks (diameters uniform
in d(1 ± p)) between two rough plates, each a row of bonded monodisperse disks
of diameter d touching one another; periodic in x with width L; no gravity.
The bottom plate is fixed; the top plate slides at V and carries the normal
load P·L through a servo on its height (rigid body of the plate's own mass:
M ÿ = F_y − P L − c ẏ, c = 0 by default, see :class:`micromacro.dem.RigidWall`
and :func:`shear_simulation`).

Model choices, and why:
- 2D disks with rotation: the paper is 2D and frictional (μ_c = 0.4), so spins
  matter; mass per unit thickness ρπr², inertia ½ m r².
- Linear spring–dashpot with a Coulomb-limited tangential spring
  (k_t/k_n = 0.5, e = 0.1), the same law at plate contacts.
- Stiffness from the softness group: k_n = κ P (2D, per unit thickness, both in Pa).

Scaling of the default study against the paper (docs/s1.md has the measured
comparison). Kept: the inertial number I, κ = k_n/P = 10⁴, μ_c, e, k_t/k_n, the
polydispersity, P, ρ, d and dt = t_c/50. Changed: the cell, L × H = 40 d × 20 d
instead of 200 d × 96 d (≈ 810 grains instead of 20 000, 25× fewer), and the
simulated time, 2.5 s instead of 40 s. Why: cost. A smaller cell of height H′
sheared at V′ = V_s H′/H_paper has the paper's nominal shear rate V_s/H_paper,
hence its nominal inertial number I = (V_s/H_paper) d / sqrt(P/ρ); velocities in
the config are therefore the paper's V_s, converted by
:meth:`PlaneShear.plate_velocity`. The transient is momentum diffusion across
the gap (diffusivity ∝ γ̇ d²), so its stage times scale as (H/d)²/γ̇: at H = 20 d
the paper's 6.5 s and 27 s become ≈ 0.28 s and 1.2 s, and 2.5 s covers the
stabilised stage for about half the run. The comparison reports stage times
both as measured and multiplied by (96 d/H)². What is given up: boundary
layers (≈ 3–4 d at each plate) take a larger share of the gap, bulk averages
rest on fewer grains (larger statistical errors), and the 1 % flowing-layer
threshold is crossed by creep fluctuations sooner in a thin cell.

Packing protocol (:mod:`micromacro.packing`): grains placed at random (random
sequential addition at φ = 0.5) between the two bonded rows, compressed frictionless by the
top plate to P (friction off so that the packing reaches the dense random state
of the paper's φ ≈ 0.84 rather than a looser frictional one), settled under the
critically damped servo, then relaxed with friction μ_c until the kinetic energy
per grain falls below ``relax_energy`` · P d². The packing is one cached
artifact reused by every shear velocity.
"""
from dataclasses import dataclass

import numpy as np

from ... import packing
from ...dem import ContactModel
from ...packing import TOP
from ...papers.seed002 import PAPER_HEIGHT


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
    servo_damping_ratio: float = 0.0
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
            servo_damping_ratio=cfg.get("servo_damping_ratio", 0.0),  # only the shear stages carry it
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

    def run_duration(self, paper_velocity, duration, min_strain):
        """Simulated shear time (s): ``duration``, or longer where the nominal strain V t/H of the plate
        would stay below ``min_strain`` (slow plates: a steady window of as many strain units)."""
        return max(duration, min_strain * self.height / self.plate_velocity(paper_velocity))

    def contact_model(self, mu):
        return ContactModel(kn=self.kn, kt_ratio=self.kt_ratio, restitution=self.restitution, mu=mu)

    def plate_count(self):
        """Disks of diameter d per plate; the width is rounded to a whole number of them."""
        return int(round(self.width / self.d))


def size_law(scene):
    """Diameters uniform in d(1 ± p) (seed 002 §2.1)."""
    return packing.SizeLaw.polydisperse(scene.d, scene.polydispersity)


def material(section):
    """S1's grains as another scene shears them (the rheometer; ``section``: this scene's grains, contact and
    pressure keys): (dimension 2, the size law, k_n = κ P in N/m)."""
    g = section["grains"]
    return 2, packing.SizeLaw.polydisperse(g["diameter"], g["polydispersity"]), section["contact"]["kappa"] * section["pressure"]


def sim_options(scene):
    """Time step, skin and guard of every S1 simulation."""
    return dict(n_c=scene.n_c, skin=scene.skin, max_overlap=scene.max_overlap)


def make_packing(scene, rng, max_time, progress=lambda sim: None):
    """Generate the dense S1 packing (module docstring) and return (simulation, statistics).

    Random loose start between two bonded rows (:func:`micromacro.packing.loose_cell`), then the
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
    """The shear run: the packing at rest, the top plate sliding at the scaled velocity under the
    servo load P·L, with ``scene.servo_damping_ratio`` ζ times the critical damping
    c = 2 sqrt(k_n L/H M) of its height (:func:`micromacro.packing.servo_damping`; it acts on
    the plate's vertical velocity only, so the mean load stays P·L).

    Default ζ = 0: a free plate under a constant load. Seed 002 §3.2 describes a controller
    ("once σ_n/P exceeds 1.0, the top plate moves slightly upward ... and vice versa") without
    its gain. The choice matters in a 20 d cell (docs/s1.md): ζ = 1 stops the plate's rattling
    and the extra slip of the grains at the top plate (steady ε̇ᵉₓₓ 0.98–1.06 at all V_s against
    0.92–1.01 at ζ = 0), but it resists the fast dilation at the start of shear (σ_n up to 2.5 P
    at V_s = 0.5), which changes the transient (t_T 0.026 s against 0.31 s); ζ = 0.1 and 0.3
    leave ε̇ᵉₓₓ at 0.90 and 0.88 at V_s = 2.5 (1.5 s runs).
    """
    model = scene.contact_model(scene.mu)
    damping = scene.servo_damping_ratio * packing.servo_damping(state, scene.density, model.kn)
    return packing.cell_simulation(packing.at_rest(state), scene.density, model,
                                   (scene.plate_velocity(paper_velocity), 0.0),
                                   load=scene.pressure * scene.plate_count() * scene.d, damping=damping,
                                   **sim_options(scene))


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



def variant_config(cfg, overrides):
    """The ``plane_shear`` section with a cost variant's overrides (``height``, ``width`` in d,
    ``duration`` in s, ``kappa``, ``n_c``) applied and no ``min_strain`` (a variant runs its own
    duration); a new dict."""
    import copy

    out = copy.deepcopy(cfg)
    for key in ("height", "width", "duration"):
        if key in overrides:
            out[key] = overrides[key]
    out["min_strain"] = 0.0  # a variant runs its own duration
    if "kappa" in overrides:
        out["contact"]["kappa"] = overrides["kappa"]
    if "n_c" in overrides:
        out["integration"]["n_c"] = overrides["n_c"]
    return out
