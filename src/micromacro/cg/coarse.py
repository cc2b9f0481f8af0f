"""Coarse-graining of one snapshot in three geometries: whole cell, 1D profile, 2D axisymmetric.

This module owns the micro-to-macro step for a single :class:`~micromacro.io.snapshot.Snapshot`
(Goldhirsch, Granular Matter 12, 239 (2010); Weinhart, Thornton, Luding, Bokhove,
Granular Matter 14, 289 (2012)): it validates input, turns particles and
contacts into the plain arrays of :mod:`micromacro.cg.kernels`, normalises the
deposits and returns :class:`~micromacro.cg.fields.Fields`.

Fields (phi the coarse-graining function, sums over the deposited particles i
and contact segments c):

- density ``rho = sum m_i phi(r - r_i)``; momentum ``j = sum m_i v_i phi``;
  velocity ``V = j / rho``; volume fraction ``sum V_i phi`` (``V_i`` the grain's
  area in 2D, volume in 3D; point-mass form);
- kinetic stress ``sigma^k = sum m_i v'_i (x) v'_i phi`` with ``v'_i = v_i - V(r_i)``,
  ``V(r_i)`` the coarse-grained velocity linearly interpolated from the grid at
  the particle (:func:`~micromacro.cg.fields.sample`; for Heaviside bins too, so
  that the mean shear across a bin does not count as fluctuation);
- contact stress ``sigma^c = sum_c f_c (x) s_c int_0^1 phi(r - a_c - t s_c) dt``,
  compressive positive, where the segment starts at ``a_c`` with vector ``s_c`` and
  ``f_c`` is the force exerted by the grain at ``a_c`` on the other side:

  * two deposited grains: ``a = x_i``, ``s`` = branch ``x_j - x_i``, ``f`` = force by i on j;
  * a deposited grain and a wall grain (``include_walls=False``): the part of the
    branch inside the flow, from the free grain's centre to the contact point,
    taken in the middle of the overlap (``|s| = r_free - overlap/2``), with the force
    the free grain exerts on the wall grain;
  * a flat wall (``j < 0``): ``a = x_i``, ``s`` = the stored branch (centre to
    contact point), ``f`` = force by i on the wall;
  * two wall grains: skipped (rigid body, no stress in the flow).

- fabric ``F = sum_i V_i phi(r - r_i) sum_{c in i} n_c (x) n_c`` (seed 003 eq. 3:
  volume-weighted sum of the grain's contact normals; wall contacts count for the
  free grain);
- velocity gradient, strain rate and shear rate (:func:`~micromacro.cg.fields.complete`).

Line integral per geometry: cell -- exact fraction of the segment inside the
region; profile -- exact (difference of the kernel's cumulative function over the
segment's extent along the axis, :func:`micromacro.cg.kernels.segment`);
axisymmetric -- ``n_quad``-point Gauss-Legendre along the straight 3D segment,
rotating the tensor into the local (r, phi, z) basis at each node.

``include_walls=False`` (default) leaves wall grains (``group >= 0``) out of every
particle sum, as the flow's continuum fields should; ``True`` treats them as
particles (full branches for their contacts).
"""
import numpy as np

from micromacro.cg import kernels as K
from micromacro.cg.fields import Fields, complete, sample, velocity
from micromacro.dem.shapes import measure
from micromacro.io.snapshot import Snapshot

AXES = "xyz"


