"""Scenes S2 and S2b, their analyses (seed 004 §3–4): the steady rheology and microstructure of a run, the
steady summary of a stability probe, and for polygons (S2b) the contact classes, the partial frictions and
the clusters of side–side contacts."""
import numpy as np

from ... import packing
from ...analysis.bulk import bulk_band, bulk_only
from ...analysis.polar import pooled_contacts, pooled_histogram
from ...cg.average import block_stats
from ...io.snapshot import Snapshot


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
        pooled over the window, with block errors; for polygons also :func:`polygon_state`'s keys.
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
    if scene.sides:
        row.update(polygon_state(snapshots, bulk, profile, scene, n_blocks))
    return row


def probe_summary(series, snapshots, scene, steady_from, n_blocks):
    """Steady μ, ν, z* of a stability probe from its series and snapshots.

    ``mu`` = ⟨σ_xy⟩/⟨σ_yy⟩ at the top wall over the steady window
    (t ≥ ``steady_from`` · t_end); ``nu``: solid fraction between the walls
    (:func:`micromacro.packing.solid_fraction`) and ``z_star`` (:func:`microstructure`)
    of the bulk grains (:func:`micromacro.analysis.bulk.bulk_band`, as in :func:`steady_state`) of the
    window's snapshots; standard errors from ``n_blocks`` blocks (:func:`block_stats`); for polygons also
    ``k_ss`` and ``z12`` = z₁* + 2 z₂* of the bulk (:func:`contact_classes`).
    """
    t = np.asarray(series["t"])
    window = t >= steady_from * t[-1]
    stress = np.column_stack([np.asarray(series["sigma_xy"])[window], np.asarray(series["sigma_yy"])[window]])
    mu, mu_err = block_stats(stress, lambda m: m[0] / m[1], n_blocks)
    snaps = [s for s in snapshots if s.t >= steady_from * t[-1]]
    bulk = [bulk_only(s, bulk_band(s, scene.wall_thickness, scene.d)) for s in snaps]
    state = [[packing.solid_fraction(s), microstructure(b)["z_star"]] for s, b in zip(snaps, bulk)]
    (nu, z), (nu_err, z_err) = block_stats(state, lambda v: v, n_blocks)
    out = {"mu": float(mu), "mu_err": float(mu_err), "nu": float(nu), "nu_err": float(nu_err), "z_star": float(z),
           "z_star_err": float(z_err)}
    if scene.sides:
        names = ("k_ss", "z12")
        classes = [[contact_classes(b)[k] for k in names] for b in bulk]
        value, err = block_stats(classes, lambda v: v, n_blocks)
        for k, name in enumerate(names):
            out[name], out[name + "_err"] = float(value[k]), float(err[k])
    return out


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


