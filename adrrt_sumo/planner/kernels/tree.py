"""The compiled RRT* core shared by every planner: Nearest, Steer, CollisionCheck, Near, ChooseParent,
Insert and Rewire once per sample, the goal query, Prune Path and the spatial buckets.

``TreeArrays`` holds the tree (built by ``adrrt_sumo.planner.tree.Tree``, updated in place here): node
positions ``X`` [N, 2], ``parent``, cost-to-come ``cost``, ``alive`` flags, child lists
(``first_child``, ``next_sibling``), grid buckets (``cell_head`` per cell, ``cell_next`` per node) over
``tgrid`` [5] = (x0, y0, cell_m, ncx, ncy), ``meta`` [4] = (nodes in all, alive, in the goal region, -),
the goal-region nodes ``goal_ids``, and scratch buffers.
"""

from __future__ import annotations

import math
from collections import namedtuple

import numpy as np
from numba import njit

from adrrt_sumo.planner.kernels.collision import leaf, point_free, segment_free

__all__ = ["TreeArrays", "extend_tree", "prune_tree", "rebuild_grid", "nearest_node", "gather_near",
           "keep_nearest", "near_cap", "insert_node", "reparent", "steer"]

TreeArrays = namedtuple("TreeArrays", [
    "X", "parent", "cost", "alive", "first_child", "next_sibling", "cell_head", "cell_next", "tgrid", "meta",
    "goal_ids", "near_buf", "near_d", "near_c", "near_ok", "stack"])


@njit(cache=True, inline="always")
def _tcell(tg, x, y):
    ncx = int(tg[3])
    ncy = int(tg[4])
    i = max(0, min(int((x - tg[0]) / tg[2]), ncx - 1))
    j = max(0, min(int((y - tg[1]) / tg[2]), ncy - 1))
    return i, j


@njit(cache=True, inline="always")
def _scan_cell(X, alive, cell_head, cell_next, c, x, y, best, bd2):
    """The nearest of cell ``c``'s alive nodes to (x, y) if nearer than ``best`` (squared distance ``bd2``)."""
    n = cell_head[c]
    while n >= 0:
        if alive[n]:
            dx = X[n, 0] - x
            dy = X[n, 1] - y
            d2 = dx * dx + dy * dy
            if d2 < bd2:
                bd2 = d2
                best = n
        n = cell_next[n]
    return best, bd2


@njit(cache=True, inline="always")
def _side_far(best, bd2, gap):
    """Whether a side of a ring, at least ``gap`` m away, cannot hold a node nearer than the best."""
    return best >= 0 and gap > 0.0 and gap * gap > bd2


@leaf
def nearest_node(X, alive, cell_head, cell_next, tg, x, y):
    """Nearest: the alive node nearest to (x, y) (-1 when none), searched ring by ring of buckets around
    the point's; a ring's side is skipped once it lies farther than the best node found."""
    ncx = int(tg[3])
    ncy = int(tg[4])
    h = tg[2]
    ci, cj = _tcell(tg, x, y)
    lx = x - (tg[0] + ci * h)  # the point's offset in its bucket (outside it when the point is off the grid)
    ly = y - (tg[1] + cj * h)
    best, bd2 = _scan_cell(X, alive, cell_head, cell_next, ci * ncy + cj, x, y, -1, np.inf)
    for ring in range(1, max(ncx, ncy) + 1):
        base = (ring - 1) * h
        if best >= 0 and base * base > bd2:
            break
        lo_j = max(cj - ring, 0)
        hi_j = min(cj + ring, ncy - 1)
        if ci - ring >= 0 and not _side_far(best, bd2, lx + base):
            for j in range(lo_j, hi_j + 1):
                best, bd2 = _scan_cell(X, alive, cell_head, cell_next, (ci - ring) * ncy + j, x, y, best, bd2)
        if ci + ring < ncx and not _side_far(best, bd2, h - lx + base):
            for j in range(lo_j, hi_j + 1):
                best, bd2 = _scan_cell(X, alive, cell_head, cell_next, (ci + ring) * ncy + j, x, y, best, bd2)
        lo_i = max(ci - ring + 1, 0)
        hi_i = min(ci + ring - 1, ncx - 1)
        if cj - ring >= 0 and not _side_far(best, bd2, ly + base):
            for i in range(lo_i, hi_i + 1):
                best, bd2 = _scan_cell(X, alive, cell_head, cell_next, i * ncy + cj - ring, x, y, best, bd2)
        if cj + ring < ncy and not _side_far(best, bd2, h - ly + base):
            for i in range(lo_i, hi_i + 1):
                best, bd2 = _scan_cell(X, alive, cell_head, cell_next, i * ncy + cj + ring, x, y, best, bd2)
    return best


