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

from .. import packing
from ..analysis import comparison_row, comparison_table
from ..dem import Box, ContactModel, Particles, Simulation
from ..cg.average import block_stats
from ..fits.report import unreliable_note
from ..io.snapshot import Snapshot


# --------------------------------------------------------------------- grains
def grain_area(radius):
    """Area of each grain (m²); the one place that knows grains are disks."""
    return np.pi * np.asarray(radius) ** 2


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

    @classmethod
    def from_config(cls, cfg, **override):
        """Scene from (a stage's part of) the validated ``inertial_shear`` section, lengths in d.

        The cell's keys (``width``, ``height``, ``wall_thickness``) may be absent
        (the RCP stage needs none; they are then NaN); ``override`` replaces fields.
        """
        g, c, i = cfg["grains"], cfg["contact"], cfg["integration"]
        d = g["diameter"]
        values = dict(d=d, size_ratio=g["size_ratio"], density=g["density"], width=cfg.get("width", np.nan) * d,
                      height=cfg.get("height", np.nan) * d, wall_thickness=cfg.get("wall_thickness", np.nan) * d,
                      pressure=cfg["pressure"], kappa=c["kappa"], restitution=c["restitution"], n_c=i["n_c"],
                      skin=i["skin"] * d, max_overlap=i["max_overlap"])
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
        """The grains' size law: equal area per class (:meth:`micromacro.packing.SizeLaw.equal_area`)."""
        return packing.SizeLaw.equal_area(self.d, self.size_ratio)

    def shear_rate(self, inertial_number):
        """Nominal γ̇ = I/τ (1/s)."""
        return inertial_number / self.time_unit


# --------------------------------------------------------------------- isotropic compression
def _periodic_sim(scene, x, radius, length, model=None):
    box = Box(np.zeros(2), np.asarray(length, dtype=float), periodic=(True, True))
    particles = Particles.create(x, radius, scene.density, rotation=False)
    return Simulation(particles, box, model or scene.contact_model(), n_c=scene.n_c, skin=scene.skin,
                      max_overlap=scene.max_overlap)


def _relax(scene, x, radius, length, model, opts):
    """Relax from rest at fixed box: cycles of ``opts["relax"]`` t_c, each restarted from rest (a quench),
    until p changes by less than 1 % of σ_yy between cycles (at most ``opts["cycles"]``).

    Returns positions, the contact pressure p = tr σ/2 (Pa) and the steps taken.
    """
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


def compress_isotropic(scene, radius, length, rng, opts, progress=lambda record: None):
    """Frictionless isotropic compression of disks in a doubly periodic box (rigid-limit RCP protocol).

    Grains start at random (:func:`micromacro.packing.random_placement`) at solid fraction
    ``opts["start"]``. Each stage shrinks the box and the positions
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
    records : list of dict
        Per kept stage ``nu``, ``p`` (Pa), ``steps`` (cumulative, undone stages included).
    """
    length = np.asarray(length, dtype=float).copy()
    x = packing.random_placement(rng, radius, length)
    area = grain_area(radius).sum()
    model = scene.contact_model()
    records, steps, strain, fine = [], 0, opts["strain"], opts["fine"] / scene.kappa
    for _ in range(int(opts["max_stages"])):
        factor = np.exp(-strain)
        x_new, p, n = _relax(scene, x * factor, radius, length * factor, model, opts)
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


def measure_rcp(scene, n_grains, rng, opts, progress=lambda record: None):
    """Random close packing fraction of the size law: one doubly periodic sample of ``n_grains``.

    Returns
    -------
    dict
        :func:`rcp_from_records` of the sample, plus ``steps`` and ``records``.
    """
    radius = scene.size_law().draw(rng, n_grains) / 2
    side = np.sqrt(grain_area(radius).sum() / opts["start"])
    _, _, records = compress_isotropic(scene, radius, np.array([side, side]), rng, opts, progress)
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
    n = int(round(0.84 * scene.width * scene.width * aspect / law.mean_area()))
    radius = law.draw(rng, n) / 2
    width0 = np.sqrt(grain_area(radius).sum() / opts["start"] / aspect)
    x, length, records = compress_isotropic(scene, radius, np.array([width0, width0 * aspect]), rng, opts, progress)
    band = scene.wall_thickness / (scene.height + scene.wall_thickness) * length[1]
    snap = packing.glue_bands(x, radius, length, band, scene.density)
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


