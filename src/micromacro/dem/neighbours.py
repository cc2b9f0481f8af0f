"""Neighbour search: cell list, half Verlet list with a skin, cell sorting, history carry-over.

This module owns which pairs the force loop visits. At each rebuild the grains are sorted by
cell (counting sort, stable, so deterministic) for memory locality, the tangential history of
the touching pairs is re-keyed to the new indices, and a half Verlet list (pairs ``i < j`` with
``|x_j - x_i| < r_i + r_j + skin`` under the minimum image, grains of the same rigid wall
excluded) is written in CSR form (``start`` [n+1], ``j`` [cap]). Capacity is allocated in Python;
the compiled build reports the number of pairs it needed and the caller regrows and calls
:func:`build_list` again (the history waits in the carry buffers meanwhile).

Rebuild criterion (checked in :mod:`micromacro.dem.engine`, rules documented at
:class:`~micromacro.dem.simulation.Simulation`): ``2 max_i |disp_i| + |Delta offset| > skin``, where
``disp_i`` is the displacement since the last build and ``Delta offset`` the change of the
Lees–Edwards shift since then (the images across the sheared boundary move by it; the same
correction as LAMMPS's box-change check), or its affine form about the streaming profile. Cells have size >= ``2 r_max + skin``; a periodic
axis with fewer than three cells is searched as one cell (so small test boxes work). In a Lees–Edwards box
the rows across the y boundary are searched around the x position shifted by the offset.

In a periodic wedge (:class:`micromacro.dem.space.Wedge`) the build first turns every grain that
left the sector back into it (position, velocity, spin, predicted velocities and its wall springs,
:func:`turn_grain`) and re-expresses each carried pair spring in its new owner's frame; a grain
within one list cutoff of a seam then also searches the cells around its own position turned
to the other seam, listing the pairs it finds with their image code (:func:`_wedge_scan`).
"""
from collections import namedtuple

import numpy as np

from micromacro.dem.space import (G_RIN, G_WEDGE, geom, image_k, le_offset, rot_k, rot_z, seam_distances, wedge_cs,
                                  wedge_turn, wgeom, wrap)
from micromacro.kernels import jit

#: Neighbour-list arrays. ``start`` int64[n+1], ``j`` int32[cap], ``sh`` int8[cap, 3] the image of j
#: seen from i (periods added along x, y, z; the y period also shifts x by the Lees–Edwards
#: offset), fixed between builds because positions are wrapped only at a build; ``hist`` [cap, hd] tangential
#: springs, ``pf`` [cap, dim] pair forces recorded at the last step of a chunk, ``chunk``
#: int64[chunks+1] grain ranges of the force-loop chunks; grid ``nc`` int64[3], ``cs``
#: float64[3] cell sizes; ``cell_start`` int64[ncell+1], ``cell_of`` int64[n]; ``perm``/``inv``
#: int64[n] scratch; carry buffers ``c_start`` int64[n+1], ``c_partner`` int32[cap],
#: ``c_hist`` [cap, hd]; ``info`` int64[4] = (pairs, builds, needed, 1 if a grain was closer to the
#: wedge's axis than r_inner at the last build else 0); ``finfo`` float64[2] =
#: (unwrapped Lees–Edwards shift at the last build, time of the last build, shift mod L_x at
#: the last build); scratch ``fs`` [n, 3] (in a wedge ``fs[:, 0]`` carries each grain's turn, old
#: order, from the wrap to the history carry of a build), ``iscr`` int64[n]. In a wedge ``sh[p, 0]``
#: holds the wedge image k (j's image is ``R(k Theta) x_j``; x and y are not periodic there) and
#: ``sh[p, 1]`` is 0. (The tuple's layout is part of the hot loops' speed: one more field here made
#: the 2D pair loop 8 % slower, hence the scratch column rather than a field of its own.)
NList = namedtuple("NList", "start j sh hist pf chunk nc cs cell_start cell_of perm inv c_start c_partner c_hist info finfo fs iscr")


