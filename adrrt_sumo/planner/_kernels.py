"""Compiled (numba) inner loops: exact point and segment tests against polygon edges, and the RRT* tree
extension shared by every planner. Python code builds the arrays; these functions only read them
(collision data) or update them in place (tree).

Collision data ``cd`` is a tuple (see ``PolygonCollisionChecker.kernel_data``):
(bounds[4], grid[3] = (cell_m, ncx, ncy), cell_state[ncx*ncy] (0 free, 1 blocked, 2 mixed),
ax, ay, bx, by (edges), cell_edge_ptr, cell_edge_idx, cell_poly_ptr, cell_poly_idx, poly_edge_ptr,
space_edges[2] (first, end) or (0, 0), cell_space[ncx*ncy] (cell touches the space boundary), stamp).
"""

from __future__ import annotations

import math
from heapq import heappop as heapq_pop
from heapq import heappush as heapq_push

import numpy as np
from numba import njit

__all__ = ["point_free", "segment_free", "segments_free_from", "extend_tree", "prune_tree", "best_goal"]

_EPS = 1e-9

# The helpers the core calls per sample and per candidate edge are compiled without numba's reference
# counting: they read and write arrays they are given but never create one, and with counting every
# call increfs and decrefs each array argument (15 for the checker's tuple), measured at ~200 ns a call
# against ~30 ns without (analysis/bench_kernels.py).
_leaf = njit(cache=True, _nrt=False)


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


@_leaf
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


@_leaf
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


# ---------------------------------------------------------------------------------------------------------
# tree = (X[N,2], parent[N], cost[N], alive[N] u1, first_child[N], next_sibling[N], cell_head[C],
#         cell_next[N], tgrid[5] = (x0, y0, cell_m, ncx, ncy), meta[4] = (n_total, n_alive, n_goal, _),
#         goal_ids[N], buffers...)


@njit(cache=True, inline="always")
def _tcell(tg, x, y):
    ncx = int(tg[3])
    ncy = int(tg[4])
    i = max(0, min(int((x - tg[0]) / tg[2]), ncx - 1))
    j = max(0, min(int((y - tg[1]) / tg[2]), ncy - 1))
    return i, j


@_leaf
def _nearest(X, alive, cell_head, cell_next, tg, x, y):
    ncx = int(tg[3])
    ncy = int(tg[4])
    h = tg[2]
    ci, cj = _tcell(tg, x, y)
    best = -1
    bd2 = np.inf
    rmax = max(ncx, ncy)
    for ring in range(rmax + 1):
        if best >= 0 and ring > 0 and ((ring - 1) * h) ** 2 > bd2:
            break
        for i in range(ci - ring, ci + ring + 1):
            if i < 0 or i >= ncx:
                continue
            edge_row = i == ci - ring or i == ci + ring
            step = 1 if edge_row else 2 * ring
            j = cj - ring
            while j <= cj + ring:
                if 0 <= j < ncy:
                    n = cell_head[i * ncy + j]
                    while n >= 0:
                        if alive[n]:
                            dx = X[n, 0] - x
                            dy = X[n, 1] - y
                            d2 = dx * dx + dy * dy
                            if d2 < bd2:
                                bd2 = d2
                                best = n
                        n = cell_next[n]
                if step == 0:
                    break
                j += step
    return best


@_leaf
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


@_leaf
def _attach(first_child, next_sibling, parent, node, p):
    parent[node] = p
    next_sibling[node] = first_child[p]
    first_child[p] = node


@_leaf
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


