"""Dense random packings in a periodic box, for the engine's tests and benchmarks.

This module owns one simple protocol, not the study's packing generation (that is
:mod:`micromacro.packing`): grains are placed uniformly at random in a periodic box sized for
the target packing fraction, with radii scaled down, then the radii are grown in stages to
their final size while frictionless, strongly damped dynamics (velocities quenched between
short chunks) removes the overlaps. Deterministic for a given seed.
"""
import numpy as np


def box_for(radius, dim, phi, aspect=None):
    """Box lengths [dim] holding grains of ``radius`` at packing fraction ``phi``."""
    vol = np.pi * radius**2 if dim == 2 else 4.0 / 3.0 * np.pi * radius**3
    total = vol.sum() / phi
    a = np.ones(dim) if aspect is None else np.asarray(aspect, dtype=np.float64)
    return a * (total / np.prod(a)) ** (1.0 / dim)


def random_packing(n, dim, phi, seed=0, diameters=(0.8, 1.2), aspect=None, kn=1e4, stages=8, steps=200):
    """A relaxed random packing of ``n`` grains at packing fraction ``phi`` in a periodic box.

    Parameters
    ----------
    n, dim : int
    phi : float
        Area (2D) or volume (3D) fraction.
    seed : int
        Seed of ``numpy.random.default_rng``.
    diameters : (float, float)
        Diameters are uniform in this range.
    aspect : sequence of float [dim], optional
        Box aspect ratios (default cubic).
    kn : float
        Stiffness used for the relaxation (density 1).
    stages, steps : int
        Radius-growth stages and steps per stage.

    Returns
    -------
    x : ndarray [n, dim]
        Positions in ``[0, L)``.
    radius : ndarray [n]
    length : ndarray [dim]
        Box lengths.
    """
    from micromacro.dem.contacts import ContactModel
    from micromacro.dem.simulation import Simulation
    from micromacro.dem.space import Box
    from micromacro.dem.state import Particles

    rng = np.random.default_rng(seed)
    radius = 0.5 * rng.uniform(diameters[0], diameters[1], n)
    length = box_for(radius, dim, phi, aspect)
    x = rng.uniform(0.0, 1.0, (n, dim)) * length
    box = Box(np.zeros(dim), length, (True,) * dim)
    model = ContactModel(kn, restitution=0.1, mu=0.0, tangential="none")

    def quench(sim):
        sim._ps.v[:] *= 0.5

    for s in np.linspace(0.7, 1.0, stages):
        sim = Simulation(Particles.create(x, radius * s, 1.0, rotation=False), box, model, max_overlap=1.0, n_c=30)
        sim.run(steps, every=10, callback=quench)
        x = sim.snapshot().x
    sim = Simulation(Particles.create(x, radius, 1.0, rotation=False), box, model, max_overlap=1.0, n_c=30)
    sim.run(2 * steps, every=10, callback=quench)
    return sim.snapshot().x, radius, length
