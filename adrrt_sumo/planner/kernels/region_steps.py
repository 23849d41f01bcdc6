"""AD-RRT*'s steps between batches, compiled for ``kernels.search``: the region along the guide (made,
widened, lengthened, its apex advanced), whether it holds the goal, and an improvement's work (the best
path, the region between the ends, Prune Path). Each is the ``ADRRTStar`` method of the same name, with
the same arithmetic; state and constants in the arrays ``kernels.loop_layout`` lays out."""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from adrrt_sumo.planner.kernels import dubins as kd
from adrrt_sumo.planner.kernels import guide as kg
from adrrt_sumo.planner.kernels import tree as kt
from adrrt_sumo.planner.kernels import tree_arrays as ka
from adrrt_sumo.planner.kernels.loop_layout import *  # noqa: F403 (the fields' constants)

__all__ = ["point_at", "make_region", "goal_in_region", "on_stall", "advance", "goal_path", "on_improvement"]


@njit(cache=True)
def point_at(poly, cum, s):
    """``GlobalPath.point_at``: the point at arc length ``s`` (clamped)."""
    m = cum.shape[0]
    s = min(max(s, 0.0), cum[m - 1])
    i = min(max(np.searchsorted(cum, s, side="right") - 1, 0), m - 2)
    span = cum[i + 1] - cum[i]
    t = (s - cum[i]) / span if span > 0 else 0.0
    ax = poly[i, 0]
    ay = poly[i, 1]
    return ax + t * (poly[i + 1, 0] - ax), ay + t * (poly[i + 1, 1] - ay)


@njit(cache=True)
def make_region(p, f, iv, gpts, gcum, log):
    """``ADRRTStar._make_region``: the sector at the apex, on the guide ``A_length`` ahead, logged."""
    tx, ty = point_at(gpts, gcum, f[F_SAPEX] + f[F_LEN])
    ax = f[F_AX]
    ay = f[F_AY]
    dx = tx - ax
    dy = ty - ay
    if math.hypot(dx, dy) < 1e-9:
        dx = p[P_GX] - ax
        dy = p[P_GY] - ay
    axis = math.atan2(dy, dx) if math.hypot(dx, dy) > 1e-12 else 0.0
    f[F_RAX] = ax
    f[F_RAY] = ay
    f[F_RAXIS] = axis
    f[F_RLEN] = f[F_LEN]
    f[F_RHALF] = f[F_ANGLE]
    iv[I_RID] += 1
    row = iv[I_NLOG]
    log[row, 0] = iv[I_SEEN]
    log[row, 1] = ax
    log[row, 2] = ay
    log[row, 3] = axis
    log[row, 4] = f[F_LEN]
    log[row, 5] = f[F_ANGLE]
    log[row, 6] = f[F_RBAND]
    log[row, 7] = f[F_SAPEX]
    log[row, 8] = min(f[F_SAPEX] + f[F_LEN], p[P_GLEN])
    log[row, 9] = 0.0
    iv[I_NLOG] = row + 1


@njit(cache=True)
def goal_in_region(p, q, f, gpts, gcum):
    """``SectorRegion.contains`` of the goal for the current region (its guide piece included)."""
    goal = np.empty((1, 2))
    goal[0, 0] = p[P_GX]
    goal[0, 1] = p[P_GY]
    inside = kg.sector_contains(goal, f[F_RAX], f[F_RAY], f[F_RAXIS], f[F_RLEN], f[F_RHALF], f[F_RBAND], 1e-9)[0]
    if inside or q[Q_PIECE] == 0:
        return inside
    # the guide piece from s0 to s1 (only regions made along the guide are asked: the region between the
    # ends holds the goal by construction, and its caller says so)
    s0 = f[F_SAPEX]
    s1 = min(f[F_SAPEX] + f[F_LEN], p[P_GLEN])
    m = 2
    for c in gcum:
        if s0 < c < s1:
            m += 1
    piece = np.empty((m, 2))
    piece[0, 0], piece[0, 1] = point_at(gpts, gcum, s0)
    j = 1
    for i in range(gcum.shape[0]):
        if s0 < gcum[i] < s1:
            piece[j, 0] = gpts[i, 0]
            piece[j, 1] = gpts[i, 1]
            j += 1
    piece[j, 0], piece[j, 1] = point_at(gpts, gcum, s1)
    cum = kg.polyline_cum(piece)
    s, d2 = kg.project_point(piece, cum, p[P_GX], p[P_GY])
    return math.sqrt(d2) <= 1e-6


