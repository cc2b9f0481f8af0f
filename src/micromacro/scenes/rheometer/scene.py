"""The rheometer, its physics: homogeneous simple shear at fixed normal stress, periodic in every direction.

The element test of a constitutive law (seed 000's laws, eqs. 6–9): a Lees–Edwards box of N grains
(2D disks or 3D spheres, periodic in every direction) sheared at a set inertial number I while a
barostat (:class:`micromacro.dem.barostat.Barostat`) holds the normal stress σ_yy at p = p* k_n in 2D
(p* = p/k_n, k_n in N/m per unit thickness) or p = p* k_n/⟨D⟩ in 3D (seed 000's p* = p⟨D⟩/k_n). No walls,
no gravity: every grain is in the bulk, so μ = −σ_xy/σ_yy, φ, Z and the fabric are the material's own, at
one (I, p*).

The material is a named scene's (its ``grains``, ``contact``, ``integration`` and, in 2D, ``pressure`` keys,
copied into this scene's config section at validation, :func:`material_section`; a grid may set other
contact values, e.g. μ_p): its size law, density, contact law and stiffness (k_n = κ P in S1 and S2, k_n in
N/m in the split-bottom cell), its time step dt = t_c/n_c. Only p* and I are set here, so the rheometer
shears the very grains of the plate-driven (S1), walled (S2) and split-bottom (S3) cells, at their p* and
at others.

Start and chains (:func:`loose_start`, :func:`shear_simulation`): a material's packing is a loose
random placement (solid fraction ``start_fraction``; RSA reaches ≈ 0.55 in 2D, ≈ 0.38 in 3D) in a box
L^(D−1) × L φ_end/φ_start that ends near cubic; the first run of a material (its softest p*, largest I) compresses it under shear, the
barostat's speed limit keeping the compression gentle. Every other run continues from the end
state of the run above it in its chain (the next larger I at the same p*, or the same I at the
next softer p*), its grains put on its own linear profile: the transient of each run is a change
of state, not a compression from a gas. The transient's end is detected in the run's own record
(:func:`micromacro.scenes.rheometer.analysis.transient_end`).
"""
from dataclasses import dataclass

import numpy as np

from ... import packing
from ...dem import Box, ContactModel, Particles, Simulation
from ...dem.barostat import Barostat
from ...dem.shapes import measure
from ...io.snapshot import Contacts, Snapshot
from .analysis import solid_volume

#: Solid fraction the loose start is sized to end at, by dimension (2D polydisperse disks jam near 0.82–0.84,
#: 3D polydisperse spheres near 0.64–0.66).
END_FRACTION = {2: 0.82, 3: 0.64}


@dataclass(frozen=True)
class Material:
    """A scene's grains and contact law in SI units (2D: masses per unit thickness, k_n in N/m; 3D: k_n in N/m)."""

    name: str
    dim: int
    size_law: packing.SizeLaw
    density: float
    kn: float
    kt_ratio: float
    mu: float
    restitution: float
    n_c: float
    skin: float

    @classmethod
    def from_section(cls, name, section):
        """From a material's config keys (:func:`material_section`): the dimension, size law and k_n come from
        its scene's ``material`` hook (S1's uniform diameters d(1 ± p), S2's equal-area classes, the
        split-bottom's spheres), the rest is read here; frictional when ``contact.mu`` > 0."""
        from .. import SCENES

        g, c, i = section["grains"], section["contact"], section["integration"]
        dim, law, kn = SCENES[section["scene"]].hook("material")(section)
        return cls(name=name, dim=dim, size_law=law, density=g["density"], kn=kn, kt_ratio=c.get("kt_ratio", 0.0),
                   mu=c.get("mu", 0.0), restitution=c["restitution"], n_c=i["n_c"], skin=i["skin"] * g["diameter"])

    @property
    def d(self):
        """Mean diameter ⟨D⟩ (m): the length of I and p*."""
        return self.size_law.mean_diameter()

    @property
    def frictional(self):
        return self.mu > 0.0

    def contact_model(self):
        """The material's linear spring–dashpot (:meth:`~micromacro.dem.ContactModel.linear`)."""
        return ContactModel.linear(self.kn, self.restitution, self.mu, self.kt_ratio)

    @property
    def modulus(self):
        """The stress scale of the stiffness: k_n (2D, N/m) or k_n/⟨D⟩ (3D, Pa); p* = p/modulus."""
        return self.kn / self.d ** (self.dim - 2)

    def pressure(self, pstar):
        """p = p* k_n (2D, N/m) or p* k_n/⟨D⟩ (3D, Pa; seed 000: p* = p⟨D⟩/k)."""
        return pstar * self.modulus

    def time_unit(self, pstar):
        """τ = d sqrt(ρ/p) (s): I = γ̇ τ."""
        return self.d * np.sqrt(self.density / self.pressure(pstar))


