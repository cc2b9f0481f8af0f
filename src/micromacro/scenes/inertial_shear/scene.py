"""Scene S2, its physics: inertial plane shear of frictionless polydisperse disks between glued-grain walls (seed 004);
with ``grains.shape: pentagon`` the same cell and protocol for regular pentagons (scene S2b, ``polygon_shear``).

Pentagons (S2b, docs/s2b.md): circumscribed diameters of the same size law (equal area per class on
[D_min, 2 D_min], d their mean), random orientations drawn after the positions, masses ρ × polygon area,
rotating, contacts by the engine's per-vertex law (:mod:`micromacro.dem.polygons`); everything below
holds for them with "disk" read as "pentagon" and π r² as the polygon's area (:func:`grain_area`).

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
  probes (``inertial_shear_probe``) at one I chart μ, ν and z* at κ = 10², 10³,
  10⁴ and 10⁵: μ and ν no longer change beyond their errors from κ = 10⁴ on;
  z* at I = 0.01 still does (it counts collisions of duration t_c ∝ κ^(−1/2)),
  at the quasistatic end it no longer does (``continued.kappas``), see docs/s2.md.
- Restitution e → 0 (the paper's e = 0) realised by the linear dashpot of
  restitution e = 0.05: damping ratio β = −ln e / sqrt(π² + ln² e) = 0.69 of
  critical, the same for every pair (a critical dashpot, β = 1, has no finite
  contact duration in the linear model and cannot be reached through e). The
  probes at e = 0.01 and e = 0.2 leave μ and ν unchanged within errors.
- Time step dt = t_c/n_c with t_c the damped collision time of the lightest
  pair; n_c = 25 (no rotation, no tangential spring: the normal oscillation is
  the only fast mode). The probes chart results against dt/t_c, marking runs
  the engine refuses (:class:`micromacro.dem.StabilityError`).

Packing protocol (:func:`make_packing`): grains placed at random without
overlap in a doubly periodic box at solid fraction ``opts["start"]``,
compressed isotropically without friction (affine box shrink between short
relaxations from rest, :func:`compress_isotropic`) to ≈ σ_yy; the bottom and
top 3 d of the box are then glued into the two walls and y is made
non-periodic. The same compression on fully periodic samples measures the
random close packing fraction ν_RCP of the size distribution
(:func:`measure_rcp`), against which ν₀ is compared.

Scaling of the default study against the paper (kept: the size law, μ = 0,
e ≈ 0, κ = 10⁴, the wall design, σ_yy, I as the control; changed: N, L, H, the
I range, the strains). The paper shears 15 000 grains in a cell 200 d wide
(H ≈ 70 d), I from 6.2·10⁻⁶ to 0.2 over strains 4–50, about 10¹² particle-steps
in a soft DEM (``config/paper.yaml``). The default study shears 473 grains
(349 free, 124 in the walls; L ≈ 20 d, H ≈ 20 d) at nominal I from 10⁻³ to
0.25 over a strain of 4 and at least 400 τ (τ = d sqrt(ρ/σ_yy)), then at
3·10⁻⁴ and 10⁻⁴ over a strain of 1 each, continued from the sheared end state
of the run above (``continued``; bulk I 1.6·10⁻⁴ … 0.27): 1.4·10¹⁰
particle-steps for the sweep; S2's whole part of ``snakemake --cores 2`` took
≈ 1 090 s of job wall time, two jobs at once on this 2-core machine (docs/s2.md). μ₀ and ν₀
are extrapolations of eqs. 10–11 fitted over that range.
"""
from dataclasses import dataclass

import numpy as np

from ... import packing
from ...dem import Box, ContactModel, Particles, Simulation, shapes
from ...io.snapshot import Snapshot


# --------------------------------------------------------------------- grains
#: Grain shapes of the seed-004 cell (the ``grains.shape`` key): sides of the regular polygon, 0 for disks.
SHAPES = {"disk": 0, "pentagon": 5}