# ------------------------------------------------------------------ validation
def _check_snapshot(snap):
    if not isinstance(snap, Snapshot):
        raise ValueError(f"expected a Snapshot, got {type(snap).__name__}")
    n, dim = snap.x.shape
    if dim not in (2, 3):
        raise ValueError(f"snapshot positions must be [n, 2] or [n, 3], got {snap.x.shape}")
    if snap.v.shape != (n, dim):
        raise ValueError(f"snapshot.v has shape {snap.v.shape}, expected {(n, dim)}")
    for name in ("radius", "mass", "group"):
        if getattr(snap, name).shape != (n,):
            raise ValueError(f"snapshot.{name} has shape {getattr(snap, name).shape}, expected {(n,)}")
    c = snap.contacts
    nc = len(c)
    for name in ("branch", "normal", "force"):
        if getattr(c, name).shape != (nc, dim):
            raise ValueError(f"contacts.{name} has shape {getattr(c, name).shape}, expected {(nc, dim)}")
    if nc and (c.i.min() < 0 or c.i.max() >= n or c.j.max() >= n):
        raise ValueError("contacts.i / contacts.j index particles outside [0, n) (j < 0 only for flat walls)")
    if np.any(snap.mass < 0.0) or np.any(snap.radius <= 0.0):
        raise ValueError("snapshot masses must be >= 0 and radii > 0")


def _check_kernel(kernel, width):
    if kernel not in K.KERNELS:
        raise ValueError(f"unknown kernel {kernel!r}; choose from {sorted(K.KERNELS)}")
    try:
        w = float(width)
    except (TypeError, ValueError):
        w = np.nan
    if not (np.isfinite(w) and w > 0.0):
        raise ValueError(f"kernel width must be a positive length, got {width!r}")
    return K.KERNELS[kernel], w


def _check_points(points, name):
    pts = np.ascontiguousarray(points, dtype=np.float64)
    if pts.ndim != 1 or pts.size == 0 or not np.all(np.isfinite(pts)) or np.any(np.diff(pts) <= 0.0):
        raise ValueError(f"{name} must be a non-empty, finite, strictly increasing 1D array")
    return pts


# ------------------------------------------------------------------ particles and segments
def _deposited(snap, include_walls):
    return np.ones(snap.n, dtype=bool) if include_walls else snap.group < 0


def _particle_volume(snap):
    """Area (2D: disks, or regular polygons where ``snap.extra`` has ``sides``) or volume (3D) of each grain."""
    sides = int(snap.extra.get("sides", 0)) if snap.dim == 2 else 0
    return measure(snap.radius, snap.dim, sides)


def _segments(snap, dep):
    """Contact segments ``(start [s, D], vec [s, D], force [s, D])`` as listed in the module docstring."""
    c = snap.contacts
    flat = c.j < 0
    j = np.where(flat, 0, c.j)
    dep_i = dep[c.i]
    dep_j = dep[j] & ~flat
    full = dep_i & (dep_j | flat)
    i_side = dep_i & ~dep_j & ~flat
    j_side = dep_j & ~dep_i
    start = np.concatenate((snap.x[c.i[full]], snap.x[c.i[i_side]], snap.x[j[j_side]]))
    reach_i = (snap.radius[c.i[i_side]] - 0.5 * c.overlap[i_side])[:, None]
    reach_j = (snap.radius[j[j_side]] - 0.5 * c.overlap[j_side])[:, None]
    vec = np.concatenate((c.branch[full], reach_i * c.normal[i_side], -reach_j * c.normal[j_side]))
    force = np.concatenate((c.force[full], c.force[i_side], -c.force[j_side]))
    return start, vec, force


def _fabric_per_particle(snap, dep):
    """``V_i sum_{c in i} n (x) n`` [n, D, D] for deposited grains (zeros elsewhere)."""
    c = snap.contacts
    dim = snap.dim
    nn = _outer(c.normal, c.normal)
    out = np.zeros((snap.n, dim * dim))
    for idx, valid in ((c.i, np.ones(len(c), dtype=bool)), (np.where(c.j < 0, 0, c.j), c.j >= 0)):
        keep = valid & dep[idx]
        for k in range(dim * dim):
            out[:, k] += np.bincount(idx[keep], weights=nn[keep, k], minlength=snap.n)
    return (out * _particle_volume(snap)[:, None]).reshape(snap.n, dim, dim)


def _outer(a, b):
    """Row-wise outer products, flattened: [n, Da * Db]."""
    return (a[:, :, None] * b[:, None, :]).reshape(len(a), a.shape[1] * b.shape[1])


