"""Compile flags of the engine's hot loops (on top of :mod:`micromacro.kernels`).

``HOT``: fastmath as the project allows it, and ``error_model="numpy"`` so that a float division
by zero yields inf/NaN (caught by the stability guard) instead of a per-division branch that
raises ZeroDivisionError. Hot loops also index with unsigned integers (``np.uint64``), which
spares numba's negative-index wraparound code on every access (measured together: the 2D pair
loop ~25 % faster).
"""
from micromacro.kernels import FASTMATH

HOT = {"fastmath": FASTMATH, "error_model": "numpy"}
