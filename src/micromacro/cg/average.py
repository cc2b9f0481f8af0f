"""Time averages of coarse-grained fields over a window of snapshots, with block-average errors.

This module owns the step from per-snapshot :class:`~micromacro.cg.fields.Fields`
to one averaged ``Fields``. The deposited densities (density, momentum, volume
fraction, contact stress, fabric) are averaged directly; the velocity is the
mass-weighted ``<j>/<rho>``; the kinetic stress takes fluctuations relative to
the time-averaged velocity, ``<sigma^k + rho V V> - <rho> V_bar V_bar`` (the
per-snapshot fluctuations plus the temporal fluctuation of the local velocity);
gradients, strain and shear rates are recomputed from the averaged velocity (the
cell averages its regression gradient). Standard errors come from ``B``
contiguous blocks: each field is evaluated on every block's average and
``SE = std_B(ddof=1) / sqrt(B)``, which accounts for correlation between
snapshots closer in time than a block. :func:`block_stats` does the same for any
per-snapshot samples (scalars or arrays) and a derived quantity of their mean.
"""
import numpy as np

from micromacro.cg.fields import Fields, complete

#: Fields averaged as plain means of the per-snapshot values.
DENSITIES = ("density", "momentum", "volume_fraction", "contact_stress", "fabric")


def _mean_flow_stress(density, momentum):
    """``rho V (x) V = j (x) j / rho`` (0 where the density vanishes)."""
    rho = density[..., None, None]
    jj = momentum[..., :, None] * momentum[..., None, :]
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(rho > 0.0, jj / np.where(rho > 0.0, rho, 1.0), 0.0)


def _mean(template, members):
    """Average of the Fields in ``members`` (same layout as ``template``), derived fields recomputed."""
    names = DENSITIES + (("velocity_gradient",) if template.geometry == "cell" else ())
    data = {name: np.mean([f.data[name] for f in members], axis=0) for name in names}
    total = np.mean([f.data["kinetic_stress"] + _mean_flow_stress(f.data["density"], f.data["momentum"])
                     for f in members], axis=0)
    data["kinetic_stress"] = total - _mean_flow_stress(data["density"], data["momentum"])
    attrs = dict(template.attrs)
    attrs.update(n_snapshots=len(members), t_first=min(f.attrs["t_first"] for f in members),
                 t_last=max(f.attrs["t_last"] for f in members))
    return complete(Fields(geometry=template.geometry, grid=template.grid, kernel=template.kernel,
                           width=template.width, components=template.components, data=data, units={}, attrs=attrs))


def _check_same(first, other, k):
    same = (other.geometry == first.geometry and other.kernel == first.kernel and other.width == first.width
            and other.components == first.components and other.grid.keys() == first.grid.keys()
            and all(np.array_equal(other.grid[a], first.grid[a]) for a in first.grid))
    if not same:
        raise ValueError(f"time_average: fields {k} differ from fields 0 in geometry, grid, kernel or width")


def time_average(fields_list, n_blocks=None, keep_blocks=False):
    """Average per-snapshot fields over a time window, with standard errors from block averages.

    Parameters
    ----------
    fields_list : sequence of Fields
        One per snapshot of the window, in time order, all on the same grid with
        the same kernel and width.
    n_blocks : int, optional
        Number of contiguous blocks B (2 <= B <= number of snapshots); default
        ``min(10, K)``. With a single snapshot no errors are given.
    keep_blocks : bool
        Keep the block averages (``blocks``), for the errors of quantities derived
        from the fields (:func:`block_error`).

    Returns
    -------
    Fields
        The averages; ``errors`` holds the standard error of every field;
        attributes ``n_snapshots``, ``t_first``, ``t_last``, ``n_blocks``.
    """
    fields_list = list(fields_list)
    if not fields_list:
        raise ValueError("time_average: no fields given")
    first = fields_list[0]
    for k, f in enumerate(fields_list[1:], start=1):
        _check_same(first, f, k)
    count = len(fields_list)
    blocks = min(10, count) if n_blocks is None else int(n_blocks)
    if count > 1 and not 2 <= blocks <= count:
        raise ValueError(f"time_average: n_blocks must be in [2, {count}], got {n_blocks!r}")
    out = _mean(first, fields_list)
    out.attrs["n_blocks"] = blocks if count > 1 else 1
    if count > 1:
        parts = [_mean(first, [fields_list[k] for k in idx]) for idx in np.array_split(np.arange(count), blocks)]
        out.errors = {name: np.std([p.data[name] for p in parts], axis=0, ddof=1) / np.sqrt(blocks)
                      for name in out.data}
        if keep_blocks:
            out.blocks = parts
    return out


def block_error(fields, derive):
    """``derive(fields)`` of time-averaged fields and its standard error from the spread of ``derive`` over
    the kept block averages (:func:`time_average` with ``keep_blocks``): std_B(ddof=1)/sqrt(B); NaN without
    blocks. ``derive`` returns a number or an array."""
    value = np.asarray(derive(fields), dtype=float)
    if len(fields.blocks) < 2:
        return value, np.full(value.shape, np.nan)
    spread = np.array([derive(b) for b in fields.blocks], dtype=float)
    return value, spread.std(axis=0, ddof=1) / np.sqrt(len(fields.blocks))


def block_stats(samples, derive, n_blocks):
    """``derive`` of the mean of per-snapshot ``samples`` [k, ...] and its standard error from the spread of
    ``derive`` over ``n_blocks`` contiguous block means (correlated samples; NaN for fewer than 2 blocks)."""
    samples = np.asarray(samples, dtype=float)
    value = derive(samples.mean(axis=0))
    n_blocks = min(n_blocks, len(samples))
    if n_blocks < 2:
        return value, np.full(np.shape(value), np.nan)
    blocks = np.array([derive(b.mean(axis=0)) for b in np.array_split(samples, n_blocks)])
    return value, blocks.std(ddof=1, axis=0) / np.sqrt(n_blocks)