def grid_for(box, r_max, skin):
    """Cell counts int64[3] and sizes float64[3] for list cutoff ``2 r_max + skin``."""
    rc = 2.0 * r_max + skin
    nc = np.ones(3, np.int64)
    cs = box.L.copy()
    for d in range(3):
        if box.L[d] > 0:
            k = int(np.floor(box.L[d] / rc))
            if box.periodic[d] and k < 3:
                k = 1
            nc[d] = max(k, 1)
            cs[d] = box.L[d] / nc[d]
    if box.geo[1] != 0.0 and nc[1] == 1:
        nc[0] = 1
        cs[0] = box.L[0]
    for d in range(3):
        if box.periodic[d] and box.L[d] < 2.0 * rc:
            raise ValueError(f"periodic axis {d}: box length {box.L[d]:g} < 2 * list cutoff {2 * rc:g}")
    return nc, cs


def allocate(n, dim, hd, cap, nc, cs, chunks):
    """Fresh :data:`NList` with capacity ``cap`` pairs, its pairs split into ``chunks`` work chunks."""
    cap = int(max(cap, 16))
    return NList(np.zeros(n + 1, np.int64), np.zeros(cap, np.int32), np.zeros((cap, 3), np.int8), np.zeros((cap, hd)),
                 np.zeros((cap, dim)),
                 np.zeros(chunks + 1, np.int64), nc, cs, np.zeros(int(np.prod(nc)) + 1, np.int64),
                 np.zeros(n, np.int64), np.zeros(n, np.int64), np.zeros(n, np.int64), np.zeros(n + 1, np.int64),
                 np.zeros(cap, np.int32), np.zeros((cap, hd)), np.zeros(4, np.int64), np.zeros(3), np.zeros((n, 3)),
                 np.zeros(n, np.int64))


def regrow(nl, cap):
    """Copy of ``nl`` with pair capacity ``cap`` (list arrays fresh; carry buffers kept)."""
    cap = int(cap)
    hd = nl.hist.shape[1]
    c_partner = np.zeros(cap, np.int32)
    c_hist = np.zeros((cap, hd))
    m = nl.c_partner.shape[0]
    c_partner[:m] = nl.c_partner
    c_hist[:m] = nl.c_hist
    return nl._replace(j=np.zeros(cap, np.int32), sh=np.zeros((cap, 3), np.int8), hist=np.zeros((cap, hd)),
                       pf=np.zeros((cap, nl.pf.shape[1])),
                       c_partner=c_partner, c_hist=c_hist)


@jit(inline="always")
def _cell1(u, lo, cs, nc):
    k = int(np.floor((u - lo) / cs))
    if k < 0:
        k = 0
    elif k >= nc:
        k = nc - 1
    return k


@jit()
def _permute_rows(a, perm, tmp):
    n = a.shape[0]
    w = a.shape[1]
    for i in range(n):
        for d in range(w):
            tmp[i, d] = a[perm[i], d]
    for i in range(n):
        for d in range(w):
            a[i, d] = tmp[i, d]


@jit()
def _permute_vec(a, perm, tmp):
    n = a.shape[0]
    for i in range(n):
        tmp[i, 0] = a[perm[i]]
    for i in range(n):
        a[i] = tmp[i, 0]


@jit()
def _permute_ivec(a, perm, tmp):
    n = a.shape[0]
    for i in range(n):
        tmp[i] = a[perm[i]]
    for i in range(n):
        a[i] = tmp[i]


@jit(inline="always")
def offset_at(box, t):
    """Lees–Edwards shift at time t (0 without shear)."""
    if box.geo[1] != 0.0:
        return le_offset(t, box)
    return 0.0


@jit(inline="always")
def _turn_row(a, i, c, s):
    a[i, 0], a[i, 1] = rot_z(a[i, 0], a[i, 1], c, s)


