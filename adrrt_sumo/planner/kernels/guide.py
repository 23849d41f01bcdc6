"""Compiled helpers of AD-RRT*'s sampling: the grid A* guide, projection onto a polyline, sector and
polyline samples."""

from __future__ import annotations

import math
from heapq import heappop as heapq_pop
from heapq import heappush as heapq_push

import numpy as np
from numba import njit

from adrrt_sumo.planner.kernels.collision import point_free, segment_free

__all__ = ["grid_astar", "project_polyline", "advance_scan", "polyline_cum", "sector_points", "polyline_points",
           "ellipse_points", "sector_contains", "place_points"]


@njit(cache=True)
def grid_astar(cd, x0, y0, h, ncx, ncy, si, sj, gi, gj, weight=1.0):
    """8-connected A* (octile heuristic, ties to the deepest) over cell centres (x0 + (i + 0.5) h,
    y0 + (j + 0.5) h); a cell is usable when its centre is a free state, a move when its segment is a
    free motion. ``weight`` > 1 inflates the heuristic (weighted A*: fewer expansions, a path at most ``weight`` times the grid optimum). Returns
    the cell path as an (n, 2) int array (empty when unreachable)."""
    n = ncx * ncy
    g = np.full(n, np.inf)
    prev = np.full(n, -1, dtype=np.int64)
    closed = np.zeros(n, dtype=np.bool_)
    free = np.full(n, -1, dtype=np.int8)
    start = si * ncy + sj
    goal = gi * ncy + gj
    g[start] = 0.0
    heap = [(0.0, 0.0, start)]  # (f, -g, cell): among equal f, the deepest first
    gx = x0 + (gi + 0.5) * h
    gy = y0 + (gj + 0.5) * h
    while len(heap) > 0:
        f, _, u = heapq_pop(heap)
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
                    ex = abs(vx - gx)
                    ey = abs(vy - gy)
                    hh = ex + ey + (1.4142135623730951 - 2.0) * min(ex, ey)  # octile: exact on an empty grid
                    heapq_push(heap, (nc + weight * hh, -nc, v))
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


@njit(cache=True, inline="always")
def _project_point(poly, cum, px, py):
    """(arc length, squared distance) of the closest point of ``poly`` to (px, py)."""
    m = poly.shape[0] - 1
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
    return best_s, best


@njit(cache=True)
def project_point(poly, cum, px, py):
    """(arc length along ``poly``, squared distance) of its closest point to (px, py)."""
    return _project_point(poly, cum, px, py)


@njit(cache=True)
def project_polyline(poly, cum, pts):
    """Arc length along ``poly`` (cumulative lengths ``cum``) of each point's closest point on it, and
    the distance to it (the first segment wins a tie)."""
    n = pts.shape[0]
    s_out = np.empty(n)
    d_out = np.empty(n)
    for k in range(n):
        best_s, best = _project_point(poly, cum, pts[k, 0], pts[k, 1])
        s_out[k] = best_s
        d_out[k] = math.sqrt(best)
    return s_out, d_out


@njit(cache=True)
def advance_scan(poly, cum, X, accepted, near_m):
    """AD-RRT*'s look at a batch's new nodes (``accepted`` >= 0, rows of ``X``) along the guide ``poly``:
    (how many, the farthest arc length among those within ``near_m`` of it (-inf: none), the node
    farthest along it (the first of equals) and its arc length), as ``project_polyline`` measures."""
    count = 0
    front = -np.inf
    best_node = -1
    best_s = -np.inf
    for q in range(accepted.shape[0]):
        node = accepted[q]
        if node < 0:
            continue
        count += 1
        s, d2 = _project_point(poly, cum, X[node, 0], X[node, 1])
        if math.sqrt(d2) <= near_m and s > front:
            front = s
        if s > best_s or best_node < 0:
            best_s = s
            best_node = node
    return count, front, best_node, best_s


