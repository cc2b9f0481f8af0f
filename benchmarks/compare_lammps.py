"""Run micromacro's engine and LAMMPS on the same sheared states and print the speed ratio.

Usage::

    python benchmarks/compare_lammps.py [--scenes R2-4000,R3-8000] [--steps 20000] [--np 1]
                                        [--lmp /path/to/lmp] [--quick] [--repeat 5]

For each scene the sheared state of ``micromacro bench`` (two strain units, cached) is written
as a LAMMPS data file (triclinic box whose tilt is the Lees–Edwards offset, positions mapped
into the parallelogram, velocities boosted by ``le_rate * L_y / 2`` so that LAMMPS's
``temp/deform`` profile ``le_rate (y - y_lo)`` matches ours), LAMMPS runs ``r2.in`` / ``r3.in``
for the timed steps and the engine runs the same steps from the same state. Printed: both
codes' particle-steps/s, their ratio, and the state checks (p, mu, Z). ``--np 2`` runs LAMMPS
with ``mpirun -np 2`` and the engine with ``NUMBA_NUM_THREADS=2`` (set it in the environment).
Tangential springs start from zero in LAMMPS (a short transient). Exits 0 with a message when
no LAMMPS executable is found.
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent


def find_lammps(explicit=None):
    """Path of a LAMMPS executable, or None."""
    cands = [explicit] if explicit else []
    cands += [os.environ.get("LMP"), "lmp", "lmp_serial", "lmp_mpi", "lmp_stable"]
    for c in cands:
        if c and shutil.which(c):
            return shutil.which(c)
    return None


def write_data(path, snap, le_rate):
    """LAMMPS ``atom_style sphere`` data file of a Snapshot (2D or 3D), Lees–Edwards as tilt."""
    dim = snap.dim
    lo, hi = snap.box_lo, snap.box_hi
    L = hi - lo
    off = snap.le_offset
    tilt = off if off < 0.5 * L[0] else off - L[0]
    x = snap.x.copy()
    s = tilt * (x[:, 1] - lo[1]) / L[1]
    x[:, 0] = lo[0] + s + np.mod(x[:, 0] - lo[0] - s, L[0])
    v = snap.v.copy()
    v[:, 0] += le_rate * 0.5 * L[1]  # Galilean boost: LAMMPS's streaming profile is zero at y_lo
    n = len(x)
    z = np.zeros(n) if dim == 2 else x[:, 2]
    vz = np.zeros(n) if dim == 2 else v[:, 2]
    om = np.zeros((n, 3))
    if snap.omega.shape[1] == 1:
        om[:, 2] = snap.omega[:, 0]
    elif snap.omega.shape[1] == 3:
        om = snap.omega
    zlo, zhi = (-0.5, 0.5) if dim == 2 else (lo[2], hi[2])
    with open(path, "w") as f:
        f.write("micromacro sheared state\n\n")
        f.write(f"{n} atoms\n1 atom types\n\n")
        f.write(f"{lo[0]:.17g} {hi[0]:.17g} xlo xhi\n{lo[1]:.17g} {hi[1]:.17g} ylo yhi\n{zlo:.17g} {zhi:.17g} zlo zhi\n")
        f.write(f"{tilt:.17g} 0 0 xy xz yz\n\nAtoms # sphere\n\n")
        for i in range(n):
            f.write(f"{i + 1} 1 {2 * snap.radius[i]:.17g} 1 {x[i, 0]:.17g} {x[i, 1]:.17g} {z[i]:.17g}\n")
        f.write("\nVelocities\n\n")
        for i in range(n):
            f.write(f"{i + 1} {v[i, 0]:.17g} {v[i, 1]:.17g} {vz[i]:.17g} {om[i, 0]:.17g} {om[i, 1]:.17g} {om[i, 2]:.17g}\n")


def run_lammps(lmp, name, sim, steps, nproc, workdir):
    from micromacro import bench

    dim = bench.SCENES[name][0]
    data = Path(workdir) / f"{name}.data"
    write_data(data, sim.snapshot(), bench.RATE)
    gn, gt = bench.model(dim).rates(None)
    vars_ = dict(data=str(data), kn=bench.KN, kt=bench.KN * bench.KT_RATIO, gamman=gn, gammat=gt, xmu=bench.MU,
                 dt=sim.dt, skin=bench.SKIN, rate=bench.RATE, steps=steps, thermo=max(steps // 10, 1))
    cmd = [lmp, "-in", str(HERE / ("r2.in" if dim == 2 else "r3.in")), "-log", str(Path(workdir) / f"{name}.log"),
           "-screen", "none"]
    for k, val in vars_.items():
        cmd += ["-var", k, f"{val:.17g}" if isinstance(val, float) else str(val)]
    if nproc > 1:
        # the mpirun beside the LAMMPS executable (the pip wheel brings MPICH's), else the one on PATH
        mpirun = Path(lmp).with_name("mpirun")
        mpirun = str(mpirun) if mpirun.exists() else (shutil.which("mpirun") or "mpirun")
        version = subprocess.run([mpirun, "--version"], capture_output=True, text=True).stdout
        extra = ["--allow-run-as-root", "--oversubscribe"] if "Open MPI" in version else []
        cmd = [mpirun, *extra, "-np", str(nproc)] + cmd
    subprocess.run(cmd, check=True, cwd=workdir)
    log = (Path(workdir) / f"{name}.log").read_text()
    loop = re.findall(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms", log)
    wall, procs, nst, natoms = loop[-1]
    rows = re.findall(r"^\s*(\d+)\s+([-0-9.eE+]+)\s+([-0-9.eE+]+)\s+([-0-9.eE+]+)\s*$", log, re.M)
    vals = np.array([[float(a) for a in r[1:]] for r in rows[1:]]) if len(rows) > 1 else np.full((1, 3), np.nan)
    p, mu, z = vals.mean(axis=0)
    cpu = re.findall(r"([0-9.]+)% CPU use", log)
    cpu = float(cpu[-1]) / 100.0 if cpu else 1.0
    return {"rate": int(natoms) * int(nst) / float(wall), "wall": float(wall), "procs": int(procs), "p": p, "mu": mu, "Z": z,
            "cpu_frac": cpu}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scenes", default="R2-4000,R3-8000")
    ap.add_argument("--steps", type=int, default=20000)
    ap.add_argument("--np", type=int, default=1, help="LAMMPS MPI ranks (the engine uses NUMBA_NUM_THREADS)")
    ap.add_argument("--lmp", default=None, help="LAMMPS executable (default: lmp, lmp_serial, lmp_mpi on PATH)")
    ap.add_argument("--quick", action="store_true", help="0.2 strain of preparation and 2000 steps")
    ap.add_argument("--repeat", type=int, default=1,
                    help="alternate the two codes this many times per scene and print the median ratio (the "
                         "machine's speed drifts between runs; alternating exposes both codes to the same drift)")
    a = ap.parse_args(argv)
    lmp = find_lammps(a.lmp)
    if lmp is None:
        print("compare_lammps: no LAMMPS executable found (lmp, lmp_serial, lmp_mpi or $LMP); skipping")
        return 0
    import numba

    from micromacro import bench

    steps = 2000 if a.quick else a.steps
    strain = 0.2 if a.quick else 2.0
    print(f"# LAMMPS: {lmp} on {a.np} rank(s); micromacro on {numba.get_num_threads()} thread(s); {steps} steps")
    with tempfile.TemporaryDirectory() as work:
        for name in a.scenes.split(","):
            sim = bench.sheared_state(name, strain)
            ratios = []
            for _ in range(a.repeat):
                lm = run_lammps(lmp, name, sim, steps, a.np, work)
                ours = bench.time_scene(name, steps, strain)
                ratios.append(ours["rate"] / lm["rate"])
                print(f"{name}: LAMMPS {lm['rate']:.4g} particle-steps/s (p={lm['p']:.2f} mu={lm['mu']:.3f} "
                      f"Z={lm['Z']:.2f}) | micromacro {ours['rate']:.4g} (p={ours['p']:.2f} mu={ours['mu']:.3f} "
                      f"Z={ours['Z']:.2f}) | ratio {ratios[-1]:.2f}", flush=True)
                if a.np == 1 and numba.get_num_threads() == 1:
                    # on a shared machine: the same figures per CPU second (both single-threaded)
                    lm_cpu = lm["rate"] / lm["cpu_frac"]
                    our_cpu = ours["n"] * ours["steps"] / ours["cpu"]
                    print(f"{name}: per CPU second: LAMMPS {lm_cpu:.4g}, micromacro {our_cpu:.4g}, "
                          f"ratio {our_cpu / lm_cpu:.2f}")
            if a.repeat > 1:
                print(f"{name}: median ratio {np.median(ratios):.2f} over {a.repeat} alternating runs "
                      f"(min {min(ratios):.2f}, max {max(ratios):.2f})", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
