"""``micromacro bench``: speed of the DEM engine on the reference scenes R2 and R3 (issue 3).

R2: 2D, N = 4 000 and 16 000 disks (mass rho pi r^2), Lees–Edwards periodic box at area
fraction 0.82, steady shear at gamma_dot = 0.1; R3: 3D, N = 8 000 spheres at volume fraction
0.62, same shear. Reduced units: d = 1, rho = 1, k_n = 1e4, k_t = 0.5 k_n, mu_c = 0.4, e = 0.1,
diameters uniform in [0.8, 1.2], dt = t_c / 50 of two mean (d = 1) grains, skin 0.2 d. The
damping is LAMMPS's ``gran/hooke/history`` one (a rate per effective mass, ``damping="rate"``,
set from e for the mean pair, seen by the dashpots at the half-step velocity,
``dashpot_velocity="half"``) so that ``benchmarks/`` compares the same physics. Timing starts
after two strain units of shear (the sheared state is cached under
``~/.cache/micromacro/bench`` unless ``--fresh``) and covers the next 20 000 steps.

One line per scene: N, steps, wall time, particle-steps/s and the state check (p, mu = -sigma_xy/p,
Z = 2 N_c / N; LAMMPS: p ~ 60, mu ~ 0.276, Z ~ 3.36 for R2). The last line is
``particle-steps/s: <value>`` for R2 at N = 4 000 on ``NUMBA_NUM_THREADS`` threads.
``micromacro bench cg`` runs the coarse-graining benchmark instead.
"""
import argparse
import os
import sys
import time
from pathlib import Path

import numpy as np

KN, KT_RATIO, MU, E, RATE, SKIN = 1e4, 0.5, 0.4, 0.1, 0.1, 0.2
SCENES = {"R2-4000": (2, 4000, 0.82), "R2-16000": (2, 16000, 0.82), "R3-8000": (3, 8000, 0.62)}


def reference_dt(dim):
    """dt = t_c / 50 for two grains of diameter 1 (rho = 1) and the reference mass m_ref."""
    from micromacro.dem import collision_time

    m = np.pi / 4 if dim == 2 else np.pi / 6
    return collision_time(KN, m / 2, E) / 50.0, m / 2


def model(dim):
    from micromacro.dem import ContactModel

    return ContactModel(KN, kt_ratio=KT_RATIO, restitution=E, mu=MU, damping="rate", m_ref=reference_dt(dim)[1],
                        dashpot_velocity="half")


def _cache_dir():
    base = Path(os.environ.get("XDG_CACHE_HOME", Path.home() / ".cache"))
    return base / "micromacro" / "bench"


def sheared_state(name, strain=2.0, seed=0, fresh=False, log=print, rebuild_rule="absolute"):
    """A Simulation of scene ``name`` after ``strain`` units of steady shear (cached on disk).

    ``rebuild_rule`` of the returned simulation: ``"absolute"`` (default) is LAMMPS's
    neighbour-list cadence (rebuild when a grain moved half the skin), which the comparison
    with LAMMPS must share; ``"affine"`` is the engine's own (displacements about the streaming
    profile, fewer rebuilds, same physics).
    """
    from micromacro.dem import Simulation
    from micromacro.dem.simulation import STATE_VERSION

    path = _cache_dir() / f"{name}-strain{strain:g}-seed{seed}-v{STATE_VERSION}.npz"
    if not path.exists() or fresh:
        _prepare(name, strain, seed, path, log)
    with np.load(path, allow_pickle=False) as z:
        state = {k: (z[k] if z[k].ndim else z[k].item()) for k in z.files}
    state["rebuild_rule"] = rebuild_rule
    return Simulation.from_state(state)