@jit()
def turn_grain(ps, fl, i, k, box):
    """Turn grain i by ``R(k Theta)`` about z: position, velocity, spin, the predicted velocities
    and its tangential springs with the (z-normal) flat walls."""
    c, s = wedge_cs(np.float64(k), box)
    _turn_row(ps.x, i, c, s)
    _turn_row(ps.v, i, c, s)
    if ps.om.shape[1] == 3:
        _turn_row(ps.om, i, c, s)
    if ps.vd.shape[0] > 0:
        _turn_row(ps.vd, i, c, s)
        if ps.om.shape[1] == 3:
            _turn_row(ps.omd, i, c, s)
    if fl.hist.shape[2] == 3:
        for kk in range(fl.hist.shape[0]):
            _turn_row(fl.hist[kk], i, c, s)


@jit()
def wedge_wrap(ps, nl, fl, box):
    """Turn every grain outside the wedge back into it; ``nl.fs[:, 0]`` records each turn (for the history
    carry that follows) and ``nl.info[3]`` whether a grain came closer to the axis than r_inner."""
    rin2 = box.geo[G_RIN] * box.geo[G_RIN]
    nl.info[3] = 0
    for i in range(ps.x.shape[0]):
        k = wedge_turn(ps.x[i, 0], ps.x[i, 1], box)
        nl.fs[i, 0] = k
        if k != 0:
            turn_grain(ps, fl, i, k, box)
        if not (ps.x[i, 0] * ps.x[i, 0] + ps.x[i, 1] * ps.x[i, 1] >= rin2):
            nl.info[3] = 1


