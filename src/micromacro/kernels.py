"""Compile flags and numerical thresholds shared by every numba kernel.

One place decides how kernels are compiled (STYLE.md, after stumpy's config):
``cache=True`` writes machine code under ``NUMBA_CACHE_DIR`` (set on import of
:mod:`micromacro` to ``~/.cache/micromacro/numba`` unless the user chose one),
so a Snakemake rule pays the compile time once per machine, not once per process.

``FASTMATH`` is used only on force and deposition loops whose results are
checked against slow reference code in the tests; it is off everywhere a
reduction order matters for determinism across thread counts (fastmath lets
LLVM reassociate sums only *within* one loop body, and every parallel kernel
merges per-chunk buffers in a fixed order, so results stay bitwise identical
for 1 and 2 threads).
"""
from numba import njit

CACHE = True
FASTMATH = {"nsz", "arcp", "contract", "afn"}  # no 'reassoc': keeps sums in program order
N_CHUNKS = 2  # fixed work split of parallel kernels: same bytes for any NUMBA_NUM_THREADS


def jit(**kwargs):
    """``numba.njit`` with the project's defaults (cached, no Python objects)."""
    kwargs.setdefault("cache", CACHE)
    return njit(**kwargs)
