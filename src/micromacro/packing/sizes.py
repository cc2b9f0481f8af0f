"""Grain-size laws of the 2D scenes: uniform in diameter (seed 002) or uniform in area (seed 004).

A :class:`SizeLaw` draws diameters and gives the moments the cell geometry needs
(mean diameter, mean disk area), so that a scene sets its number of grains from a
target solid fraction without sampling.
"""
from dataclasses import dataclass

import numpy as np

LAWS = ("diameter", "area")


@dataclass(frozen=True)
class SizeLaw:
    """Diameters between ``lo`` and ``hi`` (m), uniformly distributed in diameter or in area.

    Parameters
    ----------
    kind : {"diameter", "area"}
        ``"diameter"``: D ~ U(lo, hi) (seed 002: D ~ U(d(1 − p), d(1 + p)));
        ``"area"``: D² ~ U(lo², hi²), i.e. the disk area is uniform (seed 004:
        D in [D_min, 2 D_min]).
    lo, hi : float
        Smallest and largest diameter (m), 0 < lo ≤ hi.
    """

    kind: str
    lo: float
    hi: float

    def __post_init__(self):
        if self.kind not in LAWS:
            raise ValueError(f"size law {self.kind!r}: choose from {LAWS}")
        if not 0 < self.lo <= self.hi:
            raise ValueError(f"size law needs 0 < lo <= hi, got lo = {self.lo}, hi = {self.hi}")

    @classmethod
    def polydisperse(cls, d, p):
        """Seed 002: diameters uniform in d(1 ± p)."""
        return cls("diameter", d * (1 - p), d * (1 + p))

    @classmethod
    def uniform_area(cls, d_min, ratio=2.0):
        """Seed 004: disk areas uniform, diameters in [d_min, ratio · d_min]."""
        return cls("area", d_min, ratio * d_min)

    def draw(self, rng, n):
        """``n`` diameters (m) from ``rng`` (numpy Generator)."""
        if self.kind == "diameter":
            return rng.uniform(self.lo, self.hi, n)
        return np.sqrt(rng.uniform(self.lo**2, self.hi**2, n))

    def mean_diameter(self):
        """⟨D⟩ (m): (lo + hi)/2, or (2/3)(hi³ − lo³)/(hi² − lo²) for the area law."""
        if self.kind == "diameter" or self.hi == self.lo:
            return 0.5 * (self.lo + self.hi)
        return 2.0 / 3.0 * (self.hi**3 - self.lo**3) / (self.hi**2 - self.lo**2)

    def mean_square_diameter(self):
        """⟨D²⟩ (m²): (lo² + lo hi + hi²)/3, or (lo² + hi²)/2 for the area law."""
        if self.kind == "diameter":
            return (self.lo**2 + self.lo * self.hi + self.hi**2) / 3.0
        return 0.5 * (self.lo**2 + self.hi**2)

    def mean_area(self):
        """⟨π D²/4⟩ (m²): mean disk area."""
        return np.pi * self.mean_square_diameter() / 4.0
