"""micromacro: granular rheology from soft-particle DEM to continuum laws.

Importing the package fixes where numba keeps its compiled kernels (see
:mod:`micromacro.kernels`) so that every Snakemake rule, which is a fresh
process, loads them from disk instead of recompiling.

OpenMP's wait policy is left to the user: GNU OpenMP's default (spin, then
sleep) is the fast one on cores of one's own (R2 on 2 threads: 2.8e7
particle-steps/s, against 1.2e7 with ``OMP_WAIT_POLICY=PASSIVE``); on cores shared
with other jobs, where spinning workers fight them, the engine's automatic
serial/threaded choice (:attr:`micromacro.dem.Simulation.parallel`) falls back to one
thread, and ``OMP_WAIT_POLICY=PASSIVE`` may help.
"""
import os
from pathlib import Path

if "NUMBA_CACHE_DIR" not in os.environ:
    _cache = Path(os.environ.get("XDG_CACHE_HOME", Path.home() / ".cache")) / "micromacro" / "numba"
    os.environ["NUMBA_CACHE_DIR"] = str(_cache)

__version__ = "0.1.0"
