"""The sampling planners' batch loop compiled: a call draws each batch (RRT*'s box, or AD-RRT*'s region:
its guide share, sector, informed ellipse and near-path share, its goal bias), heads it (Dubins),
extends the tree, reads the best goal node and, for AD-RRT* while it searches, advances the apex or
widens the region, batch after batch, with no Python in between. It returns when a limit is reached, when
the path improved (so that the caller can time it), after about ``CALL_SAMPLES`` samples (so the caller can
look at the clock), or when
its region log is full. An improvement's work (the best path, AD-RRT*'s region between the ends and its
pruning) is done in the call too; the call returns after it so that the caller can time it.

It is the loop of ``planner.base.SamplingPlanner._grow`` with ``rrt_star.RRTStar``'s and
``ad_rrt_star.ADRRTStar``'s hooks, draw for draw from the same ``numpy.random.Generator`` and with the same
arithmetic, so that a seed gives the same tree either way (``tests/test_fused_loop.py`` holds it to that).
The state it reads and updates between calls is in four flat arrays whose fields are named below.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from adrrt_sumo.planner.kernels import dubins as kd
from adrrt_sumo.planner.kernels import guide as kg
from adrrt_sumo.planner.kernels import region_steps as rs
from adrrt_sumo.planner.kernels import tree as kt
from adrrt_sumo.planner.kernels import tree_arrays as ka
from adrrt_sumo.planner.kernels.loop_layout import *  # noqa: F403 (the fields' constants)

__all__ = ["grow_batches"]


@njit(cache=True)
def _uniforms(rng, n):
    u = np.empty(n)
    for i in range(n):
        u[i] = rng.random()
    return u


@njit(cache=True)
def _draw(rng, p, q, f, iv, gpts, gcum, bpath, bcum, pts, k):
    """``_draw`` then ``_place_goal_samples``: k samples into ``pts[:k]``; returns the goal mask (goal
    samples that get the goal's heading)."""
    mode = q[Q_REGION]
    if mode == 0 or (iv[I_SOLVED] == 0 and f[F_RHALF] >= math.pi and f[F_RLEN] >= p[P_MAXLEN]):
        w = p[P_XMAX] - p[P_XMIN]
        h = p[P_YMAX] - p[P_YMIN]
        for i in range(k):
            pts[i, 0] = rng.random()
            pts[i, 1] = rng.random()
        for i in range(k):
            pts[i, 0] *= w
            pts[i, 1] *= h
        for i in range(k):
            pts[i, 0] += p[P_XMIN]
            pts[i, 1] += p[P_YMIN]
    elif iv[I_SOLVED] == 0:
        n_guide = rng.binomial(k, p[P_GUIDEB]) if p[P_GUIDEB] > 0 else 0
        if n_guide > 0:
            end = min(f[F_SAPEX] + f[F_LEN], p[P_GLEN])
            lo = min(max(f[F_SFRONT], f[F_SAPEX]), end)
            s = _uniforms(rng, n_guide)
            span = min(lo + 2 * p[P_STEP], end) - lo
            for i in range(n_guide):
                s[i] = lo + s[i] * span
            kg.polyline_points(pts, 0, gpts, gcum, s)
        kg.sector_points(pts[:k], n_guide, _uniforms(rng, 3 * (k - n_guide)), f[F_RAX], f[F_RAY], f[F_RAXIS], f[F_RLEN],
                         f[F_RHALF], f[F_RBAND])
    else:
        n_path = rng.binomial(k, p[P_PATHB]) if iv[I_NPATH] > 0 and p[P_PATHB] > 0 else 0
        if n_path > 0:
            bp = bpath
            bc = bcum
            s = _uniforms(rng, n_path)
            total = bc[bc.shape[0] - 1]
            for i in range(n_path):
                s[i] = s[i] * total
            kg.polyline_points(pts, 0, bp, bc, s)
            for i in range(n_path):
                pts[i, 0] += rng.normal(0.0, p[P_SIGMA])
                pts[i, 1] += rng.normal(0.0, p[P_SIGMA])
        if q[Q_INFORMED]:
            c_min = p[P_CMIN]
            c_best = max(f[F_CBEST], c_min * (1 + 1e-9))
            b = math.sqrt(max(c_best ** 2 - c_min ** 2, 0.0)) / 2.0
            kg.ellipse_points(pts[:k], n_path, _uniforms(rng, 2 * (k - n_path)), (p[P_SX] + p[P_GX]) / 2,
                              (p[P_SY] + p[P_GY]) / 2, p[P_IAXIS], c_best / 2.0, b)
        else:
            kg.sector_points(pts[:k], n_path, _uniforms(rng, 3 * (k - n_path)), f[F_RAX], f[F_RAY], f[F_RAXIS],
                             f[F_RLEN], f[F_RHALF], f[F_RBAND])
    iv[I_SEEN] += k if mode else 0
    mask = np.zeros(k, dtype=np.bool_)
    if p[P_GBIAS] > 0:
        for i in range(k):
            mask[i] = rng.random() < p[P_GBIAS]
    gx = p[P_GX]
    gy = p[P_GY]
    if mode and q[Q_GINREG] and not (iv[I_SOLVED] and q[Q_INFORMED]) and mask.any():
        if iv[I_GRID] != iv[I_RID]:
            iv[I_GRID] = iv[I_RID]
            iv[I_GIN] = 1 if rs.goal_in_region(p, q, f, gpts, gcum) else 0
        if not iv[I_GIN]:
            gx = f[F_RAX] + f[F_RLEN] * math.cos(f[F_RAXIS])
            gy = f[F_RAY] + f[F_RLEN] * math.sin(f[F_RAXIS])
            for i in range(k):
                if mask[i]:
                    pts[i, 0] = gx
                    pts[i, 1] = gy
                    mask[i] = False
            return mask
    for i in range(k):
        if mask[i]:
            pts[i, 0] = gx
            pts[i, 1] = gy
    return mask


@njit(cache=True)
def _batch_size(q, iv, n_alive):
    """``base._batch_size``."""
    k = iv[I_BATCH]
    if q[Q_MAXS] >= 0:
        k = min(k, q[Q_MAXS] - iv[I_DONE])
    if iv[I_ATFIRST] >= 0 and q[Q_AFTER] >= 0:
        k = min(k, q[Q_AFTER] - (iv[I_DONE] - iv[I_ATFIRST]))
    return max(1, min(k, q[Q_MAXN] - n_alive))


@njit(cache=True)
def grow_batches(tree, cd, rng, p, q, f, iv, gpts, gcum, bpath, bcum, log, pts, accepted, th, goal_len, hguide,
                 hcum, hheading):
    """Batches until a limit (returns ``LIMIT``, the reason in ``iv[stop]``: 1 nodes, 2 samples, 3 samples
    after the first path, 4 the first path with ``stop_at_first``), an improvement (``IMPROVED``, its work
    done), ``CALL_SAMPLES`` samples (``YIELD``) or a full region log (``LOG_FULL``). Returns the code and
    the best path's buffers (``bpath``, ``bcum``, or new ones after an improvement). ``pts`` (>= 1024 rows,
    2 or 3 columns) and ``accepted`` are scratch; ``th``, ``goal_len`` and ``hguide``/``hcum``/``hheading``
    are the Dubins steering's (``q[kinematic]``)."""
    meta = tree.meta
    drawn = 0
    kin = q[Q_KIN] != 0
    while True:
        n_alive = meta[1]
        if n_alive >= q[Q_MAXN]:
            iv[I_STOP] = 1
            return LIMIT, bpath, bcum
        if q[Q_MAXS] >= 0 and iv[I_DONE] >= q[Q_MAXS]:
            iv[I_STOP] = 2
            return LIMIT, bpath, bcum
        if iv[I_ATFIRST] >= 0 and q[Q_AFTER] >= 0 and iv[I_DONE] - iv[I_ATFIRST] >= q[Q_AFTER]:
            iv[I_STOP] = 3
            return LIMIT, bpath, bcum
        if drawn >= CALL_SAMPLES:
            return YIELD, bpath, bcum
        if q[Q_REGION] and iv[I_NLOG] >= log.shape[0]:
            return LOG_FULL, bpath, bcum
        k = _batch_size(q, iv, n_alive)
        mask = _draw(rng, p, q, f, iv, gpts, gcum, bpath, bcum, pts, k)
        if kin:
            h = np.empty(k)
            for i in range(k):
                s, _ = kg.project_point(hguide, hcum, pts[i, 0], pts[i, 1])
                seg = min(max(np.searchsorted(hcum, s, side="right") - 1, 0), hheading.shape[0] - 1)
                h[i] = hheading[seg]
            if p[P_JITTER] > 0:
                for i in range(k):
                    h[i] = h[i] + rng.normal(0.0, p[P_JITTER])
            for i in range(k):
                pts[i, 2] = p[P_GH] if mask[i] else h[i]
            kd.extend_tree_dubins(tree, th, goal_len, cd, pts[:k], p[P_ETA], p[P_GAMMA], p[P_RHO], p[P_CHORD], p[P_GX],
                                  p[P_GY], p[P_GH], p[P_GRAD], p[P_DETOUR], p[P_KNEAR], p[P_CAPD], accepted[:k])
            node, cost = kd.best_goal_dubins(tree, goal_len)
        else:
            kt.extend_tree(tree, cd, pts[:k], p[P_ETA], p[P_GAMMA], p[P_GX], p[P_GY], p[P_GTOL], p[P_CAPD],
                           accepted[:k])
            node, cost = ka.best_goal(tree, p[P_GX], p[P_GY])
        iv[I_DONE] += k
        drawn += k
        if node >= 0 and cost < f[F_BEST] - 1e-12:
            f[F_BEST] = cost
            iv[I_BNODE] = node
            first = iv[I_ATFIRST] < 0
            if first:
                iv[I_ATFIRST] = iv[I_DONE]
                if q[Q_STOPFIRST]:
                    iv[I_STOP] = 4
                    return LIMIT, bpath, bcum
            if q[Q_REGION]:
                bpath, bcum = rs.on_improvement(tree, th, p, q, f, iv, log)
            iv[I_BATCH] = min(1024, iv[I_BATCH] * 2)  # a path exists: the batches double, uncapped
            return IMPROVED, bpath, bcum
        if node >= 0:
            iv[I_BNODE] = node
        if q[Q_REGION] and not iv[I_SOLVED]:
            if not rs.advance(p, f, iv, gpts, gcum, log, tree.X, accepted[:k]):
                rs.on_stall(p, q, f, iv, gpts, gcum, log, k)
        iv[I_BATCH] = min(1024, iv[I_BATCH] * 2) if iv[I_ATFIRST] >= 0 or iv[I_DONE] > 512 else 32
        if q[Q_REGION] and not iv[I_SOLVED]:
            iv[I_BATCH] = min(iv[I_BATCH], q[Q_STALLS])