def _particle_values(snap, dep):
    """Pass-1 values per deposited particle: [m, m v, V_p, fabric], and their column slices."""
    dim = snap.dim
    m = snap.mass[dep]
    vals = np.concatenate((m[:, None], m[:, None] * snap.v[dep], _particle_volume(snap)[dep, None],
                           _fabric_per_particle(snap, dep)[dep].reshape(-1, dim * dim)), axis=1)
    cols = {"density": slice(0, 1), "momentum": slice(1, 1 + dim), "volume_fraction": slice(1 + dim, 2 + dim),
            "fabric": slice(2 + dim, 2 + dim + dim * dim)}
    return np.ascontiguousarray(vals), cols


def _kinetic_values(fields, snap, dep, v):
    """``m_i v'_i (x) v'_i`` [n, D*D] with ``v' = v - V(r_i)``, ``v`` in the fields' component basis.

    Sets ``fields.data["velocity"]`` from the deposited density and momentum first.
    """
    fields.data["velocity"] = velocity(fields.data)
    dv = v - sample(fields, "velocity", snap.x[dep])
    dv = np.where(np.isfinite(dv), dv, 0.0)
    return _outer(snap.mass[dep, None] * dv, dv)


def _shape_fields(raw, cols, grid_shape, dim):
    out = {}
    for name, sl in cols.items():
        a = raw[..., sl]
        if sl.stop - sl.start == 1:
            a = a[..., 0]
        elif sl.stop - sl.start == dim * dim:
            a = a.reshape(grid_shape + (dim, dim))
        out[name] = np.ascontiguousarray(a)
    return out


def _period(snap, axis):
    """Box length along ``axis`` if periodic there, else 0."""
    return float(snap.box_hi[axis] - snap.box_lo[axis]) if snap.periodic[axis] else 0.0


# ------------------------------------------------------------------ profile
def profile(snapshot, points, *, axis=1, kernel="gaussian", width, include_walls=False, cross_section=None):
    """Coarse-grain a snapshot onto a 1D profile along ``axis``, averaging the other directions.

    ``phi(r - r_i) = psi(y - y_i) / A``: the 1D kernel ``psi`` of
    :mod:`micromacro.cg.kernels` along the axis over the cross-section ``A`` (the
    box's extent in the other directions: a length in 2D, an area in 3D), which is
    what averaging a kernel over the periodic directions amounts to. Along a
    periodic axis, images at +-L are included; the Lees-Edwards image above (axis
    1) carries the extra velocity ``le_rate L_y`` along x.

    Parameters
    ----------
    snapshot : Snapshot
    points : array_like [g]
        Strictly increasing grid coordinates along the axis (m); any spacing.
    axis : int
        Profile direction (0, 1 or 2).
    kernel : str
        ``"gaussian"``, ``"lucy"`` or ``"heaviside"``.
    width : float
        Kernel width w (m; the pipeline converts from units of d).
    include_walls : bool
        Treat wall grains as particles (module docstring).
    cross_section : float, optional
        Override of ``A`` (m^(D-1)).

    Returns
    -------
    Fields
        ``geometry="profile"``, grid ``{"x"|"y"|"z": points}``, Cartesian components.

    Raises
    ------
    ValueError
        Bad snapshot, kernel, width, points or axis; kernel support not smaller
        than the periodic box length.
    """
    _check_snapshot(snapshot)
    kind, w = _check_kernel(kernel, width)
    grid = _check_points(points, "points")
    dim = snapshot.dim
    if axis not in range(dim):
        raise ValueError(f"axis must be in [0, {dim}), got {axis!r}")
    period = _period(snapshot, axis)
    if period > 0.0 and K.support(kind, w) >= period:
        raise ValueError(f"kernel support {K.support(kind, w):.4g} m is not smaller than the periodic length {period:.4g} m")
    extent = snapshot.box_hi - snapshot.box_lo
    area = float(np.prod(np.delete(extent, axis))) if cross_section is None else float(cross_section)
    if not area > 0.0:
        raise ValueError(f"cross_section must be positive, got {area!r}")
    image_velocity = np.zeros(dim)
    if period > 0.0 and axis == 1:
        image_velocity[0] = snapshot.le_rate * period

    dep = _deposited(snapshot, include_walls)
    pos = np.ascontiguousarray(snapshot.x[dep, axis])
    vals, cols = _particle_values(snapshot, dep)
    shift = np.zeros_like(vals)
    shift[:, cols["momentum"]] = vals[:, :1] * image_velocity
    raw = K.deposit_points_1d(pos, vals, shift, grid, kind, w, period) / area
    data = _shape_fields(raw, cols, (grid.size,), dim)

    fields = Fields(geometry="profile", grid={AXES[axis]: grid}, kernel=kernel, width=w,
                    components=tuple(AXES[:dim]), data=data, units={},
                    attrs={"axis": int(axis), "period": period, "image_velocity": image_velocity,
                           "cross_section": area, "t_first": float(snapshot.t), "t_last": float(snapshot.t),
                           "n_snapshots": 1})
    kin = _kinetic_values(fields, snapshot, dep, snapshot.v[dep])
    data["kinetic_stress"] = (K.deposit_points_1d(pos, kin, np.zeros_like(kin), grid, kind, w, period)
                              / area).reshape(grid.size, dim, dim)

    start, vec, force = _segments(snapshot, dep)
    tens = _outer(force, vec)
    data["contact_stress"] = (K.deposit_segments_1d(np.ascontiguousarray(start[:, axis]), np.ascontiguousarray(vec[:, axis]),
                                                    tens, grid, kind, w, period) / area).reshape(grid.size, dim, dim)
    return complete(fields)


