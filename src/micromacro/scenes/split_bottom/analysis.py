"""Scene S3, its analyses: the band at the surface and the inertial number in it.

The velocity profile across the band at the free surface, v_φ(r)/(r Ω), time-averaged over a window of
snapshots, and its fit by seed 001's erf law ½[1 + erf((r − R_c)/W)] (``erf_band``,
:mod:`micromacro.fits.laws`), to be set against the Fenistein–van Hecke centre R_s [1 − (H/R_s)^{5/2}].
"""
import numpy as np

from ...fits.report import fit


def azimuthal_velocity(snap):
    """(ρ, v_φ) of every grain: ρ = |x_⊥| (m), v_φ = (x v_y − y v_x)/ρ (m/s)."""
    rho = np.hypot(snap.x[:, 0], snap.x[:, 1])
    return rho, (snap.x[:, 0] * snap.v[:, 1] - snap.x[:, 1] * snap.v[:, 0]) / rho


def surface_profile(snapshots, scene, height, depth, dr):
    """v_φ/(ρ Ω) of the free grains whose centres lie within ``depth`` (m) of the surface at ``height`` (m),
    in radial bins of width ``dr`` (m) from R_i to R_o: the mean over the grains of a bin in each snapshot,
    then over the snapshots, with the standard error of that mean over snapshots (None with one).

    Returns
    -------
    dict
        ``r`` bin centres [k] (m), ``v`` [k], ``err`` [k] or None, ``grains`` [k] (grain-snapshots per bin).
    """
    edges = np.arange(scene.inner_radius, scene.outer_radius + 0.5 * dr, dr)
    means, counts = [], np.zeros(edges.size - 1)
    for snap in snapshots:
        keep = (snap.group < 0) & (snap.x[:, 2] > height - depth)
        rho, vphi = azimuthal_velocity(snap)
        k = np.digitize(rho[keep], edges) - 1
        n = np.bincount(k, minlength=edges.size - 1)[: edges.size - 1]
        s = np.bincount(k, vphi[keep] / (rho[keep] * scene.omega), minlength=edges.size - 1)[: edges.size - 1]
        means.append(np.where(n > 0, s / np.maximum(n, 1), np.nan))
        counts += n
    means = np.array(means)
    err = np.nanstd(means, axis=0, ddof=1) / np.sqrt(len(means)) if len(means) > 1 else None
    return {"r": 0.5 * (edges[1:] + edges[:-1]), "v": np.nanmean(means, axis=0), "err": err, "grains": counts}


def band_fit(profile):
    """Seed 001's erf law fitted to a profile of :func:`surface_profile` (bins with grains): (R_c, W) in m with
    their standard errors, and the :class:`~micromacro.fits.report.FitReport`."""
    ok = profile["grains"] > 0
    err = profile["err"]
    usable = err is not None and np.all(err[ok] > 0)
    report = fit("erf_band", profile["r"][ok], profile["v"][ok], err[ok] if usable else None)
    return {"Rc": report.values["Rc"], "Rc_err": report.stderr["Rc"], "W": report.values["W"],
            "W_err": report.stderr["W"]}, report


def band_inertial_number(scene, rc, w, depth, solid_fraction):
    """Inertial number at the band's centre a ``depth`` (m) below the surface: I = γ̇ d / sqrt(p/ρ) with the
    largest γ̇ = r ∂(v_φ/r)/∂r of the erf law, γ̇ = R_c Ω/(√π W) (seed 001 eq. 1 without the factor ½, and
    γ̇_z ignored), and the hydrostatic p = φ ρ g · depth."""
    rate = rc * scene.omega / (np.sqrt(np.pi) * w)
    return rate * scene.d / np.sqrt(solid_fraction * scene.gravity * depth)


