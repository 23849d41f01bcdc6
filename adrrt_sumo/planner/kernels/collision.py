"""Compiled (numba) exact point and segment tests against polygon edges on a cell grid.

``CollisionData`` holds the arrays (built by ``adrrt_sumo.planner.collision.PolygonCollisionChecker``):
``bounds`` [4], ``grid`` [3] = (cell_m, ncx, ncy), ``cell_state`` [ncx*ncy] (0 free, 1 blocked, 2 mixed),
the edges ``ax, ay, bx, by``, per cell the edges (``cell_edge_ptr``/``cell_edge_idx``) and obstacles
(``cell_poly_ptr``/``cell_poly_idx``) touching it, each obstacle's edges (``poly_edge_ptr``), the space
boundary's edges ``space_edges`` [2] = (first, end) or (0, 0), ``cell_space`` (cell touches the space
boundary), and ``stamp`` (a scratch counter and per-edge marks).
"""

from __future__ import annotations

from collections import namedtuple

import numpy as np
from numba import njit

__all__ = ["CollisionData", "leaf", "classify_cells", "point_free", "points_free", "segment_free", "segments_free",
           "segments_free_from", "shortcut_indices"]

CollisionData = namedtuple("CollisionData", [
    "bounds", "grid", "cell_state", "ax", "ay", "bx", "by", "cell_edge_ptr", "cell_edge_idx", "cell_poly_ptr",
    "cell_poly_idx", "poly_edge_ptr", "space_edges", "cell_space", "stamp"])

# Helpers called per sample and per candidate edge are compiled without numba's reference counting:
# they read and write arrays they are given but never create one, and with counting every call increfs
# and decrefs each array argument (15 for the collision data), measured at ~200 ns a call against ~30 ns
# without (analysis/bench_kernels.py).
leaf = njit(cache=True, _nrt=False)


@njit(cache=True, inline="always")
def _parity(ax, ay, bx, by, lo, hi, x, y):
    inside = False
    for e in range(lo, hi):
        y1 = ay[e]
        y2 = by[e]
        if (y1 > y) != (y2 > y):
            xc = ax[e] + (y - y1) * (bx[e] - ax[e]) / (y2 - y1)
            if x < xc:
                inside = not inside
    return inside


@leaf
def point_free(cd, x, y):
    """True when (x, y) lies in the space and outside every obstacle (points on an edge are rare;
    the crossing rule decides them)."""
    bounds, grid, cell_state, ax, ay, bx, by, cep, cei, cpp, cpi, pep, sp, cspace, stamp = cd
    if not (bounds[0] <= x <= bounds[2] and bounds[1] <= y <= bounds[3]):
        return False
    h = grid[0]
    ncx = int(grid[1])
    ncy = int(grid[2])
    i = min(int((x - bounds[0]) / h), ncx - 1)
    j = min(int((y - bounds[1]) / h), ncy - 1)
    c = i * ncy + j
    s = cell_state[c]
    if s == 0:
        return True
    if s == 1:
        return False
    for k in range(cpp[c], cpp[c + 1]):
        p = cpi[k]
        if _parity(ax, ay, bx, by, pep[p], pep[p + 1], x, y):
            return False
    if cspace[c] and sp[1] > sp[0]:
        if not _parity(ax, ay, bx, by, sp[0], sp[1], x, y):
            return False
    return True


@njit(cache=True)
def classify_cells(bounds, h, ncx, ncy, ax, ay, bx, by, cep, cpp, cpi, pep, sp, cspace):
    """Each cell's state. A cell that no edge of the space boundary reaches lies wholly inside or wholly
    outside the space (outside: 1, blocked). Else 2 (mixed) when an edge's bounding box covers it; else
    no boundary crosses the cell, so one point of it (inside the bounds) decides it: 1 blocked, 0 free."""
    state = np.zeros(ncx * ncy, dtype=np.int8)
    has_space = sp[1] > sp[0]
    for i in range(ncx):
        x = 0.5 * (bounds[0] + i * h + min(bounds[0] + (i + 1) * h, bounds[2]))
        for j in range(ncy):
            c = i * ncy + j
            y = 0.5 * (bounds[1] + j * h + min(bounds[1] + (j + 1) * h, bounds[3]))
            if has_space and not cspace[c] and not _parity(ax, ay, bx, by, sp[0], sp[1], x, y):
                state[c] = 1
                continue
            if cep[c + 1] > cep[c]:
                state[c] = 2
                continue
            blocked = False
            for k in range(cpp[c], cpp[c + 1]):
                p = cpi[k]
                if _parity(ax, ay, bx, by, pep[p], pep[p + 1], x, y):
                    blocked = True
                    break
            state[c] = 1 if blocked else 0
    return state


