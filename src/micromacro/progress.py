"""Progress of long runs, logged to the rule's log file.

A DEM run reports simulated time, steps, particle-steps per second and the
estimated time to completion at most every ``interval`` seconds of wall time
(plus the first and last report), so a user following
``results/logs/runs/...log`` sees that the run is alive and how fast it goes.
"""
import logging
import time


def get_logger(name, log_path=None):
    """A logger writing ``time level message`` lines to ``log_path`` (and stderr)."""
    logger = logging.getLogger(name)
    logger.setLevel(logging.INFO)
    logger.handlers.clear()
    fmt = logging.Formatter("%(asctime)s %(levelname)s %(message)s", "%H:%M:%S")
    handlers = [logging.StreamHandler()]
    if log_path is not None:
        handlers.append(logging.FileHandler(log_path, mode="w"))
    for handler in handlers:
        handler.setFormatter(fmt)
        logger.addHandler(handler)
    logger.propagate = False
    return logger


class Progress:
    """Rate-limited progress reports of a run of ``total_steps`` steps of ``n_particles``."""

    def __init__(self, logger, label, total_steps, n_particles, interval=10.0, clock=time.perf_counter):
        self.logger, self.label = logger, label
        self.total, self.n = total_steps, n_particles
        self.interval, self.clock = interval, clock
        self.start = self.last = clock()
        self.steps_done = 0

    @property
    def elapsed(self):
        """Wall time since the start (s)."""
        return self.clock() - self.start

    def rate(self):
        """Particle-steps per second so far."""
        return self.steps_done * self.n / max(self.elapsed, 1e-12)

    def update(self, steps_done, sim_time, force=False):
        """Record progress; log it if ``interval`` has passed (or ``force``)."""
        self.steps_done = steps_done
        now = self.clock()
        if not force and now - self.last < self.interval:
            return
        self.last = now
        frac = steps_done / max(self.total, 1)
        eta = self.elapsed * (1 - frac) / frac if frac > 0 else float("nan")
        self.logger.info(
            "%s: t = %.6g s, step %d/%d (%.1f%%), %.3g particle-steps/s, ETA %.0f s",
            self.label, sim_time, steps_done, self.total, 100 * frac, self.rate(), eta,
        )