# --------------------------------------------------------------------- analysis
def theta1_eq7(mu, delta):
    """Major principal direction θ₁ = π − atan[(sqrt(tan²φ + Δ²) − Δ)/tan φ] (rad; seed 004 eq. 7), tan φ = μ."""
    return np.pi - np.arctan((np.sqrt(mu**2 + delta**2) - delta) / mu)


def theta1_mohr_coulomb(mu):
    """θ₁ of a Mohr–Coulomb material, 3π/4 + φ/2 with φ = atan μ (rad; seed 004 below eq. 8)."""
    return 0.75 * np.pi + 0.5 * np.arctan(mu)


def microstructure(snapshot, max_c=6):
    """Connectivity of one snapshot (seed 004 §4.1, fig. 7).

    Returns
    -------
    dict
        ``P0`` … ``P{max_c}`` (fraction of free grains with exactly c contacts;
        rattlers = grains without contact, as in figs. 6–7; c > max_c counted in
        the last), ``z`` = Σ c P_c and ``z_star`` = z/(1 − P₀).
    """
    from ..micro import coordination

    net = coordination(snapshot, rule="no_contact")
    P = np.zeros(max_c + 1)
    P[:min(len(net.P), max_c + 1)] = net.P[:max_c + 1]
    P[max_c] += net.P[max_c + 1:].sum()
    return dict({f"P{c}": P[c] for c in range(max_c + 1)}, z=net.z, z_star=net.z_star)


def anisotropies(snapshots):
    """Fabric and force anisotropies of the grain–grain contacts pooled over ``snapshots`` (seed 004 §4.2).

    Returns
    -------
    dict
        ``a_c``, ``theta_c``, ``a_n``, ``theta_n`` (eq. 12 by the tensor method,
        :func:`micromacro.micro.anisotropy_tensor`; angles in rad) and
        ``mu_harmonic`` = ½(a_c |sin 2θ_c| + a_n |sin 2θ_n|) (eq. 15).
    """
    from ..micro import anisotropy_tensor, friction_estimates, select_contacts

    contacts = [select_contacts(s) for s in snapshots]
    a = anisotropy_tensor(np.concatenate([c.normal for c in contacts]), np.concatenate([c.force for c in contacts]))
    return {"a_c": a.a_c, "theta_c": a.theta_c, "a_n": a.a_n, "theta_n": a.theta_n,
            "mu_harmonic": friction_estimates(a)["mu_harmonic"]}


def bulk_band(snapshot, wall_thickness, d):
    """y range (m) of the bulk: from wall_thickness/2 + 2 d above the bottom wall's mean height to as far
    below the top wall's (the wall grains reach ≈ t_w/2 + D_max/2 beyond their mean height)."""
    y = snapshot.x[:, 1]
    margin = wall_thickness / 2 + 2 * d
    return y[snapshot.group == packing.BOTTOM].mean() + margin, y[snapshot.group == packing.TOP].mean() - margin


def bulk_only(snapshot, band):
    """``snapshot`` with its free grains outside ``band`` (y range, m) relabelled as wall grains.

    Statistics of free grains (coordination) then cover the bulk only, their contacts
    with the relabelled grains counting as wall contacts; fabric statistics, which
    exclude wall contacts, keep the contacts between bulk grains.
    """
    y = snapshot.x[:, 1]
    group = snapshot.group.copy()
    outside = (group < 0) & ((y < band[0]) | (y >= band[1]))
    group[outside & (y < band[0])] = packing.BOTTOM
    group[outside & (y >= band[1])] = packing.TOP
    return Snapshot(**{**snapshot.__dict__, "group": group})


