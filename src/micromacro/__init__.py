"""micromacro: granular rheology from soft-particle DEM to continuum laws.

Importing the package fixes where numba keeps its compiled kernels (see
:mod:`micromacro.kernels`) so that every Snakemake rule, which is a fresh
process, loads them from disk instead of recompiling; and it makes idle
OpenMP workers sleep (``OMP_WAIT_POLICY=PASSIVE``): with GNU OpenMP's default
they spin, which on cores shared with other jobs made every parallel region of
the engine cost ~0.6 ms instead of ~3 µs (measured). Both only where the user
has not chosen, and before numba or any OpenMP code is loaded.
"""
import os
from pathlib import Path

if "NUMBA_CACHE_DIR" not in os.environ:
    _cache = Path(os.environ.get("XDG_CACHE_HOME", Path.home() / ".cache")) / "micromacro" / "numba"
    os.environ["NUMBA_CACHE_DIR"] = str(_cache)

os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")

__version__ = "0.1.0"
