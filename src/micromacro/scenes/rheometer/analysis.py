"""The rheometer, its analyses: the start-up transient, the steady state of a run, when a run is long enough.

A run's record is its series (:func:`.scene.series_sample`, every few steps) and its snapshots (with
contacts). The transient is detected in the record (:func:`transient_end`, MSER), not assumed; the
steady values are means over the rest with block standard errors (:func:`steady_state`); a run stops
once μ is known to its target precision (:func:`precise_enough`).
"""
import numpy as np

from ...cg.average import block_stats


def solid_volume(radius, dim):
    """Σ π r² (dim 2, m² per unit thickness) or Σ 4π r³/3 (dim 3, m³) of grains of radii ``radius`` (m): the
    grains' volume, of which φ is the share of the box."""
    r = np.asarray(radius, float)
    return float(np.pi * np.sum(r**2)) if dim == 2 else float(4.0 * np.pi / 3.0 * np.sum(r**3))


def snapshot_volume(snapshot):
    """:func:`solid_volume` of a snapshot's grains."""
    return solid_volume(snapshot.radius, snapshot.x.shape[1])


def without_probes(table):
    """The rows of a steady table that are grid runs (an empty ``probe``, read back as NaN or "")."""
    return table[table["probe"].isna() | (table["probe"].astype(str) == "")]


def grid_rows(table, material):
    """The rows of a steady table of ``material``'s grid runs (the probes left out)."""
    plain = without_probes(table)
    return plain[plain["material"] == material]

#: MSER batch size (White 1997's MSER-5).
MSER_BATCH = 5


def strain(series):
    """Accumulated shear strain γ(t) = ∫ U/L_y dt of the series samples (trapezoidal, γ = 0 at t = 0)."""
    t = np.concatenate([[0.0], np.asarray(series["t"], float)])
    rate = np.asarray(series["gamma_dot"], float)
    rate = np.concatenate([rate[:1], rate])
    return np.cumsum(np.concatenate([[0.0], 0.5 * (rate[1:] + rate[:-1]) * np.diff(t)]))[1:]


