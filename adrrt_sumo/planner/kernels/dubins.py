"""Compiled Dubins curves (shortest forward paths of bounded curvature between two poses) and the RRT*
core on them: the same Nearest, Near, ChooseParent, Insert and Rewire as ``kernels.tree``, with the
tree's nodes carrying a heading and its edges Dubins curves of radius ``rho``.

A curve is a word of three pieces (L: left arc, S: straight, R: right arc) and their lengths in units
of ``rho`` (Dubins 1957; the closed forms of Shkel and Lumelsky 2001, as in A. Walker's ``dubins.c``).
A curve is checked for collision as the chords between points at most ``chord_step(rho, tol)`` apart
along it: every chord is tested exactly, and an arc leaves its chord by at most ``tol`` metres (the
sagitta). ``curve_points`` gives those same points, so a path built from them is the path checked.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from adrrt_sumo.planner.kernels.collision import point_free, segment_free
from adrrt_sumo.planner.kernels.tree import gather_near, insert_node, keep_nearest, near_cap, nearest_node, reparent, steer

__all__ = ["WORDS", "shortest", "pose_on", "chord_step", "curve_free", "curve_points", "extend_tree_dubins",
           "best_goal_dubins", "path_points", "shortcut_poses", "relax_radii"]

TWO_PI = 2.0 * math.pi
# (first, middle, last) piece of each word: +1 left, 0 straight, -1 right
WORDS = np.array([[1, 0, 1], [-1, 0, -1], [1, 0, -1], [-1, 0, 1], [-1, 1, -1], [1, -1, 1]], dtype=np.int64)
WORD_NAMES = ("LSL", "RSR", "LSR", "RSL", "RLR", "LRL")


@njit(cache=True, inline="always")
def _mod2pi(a):
    """``a`` in [0, 2 pi), a hair below 2 pi read as 0 (else rounding turns a straight line into a loop)."""
    r = a - TWO_PI * math.floor(a / TWO_PI)
    return 0.0 if r > TWO_PI - 1e-9 else r


@njit(cache=True)
def shortest(x0, y0, h0, x1, y1, h1, rho):
    """(length m, word index into ``WORDS``, t, p, q) of the shortest Dubins curve from pose 0 to pose 1
    (headings in rad CCW from east; t, p, q in units of ``rho``)."""
    dx = (x1 - x0) / rho
    dy = (y1 - y0) / rho
    d = math.sqrt(dx * dx + dy * dy)
    if d < 1e-12 and abs(math.sin(0.5 * (h1 - h0))) < 1e-12:  # the same pose (the closed form gives a loop)
        return 0.0, 0, 0.0, 0.0, 0.0
    th = _mod2pi(math.atan2(dy, dx)) if d > 1e-12 else 0.0
    a = _mod2pi(h0 - th)
    b = _mod2pi(h1 - th)
    sa, sb, ca, cb = math.sin(a), math.sin(b), math.cos(a), math.cos(b)
    cab = math.cos(a - b)
    best = np.inf
    bw, bt, bp, bq = -1, 0.0, 0.0, 0.0
    # LSL
    p2 = 2.0 + d * d - 2.0 * cab + 2.0 * d * (sa - sb)
    if p2 >= 0.0:
        t1 = math.atan2(cb - ca, d + sa - sb)
        t, p, q = _mod2pi(t1 - a), math.sqrt(p2), _mod2pi(b - t1)
        if t + p + q < best:
            best, bw, bt, bp, bq = t + p + q, 0, t, p, q
    # RSR
    p2 = 2.0 + d * d - 2.0 * cab + 2.0 * d * (sb - sa)
    if p2 >= 0.0:
        t1 = math.atan2(ca - cb, d - sa + sb)
        t, p, q = _mod2pi(a - t1), math.sqrt(p2), _mod2pi(t1 - b)
        if t + p + q < best:
            best, bw, bt, bp, bq = t + p + q, 1, t, p, q
    # LSR
    p2 = -2.0 + d * d + 2.0 * cab + 2.0 * d * (sa + sb)
    if p2 >= 0.0:
        p = math.sqrt(p2)
        t1 = math.atan2(-ca - cb, d + sa + sb) - math.atan2(-2.0, p)
        t, q = _mod2pi(t1 - a), _mod2pi(t1 - b)
        if t + p + q < best:
            best, bw, bt, bp, bq = t + p + q, 2, t, p, q
    # RSL
    p2 = -2.0 + d * d + 2.0 * cab - 2.0 * d * (sa + sb)
    if p2 >= 0.0:
        p = math.sqrt(p2)
        t1 = math.atan2(ca + cb, d - sa - sb) - math.atan2(2.0, p)
        t, q = _mod2pi(a - t1), _mod2pi(b - t1)
        if t + p + q < best:
            best, bw, bt, bp, bq = t + p + q, 3, t, p, q
    # RLR
    c = (6.0 - d * d + 2.0 * cab + 2.0 * d * (sa - sb)) / 8.0
    if abs(c) <= 1.0:
        phi = math.atan2(ca - cb, d - sa + sb)
        p = _mod2pi(TWO_PI - math.acos(c))
        t = _mod2pi(a - phi + _mod2pi(p / 2.0))
        q = _mod2pi(a - b - t + _mod2pi(p))
        if t + p + q < best:
            best, bw, bt, bp, bq = t + p + q, 4, t, p, q
    # LRL
    c = (6.0 - d * d + 2.0 * cab + 2.0 * d * (sb - sa)) / 8.0
    if abs(c) <= 1.0:
        phi = math.atan2(ca - cb, d + sa - sb)
        p = _mod2pi(TWO_PI - math.acos(c))
        t = _mod2pi(-a - phi + p / 2.0)
        q = _mod2pi(b - a - t + _mod2pi(p))
        if t + p + q < best:
            best, bw, bt, bp, bq = t + p + q, 5, t, p, q
    return best * rho, bw, bt, bp, bq


@njit(cache=True, inline="always")
def _piece(x, y, h, kind, u, rho):
    """Pose after ``u`` (units of rho) of one piece from (x, y, h)."""
    if kind == 0:
        return x + u * rho * math.cos(h), y + u * rho * math.sin(h), h
    if kind > 0:
        return x + rho * (math.sin(h + u) - math.sin(h)), y - rho * (math.cos(h + u) - math.cos(h)), h + u
    return x - rho * (math.sin(h - u) - math.sin(h)), y + rho * (math.cos(h - u) - math.cos(h)), h - u


@njit(cache=True)
def pose_on(x0, y0, h0, rho, word, t, p, q, s):
    """The pose at arc length ``s`` (m, clamped to the curve) along a curve from ``shortest``."""
    u = max(s / rho, 0.0)
    lens = (t, p, q)
    x, y, h = x0, y0, h0
    for k in range(3):
        step = min(u, lens[k])
        x, y, h = _piece(x, y, h, WORDS[word, k], step, rho)
        u -= step
        if u <= 0.0:
            break
    return x, y, h


@njit(cache=True, inline="always")
def chord_step(rho, tol):
    """Arc length (m) whose chord leaves the arc of radius ``rho`` by ``tol`` m."""
    return 2.0 * rho * math.acos(max(1.0 - tol / rho, -1.0))


@njit(cache=True)
def _n_chords(word, t, p, q, rho, step):
    """Chords per piece: arcs in equal chords of at most ``step`` m, a straight piece in one."""
    n = 0
    lens = (t, p, q)
    for k in range(3):
        if lens[k] <= 1e-12:
            continue
        if WORDS[word, k] == 0:
            n += 1
        else:
            n += max(1, int(math.ceil(lens[k] * rho / step)))
    return n


@njit(cache=True)
def curve_free(cd, x0, y0, h0, rho, word, t, p, q, step):
    """True when every chord of the curve (see the module docstring) is free."""
    lens = (t, p, q)
    x, y, h = x0, y0, h0
    for k in range(3):
        u = lens[k]
        if u <= 1e-12:
            continue
        kind = WORDS[word, k]
        m = 1 if kind == 0 else max(1, int(math.ceil(u * rho / step)))
        du = u / m
        for _ in range(m):
            nx, ny, nh = _piece(x, y, h, kind, du, rho)
            if not point_free(cd, nx, ny) or not segment_free(cd, x, y, nx, ny):
                return False
            x, y, h = nx, ny, nh
    return True


@njit(cache=True)
def curve_points(out, start, x0, y0, h0, rho, word, t, p, q, step):
    """Write the chord end points of the curve (not its start) into ``out[start:]`` as (x, y, heading);
    returns the index after the last one written."""
    lens = (t, p, q)
    x, y, h = x0, y0, h0
    k_out = start
    for k in range(3):
        u = lens[k]
        if u <= 1e-12:
            continue
        kind = WORDS[word, k]
        m = 1 if kind == 0 else max(1, int(math.ceil(u * rho / step)))
        du = u / m
        for _ in range(m):
            x, y, h = _piece(x, y, h, kind, du, rho)
            out[k_out, 0] = x
            out[k_out, 1] = y
            out[k_out, 2] = h
            k_out += 1
    return k_out


@njit(cache=True)
def extend_tree_dubins(tree, TH, goal_len, cd, samples, eta, gamma, rho, step, gx, gy, gh, goal_radius,
                       max_detour, k_near, cap_density, accepted):
    """The RRT* core of ``kernels.tree.extend_tree`` with headings ``TH`` and Dubins edges of radius
    ``rho`` (costs are curve lengths). ``samples`` are poses (k, 3); Steer moves a sample farther than
    ``eta`` from its nearest node (Euclidean) to ``eta`` from it, keeping the sample's heading, and the
    new node's parent is the near node with the cheapest free curve to it. A node within
    ``goal_radius`` whose curve to the goal pose is free (and no loop) enters the goal list,
    ``goal_len`` holding that curve's length. A curve longer than its chord by more than
    ``max_detour`` m (a loop) is never tried; ChooseParent tries the ``k_near`` log(n) cheapest candidates
    at most; with ``cap_density`` > 0 the near set keeps at most ``kernels.tree.near_cap`` of its nearest
    nodes (Euclidean). Returns the number of nodes added."""
    (X, parent, cost, alive, first_child, next_sibling, cell_head, cell_next, tg, meta, goal_ids,
     near_buf, near_d, near_c, near_ok, stack) = tree
    added = 0
    cap = X.shape[0]
    words = np.empty(near_buf.shape[0], dtype=np.int64)  # each near node's curve to the new pose
    ts = np.empty(near_buf.shape[0])
    ps = np.empty(near_buf.shape[0])
    qs = np.empty(near_buf.shape[0])
    bound = np.empty(near_buf.shape[0])  # a lower bound of each candidate's cost through its curve
    pend = np.empty(near_buf.shape[0], dtype=np.int64)  # candidates whose curve is computed, not yet tried
    for s in range(samples.shape[0]):
        accepted[s] = -1
        n_total = meta[0]
        if n_total >= cap:
            break
        sx = samples[s, 0]
        sy = samples[s, 1]
        nn = nearest_node(X, alive, cell_head, cell_next, tg, sx, sy)
        if nn < 0:
            continue
        d, nx_, ny_ = steer(X, nn, sx, sy, eta)
        if d < 1e-9 and abs(math.sin(0.5 * (samples[s, 2] - TH[nn]))) < 1e-9:
            continue  # the nearest node's own pose (the same place with another heading is a new pose)
        nh_ = _mod2pi(samples[s, 2])
        if not point_free(cd, nx_, ny_):
            continue
        n_alive = meta[1]
        r = max(min(gamma * math.sqrt(math.log(n_alive + 1.0) / (n_alive + 1.0)), eta), 1e-9)
        # Near: alive nodes within r (Euclidean, a lower bound of the curve length), plus the nearest
        k = gather_near(X, alive, cell_head, cell_next, tg, nx_, ny_, r, nn, near_buf, near_d)
        k = keep_nearest(near_buf, near_d, k, near_cap(cap_density, n_alive, r))
        # ChooseParent checks at most k_near log(n) candidates (the steps are long: the radius alone takes in
        # most of the tree, and a sample no candidate reaches would have them all checked)
        k_max = max(1, int(math.ceil(k_near * math.log(n_alive + 1.0))))
        # the candidates in order of their cost through the curve, the cheapest first; a curve is computed
        # only while its chord (no curve is shorter) could still beat the cheapest one computed
        for q in range(k):
            m = near_buf[q]
            near_d[q] = math.sqrt((X[m, 0] - nx_) ** 2 + (X[m, 1] - ny_) ** 2)
            bound[q] = cost[m] + near_d[q] * (1.0 - 1e-9)
        order = np.argsort(bound[:k])
        best = -1
        n_pend = 0
        nxt = 0
        for _ in range(min(k, k_max)):
            qb = -1
            cb = np.inf
            for i in range(n_pend):
                if near_c[pend[i]] < cb:
                    cb = near_c[pend[i]]
                    qb = i
            while nxt < k and (qb < 0 or bound[order[nxt]] < cb):
                q = order[nxt]
                nxt += 1
                m = near_buf[q]
                L, words[q], ts[q], ps[q], qs[q] = shortest(X[m, 0], X[m, 1], TH[m], nx_, ny_, nh_, rho)
                if L > near_d[q] + max_detour:  # a loop
                    continue
                near_c[q] = cost[m] + L
                pend[n_pend] = q
                n_pend += 1
                if near_c[q] < cb:
                    cb = near_c[q]
                    qb = n_pend - 1
            if qb < 0:
                break
            q = pend[qb]
            n_pend -= 1
            pend[qb] = pend[n_pend]
            m = near_buf[q]
            if curve_free(cd, X[m, 0], X[m, 1], TH[m], rho, words[q], ts[q], ps[q], qs[q], step):
                best = q
                break
        if best < 0:
            continue
        node = insert_node(X, parent, cost, alive, first_child, next_sibling, cell_head, cell_next, tg, meta, nx_, ny_,
                       near_c[best], near_buf[best])
        TH[node] = nh_
        added += 1
        accepted[s] = node
        # Rewire: the curve from the new node to each neighbour's pose (its heading stays)
        cn = cost[node]
        for q in range(k):
            m = near_buf[q]
            if q == best or m == parent[node]:
                continue
            chord = math.sqrt((X[m, 0] - nx_) ** 2 + (X[m, 1] - ny_) ** 2)
            if cn + chord * (1.0 - 1e-9) >= cost[m]:
                continue  # no curve is shorter than its chord: this one cannot make m cheaper
            L, w, t, p, qq = shortest(nx_, ny_, nh_, X[m, 0], X[m, 1], TH[m], rho)
            newc = cn + L
            if newc < cost[m] - 1e-12 and L <= chord + max_detour and curve_free(cd, nx_, ny_, nh_, rho, w, t, p, qq, step):
                reparent(parent, cost, first_child, next_sibling, stack, m, node, newc)
        # goal: a curve to the goal pose that is not a loop around it
        gdx = gx - nx_
        gdy = gy - ny_
        e = math.sqrt(gdx * gdx + gdy * gdy)
        if e <= goal_radius and meta[2] < goal_ids.shape[0]:
            L, w, t, p, qq = shortest(nx_, ny_, nh_, gx, gy, gh, rho)
            if L <= e + max_detour and curve_free(cd, nx_, ny_, nh_, rho, w, t, p, qq, step):
                goal_ids[meta[2]] = node
                goal_len[node] = L
                meta[2] += 1
    return added


@njit(cache=True)
def best_goal_dubins(tree, goal_len):
    """(node, cost to the goal pose) of the cheapest alive goal-list node, or (-1, inf)."""
    cost, alive, meta, goal_ids = tree.cost, tree.alive, tree.meta, tree.goal_ids
    best = -1
    bc = np.inf
    for k in range(meta[2]):
        n = goal_ids[k]
        if alive[n]:
            c = cost[n] + goal_len[n]
            if c < bc:
                bc = c
                best = n
    return best, bc


@njit(cache=True)
def shortcut_poses(cd, poses, rho, step):
    """Indices of the poses (k, 3) kept when each kept pose is joined by one free curve to the farthest
    later pose it can reach (greedy from the start; the first and last stay). The direct curve is never
    longer than the curves through the poses it skips, so the path only gets shorter."""
    n = poses.shape[0]
    keep = np.empty(n, dtype=np.int64)
    keep[0] = 0
    k = 1
    i = 0
    while i < n - 1:
        nxt = i + 1
        for j in range(n - 1, i + 1, -1):
            _, w, t, p, q = shortest(poses[i, 0], poses[i, 1], poses[i, 2], poses[j, 0], poses[j, 1], poses[j, 2], rho)
            if curve_free(cd, poses[i, 0], poses[i, 1], poses[i, 2], rho, w, t, p, q, step):
                nxt = j
                break
        keep[k] = nxt
        k += 1
        i = nxt
    return keep[:k]


@njit(cache=True)
def relax_radii(cd, poses, rho, rho_max, step, stretch):
    """Per curve between consecutive poses (k, 3): the widest radius of ``rho_max``, ``rho_max`` / 2, ...
    (never below ``rho``) whose shortest curve is free, turns through at most half a circle and is at
    most ``stretch`` times as long as the curve of radius ``rho`` (which is returned when none is).
    Dubins curves turn at their radius or not at all; a wider one turns gently where there is room."""
    n = poses.shape[0]
    out = np.full(max(n - 1, 0), rho)
    for i in range(n - 1):
        x0, y0, h0, x1, y1, h1 = poses[i, 0], poses[i, 1], poses[i, 2], poses[i + 1, 0], poses[i + 1, 1], poses[i + 1, 2]
        tight, _, _, _, _ = shortest(x0, y0, h0, x1, y1, h1, rho)
        r = rho_max
        while r > rho * (1.0 + 1e-9):
            length, w, t, p, q = shortest(x0, y0, h0, x1, y1, h1, r)
            turn = t + q + (p if WORDS[w, 1] != 0 else 0.0)
            if length <= stretch * tight + 1e-9 and turn <= math.pi and curve_free(cd, x0, y0, h0, r, w, t, p, q, step):
                out[i] = r
                break
            r *= 0.5
    return out


@njit(cache=True)
def path_points(poses, radii, step):
    """The chord points (x, y, heading) of the curves through ``poses`` (k, 3), first pose included; curve
    ``i`` has radius ``radii[i]``."""
    total = 1
    for i in range(poses.shape[0] - 1):
        _, w, t, p, q = shortest(poses[i, 0], poses[i, 1], poses[i, 2], poses[i + 1, 0], poses[i + 1, 1],
                                 poses[i + 1, 2], radii[i])
        total += _n_chords(w, t, p, q, radii[i], step)
    out = np.empty((total, 3))
    out[0, 0], out[0, 1], out[0, 2] = poses[0, 0], poses[0, 1], poses[0, 2]
    k = 1
    for i in range(poses.shape[0] - 1):
        _, w, t, p, q = shortest(poses[i, 0], poses[i, 1], poses[i, 2], poses[i + 1, 0], poses[i + 1, 1],
                                 poses[i + 1, 2], radii[i])
        k = curve_points(out, k, poses[i, 0], poses[i, 1], poses[i, 2], radii[i], w, t, p, q, step)
    return out[:k]