def grain_area(radius, sides=0):
    """Area of each grain (m²): disks πr², regular n-gons of circumradius r (``sides`` = n;
    :func:`micromacro.dem.shapes.measure`)."""
    return shapes.measure(np.asarray(radius), 2, sides)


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
    sides: int = 0

    @classmethod
    def from_config(cls, cfg, **override):
        """Scene from (a stage's part of) the validated ``inertial_shear`` section, lengths in d.

        The cell's keys (``width``, ``height``, ``wall_thickness``) may be absent
        (the RCP stage needs none; they are then NaN); ``grains.shape`` (absent: disks) sets ``sides``
        (:data:`SHAPES`; d is then the mean circumscribed diameter); ``override`` replaces fields.
        """
        g, c, i = cfg["grains"], cfg["contact"], cfg["integration"]
        d = g["diameter"]
        values = dict(d=d, size_ratio=g["size_ratio"], density=g["density"], width=cfg.get("width", np.nan) * d,
                      height=cfg.get("height", np.nan) * d, wall_thickness=cfg.get("wall_thickness", np.nan) * d,
                      pressure=cfg["pressure"], kappa=c["kappa"], restitution=c["restitution"], n_c=i["n_c"],
                      skin=i["skin"] * d, max_overlap=i["max_overlap"], sides=SHAPES[g.get("shape", "disk")])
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
        return ContactModel.linear(self.kn, self.restitution)

    def size_law(self):
        """The grains' size law: equal area per class (:meth:`micromacro.packing.SizeLaw.equal_area`)."""
        return packing.SizeLaw.equal_area(self.d, self.size_ratio)

    def shear_rate(self, inertial_number):
        """Nominal γ̇ = I/τ (1/s)."""
        return inertial_number / self.time_unit

    @property
    def label(self):
        """The scene's name in logs: ``inertial_shear`` (disks, S2) or ``polygon_shear`` (S2b)."""
        return "polygon_shear" if self.sides else "inertial_shear"


# --------------------------------------------------------------------- isotropic compression
def material(section):
    """S2's disks as another scene shears them (the rheometer; ``section``: this scene's grains, contact and
    pressure keys): (dimension 2, the equal-area size law, k_n = κ σ_yy in N/m)."""
    g = section["grains"]
    return 2, packing.SizeLaw.equal_area(g["diameter"], g["size_ratio"]), section["contact"]["kappa"] * section["pressure"]


def _periodic_sim(scene, x, radius, length, model=None, theta=None):
    """Doubly periodic box of the scene's grains: disks without rotation, or polygons at angles ``theta``."""
    box = Box(np.zeros(2), np.asarray(length, dtype=float), periodic=(True, True))
    polygon = dict(sides=scene.sides, theta=theta) if scene.sides else {}
    particles = Particles.create(x, radius, scene.density, rotation=bool(scene.sides), **polygon)
    return Simulation(particles, box, model or scene.contact_model(), n_c=scene.n_c, skin=scene.skin,
                      max_overlap=scene.max_overlap)


def _relax(scene, x, radius, length, model, opts, theta=None):
    """Relax from rest at fixed box: cycles of ``opts["relax"]`` t_c, each restarted from rest (a quench),
    until p changes by less than 1 % of σ_yy between cycles (at most ``opts["cycles"]``).

    Returns positions, orientations (polygons; None for disks), the contact pressure p = tr σ/2 (Pa)
    and the steps taken.
    """
    n_steps = int(np.ceil(opts["relax"] * scene.n_c))
    p_old, steps = np.inf, 0
    for _ in range(int(opts["cycles"])):
        sim = _periodic_sim(scene, x, radius, length, model, theta)
        sim.run(n_steps)
        steps += n_steps
        snap = sim.snapshot()
        x, theta = snap.x, snap.extra.get("theta")
        p = float(np.trace(sim.measure()["stress_contact"])) / 2
        if abs(p - p_old) < 0.01 * scene.pressure:
            break
        p_old = p
    return x, theta, p, steps


