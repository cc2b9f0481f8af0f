"""Eigen-analysis of stress and strain-rate tensors.

This module owns the scalar descriptors the papers extract from a stress tensor
(pressure, deviator, shear stress, principal values and directions, shape factor,
normal-stress difference, Mohr-Coulomb angle) and from a strain-rate tensor
(shear rate, compressive / tensile / neutral eigen-directions, shear-plane tilt).
Every function is vectorised over leading axes: a tensor ``[D, D]``, a profile
``[g, D, D]`` or a map ``[gr, gz, D, D]``.

Conventions: stresses are compressive-positive (as :mod:`micromacro.cg` returns
them) and only their symmetric part is analysed; the strain rate is
``D = (L + L^T)/2`` with ``L[a, b] = dV_a/dx_b`` (extension positive), so the
*compressive* direction of seed 003 (loading of contacts) is the eigenvector of
the most negative eigenvalue of ``D``.
"""
from dataclasses import dataclass

import numpy as np


def _square(t, name):
    t = np.asarray(t, dtype=np.float64)
    if t.ndim < 2 or t.shape[-1] != t.shape[-2] or t.shape[-1] not in (2, 3):
        raise ValueError(f"{name} must have shape [..., D, D] with D = 2 or 3, got {t.shape}")
    return t


def _sym(t):
    return 0.5 * (t + np.swapaxes(t, -1, -2))


def _eigh(t):
    """Eigenvalues ascending [..., D] and eigenvectors (columns) of a symmetric tensor; NaN where not finite."""
    ok = np.all(np.isfinite(t), axis=(-2, -1))
    vals, vecs = np.linalg.eigh(np.where(ok[..., None, None], t, 0.0))
    vals = np.where(ok[..., None], vals, np.nan)
    vecs = np.where(ok[..., None, None], vecs, np.nan)
    return vals, vecs


@dataclass
class StressAnalysis:
    """Descriptors of a stress tensor (each an array over the leading axes).

    Attributes
    ----------
    p : ndarray
        Pressure ``tr(sigma)/D`` (Pa).
    eigenvalues : ndarray [..., D]
        Principal stresses, descending: ``sigma_max, (sigma_0,) sigma_min`` (Pa).
    directions : ndarray [..., D, D]
        Principal directions, ``directions[..., :, k]`` for ``eigenvalues[..., k]``.
    sigma_D : ndarray
        Deviator stress. 3D: ``sqrt((s_max - s_min)^2 + (s_max - s_0)^2 + (s_0 - s_min)^2)/sqrt(6)``
        (seed 000 eq. 4); 2D: ``q = (s_1 - s_2)/2``, what the 3D form gives for a
        planar tensor with ``s_0 = (s_max + s_min)/2`` (seed 000, footnote 2).
    s_D : ndarray
        ``sigma_D / p``.
    tau : ndarray
        Shear stress on the flow direction ``f``: ``sqrt(sum_{b != f} sigma_fb^2)``
        (``|sigma_xy|`` in plane shear, ``sqrt(sigma_rphi^2 + sigma_zphi^2)`` in the
        split-bottom cell, seed 000 eq. 3).
    mu : ndarray
        ``|sigma_fg| / sigma_gg`` (seed 004 eq. 3) with ``g`` the gradient axis.
    mu_p : ndarray
        ``tau / p``.
    delta : ndarray
        Normal-stress difference ``(sigma_ff - sigma_gg) / (2 sigma_gg)``.
    sin_phi_star : ndarray
        ``q / p'`` with ``q = (s_max - s_min)/2``, ``p' = (s_max + s_min)/2`` (seed 004 eq. 4).
    lambda_sigma : ndarray
        Shape factor ``sigma_0 / sigma_max`` (3D; NaN in 2D).
    theta_sigma : ndarray
        Angle of the major principal direction in the (f, g) plane, in [0, pi) (rad).
    """

    p: np.ndarray
    eigenvalues: np.ndarray
    directions: np.ndarray
    sigma_D: np.ndarray
    s_D: np.ndarray
    tau: np.ndarray
    mu: np.ndarray
    mu_p: np.ndarray
    delta: np.ndarray
    sin_phi_star: np.ndarray
    lambda_sigma: np.ndarray
    theta_sigma: np.ndarray


def stress_analysis(sigma, flow_axis=0, gradient_axis=1):
    """Eigen-analysis of stress tensors (symmetric part).

    Parameters
    ----------
    sigma : array_like [..., D, D]
        Compressive-positive stress (Pa), D = 2 or 3.
    flow_axis, gradient_axis : int
        Component indices of the flow (velocity) and gradient directions: (0, 1)
        for plane shear (x, y); (1, 0) for the split-bottom (r, phi, z) basis.

    Returns
    -------
    StressAnalysis
    """
    sig = _sym(_square(sigma, "sigma"))
    dim = sig.shape[-1]
    f, g = int(flow_axis), int(gradient_axis)
    if not (0 <= f < dim and 0 <= g < dim and f != g):
        raise ValueError(f"flow_axis and gradient_axis must be distinct in [0, {dim}), got {flow_axis}, {gradient_axis}")
    vals, vecs = _eigh(sig)
    vals, vecs = vals[..., ::-1], vecs[..., ::-1]
    s_max, s_min = vals[..., 0], vals[..., -1]
    p = np.trace(sig, axis1=-2, axis2=-1) / dim
    q = 0.5 * (s_max - s_min)
    if dim == 3:
        s_0 = vals[..., 1]
        sigma_D = np.sqrt((s_max - s_min) ** 2 + (s_max - s_0) ** 2 + (s_0 - s_min) ** 2) / np.sqrt(6.0)
        lam = s_0 / s_max
    else:
        sigma_D = q
        lam = np.full(p.shape, np.nan)
    others = [b for b in range(dim) if b != f]
    tau = np.sqrt(np.sum(sig[..., f, others] ** 2, axis=-1))
    with np.errstate(invalid="ignore", divide="ignore"):
        s_gg = sig[..., g, g]
        return StressAnalysis(
            p=p, eigenvalues=vals, directions=vecs, sigma_D=sigma_D, s_D=sigma_D / p, tau=tau,
            mu=np.abs(sig[..., f, g]) / s_gg, mu_p=tau / p, delta=(sig[..., f, f] - s_gg) / (2.0 * s_gg),
            sin_phi_star=q / (0.5 * (s_max + s_min)), lambda_sigma=lam,
            theta_sigma=np.mod(np.arctan2(vecs[..., g, 0], vecs[..., f, 0]), np.pi),
        )


