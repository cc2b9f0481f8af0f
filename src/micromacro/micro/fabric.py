"""Fabric and force tensors, and the 2D Fourier anisotropies of contact orientations and forces.

This module owns the stress-force-fabric descriptors of a contact set: the fabric
tensor ``F = <n (x) n>`` (seed 004 eq. 13) and its deviatoric magnitude, the force
tensors ``chi^n = <f_n n (x) n>`` (seed 004 eq. 14) and ``chi^t = <f_t (x) n>``,
and the anisotropies of the lowest-order Fourier forms (seed 002 eq. 5; seed 004
eq. 12), with ``theta`` the angle of the contact normal from the flow (x) axis:

    P(theta)   = (1/2 pi) [1 + a_c cos 2(theta - theta_c)]
    f_n(theta) = fbar_n [1 + a_n cos 2(theta - theta_n)]
    f_t(theta) = -fbar_n a_t sin 2(theta - theta_t)

``f_t`` is the tangential force along ``t = (-n_y, n_x)``; with the force exerted
by i on j and ``n`` from i to j, ``f_n`` and ``f_t`` do not depend on which grain
is called i. Two estimators are provided, from the tensors and from least-squares
fits of angular histograms; both return :class:`Anisotropy`, and both estimate
the same parameters, so they agree on large samples. Friction estimates:
``mu* = (a_c + a_n + a_t)/2`` (seed 002 eq. 6) and
``mu = (a_c |sin 2 theta_c| + a_n |sin 2 theta_n|)/2`` (seed 004 eq. 15).
"""
from dataclasses import dataclass, field

import numpy as np

from micromacro.io.snapshot import Contacts, Snapshot
from micromacro.micro.network import select_contacts


def _arrays(normals, forces):
    n = np.asarray(normals, dtype=np.float64)
    f = np.asarray(forces, dtype=np.float64)
    if n.ndim != 2 or n.shape[1] not in (2, 3) or n.shape[0] == 0:
        raise ValueError(f"normals must be a non-empty [c, D] array with D = 2 or 3, got {n.shape}")
    if f.shape != n.shape:
        raise ValueError(f"forces must be [c, D] like the normals {n.shape}, got {f.shape}")
    return n, f


def _contact_arrays(source, forces, exclude_walls):
    """Normals and force vectors from arrays, Contacts or a Snapshot."""
    if isinstance(source, (Contacts, Snapshot)):
        c = select_contacts(source, exclude_walls=exclude_walls)
        return _arrays(c.normal, c.force)
    return _arrays(source, forces)


def fabric_tensor(normals, weights=None):
    """Fabric tensor ``F = sum w_c n_c (x) n_c / sum w_c`` (seed 004 eq. 13 for unit weights).

    Parameters
    ----------
    normals : array_like [c, D]
        Unit contact normals.
    weights : array_like [c], optional
        Per-contact weights (default 1).

    Returns
    -------
    ndarray [D, D]
        Unit trace.
    """
    n = np.asarray(normals, dtype=np.float64)
    if n.ndim != 2 or n.shape[0] == 0:
        raise ValueError(f"normals must be a non-empty [c, D] array, got {n.shape}")
    w = np.ones(n.shape[0]) if weights is None else np.asarray(weights, dtype=np.float64)
    if w.shape != (n.shape[0],):
        raise ValueError(f"weights must be [c] = [{n.shape[0]}], got {w.shape}")
    return np.einsum("c,ca,cb->ab", w, n, n) / w.sum()


def force_tensors(normals, forces):
    """Normal and tangential force tensors of a contact set.

    ``chi^n = (1/N_c) sum f_n n (x) n`` (seed 004 eq. 14) and
    ``chi^t = (1/N_c) sum f_t (x) n`` with ``f_n = f . n`` and ``f_t = f - f_n n``;
    ``chi^n + chi^t = (1/N_c) sum f (x) n``, so the contact stress is
    ``sigma = (N_c <l> / V)(chi^n + chi^t)`` for uncorrelated branch lengths.

    Parameters
    ----------
    normals : array_like [c, D]
    forces : array_like [c, D]
        Force exerted by i on j (N).

    Returns
    -------
    chi_n, chi_t : ndarray [D, D]
        In N.
    """
    n, f = _arrays(normals, forces)
    fn = np.sum(f * n, axis=1)
    ft = f - fn[:, None] * n
    return np.einsum("c,ca,cb->ab", fn, n, n) / len(n), np.einsum("ca,cb->ab", ft, n) / len(n)