@njit(cache=True)
def on_stall(p, q, f, iv, gpts, gcum, log, k):
    """``ADRRTStar._on_stall``: widen the angle, else double the radius, after ``stall_samples``."""
    iv[I_STALL] += k
    if iv[I_STALL] < q[Q_STALLS]:
        return
    iv[I_STALL] = 0
    if f[F_ANGLE] < math.pi:
        f[F_ANGLE] = min(math.pi, f[F_ANGLE] + p[P_ANGINC])
        iv[I_WIDEN] += 1
    elif q[Q_DOUBLING] and f[F_LEN] < p[P_MAXLEN]:
        f[F_LEN] = min(2.0 * f[F_LEN], p[P_MAXLEN])
        iv[I_LENGTHEN] += 1
    else:
        return
    make_region(p, f, iv, gpts, gcum, log)


@njit(cache=True)
def advance(p, f, iv, gpts, gcum, log, X, accepted):
    """``ADRRTStar._advance``: the tree's front along the guide, and the apex moved to a node far enough
    along it; whether it moved."""
    count, front, node, s_best = kg.advance_scan(gpts, gcum, X, accepted, p[P_NEAR])
    if not count:
        return False
    if front > -np.inf:
        f[F_SFRONT] = max(f[F_SFRONT], front)
    if s_best < f[F_SAPEX] + p[P_ADVF] * f[F_LEN]:
        return False
    f[F_AX] = X[node, 0]
    f[F_AY] = X[node, 1]
    f[F_SAPEX] = s_best
    f[F_ANGLE] = p[P_ANG0]
    iv[I_STALL] = 0
    iv[I_ADV] += 1
    make_region(p, f, iv, gpts, gcum, log)
    return True


@njit(cache=True)
def goal_path(tree, th, p, q, node):
    """The steering's ``goal_path``: the path (n, 2) from the root through ``node`` to the exact goal."""
    idx = ka.path_indices(tree.parent, node, tree.stack)
    X = tree.X
    n = idx.shape[0]
    if q[Q_KIN]:
        poses = np.empty((n + 1, 3))
        for j in range(n):
            poses[j, 0] = X[idx[j], 0]
            poses[j, 1] = X[idx[j], 1]
            poses[j, 2] = th[idx[j]]
        poses[n, 0] = p[P_GX]
        poses[n, 1] = p[P_GY]
        poses[n, 2] = p[P_GH]
        pts = kd.path_points(poses, np.full(n, p[P_RHO]), p[P_CHORD])
        return np.ascontiguousarray(pts[:, :2])
    last = idx[n - 1]
    at_goal = X[last, 0] == p[P_GX] and X[last, 1] == p[P_GY]
    out = np.empty((n if at_goal else n + 1, 2))
    for j in range(n):
        out[j, 0] = X[idx[j], 0]
        out[j, 1] = X[idx[j], 1]
    if not at_goal:
        out[n, 0] = p[P_GX]
        out[n, 1] = p[P_GY]
    return out


@njit(cache=True)
def on_improvement(tree, th, p, q, f, iv, log):
    """``ADRRTStar._on_improvement``: the best path (returned with its arc lengths), the region between
    the ends (unless informed) and Prune Path (``prune_every``)."""
    iv[I_SOLVED] = 1
    f[F_CBEST] = f[F_BEST]
    path = goal_path(tree, th, p, q, iv[I_BNODE])
    cum = kg.polyline_cum(path)
    iv[I_NPATH] = path.shape[0]
    if not q[Q_INFORMED]:
        axis, length, half = kg.sector_around(path, p[P_SX], p[P_SY], p[P_GX], p[P_GY], f[F_ANGLE])
        f[F_RAX] = p[P_SX]
        f[F_RAY] = p[P_SY]
        f[F_RAXIS] = axis
        f[F_RLEN] = length
        f[F_RHALF] = half
        iv[I_RID] += 1
        iv[I_GRID] = iv[I_RID]
        iv[I_GIN] = 1
        row = iv[I_NLOG]
        log[row, 0] = iv[I_SEEN]
        log[row, 1] = p[P_SX]
        log[row, 2] = p[P_SY]
        log[row, 3] = axis
        log[row, 4] = length
        log[row, 5] = half
        log[row, 6] = f[F_RBAND]
        log[row, 7] = 0.0
        log[row, 8] = 0.0
        log[row, 9] = 1.0
        iv[I_NLOG] = row + 1
    if q[Q_PRUNE]:
        removed = kt.prune_tree(tree, p[P_GX], p[P_GY], f[F_BEST])
        if removed:
            kt.rebuild_grid(tree)
            iv[I_PRUNED] += removed
    return path, cum