@njit(cache=True)
def extend_tree(tree, cd, samples, eta, gamma, gx, gy, goal_tol, accepted):
    """Run the RRT* core (Nearest, Steer, CollisionCheck, Near, ChooseParent, Insert, Rewire) once per
    sample. ``accepted[k]`` is set to the new node's index or -1. Returns the number of nodes added."""
    (X, parent, cost, alive, first_child, next_sibling, cell_head, cell_next, tg, meta, goal_ids,
     near_buf, near_d, near_c, near_ok, stack) = tree
    ncy = int(tg[4])
    h = tg[2]
    added = 0
    cap = X.shape[0]
    for s in range(samples.shape[0]):
        accepted[s] = -1
        n_total = meta[0]
        if n_total >= cap:
            break
        sx = samples[s, 0]
        sy = samples[s, 1]
        nn = _nearest(X, alive, cell_head, cell_next, tg, sx, sy)
        if nn < 0:
            continue
        dx = sx - X[nn, 0]
        dy = sy - X[nn, 1]
        d = math.sqrt(dx * dx + dy * dy)
        if d < 1e-9:
            continue
        if d > eta:
            nx_ = X[nn, 0] + eta * dx / d
            ny_ = X[nn, 1] + eta * dy / d
        else:
            nx_ = sx
            ny_ = sy
        if not point_free(cd, nx_, ny_):
            continue
        n_alive = meta[1]
        r = min(gamma * math.sqrt(math.log(n_alive + 1.0) / (n_alive + 1.0)), eta)
        r2 = r * r
        # Near: every alive node within r, plus the nearest node itself
        k = 0
        ci, cj = _tcell(tg, nx_, ny_)
        span = int(math.ceil(r / h))
        ncx = int(tg[3])
        has_nn = False
        for i in range(max(0, ci - span), min(ncx, ci + span + 1)):
            for j in range(max(0, cj - span), min(ncy, cj + span + 1)):
                n = cell_head[i * ncy + j]
                while n >= 0:
                    if alive[n]:
                        ex = X[n, 0] - nx_
                        ey = X[n, 1] - ny_
                        e2 = ex * ex + ey * ey
                        if e2 <= r2 and k < near_buf.shape[0]:
                            near_buf[k] = n
                            near_d[k] = math.sqrt(e2)
                            k += 1
                            if n == nn:
                                has_nn = True
                    n = cell_next[n]
        if not has_nn and k < near_buf.shape[0]:
            ex = X[nn, 0] - nx_
            ey = X[nn, 1] - ny_
            near_buf[k] = nn
            near_d[k] = math.sqrt(ex * ex + ey * ey)
            k += 1
        # ChooseParent: cheapest cost-to-come whose motion is free (checked in cost order, lazily)
        for q in range(k):
            near_c[q] = cost[near_buf[q]] + near_d[q]
            near_ok[q] = -1
        order = np.argsort(near_c[:k])
        best = -1
        for oi in range(k):
            q = order[oi]
            m = near_buf[q]
            ok = segment_free(cd, X[m, 0], X[m, 1], nx_, ny_)
            near_ok[q] = 1 if ok else 0
            if ok:
                best = q
                break
        if best < 0:
            continue
        node = n_total
        X[node, 0] = nx_
        X[node, 1] = ny_
        cost[node] = near_c[best]
        alive[node] = 1
        first_child[node] = -1
        next_sibling[node] = -1
        _attach(first_child, next_sibling, parent, node, near_buf[best])
        ci, cj = _tcell(tg, nx_, ny_)
        cidx = ci * ncy + cj
        cell_next[node] = cell_head[cidx]
        cell_head[cidx] = node
        meta[0] = n_total + 1
        meta[1] = n_alive + 1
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
                    delta = newc - cost[m]
                    _detach(first_child, next_sibling, parent, m)
                    _attach(first_child, next_sibling, parent, m, node)
                    cost[m] = newc
                    _propagate(cost, first_child, next_sibling, stack, m, delta)
        # goal region
        gdx = gx - nx_
        gdy = gy - ny_
        if gdx * gdx + gdy * gdy <= goal_tol * goal_tol and meta[2] < goal_ids.shape[0]:
            if segment_free(cd, nx_, ny_, gx, gy):
                goal_ids[meta[2]] = node
                meta[2] += 1
    return added


@njit(cache=True)
def best_goal(tree, gx, gy):
    """(node, cost to the exact goal point) of the cheapest alive goal-region node, or (-1, inf)."""
    X, cost, alive = tree[0], tree[2], tree[3]
    meta, goal_ids = tree[9], tree[10]
    best = -1
    bc = np.inf
    for k in range(meta[2]):
        n = goal_ids[k]
        if alive[n]:
            c = cost[n] + math.sqrt((X[n, 0] - gx) ** 2 + (X[n, 1] - gy) ** 2)
            if c < bc:
                bc = c
                best = n
    return best, bc


@njit(cache=True)
def prune_tree(tree, gx, gy, c_best):
    """Prune Path: drop nodes that cannot lie on a path cheaper than ``c_best`` (cost-to-come plus the
    straight line to the goal exceeds it). Such a node's descendants satisfy the same inequality
    (triangle inequality), so whole subtrees go. Returns the number removed."""
    X, parent, cost, alive = tree[0], tree[1], tree[2], tree[3]
    first_child, next_sibling, meta = tree[4], tree[5], tree[9]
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
    X, alive, cell_head, cell_next, tg, meta = tree[0], tree[3], tree[6], tree[7], tree[8], tree[9]
    ncy = int(tg[4])
    cell_head[:] = -1
    for n in range(meta[0]):
        cell_next[n] = -1
        if alive[n]:
            i, j = _tcell(tg, X[n, 0], X[n, 1])
            c = i * ncy + j
            cell_next[n] = cell_head[c]
            cell_head[c] = n