def band_by_height(fields, scene, min_points=6, top=np.inf):
    """Seed 001's erf law fitted at every height of time-averaged axisymmetric fields
    (:func:`micromacro.cg.axisymmetric`, then :func:`micromacro.cg.time_average`): v_φ(r, z)/(r Ω) across the
    grid's r where the density is at least half its largest value at that height, weighted by its standard
    errors where the fields have them; heights 0 < z ≤ ``top`` (m) only.

    Returns
    -------
    list of dict
        Per height with at least ``min_points`` such radii: ``z`` (m), ``Rc``, ``Rc_err``, ``W``, ``W_err`` (m),
        ``reliable``.
    """
    r, z = fields.grid["r"], fields.grid["z"]
    v = fields.data["velocity"][..., 1] / (r[:, None] * scene.omega)
    err = fields.errors.get("velocity") if fields.errors else None
    rho = fields.data["density"]
    rows = []
    for k, zk in enumerate(z):
        if not 0.0 < zk <= top:
            continue
        ok = rho[:, k] >= 0.5 * rho[:, k].max()
        if ok.sum() < min_points:
            continue
        e = None if err is None else err[ok, k, 1] / (r[ok] * scene.omega)
        report = fit("erf_band", r[ok], v[ok, k], e if e is not None and np.all(e > 0) else None)
        rows.append({"z": float(zk), "Rc": report.values["Rc"], "Rc_err": report.stderr["Rc"],
                     "W": report.values["W"], "W_err": report.stderr["W"], "reliable": report.reliable})
    return rows


# --------------------------------------------------------------------- the band over time
def band_record(snapshots, scene, height, depth, dr, n_blocks):
    """The surface band through a run: :func:`band_fit` of the :func:`surface_profile` of ``n_blocks``
    consecutive blocks of ``snapshots``. Returns per block ``t`` (its mid time, s), ``Rc``, ``Rc_err``,
    ``W``, ``W_err`` (m)."""
    rows = []
    for block in np.array_split(np.arange(len(snapshots)), n_blocks):
        part = [snapshots[k] for k in block]
        band, _ = band_fit(surface_profile(part, scene, height, depth, dr))
        rows.append({"t": 0.5 * (part[0].t + part[-1].t), **band})
    return rows


def drift(t, values, errors):
    """Least-squares slope of ``values`` against ``t`` over a window, as the change across it (slope × span)
    with its standard error: from the values' errors scaled by the Birge ratio sqrt(χ²/(n − 2)) where the
    scatter exceeds them (the band wanders collectively beyond each block's fit error), or from the scatter
    alone where errors are missing. The "flat over the window" check of seed 001's steady state."""
    t, y, e = np.asarray(t, float), np.asarray(values, float), np.asarray(errors, float)
    weighted = bool(np.all(np.isfinite(e) & (e > 0)))
    w = 1.0 / e**2 if weighted else np.ones_like(y)
    tm = np.sum(w * t) / np.sum(w)
    sxx = np.sum(w * (t - tm) ** 2)
    slope = np.sum(w * (t - tm) * y) / sxx
    intercept = np.sum(w * y) / np.sum(w)
    ratio = np.sum(w * (y - intercept - slope * (t - tm)) ** 2) / max(len(y) - 2, 1)
    err = np.sqrt((max(ratio, 1.0) if weighted else ratio) / sxx)
    span = t.max() - t.min()
    return float(slope * span), float(err * span)


# --------------------------------------------------------------------- stress in the band
def cell_analysis(fields, scene):
    """Per grid cell of axisymmetric fields (components (r, φ, z)): the stress descriptors of
    :func:`micromacro.micro.stress.stress_analysis` (flow φ, gradient r: ``tau`` = sqrt(σ_rφ² + σ_zφ²),
    ``sigma_D``, ``s_D``, ``p``, ``lambda_sigma``), the shear rate γ̇ = sqrt(γ̇_r² + γ̇_z²) (1/s; seed 001
    eq. 1, i.e. twice the strain-rate tensor's D_rφ, D_zφ), the shear-plane tilt θ = arccos(γ̇_r/γ̇) (rad),
    the inertial number I = γ̇ d/sqrt(p/ρ_p) (seed 001 eq. 4) and the fabric's deviator
    (:func:`micromacro.micro.deviatoric_fabric`: sqrt(3/2 F':F'), seed 003 eq. 4), each [gr, gz]."""
    from ...micro import deviatoric_fabric
    from ...micro.stress import shear_plane_tilt, stress_analysis

    stress = stress_analysis(fields.data["stress"], flow_axis=1, gradient_axis=0)
    rate = fields.data["shear_rate"]
    with np.errstate(invalid="ignore", divide="ignore"):
        inertial = rate * scene.d / np.sqrt(stress.p / scene.density)
    return {"p": stress.p, "tau": stress.tau, "sigma_D": stress.sigma_D, "s_D": stress.s_D,
            "lambda_sigma": stress.lambda_sigma, "shear_rate": rate, "inertial": inertial,
            "tilt": shear_plane_tilt(fields.data["strain_rate"], flow_axis=1, reference_axis=0)[0],
            "fabric_deviator": deviatoric_fabric(fields.data["fabric"])}