@jit()
def sort_and_extract(ps, nl, fl, box, t):
    """Wrap positions into the box, sort grains by cell, move the touching pairs' history to the carry buffers.

    After it, particle arrays are in the new order, ``nl.cell_of`` holds the (sorted) cell of
    each grain, the carry buffers hold, per new owner ``i`` (the smaller index), the partner and the
    history oriented from ``i`` to the partner (3D vectors change sign when the orientation
    flips; the 2D scalar spring along ``t`` does not), and ``disp`` is zero.
    """
    n, dim = ps.x.shape
    off = offset_at(box, t)
    w = wgeom(box, off)
    wedge = box.geo[G_WEDGE] != 0.0
    pred = ps.vd.shape[0] > 0
    for i in range(n):  # positions are wrapped here only (Lees-Edwards remap of x and v_x, and of the
        x2 = ps.x[i, 2] if dim == 3 else 0.0  # dashpots' predicted v_x: both jump by the image speed)
        x0, x1, x2, vx = wrap(ps.x[i, 0], ps.x[i, 1], x2, ps.v[i, 0], w)
        ps.x[i, 0] = x0
        ps.x[i, 1] = x1
        if dim == 3:
            ps.x[i, 2] = x2
        if pred:
            ps.vd[i, 0] += vx - ps.v[i, 0]
        ps.v[i, 0] = vx
    if wedge:
        wedge_wrap(ps, nl, fl, box)
    ncell = nl.cell_start.shape[0] - 1
    cnt = nl.cell_start
    cnt[:] = 0
    lo0, lo1, lo2 = box.lo[0], box.lo[1], box.lo[2]
    cs0, cs1, cs2 = nl.cs[0], nl.cs[1], nl.cs[2]
    nc0, nc1, nc2 = nl.nc[0], nl.nc[1], nl.nc[2]
    for i in range(n):
        c = _cell1(ps.x[i, 0], lo0, cs0, nc0) + nc0 * _cell1(ps.x[i, 1], lo1, cs1, nc1)
        if dim == 3:
            c += nc0 * nc1 * _cell1(ps.x[i, 2], lo2, cs2, nc2)
        nl.cell_of[i] = c
        cnt[c + 1] += 1
    for c in range(ncell):
        cnt[c + 1] += cnt[c]
    cur = nl.iscr
    # stable counting sort: perm[new] = old
    pos = np.empty(ncell, np.int64)
    for c in range(ncell):
        pos[c] = cnt[c]
    for i in range(n):
        c = nl.cell_of[i]
        nl.perm[pos[c]] = i
        pos[c] += 1
    for k in range(n):
        nl.inv[nl.perm[k]] = k
    # history carry: count per new owner, then fill
    hd = nl.hist.shape[1]
    cs_ = nl.c_start
    cs_[:] = 0
    npairs = nl.info[0]
    if hd > 0:
        for i in range(n):
            for p in range(nl.start[i], nl.start[i + 1]):
                act = False
                for d in range(hd):
                    if nl.hist[p, d] != 0.0:
                        act = True
                if act:
                    a = nl.inv[i]
                    b = nl.inv[nl.j[p]]
                    cs_[min(a, b) + 1] += 1
        for k in range(n):
            cs_[k + 1] += cs_[k]
        for k in range(n):
            cur[k] = cs_[k]
        for i in range(n):
            for p in range(nl.start[i], nl.start[i + 1]):
                act = False
                for d in range(hd):
                    if nl.hist[p, d] != 0.0:
                        act = True
                if act:
                    a = nl.inv[i]
                    b = nl.inv[nl.j[p]]
                    o = min(a, b)
                    q = cur[o]
                    cur[o] += 1
                    nl.c_partner[q] = max(a, b)
                    # a 3D spring vector flips with the pair's orientation; the 2D scalar along
                    # t = (-n_y, n_x) does not (n and t both flip)
                    sgn = 1.0 if (a < b or hd == 1) else -1.0
                    if wedge:
                        # the spring lives in its owner's frame: the old owner's turn, or, when
                        # j becomes the owner, j's turn less the image code (i seen from j)
                        m = int(nl.fs[i, 0]) if a < b else int(nl.fs[nl.j[p], 0]) - nl.sh[p, 0]
                        h0, h1 = rot_k(nl.hist[p, 0], nl.hist[p, 1], m, box)
                        nl.c_hist[q, 0] = sgn * h0
                        nl.c_hist[q, 1] = sgn * h1
                        nl.c_hist[q, 2] = sgn * nl.hist[p, 2]
                    else:
                        for d in range(hd):
                            nl.c_hist[q, d] = sgn * nl.hist[p, d]
    # permute particle data
    _permute_rows(ps.x, nl.perm, nl.fs)
    _permute_rows(ps.v, nl.perm, nl.fs)
    _permute_rows(ps.f, nl.perm, nl.fs)
    if ps.om.shape[1] > 0:
        _permute_rows(ps.om, nl.perm, nl.fs)
        _permute_rows(ps.tq, nl.perm, nl.fs)
    if ps.vd.shape[0] > 0:
        _permute_rows(ps.vd, nl.perm, nl.fs)
        if ps.om.shape[1] > 0:
            _permute_rows(ps.omd, nl.perm, nl.fs)
    if ps.th.shape[1] > 0:
        _permute_rows(ps.th, nl.perm, nl.fs)
    _permute_vec(ps.radius, nl.perm, nl.fs)
    _permute_vec(ps.mass, nl.perm, nl.fs)
    _permute_vec(ps.invm, nl.perm, nl.fs)
    _permute_vec(ps.invI, nl.perm, nl.fs)
    _permute_vec(ps.cinvm, nl.perm, nl.fs)
    _permute_ivec(ps.order, nl.perm, nl.iscr)
    for i in range(n):
        nl.iscr[i] = ps.group[nl.perm[i]]
    for i in range(n):
        ps.group[i] = nl.iscr[i]
    for k in range(fl.hist.shape[0]):
        if hd > 0:
            _permute_rows(fl.hist[k], nl.perm, nl.fs)
    for i in range(n):
        nl.iscr[i] = nl.cell_of[nl.perm[i]]
    for i in range(n):
        nl.cell_of[i] = nl.iscr[i]
    ps.disp[:, :] = 0.0
    nl.finfo[0] = box.geo[1] * t
    nl.finfo[1] = t
    nl.finfo[2] = off
    nl.info[1] += 1
    return npairs