def deviatoric_fabric(fabric):
    """Magnitude of the fabric's deviator ``F_dev = sqrt(sum_{i<j} (F_i - F_j)^2 / (D - 1))``.

    ``F_i`` are the eigenvalues of (the symmetric part of) ``fabric``. In 3D this is
    ``sqrt(((F_1 - F_2)^2 + (F_2 - F_3)^2 + (F_3 - F_1)^2)/2)`` (the form used with
    seed 003's eq. 5, whose text is not in the seed); in 2D ``|F_1 - F_2|``; in
    general ``sqrt(D/(D - 1) F':F')``. Vectorised over leading axes (a coarse-grained
    fabric field ``[..., D, D]``).
    """
    t = np.asarray(fabric, dtype=np.float64)
    if t.ndim < 2 or t.shape[-1] != t.shape[-2]:
        raise ValueError(f"fabric must have shape [..., D, D], got {t.shape}")
    dim = t.shape[-1]
    sym = 0.5 * (t + np.swapaxes(t, -1, -2))
    dev = sym - np.trace(sym, axis1=-2, axis2=-1)[..., None, None] / dim * np.eye(dim)
    return np.sqrt(dim / (dim - 1.0) * np.sum(dev * dev, axis=(-2, -1)))


@dataclass
class Anisotropy:
    """Fourier anisotropies of a 2D contact set (module docstring); angles in [0, pi) rad.

    Attributes
    ----------
    a_c, theta_c, a_n, theta_n, a_t, theta_t : float
    f_mean : float
        ``fbar_n`` of the Fourier form (N).
    method : str
        ``"tensor"``, ``"tensor-first-order"`` or ``"histogram"``.
    histograms : dict
        For ``"histogram"``: ``theta`` (bin centres, rad), ``P`` (density over the
        full circle, 1/rad), ``f_n`` and ``f_t`` (mean forces per bin, N; NaN in
        empty bins), ``counts``.
    """

    a_c: float
    theta_c: float
    a_n: float
    theta_n: float
    a_t: float
    theta_t: float
    f_mean: float
    method: str
    histograms: dict = field(default_factory=dict)


def _dev2(t):
    """Complex deviator ``(T_xx - T_yy)/2 + i (T_xy + T_yx)/2`` of a 2D tensor."""
    return 0.5 * (t[0, 0] - t[1, 1]) + 0.5j * (t[0, 1] + t[1, 0])


def _polar(z):
    """Amplitude and angle in [0, pi) of ``a exp(2 i theta)``."""
    return float(abs(z)), float(np.mod(0.5 * np.angle(z), np.pi))


def _check_2d(n):
    if n.shape[1] != 2:
        raise ValueError(f"Fourier anisotropies are defined for 2D contacts, got D = {n.shape[1]}")


def anisotropy_tensor(source, forces=None, *, first_order=False, exclude_walls=True):
    """Anisotropies from the fabric and force tensors.

    The Fourier forms give, exactly, with ``u = a_c e^{2i theta_c}``,
    ``v = a_n e^{2i theta_n}``, ``w = a_t e^{2i theta_t}`` and ``dev(T) =
    (T_xx - T_yy)/2 + i T_xy``: ``dev F = u/4`` (tr F = 1), ``dev chi^n = fbar (u + v)/4``,
    ``tr chi^n = fbar (1 + Re(u v*)/2)``, ``dev sym chi^t = fbar w / 4``. These are
    solved for ``fbar``, ``v`` and ``w``. ``first_order=True`` instead uses seed 004's
    linearised expressions below eq. 14, ``a_c = 2(F_1 - F_2)``,
    ``a_n = 2(chi_1 - chi_2)/(chi_1 + chi_2) - a_c`` (eigenvalues of chi^n) and
    likewise ``a_t = 2(chi_1 - chi_2)/(chi_1 + chi_2) - a_c - a_n`` for
    ``chi = chi^n + sym chi^t``, with ``fbar = tr chi^n``; they differ from the exact
    values at second order in the anisotropies.

    Parameters
    ----------
    source : array_like [c, 2], Contacts or Snapshot
        Contact normals, or contacts.
    forces : array_like [c, 2], optional
        Force vectors (by i on j) when ``source`` is an array of normals.
    first_order : bool
    exclude_walls : bool
        For Contacts/Snapshot input: drop wall contacts (:func:`select_contacts`).

    Returns
    -------
    Anisotropy
    """
    n, f = _contact_arrays(source, forces, exclude_walls)
    _check_2d(n)
    fab = fabric_tensor(n)
    chi_n, chi_t = force_tensors(n, f)
    chi_ts = 0.5 * (chi_t + chi_t.T)
    u = 4.0 * _dev2(fab)
    a_c, theta_c = _polar(u)
    if first_order:
        fbar = float(np.trace(chi_n))
        a_n = 4.0 * abs(_dev2(chi_n)) / np.trace(chi_n) - a_c
        a_nt = 4.0 * abs(_dev2(chi_n + chi_ts)) / np.trace(chi_n + chi_ts)
        theta_n = _polar(_dev2(chi_n))[1]
        theta_t = _polar(_dev2(chi_ts))[1]
        return Anisotropy(a_c, theta_c, float(a_n), theta_n, float(a_nt - a_c - a_n), theta_t, fbar,
                          "tensor-first-order")
    d_n = _dev2(chi_n)
    fbar = (np.trace(chi_n) - 2.0 * (u * np.conj(d_n)).real) / (1.0 - 0.5 * abs(u) ** 2)
    a_n, theta_n = _polar(4.0 * d_n / fbar - u)
    a_t, theta_t = _polar(4.0 * _dev2(chi_ts) / fbar)
    return Anisotropy(a_c, theta_c, a_n, theta_n, a_t, theta_t, float(fbar), "tensor")


