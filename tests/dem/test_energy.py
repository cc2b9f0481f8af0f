"""Validation 2: without damping and friction, energy drift < 1e-4 over 1e4 steps; momentum to round-off.

"Drift" is the secular change (mean of the last 2000 steps minus the first 2000, and the linear
trend over the run); velocity Verlet's bounded fluctuation about the shadow energy is
O((omega dt)^2) and is checked separately (< 5e-4). Contacts opening and closing make the
potential non-smooth, so the energy error random-walks: measured after equilibration, the drift
over 1e4 steps is ~1e-5 at n_c = 100 (used here) and 0.4-1.7e-4 at the default n_c = 50.
"""
import numpy as np

from micromacro.dem import Box, ContactModel, Particles, Simulation


def test_nve_energy_and_momentum(packing2d):
    x, r, L = packing2d
    rng = np.random.default_rng(3)
    v = rng.normal(0.0, 0.3, x.shape)
    p = Particles.create(x, r, 1.0, rotation=False, v=v)
    p.v -= (p.mass[:, None] * p.v).sum(0) / p.mass.sum()
    model = ContactModel(1e4, restitution=1.0, mu=0.0, damping="none", tangential="none")
    sim = Simulation(p, Box((0, 0), L, (True, True)), model, max_overlap=0.5, n_c=100)
    sim.run(2000)  # equilibrate: the stored elastic energy thermalises
    energies, momenta = [], []

    def rec(s):
        m = s.measure()
        energies.append(m["kinetic_energy"] + m["elastic_energy"])
        snap = s.snapshot()
        momenta.append((snap.mass[:, None] * snap.v).sum(0))

    rec(sim)
    sim.run(10_000, every=100, callback=rec)
    e = np.array(energies) / energies[0]
    assert sim.measure()["n_contacts"] > 200  # dense: contacts persist (Z > 2)
    # velocity Verlet: bounded O((omega dt)^2) fluctuations (~1e-4 here), no secular drift
    drift = abs(e[-20:].mean() - e[:20].mean())
    slope = np.polyfit(np.arange(e.size), e, 1)[0] * e.size
    assert drift < 1e-4 and abs(slope) < 1e-4
    assert np.abs(e - 1).max() < 5e-4
    pscale = (p.mass * np.linalg.norm(p.v, axis=1)).sum()
    assert np.abs(np.array(momenta)).max() < 1e-12 * pscale
