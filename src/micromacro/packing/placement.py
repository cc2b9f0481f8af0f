"""Loose non-overlapping placement of disks: random sequential addition (RSA).

The one placement routine of the package. Grains are placed largest first, each at uniform
random positions until one overlaps no grain already placed, so the start carries no lattice
order (a jittered lattice left a sixfold memory in the compressed packings of seed 002, seen in
the contact-normal histograms). 2D RSA of disks saturates near a solid fraction of 0.55; starts
at 0.4–0.5 place every grain in a few tries.
"""
import numpy as np


def random_placement(rng, radius, length, periodic_y=True, max_tries=2000):
    """Centres of disks placed without overlap in the box [0, L_x) × [0, L_y), periodic in x.

    Parameters
    ----------
    rng : numpy.random.Generator
    radius : ndarray [n]
        Radii (m).
    length : (float, float)
        Box lengths L_x, L_y (m).
    periodic_y : bool
        Periodic in y as well (minimum image); otherwise every disk lies inside the band,
        r_i ≤ y_i ≤ L_y − r_i.
    max_tries : int
        Random positions tried per grain before giving up.

    Returns
    -------
    ndarray [n, 2]
        Centres (m) in the order of ``radius``.

    Raises
    ------
    RuntimeError
        When a grain finds no room (solid fraction too high for RSA).
    """
    radius = np.asarray(radius, dtype=float)
    length = np.asarray(length, dtype=float)
    if not periodic_y and length[1] < 2 * radius.max():
        raise RuntimeError(f"random_placement: band of height {length[1]:g} m is thinner than a grain")
    order = np.argsort(-radius, kind="stable")
    x = np.zeros((len(radius), 2))
    for k, i in enumerate(order):
        placed = order[:k]
        lo = 0.0 if periodic_y else radius[i]
        for _ in range(max_tries):
            trial = np.array([rng.uniform(0.0, length[0]), rng.uniform(lo, length[1] - lo)])
            sep = trial - x[placed]
            sep[:, 0] -= length[0] * np.round(sep[:, 0] / length[0])
            if periodic_y:
                sep[:, 1] -= length[1] * np.round(sep[:, 1] / length[1])
            if np.all(np.einsum("ij,ij->i", sep, sep) >= (radius[placed] + radius[i]) ** 2):
                x[i] = trial
                break
        else:
            raise RuntimeError(f"random_placement: no room for grain {k} of {len(radius)} after {max_tries} tries")
    return x
