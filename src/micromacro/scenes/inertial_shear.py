"""Scene S2: inertial plane shear of frictionless polydisperse disks between glued-grain walls (seed 004).

Geometry (seed 004 §2.2, REFERENCE §S2): disks whose diameters fill the
interval [D_min, 2 D_min] with equal area in every diameter class (number
density n(d) ∝ d⁻², so the mean diameter is d = 2 ln2 D_min and D_max = d/ln2,
as printed in the paper); a cell of width L periodic in x, between two rough
walls made of the grains of the bottom and top layers, 3 d thick, glued
together; no gravity. The bottom wall is fixed; the top wall slides at
vₓ = γ̇ H and keeps σ_yy constant through a servo on its height (rigid body of
its grains' mass, M ÿ = F_y − σ_yy L). H is the distance between the walls'
centres of mass, γ̇ = vₓ/H the nominal shear rate and I = γ̇ d / sqrt(σ_yy/ρ)
(eq. 1); the tables report the measured bulk I (shear rate from the bulk
velocity profile).

Model choices, and why:
- Frictionless (``tangential="none"``) and no rotational degrees of freedom:
  without friction a disk's spin is decoupled from everything, so it is not
  integrated at all (``rotation=False``). Masses per unit thickness ρπr².
- Rigid grains (the paper's contact dynamics) by a soft linear spring in its
  rigid limit, k_n = κ σ_yy with κ = 10⁴ (overlaps ~ 10⁻⁴ d). The stability
  study (``inertial_shear_probe``) shows μ, ν and z* at κ = 10², 10³, 10⁴ and
  10⁵ at a fixed I: the results no longer change beyond their errors from
  κ = 10⁴ on.
- Restitution e → 0 (the paper's e = 0) realised by the linear dashpot of
  restitution e = 0.05: damping ratio β = −ln e / sqrt(π² + ln² e) = 0.69 of
  critical, the same for every pair (a critical dashpot, β = 1, has no finite
  contact duration in the linear model and sticks grains together for
  longer than t_c). The probes at e = 0.01 and e = 0.2 show the results do
  not depend on it.
- Time step dt = t_c/n_c with t_c the damped collision time of the lightest
  pair; n_c = 25 (no rotation, no tangential spring: the normal oscillation is
  the only fast mode). The probes chart results against dt/t_c, marking runs
  the engine refuses (:class:`micromacro.dem.StabilityError`).

Packing protocol (:func:`make_packing`): grains placed at random without
overlap in a doubly periodic box at solid fraction ``compression.start``,
compressed isotropically without friction (affine box shrink between short
relaxations from rest, :func:`compress_isotropic`) to ≈ σ_yy; the bottom and
top 3 d of the box are then glued into the two walls and y is made
non-periodic. The same compression on fully periodic samples measures the
random close packing fraction ν_RCP of the size distribution
(:func:`measure_rcp`), against which ν₀ is compared.

Scaling of the default study against the paper (kept: the size law, μ = 0,
e ≈ 0, the rigid limit, the wall design, I; changed: N, L, H, the I range,
the strains): the paper shears 15 000 grains in a cell 200 d wide, I from
6·10⁻⁶ to 0.2 over strains 4–50 (about 10¹² particle-steps in a soft DEM).
The default study shears ≈ 500 grains (L = 20 d, H ≈ 20 d) at I from
2.5·10⁻³ to 0.2 over a strain of 4 (at least 100 τ, τ = d sqrt(ρ/σ_yy)),
about 10¹⁰ particle-steps; μ₀ and ν₀ are the extrapolations of the fits of
eqs. 10–11 over that range. docs/s2.md tabulates the measured costs.
"""
from dataclasses import dataclass

import numpy as np

from .. import packing
from ..dem import Box, ContactModel, Particles, Simulation
from ..io.snapshot import Snapshot