def _prepare(name, strain, seed, path, log):
    """Shear a random packing of scene ``name`` for ``strain`` units and save its state at ``path``."""
    from micromacro.dem import Box, Particles, Simulation
    from micromacro.dem.prepare import random_packing

    dim, n, phi = SCENES[name]
    dt, _ = reference_dt(dim)
    t0 = time.perf_counter()
    x, r, L = random_packing(n, dim, phi, seed=seed)
    v = np.zeros_like(x)
    v[:, 0] = RATE * (x[:, 1] - 0.5 * L[1])
    p = Particles.create(x, r, 1.0, v=v)
    sim = Simulation(p, Box(np.zeros(dim), L, (True,) * dim, le_rate=RATE), model(dim), dt=dt, skin=SKIN,
                     max_overlap=0.2)
    sim.run(int(round(strain / RATE / dt)), every=5000)
    log(f"# {name}: prepared {strain:g} strain units in {time.perf_counter() - t0:.1f} s")
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + f".tmp{os.getpid()}.npz")
    np.savez(tmp, **sim.get_state())
    os.replace(tmp, path)


def state_check(sim):
    """(p, mu, Z) of the current state: p = tr(sigma)/dim, mu = -sym(sigma_xy)/p, Z = 2 N_c / N."""
    m = sim.measure()
    s = m["stress"]
    p = np.trace(s) / s.shape[0]
    return p, -0.5 * (s[0, 1] + s[1, 0]) / p, 2.0 * m["n_contacts"] / sim.n


def time_scene(name, steps, strain=2.0, fresh=False, log=print, rebuild_rule="absolute"):
    """Run ``steps`` timed steps of scene ``name``; returns a dict of figures."""
    sim = sheared_state(name, strain, fresh=fresh, log=log, rebuild_rule=rebuild_rule)
    sim.run(10)  # loads / compiles the kernels outside the timing
    state_check(sim)
    checks = []
    every = max(steps // 10, 1)
    b0 = sim.n_builds
    t0, c0 = time.perf_counter(), time.process_time()
    sim.run(steps, every=every, callback=lambda s: checks.append(state_check(s)))
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    p, mu, z = np.mean(checks, axis=0)
    return {"scene": name, "n": sim.n, "steps": steps, "wall": wall, "rate": sim.n * steps / wall, "p": p, "mu": mu,
            "Z": z, "builds": sim.n_builds - b0, "cpu": cpu}


def main(argv=None):
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv and argv[0] == "cg":
        from micromacro.cg.bench import main as cg_main

        return cg_main(argv[1:])
    ap = argparse.ArgumentParser(prog="micromacro bench", description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="fewer steps (0.2 strain of preparation, 2000 timed steps)")
    ap.add_argument("--steps", type=int, default=None, help="timed steps (default 20000, quick 2000)")
    ap.add_argument("--scenes", default=",".join(SCENES), help="comma-separated subset of " + ",".join(SCENES))
    ap.add_argument("--fresh", action="store_true", help="re-prepare the sheared states instead of using the cache")
    ap.add_argument("--rebuild", choices=("absolute", "affine"), default="absolute",
                    help="neighbour-list rebuild rule: absolute = LAMMPS's cadence (default), affine = the engine's own")
    a = ap.parse_args(argv)
    import numba

    steps = a.steps or (2000 if a.quick else 20000)
    strain = 0.2 if a.quick else 2.0
    names = [s for s in a.scenes.split(",") if s]
    for s in names:
        if s not in SCENES:
            ap.error(f"unknown scene {s}")
    print(f"# micromacro bench: {numba.get_num_threads()} thread(s), {steps} timed steps after {strain:g} strain units, "
          f"{a.rebuild} rebuild rule")
    results = {}
    for name in names:
        r = time_scene(name, steps, strain, a.fresh, rebuild_rule=a.rebuild)
        results[name] = r
        print(f"{name}: N={r['n']} steps={r['steps']} wall={r['wall']:.2f}s particle-steps/s={r['rate']:.4g} "
              f"p={r['p']:.2f} mu={r['mu']:.3f} Z={r['Z']:.2f} builds={r['builds']} cpu={r['cpu']:.2f}s", flush=True)
    if "R2-4000" in results:
        print(f"particle-steps/s: {results['R2-4000']['rate']:.4g}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
