"""Hand-built snapshots with known answers for the coarse-graining and microstructure tests.

No DEM engine: random gases with random contacts (for identities that hold for
any contact set), a triangular packing in exact static balance between walls, and
rings of particles for the axisymmetric geometry.
"""
import numpy as np

from micromacro.io.snapshot import Contacts, Snapshot


def minimum_image(vec, box_lo, box_hi, periodic, le_offset=0.0):
    """Minimum-image vectors [c, D] with the Lees-Edwards shift of the image above (y periodic)."""
    vec = np.array(vec, dtype=np.float64)
    length = np.asarray(box_hi) - np.asarray(box_lo)
    if periodic[1]:
        k = np.round(vec[:, 1] / length[1])
        vec[:, 1] -= k * length[1]
        vec[:, 0] -= k * le_offset
    for a in range(vec.shape[1]):
        if periodic[a] and a != 1:
            vec[:, a] -= np.round(vec[:, a] / length[a]) * length[a]
    return vec


def make_contacts(i, j, branch, force, overlap=None):
    """Contacts from pairs, branch vectors and forces (normal = unit branch; flat walls: j < 0)."""
    i = np.asarray(i, dtype=np.int32)
    j = np.asarray(j, dtype=np.int32)
    branch = np.asarray(branch, dtype=np.float64)
    force = np.asarray(force, dtype=np.float64)
    normal = branch / np.linalg.norm(branch, axis=1)[:, None]
    fn = np.sum(force * normal, axis=1)
    overlap = np.zeros(len(i)) if overlap is None else np.asarray(overlap, dtype=np.float64)
    return Contacts(i=i, j=j, branch=branch, normal=normal, force=force, fn=fn, ft=force - fn[:, None] * normal,
                    point=np.zeros_like(branch), overlap=overlap)


def random_gas(seed=0, n=60, dim=2, periodic=(True, True), le_offset=0.0, le_rate=0.0, n_walls=0, n_flat=0,
               n_contacts=90, cutoff=2.0, box=(10.0, 8.0, 6.0)):
    """Random particles in a box with random contacts between pairs closer than ``cutoff``.

    The first ``n_walls`` particles are wall grains (group 0); ``n_flat`` extra
    contacts touch a flat wall (j = -1) with a short branch. Radii 0.3-0.5,
    masses 0.5-1.5, velocities and forces random (the identities tested hold for
    any contact set).
    """
    rng = np.random.default_rng(seed)
    lo = np.zeros(dim)
    hi = np.array(box[:dim], dtype=np.float64)
    periodic = np.array(periodic[:dim] + (False,) * (dim - len(periodic)), dtype=bool)
    x = rng.random((n, dim)) * hi
    pairs = [(a, b) for a in range(n) for b in range(a + 1, n)]
    rng.shuffle(pairs)
    i, j, branch = [], [], []
    for a, b in pairs:
        vec = minimum_image((x[b] - x[a])[None], lo, hi, periodic, le_offset)[0]
        if 0.05 < np.linalg.norm(vec) < cutoff:
            i.append(a)
            j.append(b)
            branch.append(vec)
        if len(i) == n_contacts:
            break
    for k in rng.choice(n, n_flat, replace=False):
        i.append(k)
        j.append(-1)
        branch.append(rng.normal(size=dim) * 0.4)
    branch = np.array(branch)
    force = rng.normal(size=branch.shape) + 0.8 * branch
    group = np.full(n, -1, dtype=np.int32)
    group[:n_walls] = 0
    radius = rng.uniform(0.3, 0.5, n)
    overlap = rng.uniform(0.0, 0.05, len(i))
    return Snapshot(t=0.0, x=x, v=rng.normal(size=(n, dim)), omega=np.zeros((n, 0)), radius=radius,
                    mass=rng.uniform(0.5, 1.5, n), group=group, contacts=make_contacts(i, j, branch, force, overlap),
                    box_lo=lo, box_hi=hi, periodic=periodic, le_offset=le_offset, le_rate=le_rate)