# --------------------------------------------------------------------- grains
@dataclass(frozen=True)
class AreaFractionLaw:
    """Diameters on [lo, hi] with equal total area in every diameter class (seed 004 §2.2).

    The number density is n(D) ∝ D⁻², so the mean diameter is
    d = lo r ln r/(r − 1) with r = hi/lo (d = 2 ln2 D_min for r = 2, i.e.
    D_max = 2 D_min = d/ln2, as printed in the paper) and ⟨D²⟩ = lo hi.
    (A law with D² uniform, :meth:`micromacro.packing.SizeLaw.uniform_area`,
    has d = 14/9 D_min instead, which contradicts D_max = d/ln2.) Drawn by
    inverting the cumulative distribution, 1/D = 1/lo − u (1/lo − 1/hi) with
    u uniform in [0, 1). Same interface as :class:`micromacro.packing.SizeLaw`.
    """

    lo: float
    hi: float

    @classmethod
    def from_mean(cls, d_mean, ratio=2.0):
        """The law of mean diameter ``d_mean`` and D_max/D_min = ``ratio`` (> 1)."""
        if not ratio > 1:
            raise ValueError(f"size_ratio must exceed 1, got {ratio!r}")
        lo = d_mean * (ratio - 1) / (ratio * np.log(ratio))
        return cls(lo, ratio * lo)

    def draw(self, rng, n):
        """``n`` diameters (m) from ``rng`` (numpy Generator)."""
        u = rng.uniform(0.0, 1.0, n)
        return 1.0 / (1.0 / self.lo - u * (1.0 / self.lo - 1.0 / self.hi))

    def mean_diameter(self):
        """⟨D⟩ = lo hi ln(hi/lo)/(hi − lo) (m)."""
        return self.lo * self.hi * np.log(self.hi / self.lo) / (self.hi - self.lo)

    def mean_square_diameter(self):
        """⟨D²⟩ = lo hi (m²)."""
        return self.lo * self.hi

    def mean_area(self):
        """⟨π D²/4⟩ (m²)."""
        return np.pi * self.mean_square_diameter() / 4.0


def grain_area(radius):
    """Area of each grain (m²); the one place that knows grains are disks."""
    return np.pi * np.asarray(radius) ** 2


def random_placement(radius, length, rng, max_tries=2000):
    """Random sequential placement of disks without overlap in a periodic box [0, L)².

    Grains are placed largest first; each is tried at uniform random positions
    (at most ``max_tries``) until it overlaps no grain already placed (minimum image).

    Returns
    -------
    ndarray [n, 2]
        Positions in the original order of ``radius``.

    Raises
    ------
    RuntimeError
        When a grain finds no room (solid fraction too high for this protocol).
    """
    length = np.asarray(length, dtype=float)
    order = np.argsort(-radius, kind="stable")
    x = np.zeros((len(radius), 2))
    for k, i in enumerate(order):
        placed = order[:k]
        for _ in range(max_tries):
            trial = rng.uniform(0.0, 1.0, 2) * length
            sep = trial - x[placed]
            sep -= length * np.round(sep / length)
            if np.all(np.einsum("ij,ij->i", sep, sep) >= (radius[placed] + radius[i]) ** 2):
                x[i] = trial
                break
        else:
            raise RuntimeError(f"random_placement: no room for grain {k} of {len(radius)} after {max_tries} tries")
    return x


