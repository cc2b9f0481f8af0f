"""Scene S2, its analyses (seed 004 §3–4): the steady rheology and microstructure of a run, and the
steady summary of a stability probe."""
import numpy as np

from ... import packing
from ...analysis.bulk import bulk_band, bulk_only
from ...analysis.polar import pooled_contacts, pooled_histogram
from ...cg.average import block_stats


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
    from ...micro import coordination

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
    from ...micro import anisotropy_tensor, friction_estimates

    a = anisotropy_tensor(*pooled_contacts(snapshots))
    return {"a_c": a.a_c, "theta_c": a.theta_c, "a_n": a.a_n, "theta_n": a.theta_n,
            "mu_harmonic": friction_estimates(a)["mu_harmonic"]}


def steady_state(snapshots, profile, scene, n_blocks):
    """Steady-state rheology and microstructure of one run (seed 004 §3–4).

    Every snapshot of the steady window is coarse-grained over the bulk slab
    (:func:`micromacro.analysis.bulk.bulk_band`, whole width; :func:`micromacro.cg.cell`: particles by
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
        snapshots (:func:`micromacro.analysis.bulk.bulk_only`) and :func:`anisotropies` of their contacts
        pooled over the window, with block errors.
    """
    from ... import cg
    from ...micro import stress_analysis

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
    of the bulk grains (:func:`micromacro.analysis.bulk.bulk_band`, as in :func:`steady_state`) of the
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


def polar_fits(snapshots, n_bins=36):
    """Polar P(θ) and f_n(θ) of the grain–grain contacts pooled over ``snapshots`` and their eq. 12 fits
    (seed 004 fig. 9).

    Returns
    -------
    dict
        ``theta`` (bin centres on [0, π), rad), ``P`` (1/rad, over the full circle), ``f_n`` (N/m, NaN in
        empty bins) and the fit reports (dicts) ``fit_contact`` of P(θ) and ``fit_normal`` of f_n(θ)/⟨f_n⟩.
    """
    from ...fits import fit

    hist = pooled_histogram(snapshots, n_bins).histograms
    theta, density, fn = hist["theta"], hist["P"], hist["f_n"]
    full = np.isfinite(fn)
    return {"theta": theta, "P": density, "f_n": fn, "fit_contact": fit("fourier_contact", theta, density).to_dict(),
            "fit_normal": fit("fourier_normal", theta[full], fn[full] / np.nanmean(fn)).to_dict()}


def extrapolation(table, min_points=3):
    """μ₀ and ν₀ of eqs. 10–11 refitted to the runs of ``table`` added from the largest nominal I down
    (the accuracy side of the cost chart): one record per set of at least ``min_points`` runs, with
    ``n_points``, the lowest measured ``I`` of the set, and ``mu0``, ``mu0_err``, ``nu0``, ``nu0_err``
    (errors None where not estimable)."""
    from ...fits import fit

    table = table.sort_values("I_nominal", ascending=False)
    out = []
    for k in range(min_points, len(table) + 1):
        sub = table.iloc[:k]
        mu = fit("mu_power", sub["I"].to_numpy(), sub["mu"].to_numpy(), yerr=sub["mu_err"].to_numpy())
        nu = fit("nu_power", sub["I"].to_numpy(), sub["nu"].to_numpy(), yerr=sub["nu_err"].to_numpy())
        out.append({"n_points": k, "I_min": float(sub["I"].min()), "mu0": mu.values["mu0"],
                    "mu0_err": mu.stderr["mu0"], "nu0": nu.values["nu0"], "nu0_err": nu.stderr["nu0"]})
    return out