@njit(cache=True, inline="always")
def _seg_edge_hit(px, py, qx, qy, x1, y1, x2, y2):
    # closed segments: touching counts; bounding boxes must overlap (settles collinear pairs exactly)
    if max(px, qx) < min(x1, x2) or min(px, qx) > max(x1, x2):
        return False
    if max(py, qy) < min(y1, y2) or min(py, qy) > max(y1, y2):
        return False
    ex = x2 - x1
    ey = y2 - y1
    d1 = ex * (py - y1) - ey * (px - x1)
    d2 = ex * (qy - y1) - ey * (qx - x1)
    if d1 * d2 > 0:
        return False
    sx = qx - px
    sy = qy - py
    d3 = sx * (y1 - py) - sy * (x1 - px)
    d4 = sx * (y2 - py) - sy * (x2 - px)
    return d3 * d4 <= 0


@leaf
def segment_free(cd, px, py, qx, qy):
    """True when the closed segment p-q touches no edge (endpoints are assumed valid states)."""
    bounds, grid, cell_state, ax, ay, bx, by, cep, cei, cpp, cpi, pep, sp, cspace, stamp = cd
    if ax.shape[0] == 0:
        return True
    h = grid[0]
    ncx = int(grid[1])
    ncy = int(grid[2])
    i0 = max(0, min(int((min(px, qx) - bounds[0]) / h), ncx - 1))
    i1 = max(0, min(int((max(px, qx) - bounds[0]) / h), ncx - 1))
    j0 = max(0, min(int((min(py, qy) - bounds[1]) / h), ncy - 1))
    j1 = max(0, min(int((max(py, qy) - bounds[1]) / h), ncy - 1))
    stamp[0] += 1
    mark = stamp[0]
    seen = stamp[1:]
    for i in range(i0, i1 + 1):
        for j in range(j0, j1 + 1):
            c = i * ncy + j
            if cell_state[c] == 0:
                continue
            for k in range(cep[c], cep[c + 1]):
                e = cei[k]
                if seen[e] == mark:
                    continue
                seen[e] = mark
                if _seg_edge_hit(px, py, qx, qy, ax[e], ay[e], bx[e], by[e]):
                    return False
    return True


@njit(cache=True)
def segments_free_from(cd, px, py, qs):
    out = np.empty(qs.shape[0], dtype=np.bool_)
    for k in range(qs.shape[0]):
        out[k] = segment_free(cd, px, py, qs[k, 0], qs[k, 1])
    return out


@njit(cache=True)
def segments_free(cd, a, b):
    out = np.empty(a.shape[0], dtype=np.bool_)
    for k in range(a.shape[0]):
        out[k] = segment_free(cd, a[k, 0], a[k, 1], b[k, 0], b[k, 1])
    return out


@njit(cache=True)
def points_free(cd, pts):
    out = np.empty(pts.shape[0], dtype=np.bool_)
    for k in range(pts.shape[0]):
        out[k] = point_free(cd, pts[k, 0], pts[k, 1])
    return out


@njit(cache=True)
def shortcut_indices(cd, path):
    """Greedy shortcutting of ``path``: from each kept vertex, the farthest later vertex in straight
    sight (the next one when none farther is). Returns the kept vertices' indices."""
    n = path.shape[0]
    keep = np.empty(n, dtype=np.int64)
    keep[0] = 0
    count = 1
    i = 0
    while i < n - 1:
        j = i + 1
        for c in range(n - 1, i, -1):
            if segment_free(cd, path[i, 0], path[i, 1], path[c, 0], path[c, 1]):
                j = c
                break
        keep[count] = j
        count += 1
        i = j
    return keep[:count]
