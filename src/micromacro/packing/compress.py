"""Compression of a loose cell to its load: the packing protocol of both plane-shear scenes.

Three phases, each stopped at ``max_time`` if not done (reported in the statistics):

1. frictionless, the top wall is driven down at ``speed`` · sqrt(P/ρ) (a quasistatic rate, no
   impact) until its contact force reaches the load P·L;
2. frictionless, the top wall's height under the servo at P, critically damped
   (:func:`~micromacro.packing.cell.servo_damping`), until the kinetic energy per grain
   E/N < ``settle_energy`` · P ⟨D⟩² (10⁻⁶: the frictionless network must reach its jammed,
   nearly isostatic state before friction freezes it; stopping at 10⁻⁴ left seed 002's cell
   at Z = 3.33 instead of 3.72, the paper's initial Z being 3.6);
3. only if the model is frictional (μ_c > 0): friction on, until E/N < ``relax_energy`` · P ⟨D⟩².

Compressing frictionless first gives the dense random state (φ ≈ 0.84 for the 2D polydisperse
disks of seeds 002 and 004) rather than a looser frictional one. Rotation follows the state
(no rotational degree of freedom when ``omega`` has no column, as in frictionless seed 004).
"""
import dataclasses

import numpy as np

from .cell import TOP, cell_simulation, servo_damping, width_of


@dataclasses.dataclass(frozen=True)
class Compression:
    """Parameters of the protocol (module docstring).

    Parameters
    ----------
    pressure : float
        Target normal stress P (Pa; 2D: N/m per unit thickness).
    max_time : float
        Longest simulated time of each phase (s).
    speed : float
        Phase-1 wall speed in units of sqrt(P/ρ).
    settle_energy, relax_energy : float
        Phase-2 and phase-3 thresholds on E_kin/N in units of P ⟨D⟩².
    every : int
        Steps between checks.
    """

    pressure: float
    max_time: float
    speed: float = 0.2
    settle_energy: float = 1e-6
    relax_energy: float = 1e-7
    every: int = 1000


def _relax(sim, limit, max_time, progress, every):
    """Run until the kinetic energy (J/m) falls below ``limit`` with contacts present, or ``max_time``."""
    t_end = sim.t + max_time
    while sim.t < t_end:
        sim.run(every)
        progress(sim)
        m = sim.measure()
        if m["kinetic_energy"] + m["rotational_energy"] < limit and m["n_contacts"] > 0:
            return True
    return False


def compress(state, density, model, protocol, progress=lambda sim: None, **options):
    """Compress the loose cell ``state`` (:func:`~micromacro.packing.cell.loose_cell`) to P.

    Parameters
    ----------
    state : Snapshot
    density : float
        ρ (kg/m³).
    model : micromacro.dem.ContactModel
        The final contact law; phases 1–2 use it with μ_c = 0.
    protocol : Compression
    progress : callable
        ``progress(sim)`` after every check.
    **options
        ``n_c``, ``skin``, ``max_overlap`` of the simulations.

    Returns
    -------
    sim : micromacro.dem.Simulation
        The relaxed packing under the servo (its :meth:`snapshot` is the artifact).
    stats : dict
        ``compressed``, ``settled``, ``relaxed`` (phase done before ``max_time``; ``relaxed``
        is None for a frictionless model), ``steps`` (all phases), ``n_grains``.
    """
    free = state.group < 0
    n = int(np.count_nonzero(free))
    d_mean = 2 * state.radius[free].mean()
    load = protocol.pressure * width_of(state)
    energy_unit = n * protocol.pressure * d_mean**2
    frictionless = dataclasses.replace(model, mu=0.0)
    speed = protocol.speed * np.sqrt(protocol.pressure / density)
    sim = cell_simulation(state, density, frictionless, (0.0, -speed), **options)
    compressed = False
    while sim.t < protocol.max_time and not compressed:
        sim.run(protocol.every)
        progress(sim)
        compressed = sim.measure()["wall_force"][TOP][1] >= load
    steps = sim.step
    dense = sim.snapshot()
    damping = servo_damping(dense, density, model.kn)
    sim = cell_simulation(dense, density, frictionless, (0.0, 0.0), load=load, damping=damping, **options)
    settled = _relax(sim, protocol.settle_energy * energy_unit, protocol.max_time, progress, protocol.every)
    relaxed = None
    if model.mu > 0:
        steps += sim.step
        sim = cell_simulation(sim.snapshot(), density, model, (0.0, 0.0), load=load, damping=damping, **options)
        relaxed = _relax(sim, protocol.relax_energy * energy_unit, protocol.max_time, progress, protocol.every)
    stats = dict(compressed=bool(compressed), settled=bool(settled), relaxed=relaxed, steps=steps + sim.step,
                 n_grains=n)
    return sim, stats
