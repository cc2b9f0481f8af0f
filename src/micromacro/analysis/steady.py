"""The steady window of a run and the statistics of its correlated samples (block errors)."""
import numpy as np

from ..cg.average import block_stats


def window_start(times, steady_from):
    """Start (s) of the steady window: the fraction ``steady_from`` of a record ending at ``times[-1]``."""
    return steady_from * times[-1]


def block_error(values, n_blocks=5):
    """Standard error of the mean of a correlated series from ``n_blocks`` contiguous block means."""
    return float(block_stats(values, lambda mean: mean, n_blocks)[1])


def steady_mean(series, key, t_from):
    """Mean of ``series[key]`` over t ≥ ``t_from`` and its block standard error."""
    values = np.asarray(series[key], dtype=float)[series["t"] >= t_from]
    return float(values.mean()), float(block_error(values))