def compress_isotropic(scene, radius, length, rng, opts, progress=lambda record: None):
    """Frictionless isotropic compression of disks or polygons in a doubly periodic box (rigid-limit RCP
    protocol).

    Grains start at random (:func:`micromacro.packing.random_placement`, bounding circles apart; polygons
    at uniform random angles, drawn after the positions) at solid fraction ``opts["start"]``. Each stage shrinks the box and the positions
    affinely by a linear strain ε and relaxes the grains from rest
    (:func:`_relax`; restitution e damps the contacts, restarts from rest
    quench the kinetic energy). Approach to jamming (O'Hern et al.'s
    bisection): a stage whose relaxed pressure exceeds 0.1 σ_yy is undone and
    ε halved, down to ε = ``opts["fine"]``/κ; from there every stage is
    kept (and ε doubled again, up to ``opts["strain"]``, after a stage
    that relaxed to p < 0.05 σ_yy), p rising by a fraction of σ_yy per stage, up to
    ``opts["stop"]`` · σ_yy. Near jamming p ≈ B (ν − ν_J) with a bulk
    modulus B ∝ k_n, so the jammed records give ν_J (the rigid-grain random
    close packing, p → 0) and ν(σ_yy) (:func:`rcp_from_records`).

    Parameters
    ----------
    scene : InertialShear
    radius : ndarray [n]
    length : ndarray [2]
        Box lengths at ``opts["start"]`` (m).
    rng : numpy.random.Generator
    opts : dict
        The ``compression`` config section (``start``, ``strain``, ``fine``,
        ``relax``, ``cycles``, ``stop``, ``max_stages``).
    progress : callable
        Called with each kept stage's record.

    Returns
    -------
    x : ndarray [n, 2]
        Final positions (m).
    length : ndarray [2]
        Final box lengths (m).
    theta : ndarray [n] or None
        Final orientations (rad) of polygons; None for disks.
    records : list of dict
        Per kept stage ``nu``, ``p`` (Pa), ``steps`` (cumulative, undone stages included).
    """
    length = np.asarray(length, dtype=float).copy()
    x = packing.random_placement(rng, radius, length)
    theta = rng.uniform(0.0, 2.0 * np.pi, len(radius)) if scene.sides else None
    area = grain_area(radius, scene.sides).sum()
    model = scene.contact_model()
    records, steps, strain, fine = [], 0, opts["strain"], opts["fine"] / scene.kappa
    for _ in range(int(opts["max_stages"])):
        factor = np.exp(-strain)
        x_new, theta_new, p, n = _relax(scene, x * factor, radius, length * factor, model, opts, theta)
        steps += n
        if p > 0.1 * scene.pressure and strain > fine:
            strain = max(strain / 2, fine)
            continue
        x, theta, length = x_new, theta_new, length * factor
        if p < 0.05 * scene.pressure:
            strain = min(2 * strain, opts["strain"])
        record = {"nu": float(area / np.prod(length)), "p": p, "steps": steps}
        records.append(record)
        progress(record)
        if p >= opts["stop"] * scene.pressure:
            break
    else:
        raise RuntimeError(f"compress_isotropic: p = {p:.4g} Pa < {opts['stop']} sigma_yy after "
                           f"{opts['max_stages']} stages (raise {scene.label}.compression.max_stages)")
    return x, length, theta, records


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


def measure_rcp(scene, n_grains, rng, opts, progress=lambda record: None):
    """Random close packing fraction of the size law: one doubly periodic sample of ``n_grains``.

    Returns
    -------
    dict
        :func:`rcp_from_records` of the sample, plus ``steps`` and ``records``.
    """
    radius = scene.size_law().draw(rng, n_grains) / 2
    side = np.sqrt(grain_area(radius, scene.sides).sum() / opts["start"])
    _, _, _, records = compress_isotropic(scene, radius, np.array([side, side]), rng, opts, progress)
    return dict(rcp_from_records(records, scene.pressure), steps=records[-1]["steps"], records=records)