def _bin_basis(edges):
    """Bin averages of (1, cos 2 theta, sin 2 theta) over each bin [e_k, e_k+1]: [b, 3]."""
    width = np.diff(edges)
    lo, hi = edges[:-1], edges[1:]
    cos_avg = (np.sin(2 * hi) - np.sin(2 * lo)) / (2 * width)
    sin_avg = (np.cos(2 * lo) - np.cos(2 * hi)) / (2 * width)
    return np.stack((np.ones_like(width), cos_avg, sin_avg), axis=1)


def anisotropy_histogram(source, forces=None, *, n_bins=36, exclude_walls=True):
    """Anisotropies by linear least-squares fits of angular histograms (seed 002 eq. 5).

    Contact angles ``theta = atan2(n_y, n_x) mod pi`` are binned into ``n_bins``
    equal bins over [0, pi); the histogram density, the mean normal force and the
    mean tangential force per bin are fitted with ``A + B cos 2 theta + C sin 2 theta``
    whose basis functions are averaged over each bin (so binning introduces no
    bias in the amplitudes). Then ``a_c = |B + iC| / A`` of the density;
    ``fbar = A``, ``a_n = |B + iC| / A`` of ``f_n``; ``a_t = |B + iC| / fbar`` and
    ``2 theta_t = atan2(B, -C)`` of ``f_t``. Empty bins are left out of the force fits.

    Parameters
    ----------
    source, forces, exclude_walls
        As in :func:`anisotropy_tensor`.
    n_bins : int
        Number of bins over [0, pi) (>= 4).

    Returns
    -------
    Anisotropy
        With the histograms.
    """
    n, f = _contact_arrays(source, forces, exclude_walls)
    _check_2d(n)
    if int(n_bins) < 4:
        raise ValueError(f"n_bins must be >= 4, got {n_bins!r}")
    edges = np.linspace(0.0, np.pi, int(n_bins) + 1)
    theta = np.mod(np.arctan2(n[:, 1], n[:, 0]), np.pi)
    k = np.minimum((theta / np.pi * n_bins).astype(int), n_bins - 1)
    counts = np.bincount(k, minlength=n_bins)
    fn = np.sum(f * n, axis=1)
    ft = f[:, 1] * n[:, 0] - f[:, 0] * n[:, 1]
    with np.errstate(invalid="ignore", divide="ignore"):
        mean_fn = np.bincount(k, weights=fn, minlength=n_bins) / counts
        mean_ft = np.bincount(k, weights=ft, minlength=n_bins) / counts
    density = counts / (len(n) * np.diff(edges)) / 2.0
    basis = _bin_basis(edges)
    full = counts > 0
    if full.sum() < 3:
        raise ValueError("anisotropy_histogram: fewer than 3 non-empty bins")

    def fit(y, rows):
        return np.linalg.lstsq(basis[rows], y[rows], rcond=None)[0]

    a0, b, c = fit(density, np.ones(n_bins, dtype=bool))
    a_c, theta_c = _polar((b + 1j * c) / a0)
    fbar, b, c = fit(mean_fn, full)
    a_n, theta_n = _polar((b + 1j * c) / fbar)
    _, b, c = fit(mean_ft, full)
    a_t = float(abs(b + 1j * c) / fbar)
    theta_t = float(np.mod(0.5 * np.arctan2(b, -c), np.pi))
    hist = {"theta": 0.5 * (edges[1:] + edges[:-1]), "P": density, "f_n": mean_fn, "f_t": mean_ft, "counts": counts}
    return Anisotropy(a_c, theta_c, a_n, theta_n, a_t, theta_t, float(fbar), "histogram", hist)


def friction_estimates(anisotropy):
    """Friction coefficients predicted by the anisotropies.

    Returns
    -------
    dict
        ``mu_star = (a_c + a_n + a_t)/2`` (seed 002 eq. 6) and
        ``mu_harmonic = (a_c |sin 2 theta_c| + a_n |sin 2 theta_n|)/2`` (seed 004 eq. 15).
    """
    a = anisotropy
    return {"mu_star": 0.5 * (a.a_c + a.a_n + a.a_t),
            "mu_harmonic": 0.5 * (a.a_c * abs(np.sin(2 * a.theta_c)) + a.a_n * abs(np.sin(2 * a.theta_n)))}
