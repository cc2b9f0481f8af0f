"""Statistics of the contact network: selection, rattlers, coordination, strong/weak networks,
force PDFs and contact classes by strain-rate direction.

This module owns the topological and force statistics of one snapshot's contacts.
Every function takes plain arrays or a :class:`~micromacro.io.snapshot.Contacts` /
:class:`~micromacro.io.snapshot.Snapshot` and returns numbers, arrays or small
dataclasses. Wall grains (``group >= 0``) and flat walls (``j < 0``) are never
counted as grains; whether their contacts enter a statistic is a parameter
(``exclude_walls``), because a wall contact does hold a grain (coordination) but
is not part of the bulk's force network (strong/weak, anisotropies).
"""
from dataclasses import dataclass

import numpy as np

from micromacro.io.snapshot import Contacts, Snapshot
from micromacro.micro.stress import strain_rate_directions


def _unpack(source, group=None, n=None):
    """``(contacts, group [n])`` from a Snapshot, or from Contacts with ``group`` or ``n`` (all free)."""
    if isinstance(source, Snapshot):
        return source.contacts, np.asarray(source.group)
    if not isinstance(source, Contacts):
        raise ValueError(f"expected a Snapshot or Contacts, got {type(source).__name__}")
    if group is not None:
        return source, np.asarray(group)
    if n is None:
        raise ValueError("with Contacts, give the particles' group array or their number n")
    return source, np.full(int(n), -1, dtype=np.int32)


def _free_ends(contacts, group):
    """Bool [c] masks: end i is a free grain, end j is a free grain (False for flat walls)."""
    if len(contacts) and (contacts.i.max() >= len(group) or contacts.j.max() >= len(group)):
        raise ValueError(f"contact indices exceed the number of particles {len(group)}")
    free_i = group[contacts.i] < 0
    free_j = (contacts.j >= 0) & (group[np.where(contacts.j < 0, 0, contacts.j)] < 0)
    return free_i, free_j


def select_contacts(source, *, exclude_walls=True, group=None):
    """The contacts of ``source`` between free grains (``exclude_walls=True``) or all of them.

    Parameters
    ----------
    source : Snapshot or Contacts
    exclude_walls : bool
        Drop contacts with a wall grain or a flat wall.
    group : int array [n], optional
        Particle groups when ``source`` is Contacts (without it only flat-wall
        contacts, ``j < 0``, can be recognised).

    Returns
    -------
    Contacts
    """
    if isinstance(source, Contacts) and group is None:
        return source.select(source.j >= 0) if exclude_walls else source
    contacts, grp = _unpack(source, group)
    if not exclude_walls:
        return contacts
    free_i, free_j = _free_ends(contacts, grp)
    return contacts.select(free_i & free_j)


# ------------------------------------------------------------------ rattlers and coordination
def _backbone(contacts, group, dim, f_min, rule):
    """Rattler mask [n] and per-grain count of force-bearing contacts with non-rattlers."""
    if rule not in ("iterative", "no_contact"):
        raise ValueError(f"rattler rule must be 'iterative' or 'no_contact', got {rule!r}")
    n = len(group)
    free = group < 0
    free_i, free_j = _free_ends(contacts, group)
    bearing = np.linalg.norm(contacts.force, axis=1) > f_min
    ci, cj = contacts.i[bearing], np.where(contacts.j < 0, 0, contacts.j)[bearing]
    fi, fj = free_i[bearing], free_j[bearing]
    rattler = np.zeros(n, dtype=bool)
    while True:
        # an end counts for a free grain when the partner is a wall or a non-rattler grain
        live_i = fi & ~rattler[ci] & (~fj | ~rattler[cj])
        live_j = fj & ~rattler[cj] & (~fi | ~rattler[ci])
        count = np.bincount(ci[live_i], minlength=n) + np.bincount(cj[live_j], minlength=n)
        threshold = dim + 1 if rule == "iterative" else 1
        new = free & ~rattler & (count < threshold)
        if not new.any():
            return rattler, count
        rattler |= new
        if rule == "no_contact":
            return rattler, count