def rcp_summary(samples):
    """ν_RCP and ν_J over protocols: the mean of the protocols' sample means, with an error
    that adds the protocols' half spread (systematic) to the mean standard error in quadrature.

    Parameters
    ----------
    samples : list of dict
        :func:`measure_rcp` results, each with its protocol's ``relax`` (t_c per cycle).

    Returns
    -------
    dict
        ``nu_p``, ``nu_p_err``, ``nu_J``, ``nu_J_err`` (errors None with one sample of one
        protocol), and ``protocols``: per ``relax`` the sample means and standard errors.
    """
    relaxes = sorted({s["relax"] for s in samples})
    protocols = []
    for r in relaxes:
        row = {"relax": r}
        for key in ("nu_p", "nu_J"):
            v = np.array([s[key] for s in samples if s["relax"] == r])
            row[key] = float(v.mean())
            row[key + "_err"] = float(v.std(ddof=1) / np.sqrt(len(v))) if len(v) > 1 else None
        protocols.append(row)
    out = {}
    for key in ("nu_p", "nu_J"):
        means = np.array([p[key] for p in protocols])
        errs = np.array([np.nan if p[key + "_err"] is None else p[key + "_err"] for p in protocols])
        known = np.isfinite(errs).any()
        stat = float(np.sqrt(np.nanmean(errs**2))) if known else 0.0
        out[key] = float(means.mean())
        out[key + "_err"] = float(np.hypot(stat, 0.5 * np.ptp(means))) if known or len(means) > 1 else None
    out["protocols"] = protocols
    return out


# --------------------------------------------------------------------- packing with glued walls
def make_packing(scene, rng, opts, progress=lambda record: None):
    """Dense S2 packing with its two glued walls, as in seed 004 §2.2, and its statistics.

    The paper glues the grains of the bottom and top layers (3 d thick) of a
    dense packing: grains of the size law in a doubly periodic box of aspect
    L/(H + t_w) are compressed isotropically to ≈ σ_yy (:func:`compress_isotropic`,
    ``opts`` its parameters), then :func:`micromacro.packing.glue_bands` glues
    the grains with centres in the bottom t_w and in the top t_w of the box
    (t_w = 3 d; the walls' mean heights are then H apart) and makes y
    non-periodic. The shear runs' servo then brings the stack to σ_yy.

    Returns
    -------
    Snapshot
        At rest, groups −1 (free), BOTTOM, TOP; box periodic in x only.
    dict
        ``n_grains`` (free), ``n_wall`` [2], ``height_d`` (H/d, walls' mean
        heights), ``width_d``, ``nu`` and ``p`` (Pa) at the end of the
        compression, ``steps``.
    """
    aspect = (scene.height + scene.wall_thickness) / scene.width
    law = scene.size_law()
    shape = grain_area(1.0, scene.sides) / grain_area(1.0)  # grain area / bounding disk's (1 for disks)
    n = int(round(0.84 * scene.width * scene.width * aspect / (law.mean_area() * shape)))
    radius = law.draw(rng, n) / 2
    width0 = np.sqrt(grain_area(radius, scene.sides).sum() / opts["start"] / aspect)
    x, length, theta, records = compress_isotropic(scene, radius, np.array([width0, width0 * aspect]), rng, opts,
                                                   progress)
    band = scene.wall_thickness / (scene.height + scene.wall_thickness) * length[1]
    snap = packing.glue_bands(x, radius, length, band, scene.density, sides=scene.sides, theta=theta)
    snap = packing.cell_simulation(snap, scene.density, scene.contact_model(), (0.0, 0.0), n_c=scene.n_c,
                                   skin=scene.skin, max_overlap=scene.max_overlap).snapshot()  # with its contacts
    group = snap.group
    stats = {"n_grains": int(np.sum(group < 0)),
             "n_wall": [int(np.sum(group == k)) for k in (packing.BOTTOM, packing.TOP)],
             "height_d": packing.wall_gap(snap) / scene.d, "width_d": float(length[0] / scene.d),
             "nu": records[-1]["nu"], "p": records[-1]["p"], "steps": records[-1]["steps"]}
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
