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
for any thread count). The number of chunks is a run's setting (``Simulation(chunks=...)``,
:func:`work_chunks`): the default study keeps 2, a cluster config sets more so that runs use more threads.
"""
from numba import njit

CACHE = True
FASTMATH = {"nsz", "arcp", "contract", "afn"}  # no 'reassoc': keeps sums in program order
N_CHUNKS = 2  # default work split of parallel kernels: same bytes for any NUMBA_NUM_THREADS
_work_chunks = [N_CHUNKS]


def checked_chunks(k):
    """``k`` as a number of work chunks: an integer in [1, 256], else ValueError."""
    if not (int(k) == k and 1 <= k <= 256):
        raise ValueError(f"work chunks must be an integer in [1, 256], got {k!r}")
    return int(k)


def work_chunks():
    """The number of work chunks a :class:`~micromacro.dem.Simulation` gets when it names none: a run uses at
    most this many threads, and its bytes depend on it (never on the threads it is given)."""
    return _work_chunks[-1]


class chunks_of_runs:
    """``with chunks_of_runs(k):`` the simulations built inside get ``k`` work chunks (a run stage sets its
    config's ``work_chunks``); the default :data:`N_CHUNKS` outside."""

    def __init__(self, k):
        self.k = checked_chunks(k)

    def __enter__(self):
        _work_chunks.append(self.k)
        return self.k

    def __exit__(self, *exc):
        _work_chunks.pop()


def jit(**kwargs):
    """``numba.njit`` with the project's defaults (cached, no Python objects)."""
    kwargs.setdefault("cache", CACHE)
    return njit(**kwargs)