def loose_start(material, n_grains, start_fraction, rng):
    """``n_grains`` grains at rest, placed at random without overlap (:func:`micromacro.packing.random_placement`)
    in a periodic box L^(D−1) × L φ_end/φ_start with L^D φ_end their volume (φ_end = :data:`END_FRACTION`): the
    snapshot a material's first run starts from (lengths in m)."""
    dim = material.dim
    radius = material.size_law.draw(rng, n_grains) / 2
    volume = solid_volume(radius, dim)
    side = (volume / END_FRACTION[dim]) ** (1.0 / dim)
    length = np.full(dim, side)
    length[1] = volume / (start_fraction * side ** (dim - 1))
    x = packing.random_placement(rng, radius, length)
    return Snapshot(t=0.0, x=x, v=np.zeros_like(x), omega=np.zeros((n_grains, 1 if dim == 2 else 3)), radius=radius,
                    mass=material.density * measure(radius, dim), group=np.full(n_grains, -1, np.int32),
                    contacts=Contacts.empty(dim), box_lo=np.zeros(dim), box_hi=length, periodic=np.ones(dim, bool))


def shear_simulation(material, start, pstar, inertial, max_overlap, continued):
    """The Lees–Edwards simulation of one run from snapshot ``start`` at (p*, I).

    The image speed is U = γ̇ L_y with γ̇ = I/τ(p*) and L_y the start's height (a continued run) or
    its width (the loose start, which the barostat compresses to about that height); the grains get
    the linear profile of U (a continued run keeps its fluctuations about the old one) and the images
    start from the start's offset.
    """
    lo, hi = np.asarray(start.box_lo, float), np.asarray(start.box_hi, float)
    length = hi - lo
    rate = inertial / material.time_unit(pstar)
    height = length[1] if continued else length[0]
    speed = rate * height
    v = np.array(start.v, dtype=float)
    s = (start.x[:, 1] - lo[1]) / length[1] - 0.5
    v[:, 0] += (speed - start.le_rate * length[1]) * s
    omega = start.omega if material.frictional else np.zeros((start.n, 0))
    particles = Particles.create(start.x, start.radius, material.density, rotation=material.frictional, v=v,
                                 omega=omega)
    box = Box(lo, hi, periodic=(True,) * material.dim, le_rate=speed / length[1], le_shift=start.le_offset)
    return Simulation(particles, box, material.contact_model(), n_c=material.n_c, skin=material.skin,
                      max_overlap=max_overlap)


def barostat(material, pstar, sim, servo):
    """The run's barostat on σ_yy: gain, cadence and speed limit from ``servo`` (config), modulus k_n (2D) or
    k_n/⟨D⟩ (3D), speed scale max(sqrt(p/ρ), U)."""
    p = material.pressure(pstar)
    speed = max(np.sqrt(p / material.density), sim.box.le_rate * sim.box.length[1])
    return Barostat(p, material.modulus, speed, axis=1, gain=servo["gain"], every=int(servo["every"]),
                    limit=servo["limit"])


def series_sample(sim):
    """One series entry: t (s), the stress tensor's shear-plane components (contact + kinetic about the
    streaming profile; N/m in 2D, Pa in 3D) and, in 3D, σ_zz, the box lengths L_x, L_y (, L_z) (m), the shear
    rate U/L_y (1/s), the contact count."""
    m = sim.measure()
    s = m["stress"]
    out = {"t": sim.t, "sxx": s[0, 0], "sxy": s[0, 1], "syx": s[1, 0], "syy": s[1, 1],
           "Lx": sim.box.length[0], "Ly": sim.box.length[1], "gamma_dot": sim.box.le_rate,
           "n_contacts": m["n_contacts"], "ke": m["kinetic_energy_fluct"]}
    if sim.box.dim == 3:
        out.update(szz=s[2, 2], Lz=sim.box.length[2])
    return out


@dataclass(frozen=True)
class Rheometer:
    """The scene as the stages read it back from an artifact: its materials by name."""

    materials: dict

    @classmethod
    def from_config(cls, cfg):
        """From (a stage's part of) the validated ``rheometer`` section, whose materials carry their ``properties``."""
        return cls({name: Material.from_section(name, grid["properties"]) for name, grid in cfg["materials"].items()})