def band_cells(fields, rows, pressure, min_pressure):
    """Mask [gr, gz] of the cells inside the band, |r − R_c(z)| ≤ W(z) at the heights of reliable ``rows``
    (:func:`band_by_height`), with pressure p ≥ ``min_pressure`` (Pa; seed 001 leaves out p < 100 Pa);
    ``pressure`` [gr, gz] is the cells' p (:func:`cell_analysis`)."""
    r, z = fields.grid["r"], fields.grid["z"]
    mask = np.zeros((r.size, z.size), bool)
    by_z = {row["z"]: row for row in rows if row["reliable"]}
    for k, zk in enumerate(z):
        row = by_z.get(float(zk))
        if row is not None:
            mask[:, k] = np.abs(r - row["Rc"]) <= row["W"]
    return mask & (pressure >= min_pressure)


def macroscopic_friction(fields, mask, scene):
    """μ_macro: the slope of |τ| against p through the origin over the cells of ``mask``, Σ|τ|p/Σp²
    (seed 001 fig. 3's yield line |τ| = μ_macro p), and σ_D/|τ| there, Σσ_D p/Σ|τ|p (seed 001:
    σ_D ≳ |τ|)."""
    cells = cell_analysis(fields, scene)
    p, tau, sd = cells["p"][mask], cells["tau"][mask], cells["sigma_D"][mask]
    return np.array([np.sum(tau * p) / np.sum(p * p), np.sum(sd * p) / np.sum(tau * p)])


def shear_path(fields, window):
    """The shear path l_γ = Δt γ̇ of every cell (seed 001 eq. 5), Δt the averaging window (s)."""
    return window * fields.data["shear_rate"]


def anisotropy_envelope(l, s, bins_per_decade, quantile, min_points):
    """The lower envelope of s_D against l_γ: in logarithmic bins of l (``bins_per_decade``) with at least
    ``min_points`` cells, the ``quantile`` q of s_D, placed at the median l of the cells at or below it (s_D
    rises with l, so a bin's lowest values sit at its low-l end: the bin's centre would put the envelope too
    far right where s_D is steep). Returns (l, the quantile, its standard error sqrt(q(1 − q)/n)/f(x_q) with
    the density f at the quantile taken from a normal of the bin's spread)."""
    from scipy.stats import norm

    ok = np.isfinite(l) & np.isfinite(s) & (l > 0)
    l, s = l[ok], s[ok]
    if l.size == 0:
        return np.zeros(0), np.zeros(0), np.zeros(0)
    lo, hi = np.floor(np.log10(l.min()) * bins_per_decade), np.ceil(np.log10(l.max()) * bins_per_decade)
    edges = 10.0 ** (np.arange(lo, hi + 1) / bins_per_decade)
    where, values, errors = [], [], []
    for a, b in zip(edges[:-1], edges[1:]):
        inside = (l >= a) & (l < b)
        if inside.sum() < min_points:
            continue
        value = np.quantile(s[inside], quantile)
        where.append(np.median(l[inside & (s <= value)]))
        values.append(value)
        errors.append(np.std(s[inside], ddof=1) * np.sqrt(quantile * (1 - quantile) / inside.sum())
                      / norm.pdf(norm.ppf(quantile)))
    return np.array(where), np.array(values), np.array(errors)


def anisotropy_fits(l, s, mu_macro, opts):
    """Seed 001's relaxation of the anisotropy with the shear path, with μ_macro held at the band's:
    the lower bound s_D ≥ μ_macro[1 − exp(−l_γ^α)] (eq. 6) fitted to the envelope of
    :func:`anisotropy_envelope` (α free; the figure draws α = 1 beside it), and eq. 8 fitted to every cell
    (s_D⁰ and α free); ``opts``: ``bins_per_decade``, ``quantile``, ``min_points``. Returns
    ({name: FitReport}, the envelope (l, s_D, error)); a fit with fewer points than two more than its free
    parameters is left out (too few points to judge it), and so is every fit where μ_macro is not a number."""
    lc, q, qe = anisotropy_envelope(l, s, opts["bins_per_decade"], opts["quantile"], opts["min_points"])
    ok = np.isfinite(l) & np.isfinite(s) & (l > 0)
    reports = {}
    if np.isfinite(mu_macro) and lc.size >= 3:
        reports["envelope"] = fit("stretched_exp_lower", lc, q, qe, fix={"mu": mu_macro})
    if np.isfinite(mu_macro) and ok.sum() >= 4:
        reports["relaxation"] = fit("stretched_exp", l[ok], s[ok], fix={"mu": mu_macro})
    return reports, (lc, q, qe)


