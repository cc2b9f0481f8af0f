"""The coarse-grained fields result: its container, derived fields, sampling and HDF5 form.

This module owns :class:`Fields` (grid, kernel, width, one array per field with
its units), the fields that follow from the deposited ones (velocity ``V = j/rho``,
total stress, velocity gradient, strain rate, shear rate), interpolation of a
field at arbitrary positions (:func:`sample`), and the HDF5 layout written into an
*open* group (:func:`fields_to_h5`, :func:`fields_from_h5`); files, atomic writes
and provenance belong to the pipeline.

Geometries and component bases:

- ``"cell"``: one value for a box region; Cartesian components; no grid.
- ``"profile"``: grid ``{<axis name>: [g]}``; fields ``[g, ...]``; Cartesian components.
- ``"axisymmetric"``: grid ``{"r": [gr], "z": [gz]}``; fields ``[gr, gz, ...]``;
  components in the local basis ``(r, phi, z)``.

Vectors carry one trailing axis ``[..., D]``, tensors two ``[..., D, D]`` with
``T[..., a, b]``: for stresses ``a`` is the force and ``b`` the branch component;
for the velocity gradient ``L[a, b] = dV_a / dx_b``.

Units are SI for SI input (2D runs carry masses and forces per unit thickness,
so 2D densities and stresses come out in the same units as in 3D).
"""
from dataclasses import dataclass, field

import numpy as np

from micromacro.io.atomic import create_dataset
from micromacro.micro.stress import shear_rate

SCHEMA = "micromacro.fields/1"

#: Units of every field name used by :mod:`micromacro.cg`.
UNITS = {
    "density": "kg m^-3",
    "momentum": "kg m^-2 s^-1",
    "velocity": "m s^-1",
    "volume_fraction": "1",
    "kinetic_stress": "Pa",
    "contact_stress": "Pa",
    "stress": "Pa",
    "fabric": "1",
    "velocity_gradient": "s^-1",
    "strain_rate": "s^-1",
    "shear_rate": "s^-1",
}
GEOMETRIES = ("cell", "profile", "axisymmetric")


@dataclass
class Fields:
    """Coarse-grained fields of one snapshot or a time window.

    Attributes
    ----------
    geometry : str
        ``"cell"``, ``"profile"`` or ``"axisymmetric"`` (module docstring).
    grid : dict of str -> float64[g]
        Grid coordinates (m): ``{}``, ``{"y": ...}`` (the profile axis name) or
        ``{"r": ..., "z": ...}``.
    kernel : str
        Kernel name (``"box"`` for the cell: exact fraction inside the region).
    width : float
        Kernel width w (m); 0 for the cell.
    components : tuple of str
        Names of the vector/tensor component axes, e.g. ``("x", "y")`` or ``("r", "phi", "z")``.
    data : dict of str -> ndarray
        Field arrays, shape ``[*grid shape]`` + ``[D]`` for vectors, ``[D, D]`` for tensors.
    units : dict of str -> str
        Units of each field.
    errors : dict of str -> ndarray
        Standard errors of the time averages (block averages), same shapes; empty
        for one snapshot.
    blocks : list of Fields
        The block averages behind ``errors`` where they were kept
        (:func:`micromacro.cg.time_average` with ``keep_blocks``); else empty.
    attrs : dict
        Geometry parameters and averaging facts: ``axis``, ``period``,
        ``image_velocity`` (velocity of the periodic image above, m/s, [D]),
        ``cross_section`` or ``wedge``, ``volume``, ``n_snapshots``, ``t_first``,
        ``t_last``, ``n_blocks``.
    """

    geometry: str
    grid: dict
    kernel: str
    width: float
    components: tuple
    data: dict
    units: dict
    errors: dict = field(default_factory=dict)
    attrs: dict = field(default_factory=dict)
    blocks: list = field(default_factory=list)

    @property
    def shape(self):
        """Grid shape (``()`` for the cell)."""
        return tuple(len(v) for v in self.grid.values())

    @property
    def dim(self):
        """Number of vector components D."""
        return len(self.components)