def mser(values, batch=MSER_BATCH):
    """Index where a series' initial transient ends by the marginal standard error rule (MSER-b).

    The series is cut into batches of ``batch`` samples; for every truncation k (batches, up to half)
    MSER(k) = Σ_{i>=k} (Y_i − Ȳ_k)² / (n − k)², the squared standard error of the truncated mean
    ignoring correlations; the truncation minimising it balances bias against variance (White,
    Simulation 69, 323 (1997)). Returns the first kept sample's index.
    """
    y = np.asarray(values, float)
    n = y.size // batch
    if n < 4:
        return 0
    means = y[: n * batch].reshape(n, batch).mean(axis=1)
    scores = [np.sum((means[k:] - means[k:].mean()) ** 2) / (n - k) ** 2 for k in range(n // 2 + 1)]
    return int(np.argmin(scores)) * batch


def _phi(series, grain_volume):
    """φ of every series sample: the grains' volume over the box's, L_x L_y (L_z)."""
    box = np.asarray(series["Lx"], float) * np.asarray(series["Ly"], float)
    return grain_volume / (box * np.asarray(series["Lz"], float) if "Lz" in series else box)


def transient_end(series, grain_volume):
    """First steady sample: the latest of the MSER truncations of μ = −σ_xy/σ_yy, of φ and of σ_yy (the
    barostat's approach to p)."""
    syy = np.asarray(series["syy"], float)
    mu = -np.asarray(series["sxy"], float) / syy
    return max(mser(mu), mser(_phi(series, grain_volume)), mser(syy))


def _window(series, grain_volume):
    k = transient_end(series, grain_volume)
    return {name: np.asarray(values)[k:] for name, values in series.items()}, k


def _mu(win, n_blocks):
    """μ = −⟨σ_xy⟩/⟨σ_yy⟩ of a window of samples and its standard error from ``n_blocks`` block means."""
    mu, err = block_stats(np.column_stack([win["sxy"], win["syy"]]), lambda m: -m[0] / m[1], n_blocks)
    return float(mu), float(err)


def _window_mu(series, win, n_blocks):
    """(μ, its error, the window's strain) of ``win``, the end of ``series``; NaN for a window too short."""
    if win["t"].size < 2 * n_blocks:
        return np.nan, np.nan, 0.0
    return (*_mu(win, n_blocks), float(np.ptp(strain(series)[-win["t"].size:])))


def mu_error(series, grain_volume, n_blocks):
    """(μ, its block standard error, window strain) of the record after its transient."""
    return _window_mu(series, _window(series, grain_volume)[0], n_blocks)


#: A run's mean σ_yy must be within 3 standard errors plus this fraction of p before it may stop.
SERVO_TOLERANCE = 0.02


def precise_enough(series, grain_volume, n_blocks, target, min_window, pressure):
    """Whether a run may stop: its steady window spans ``min_window`` strain units, μ's relative standard
    error is at most ``target``, and the barostat holds σ_yy at ``pressure`` (|⟨σ_yy⟩/p − 1| ≤ 3σ +
    :data:`SERVO_TOLERANCE`: a loose start still being compressed is not steady, whatever MSER says)."""
    win, _ = _window(series, grain_volume)
    mu, err, window = _window_mu(series, win, n_blocks)
    if not (window >= min_window and np.isfinite(err) and err <= target * abs(mu)):
        return False
    bias, bias_err = block_stats(win["syy"] / pressure - 1.0, lambda m: m, n_blocks)
    return bool(abs(bias) <= 3 * bias_err + SERVO_TOLERANCE)


def steady_state(series, snapshots, material, pstar, n_blocks):
    """The steady values of one run (after :func:`transient_end`), with block standard errors.

    Returns
    -------
    dict
        ``p`` (⟨σ_yy⟩: N/m in 2D, Pa in 3D), ``pstar`` = p/k_n (2D) or p⟨D⟩/k_n (3D), ``I`` = ⟨γ̇⟩ d/sqrt(p/ρ) (seed 000, mean diameter d),
        ``mu`` = −⟨σ_xy⟩/⟨σ_yy⟩, ``delta`` = (σ_xx − σ_yy)/(2σ_yy) (seed 004 eq. 5), ``phi``, ``Z``
        (contacts per grain, 2 N_c/N), each with ``*_err``; ``z_star`` (rattlers removed) and
        ``F_dev`` (deviator of the contact fabric) from the window's snapshots; ``servo_bias`` =
        ⟨σ_yy⟩/p − 1; ``transient_strain``, ``window_strain``, ``samples``, ``snapshots``.
    """
    from ...micro import coordination, deviatoric_fabric, fabric_tensor

    volume = snapshot_volume(snapshots[0])
    win, k = _window(series, volume)
    gam = strain(series)
    p_set = material.pressure(pstar)

    def derive(m):
        sxx, sxy, syy, rate, phi, z = m
        return np.array([syy, syy / material.modulus, rate * material.d / np.sqrt(syy / material.density), -sxy / syy,
                         (sxx - syy) / (2 * syy), phi, z, syy / p_set - 1.0])

    n = len(snapshots[0].radius)
    samples = np.column_stack([win["sxx"], win["sxy"], win["syy"], win["gamma_dot"], _phi(win, volume),
                               2.0 * np.asarray(win["n_contacts"], float) / n])
    value, err = block_stats(samples, derive, n_blocks)
    row = {}
    for j, name in enumerate(("p", "pstar", "I", "mu", "delta", "phi", "Z", "servo_bias")):
        row[name], row[name + "_err"] = float(value[j]), float(err[j])
    t_from = float(win["t"][0])
    steady = [s for s in snapshots if s.t >= t_from]
    micro = np.array([[coordination(s).z_star, deviatoric_fabric(fabric_tensor(s.contacts.normal))] for s in steady])
    value, err = block_stats(micro, lambda m: m, min(n_blocks, len(steady)))
    row.update(z_star=float(value[0]), z_star_err=float(err[0]), F_dev=float(value[1]), F_dev_err=float(err[1]))
    row.update(transient_strain=float(gam[k]), window_strain=float(gam[-1] - gam[k]), samples=int(win["t"].size),
               snapshots=len(steady))
    return row


def profile_linearity(profile, gamma_dot):
    """Homogeneity of the flow: the coarse-grained v_x(y) across the box against the imposed linear profile.

    A straight-line fit v_x = a + b y over the profile points gives ``profile_slope`` = b/γ̇ (1 without
    localisation) and ``profile_rms`` = rms(v_x − a − b y)/(γ̇ L_y), the residual's share of the velocity
    difference across the box (a shear band would show as a kink: slope ≠ 1, rms of several %).
    """
    y = np.asarray(profile.grid["y"], float)
    vx = np.asarray(profile.data["velocity"][:, 0], float)
    ok = np.isfinite(vx)
    b, a = np.polyfit(y[ok], vx[ok], 1)
    span = y[ok].max() - y[ok].min()
    rms = float(np.sqrt(np.mean((vx[ok] - a - b * y[ok]) ** 2)) / (gamma_dot * span))
    return {"profile_slope": float(b / gamma_dot), "profile_rms": rms}


def error_against_window(series, grain_volume, n_blocks, fractions=(0.125, 0.25, 0.5, 1.0)):
    """μ and its block error from the first ``fraction`` of a run's steady window, for each fraction, with the
    share of the run's samples (hence of its cost) up to that point: the cost of precision along one run.

    Returns
    -------
    list of dict
        ``fraction``, ``cost_share``, ``window_strain``, ``mu``, ``mu_err``.
    """
    k = transient_end(series, grain_volume)
    n = len(series["t"])
    gam = strain(series)
    out = []
    for f in fractions:
        end = k + max(2 * n_blocks, int(round(f * (n - k))))
        mu, err = _mu({name: np.asarray(v)[k:end] for name, v in series.items()}, n_blocks)
        out.append({"fraction": float(f), "cost_share": end / n, "window_strain": float(gam[end - 1] - gam[k]),
                    "mu": float(mu), "mu_err": float(err)})
    return out