# ------------------------------------------------------------------ axisymmetric
def _cylindrical(x):
    """Rotation matrices [n, 3, 3] with rows (e_r, e_phi, e_z) at Cartesian positions ``x`` [n, 3]."""
    phi = np.arctan2(x[:, 1], x[:, 0])
    c, s = np.cos(phi), np.sin(phi)
    rot = np.zeros((len(x), 3, 3))
    rot[:, 0, 0], rot[:, 0, 1] = c, s
    rot[:, 1, 0], rot[:, 1, 1] = -s, c
    rot[:, 2, 2] = 1.0
    return rot


def axisymmetric(snapshot, r_points, z_points, *, kernel="gaussian", width, wedge=2.0 * np.pi,
                 include_walls=False, n_quad=4):
    """Coarse-grain a 3D snapshot onto an (r, z) grid, averaging the angle over a wedge.

    ``phi(r, z) = psi(r - r_i) psi(z - z_i) / (Theta r)``: the product kernel in the
    (r, z) plane over the arc length of the wedge of angle ``Theta`` at the field
    point, so that ``int rho Theta r dr dz = sum m_i`` exactly for kernels away from
    the axis. The cylinder axis is the z axis through x = y = 0. Vectors and tensors
    are given in the local basis (r, phi, z): each particle's own, and each
    quadrature node's along a branch.

    Parameters
    ----------
    snapshot : Snapshot
        A 3D snapshot (the wedge's angular periodicity is already resolved in the
        branch vectors).
    r_points, z_points : array_like
        Strictly increasing grid coordinates (m); r > 0.
    kernel, width, include_walls
        As in :func:`profile`.
    wedge : float
        Angle ``Theta`` of the simulated sector (rad), e.g. pi/2 for a quarter ring.
    n_quad : int
        Gauss-Legendre nodes of the branch line integral.

    Returns
    -------
    Fields
        ``geometry="axisymmetric"``, grid ``{"r", "z"}``, components ``("r", "phi", "z")``.
    """
    _check_snapshot(snapshot)
    if snapshot.dim != 3:
        raise ValueError(f"axisymmetric coarse-graining needs a 3D snapshot, got dim = {snapshot.dim}")
    kind, w = _check_kernel(kernel, width)
    rg = _check_points(r_points, "r_points")
    zg = _check_points(z_points, "z_points")
    if rg[0] <= 0.0:
        raise ValueError("r_points must be > 0 (fields are divided by the arc length Theta r)")
    if not (0.0 < wedge <= 2.0 * np.pi):
        raise ValueError(f"wedge must be an angle in (0, 2 pi], got {wedge!r}")
    if int(n_quad) < 1:
        raise ValueError(f"n_quad must be >= 1, got {n_quad!r}")
    nodes, weights = np.polynomial.legendre.leggauss(int(n_quad))
    nodes, weights = 0.5 * (nodes + 1.0), 0.5 * weights
    arc = wedge * rg[:, None]

    dep = _deposited(snapshot, include_walls)
    x = snapshot.x[dep]
    rot = _cylindrical(x)
    r, z = np.ascontiguousarray(np.hypot(x[:, 0], x[:, 1])), np.ascontiguousarray(x[:, 2])
    vals, cols = _particle_values(snapshot, dep)
    vals[:, cols["momentum"]] = np.einsum("nab,nb->na", rot, vals[:, cols["momentum"]])
    fab = vals[:, cols["fabric"]].reshape(-1, 3, 3)
    vals[:, cols["fabric"]] = np.einsum("nab,nbc,ndc->nad", rot, fab, rot).reshape(-1, 9)
    shape = (rg.size, zg.size)
    raw = K.deposit_points_2d(r, z, vals, rg, zg, kind, w) / arc[..., None]
    data = _shape_fields(raw, cols, shape, 3)

    fields = Fields(geometry="axisymmetric", grid={"r": rg, "z": zg}, kernel=kernel, width=w,
                    components=("r", "phi", "z"), data=data, units={},
                    attrs={"wedge": float(wedge), "n_quad": int(n_quad), "t_first": float(snapshot.t),
                           "t_last": float(snapshot.t), "n_snapshots": 1})
    kin = _kinetic_values(fields, snapshot, dep, np.einsum("nab,nb->na", rot, snapshot.v[dep]))
    data["kinetic_stress"] = (K.deposit_points_2d(r, z, kin, rg, zg, kind, w) / arc[..., None]).reshape(shape + (3, 3))

    start, vec, force = _segments(snapshot, dep)
    tens = np.ascontiguousarray(force[:, :, None] * vec[:, None, :])
    data["contact_stress"] = (K.deposit_segments_axisym(np.ascontiguousarray(start), np.ascontiguousarray(vec), tens,
                                                        rg, zg, kind, w, nodes, weights)
                              / arc[..., None]).reshape(shape + (3, 3))
    return complete(fields)