# ------------------------------------------------------------------ derived fields
def _pad_coord(coord, period):
    """Periodic grid extended by the last point's image below and the first point's image above."""
    return np.concatenate(([coord[-1] - period], coord, [coord[0] + period]))


def _profile_gradient(fields, velocity):
    """``L[g, a, b] = dV_a/dx_b``: only the column b = profile axis is non-zero (second-order differences)."""
    (coord,) = fields.grid.values()
    axis, period = fields.attrs["axis"], fields.attrs["period"]
    grad = np.zeros(velocity.shape + (fields.dim,))
    if period > 0.0:
        jump = np.asarray(fields.attrs["image_velocity"])
        padded = np.concatenate((velocity[-1:] - jump, velocity, velocity[:1] + jump))
        grad[..., axis] = np.gradient(padded, _pad_coord(coord, period), axis=0)[1:-1]
    elif coord.size >= 2:
        grad[..., axis] = np.gradient(velocity, coord, axis=0)
    else:
        grad[...] = np.nan
    return grad


def _axisym_gradient(fields, velocity):
    """Velocity gradient in the (r, phi, z) basis of an axisymmetric field ``V(r, z)``.

    ``L = [[d_r V_r, -V_phi/r, d_z V_r], [d_r V_phi, V_r/r, d_z V_phi], [d_r V_z, 0, d_z V_z]]``.
    """
    r, z = fields.grid["r"], fields.grid["z"]
    grad = np.full(velocity.shape + (3,), np.nan)
    if r.size < 2 or z.size < 2:
        return grad
    d_r = np.gradient(velocity, r, axis=0)
    d_z = np.gradient(velocity, z, axis=1)
    inv_r = (1.0 / r)[:, None]
    grad[..., :, 0] = d_r
    grad[..., :, 2] = d_z
    grad[..., 0, 1] = -velocity[..., 1] * inv_r
    grad[..., 1, 1] = velocity[..., 0] * inv_r
    grad[..., 2, 1] = 0.0
    return grad


def velocity(data):
    """``V = j / rho`` [..., D] from a fields dict (NaN where the density vanishes)."""
    rho = data["density"][..., None]
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(rho > 0.0, data["momentum"] / np.where(rho > 0.0, rho, 1.0), np.nan)


def complete(fields):
    """Fill the derived fields from the deposited ones, in place; returns ``fields``.

    ``velocity = momentum / density`` (NaN where the density vanishes),
    ``stress = kinetic_stress + contact_stress``, and, from the velocity field's
    gradient ``L`` (profile and axisymmetric; the cell carries its regression
    gradient), ``strain_rate = (L + L^T)/2`` and ``shear_rate = sqrt(2 D':D')``
    (:func:`micromacro.micro.stress.shear_rate`; equals the imposed rate in simple
    shear, and ``sqrt(gdot_r^2 + gdot_z^2)`` with ``gdot_r = dV_phi/dr - V_phi/r``,
    ``gdot_z = dV_phi/dz`` in the split-bottom cell, seed 001 eq. 1).
    """
    d = fields.data
    d["velocity"] = velocity(d)
    d["stress"] = d["kinetic_stress"] + d["contact_stress"]
    if fields.geometry == "profile":
        d["velocity_gradient"] = _profile_gradient(fields, d["velocity"])
    elif fields.geometry == "axisymmetric":
        d["velocity_gradient"] = _axisym_gradient(fields, d["velocity"])
    grad = d["velocity_gradient"]
    d["strain_rate"] = 0.5 * (grad + np.swapaxes(grad, -1, -2))
    d["shear_rate"] = shear_rate(d["strain_rate"])
    for name in d:
        fields.units.setdefault(name, UNITS[name])
    return fields


