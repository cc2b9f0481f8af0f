"""Stability guard: the engine's own exception and the meaning of the compiled status codes.

This module owns what counts as a failed run. The compiled step loop checks, every step:
overlap of any contact above ``max_overlap`` (fraction of the pair's mean diameter
``r_i + r_j``; ``2 r_i`` against a flat wall), a grain moving more than half the skin in one step
(energy blow-up, which also catches NaN and inf), and a grain outside the box on a
non-periodic axis. It stops at the first failing step and returns a code; the driver raises
:class:`StabilityError` with the diagnostics, so no artifact is ever written from a broken run.
A time step ``dt >= t_c / 2`` is refused before any step is taken.
"""

OK, BLOWUP, OUTSIDE, OVERLAP, OVERFLOW = 0, 1, 2, 3, 4
REASONS = {
    BLOWUP: "energy blow-up or non-finite values (a grain moved more than skin/2 in one step)",
    OUTSIDE: "a grain left the domain on a non-periodic axis (or came closer to a wedge's axis than r_inner)",
    OVERLAP: "overlap above max_overlap",
}


class StabilityError(RuntimeError):
    """A run stopped because its numbers could not be trusted.

    Attributes
    ----------
    reason : str
    max_overlap : float
        Largest overlap / mean diameter of the pair at the stop.
    dt_over_tc : float
        dt / t_c.
    step : int
    time : float
    """

    def __init__(self, reason, max_overlap=float("nan"), dt_over_tc=float("nan"), step=0, time=0.0):
        self.reason = reason
        self.max_overlap = float(max_overlap)
        self.dt_over_tc = float(dt_over_tc)
        self.step = int(step)
        self.time = float(time)
        super().__init__(f"{reason} (step {self.step}, t = {self.time:.6g}, max overlap/d = {self.max_overlap:.4g}, "
                         f"dt/t_c = {self.dt_over_tc:.4g})")