# --------------------------------------------------------------------- scene
@dataclass(frozen=True)
class InertialShear:
    """Resolved S2 parameters in SI units (lengths in m, σ_yy in Pa = N/m per unit thickness)."""

    d: float
    size_ratio: float
    density: float
    width: float
    height: float
    wall_thickness: float
    pressure: float
    kappa: float
    restitution: float
    n_c: float
    skin: float
    max_overlap: float
    compression: dict

    @classmethod
    def from_config(cls, cfg, **override):
        """Scene from the validated ``inertial_shear`` section (lengths in d); ``override`` replaces fields."""
        g, c, i = cfg["grains"], cfg["contact"], cfg["integration"]
        d = g["diameter"]
        values = dict(d=d, size_ratio=g["size_ratio"], density=g["density"], width=cfg["width"] * d,
                      height=cfg["height"] * d, wall_thickness=cfg["wall_thickness"] * d, pressure=cfg["pressure"],
                      kappa=c["kappa"], restitution=c["restitution"], n_c=i["n_c"], skin=i["skin"] * d,
                      max_overlap=i["max_overlap"], compression=dict(cfg["compression"]))
        values.update(override)
        return cls(**values)

    @property
    def kn(self):
        """Normal stiffness k_n = κ σ_yy (N/m per unit thickness)."""
        return self.kappa * self.pressure

    @property
    def time_unit(self):
        """τ = d sqrt(ρ/σ_yy) (s): I = γ̇ τ."""
        return self.d * np.sqrt(self.density / self.pressure)

    def contact_model(self):
        """Frictionless linear spring–dashpot of restitution e."""
        return ContactModel(kn=self.kn, kt_ratio=0.0, restitution=self.restitution, mu=0.0, tangential="none")

    def size_law(self):
        """The grains' :class:`AreaFractionLaw` (mean d, D_max/D_min)."""
        return AreaFractionLaw.from_mean(self.d, self.size_ratio)

    def shear_rate(self, inertial_number):
        """Nominal γ̇ = I/τ (1/s)."""
        return inertial_number / self.time_unit


# --------------------------------------------------------------------- isotropic compression
def _periodic_sim(scene, x, radius, length, model=None):
    box = Box(np.zeros(2), np.asarray(length, dtype=float), periodic=(True, True))
    particles = Particles.create(x, radius, scene.density, rotation=False)
    return Simulation(particles, box, model or scene.contact_model(), n_c=scene.n_c, skin=scene.skin,
                      max_overlap=scene.max_overlap)


def _relax(scene, x, radius, length, model):
    """Relax from rest at fixed box: cycles of ``compression.relax`` t_c, each restarted from rest (a quench),
    until p changes by less than 1 % of σ_yy between cycles (at most ``compression.cycles``).

    Returns positions, the contact pressure p = tr σ/2 (Pa) and the steps taken.
    """
    opts = scene.compression
    n_steps = int(np.ceil(opts["relax"] * scene.n_c))
    p_old, steps = np.inf, 0
    for _ in range(int(opts["cycles"])):
        sim = _periodic_sim(scene, x, radius, length, model)
        sim.run(n_steps)
        steps += n_steps
        x = sim.snapshot().x
        p = float(np.trace(sim.measure()["stress_contact"])) / 2
        if abs(p - p_old) < 0.01 * scene.pressure:
            break
        p_old = p
    return x, p, steps