# ------------------------------------------------------------------ sampling
def _weights_1d(coord, y, period, nearest):
    """Interpolation indices [n, 2] and weights [n, 2] on a (possibly periodic) sorted 1D grid."""
    g = coord.size
    if period > 0.0:
        c = _pad_coord(coord, period)
        y = coord[0] + np.mod(y - coord[0], period)
        k = np.clip(np.searchsorted(c, y, side="right") - 1, 1, g)  # c[k] <= y < c[k + 1]
        idx = np.stack((k - 1, np.mod(k, g)), axis=1)  # padded index -> original index
        image = np.stack((np.zeros_like(k), (k == g).astype(k.dtype)), axis=1)  # c[g + 1] is node 0's image above
        lo, hi = c[k], c[k + 1]
    else:
        k = np.clip(np.searchsorted(coord, y, side="right") - 1, 0, max(g - 2, 0))
        k1 = np.minimum(k + 1, g - 1)
        idx = np.stack((k, k1), axis=1)
        image = np.zeros_like(idx)
        lo, hi = coord[k], coord[k1]
        y = np.clip(y, coord[0], coord[-1])
    span = np.where(hi > lo, hi - lo, 1.0)
    t = np.clip((y - lo) / span, 0.0, 1.0)
    if nearest:
        t = np.where(t >= 0.5, 1.0, 0.0)
    return idx, image, np.stack((1.0 - t, t), axis=1)


def _combine(idx_weights):
    """Sum of weighted grid values ignoring non-finite nodes (renormalised); NaN when none is finite."""
    out = 0.0
    total = 0.0
    for vals, wt in idx_weights:
        ok = np.isfinite(vals)
        wt = np.broadcast_to(wt.reshape(wt.shape + (1,) * (vals.ndim - 1)), vals.shape)
        out = out + np.where(ok, vals, 0.0) * np.where(ok, wt, 0.0)
        total = total + np.where(ok, wt, 0.0)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(total > 0.0, out / np.where(total > 0.0, total, 1.0), np.nan)


def sample(fields, name, x, nearest=False):
    """Interpolate field ``name`` at Cartesian positions ``x`` [n, dim] (m).

    Profile: linear in the profile coordinate (periodic wrap, with the image's
    velocity jump for ``"velocity"`` under Lees-Edwards; clamped to
    the end values otherwise). Axisymmetric: bilinear in (r, z) of
    ``r = sqrt(x^2 + y^2)``, components stay in the local (r, phi, z) basis. Cell:
    the constant value. Grid nodes with non-finite values are skipped (weights
    renormalised).

    Parameters
    ----------
    fields : Fields
    name : str
        Field name in ``fields.data``.
    x : float64[n, dim]
        Positions (m).
    nearest : bool
        Take the nearest grid node instead of interpolating.

    Returns
    -------
    ndarray [n, ...]
        The field's value at each position (its trailing component axes kept).
    """
    if name not in fields.data:
        raise ValueError(f"sample: no field {name!r}; have {sorted(fields.data)}")
    x = np.asarray(x, dtype=np.float64)
    if x.ndim != 2:
        raise ValueError(f"sample: positions must have shape [n, dim], got {x.shape}")
    values = np.asarray(fields.data[name])
    if fields.geometry == "cell":
        return np.broadcast_to(values, (x.shape[0],) + values.shape).copy()
    if fields.geometry == "profile":
        (coord,) = fields.grid.values()
        axis, period = fields.attrs["axis"], fields.attrs["period"]
        idx, image, wt = _weights_1d(coord, x[:, axis], period, nearest)
        jump = np.zeros(values.shape[1:])
        if name == "velocity" and period > 0.0:
            jump = np.asarray(fields.attrs["image_velocity"], dtype=np.float64)
        shape = (-1,) + (1,) * (values.ndim - 1)
        return _combine([(values[idx[:, s]] + image[:, s].reshape(shape) * jump, wt[:, s]) for s in range(2)])
    r = np.hypot(x[:, 0], x[:, 1])
    ir, _, wr = _weights_1d(fields.grid["r"], r, 0.0, nearest)
    iz, _, wz = _weights_1d(fields.grid["z"], x[:, 2], 0.0, nearest)
    parts = [(values[ir[:, a], iz[:, b]], wr[:, a] * wz[:, b]) for a in range(2) for b in range(2)]
    return _combine(parts)