@leaf
def _detach(first_child, next_sibling, parent, node):
    p = parent[node]
    if p < 0:
        return
    c = first_child[p]
    if c == node:
        first_child[p] = next_sibling[node]
    else:
        while c >= 0:
            nxt = next_sibling[c]
            if nxt == node:
                next_sibling[c] = next_sibling[node]
                break
            c = nxt
    next_sibling[node] = -1


@leaf
def _attach(first_child, next_sibling, parent, node, p):
    parent[node] = p
    next_sibling[node] = first_child[p]
    first_child[p] = node


@leaf
def _propagate(cost, first_child, next_sibling, stack, root, delta):
    top = 0
    c = first_child[root]
    while c >= 0:
        stack[top] = c
        top += 1
        c = next_sibling[c]
    while top > 0:
        top -= 1
        n = stack[top]
        cost[n] += delta
        c = first_child[n]
        while c >= 0:
            stack[top] = c
            top += 1
            c = next_sibling[c]


@leaf
def gather_near(X, alive, cell_head, cell_next, tg, x, y, r, nn, near_buf, near_d):
    """Near: every alive node within ``r`` of (x, y) into ``near_buf`` (with its distance in
    ``near_d``), plus node ``nn`` when it is not among them. Returns how many."""
    ncx = int(tg[3])
    ncy = int(tg[4])
    r2 = r * r
    k = 0
    ci, cj = _tcell(tg, x, y)
    span = int(math.ceil(r / tg[2]))
    has_nn = False
    for i in range(max(0, ci - span), min(ncx, ci + span + 1)):
        for j in range(max(0, cj - span), min(ncy, cj + span + 1)):
            n = cell_head[i * ncy + j]
            while n >= 0:
                if alive[n]:
                    ex = X[n, 0] - x
                    ey = X[n, 1] - y
                    e2 = ex * ex + ey * ey
                    if e2 <= r2 and k < near_buf.shape[0]:
                        near_buf[k] = n
                        near_d[k] = math.sqrt(e2)
                        k += 1
                        if n == nn:
                            has_nn = True
                n = cell_next[n]
    if not has_nn and k < near_buf.shape[0]:
        ex = X[nn, 0] - x
        ey = X[nn, 1] - y
        near_buf[k] = nn
        near_d[k] = math.sqrt(ex * ex + ey * ey)
        k += 1
    return k