def compress_isotropic(scene, radius, length, rng, progress=lambda record: None):
    """Frictionless isotropic compression of disks in a doubly periodic box (rigid-limit RCP protocol).

    Grains start at random (:func:`random_placement`) at solid fraction
    ``compression.start``. Each stage shrinks the box and the positions
    affinely by a linear strain ε and relaxes the grains from rest
    (:func:`_relax`; restitution e damps the contacts, restarts from rest
    quench the kinetic energy). Approach to jamming (O'Hern et al.'s
    bisection): a stage whose relaxed pressure exceeds 0.1 σ_yy is undone and
    ε halved, down to ε = ``compression.fine``/κ; from there every stage is
    kept (and ε doubled again, up to ``compression.strain``, after a stage
    that relaxed to p < 0.05 σ_yy), p rising by a fraction of σ_yy per stage, up to
    ``compression.stop`` · σ_yy. Near jamming p ≈ B (ν − ν_J) with a bulk
    modulus B ∝ k_n, so the jammed records give ν_J (the rigid-grain random
    close packing, p → 0) and ν(σ_yy) (:func:`rcp_from_records`).

    Parameters
    ----------
    scene : InertialShear
    radius : ndarray [n]
    length : ndarray [2]
        Box lengths at ``compression.start`` (m).
    rng : numpy.random.Generator
    progress : callable
        Called with each kept stage's record.

    Returns
    -------
    x : ndarray [n, 2]
        Final positions (m).
    length : ndarray [2]
        Final box lengths (m).
    records : list of dict
        Per kept stage ``nu``, ``p`` (Pa), ``steps`` (cumulative, undone stages included).
    """
    opts = scene.compression
    length = np.asarray(length, dtype=float).copy()
    x = random_placement(radius, length, rng)
    area = grain_area(radius).sum()
    model = scene.contact_model()
    records, steps, strain, fine = [], 0, opts["strain"], opts["fine"] / scene.kappa
    for _ in range(int(opts["max_stages"])):
        factor = np.exp(-strain)
        x_new, p, n = _relax(scene, x * factor, radius, length * factor, model)
        steps += n
        if p > 0.1 * scene.pressure and strain > fine:
            strain = max(strain / 2, fine)
            continue
        x, length = x_new, length * factor
        if p < 0.05 * scene.pressure:
            strain = min(2 * strain, opts["strain"])
        record = {"nu": float(area / np.prod(length)), "p": p, "steps": steps}
        records.append(record)
        progress(record)
        if p >= opts["stop"] * scene.pressure:
            break
    else:
        raise RuntimeError(f"compress_isotropic: p = {p:.4g} Pa < {opts['stop']} sigma_yy after "
                           f"{opts['max_stages']} stages (raise inertial_shear.compression.max_stages)")
    return x, length, records


def rcp_from_records(records, pressure):
    """Random close packing fraction from the kept records of :func:`compress_isotropic`.

    ``nu_p``: ν at p = σ_yy, interpolated linearly between the two records
    around the last crossing of σ_yy (the soft packing at the κ of the shear
    runs, the state a quasistatic flow without dilatancy returns to).
    ``nu_J``: the rigid-grain limit p → 0 along the jammed branch,
    ν_J = ν_p − σ_yy (ν_stop − ν_p)/(p_stop − σ_yy), with the secant of the
    records from σ_yy to the last one (p ≈ B (ν − ν_J), B ∝ k_n).

    Returns
    -------
    dict
        ``nu_p``, ``nu_J``, ``bulk_modulus`` B (Pa).
    """
    p = np.array([r["p"] for r in records])
    nu = np.array([r["nu"] for r in records])
    below = np.nonzero(p < pressure)[0]
    if below.size == 0 or below[-1] == len(p) - 1:
        raise ValueError("rcp_from_records: the records do not cross p = sigma_yy; compress further")
    k = below[-1]
    nu_p = nu[k] + (pressure - p[k]) * (nu[k + 1] - nu[k]) / (p[k + 1] - p[k])
    slope = (nu[-1] - nu_p) / (p[-1] - pressure) if p[-1] > pressure else (nu[k + 1] - nu[k]) / (p[k + 1] - p[k])
    return {"nu_p": float(nu_p), "nu_J": float(nu_p - slope * pressure),
            "bulk_modulus": float(1.0 / slope) if slope > 0 else float("inf")}


def measure_rcp(scene, n_grains, rng, progress=lambda record: None):
    """Random close packing fraction of the size law: one doubly periodic sample of ``n_grains``.

    Returns
    -------
    dict
        :func:`rcp_from_records` of the sample, plus ``steps`` and ``records``.
    """
    radius = scene.size_law().draw(rng, n_grains) / 2
    side = np.sqrt(grain_area(radius).sum() / scene.compression["start"])
    _, _, records = compress_isotropic(scene, radius, np.array([side, side]), rng, progress)
    return dict(rcp_from_records(records, scene.pressure), steps=records[-1]["steps"], records=records)