def rattlers(source, *, group=None, n=None, f_min=0.0, rule="iterative"):
    """Rattler mask of the free grains.

    Rules: ``"iterative"`` -- repeatedly remove free grains with fewer than D + 1
    force-bearing contacts (``|f| > f_min``) with walls or with grains not yet
    removed, until none is left to remove (the stable backbone remains);
    ``"no_contact"`` -- grains with no force-bearing contact (seed 004, fig. 6:
    "particles with no contact").

    Parameters
    ----------
    source : Snapshot or Contacts
    group : int array [n], optional
        With Contacts: particle groups (else ``n`` grains, all free).
    n : int, optional
        Number of particles when ``source`` is Contacts without ``group``.
    f_min : float
        Force threshold of a force-bearing contact (N).
    rule : str

    Returns
    -------
    bool ndarray [n]
        True for rattlers (always False for wall grains).
    """
    contacts, grp = _unpack(source, group, n)
    return _backbone(contacts, grp, contacts.normal.shape[1], f_min, rule)[0]


@dataclass
class Coordination:
    """Coordination statistics of the free grains (seed 004, sec. 4.1 and fig. 7; seed 002).

    Attributes
    ----------
    Z : float
        Mean number of contacts per free grain, all listed contacts (free-free
        contacts count for both grains, wall contacts for the free one).
    z : float
        ``sum_c c P_c``: mean number of force-bearing backbone contacts per grain.
    z_star : float
        Rattler-corrected ``z / (1 - P_0)`` (seed 004).
    P0 : float
        Rattler fraction.
    P : ndarray
        Connectivity ``P_c``: fraction of free grains with exactly c backbone
        contacts (c = 0 .. max); rattlers count in ``P_0``.
    rattlers : ndarray
        Bool mask [n].
    n_grains : int
        Number of free grains.
    rule : str
        Rattler rule used (:func:`rattlers`).
    """

    Z: float
    z: float
    z_star: float
    P0: float
    P: np.ndarray
    rattlers: np.ndarray
    n_grains: int
    rule: str


def coordination(source, *, group=None, n=None, f_min=0.0, rule="iterative"):
    """Coordination number Z, connectivity P_c and rattler-corrected z* = z / (1 - P_0).

    Parameters are those of :func:`rattlers`.

    Returns
    -------
    Coordination
    """
    contacts, grp = _unpack(source, group, n)
    free = grp < 0
    n_free = int(free.sum())
    if n_free == 0:
        raise ValueError("coordination: no free grains")
    rattler, count = _backbone(contacts, grp, contacts.normal.shape[1], f_min, rule)
    count = np.where(free & ~rattler, count, 0)
    free_i, free_j = _free_ends(contacts, grp)
    total = np.bincount(contacts.i[free_i], minlength=len(grp)) + np.bincount(
        np.where(contacts.j < 0, 0, contacts.j)[free_j], minlength=len(grp))
    P = np.bincount(count[free]) / n_free
    z = float(np.sum(np.arange(P.size) * P))
    p0 = float(P[0])
    return Coordination(Z=float(total[free].sum() / n_free), z=z, z_star=z / (1.0 - p0) if p0 < 1.0 else np.nan,
                        P0=p0, P=P, rattlers=rattler, n_grains=n_free, rule=rule)


# ------------------------------------------------------------------ forces
def _magnitudes(source, exclude_walls, group):
    if isinstance(source, (Snapshot, Contacts)):
        return np.linalg.norm(select_contacts(source, exclude_walls=exclude_walls, group=group).force, axis=1)
    f = np.asarray(source, dtype=np.float64)
    if f.ndim != 1:
        raise ValueError(f"forces must be a 1D array of magnitudes, got shape {f.shape}")
    return f


@dataclass
class StrongWeak:
    """Strong (f >= <f>) and weak (f < <f>) networks (seed 002, sec. 2.3.1).

    Attributes
    ----------
    N_c, N_s, N_w : int
        Numbers of contacts: all, strong, weak.
    R_s, R_w : float
        Number ratios ``N_s / N_c`` and ``1 - R_s``.
    B_s, B_w : float
        Force-bearing ratios ``sum_{strong} f / sum f`` and ``1 - B_s``.
    f_mean : float
        Mean force magnitude (N).
    strong : ndarray
        Bool mask [N_c] of strong contacts.
    """

    N_c: int
    N_s: int
    N_w: int
    R_s: float
    R_w: float
    B_s: float
    B_w: float
    f_mean: float
    strong: np.ndarray