# --------------------------------------------------------------------- polygons (S2b, seed 004 §4.1, §4.3)
def clusters(n, i, j, branch=None, period=None, mass=None):
    """Clusters of the graph of ``n`` grains linked by the bonds (i, j) (seed 004 §4.3, eqs. 17–19).

    A cluster is a connected component with at least one bond (isolated grains belong to none). The
    components are found by a breadth-first search over the bonds; a bond that reaches a grain the
    search has already met closes an independent loop, so the loops L_ss are counted directly and
    eq. 18, N_ss + L_ss = N_b + N_c, is a check of the bookkeeping (``identity``), not a definition.

    Parameters
    ----------
    n : int
        Grains (the denominator of X_c).
    i, j : int arrays [b]
        Bonded pairs (each pair once, i != j).
    branch : ndarray [b, 2], optional
        Branch vectors x_j − x_i (m, minimum image): grains are unwrapped along the search, and a loop
        whose branch vectors do not add up to zero (by more than half a period) winds round the periodic
        x axis: its cluster *spans* the cell.
    period : float, optional
        Periodic width L (m), with ``branch``.
    mass : ndarray [n], optional
        Grain masses (default 1 each) for the mass-averaged size.

    Returns
    -------
    dict
        ``N_b`` bonds, ``N_ss`` grains in clusters, ``N_c`` clusters, ``L_ss`` independent loops,
        ``identity`` (eq. 18 holds), ``size_n`` = N_ss/N_c (number-averaged size ⟨N_p⟩_n),
        ``size_w`` = Σ_k M_k s_k / Σ_k M_k (mass-averaged size ⟨N_p⟩_w, M_k and s_k the mass and grain
        count of cluster k), ``largest`` (grains), ``X_c`` = N_c ⟨N_p⟩_n / n (eq. 17), ``z2`` = 2 N_b/n
        (bonds per grain), ``spanning`` (clusters winding round x; 0 without ``branch``), ``extent_x`` (largest
        unwrapped x extent of a cluster, m; NaN without ``branch``), ``label`` [n] (cluster index, −1 for none).
    """
    i, j = np.asarray(i, dtype=np.int64), np.asarray(j, dtype=np.int64)
    mass = np.ones(n) if mass is None else np.asarray(mass, dtype=float)
    n_b = len(i)
    adjacency = [[] for _ in range(n)]
    for b in range(n_b):
        adjacency[i[b]].append((b, j[b], 1.0))
        adjacency[j[b]].append((b, i[b], -1.0))
    label = np.full(n, -1, np.int64)
    pos = np.zeros((n, 2))
    used = np.zeros(n_b, dtype=bool)
    sizes, masses, loops, spanning, extent = [], [], 0, 0, np.nan
    for root in range(n):
        if label[root] >= 0 or not adjacency[root]:
            continue
        k, queue, members, winds = len(sizes), [root], [root], False
        label[root] = k
        while queue:
            a = queue.pop(0)
            for b, other, sign in adjacency[a]:
                if used[b]:
                    continue
                used[b] = True
                step = sign * branch[b] if branch is not None else 0.0
                if label[other] < 0:
                    label[other] = k
                    pos[other] = pos[a] + step
                    members.append(other)
                    queue.append(other)
                else:
                    loops += 1
                    if branch is not None and abs(pos[a][0] + step[0] - pos[other][0]) > 0.5 * period:
                        winds = True
        members = np.array(members)
        sizes.append(len(members))
        masses.append(mass[members].sum())
        spanning += int(winds)
        if branch is not None:
            extent = np.nanmax([extent, np.ptp(pos[members, 0])])
    sizes, masses = np.array(sizes, dtype=float), np.array(masses)
    n_c, n_ss = len(sizes), int(sizes.sum())
    return {"N_b": n_b, "N_ss": n_ss, "N_c": n_c, "L_ss": loops, "identity": n_ss + loops == n_b + n_c,
            "size_n": n_ss / n_c if n_c else np.nan,
            "size_w": float(np.sum(masses * sizes) / masses.sum()) if n_c else np.nan,
            "largest": int(sizes.max()) if n_c else 0, "X_c": n_c * (n_ss / n_c if n_c else 0.0) / n,
            "z2": 2.0 * n_b / n, "spanning": spanning, "extent_x": float(extent), "label": label}


def side_side_clusters(snapshot):
    """:func:`clusters` of the free grains of a polygon snapshot linked by their side–side contacts
    (seed 004 §4.3: ss contacts with wall grains left out; X_c over the free grains)."""
    from ...dem.polygons import C_SIDE_SIDE

    free = snapshot.group < 0
    c = snapshot.contacts
    j = np.where(c.j < 0, 0, c.j)
    ss = (snapshot.extra["contact_class"] == C_SIDE_SIDE) & (c.j >= 0) & free[c.i] & free[j]
    index = np.cumsum(free) - 1  # free grains renumbered 0 .. N-1
    return clusters(int(free.sum()), index[c.i[ss]], index[j[ss]], c.branch[ss],
                    float(snapshot.box_hi[0] - snapshot.box_lo[0]), snapshot.mass[free])


def contact_classes(snapshot):
    """Simple and double contacts of the free grains of a polygon snapshot (seed 004 §4.1, fig. 7, fig. 12).

    Per free grain: c₁ simple contacts (side–vertex, and vertex–vertex counted as simple) and c₂ double
    (side–side) ones, any partner (wall grains included), c = c₁ + c₂; a grain with c = 0 is a rattler.

    Returns
    -------
    dict
        ``z1_star``, ``z2_star`` (mean c₁, c₂ over the non-rattlers; isostatic: z₁* + 2 z₂* = 6),
        ``z12`` = z₁* + 2 z₂*, and of the contacts between free grains ``k_ss`` and ``k_vv`` (shares of
        side–side and of vertex–vertex contacts).
    """
    from ...dem.polygons import C_SIDE_SIDE, C_VERTEX_VERTEX

    free = snapshot.group < 0
    c, cls = snapshot.contacts, snapshot.extra["contact_class"]
    wall = c.j < 0
    j = np.where(wall, 0, c.j)
    ends = [(c.i, free[c.i]), (j, free[j] & ~wall)]
    count = np.zeros((2, snapshot.n))
    for k, double in enumerate((False, True)):
        mine = (cls == C_SIDE_SIDE) == double
        for grain, keep in ends:
            count[k] += np.bincount(grain[mine & keep], minlength=snapshot.n)
    count = count[:, free]
    loaded = count.sum(axis=0) > 0
    z1, z2 = (count[:, loaded].mean(axis=1) if loaded.any() else (np.nan, np.nan))
    inner = free[c.i] & free[j] & ~wall
    n_inner = max(int(inner.sum()), 1)
    return {"z1_star": float(z1), "z2_star": float(z2), "z12": float(z1 + 2 * z2),
            "k_ss": float(np.sum(inner & (cls == C_SIDE_SIDE)) / n_inner),
            "k_vv": float(np.sum(inner & (cls == C_VERTEX_VERTEX)) / n_inner)}


