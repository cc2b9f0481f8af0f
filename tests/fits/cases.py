"""Synthetic datasets with known parameters for every registered law.

Each case gives the law, the true parameters, the sample points, the noise
(one sigma, also passed as yerr) and the values held fixed. The true values are
the papers' (REFERENCE.md); the fits never see them except through the data.
"""
import numpy as np

I = np.geomspace(1e-3, 1.0, 40)
THETA = np.linspace(0.0, np.pi, 36, endpoint=False)


def _grid(a, b):
    """Two x columns covering the product of a and b."""
    A, B = np.meshgrid(a, b)
    return [A.ravel(), B.ravel()]


CASES = {
    "mu_I": dict(params=dict(mu_s=0.15, mu_2=0.42, I0=0.06), x=I, sigma=0.004),
    "mu_power": dict(params=dict(mu0=0.1, a=0.54, alpha=0.52), x=np.geomspace(1e-5, 0.25, 40), sigma=0.003),
    "nu_power": dict(params=dict(nu0=0.8425, b=0.19, beta=0.71), x=np.geomspace(1e-5, 0.25, 40), sigma=0.002),
    "mu_I_soft": dict(params=dict(mu_s=0.15, mu_2=0.42, I0=0.06, pstar0=0.9),
                      x=_grid(np.geomspace(1e-3, 1.0, 15), [1e-3, 0.02, 0.08, 0.2]), sigma=0.003),
    "mu_tail": dict(params=dict(mu0=0.14, alpha=0.05, Istar=0.01), x=np.geomspace(1e-5, 0.01, 30),
                    sigma=0.002, fix=dict(mu0=0.14)),
    "phi_add": dict(params=dict(phi_c=0.65, p_phi=0.48, I_phi=1.2),
                    x=_grid(np.geomspace(1e-3, 0.3, 10), np.geomspace(1e-3, 0.1, 6)), sigma=0.001),
    "phi_mult": dict(params=dict(phi_c=0.648, p_phi=0.33, I_phi=0.85),
                     x=_grid(np.geomspace(1e-3, 0.3, 10), np.geomspace(1e-3, 0.1, 6)), sigma=0.001),
    "nu_p": dict(params=dict(nu_c=0.642, p_nu=0.48), x=np.geomspace(1e-4, 0.05, 30), sigma=0.001),
    "fdev_p": dict(params=dict(F_r=0.12, p_F=26.3, beta=0.5), x=np.geomspace(1e-4, 1.0, 40), sigma=0.001),
    "fdev_I": dict(params=dict(F0=0.1, F2=0.17, I_F0=0.012), x=np.geomspace(1e-4, 0.1, 40), sigma=0.002),
    "fdev_I_p": dict(params=dict(F_r=0.12, p_F=26.3, beta=0.5, F2=0.17, I_F0=0.012),
                     x=_grid(np.geomspace(1e-3, 0.3, 10), [1e-3, 1e-2, 0.1, 1.0]), sigma=0.0005),
    "mu_fabric": dict(params=dict(mu_iso=0.01, b=1.38), x=np.linspace(0.02, 0.2, 40), sigma=0.002),
    "stretched_exp": dict(params=dict(mu=0.15, s0=0.05, alpha=0.5), x=np.geomspace(1e-3, 20.0, 40), sigma=0.003),
    "stretched_exp_lower": dict(params=dict(mu=0.15, s0=0.0, alpha=0.5), x=np.geomspace(1e-3, 20.0, 40),
                                sigma=0.003),
    "erf_band": dict(params=dict(Rc=0.06, W=0.01), x=np.linspace(0.0147, 0.11, 40), sigma=0.01),
    "force_pdf": dict(params=dict(f0=1.4, omega=1.6, amplitude=0.8), x=np.linspace(0.05, 5.0, 50), sigma=0.005),
    "fourier_contact": dict(params=dict(a_c=0.32, theta_c=2.37), x=THETA, sigma=0.003),
    "fourier_normal": dict(params=dict(fbar=1.0, a_n=0.24, theta_n=2.4), x=THETA, sigma=0.01),
    "fourier_tangential": dict(params=dict(fbar=1.0, a_t=0.06, theta_t=2.5), x=THETA, sigma=0.003,
                               fix=dict(fbar=1.0)),
}


def synthetic(name, seed=20240601):
    """(x, y, yerr, fix) of a case, with Gaussian noise from a seeded Generator."""
    from micromacro.fits.models import LAWS

    case = CASES[name]
    law = LAWS[name]
    x = np.array(case["x"], dtype=float)
    xs = [x] if len(law.x) == 1 else list(x)
    clean = law.func(*xs, **case["params"])
    rng = np.random.default_rng(seed)
    y = clean + rng.normal(0.0, case["sigma"], clean.shape)
    return (x if len(law.x) == 1 else xs), y, np.full(clean.shape, case["sigma"]), dict(case.get("fix", {}))