@njit(cache=True)
def polyline_cum(poly):
    """The cumulative lengths of ``poly`` (0 first), as numpy's ``concatenate([[0], cumsum(hypot(diff))])``."""
    n = poly.shape[0]
    out = np.empty(n)
    out[0] = 0.0
    for i in range(1, n):
        out[i] = out[i - 1] + math.hypot(poly[i, 0] - poly[i - 1, 0], poly[i, 1] - poly[i - 1, 1])
    return out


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
def sector_contains(pts, apex_x, apex_y, axis_rad, length_m, half_angle_rad, band_m, tol):
    """Whether each point lies in the sector widened sideways by ``band_m`` (``sector_points``' region):
    in the axis frame (x, y) is in it when some y' within the band of y has (x, y') in the sector, so
    [y - band, y + band] is cut by the disc's chord at x and by the angle (past 90 degrees the sector is
    not convex: behind the apex it leaves |y'| >= |x| tan(pi - h))."""
    n = pts.shape[0]
    out = np.empty(n, dtype=np.bool_)
    c = math.cos(axis_rad)
    s = math.sin(axis_rad)
    h = half_angle_rad
    t_in = math.tan(h) if h < math.pi / 2 else 0.0
    t_out = math.tan(math.pi - h) if math.pi / 2 <= h < math.pi - 1e-12 else 0.0
    for k in range(n):
        rx = pts[k, 0] - apex_x
        ry = pts[k, 1] - apex_y
        x = rx * c + ry * s
        y = -rx * s + ry * c
        half_chord = math.sqrt(max(length_m * length_m - x * x, 0.0)) + tol
        a = max(y - band_m - tol, -half_chord)
        b = min(y + band_m + tol, half_chord)
        ok = abs(x) <= length_m + tol and a <= b
        if ok and h < math.pi - 1e-12:
            if h < math.pi / 2:
                m = max(x, 0.0) * t_in + tol
                ok = x >= -tol and a <= m and b >= -m
            else:
                m = max(-x, 0.0) * t_out - tol
                ok = x >= 0 or b >= m or a <= -m
        out[k] = ok
    return out


@njit(cache=True)
def ellipse_points(out, row0, u, cx, cy, theta, a, b):
    """Fill ``out[row0:row0 + k]`` with points uniform in the ellipse of centre (cx, cy), semi-axes ``a``
    (along ``theta``) and ``b``, from ``u`` (2k uniforms in [0, 1): k radii, then k angles)."""
    k = u.shape[0] // 2
    c = math.cos(theta)
    s = math.sin(theta)
    for i in range(k):
        r = math.sqrt(u[i])
        phi = u[k + i] * 2.0 * math.pi
        ex = a * r * math.cos(phi)
        ey = b * r * math.sin(phi)
        out[row0 + i, 0] = cx + c * ex - s * ey
        out[row0 + i, 1] = cy + s * ex + c * ey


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


@njit(cache=True)
def distinct_polyline(poly, start_x, start_y, goal_x, goal_y):
    """(points, cumulative lengths) of ``poly`` without the points that repeat the one before (closer than
    1e-9 m); the straight line from start to goal when fewer than two are left."""
    n = poly.shape[0]
    keep = np.zeros(n, dtype=np.bool_)
    m = 0
    for i in range(n):
        keep[i] = i == 0 or math.hypot(poly[i, 0] - poly[i - 1, 0], poly[i, 1] - poly[i - 1, 1]) > 1e-9
        m += keep[i]
    if m < 2:
        out = np.empty((2, 2))
        out[0, 0], out[0, 1], out[1, 0], out[1, 1] = start_x, start_y, goal_x, goal_y
    else:
        out = np.empty((m, 2))
        j = 0
        for i in range(n):
            if keep[i]:
                out[j, 0] = poly[i, 0]
                out[j, 1] = poly[i, 1]
                j += 1
    return out, polyline_cum(out)


@njit(cache=True)
def sector_around(path, sx, sy, gx, gy, min_half_rad):
    """(axis, length, half-angle) of the smallest sector with its apex at (sx, sy), on the axis towards
    (gx, gy), that holds every point of ``path`` and is at least ``min_half_rad`` wide (radians, metres).
    Angles by ``math.atan2`` point by point (numpy's vectorised arctan2 may differ from it in the last
    bit, and from one CPU to another)."""
    axis = math.atan2(gy - sy, gx - sx)
    r_max = 0.0
    dev_max = -1.0
    for i in range(path.shape[0]):
        rx = path[i, 0] - sx
        ry = path[i, 1] - sy
        r = np.hypot(rx, ry)
        r_max = max(r_max, r)
        if r > 1e-9:
            dev_max = max(dev_max, abs((math.atan2(ry, rx) - axis + math.pi) % (2 * math.pi) - math.pi))
    half = min(math.pi, max(min_half_rad, dev_max if dev_max >= 0 else 0.0))
    return axis, r_max * (1 + 1e-9), half


@njit(cache=True)
def place_points(out, mask, x, y):
    """``out[mask] = (x, y)``: the rows of ``out`` where ``mask`` holds become the point (x, y)."""
    for i in range(mask.shape[0]):
        if mask[i]:
            out[i, 0] = x
            out[i, 1] = y