def triangular_packing(columns=12, rows=14, d=1.0, f=2.0, seed=0, grain_wall=True):
    """Equal disks on a triangular lattice in exact static balance between a bottom and a top wall.

    Rows are horizontal (spacing ``h = d sqrt(3)/2``), periodic in x (width
    ``columns d``). Every inclined contact carries the same normal force ``f``;
    horizontal contacts carry a different force per row (any value balances);
    the walls hold the packing with ``2 f sin 60`` per grain. The bottom wall is a
    row of wall grains (``grain_wall=True``, group 0) or a flat wall, the top a flat
    wall (j = -2). Expected stress in the bulk: ``sigma_yy = P = 2 f sin 60 / d``,
    ``sigma_xy = 0``.

    Returns
    -------
    snapshot : Snapshot
    pressure : float
        Wall force per unit length ``P``.
    """
    rng = np.random.default_rng(seed)
    h = d * np.sqrt(3.0) / 2.0
    r = d / 2.0
    x, group = [], []
    first = 1 if grain_wall else 0
    for row in range(rows + first):
        for col in range(columns):
            x.append(((col + 0.5 * (row % 2)) * d, r + row * h))
            group.append(0 if (grain_wall and row == 0) else -1)
    x = np.array(x)
    idx = np.arange(len(x)).reshape(rows + first, columns)
    width = columns * d
    i, j, branch, force = [], [], [], []
    row_force = rng.uniform(0.5, 3.0, rows + first)
    s60 = np.sin(np.pi / 3)
    for row in range(rows + first):
        for col in range(columns):
            a = idx[row, col]
            b = idx[row, (col + 1) % columns]
            if group[a] < 0:
                i.append(a), j.append(b), branch.append((d, 0.0)), force.append((row_force[row], 0.0))
            if row + 1 < rows + first:
                shift = row % 2
                for dc, vec in ((shift - 1, (-0.5 * d, h)), (shift, (0.5 * d, h))):
                    up = idx[row + 1, (col + dc) % columns]
                    i.append(a), j.append(up), branch.append(vec), force.append(f * np.array(vec) / d)
    top = r + (rows + first - 1) * h
    for col in range(columns):
        a = idx[-1, col]
        i.append(a), j.append(-2), branch.append((0.0, r)), force.append((0.0, 2 * f * s60))
        if not grain_wall:
            b = idx[0, col]
            i.append(b), j.append(-1), branch.append((0.0, -r)), force.append((0.0, -2 * f * s60))
    n = len(x)
    group = np.array(group, dtype=np.int32)
    snap = Snapshot(t=0.0, x=x, v=np.zeros((n, 2)), omega=np.zeros((n, 0)), radius=np.full(n, r),
                    mass=np.full(n, np.pi * r * r), group=group,
                    contacts=make_contacts(i, j, branch, force), box_lo=np.array([0.0, 0.0 if not grain_wall else r]),
                    box_hi=np.array([width, top + r]), periodic=np.array([True, False]))
    return snap, 2 * f * s60 / d


def rings(r_values, z_values, per_ring=12, wedge=np.pi / 2, velocity=None, mass=1.0):
    """3D particles on rings (r_k, z_l), evenly spread in angle over a wedge, no contacts.

    ``velocity(x) -> v`` [n, 3] sets the velocities (default zero).
    """
    phi = (np.arange(per_ring) + 0.5) * wedge / per_ring
    rr, zz, pp = np.meshgrid(r_values, z_values, phi, indexing="ij")
    rr, zz, pp = rr.ravel(), zz.ravel(), pp.ravel()
    x = np.stack((rr * np.cos(pp), rr * np.sin(pp), zz), axis=1)
    n = len(x)
    v = np.zeros((n, 3)) if velocity is None else velocity(x)
    empty = make_contacts(np.zeros(0), np.zeros(0), np.zeros((0, 3)), np.zeros((0, 3)))
    return Snapshot(t=0.0, x=x, v=v, omega=np.zeros((n, 0)), radius=np.full(n, 0.01), mass=np.full(n, mass),
                    group=np.full(n, -1, dtype=np.int32), contacts=empty, box_lo=x.min(axis=0), box_hi=x.max(axis=0) + 1,
                    periodic=np.zeros(3, dtype=bool))
