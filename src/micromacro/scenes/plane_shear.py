"""Scene S1: 2D plane shear of frictional disks between rough plates (seed 002).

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

from .. import packing
from ..analysis import comparison_row
from ..dem import ContactModel
from ..cg.average import block_stats
from ..fits.report import unreliable_note
from ..packing import BOTTOM, TOP
PAPER_HEIGHT = 96.0  # H/d of seed 002's cell, the reference of the velocity scaling
#: Seed 002's fastest plate (m/s): its anisotropy range and table-2 curve hold for V_s ≤ 2.5 (I ≤ 0.17);
#: faster runs here only widen the I range that the μ(I) fits see.
PAPER_MAX_VELOCITY = 2.5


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


def steady_rheology(fields, bulk, snapshots, series, t_from, scene, n_blocks=5):
    """Steady-state friction definitions and state variables of one run (seed 002 §3.2–3.4).

    Parameters
    ----------
    fields : micromacro.cg.Fields
        Time-averaged profile of the steady window (the kinetic stress's reference velocity).
    bulk : bool [g]
        Profile points of the bulk (:func:`bulk_mask`): the slab they span is the bulk region.
    snapshots : list of Snapshot
        The window's snapshots.
    series : dict of arrays
        The run's series (plate stresses).
    t_from : float
        Start of the steady window (s).
    n_blocks : int
        Contiguous blocks of the window for the standard errors (:func:`block_stats`).

    Returns
    -------
    dict
        ``I`` = γ̇ d/sqrt(σ_yy/ρ) and ``mu_e`` = |σ_xy|/σ_yy of the bulk slab (each snapshot
        coarse-grained over it, :func:`micromacro.cg.cell`: stress incl. its kinetic part with δV
        relative to the mean profile, seed 002 eq. 10; γ̇ the mass-weighted slope of Vₓ(y));
        ``mu_prime`` = ⟨σ_t⟩/⟨σ_n⟩ at the top plate (eq. 11); the equivalent shear rate
        ``exx_rate`` (ε̇ᵉₓₓ, eq. 9); ``a_c``, ``a_n``, ``a_t`` (tensor method) and ``mu_star`` =
        ½(a_c + a_n + a_t) (eq. 6); bulk solid fraction ``phi``; contacts per grain ``Z``, strong
        and weak contact numbers ``N_s``, ``N_w``, the strong number ratio ``R_s`` and force-bearing
        ratio ``B_s``. Each is the mean over the window, with its block standard error ``*_err``
        (a ratio such as μ_e is taken of block means, so its error is that of the estimator).
    """
    from .. import cg
    from ..micro import anisotropy_tensor, coordination, strong_weak

    y = fields.grid["y"][bulk]
    cells = []
    for snap in snapshots:
        lo, hi = np.array([snap.box_lo[0], y.min()]), np.array([snap.box_hi[0], y.max()])
        f = cg.cell(snap, lo=lo, hi=hi, v_ref=cg.sample(fields, "velocity", snap.x))
        cells.append([abs(f.data["stress"][0, 1]), f.data["stress"][1, 1], abs(f.data["velocity_gradient"][0, 1])])

    def bulk_rheology(c):
        return np.array([c[0] / c[1], c[2] * scene.d / np.sqrt(c[1] / scene.density)])

    (mu_e, inertial), (mu_e_err, inertial_err) = block_stats(cells, bulk_rheology, n_blocks)
    row = {"I": inertial, "I_err": inertial_err, "mu_e": mu_e, "mu_e_err": mu_e_err}
    steady = series["t"] >= t_from
    sn, st = series["sigma_n"][steady], series["sigma_t"][steady]
    row["mu_prime"], row["mu_prime_err"] = block_stats(np.column_stack([st, sn]), lambda m: m[0] / m[1], n_blocks)
    row["exx_rate"], row["exx_rate_err"] = block_stats(series["exx_rate"][steady], lambda m: m, n_blocks)
    aniso = [anisotropy_tensor(s) for s in snapshots]
    networks = [strong_weak(s) for s in snapshots]
    per_snapshot = {"a_c": [a.a_c for a in aniso], "a_n": [a.a_n for a in aniso], "a_t": [a.a_t for a in aniso],
                    "mu_star": [0.5 * (a.a_c + a.a_n + a.a_t) for a in aniso],
                    "Z": [coordination(s).Z for s in snapshots], "N_s": [n.N_s for n in networks],
                    "N_w": [n.N_w for n in networks], "R_s": [n.R_s for n in networks],
                    "B_s": [n.B_s for n in networks]}
    for name, values in per_snapshot.items():
        row[name], row[name + "_err"] = block_stats(np.asarray(values, dtype=float), lambda m: m, n_blocks)
    row["phi"] = fields.data["volume_fraction"][bulk].mean()
    return {k: float(v) for k, v in row.items()}


def _block_error(values, n_blocks=5):
    """Standard error of the mean of a correlated series from ``n_blocks`` contiguous block means."""
    return float(block_stats(values, lambda mean: mean, n_blocks)[1])


# --------------------------------------------------------------------- transient (seed 002 §3–5)
#: Flowing-layer threshold: a layer flows when its mean V_x exceeds this fraction of V (seed 002 §3.1).
FLOW_THRESHOLD = 0.01
#: Steady (S) stage: the fitted ε̇ᵉₓₓ rise is within this fraction of its plateau.
STEADY_TOLERANCE = 0.05
#: Bound on the stage times scaled to the paper's H = 96 d by (96 d/H)² (relative): the diffusive scaling
#: ignores the rough plates' boundary layers (≈ 1.5 d each), which make the gap that momentum crosses
#: uncertain by ±15 % at H = 20 d, the time by ±30 % (docs/s1.md).
STAGE_TIME_BOUND = 0.3

#: Per-snapshot scalars of :func:`transient_state`, with units.
TRANSIENT_SCALARS = {
    "t": "s", "exx_rate": "1", "gap": "m", "dh_f": "1", "sigma_xx": "Pa", "sigma_yy": "Pa", "sigma_xy": "Pa",
    "mu_e": "1", "phi": "1", "Z": "1", "N_c": "1", "N_s": "1", "N_w": "1", "R_s": "1", "B_s": "1",
    "a_c": "1", "a_n": "1", "a_t": "1", "theta_c": "rad", "theta_n": "rad", "theta_t": "rad", "mu_star": "1",
}


def layer_edges(snapshot, d):
    """Edges (m) of layers one d thick between the plates' centre lines + d/2 (the free grains' room)."""
    lo = snapshot.x[snapshot.group == BOTTOM, 1].mean() + d / 2
    hi = snapshot.x[snapshot.group == TOP, 1].mean() - d / 2
    n = max(1, int(round((hi - lo) / d)))
    return np.linspace(lo, hi, n + 1)


def layer_means(snapshot, edges, values):
    """Mean of ``values`` [n] over the free grains of each layer (NaN where a layer is empty)."""
    free = snapshot.group < 0
    k = np.digitize(snapshot.x[free, 1], edges) - 1
    inside = (k >= 0) & (k < len(edges) - 1)
    count = np.bincount(k[inside], minlength=len(edges) - 1)
    total = np.bincount(k[inside], weights=values[free][inside], minlength=len(edges) - 1)
    return np.where(count > 0, total / np.maximum(count, 1), np.nan)


def flowing_fraction(layer_vx, plate_velocity, threshold=FLOW_THRESHOLD):
    """DH_F = H_F/H: the fraction of layers whose mean V_x exceeds ``threshold`` · V (seed 002 §3.1).

    Layers are of equal thickness, so the fraction of flowing layers is the flowing height
    over the height; empty layers count as not flowing.
    """
    return float(np.mean(np.nan_to_num(layer_vx, nan=0.0) > threshold * plate_velocity))


def layer_drift(previous, snapshot, edges, length):
    """Layer-mean Vₓ (m/s) over the interval since ``previous``: the mean x-displacement of the free grains
    of each layer of ``edges`` (layers by their height in ``previous``; minimum image across the periodic
    width ``length``, m) divided by the interval. Unlike the instantaneous velocities, it does not count the
    grains' vibrations as flow, which at a scaled plate velocity are as large as the 1 % threshold."""
    dx = snapshot.x[:, 0] - previous.x[:, 0]
    dx -= length * np.round(dx / length)
    return layer_means(previous, edges, dx / (snapshot.t - previous.t))


