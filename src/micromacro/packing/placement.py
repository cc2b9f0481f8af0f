"""Loose non-overlapping placement: random sequential addition (RSA).

:func:`random_placement` places disks or spheres in a periodic box or band; :func:`sequential_placement`
places spheres or disks at the candidate centres of any region, with rotated periodic images
(the angular wedge). Grains are placed largest first, each at uniform
random positions until one overlaps no grain already placed, so the start carries no lattice
order (a jittered lattice left a sixfold memory in the compressed packings of seed 002, seen in
the contact-normal histograms). 2D RSA of disks saturates near a solid fraction of 0.55; starts
at 0.4–0.5 place every grain in a few tries.
"""
import numpy as np


def random_placement(rng, radius, length, periodic_y=True, max_tries=2000):
    """Centres of disks (2D) or spheres (3D) placed without overlap in the box [0, L_x) × [0, L_y) (× [0, L_z)),
    periodic in x (and z).

    Parameters
    ----------
    rng : numpy.random.Generator
    radius : ndarray [n]
        Radii (m).
    length : sequence of float [dim]
        Box lengths L_x, L_y (, L_z) (m).
    periodic_y : bool
        Periodic in y as well (minimum image); otherwise every grain lies inside the band,
        r_i ≤ y_i ≤ L_y − r_i.
    max_tries : int
        Random positions tried per grain before giving up.

    Returns
    -------
    ndarray [n, dim]
        Centres (m) in the order of ``radius``.

    Raises
    ------
    RuntimeError
        When a grain finds no room (solid fraction too high for RSA: ≈ 0.55 in 2D, ≈ 0.38 in 3D).
    """
    radius = np.asarray(radius, dtype=float)
    length = np.asarray(length, dtype=float)
    if not periodic_y and length[1] < 2 * radius.max():
        raise RuntimeError(f"random_placement: band of height {length[1]:g} m is thinner than a grain")
    dim = length.size
    periodic = [axis != 1 or periodic_y for axis in range(dim)]
    order = np.argsort(-radius, kind="stable")
    x = np.zeros((len(radius), dim))
    for k, i in enumerate(order):
        placed = order[:k]
        lo = [0.0 if periodic[axis] else radius[i] for axis in range(dim)]
        for _ in range(max_tries):
            trial = np.array([rng.uniform(lo[axis], length[axis] - lo[axis]) for axis in range(dim)])
            sep = trial - x[placed]
            for axis in range(dim):
                if periodic[axis]:
                    sep[:, axis] -= length[axis] * np.round(sep[:, axis] / length[axis])
            if np.all(np.einsum("ij,ij->i", sep, sep) >= (radius[placed] + radius[i]) ** 2):
                x[i] = trial
                break
        else:
            raise RuntimeError(f"random_placement: no room for grain {k} of {len(radius)} after {max_tries} tries")
    return x


def sequential_placement(rng, radius, draw, turns=(), fixed=None, max_tries=2000):
    """Random sequential addition of spheres (or disks) at candidate centres of any region.

    Grains are placed largest first; each takes centres from ``draw(rng, r)`` until one
    overlaps no grain placed before it, no ``fixed`` grain, and none of them through the
    periodic images that the rotations ``turns`` make (a periodic angular wedge about z: the
    turns by ±Θ). A spatial hash of cell size 2 max(r) keeps each trial O(1).

    Parameters
    ----------
    rng : numpy.random.Generator
    radius : ndarray [n]
        Radii (m).
    draw : callable
        ``draw(rng, r) -> ndarray [dim]``: a candidate centre for a grain of radius r.
    turns : sequence of ndarray [dim, dim]
        Rotations mapping a centre to its periodic images (besides itself).
    fixed : (ndarray [m, dim], ndarray [m]), optional
        Centres and radii of grains already in place (walls).
    max_tries : int
        Candidates tried per grain before giving up.

    Returns
    -------
    ndarray [n, dim]
        Centres (m) in the order of ``radius``.

    Raises
    ------
    RuntimeError
        When a grain finds no room.
    """
    radius = np.asarray(radius, dtype=float)
    fx, fr = (np.zeros((0, 0)), np.zeros(0)) if fixed is None else (np.asarray(fixed[0], float),
                                                                      np.asarray(fixed[1], float))
    r_max = max(radius.max(initial=0.0), fr.max(initial=0.0))
    size = 2.0 * r_max
    cells = {}
    xs, rs = [], []

    def add(c, r):
        cells.setdefault(tuple(np.floor(c / size).astype(np.int64)), []).append(len(xs))
        xs.append(c)
        rs.append(r)

    def free_at(c, r):
        home = np.floor(c / size).astype(np.int64)
        for off in np.ndindex(*(3,) * c.size):
            for k in cells.get(tuple(home + np.asarray(off) - 1), ()):
                d = c - xs[k]
                if d @ d < (r + rs[k]) ** 2:
                    return False
        return True

    for c, r in zip(fx, fr):
        add(c, r)
    order = np.argsort(-radius, kind="stable")
    out = [None] * radius.size
    for k, i in enumerate(order):
        for _ in range(max_tries):
            c = np.asarray(draw(rng, radius[i]), dtype=float)
            if all(free_at(t @ c, radius[i]) for t in (np.eye(c.size), *turns)):
                out[i] = c
                add(c, radius[i])
                break
        else:
            raise RuntimeError(f"sequential_placement: no room for grain {k} of {radius.size} after {max_tries} tries")
    return np.array(out).reshape(radius.size, -1)