# --------------------------------------------------------------------- packing with glued walls
def make_packing(scene, rng, max_time, progress=lambda sim: None):
    """Dense S2 packing between two glued layers (:mod:`micromacro.packing`) and its statistics.

    Free grains N = 0.84 L (H − t_w)/⟨π D²/4⟩ (the band between the walls'
    mean heights that the wall grains do not reach into) on the loose
    lattice, two :class:`~micromacro.packing.GluedLayer` walls t_w = 3 d thick
    of the same size law, no rotational degree of freedom; frictionless
    servo compression to σ_yy (:func:`micromacro.packing.compress`).

    Returns
    -------
    Snapshot
        Groups −1 (free), BOTTOM, TOP; box periodic in x only.
    dict
        The compression's statistics plus ``height_d`` (H/d), ``width_d`` and ``solid_fraction``.
    """
    law = scene.size_law()
    n = int(round(0.84 * scene.width * (scene.height - scene.wall_thickness) / law.mean_area()))
    wall = packing.GluedLayer(law, scene.wall_thickness)
    state = packing.loose_cell(rng, law.draw(rng, n), scene.width, bottom=wall, top=wall, rotation=False)
    sim, stats = packing.compress(state, scene.density, scene.contact_model(),
                                  packing.Compression(pressure=scene.pressure, max_time=max_time), progress,
                                  n_c=scene.n_c, skin=scene.skin, max_overlap=scene.max_overlap)
    snap = sim.snapshot()
    stats.update(height_d=packing.wall_gap(snap) / scene.d, width_d=packing.width_of(snap) / scene.d,
                 solid_fraction=packing.solid_fraction(snap))
    return snap, stats


# --------------------------------------------------------------------- shear runs
def shear_simulation(scene, packed, inertial_number, model=None):
    """The shear run at nominal I: top wall at vₓ = γ̇ H under the servo load σ_yy L, no servo damping.

    The free grains start on the steady linear profile vₓ = γ̇ (y − y_bottom),
    which shortens the start-up transient.
    """
    gap = packing.wall_gap(packed)
    rate = scene.shear_rate(inertial_number)
    y_bottom = packed.x[packed.group == packing.BOTTOM, 1].mean()
    v = np.zeros_like(packed.x)
    v[:, 0] = np.clip(rate * (packed.x[:, 1] - y_bottom), 0.0, rate * gap)
    start = Snapshot(**{**packed.__dict__, "v": v})
    return packing.cell_simulation(start, scene.density, model or scene.contact_model(), (rate * gap, 0.0),
                                   load=scene.pressure * packing.width_of(packed), n_c=scene.n_c, skin=scene.skin,
                                   max_overlap=scene.max_overlap)


def run_length(scene, inertial_number, strain, min_time):
    """Simulated time (s) of a run: strain γ at the nominal rate, and at least ``min_time`` τ."""
    return max(strain / scene.shear_rate(inertial_number), min_time * scene.time_unit)


def series_sample(sim, gap0):
    """Cheap scalars of one instant (``gap0``: H at the start, m).

    ``t`` (s); ``gap`` H (m); ``sigma_yy``, ``sigma_xy``: the grains' push
    F_y/L on the top wall and their drag −F_x/L on it (Pa), so μ_wall =
    σ_xy/σ_yy; ``z``: contacts per particle; ``kinetic_energy`` (J/m);
    ``stress`` [2, 2] of the box (Pa, walls included).
    """
    m = sim.measure()
    width = sim.box.length[0]
    force = m["wall_force"][packing.TOP]
    disp = m["wall_position"]
    return {"t": m["t"], "gap": gap0 + disp[packing.TOP][1] - disp[packing.BOTTOM][1],
            "sigma_yy": force[1] / width, "sigma_xy": -force[0] / width, "z": m["n_contacts"] / sim.n,
            "kinetic_energy": m["kinetic_energy"], "stress": m["stress"]}