def detect_stages(t, dh_f, exx_rate, tolerance=STEADY_TOLERANCE):
    """Stage boundaries of the transient, each from its own criterion (seed 002 §3.1).

    - end of transmission (T → A): the first time the flowing region spans the cell, DH_F = 1;
    - start of stabilisation (S): ε̇ᵉₓₓ(t) over the whole record is fitted (least squares) with
      ε̇_∞ [1 − exp(−(t/τ)^β)]; S starts when the fitted curve comes within ``tolerance`` of ε̇_∞:
      t_S = τ (ln 1/tolerance)^(1/β). Fitting, rather than thresholding the noisy record, keeps
      the fluctuations of a small cell from moving t_S; its standard error ``t_S_err`` follows
      from the fit's covariance. Neither time is built from the other, so the order T < S is a
      finding, not a construction.

    Returns
    -------
    dict
        ``t_T``, ``t_S``, ``t_S_err`` (s; NaN when not reached within the record), ``plateau``
        (fitted ε̇_∞), ``tau`` (s), ``beta``, ``ordered`` (0 < t_T < t_S, both reached).
    """
    from scipy.optimize import curve_fit

    t, dh_f, exx_rate = (np.asarray(a, dtype=float) for a in (t, dh_f, exx_rate))
    full = np.nonzero(dh_f >= 1.0)[0]
    t_T = float(t[full[0]]) if full.size else np.nan
    out = {"t_T": t_T, "t_S": np.nan, "t_S_err": np.nan, "plateau": np.nan, "tau": np.nan, "beta": np.nan,
           "ordered": False}
    if t.size < 6:
        return out

    def rise(x, e_inf, tau, beta):
        return e_inf * (1.0 - np.exp(-((x / tau) ** beta)))

    late = exx_rate[-max(1, t.size // 4):].mean()
    half = t[np.argmax(exx_rate >= 0.5 * late)] if np.any(exx_rate >= 0.5 * late) else t[-1] / 2
    guess = (max(late, 1e-6), max(half / np.log(2.0), 1e-9 * t[-1] + 1e-300), 1.0)
    try:
        popt, cov = curve_fit(rise, t, exx_rate, p0=guess,
                              bounds=([0.0, 1e-9 * t[-1] + 1e-300, 0.2], [np.inf, np.inf, 5.0]))
    except RuntimeError:
        return out
    e_inf, tau, beta = (float(v) for v in popt)
    log_tol = np.log(1.0 / tolerance)
    t_S = tau * log_tol ** (1.0 / beta)
    grad = np.array([0.0, t_S / tau, -t_S * np.log(log_tol) / beta**2])  # d t_S / d (e_inf, tau, beta)
    t_S_err = float(np.sqrt(grad @ cov @ grad)) if np.all(np.isfinite(cov)) else np.nan
    if t_S > t[-1]:
        t_S, t_S_err = np.nan, np.nan
    return {"t_T": t_T, "t_S": float(t_S), "t_S_err": t_S_err, "plateau": e_inf, "tau": tau, "beta": beta,
            "ordered": bool(np.isfinite(t_T) and np.isfinite(t_S) and 0 < t_T < t_S)}


def transient_state(snapshot, previous, scene, plate_velocity, grid, edges, opts):
    """Scalars and profiles of one snapshot of the transient (seed 002 eqs. 2–7, figs. 2–8).

    Parameters
    ----------
    snapshot : Snapshot
    previous : Snapshot or None
        The snapshot before (None for the first): layer velocities are means over the interval
        between the two (:func:`layer_drift`), the first snapshot's the instantaneous ones.
    scene : PlaneShear
    plate_velocity : float
        V of this cell (m/s).
    grid : ndarray [g]
        Profile points (m), :func:`profile_grid`.
    edges : ndarray [layers + 1]
        Layer edges (m), :func:`layer_edges`.
    opts : dict
        The ``coarse_grain`` config (kernel, width in d).

    Returns
    -------
    scalars : dict
        :data:`TRANSIENT_SCALARS`: ε̇ᵉₓₓ = (2/N_p) Σ Vₓ/V (eq. 2); H_t; DH_F; bulk stress
        (contact + kinetic with δV relative to the local mean, eq. 3; σ_xy signed positive
        when it resists the top plate's motion along +x, like σ_t) and μ_e = σ_xy/σ_yy,
        bulk φ; Z (contacts per free grain, wall contacts included), N_c, N_s (f ≥ ⟨f⟩), N_w,
        R_s = N_s/N_c, B_s = Σ_s f/Σ f (grain–grain contacts); a_c, a_n, a_t and their
        directions (eq. 5, tensor method), μ* = ½(a_c + a_n + a_t) (eq. 6).
    profiles : dict of ndarray [g]
        ``vx``, ``vy`` (m/s), ``P`` = σ_yy(y) (Pa), ``gdot`` = ∂Vₓ/∂y (1/s) and the local
        I(y) = |∂Vₓ/∂y| d / sqrt(P(y)/ρ) (eq. 7).
    layers : ndarray [layers]
        Layer-mean Vₓ (m/s) in the layers of ``edges`` over the interval since ``previous``; DH_F
        counts the layers where it exceeds 1 % of V.
    """
    from .. import cg
    from ..micro import anisotropy_tensor, coordination, strong_weak

    d = scene.d
    free = snapshot.group < 0
    fields = cg.profile(snapshot, grid, axis=1, kernel=opts["kernel"], width=opts["width"] * d)
    bulk = bulk_mask(grid, [snapshot], 3 * opts["width"] * d + d)
    sigma = fields.data["stress"]
    sig_bulk = sigma[bulk].mean(axis=0)
    vel = fields.data["velocity"]
    gdot = fields.data["velocity_gradient"][:, 0, 1]
    pressure = sigma[:, 1, 1]
    inertial = np.abs(gdot) * d / np.sqrt(np.maximum(pressure, 1e-12 * scene.pressure) / scene.density)
    if previous is None:
        layers = layer_means(snapshot, edges, snapshot.v[:, 0])
    else:
        layers = layer_drift(previous, snapshot, edges, snapshot.box_hi[0] - snapshot.box_lo[0])
    net, aniso = strong_weak(snapshot), anisotropy_tensor(snapshot)
    scalars = {
        "t": snapshot.t, "exx_rate": 2 * snapshot.v[free, 0].mean() / plate_velocity, "gap": plate_gap(snapshot),
        "dh_f": flowing_fraction(layers, plate_velocity),
        "sigma_xx": sig_bulk[0, 0], "sigma_yy": sig_bulk[1, 1], "sigma_xy": -sig_bulk[0, 1],
        "mu_e": -sig_bulk[0, 1] / sig_bulk[1, 1], "phi": fields.data["volume_fraction"][bulk].mean(),
        "Z": coordination(snapshot).Z, "N_c": net.N_c, "N_s": net.N_s, "N_w": net.N_w, "R_s": net.R_s,
        "B_s": net.B_s, "a_c": aniso.a_c, "a_n": aniso.a_n, "a_t": aniso.a_t, "theta_c": aniso.theta_c,
        "theta_n": aniso.theta_n, "theta_t": aniso.theta_t, "mu_star": 0.5 * (aniso.a_c + aniso.a_n + aniso.a_t),
    }
    profiles = {"vx": vel[:, 0], "vy": vel[:, 1], "P": pressure, "gdot": gdot, "I": inertial}
    return scalars, profiles, layers


def plate_friction(series, times):
    """Top-plate σ_n, σ_t (Pa) and μ′ = σ_t/σ_n (eq. 4) averaged over the series samples
    between consecutive ``times`` (the first interval ends at ``times[0]``, so it holds one sample)."""
    t = series["t"]
    idx = np.searchsorted(t, times, side="right")
    lo = np.concatenate([[max(idx[0] - 1, 0)], idx[:-1]])
    hi = np.maximum(idx, lo + 1)
    sn = np.array([series["sigma_n"][a:b].mean() for a, b in zip(lo, hi)])
    st = np.array([series["sigma_t"][a:b].mean() for a, b in zip(lo, hi)])
    return {"sigma_n": sn, "sigma_t": st, "mu_prime": st / sn}


def moments(t, stages):
    """The moments of the polar plots and network pictures (paper: initial, inside T, end of T,
    inside A, start of S, end), from the detected stages; each mapped to the nearest snapshot time."""
    t = np.asarray(t)
    t_T = stages["t_T"] if np.isfinite(stages["t_T"]) else 0.25 * t[-1]
    t_S = stages["t_S"] if np.isfinite(stages["t_S"]) else 0.75 * t[-1]
    wanted = [t[0], 0.5 * t_T, t_T, 0.5 * (t_T + t_S), t_S, t[-1]]
    return sorted({int(np.argmin(np.abs(t - w))) for w in wanted})


def polar_distributions(snapshots, k, half_window=2, n_bins=18):
    """P(θ), f_n(θ), f_t(θ) (seed 002 eq. 5) around snapshot ``k``: the grain–grain contacts of
    snapshots k − ``half_window`` … k + ``half_window`` pooled into ``n_bins`` angular bins over
    [0, π) (:func:`micromacro.micro.anisotropy_histogram`); keys ``theta`` (rad), ``P`` (1/rad),
    ``f_n``, ``f_t`` (N/m, per unit thickness) and ``fit`` = (a_c, θ_c, a_n, θ_n, a_t, θ_t, f̄)."""
    from ..micro import anisotropy_histogram, select_contacts

    window = snapshots[max(0, k - half_window): k + half_window + 1]
    pooled = [select_contacts(s) for s in window]
    normals = np.concatenate([c.normal for c in pooled])
    forces = np.concatenate([c.force for c in pooled])
    a = anisotropy_histogram(normals, forces, n_bins=n_bins)
    out = {key: a.histograms[key] for key in ("theta", "P", "f_n", "f_t")}
    out["fit"] = np.array([a.a_c, a.theta_c, a.a_n, a.theta_n, a.a_t, a.theta_t, a.f_mean])
    return out


# --------------------------------------------------------------------- comparison with the paper
#: Seed 002's table 2: (μ_s, μ_g, I₀) of μ = μ_s + (μ_g − μ_s)/(I₀/I + 1) (eq. 8).
PAPER_TABLE2 = {"mu_prime": (0.2505, 0.7444, 0.3414), "mu_star": (0.2598, 0.7698, 0.3595),
                "mu_e": (0.2629, 0.7777, 0.3373)}


def steady_mean(series, key, t_from):
    """Mean of a transient series over t ≥ ``t_from`` and its block standard error."""
    values = np.asarray(series[key], dtype=float)[series["t"] >= t_from]
    return float(values.mean()), float(_block_error(values))


def compare_with_paper(transient, stages, steady, fits, height_d, t_from):
    """Every number of REFERENCE §S1 beside its measurement (rows of ``s1_vs_paper.csv``).

    Parameters
    ----------
    transient : dict of arrays
        Series of the V_s = 0.5 m/s transient (:func:`transient_state`, :func:`plate_friction`).
    stages : dict
        :func:`detect_stages` of that run.
    steady : pandas.DataFrame
        The steady table of every velocity (``plane_shear_rheology``).
    fits : dict
        μ(I) fit reports by friction name.
    height_d : float
        H/d of the cell: the stage times are also given scaled to the paper's H = 96 d by
        (96 d/H)², the diffusive scaling of the momentum transfer (t ∝ H²/(γ̇ d²)).
    t_from : float
        Start of the steady window of the transient run (s).

    Returns
    -------
    list of dict
        :func:`micromacro.analysis.comparison_row` rows (``quantity, paper, measured, uncertainty,
        bound, ok, verdict``). Bounds: the issue's (ε̇ᵉₓₓ ± 0.05, anisotropies ± 0.05, Z and μ_e(I)
        ± 10 %), elsewhere an indicative one named in the quantity; not judged where the paper
        gives no number to bound (stage times).
    """
    s = transient
    m = lambda key: steady_mean(s, key, t_from)  # noqa: E731
    scale = (PAPER_HEIGHT / height_d) ** 2
    rows = [comparison_row("exx_rate steady", 1.0, *m("exx_rate"), bound=0.05)]
    rows += [comparison_row(f"exx_rate steady at V_s = {r['V_s']:g} (run series)", 1.0, r["exx_rate"], r["exx_rate_err"], bound=0.05)
             for _, r in steady.iterrows()]
    mean_exx = steady["exx_rate"].mean()
    rows.append(comparison_row("exx_rate steady, mean over the V_s", 1.0, mean_exx,
                     np.sqrt(np.sum(steady["exx_rate_err"] ** 2)) / len(steady), bound=0.05))
    t_S_err = stages.get("t_S_err", np.nan)
    rows += [comparison_row("t_T (s), T ends at DH_F = 1", 6.5, stages["t_T"]),
             comparison_row("t_T x (96 d/H)^2 (s; one run, scatter not estimated)", 6.5, stages["t_T"] * scale,
                            bound=STAGE_TIME_BOUND, relative=True),
             comparison_row("t_S (s), S starts", 27.0, stages["t_S"], t_S_err),
             comparison_row("t_S x (96 d/H)^2 (s)", 27.0, stages["t_S"] * scale, t_S_err * scale,
                            bound=STAGE_TIME_BOUND, relative=True),
             comparison_row("stages ordered T < A < S (1 = yes; each from its own criterion)", 1.0,
                            float(stages["ordered"]), 0.0, bound=0.0)]
    eps, eps_err = m("eps_yy")
    rows.append(comparison_row("eps_yy steady (indicative bound 50 %)", 0.05, eps, eps_err, bound=0.5, relative=True))
    rows.append(comparison_row("Z initial (indicative 10 %)", 3.6, s["Z"][0], bound=0.1, relative=True))
    rows.append(comparison_row("Z steady", 2.3, *m("Z"), bound=0.1, relative=True))
    rows.append(comparison_row("R_c^s (indicative 0.03)", 0.37, *m("R_s"), bound=0.03))
    rows.append(comparison_row("B_f^s initial (indicative 0.03)", 0.68, s["B_s"][0], bound=0.03))
    rows.append(comparison_row("B_f^s steady (indicative 0.03)", 0.73, *m("B_s"), bound=0.03))
    for key, paper in (("a_c", 0.0), ("a_n", 0.237), ("a_t", 0.075)):
        rows.append(comparison_row(f"{key} initial", paper, s[key][0], bound=0.05))
    for key, paper in (("a_c", 0.32), ("a_n", 0.24), ("a_t", 0.06)):
        rows.append(comparison_row(f"{key} steady V_s = 0.5", paper, *m(key), bound=0.05))
    paper_range = steady[steady["V_s"] <= PAPER_MAX_VELOCITY].reset_index(drop=True)
    lo, hi = paper_range.iloc[paper_range["I"].idxmin()], paper_range.iloc[paper_range["I"].idxmax()]
    for key, (p_lo, p_hi) in (("a_c", (0.34, 0.47)), ("a_n", (0.23, 0.30)), ("a_t", (0.06, 0.09))):
        rows.append(comparison_row(f"{key} steady at lowest I", p_lo, lo[key], lo[key + "_err"], bound=0.05))
        rows.append(comparison_row(f"{key} steady at highest I", p_hi, hi[key], hi[key + "_err"], bound=0.05))
    transient_part = s["t"] < (stages["t_S"] if np.isfinite(stages["t_S"]) else t_from)
    above = np.mean(s["mu_prime"][transient_part][1:] > s["mu_e"][transient_part][1:])
    rows.append(comparison_row("fraction of T+A snapshots with mu' > mu_e (indicative 0.5)", 1.0, float(above), bound=0.5))
    mp, mp_err = m("mu_prime")
    me, me_err = m("mu_e")
    ms, ms_err = m("mu_star")
    rows.append(comparison_row("mu'/mu_e steady (indicative 10 %)", 1.0, mp / me, np.hypot(mp_err / me, mp * me_err / me**2),
                     bound=0.1, relative=True))
    rows.append(comparison_row("mu*/mu_e steady (indicative 10 %)", 1.0, ms / me, np.hypot(ms_err / me, ms * me_err / me**2),
                     bound=0.1, relative=True))
    slow = steady.iloc[(steady["V_s"] - 0.5).abs().idxmin()]
    rows.append(comparison_row(f"bulk I at V_s = {slow['V_s']:g} (indicative 10 %)", 0.033, slow["I"], slow.get("I_err", np.nan),
                     bound=0.1, relative=True))
    mu_law = lambda i, p: p[0] + (p[1] - p[0]) / (p[2] / i + 1)  # noqa: E731 (seed 002 eq. 8)
    for _, r in paper_range.iterrows():
        rows.append(comparison_row(f"mu_e at I = {r['I']:.4f} (V_s = {r['V_s']:g}) vs table-2 curve", mu_law(r["I"], PAPER_TABLE2["mu_e"]),
                         r["mu_e"], r.get("mu_e_err", np.nan), bound=0.1, relative=True))
    for name, paper in PAPER_TABLE2.items():
        report = fits[name]
        params = report["params"]
        for key, value in zip(("mu_s", "mu_2", "I0"), paper):
            label = {"mu_s": "mu_s", "mu_2": "mu_g", "I0": "I_0"}[key]
            rows.append(comparison_row(f"table 2 {name} {label} (indicative 10 %)" + unreliable_note(report), value,
                                       params[key]["value"], params[key].get("stderr") or np.nan, bound=0.1,
                                       relative=True, unreliable=not report["reliable"]))
    return rows


# --------------------------------------------------------------------- cost against accuracy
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


def cost_summary(series, stages, t_from, height_d):
    """The accuracy side of the cost chart from one run's transient: steady μ_e and a_c (means over
    t ≥ ``t_from`` with block errors), the stage times t_T, t_S (s) and the same scaled to the
    paper's height by (96 d/H)², and the steady ε̇ᵉₓₓ."""
    out = {"height_d": height_d, "t_T": stages["t_T"], "t_S": stages["t_S"],
           "t_T_scaled": stages["t_T"] * (PAPER_HEIGHT / height_d) ** 2,
           "t_S_scaled": stages["t_S"] * (PAPER_HEIGHT / height_d) ** 2}
    for key in ("mu_e", "a_c", "exx_rate"):
        out[key], out[key + "_err"] = steady_mean(series, key, t_from)
    return out