def steady_state(snapshots, profile, scene, n_blocks):
    """Steady-state rheology and microstructure of one run (seed 004 §3–4).

    Every snapshot of the steady window is coarse-grained over the bulk slab
    (:func:`bulk_band`, whole width; :func:`micromacro.cg.cell`: particles by
    centre, contact segments by their fraction inside, kinetic stress of the
    fluctuations about the time-averaged ``profile`` velocity, eq. 2 and its
    footnote); means over the window, standard errors from ``n_blocks``
    contiguous blocks (:func:`block_stats`).

    Parameters
    ----------
    snapshots : list of Snapshot
        The window's snapshots.
    profile : micromacro.cg.Fields
        Time-averaged velocity profile of the window (the kinetic stress's reference).
    scene : InertialShear
    n_blocks : int

    Returns
    -------
    dict
        ``gamma_dot`` (1/s, mass-weighted regression of vₓ on y in the bulk) and
        ``I`` = γ̇ d/sqrt(σ_yy/ρ) (eq. 1); ``sigma_yy`` (Pa), ``mu`` = |σ_xy|/σ_yy
        (eq. 3), ``sin_phi_star`` = q/p (eq. 4), ``delta`` (eq. 5), ``theta_1``
        (major principal direction, rad), ``theta_1_eq7`` (eq. 7 from μ and Δ),
        ``theta_1_mc`` (Mohr–Coulomb); ``nu`` (bulk solid fraction); each with
        ``*_err``; the means of :func:`microstructure` over the bulk of the
        snapshots (:func:`bulk_only`) and :func:`anisotropies` of their contacts
        pooled over the window, with block errors.
    """
    from .. import cg
    from ..micro import stress_analysis

    cells, micro, bulk = [], [], []
    for snap in snapshots:
        band = bulk_band(snap, scene.wall_thickness, scene.d)
        lo, hi = np.array([snap.box_lo[0], band[0]]), np.array([snap.box_hi[0], band[1]])
        f = cg.cell(snap, lo=lo, hi=hi, v_ref=cg.sample(profile, "velocity", snap.x))
        cells.append(np.concatenate([f.data["stress"].ravel(), [f.data["volume_fraction"],
                                                                  f.data["velocity_gradient"][0, 1]]]))
        bulk.append(bulk_only(snap, band))
        micro.append(microstructure(bulk[-1]))

    def rheology(c):
        sigma = c[:4].reshape(2, 2)
        a = stress_analysis(sigma)
        mu, delta = float(a.mu), float(a.delta)
        return np.array([c[5], c[5] * scene.d / np.sqrt(sigma[1, 1] / scene.density), sigma[1, 1], mu,
                         float(a.sin_phi_star), delta, float(a.theta_sigma), theta1_eq7(mu, delta),
                         theta1_mohr_coulomb(mu), c[4]])

    names = ("gamma_dot", "I", "sigma_yy", "mu", "sin_phi_star", "delta", "theta_1", "theta_1_eq7", "theta_1_mc", "nu")
    value, err = block_stats(cells, rheology, n_blocks)
    row = {}
    for k, name in enumerate(names):
        row[name], row[name + "_err"] = float(value[k]), float(err[k])
    keys = list(micro[0])
    value, err = block_stats([[m[k] for k in keys] for m in micro], lambda v: v, n_blocks)
    for k, name in enumerate(keys):
        row[name], row[name + "_err"] = float(value[k]), float(err[k])
    blocks = [anisotropies(b) for b in np.array_split(np.array(bulk, dtype=object), min(n_blocks, len(bulk)))]
    for name, value in anisotropies(bulk).items():
        spread = np.std([b[name] for b in blocks], ddof=1) / np.sqrt(len(blocks)) if len(blocks) > 1 else np.nan
        row[name], row[name + "_err"] = float(value), float(spread)
    return row