# --------------------------------------------------------------------- balances
def slit_torque(snapshots, scene, width, n_blocks):
    """The torque through the cylinder r = R_s of the coarse-grained stress (:func:`cylinder_torque`) from a
    narrow kernel (``width`` in d) at R_s alone, on a z grid of half its width, averaged over ``snapshots``
    with its block error: the torque T(r) the grains transmit peaks at the slit within about a grain (still
    bottom grains' contacts end at R_s − r, moving ones' begin at R_s + r), so a kernel of the fields' width d
    smears the peak and reads 10–15 % low. Returns (T, its standard error) in N m."""
    from ... import cg

    w = width * scene.d
    top = max(float(np.max(s.x[s.group < 0, 2] + s.radius[s.group < 0])) for s in snapshots)
    z = np.arange(-3 * w, top + 3 * w, 0.5 * w)
    r = np.array([scene.slit_radius - w, scene.slit_radius, scene.slit_radius + w])
    fields = cg.time_average([cg.axisymmetric(s, r, z, width=w, wedge=scene.wedge_angle) for s in snapshots],
                             n_blocks=min(n_blocks, len(snapshots)), keep_blocks=True)
    value, err = cg.block_error(fields, lambda f: np.array([cylinder_torque(f, scene.slit_radius, scene.wedge_angle)]))
    return float(value[0]), float(err[0])


def cylinder_torque(fields, radius, wedge):
    """Axial torque (N m) transmitted through the cylinder r = ``radius`` of the wedge (angle ``wedge``, rad)
    by the coarse-grained stress: the torque of the grains outside r on those inside,
    T(r) = −Θ r² ∫ σ_φr(r, z) dz (σ compressive positive, force component φ on the surface of normal e_r),
    interpolated linearly in r and integrated over the whole z grid (trapezoid; the grid spans the kernel's
    support). In steady state it equals the torque of the grains on the still walls inside r."""
    r, z = fields.grid["r"], fields.grid["z"]
    s = fields.data["stress"][:, :, 1, 0]
    k = int(np.clip(np.searchsorted(r, radius) - 1, 0, r.size - 2))
    a = (radius - r[k]) / (r[k + 1] - r[k])
    column = (1 - a) * s[k] + a * s[k + 1]
    return float(-wedge * radius**2 * np.trapezoid(column, z))


def kernel_correction(studies, d):
    """Per height present at every kernel width of ``studies`` ([{width (d), heights: band_by_height rows}]):
    the weighted line W² = W₀² + c w² (w in m) → W₀ (m, the band width the kernel does not widen; NaN where
    W₀² < 0) with its standard error, and c with its (a Gaussian kernel of standard deviation w widens
    ½[1 + erf(x/W)] to ½[1 + erf(x/sqrt(W² + 2w²))]: c = 2)."""
    tables = [{row["z"]: row for row in s["heights"]} for s in studies]
    common = sorted(set.intersection(*[set(t) for t in tables]))
    out = []
    for z in common:
        w2 = np.array([(s["width"] * d) ** 2 for s in studies])
        W = np.array([t[z]["W"] for t in tables])
        We = np.array([t[z]["W_err"] if t[z]["W_err"] else np.nan for t in tables])
        sigma = 2 * W * We
        weights = 1 / sigma**2 if np.all(np.isfinite(sigma) & (sigma > 0)) else np.ones_like(W)
        a = np.column_stack([np.ones_like(w2), w2]) * np.sqrt(weights)[:, None]
        coef, *_ = np.linalg.lstsq(a, W**2 * np.sqrt(weights), rcond=None)
        cov = np.linalg.inv(a.T @ a)
        w0sq = coef[0]
        w0 = float(np.sqrt(w0sq)) if w0sq > 0 else np.nan
        out.append({"z": z, "W0": w0, "W0_err": float(np.sqrt(cov[0, 0]) / (2 * w0)) if w0sq > 0 else np.nan,
                    "c": float(coef[1]), "c_err": float(np.sqrt(cov[1, 1])), "W": W.tolist()})
    return out
