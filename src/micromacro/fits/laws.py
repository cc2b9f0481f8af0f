"""The constitutive laws of the papers as pure numpy functions.

This module owns the mathematics only: each function takes the independent
variable(s) first, then the parameters, and returns an array of the shape of
its inputs (broadcast). No fitting, no bounds, no I/O -- those live in
:mod:`micromacro.fits.models` and :mod:`micromacro.fits.report`. Every
docstring gives the equation, its source (seed file under ``shared/seeds``,
equation number; see ``shared/design/REFERENCE.md``) and the domain on which the
law is finite. Symbols: I inertial number, p* = p d / k_n dimensionless
pressure, l_gamma shear path, r radial position, f* = f / <f> normalised force,
theta contact direction (radians).
"""
import numpy as np
from scipy.special import erf


def mu_I(I, mu_s, mu_2, I0):
    """mu(I) rheology: mu = mu_s + (mu_2 - mu_s) / (1 + I0/I).

    Source: seed 000 eq. 6, seed 002 eq. 8 (mu_g for mu_2), seed 003 eq. 21.
    Written as ``I / (I + I0)`` so that I = 0 gives mu_s without a division
    by zero. Domain: I >= 0.

    Parameters
    ----------
    I : array_like
        Inertial number (dimensionless).
    mu_s : float
        Quasi-static friction, the limit I -> 0.
    mu_2 : float
        Rapid-flow friction, the limit I -> infinity.
    I0 : float
        Inertial number of the cross-over (> 0).
    """
    I = np.asarray(I, dtype=float)
    return mu_s + (mu_2 - mu_s) * I / (I + I0)


def mu_power(I, mu0, a, alpha):
    """Power-law friction: mu = mu0 + a I^alpha.

    Source: seed 004 eq. 10. Domain: I >= 0.

    Parameters
    ----------
    I : array_like
        Inertial number.
    mu0 : float
        Quasi-static friction, the limit I -> 0.
    a : float
        Prefactor.
    alpha : float
        Exponent (> 0).
    """
    return mu0 + a * np.asarray(I, dtype=float) ** alpha


def nu_power(I, nu0, b, beta):
    """Power-law dilatancy: nu = nu0 - b I^beta.

    Source: seed 004 eq. 11. Domain: I >= 0.

    Parameters
    ----------
    I : array_like
        Inertial number.
    nu0 : float
        Solid fraction in the quasi-static limit.
    b : float
        Prefactor.
    beta : float
        Exponent (> 0).
    """
    return nu0 - b * np.asarray(I, dtype=float) ** beta


def mu_I_soft(I, pstar, mu_s, mu_2, I0, pstar0):
    """Softness-corrected rheology: mu(I, p*) = mu(I) [1 - (p*/p*_0)^(1/2)].

    Source: seed 000 eq. 7, with mu(I) of seed 000 eq. 6 (:func:`mu_I`).
    Domain: I >= 0, p* >= 0 (mu > 0 needs p* < p*_0).

    Parameters
    ----------
    I : array_like
        Inertial number.
    pstar : array_like
        Dimensionless pressure p* = p d / k_n.
    mu_s, mu_2, I0 : float
        As in :func:`mu_I`.
    pstar0 : float
        Dimensionless pressure at which softness dominates (> 0).
    """
    return mu_I(I, mu_s, mu_2, I0) * (1.0 - np.sqrt(np.asarray(pstar, dtype=float) / pstar0))


def mu_tail(I, mu0, alpha, Istar):
    """Slow-flow tail: mu(I < I*) = mu0 [1 - alpha ln(I*/I)].

    Source: seed 003 eq. 22 (first paper, after Koval et al. 2009). Only the
    combinations mu0 (1 - alpha ln I*) and mu0 alpha are set by one curve, so a
    single fit needs mu0 fixed (from a :func:`mu_I` fit at the same p*).
    Domain: 0 < I (the law is meant for I <= I*).

    Parameters
    ----------
    I : array_like
        Inertial number.
    mu0 : float
        Quasi-static friction mu_0(p*) at the same pressure.
    alpha : float
        Logarithmic slope (dimensionless).
    Istar : float
        Inertial number below which the tail starts (> 0).
    """
    return mu0 * (1.0 - alpha * np.log(Istar / np.asarray(I, dtype=float)))