@njit(cache=True)
def grid_astar(cd, x0, y0, h, ncx, ncy, si, sj, gi, gj, weight=1.0):
    """8-connected A* over cell centres (x0 + (i + 0.5) h, y0 + (j + 0.5) h); a cell is usable when its
    centre is a free state, a move when its segment is a free motion. ``weight`` > 1 inflates the
    heuristic (weighted A*: fewer expansions, a path at most ``weight`` times the grid optimum). Returns
    the cell path as an (n, 2) int array (empty when unreachable)."""
    n = ncx * ncy
    g = np.full(n, np.inf)
    prev = np.full(n, -1, dtype=np.int64)
    closed = np.zeros(n, dtype=np.bool_)
    free = np.full(n, -1, dtype=np.int8)
    start = si * ncy + sj
    goal = gi * ncy + gj
    g[start] = 0.0
    heap = [(0.0, start)]
    gx = x0 + (gi + 0.5) * h
    gy = y0 + (gj + 0.5) * h
    while len(heap) > 0:
        f, u = heapq_pop(heap)
        if closed[u]:
            continue
        if u == goal:
            break
        closed[u] = True
        ui = u // ncy
        uj = u % ncy
        ux = x0 + (ui + 0.5) * h
        uy = y0 + (uj + 0.5) * h
        for di in range(-1, 2):
            for dj in range(-1, 2):
                if di == 0 and dj == 0:
                    continue
                vi = ui + di
                vj = uj + dj
                if vi < 0 or vj < 0 or vi >= ncx or vj >= ncy:
                    continue
                v = vi * ncy + vj
                if closed[v]:
                    continue
                vx = x0 + (vi + 0.5) * h
                vy = y0 + (vj + 0.5) * h
                if free[v] == -1:
                    free[v] = 1 if point_free(cd, vx, vy) else 0
                if free[v] == 0:
                    continue
                w = h * (1.4142135623730951 if di != 0 and dj != 0 else 1.0)
                nc = g[u] + w
                if nc < g[v]:
                    if not segment_free(cd, ux, uy, vx, vy):
                        continue
                    g[v] = nc
                    prev[v] = u
                    hh = math.sqrt((vx - gx) ** 2 + (vy - gy) ** 2)
                    heapq_push(heap, (nc + weight * hh, v))
    if not np.isfinite(g[goal]):
        return np.zeros((0, 2), dtype=np.int64)
    count = 0
    c = goal
    while c >= 0:
        count += 1
        c = prev[c]
    out = np.zeros((count, 2), dtype=np.int64)
    c = goal
    k = count - 1
    while c >= 0:
        out[k, 0] = c // ncy
        out[k, 1] = c % ncy
        k -= 1
        c = prev[c]
    return out


@njit(cache=True)
def project_polyline(poly, cum, pts):
    """Arc length along ``poly`` (cumulative lengths ``cum``) of each point's closest point on it, and
    the distance to it (the first segment wins a tie)."""
    n = pts.shape[0]
    s_out = np.empty(n)
    d_out = np.empty(n)
    m = poly.shape[0] - 1
    for k in range(n):
        px = pts[k, 0]
        py = pts[k, 1]
        best = np.inf
        best_s = 0.0
        for i in range(m):
            ax = poly[i, 0]
            ay = poly[i, 1]
            dx = poly[i + 1, 0] - ax
            dy = poly[i + 1, 1] - ay
            l2 = max(dx * dx + dy * dy, 1e-18)
            t = ((px - ax) * dx + (py - ay) * dy) / l2
            t = min(max(t, 0.0), 1.0)
            ex = px - (ax + t * dx)
            ey = py - (ay + t * dy)
            d2 = ex * ex + ey * ey
            if d2 < best:
                best = d2
                best_s = cum[i] + t * math.sqrt(l2)
        s_out[k] = best_s
        d_out[k] = math.sqrt(best)
    return s_out, d_out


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