@jit(inline="always")
def _wedge_scan(ps, nl, box, i, k, cnt, cap, xr, yr, zr):
    """List grain i's partners ``j > i`` through the wedge image k: ``R(k Theta) x_j`` within
    ``r_i + r_j + skin`` of ``x_i``, found in the cells around ``R(-k Theta) x_i``. Returns the count."""
    nc0, nc1, nc2 = nl.nc[0], nl.nc[1], nl.nc[2]
    xi0 = ps.x[i, 0]
    xi1 = ps.x[i, 1]
    xi2 = ps.x[i, 2]
    ri = ps.radius[i]
    gi = ps.group[i]
    skin = box.geo[2]
    lz = box.L[2]
    pz = box.periodic[2] != 0
    cb, sb = wedge_cs(np.float64(-k), box)
    q0, q1 = rot_z(xi0, xi1, cb, sb)
    cx = _cell1(q0, box.lo[0], nl.cs[0], nc0)
    cy = _cell1(q1, box.lo[1], nl.cs[1], nc1)
    cz = nl.cell_of[i] // (nc0 * nc1)
    cj, sj = wedge_cs(np.float64(k), box)
    for dz in range(-zr, zr + 1):
        z = cz + dz
        if z < 0 or z >= nc2:
            if not pz:
                continue
            z = z % nc2
        for dy in range(-yr, yr + 1):
            y = cy + dy
            if y < 0 or y >= nc1:
                continue
            for dx in range(-xr, xr + 1):
                x = cx + dx
                if x < 0 or x >= nc0:
                    continue
                c = (z * nc1 + y) * nc0 + x
                for j in range(max(nl.cell_start[c], i + 1), nl.cell_start[c + 1]):
                    if gi >= 0 and ps.group[j] == gi:
                        continue
                    a, b = rot_z(ps.x[j, 0], ps.x[j, 1], cj, sj)
                    ddx = a - xi0
                    ddy = b - xi1
                    ddz = ps.x[j, 2] - xi2
                    kz = 0.0
                    if pz:
                        kz = -np.floor(ddz / lz + 0.5)
                        ddz += kz * lz
                    rc = ri + ps.radius[j] + skin
                    if ddx * ddx + ddy * ddy + ddz * ddz < rc * rc:
                        if cnt < cap:
                            nl.j[cnt] = j
                            nl.sh[cnt, 0] = np.int8(k)
                            nl.sh[cnt, 1] = np.int8(0)
                            nl.sh[cnt, 2] = np.int8(kz)
                        cnt += 1
    return cnt


