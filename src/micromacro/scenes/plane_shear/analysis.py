"""Scene S1, its analyses (seed 002 §3–5): the steady rheology of a run, the transient snapshot by
snapshot and its stages, and the accuracy side of the cost chart."""
import numpy as np

from ...analysis.bulk import bulk_mask
from ...analysis.polar import pooled_histogram
from ...analysis.steady import block_mean, steady_mean
from ...cg.average import block_stats
from ...packing import BOTTOM, TOP
from ...papers.seed002 import PAPER_HEIGHT
from .scene import plate_gap


# --------------------------------------------------------------------- steady state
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
    from ... import cg
    from ...micro import anisotropy_tensor, coordination, strong_weak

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
    row["exx_rate"], row["exx_rate_err"] = block_mean(series["exx_rate"][steady], n_blocks)
    aniso = [anisotropy_tensor(s) for s in snapshots]
    networks = [strong_weak(s) for s in snapshots]
    per_snapshot = {"a_c": [a.a_c for a in aniso], "a_n": [a.a_n for a in aniso], "a_t": [a.a_t for a in aniso],
                    "mu_star": [0.5 * (a.a_c + a.a_n + a.a_t) for a in aniso],
                    "Z": [coordination(s).Z for s in snapshots], "N_s": [n.N_s for n in networks],
                    "N_w": [n.N_w for n in networks], "R_s": [n.R_s for n in networks],
                    "B_s": [n.B_s for n in networks]}
    for name, values in per_snapshot.items():
        row[name], row[name + "_err"] = block_mean(np.asarray(values, dtype=float), n_blocks)
    row["phi"] = fields.data["volume_fraction"][bulk].mean()
    return {k: float(v) for k, v in row.items()}


# --------------------------------------------------------------------- transient (seed 002 §3–5)
#: Flowing-layer threshold: a layer flows when its mean V_x exceeds this fraction of V (seed 002 §3.1).
FLOW_THRESHOLD = 0.01
#: Steady (S) stage: the fitted ε̇ᵉₓₓ rise is within this fraction of its plateau.
STEADY_TOLERANCE = 0.05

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
    from ... import cg
    from ...micro import anisotropy_tensor, coordination, strong_weak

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
    [0, π) (:func:`micromacro.analysis.polar.pooled_histogram`); keys ``theta`` (rad), ``P`` (1/rad),
    ``f_n``, ``f_t`` (N/m, per unit thickness) and ``fit`` = (a_c, θ_c, a_n, θ_n, a_t, θ_t, f̄)."""
    a = pooled_histogram(snapshots[max(0, k - half_window): k + half_window + 1], n_bins)
    out = {key: a.histograms[key] for key in ("theta", "P", "f_n", "f_t")}
    out["fit"] = np.array([a.a_c, a.theta_c, a.a_n, a.theta_n, a.a_t, a.theta_t, a.f_mean])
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