def probe_summary(series, snapshots, scene, steady_from, n_blocks):
    """Steady μ, ν, z* of a stability probe from its series and snapshots.

    ``mu`` = ⟨σ_xy⟩/⟨σ_yy⟩ at the top wall over the steady window
    (t ≥ ``steady_from`` · t_end); ``nu``: solid fraction between the walls
    (:func:`micromacro.packing.solid_fraction`) and ``z_star`` (:func:`microstructure`)
    of the bulk grains (:func:`bulk_band`, as in :func:`steady_state`) of the
    window's snapshots; standard errors from ``n_blocks`` blocks (:func:`block_stats`).
    """
    t = np.asarray(series["t"])
    window = t >= steady_from * t[-1]
    stress = np.column_stack([np.asarray(series["sigma_xy"])[window], np.asarray(series["sigma_yy"])[window]])
    mu, mu_err = block_stats(stress, lambda m: m[0] / m[1], n_blocks)
    snaps = [s for s in snapshots if s.t >= steady_from * t[-1]]
    bulk = [bulk_only(s, bulk_band(s, scene.wall_thickness, scene.d)) for s in snaps]
    state = [[packing.solid_fraction(s), microstructure(b)["z_star"]] for s, b in zip(snaps, bulk)]
    (nu, z), (nu_err, z_err) = block_stats(state, lambda v: v, n_blocks)
    return {"mu": float(mu), "mu_err": float(mu_err), "nu": float(nu), "nu_err": float(nu_err), "z_star": float(z),
            "z_star_err": float(z_err)}


#: Table 1 of seed 004 for disks (I; φ, φ*, θ₁ by eq. 7 and Mohr–Coulomb's θ₁ in degrees; Δ).
PAPER_TABLE1 = [{"I": 6.2e-6, "phi": 5.7, "phi_star": 5.7, "delta": 0.02, "theta_1_eq7": 140.7, "theta_1_mc": 137.9},
                {"I": 0.19, "phi": 17.1, "phi_star": 17.7, "delta": 0.095, "theta_1_eq7": 143.3, "theta_1_mc": 143.9}]


def nearest_row(table, inertial_number):
    """The row of ``table`` (:func:`steady_state` rows) whose measured I is nearest ``inertial_number`` in log I."""
    return table.iloc[int(np.argmin(np.abs(np.log(table["I"].to_numpy() / inertial_number))))]


def table1(table):
    """Seed 004 table 1 at the measured I nearest each of the paper's two (:func:`nearest_row`), beside the paper's.

    Angles in degrees: φ = atan μ (eq. 3), φ* = asin(q/p) (eq. 4), θ₁ measured
    (major principal direction of the bulk stress), by eq. 7 and by
    Mohr–Coulomb (3π/4 + φ/2); Δ (eq. 5).
    """
    import pandas as pd

    rows = []
    for paper in PAPER_TABLE1:
        r = nearest_row(table, paper["I"])
        rows.append({"source": "measured", "I": r["I"], "phi": np.degrees(np.arctan(r["mu"])),
                     "phi_err": np.degrees(r["mu_err"] / (1 + r["mu"] ** 2)),
                     "phi_star": np.degrees(np.arcsin(r["sin_phi_star"])), "delta": r["delta"],
                     "delta_err": r["delta_err"], "theta_1": np.degrees(r["theta_1"]),
                     "theta_1_eq7": np.degrees(r["theta_1_eq7"]), "theta_1_mc": np.degrees(r["theta_1_mc"])})
        rows.append({"source": "seed 004", **paper})
    return pd.DataFrame(rows)


def _fit_value(report, name):
    p = report["params"][name]
    return p["value"], p["stderr"] if p["stderr"] is not None else np.nan