# ------------------------------------------------------------------ whole cell
def _inside_fraction(start, vec, lo, hi, axes):
    """Fraction of each segment ``start + t vec``, t in [0, 1], inside the box [lo, hi] along ``axes``."""
    t0 = np.zeros(len(start))
    t1 = np.ones(len(start))
    for a in axes:
        with np.errstate(divide="ignore", invalid="ignore"):
            ta = (lo[a] - start[:, a]) / vec[:, a]
            tb = (hi[a] - start[:, a]) / vec[:, a]
        moving = vec[:, a] != 0.0
        inside = (start[:, a] >= lo[a]) & (start[:, a] <= hi[a])
        t0 = np.where(moving, np.maximum(t0, np.minimum(ta, tb)), np.where(inside, t0, 1.0))
        t1 = np.where(moving, np.minimum(t1, np.maximum(ta, tb)), np.where(inside, t1, 0.0))
    return np.clip(t1 - t0, 0.0, 1.0)


def cell(snapshot, *, lo=None, hi=None, include_walls=False, v_ref=None):
    """Averages over a box region of the cell (0D coarse-graining).

    Particles count when their centre lies in ``[lo, hi)``; each contact segment
    with the exact fraction of its length inside the region. Along periodic axes
    the region must be the whole period (every particle and segment is inside).
    Kinetic fluctuations are taken relative to ``v_ref`` (e.g. a velocity profile
    sampled at the particles) or, by default, the region's mean velocity. The
    velocity gradient is the mass-weighted least-squares fit ``v_i ~ V + L (x_i - X)``.

    Parameters
    ----------
    snapshot : Snapshot
    lo, hi : array_like [D], optional
        Region corners (m); default the snapshot's box.
    include_walls : bool
        As in :func:`profile`.
    v_ref : array_like [n, D], optional
        Reference velocity of every particle (m/s).

    Returns
    -------
    Fields
        ``geometry="cell"``, no grid, ``kernel="box"``, width 0; attribute ``volume``.
    """
    _check_snapshot(snapshot)
    dim = snapshot.dim
    lo = np.array(snapshot.box_lo if lo is None else lo, dtype=np.float64)
    hi = np.array(snapshot.box_hi if hi is None else hi, dtype=np.float64)
    if lo.shape != (dim,) or hi.shape != (dim,) or np.any(hi <= lo):
        raise ValueError(f"cell region must be two [D] corners with hi > lo, got lo={lo}, hi={hi}")
    periodic = np.asarray(snapshot.periodic, dtype=bool)
    if np.any(periodic & ((lo != snapshot.box_lo) | (hi != snapshot.box_hi))):
        raise ValueError("cell region must span the whole box along periodic axes")
    clipped = [a for a in range(dim) if not periodic[a]]
    volume = float(np.prod(hi - lo))
    dep = _deposited(snapshot, include_walls)
    x = snapshot.x
    inside = dep & np.all((x[:, clipped] >= lo[clipped]) & (x[:, clipped] < hi[clipped]), axis=1)
    m = snapshot.mass[inside]
    mass = m.sum()
    momentum = (m[:, None] * snapshot.v[inside]).sum(axis=0)
    mean_v = momentum / mass if mass > 0.0 else np.full(dim, np.nan)
    if v_ref is None:
        ref = np.broadcast_to(mean_v, (int(inside.sum()), dim))
    else:
        v_ref = np.asarray(v_ref, dtype=np.float64)
        if v_ref.shape != (snapshot.n, dim):
            raise ValueError(f"v_ref must have shape {(snapshot.n, dim)}, got {v_ref.shape}")
        ref = v_ref[inside]
    vf = snapshot.v[inside] - ref
    start, vec, force = _segments(snapshot, dep)
    frac = _inside_fraction(start, vec, lo, hi, clipped)
    data = {
        "density": np.asarray(mass / volume),
        "momentum": momentum / volume,
        "volume_fraction": np.asarray(_particle_volume(snapshot)[inside].sum() / volume),
        "fabric": _fabric_per_particle(snapshot, dep)[inside].sum(axis=0) / volume,
        "kinetic_stress": np.einsum("n,na,nb->ab", m, vf, vf) / volume,
        "contact_stress": np.einsum("c,ca,cb->ab", frac, force, vec) / volume,
        "velocity_gradient": _regression_gradient(x[inside], snapshot.v[inside], m),
    }
    fields = Fields(geometry="cell", grid={}, kernel="box", width=0.0, components=tuple(AXES[:dim]), data=data,
                    units={}, attrs={"lo": lo, "hi": hi, "volume": volume, "t_first": float(snapshot.t),
                                     "t_last": float(snapshot.t), "n_snapshots": 1})
    return complete(fields)


def _regression_gradient(x, v, m):
    """Mass-weighted least-squares velocity gradient ``L`` [D, D] of ``v ~ V + L (x - X)``; NaN if ill-posed."""
    dim = x.shape[1]
    mass = m.sum()
    if mass <= 0.0:
        return np.full((dim, dim), np.nan)
    dx = x - (m[:, None] * x).sum(axis=0) / mass
    dv = v - (m[:, None] * v).sum(axis=0) / mass
    xx = np.einsum("n,na,nb->ab", m, dx, dx)
    vx = np.einsum("n,na,nb->ab", m, dv, dx)
    if np.linalg.matrix_rank(xx) < dim:
        return np.full((dim, dim), np.nan)
    return np.linalg.solve(xx.T, vx.T).T