@njit(cache=True)
def sector_points(out, row0, u, apex_x, apex_y, axis_rad, length_m, half_angle_rad, band_m):
    """Fill ``out[row0:row0 + k]`` with sector samples from ``u`` (3k uniforms in [0, 1): k radii,
    then k angles, then k lateral shifts)."""
    k = u.shape[0] // 3
    half = min(half_angle_rad, math.pi)
    ca = math.cos(axis_rad)
    sa = math.sin(axis_rad)
    for i in range(k):
        r = length_m * math.sqrt(u[i])
        phi = axis_rad + (2.0 * u[k + i] - 1.0) * half
        lat = (2.0 * u[2 * k + i] - 1.0) * band_m
        out[row0 + i, 0] = apex_x + r * math.cos(phi) - lat * sa
        out[row0 + i, 1] = apex_y + r * math.sin(phi) + lat * ca


@njit(cache=True)
def polyline_points(out, row0, poly, cum, s):
    """Fill ``out[row0:row0 + len(s)]`` with the points of ``poly`` at arc lengths ``s`` (increasing
    ``cum``, clamped to the ends)."""
    m = poly.shape[0]
    for k in range(s.shape[0]):
        v = min(max(s[k], cum[0]), cum[m - 1])
        i = np.searchsorted(cum, v, side="right") - 1
        i = min(max(i, 0), m - 2)
        span = cum[i + 1] - cum[i]
        t = (v - cum[i]) / span if span > 0 else 0.0
        out[row0 + k, 0] = poly[i, 0] + t * (poly[i + 1, 0] - poly[i, 0])
        out[row0 + k, 1] = poly[i, 1] + t * (poly[i + 1, 1] - poly[i, 1])


_WARM = [False]


def warm_up() -> None:
    """Compile (or load from numba's cache) every kernel on a tiny problem, so that no planner's timed
    run pays for compilation. Called once per process by ``SamplingPlanner.solve``."""
    if _WARM[0]:
        return
    _WARM[0] = True
    import shapely

    from adrrt_sumo.planner.collision import PolygonCollisionChecker
    from adrrt_sumo.planner.tree import Tree

    space = shapely.Polygon([(0, 0), (10, 0), (10, 10), (0, 10)]).buffer(-0.1)
    checker = PolygonCollisionChecker((0, 0, 10, 10), [shapely.box(4, 4, 6, 6)], space=space)
    cd = checker.kernel_data()
    checker.states_valid(np.array([[1.0, 1.0], [5.0, 5.0]]))
    checker.motions_valid(np.array([1.0, 1.0]), np.array([[9.0, 9.0], [2.0, 2.0]]))
    checker.path_motions_valid(np.array([[1.0, 1.0], [2.0, 2.0], [9.0, 9.0]]))
    tree = Tree(np.array([1.0, 1.0]), (0, 0, 10, 10), cell_m=1.0, capacity=64)
    samples = np.array([[2.0, 2.0], [9.0, 9.0], [3.0, 8.0], [8.0, 2.0]])
    extend_tree(tree.arrays, cd, samples, 1.0, 5.0, 9.0, 9.0, 1.0, np.zeros(4, dtype=np.int64))
    best_goal(tree.arrays, 9.0, 9.0)
    prune_tree(tree.arrays, 9.0, 9.0, 1e9)
    rebuild_grid(tree.arrays)
    grid_astar(cd, 0.0, 0.0, 1.0, 10, 10, 1, 1, 8, 8, 1.0)
    project_polyline(samples, np.arange(4.0), samples)
    shortcut_indices(cd, samples)
    sector_points(np.zeros((2, 2)), 0, np.full(6, 0.5), 0.0, 0.0, 0.0, 1.0, 0.5, 0.1)
    polyline_points(np.zeros((2, 2)), 0, samples, np.arange(4.0), np.array([0.5, 2.5]))
    # and one short run of each planner, so the first timed run finds every code path warm
    from adrrt_sumo.planner.ad_rrt_star import ADRRTStar
    from adrrt_sumo.planner.problem import PlanningProblem
    from adrrt_sumo.planner.result import Termination
    from adrrt_sumo.planner.rrt_star import RRTStar

    problem = PlanningProblem.create((0, 0, 20, 10), (1, 5), (19, 5), [[(8, 2), (12, 2), (12, 8), (8, 8)]])
    small = PolygonCollisionChecker.for_problem(problem)
    for planner in (ADRRTStar(), RRTStar()):
        planner.solve(problem, small, Termination(time_budget_s=1.0, max_samples=600))
