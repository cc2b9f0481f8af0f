"""Coarse-graining benchmark: one dense sheared 2D snapshot onto a 200-point profile.

This module owns ``micromacro bench cg``. It builds, without the DEM engine and
deterministically from a seed, a snapshot like S1's (seed 002): ``N`` free
disks with diameters uniform in [0.8, 1.2] d (d = 1 mm), periodic width 200 d,
height set by the area fraction (0.83), between two rows of wall grains
(diameter d, spacing d). Positions start on a jittered triangular-like lattice
and are relaxed by repeated overlap removal (each overlapping pair pushed apart
by 40 % of its overlap, walls fixed; ``--relax`` sweeps), which leaves the
packing slightly compressed: about 3.2 contacts per free grain (wall contacts
included), median overlap 0.7 % of d. Contacts are the pairs with overlap >= 0, normal force
``k_n overlap`` (k_n = 5e5 N/m), a tangential force uniform in +-0.4 f_n;
velocities follow a linear shear profile (top wall at 0.5 m/s) plus 5 % noise.

It then times :func:`micromacro.cg.profile` (all fields: density, momentum,
velocity, volume fraction, kinetic and contact stress with wall contacts,
fabric, strain rate) with the 3w-truncated Gaussian of width w = d on a
200-point profile across the height, on one thread by default, after one
warm-up call (compilation). It prints the packing, kernel evaluations per second
(item x grid-point pairs inside the support) and, last, ``cg ms/snapshot: <ms>``:
the best of the repeats, the cost on an otherwise idle core (the median, printed
too, shows the contention of a shared machine).
"""
import argparse
import time

import numba
import numpy as np
from scipy.spatial import cKDTree

from micromacro.cg.coarse import profile
from micromacro.io.snapshot import Contacts, Snapshot

D = 1e-3  # mean diameter (m)


def _pairs(x, radius, box, cutoff):
    tree = cKDTree(x, boxsize=box)
    pairs = tree.query_pairs(cutoff, output_type="ndarray")
    pairs = pairs[np.lexsort((pairs[:, 1], pairs[:, 0]))]
    branch = x[pairs[:, 1]] - x[pairs[:, 0]]
    branch[:, 0] -= np.round(branch[:, 0] / box[0]) * box[0]
    dist = np.linalg.norm(branch, axis=1)
    overlap = radius[pairs[:, 0]] + radius[pairs[:, 1]] - dist
    return pairs, branch, dist, overlap


