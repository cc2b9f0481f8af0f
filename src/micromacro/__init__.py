"""micromacro: granular rheology from soft-particle DEM to continuum laws.

Importing the package fixes where numba keeps its compiled kernels (see
:mod:`micromacro.kernels`) so that every Snakemake rule, which is a fresh
process, loads them from disk instead of recompiling.
"""
import os
from pathlib import Path

if "NUMBA_CACHE_DIR" not in os.environ:
    _cache = Path(os.environ.get("XDG_CACHE_HOME", Path.home() / ".cache")) / "micromacro" / "numba"
    os.environ["NUMBA_CACHE_DIR"] = str(_cache)

__version__ = "0.1.0"