def phi_add(I, pstar, phi_c, p_phi, I_phi):
    """Density, additive form: phi = phi_c + p*/p_phi - I/I_phi.

    Source: seed 000 eq. 8. Domain: I >= 0, p* >= 0.

    Parameters
    ----------
    I : array_like
        Inertial number.
    pstar : array_like
        Dimensionless pressure.
    phi_c : float
        Critical solid fraction at vanishing p* and I.
    p_phi : float
        Pressure scale of compression (> 0).
    I_phi : float
        Inertial number scale of dilation (> 0).
    """
    return phi_c + np.asarray(pstar, dtype=float) / p_phi - np.asarray(I, dtype=float) / I_phi


def phi_mult(I, pstar, phi_c, p_phi, I_phi):
    """Density, multiplicative form: phi = phi_c (1 + p*/p_phi)(1 - I/I_phi).

    Source: seed 000 eq. 9 (its p_phi^c, I_phi^c). Domain: I >= 0, p* >= 0.

    Parameters
    ----------
    I, pstar, phi_c, p_phi, I_phi
        As in :func:`phi_add`.
    """
    return phi_c * (1.0 + np.asarray(pstar, dtype=float) / p_phi) * (1.0 - np.asarray(I, dtype=float) / I_phi)


def nu_p(pstar, nu_c, p_nu):
    """Quasi-static density: nu = nu_c + p*/p*_nu.

    Source: seed 003 eq. 18. Domain: p* >= 0.

    Parameters
    ----------
    pstar : array_like
        Dimensionless pressure.
    nu_c : float
        Critical solid fraction at vanishing pressure.
    p_nu : float
        Pressure scale (> 0).
    """
    return nu_c + np.asarray(pstar, dtype=float) / p_nu


def fdev_p(pstar, F_r, p_F, beta):
    """Deviatoric fabric vs pressure: F_dev = F^r [1 - (p*/p*_F)^beta].

    Source: seed 003 eq. 19. Domain: p* >= 0.

    Parameters
    ----------
    pstar : array_like
        Dimensionless pressure.
    F_r : float
        Fabric anisotropy in the rigid limit.
    p_F : float
        Pressure scale (> 0).
    beta : float
        Exponent (> 0).
    """
    return F_r * (1.0 - (np.asarray(pstar, dtype=float) / p_F) ** beta)


def fdev_I(I, F0, F2, I_F0):
    """Deviatoric fabric vs inertial number: F_dev = F0 + (F2 - F0) / (1 + I_F0/I).

    Source: seed 003 eq. 23 (table 3); the form of :func:`mu_I`. Domain: I >= 0.

    Parameters
    ----------
    I : array_like
        Inertial number.
    F0 : float
        Quasi-static fabric anisotropy F_dev^0(p*).
    F2 : float
        Threshold fabric anisotropy F_dev^(2)(p*).
    I_F0 : float
        Cross-over inertial number (> 0).
    """
    return mu_I(I, F0, F2, I_F0)


def fdev_I_p(I, pstar, F_r, p_F, beta, F2, I_F0):
    """Deviatoric fabric over (I, p*): F_dev = F0(p*) + (F2 - F0(p*)) / (1 + I_F0/I), F0(p*) = F_r [1 - (p*/p*_F)^beta].

    Source: seed 003 eq. 23 (table 3's form) with eq. 19's quasistatic F0(p*) (:func:`fdev_I`, :func:`fdev_p`):
    one law over a grid of (I, p*) points. Domain: I >= 0, p* >= 0.

    Parameters
    ----------
    I, pstar : array_like
        Inertial number, dimensionless pressure.
    F_r, p_F, beta : float
        As in :func:`fdev_p`.
    F2, I_F0 : float
        As in :func:`fdev_I` (F2 taken independent of p*).
    """
    return fdev_I(I, fdev_p(pstar, F_r, p_F, beta), F2, I_F0)


def mu_fabric(F_dev, mu_iso, b):
    """Friction from fabric: mu = mu_iso + b F_dev.

    Source: seed 003 eq. 20. Domain: all real F_dev (physically F_dev >= 0).

    Parameters
    ----------
    F_dev : array_like
        Deviatoric fabric anisotropy.
    mu_iso : float
        Friction extrapolated to an isotropic contact network.
    b : float
        Slope.
    """
    return mu_iso + b * np.asarray(F_dev, dtype=float)