def compare_with_paper(table, fits, rcp, probes, reference, rigid=()):
    """Rows of ``s2_vs_paper.csv`` (:func:`micromacro.analysis.comparison_table`) for every number seed 004
    reports for disks, each decided by :func:`micromacro.analysis.verdict` (uncertainty: one standard error;
    NaN when not estimable, which cannot agree; a number from an unreliable fit is ``unreliable``, and the
    reason is named in the quantity).

    Bounds: the issue's (μ₀ ± 0.01, ν₀ ± 0.005, α ± 0.1, z* ± 0.1), else
    stated per row. Quantities the paper gives at one I are compared at the
    measured I nearest it in log I (:func:`nearest_row`; named in the quantity),
    the isostatic z* at the lowest I reached.
    ``reference``: the study's ``kappa``, ``n_c`` and ``restitution``, whose
    probe the other probes are compared with (:func:`_probe_rows`); ``rigid``:
    the ``inertial_shear_rigid`` records (the lowest continued run repeated at a
    stiffer κ, each with its own reference), compared the same way.
    """
    t = table.sort_values("I")
    low, high = t.iloc[0], nearest_row(t, 0.19)
    rcp_e = rcp["nu_p_err"] if rcp["nu_p_err"] is not None else np.nan
    nu0, nu0_e = _fit_value(fits["nu"], "nu0")

    def fitted(label, law, name, paper, bound, scale=1.0):
        value, err = _fit_value(fits[law], name)
        return comparison_row(label + unreliable_note(fits[law]), paper, scale * value, scale * err, bound,
                              unreliable=not fits[law]["reliable"])

    harmonic = np.abs(t["mu"] - t["mu_harmonic"]) / t["mu"]
    worst = harmonic.idxmax()
    rows = [
        fitted("mu0 (eq. 10 fit)", "mu", "mu0", 0.100, 0.01),
        fitted("alpha (eq. 10 fit)", "mu", "alpha", 0.52, 0.1),
        fitted("a (eq. 10 fit)", "mu", "a", 0.54, 0.15),
        fitted("sin phi*_0 (eq. 10 law fitted to sin phi*)", "sin_phi_star", "mu0", 0.099, 0.01),
        fitted("nu0 (eq. 11 fit)", "nu", "nu0", 0.8425, 0.005),
        fitted("b (eq. 11 fit)", "nu", "b", 0.19, 0.05),
        fitted("beta (eq. 11 fit)", "nu", "beta", 0.71, 0.15),
        comparison_row("nu_RCP (isotropic frictionless compression at sigma_yy)", 0.8425, rcp["nu_p"], rcp_e, 0.005),
        comparison_row("nu0 - nu_RCP (no dilatancy)", 0.0, nu0 - rcp["nu_p"], np.hypot(nu0_e, rcp_e), 0.005),
        _isostatic_row(low, rigid),
        fitted("z*_0 (eq. 11 form fitted to z*/4, times 4)", "z_star", "nu0", 4.0, 0.1, scale=4.0),
        comparison_row(f"Delta at I = {high['I']:.3g} (paper: I = 0.19)", 0.095, high["delta"], high["delta_err"], 0.03),
        comparison_row(f"phi = atan mu at I = {high['I']:.3g} (deg; paper: I = 0.19)", 17.1,
                       np.degrees(np.arctan(high["mu"])), np.degrees(high["mu_err"] / (1 + high["mu"] ** 2)), 1.5),
        comparison_row(f"theta_1 at I = {high['I']:.3g} (deg; paper: eq. 7 at I = 0.19)", 143.3,
                       np.degrees(high["theta_1"]), np.degrees(high["theta_1_err"]), 3.0),
        comparison_row(f"theta_c at I = {high['I']:.3g} (deg; paper: large I)", 145.2, np.degrees(high["theta_c"]),
                       np.degrees(high["theta_c_err"]), 5.0),
        comparison_row(f"theta_c at I = {low['I']:.3g} (deg; paper: small I)", 136.0, np.degrees(low["theta_c"]),
                       np.degrees(low["theta_c_err"]), 5.0),
        comparison_row(f"|mu - mu_harmonic|/mu, worst I = {t.loc[worst, 'I']:.3g} (eq. 15 holds)", 0.0,
                       harmonic[worst], np.hypot(t.loc[worst, "mu_err"], t.loc[worst, "mu_harmonic_err"])
                       / t.loc[worst, "mu"], 0.15),
    ]
    rows += _probe_rows(probes, reference)
    for r in rigid:
        common = {"status": "ok", "n_c": reference["n_c"], "restitution": reference["restitution"],
                  "inertial_number": r["inertial_number"]}
        rows += _probe_rows([{**r["reference"], **common}, {**r, **common}], reference)
    return comparison_table(rows)