def strong_weak(source, *, exclude_walls=True, group=None):
    """Split contacts into strong and weak networks by the mean force magnitude.

    Parameters
    ----------
    source : array_like [c], Contacts or Snapshot
        Force magnitudes ``f_c`` (N), or contacts (``|force|`` is used).
    exclude_walls, group
        As in :func:`select_contacts` (for Contacts/Snapshot input).

    Returns
    -------
    StrongWeak
    """
    f = _magnitudes(source, exclude_walls, group)
    if f.size == 0:
        raise ValueError("strong_weak: no contacts")
    mean = float(f.mean())
    strong = f >= mean
    n_s = int(strong.sum())
    b_s = float(f[strong].sum() / f.sum()) if f.sum() > 0 else np.nan
    return StrongWeak(N_c=f.size, N_s=n_s, N_w=f.size - n_s, R_s=n_s / f.size, R_w=1.0 - n_s / f.size,
                      B_s=b_s, B_w=1.0 - b_s, f_mean=mean, strong=strong)


def force_pdf(forces, bins=50, range=None):
    """Probability density of normalised forces ``f* = f / <f>`` (seed 003, S4).

    Parameters
    ----------
    forces : array_like [c]
        Forces (N); signed normal forces are allowed (cohesion), the mean is the
        plain mean.
    bins : int or array_like
        Number of bins or bin edges in ``f*``.
    range : (float, float), optional
        Range of ``f*`` (default: the data's).

    Returns
    -------
    centres : ndarray [b]
        Bin centres in ``f*``.
    pdf : ndarray [b]
        Density, ``sum pdf * width = 1`` over the range.
    """
    f = np.asarray(forces, dtype=np.float64)
    if f.ndim != 1 or f.size == 0:
        raise ValueError("force_pdf: forces must be a non-empty 1D array")
    mean = f.mean()
    if mean == 0.0:
        raise ValueError("force_pdf: the mean force is zero; f/<f> is undefined")
    pdf, edges = np.histogram(f / mean, bins=bins, range=range, density=True)
    return 0.5 * (edges[1:] + edges[:-1]), pdf


# ------------------------------------------------------------------ contact classes
@dataclass
class ContactClasses:
    """Contacts classed by the strain-rate eigen-directions (seed 003, sec. C).

    Attributes
    ----------
    masks : dict of str -> bool ndarray [c]
        ``"compressive"``, ``"tensile"`` (and ``"neutral"`` in 3D): ``|n_c . n_lambda| >= threshold``.
    counts : dict of str -> int
    mean : dict of str -> float
        Mean force of each class (N; NaN when empty).
    excess : dict of str -> float
        ``f' = <f_class> - <f>`` (N).
    f_mean : float
        Mean force over all given contacts (N).
    """

    masks: dict
    counts: dict
    mean: dict
    excess: dict
    f_mean: float


def contact_classes(normals, forces, strain_rate, threshold=0.9):
    """Class contacts as compressive / tensile / neutral by their alignment with the strain-rate eigenvectors.

    Parameters
    ----------
    normals : array_like [c, D]
        Unit contact normals.
    forces : array_like [c]
        Contact forces (N), e.g. the signed normal force ``fn``.
    strain_rate : array_like [D, D] or [c, D, D]
        Local strain-rate tensor ``(L + L^T)/2`` (e.g. the coarse-grained field
        sampled at the contacts); directions as in
        :func:`micromacro.micro.stress.strain_rate_directions`.
    threshold : float
        Alignment threshold on ``|n_c . n_lambda|`` (0.9 in seed 003).

    Returns
    -------
    ContactClasses
    """
    n = np.asarray(normals, dtype=np.float64)
    f = np.asarray(forces, dtype=np.float64)
    if n.ndim != 2 or f.shape != (n.shape[0],):
        raise ValueError(f"normals must be [c, D] and forces [c], got {n.shape} and {f.shape}")
    if n.shape[0] == 0:
        raise ValueError("contact_classes: no contacts")
    if not 0.5 ** 0.5 < threshold <= 1.0:
        raise ValueError(f"threshold must lie in (1/sqrt 2, 1] so that classes are exclusive, got {threshold!r}")
    directions = strain_rate_directions(strain_rate)
    f_mean = float(f.mean())
    out = ContactClasses(masks={}, counts={}, mean={}, excess={}, f_mean=f_mean)
    for name in ("compressive", "tensile", "neutral"):
        if name not in directions:
            continue
        dirs = np.broadcast_to(directions[name], n.shape)
        mask = np.abs(np.sum(n * dirs, axis=1)) >= threshold
        mean = float(f[mask].mean()) if mask.any() else np.nan
        out.masks[name], out.counts[name] = mask, int(mask.sum())
        out.mean[name], out.excess[name] = mean, mean - f_mean
    return out