def stretched_exp(l, mu, s0, alpha):
    """Anisotropy vs shear path: s_D = mu - (mu - s0) exp(-l^alpha).

    Source: seed 001 eq. 8, the solution of eq. 9; s0 = 0 is the lower bound
    of eq. 6 and alpha = 1 the evolution law of eq. 7. Domain: l >= 0.

    Parameters
    ----------
    l : array_like
        Shear path l_gamma = Delta t gamma_dot (dimensionless).
    mu : float
        Macroscopic friction, the saturation value of s_D = sigma_D / p.
    s0 : float
        Initial anisotropy s_D^0.
    alpha : float
        Stretching exponent (> 0).
    """
    return mu - (mu - s0) * np.exp(-np.asarray(l, dtype=float) ** alpha)


def erf_band(r, Rc, W):
    """Shear-band velocity profile: v_phi / (r Omega) = [1 + erf((r - Rc)/W)] / 2.

    Source: seed 001 (velocity field, Fig. 2), after Fenistein et al. 2004;
    one height z per fit. Domain: all real r.

    Parameters
    ----------
    r : array_like
        Radial position (m).
    Rc : float
        Band centre (m).
    W : float
        Band half-width (m, > 0).
    """
    return 0.5 * (1.0 + erf((np.asarray(r, dtype=float) - Rc) / W))


def force_pdf(f, f0, omega, amplitude):
    """Force distribution tail: P(f*) = amplitude exp(-(f*/f0)^omega).

    Source: seed 003 eq. 9 (second paper, cohesive split bottom).
    Domain: f* >= 0.

    Parameters
    ----------
    f : array_like
        Normalised force f* = f / <f>.
    f0 : float
        Characteristic force (> 0).
    omega : float
        Exponent (> 0).
    amplitude : float
        Normalisation of the density.
    """
    return amplitude * np.exp(-((np.asarray(f, dtype=float) / f0) ** omega))


def fourier_contact(theta, a_c, theta_c):
    """Contact-orientation density: P(theta) = [1 + a_c cos 2(theta - theta_c)] / (2 pi).

    Source: seed 002 eq. 5a, seed 004 eq. 12 (the seed text prints cos^2 for
    cos 2). Domain: all real theta (radians, pi-periodic).

    Parameters
    ----------
    theta : array_like
        Contact direction (rad).
    a_c : float
        Contact anisotropy (0 <= a_c <= 1 keeps P >= 0).
    theta_c : float
        Direction of most contacts (rad).
    """
    return (1.0 + a_c * np.cos(2.0 * (np.asarray(theta, dtype=float) - theta_c))) / (2.0 * np.pi)


def fourier_normal(theta, fbar, a_n, theta_n):
    """Mean normal force by direction: f_n(theta) = fbar [1 + a_n cos 2(theta - theta_n)].

    Source: seed 002 eq. 5b, seed 004 eq. 12. Domain: all real theta (rad).

    Parameters
    ----------
    theta : array_like
        Contact direction (rad).
    fbar : float
        Mean normal force (N, or 1 for forces normalised by it).
    a_n : float
        Normal-force anisotropy.
    theta_n : float
        Direction of the largest mean normal force (rad).
    """
    return fbar * (1.0 + a_n * np.cos(2.0 * (np.asarray(theta, dtype=float) - theta_n)))


def fourier_tangential(theta, fbar, a_t, theta_t):
    """Mean tangential force by direction: f_t(theta) = -fbar a_t sin 2(theta - theta_t).

    Source: seed 002 eq. 5c. fbar and a_t enter only as a product: fix fbar
    (the f_n fit's). Domain: all real theta (rad).

    Parameters
    ----------
    theta : array_like
        Contact direction (rad).
    fbar : float
        Mean normal force, as in :func:`fourier_normal`.
    a_t : float
        Tangential-force anisotropy.
    theta_t : float
        Direction of the tangential-force modulation (rad).
    """
    return -fbar * a_t * np.sin(2.0 * (np.asarray(theta, dtype=float) - theta_t))