def _isostatic_row(lowest, rigid):
    """z* at the lowest I against the isostatic 4 of rigid grains: from the stiffest rigid-limit repeat of
    that run when there is one (z* of soft grains counts contacts that rigid ones would not close), else
    from the run at the study's κ, which the quantity then says is not the rigid limit."""
    if not rigid:
        return comparison_row(f"z* at the lowest I = {lowest['I']:.3g}, study's kappa (no rigid-limit repeat; "
                              "isostatic)", 4.0, lowest["z_star"], lowest["z_star_err"], 0.1)
    stiff = max(rigid, key=lambda r: r["kappa"])
    return comparison_row(f"z* at the lowest I = {lowest['I']:.3g}, rigid limit (kappa = {stiff['kappa']:g} "
                          "repeat; isostatic)", 4.0, stiff["z_star"], stiff["z_star_err"], 0.1)


def _probe_rows(probes, reference):
    """Rigid-limit, time-step and restitution checks: differences between a probe and the reference probe
    (the study's κ, n_c, e) that the paper's model (rigid grains, e = 0, exact dynamics) says vanish, for the
    probes that vary one of them towards that model (stiffer κ, smaller dt) or e at either side. Each difference
    is held to the precision the issue asks of that quantity (μ₀ ± 0.01, ν₀ ± 0.005, z* ± 0.1)."""
    ok = [p for p in probes if p["status"] == "ok"]
    keys = ("kappa", "n_c", "restitution")
    ref = next((p for p in ok if all(p[k] == reference[k] for k in keys)), None)
    if ref is None:
        return []
    rows = []
    for p in ok:
        varied = [k for k in keys if p[k] != ref[k]]
        if len(varied) != 1 or (varied[0] in ("kappa", "n_c") and p[varied[0]] < ref[varied[0]]):
            continue
        key = varied[0]
        for name, bound in (("mu", 0.01), ("nu", 0.005), ("z_star", 0.1)):  # the bounds on mu0, nu0, z*
            rows.append(comparison_row(
                f"{name}({key} = {p[key]:g}) - {name}({key} = {ref[key]:g}) at I = {p['inertial_number']:g}",
                0.0, p[name] - ref[name], np.hypot(p[name + "_err"], ref[name + "_err"]), bound))
    return rows


def polar_histograms(snapshots, n_bins=36):
    """Contact-direction density P(θ) (1/rad, over the full circle) and mean normal force f_n(θ) (N/m) on
    [0, π), pooled over the grain–grain contacts of ``snapshots`` (:func:`micromacro.micro.anisotropy_histogram`).

    Returns
    -------
    theta, density, f_n : ndarray [n_bins]
        Bin centres (rad), P(θ), f_n(θ) (NaN in empty bins).
    """
    from ..micro import anisotropy_histogram, select_contacts

    contacts = [select_contacts(s) for s in snapshots]
    normals = np.concatenate([c.normal for c in contacts])
    forces = np.concatenate([c.force for c in contacts])
    hist = anisotropy_histogram(normals, forces, n_bins=n_bins).histograms
    return hist["theta"], hist["P"], hist["f_n"]