def partial_stresses(snapshot, lo, hi, v_ref):
    """σ_xy and σ_yy of the region [lo, hi) (:func:`micromacro.cg.cell`) and the contact parts σ^ss_xy and
    σ^sv_xy carried by side–side and by simple contacts (seed 004 eq. 16, σ = σ^ss + σ^sv + kinetic): [4] (Pa)."""
    from ... import cg
    from ...dem.polygons import C_SIDE_SIDE

    total = cg.cell(snapshot, lo=lo, hi=hi, v_ref=v_ref).data["stress"]
    double = snapshot.extra["contact_class"] == C_SIDE_SIDE
    parts = [cg.cell(Snapshot(**{**snapshot.__dict__, "contacts": snapshot.contacts.select(mask)}), lo=lo, hi=hi,
                     v_ref=v_ref).data["contact_stress"][0, 1] for mask in (double, ~double)]
    return np.array([total[0, 1], total[1, 1], *parts])


def polygon_state(snapshots, bulk, profile, scene, n_blocks):
    """The steady polygon-specific rows of one run (seed 004 figs. 7, 12, 13, 15, eqs. 16–19): means over the
    window's ``snapshots`` with ``n_blocks`` block errors (:func:`block_stats`).

    ``bulk``: the snapshots with their grains outside the bulk band relabelled
    (:func:`micromacro.analysis.bulk.bulk_only`), for :func:`contact_classes`; the partial frictions
    μ_ss = σ^ss_xy/σ_xy · μ and μ_sv likewise (μ = |σ_xy|/σ_yy; μ_ss + μ_sv = μ less its kinetic part)
    over the bulk slab; the clusters (:func:`side_side_clusters`) over all free grains.

    Returns
    -------
    dict
        :func:`contact_classes`' keys, ``mu_ss``, ``mu_sv``, ``clusters_per_grain`` (N_c/N), ``size_n``,
        ``size_w``, ``X_c``, ``loops_per_ss`` (L_ss/N_ss), ``z2_over_Xc`` (z₂/X_c, 2 for one loopless
        cluster), ``largest_fraction`` (largest cluster / N), each with ``*_err``; and, not averaged,
        ``identity_ok`` (eq. 18 held on every snapshot), ``spanning_snapshots`` (snapshots with a cluster
        winding round the cell) and ``extent_max`` (largest cluster x extent over the window, in d).
    """
    from ... import cg

    rows, stress, identity, spanning, extent = [], [], True, 0, 0.0
    for snap, b in zip(snapshots, bulk):
        band = bulk_band(snap, scene.wall_thickness, scene.d)
        lo, hi = np.array([snap.box_lo[0], band[0]]), np.array([snap.box_hi[0], band[1]])
        stress.append(partial_stresses(snap, lo, hi, cg.sample(profile, "velocity", snap.x)))
        cl = side_side_clusters(snap)
        n_free = int(np.sum(snap.group < 0))
        identity &= bool(cl["identity"])
        spanning += int(cl["spanning"] > 0)
        extent = max(extent, cl["extent_x"] / scene.d if np.isfinite(cl["extent_x"]) else 0.0)
        rows.append({**contact_classes(b), "clusters_per_grain": cl["N_c"] / n_free, "size_n": cl["size_n"],
                     "size_w": cl["size_w"], "X_c": cl["X_c"],
                     "loops_per_ss": cl["L_ss"] / cl["N_ss"] if cl["N_ss"] else np.nan,
                     "z2_over_Xc": cl["z2"] / cl["X_c"] if cl["X_c"] else np.nan,
                     "largest_fraction": cl["largest"] / n_free})
    row = {}
    keys = list(rows[0])
    value, err = block_stats([[r[k] for k in keys] for r in rows], lambda v: v, n_blocks)
    for k, name in enumerate(keys):
        row[name], row[name + "_err"] = float(value[k]), float(err[k])

    def partial(s):
        mu = abs(s[0]) / s[1]
        return np.array([mu * s[2] / s[0], mu * s[3] / s[0]])

    value, err = block_stats(stress, partial, n_blocks)
    for k, name in enumerate(("mu_ss", "mu_sv")):
        row[name], row[name + "_err"] = float(value[k]), float(err[k])
    row.update(identity_ok=identity, spanning_snapshots=spanning, extent_max=extent)
    return row