def sheared_packing(n=20000, columns=200, phi=0.83, relax=80, seed=0, v_top=0.5):
    """Deterministic dense sheared 2D snapshot (module docstring): ``n`` free disks + 2 wall rows.

    Returns
    -------
    Snapshot
        Box [0, columns d] x [-d, H + d], periodic in x; groups -1 (free), 0
        (bottom row), 1 (top row).
    """
    rng = np.random.default_rng(seed)
    radius = 0.5 * D * rng.uniform(0.8, 1.2, n)
    width = columns * D
    height = np.pi * np.sum(radius**2) / (phi * width)
    rows = -(-n // columns)
    col, row = np.arange(n) % columns, np.arange(n) // columns
    x = np.stack(((col + 0.5 + 0.5 * (row % 2)) * D, (row + 0.5) * height / rows), axis=1)
    x += rng.uniform(-0.2, 0.2, (n, 2)) * D
    wall_x = (np.arange(columns) + 0.5) * D
    walls = np.concatenate((np.stack((wall_x, np.full(columns, -0.5 * D)), 1),
                            np.stack((wall_x, np.full(columns, height + 0.5 * D)), 1)))
    x = np.concatenate((x, walls))
    radius = np.concatenate((radius, np.full(2 * columns, 0.5 * D)))
    group = np.concatenate((np.full(n, -1), np.zeros(columns), np.ones(columns))).astype(np.int32)
    box = np.array([width, 3.0 * height + 4.0 * D])
    free = group < 0
    for _ in range(relax):
        x[:, 0] %= width
        x[free, 1] = np.clip(x[free, 1], 0.0, height)
        pairs, branch, dist, overlap = _pairs(x + [0.0, D], radius, box, 1.2 * D)
        hit = overlap > 0.0
        push = branch[hit] / dist[hit, None] * (0.4 * overlap[hit])[:, None]
        for a in range(2):
            move = np.bincount(pairs[hit, 1], push[:, a], len(x)) - np.bincount(pairs[hit, 0], push[:, a], len(x))
            x[free, a] += move[free]
    x[:, 0] %= width
    x[free, 1] = np.clip(x[free, 1], 0.0, height)
    pairs, branch, dist, overlap = _pairs(x + [0.0, D], radius, box, 1.2 * D)
    keep = (overlap >= 0.0) & ~((group[pairs[:, 0]] >= 0) & (group[pairs[:, 1]] >= 0))  # no wall-wall bonds
    pairs, branch, dist, overlap = pairs[keep], branch[keep], dist[keep], overlap[keep]
    normal = branch / dist[:, None]
    fn = 5e5 * overlap
    tangent = np.stack((-normal[:, 1], normal[:, 0]), axis=1)
    ft = rng.uniform(-0.4, 0.4, len(fn))[:, None] * fn[:, None] * tangent
    force = fn[:, None] * normal + ft
    i, j = pairs[:, 0].astype(np.int32), pairs[:, 1].astype(np.int32)
    point = x[i] + (radius[i] - 0.5 * overlap)[:, None] * normal
    point[:, 0] %= width
    contacts = Contacts(i=i, j=j, branch=branch, normal=normal, force=force, fn=fn, ft=ft, point=point, overlap=overlap)
    v = np.zeros_like(x)
    v[:, 0] = v_top * np.clip(x[:, 1] / height, 0.0, 1.0)
    v[free] += 0.05 * v_top * rng.standard_normal((n, 2))
    mass = 2210.0 * np.pi * radius**2
    return Snapshot(t=0.0, x=x, v=v, omega=np.zeros((len(x), 0)), radius=radius, mass=mass, group=group,
                    contacts=contacts, box_lo=np.array([0.0, -D]), box_hi=np.array([width, height + D]),
                    periodic=np.array([True, False]))


def evaluations(snap, points, reach):
    """Number of (item, grid point) pairs inside the kernel support: two particle passes plus the contacts."""
    free = snap.group < 0
    y = np.sort(points)
    def count(a, b):
        return int(np.sum(np.searchsorted(y, b, side="right") - np.searchsorted(y, a, side="left")))
    yp = snap.x[free, 1]
    c = snap.contacts
    y0 = snap.x[c.i, 1]
    y1 = y0 + c.branch[:, 1]
    return 2 * count(yp - reach, yp + reach) + count(np.minimum(y0, y1) - reach, np.maximum(y0, y1) + reach)


def main(argv=None):
    """``micromacro bench cg [--particles N] [--points G] [--repeats R] [--relax S] [--threads T] [--seed K]``."""
    parser = argparse.ArgumentParser(prog="micromacro bench cg", description=__doc__.split("\n\n")[0])
    parser.add_argument("--particles", type=int, default=20000)
    parser.add_argument("--points", type=int, default=200)
    parser.add_argument("--repeats", type=int, default=7)
    parser.add_argument("--relax", type=int, default=80, help="overlap-removal sweeps of the packing")
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)
    previous = numba.get_num_threads()
    numba.set_num_threads(min(args.threads, numba.config.NUMBA_NUM_THREADS))
    try:
        return _run(args)
    finally:
        numba.set_num_threads(previous)


def _run(args):
    snap = sheared_packing(n=args.particles, relax=args.relax, seed=args.seed)
    free = snap.group < 0
    height = snap.box_hi[1] - D
    width = snap.box_hi[0] - snap.box_lo[0]
    phi = np.pi * np.sum(snap.radius[free] ** 2) / (width * height)
    c = snap.contacts
    z = (2 * np.sum(free[c.i] & free[c.j]) + np.sum(free[c.i] ^ free[c.j])) / free.sum()
    points = np.linspace(0.0, height, args.points)
    print(f"packing: {free.sum()} free disks, {len(c)} contacts, area fraction {phi:.3f}, "
          f"Z = {z:.2f}, median overlap/d = {np.median(c.overlap) / D:.4f}")
    profile(snap, points, width=D)  # compile / load the kernels
    times = []
    for _ in range(args.repeats):
        t0 = time.perf_counter()
        profile(snap, points, width=D)
        times.append(time.perf_counter() - t0)
    best, median = 1e3 * min(times), 1e3 * float(np.median(times))
    evals = evaluations(snap, points, 3.0 * D)
    print(f"kernel: gaussian w = d cut at 3w, {args.points} points, threads {numba.get_num_threads()}")
    print(f"evaluations/s: {evals / (best * 1e-3):.4g} ({evals} per snapshot; median {median:.2f} ms "
          f"over {args.repeats} repeats)")
    print(f"cg ms/snapshot: {best:.2f}")
    return 0