# ------------------------------------------------------------------ HDF5
def _check_attr(key, value):
    if isinstance(value, (str, bool, int, float, np.integer, np.floating)):
        return value
    arr = np.asarray(value)
    if arr.dtype.kind in "biuf":
        return arr
    raise ValueError(f"fields_to_h5: attribute {key!r} must be a number, string or numeric array, got {type(value).__name__}")


def fields_to_h5(group, fields):
    """Write ``fields`` into the open h5py ``group`` (no timestamps; units in attributes).

    Layout: group attributes ``schema``, ``geometry``, ``kernel``, ``width`` (m),
    ``components`` (comma-separated) and every entry of ``fields.attrs``;
    subgroups ``grid/<coord>`` (attribute ``units = "m"``), ``data/<name>`` and
    ``errors/<name>`` (attribute ``units``); kept block averages in ``blocks/<k>``, each in this layout.
    """
    if fields.geometry not in GEOMETRIES:
        raise ValueError(f"fields_to_h5: unknown geometry {fields.geometry!r}")
    group.attrs["schema"] = SCHEMA
    group.attrs["geometry"] = fields.geometry
    group.attrs["kernel"] = fields.kernel
    group.attrs["width"] = float(fields.width)
    group.attrs["components"] = ",".join(fields.components)
    for key, value in fields.attrs.items():
        group.attrs[key] = _check_attr(key, value)
    grid = group.create_group("grid", track_order=True)
    for name, coord in fields.grid.items():
        create_dataset(grid, name, np.asarray(coord, dtype=np.float64)).attrs["units"] = "m"
    for sub, arrays in (("data", fields.data), ("errors", fields.errors)):
        g = group.create_group(sub, track_order=True)
        for name, arr in arrays.items():
            create_dataset(g, name, np.asarray(arr, dtype=np.float64)).attrs["units"] = fields.units[name]
    if fields.blocks:
        blocks = group.create_group("blocks", track_order=True)
        for k, part in enumerate(fields.blocks):
            fields_to_h5(blocks.create_group(str(k)), part)
    return group


def fields_from_h5(group):
    """Read a :class:`Fields` written by :func:`fields_to_h5` from the open h5py ``group``."""
    schema = group.attrs.get("schema")
    if schema != SCHEMA:
        raise ValueError(f"fields_from_h5: group {group.name!r} has schema {schema!r}, expected {SCHEMA!r}")
    fixed = {"schema", "geometry", "kernel", "width", "components"}
    attrs = {}
    for key, value in group.attrs.items():
        if key not in fixed:
            attrs[key] = value.item() if isinstance(value, np.generic) else value
    units = {}
    data, errors = {}, {}
    for sub, target in (("data", data), ("errors", errors)):
        for name, ds in group[sub].items():
            target[name] = ds[()]
            units[name] = ds.attrs["units"]
    comps = group.attrs["components"]
    return Fields(
        geometry=str(group.attrs["geometry"]),
        grid={name: ds[()] for name, ds in group["grid"].items()},
        kernel=str(group.attrs["kernel"]),
        width=float(group.attrs["width"]),
        components=tuple(comps.split(",")) if comps else (),
        data=data,
        units=units,
        errors=errors,
        attrs=attrs,
        blocks=[fields_from_h5(group["blocks"][str(k)]) for k in range(len(group["blocks"]))] if "blocks" in group else [],
    )