def shear_rate(strain_rate):
    """Scalar shear rate ``gdot = sqrt(2 D':D')`` (1/s), ``D'`` the deviator of the strain rate.

    Equals the imposed rate ``gdot`` of simple shear ``V_x = gdot y`` and
    ``sqrt(gdot_r^2 + gdot_z^2)`` for ``V_phi(r, z)`` (seed 001 eq. 1, whose
    ``gdot_r = dV_phi/dr - V_phi/r``, ``gdot_z = dV_phi/dz`` are twice the
    tensor components ``D_rphi``, ``D_zphi``).

    Parameters
    ----------
    strain_rate : array_like [..., D, D]

    Returns
    -------
    ndarray [...]
    """
    d = _sym(_square(strain_rate, "strain_rate"))
    dim = d.shape[-1]
    dev = d - np.trace(d, axis1=-2, axis2=-1)[..., None, None] / dim * np.eye(dim)
    return np.sqrt(2.0 * np.sum(dev * dev, axis=(-2, -1)))


def strain_rate_directions(strain_rate):
    """Compressive, tensile and neutral eigen-directions of a strain-rate tensor (seed 003, sec. C).

    Parameters
    ----------
    strain_rate : array_like [..., D, D]
        ``D = (L + L^T)/2`` (extension positive).

    Returns
    -------
    dict
        ``"compressive"``: unit eigenvector of the most negative eigenvalue (contacts
        loading); ``"tensile"``: of the most positive; ``"neutral"`` (3D only): of the
        intermediate one (zero in simple shear); each ``[..., D]``; ``"eigenvalues"``
        ``[..., D]`` ascending (1/s).
    """
    vals, vecs = _eigh(_sym(_square(strain_rate, "strain_rate")))
    out = {"eigenvalues": vals, "compressive": vecs[..., :, 0], "tensile": vecs[..., :, -1]}
    if vals.shape[-1] == 3:
        out["neutral"] = vecs[..., :, 1]
    return out


def shear_plane_tilt(strain_rate, flow_axis=1, reference_axis=0):
    """Tilt of the shear plane from the strain-rate eigenvectors (seed 001: ``theta = arccos(gdot_r/gdot)``).

    In simple shear ``D = (gdot/2)(e_f g + g e_f)`` the eigenvectors of the extreme
    eigenvalues are ``(e_f +- g)/sqrt 2``; their sum and difference give the flow
    direction ``e_f`` (the one closer to the flow axis) and the shear-plane normal
    ``g``, signed so that ``g . D e_f >= 0``. The tilt is the angle between ``g``
    and the reference axis. For ``V_phi(r, z)`` in the (r, phi, z) basis this is
    ``arccos(gdot_r / gdot)`` with ``g = (gdot_r, 0, gdot_z)/gdot``.

    Parameters
    ----------
    strain_rate : array_like [..., D, D]
    flow_axis : int
        Component index of the flow direction (1 = phi in (r, phi, z)).
    reference_axis : int
        Component index the tilt is measured from (0 = r).

    Returns
    -------
    tilt : ndarray [...]
        Angle in [0, pi] (rad); NaN where the strain rate vanishes.
    normal : ndarray [..., D]
        Shear-plane normal ``g``.
    """
    d = _sym(_square(strain_rate, "strain_rate"))
    dim = d.shape[-1]
    if not (0 <= flow_axis < dim and 0 <= reference_axis < dim):
        raise ValueError(f"flow_axis and reference_axis must lie in [0, {dim}), got {flow_axis}, {reference_axis}")
    vals, vecs = _eigh(d)
    n_plus, n_minus = vecs[..., :, -1], vecs[..., :, 0]
    u1 = (n_plus + n_minus) / np.sqrt(2.0)
    u2 = (n_plus - n_minus) / np.sqrt(2.0)
    u1_is_flow = np.abs(u1[..., flow_axis]) >= np.abs(u2[..., flow_axis])
    normal = np.where(u1_is_flow[..., None], u2, u1)
    sign = np.sign(np.einsum("...a,...a->...", normal, d[..., :, flow_axis]))
    normal = normal * np.where(sign == 0.0, 1.0, sign)[..., None]
    degenerate = ~(np.abs(vals[..., -1] - vals[..., 0]) > 1e-12 * np.nanmax(np.abs(vals), axis=-1, initial=0.0))
    normal = np.where(degenerate[..., None], np.nan, normal)
    return np.arccos(np.clip(normal[..., reference_axis], -1.0, 1.0)), normal