@jit(error_model="numpy")
def build_list(ps, nl, box):
    """Write the half Verlet list (with each pair's image code) and restore the carried history.

    Returns the number of pairs; if it exceeds the capacity nothing but ``info[2]`` (needed) is
    meaningful and the caller must regrow and call again.
    """
    n, dim = ps.x.shape
    cap = nl.j.shape[0]
    skin = box.geo[2]
    nc0, nc1, nc2 = nl.nc[0], nl.nc[1], nl.nc[2]
    le = box.geo[1] != 0.0
    off = nl.finfo[2]
    lx, ly, lz = box.L[0], box.L[1], box.L[2]
    px = box.periodic[0] != 0
    # search +-1 cells; a periodic axis with fewer than three cells has one (grid_for), and a
    # non-periodic axis with two needs its neighbour cell too
    zr = 1 if nc2 >= 2 else 0
    yr = 1 if nc1 >= 2 else 0
    xr = 1 if nc0 >= 2 else 0
    # an axis searched as one periodic cell gives no image shift: fall back to the minimum image
    general = (box.periodic[1] != 0 and nc1 == 1) or (box.periodic[2] != 0 and nc2 == 1 and dim == 3)
    g = geom(box, off)
    wedge = box.geo[G_WEDGE] != 0.0
    rcut = box.geo[4]
    cnt = 0
    for i in range(n):
        nl.start[i] = cnt
        ci = nl.cell_of[i]
        cx = ci % nc0
        cy = (ci // nc0) % nc1
        cz = ci // (nc0 * nc1)
        ri = ps.radius[i]
        gi = ps.group[i]
        xi0 = ps.x[i, 0]
        xi1 = ps.x[i, 1]
        xi2 = ps.x[i, 2] if dim == 3 else 0.0
        for dz in range(-zr, zr + 1):
            z = cz + dz
            sz = 0.0  # shift bringing j's image next to i
            if z < 0 or z >= nc2:
                if box.periodic[2] == 0:
                    continue
                sz = lz if z >= nc2 else -lz
                z = z % nc2
            for dy in range(-yr, yr + 1):
                y = cy + dy
                xc = cx
                sy = 0.0
                sx = 0.0
                if y < 0 or y >= nc1:
                    if box.periodic[1] == 0:
                        continue
                    sy = ly if y >= nc1 else -ly
                    if le:
                        # row seen through the sheared image: centre on x -/+ offset
                        sx = off if y >= nc1 else -off
                        u = xi0 - box.lo[0] - sx
                        u -= lx * np.floor(u / lx)
                        xc = int(np.floor(u / nl.cs[0]))
                        if xc >= nc0:
                            xc = nc0 - 1
                    y = y % nc1
                for dx in range(-xr, xr + 1):
                    x = xc + dx
                    if x < 0 or x >= nc0:
                        if box.periodic[0] == 0:
                            continue
                        x = x % nc0
                    c = (z * nc1 + y) * nc0 + x
                    for j in range(max(nl.cell_start[c], i + 1), nl.cell_start[c + 1]):
                        if gi >= 0 and ps.group[j] == gi:
                            continue
                        if general:
                            ddx, ddy, ddz, kx, ky, kz = image_k(ps.x[j, 0] - xi0, ps.x[j, 1] - xi1,
                                                                (ps.x[j, 2] - xi2) if dim == 3 else 0.0, g)
                        else:
                            ky = sy / ly if sy != 0.0 else 0.0
                            kz = sz / lz if sz != 0.0 else 0.0
                            ddx = ps.x[j, 0] - xi0 + sx
                            kx = 0.0
                            if px:
                                kx = -np.floor(ddx / lx + 0.5)
                                ddx += kx * lx
                            ddy = ps.x[j, 1] - xi1 + sy
                            ddz = (ps.x[j, 2] - xi2 + sz) if dim == 3 else 0.0
                        rc = ri + ps.radius[j] + skin
                        if ddx * ddx + ddy * ddy + ddz * ddz < rc * rc:
                            if cnt < cap:
                                nl.j[cnt] = j
                                nl.sh[cnt, 0] = np.int8(kx)
                                nl.sh[cnt, 1] = np.int8(ky)
                                nl.sh[cnt, 2] = np.int8(kz)
                            cnt += 1
        if wedge:
            d0, d1 = seam_distances(xi0, xi1, box)
            if d0 < rcut:  # near seam 0: partners near seam Theta, seen turned back by -Theta
                cnt = _wedge_scan(ps, nl, box, i, -1, cnt, cap, xr, yr, zr)
            if d1 < rcut:  # near seam Theta: partners near seam 0, turned on by +Theta
                cnt = _wedge_scan(ps, nl, box, i, 1, cnt, cap, xr, yr, zr)
    nl.start[n] = cnt
    nl.info[2] = cnt
    if cnt > cap:
        return cnt
    nl.info[0] = cnt
    # restore history
    hd = nl.hist.shape[1]
    for i in range(n):
        q0 = nl.c_start[i]
        q1 = nl.c_start[i + 1]
        for p in range(nl.start[i], nl.start[i + 1]):
            jj = nl.j[p]
            found = -1
            for q in range(q0, q1):
                if nl.c_partner[q] == jj:
                    found = q
                    break
            if found >= 0:
                for d in range(hd):
                    nl.hist[p, d] = nl.c_hist[found, d]
            else:
                for d in range(hd):
                    nl.hist[p, d] = 0.0
    # chunks of equal pair counts
    chunks = nl.chunk.shape[0] - 1
    nl.chunk[0] = 0
    i = 0
    for c in range(1, chunks):
        target = (cnt * c) // chunks
        while i < n and nl.start[i] < target:
            i += 1
        nl.chunk[c] = i
    nl.chunk[chunks] = n
    return cnt