@leaf
def keep_nearest(near_buf, near_d, k, m):
    """Reorder ``near_buf[:k]`` and ``near_d[:k]`` so that the first ``m`` are the ``m`` nearest (by
    ``near_d``; among equal distances, in no set order but the same on every run): quickselect in place.
    Returns min(k, m)."""
    if m >= k:
        return k
    lo = 0
    hi = k - 1
    while lo < hi:
        pivot = near_d[(lo + hi) // 2]
        i = lo
        j = hi
        while i <= j:
            while near_d[i] < pivot:
                i += 1
            while near_d[j] > pivot:
                j -= 1
            if i <= j:
                td = near_d[i]
                near_d[i] = near_d[j]
                near_d[j] = td
                tb = near_buf[i]
                near_buf[i] = near_buf[j]
                near_buf[j] = tb
                i += 1
                j -= 1
        if m - 1 <= j:
            hi = j
        elif m - 1 >= i:
            lo = i
        else:
            break
    return m


@njit(cache=True, inline="always")
def near_cap(cap_density, n_alive, r):
    """The most neighbours the radius law expects in a ball of radius ``r`` when the tree's ``n_alive``
    nodes (+1, the new one) are spread uniformly over the free space, times the cap's factor
    (``cap_density`` = factor x pi / free area, 1/m^2); 0: no cap (returns a count no near set reaches)."""
    if cap_density <= 0.0:
        return 1 << 62
    return max(1, int(math.ceil(cap_density * (n_alive + 1.0) * r * r)))


@leaf
def insert_node(X, parent, cost, alive, first_child, next_sibling, cell_head, cell_next, tg, meta, x, y, c, p):
    """Insert a node at (x, y) with cost-to-come ``c`` under parent ``p``; returns its index."""
    node = meta[0]
    X[node, 0] = x
    X[node, 1] = y
    cost[node] = c
    alive[node] = 1
    first_child[node] = -1
    next_sibling[node] = -1
    _attach(first_child, next_sibling, parent, node, p)
    ci, cj = _tcell(tg, x, y)
    cidx = ci * int(tg[4]) + cj
    cell_next[node] = cell_head[cidx]
    cell_head[cidx] = node
    meta[0] = node + 1
    meta[1] += 1
    return node


@leaf
def reparent(parent, cost, first_child, next_sibling, stack, m, node, new_cost):
    """Rewire: ``m`` moves under ``node`` at ``new_cost``; its descendants' costs follow."""
    delta = new_cost - cost[m]
    _detach(first_child, next_sibling, parent, m)
    _attach(first_child, next_sibling, parent, m, node)
    cost[m] = new_cost
    _propagate(cost, first_child, next_sibling, stack, m, delta)


@leaf
def steer(X, nn, sx, sy, eta):
    """Steer: (distance from node ``nn`` to the sample, the new point): the sample, or the point ``eta``
    towards it when it lies farther."""
    dx = sx - X[nn, 0]
    dy = sy - X[nn, 1]
    d = math.sqrt(dx * dx + dy * dy)
    if d > eta:
        return d, X[nn, 0] + eta * dx / d, X[nn, 1] + eta * dy / d
    return d, sx, sy


@njit(cache=True)
def extend_tree(tree, cd, samples, eta, gamma, gx, gy, goal_tol, cap_density, accepted):
    """Run the RRT* core (Nearest, Steer, CollisionCheck, Near, ChooseParent, Insert, Rewire) once per
    sample. ``accepted[k]`` is set to the new node's index or -1. With ``cap_density`` > 0 the near set
    keeps no more of its nearest nodes than ``near_cap`` allows. Returns the number of nodes added."""
    (X, parent, cost, alive, first_child, next_sibling, cell_head, cell_next, tg, meta, goal_ids,
     near_buf, near_d, near_c, near_ok, stack) = tree
    added = 0
    cap = X.shape[0]
    for s in range(samples.shape[0]):
        accepted[s] = -1
        if meta[0] >= cap:
            break
        sx = samples[s, 0]
        sy = samples[s, 1]
        nn = nearest_node(X, alive, cell_head, cell_next, tg, sx, sy)
        if nn < 0:
            continue
        d, nx_, ny_ = steer(X, nn, sx, sy, eta)
        if d < 1e-9:
            continue
        if not point_free(cd, nx_, ny_):
            continue
        n_alive = meta[1]
        r = min(gamma * math.sqrt(math.log(n_alive + 1.0) / (n_alive + 1.0)), eta)
        k = gather_near(X, alive, cell_head, cell_next, tg, nx_, ny_, r, nn, near_buf, near_d)
        k = keep_nearest(near_buf, near_d, k, near_cap(cap_density, n_alive, r))
        # ChooseParent: cheapest cost-to-come whose motion is free (checked in cost order, lazily)
        for q in range(k):
            near_c[q] = cost[near_buf[q]] + near_d[q]
            near_ok[q] = -1
        best = -1
        for _ in range(k):  # selection, not a sort: the cheapest is nearly always free
            q = -1
            qc = np.inf
            for i in range(k):
                if near_ok[i] == -1 and near_c[i] < qc:
                    qc = near_c[i]
                    q = i
            if q < 0:
                break
            m = near_buf[q]
            ok = segment_free(cd, X[m, 0], X[m, 1], nx_, ny_)
            near_ok[q] = 1 if ok else 0
            if ok:
                best = q
                break
        if best < 0:
            continue
        node = insert_node(X, parent, cost, alive, first_child, next_sibling, cell_head, cell_next, tg, meta, nx_, ny_,
                       near_c[best], near_buf[best])
        added += 1
        accepted[s] = node
        # Rewire: neighbours that get cheaper through the new node; descendants follow
        cn = cost[node]
        for q in range(k):
            m = near_buf[q]
            if q == best or m == parent[node]:
                continue
            newc = cn + near_d[q]
            if newc < cost[m] - 1e-12:
                if near_ok[q] == -1:
                    near_ok[q] = 1 if segment_free(cd, nx_, ny_, X[m, 0], X[m, 1]) else 0
                if near_ok[q] == 1:
                    reparent(parent, cost, first_child, next_sibling, stack, m, node, newc)
        # goal region
        gdx = gx - nx_
        gdy = gy - ny_
        if gdx * gdx + gdy * gdy <= goal_tol * goal_tol and meta[2] < goal_ids.shape[0]:
            if segment_free(cd, nx_, ny_, gx, gy):
                goal_ids[meta[2]] = node
                meta[2] += 1
    return added


@njit(cache=True)
def prune_tree(tree, gx, gy, c_best):
    """Prune Path: drop nodes that cannot lie on a path cheaper than ``c_best`` (cost-to-come plus the
    straight line to the goal exceeds it). Such a node's descendants satisfy the same inequality
    (triangle inequality), so whole subtrees go. Returns the number removed."""
    X, parent, cost, alive = tree.X, tree.parent, tree.cost, tree.alive
    first_child, next_sibling, meta = tree.first_child, tree.next_sibling, tree.meta
    removed = 0
    limit = c_best * (1.0 + 1e-9) + 1e-9
    for n in range(1, meta[0]):
        if alive[n]:
            h = math.sqrt((X[n, 0] - gx) ** 2 + (X[n, 1] - gy) ** 2)
            if cost[n] + h > limit:
                alive[n] = 0
                removed += 1
    # a live node under a dead parent (possible only through rounding) goes too
    changed = True
    while changed:
        changed = False
        for n in range(1, meta[0]):
            if alive[n] and parent[n] >= 0 and not alive[parent[n]]:
                alive[n] = 0
                removed += 1
                changed = True
    # unlink dead children from live parents so the child lists only hold live nodes
    for n in range(1, meta[0]):
        if not alive[n] and parent[n] >= 0 and alive[parent[n]]:
            _detach(first_child, next_sibling, parent, n)
            parent[n] = -1
    meta[1] -= removed
    return removed


@njit(cache=True)
def rebuild_grid(tree):
    """Relink the spatial buckets so they hold only alive nodes (after pruning)."""
    X, alive, cell_head, cell_next, tg, meta = tree.X, tree.alive, tree.cell_head, tree.cell_next, tree.tgrid, tree.meta
    ncy = int(tg[4])
    cell_head[:] = -1
    for n in range(meta[0]):
        cell_next[n] = -1
        if alive[n]:
            i, j = _tcell(tg, X[n, 0], X[n, 1])
            c = i * ncy + j
            cell_next[n] = cell_head[c]
            cell_head[c] = n
