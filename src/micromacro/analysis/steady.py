"""The steady window of a run and the statistics of its correlated samples (block errors)."""
import numpy as np

from ..cg.average import block_stats


def window_start(times, steady_from):
    """Start (s) of the steady window: the fraction ``steady_from`` of a record ending at ``times[-1]``."""
    return steady_from * times[-1]


def block_mean(values, n_blocks=5):
    """Mean of a correlated series and its standard error from ``n_blocks`` contiguous block means."""
    mean, err = block_stats(values, lambda m: m, n_blocks)
    return float(mean), float(err)


def steady_mean(series, key, t_from):
    """Mean of ``series[key]`` over t ≥ ``t_from`` and its block standard error."""
    return block_mean(np.asarray(series[key], dtype=float)[series["t"] >= t_from])
