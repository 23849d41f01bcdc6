"""The one path type: a polyline that answers in lane coordinates (arc length ``s`` along it, lateral
offset ``d``, left of the direction of travel positive), with heading and curvature per point.

The route's reference path, the driving target and the ego's committed path are all ``LanePath``s.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np
from numba import njit

from adrrt_sumo.geometry import cumulative_length, menger_curvature, points_at, segments_distance

__all__ = ["LanePath", "chaikin", "fillet", "resample", "CURVATURE_SPAN_M"]

CURVATURE_SPAN_M = 4.0  # Menger curvature is taken over points about this far apart


def resample(points: np.ndarray, step_m: float) -> np.ndarray:
    """Points every ``step_m`` along a polyline (ends kept)."""
    pts = np.asarray(points, dtype=float)
    seg = np.hypot(*np.diff(pts, axis=0).T)
    keep = np.concatenate([[True], seg > 1e-9])
    pts = pts[keep]
    if len(pts) < 2:
        return pts
    s = cumulative_length(pts)
    n = max(2, int(math.ceil(s[-1] / step_m)) + 1)
    return points_at(pts, s, np.linspace(0, s[-1], n))


def fillet(points: np.ndarray, max_offset_m: float, step_m: float = 1.0) -> np.ndarray:
    """Each corner of a polyline rounded by a circular arc, as wide as passes within ``max_offset_m`` of
    the corner, narrower where the segments are too short: two neighbouring corners share a segment in
    proportion to their turns (so that both arcs get the same curvature), unless one of them needs less.
    Arcs are sampled at most ``step_m`` apart; the ends are kept.

    A lane's polyline turns a few degrees at each vertex; Chaikin cutting spreads such a kink over a metre
    or two (a radius of 10-25 m for 5-10 degrees), a fillet over what the lane's width allows.

    >>> q = fillet(np.array([[0.0, 0.0], [50.0, 0.0], [100.0, 10.0]]), 0.3)
    >>> bool(np.hypot(q[:, 0] - 50.0, q[:, 1]).min() > 0.29), bool(LanePath.from_points(q).driven_curvature_per_m.max() < 1 / 50)
    (True, True)
    """
    p = np.asarray(points, dtype=float)
    if len(p) >= 2:
        p = p[np.concatenate([[True], np.hypot(*np.diff(p, axis=0).T) > 1e-9])]
    if len(p) < 3:
        return p.copy()
    d = np.diff(p, axis=0)
    seg = np.hypot(d[:, 0], d[:, 1])
    u = d / seg[:, None]
    turn = np.arctan2(u[:-1, 0] * u[1:, 1] - u[:-1, 1] * u[1:, 0], (u[:-1] * u[1:]).sum(axis=1))
    half = 0.5 * np.abs(turn)
    with np.errstate(divide="ignore", invalid="ignore"):
        # the arc's middle lies max_offset from the corner: R (1 / cos h - 1) = e; tangent length R tan h
        want = np.where(half > 1e-6, max_offset_m * np.sin(half) / np.maximum(1.0 - np.cos(half), 1e-300), 0.0)
    want = np.concatenate([[0.0], want, [0.0]])  # per vertex, the ends asking nothing
    ang = np.concatenate([[0.0], np.abs(turn), [0.0]])
    a, b = ang[:-1], ang[1:]  # per segment, the turns at its two ends
    first = seg * a / np.maximum(a + b, 1e-300)  # the first end's share
    at_first = np.minimum(want[:-1], np.maximum(first, seg - want[1:]))
    at_second = np.minimum(want[1:], np.maximum(seg - first, seg - want[:-1]))
    tangent = np.minimum(at_second[:-1], at_first[1:])  # per inner vertex, the tighter of its two segments
    out = [p[0]]
    for i in range(1, len(p) - 1):
        t, h = float(tangent[i - 1]), float(half[i - 1])
        if t < 1e-6 or h < 1e-6:
            out.append(p[i])
            continue
        radius = t / math.tan(h)
        a_in = u[i - 1]
        side = 1.0 if turn[i - 1] > 0 else -1.0
        start = p[i] - a_in * t
        centre = start + side * radius * np.array([-a_in[1], a_in[0]])
        phi0 = math.atan2(start[1] - centre[1], start[0] - centre[0])
        n = max(1, int(math.ceil(radius * abs(turn[i - 1]) / step_m)))
        phis = phi0 + turn[i - 1] * np.arange(n + 1) / n
        out.extend(centre + radius * np.c_[np.cos(phis), np.sin(phis)])
    out.append(p[-1])
    return np.asarray(out)


def chaikin(points: np.ndarray, iterations: int = 3) -> np.ndarray:
    """Chaikin corner cutting (ends fixed): converges to a quadratic B-spline, so the heading becomes
    continuous and the curve stays inside the polyline's convex hull."""
    p = np.asarray(points, dtype=float)
    for _ in range(iterations):
        if len(p) < 3:
            return p
        q = 0.75 * p[:-1] + 0.25 * p[1:]
        r = 0.25 * p[:-1] + 0.75 * p[1:]
        mid = np.empty((2 * (len(p) - 1), 2))
        mid[0::2] = q
        mid[1::2] = r
        p = np.vstack([p[:1], mid[1:-1], p[-1:]])
    return p


@dataclass(frozen=True, eq=False)
class LanePath:
    """Points ``xy`` (n, 2) with cumulative distance ``s_m``, heading ``heading_rad`` (CCW from east: the
    direction of the segment leaving each point, the last point repeating the one before) and
    ``curvature_per_m`` (Menger curvature over points about ``CURVATURE_SPAN_M`` apart). Read-only arrays.

    >>> p = LanePath.from_points([[0.0, 0.0], [10.0, 0.0]])
    >>> p.position(4.0, 1.5), p.local_coordinates(4.0, -2.0)
    ((4.0, 1.5), (4.0, -2.0))
    """

    xy: np.ndarray
    s_m: np.ndarray
    heading_rad: np.ndarray
    curvature_per_m: np.ndarray

    @classmethod
    def from_points(cls, points) -> LanePath:
        """A path through ``points`` (vertices closer than 1 um to the previous one are dropped)."""
        pts = np.asarray(points, dtype=float)
        keep = np.concatenate([[True], np.hypot(*np.diff(pts, axis=0).T) > 1e-6])
        pts = pts[keep]
        d = np.diff(pts, axis=0)
        s = np.concatenate([[0.0], np.cumsum(np.hypot(d[:, 0], d[:, 1]))])
        h = np.arctan2(d[:, 1], d[:, 0]) if len(d) else np.zeros(0)
        h = np.concatenate([h, h[-1:]]) if len(h) else np.zeros(1)
        k = np.zeros(len(pts))
        # over a stencil of about CURVATURE_SPAN_M, so that densely sampled vertices do not turn small
        # kinks into spikes
        spacing = s[-1] / max(len(pts) - 1, 1)
        w = max(1, int(round(CURVATURE_SPAN_M / 2 / max(spacing, 1e-6))))
        if len(pts) >= 2 * w + 1:
            k[w:-w] = menger_curvature(pts[:-2 * w], pts[w:-w], pts[2 * w:])
            k[:w], k[-w:] = k[w], k[-w - 1]
        for a in (pts, s, h, k):
            a.setflags(write=False)
        return cls(pts, s, h, k)

    @property
    def length_m(self) -> float:
        return float(self.s_m[-1])

    @cached_property
    def driven_curvature_per_m(self) -> np.ndarray:
        """Curvature (1/m) at each point as a follower of ``pose_at`` drives it: the heading turns from one
        segment's heading to the next between the two segments' midpoints, half the turn on each half
        segment, so the sharper rate is the turn over the shorter segment. At a kink this is larger than
        ``curvature_per_m``, which smooths over ``CURVATURE_SPAN_M``; 0 at the ends."""
        k = np.zeros(len(self.s_m))
        if len(self.s_m) >= 3:
            seg = np.diff(self.s_m)
            turn = np.abs((np.diff(self.heading_rad[:-1]) + math.pi) % (2 * math.pi) - math.pi)
            k[1:-1] = turn / np.maximum(np.minimum(seg[:-1], seg[1:]), 1e-9)
        k.setflags(write=False)
        return k

    @property
    def x_m(self) -> np.ndarray:
        return self.xy[:, 0]

    @property
    def y_m(self) -> np.ndarray:
        return self.xy[:, 1]

    def _segment(self, s: float) -> tuple[int, float]:
        """(index of the segment holding arc length ``s``, fraction along it)."""
        i = min(max(int(np.searchsorted(self.s_m, s, side="right")) - 1, 0), len(self.s_m) - 2)
        ds = self.s_m[i + 1] - self.s_m[i]
        return i, ((s - self.s_m[i]) / ds if ds > 0 else 0.0)

    def pose_at(self, s: float) -> tuple[float, float, float]:
        """(x, y, heading) at arc length ``s`` (clamped); the heading is interpolated on the circle
        between segment midpoints, so it turns smoothly through each vertex."""
        s = min(max(s, 0.0), self.length_m)
        if len(self.s_m) == 1:
            return float(self.xy[0, 0]), float(self.xy[0, 1]), float(self.heading_rad[0])
        i, t = self._segment(s)
        x = self.xy[i, 0] + t * (self.xy[i + 1, 0] - self.xy[i, 0])
        y = self.xy[i, 1] + t * (self.xy[i + 1, 1] - self.xy[i, 1])
        h0 = self.heading_rad[max(i - 1, 0)] if t < 0.5 else self.heading_rad[i]
        h1 = self.heading_rad[i] if t < 0.5 else self.heading_rad[min(i + 1, len(self.heading_rad) - 1)]
        w = (t + 0.5) if t < 0.5 else (t - 0.5)
        dh = (h1 - h0 + math.pi) % (2 * math.pi) - math.pi
        return float(x), float(y), float(h0 + w * dh)

    def poses_at(self, s) -> np.ndarray:
        """``pose_at`` for an array of arc lengths: (k, 3) rows of x, y, heading."""
        s = np.minimum(np.maximum(np.asarray(s, dtype=float), 0.0), self.length_m)
        n = len(self.s_m)
        if n == 1:
            return np.tile([self.xy[0, 0], self.xy[0, 1], self.heading_rad[0]], (len(s), 1))
        i = np.minimum(np.maximum(np.searchsorted(self.s_m, s, side="right") - 1, 0), n - 2)
        ds = self.s_m[i + 1] - self.s_m[i]
        t = np.where(ds > 0, (s - self.s_m[i]) / np.where(ds > 0, ds, 1.0), 0.0)
        x = self.xy[i, 0] + t * (self.xy[i + 1, 0] - self.xy[i, 0])
        y = self.xy[i, 1] + t * (self.xy[i + 1, 1] - self.xy[i, 1])
        first = t < 0.5
        h0 = np.where(first, self.heading_rad[np.maximum(i - 1, 0)], self.heading_rad[i])
        h1 = np.where(first, self.heading_rad[i], self.heading_rad[np.minimum(i + 1, n - 1)])
        w = np.where(first, t + 0.5, t - 0.5)
        dh = np.mod(h1 - h0 + math.pi, 2 * math.pi) - math.pi
        return np.column_stack([x, y, h0 + w * dh])

    def position_at(self, s: float) -> tuple[float, float]:
        """The point at arc length ``s`` (clamped)."""
        x, y, _ = self.pose_at(s)
        return x, y

    def heading_at(self, s: float) -> float:
        return self.pose_at(s)[2]

    def curvature_at(self, s: float) -> float:
        """Curvature (1/m) at arc length ``s``, linear between points."""
        return float(np.interp(min(max(s, 0.0), self.length_m), self.s_m, self.curvature_per_m))

    def position(self, s: float, d: float) -> tuple[float, float]:
        """The point ``d`` metres left of the path (right: negative) at arc length ``s``."""
        x, y, h = self.pose_at(s)
        return x - d * math.sin(h), y + d * math.cos(h)

    def local_coordinates(self, x: float, y: float, s_hint: float | None = None,
                          window_m: float = 40.0) -> tuple[float, float]:
        """(s, d) of the point: arc length of its closest point on the path and its signed distance
        (left positive). With ``s_hint``, only the stretch within ``window_m`` of it is searched."""
        pts = self.xy
        lo, hi = 0, len(pts) - 1
        if s_hint is not None:
            lo = max(0, int(np.searchsorted(self.s_m, s_hint - window_m)) - 1)
            hi = min(len(pts) - 1, int(np.searchsorted(self.s_m, s_hint + window_m)) + 1)
        if hi <= lo:
            return 0.0, float(math.hypot(x - pts[0, 0], y - pts[0, 1]))
        k, t, seg_m, dist, side = _nearest_on_segments(pts, lo, hi, float(x), float(y))
        return float(self.s_m[k] + t * seg_m), float(math.copysign(dist, side))

    def distances_to(self, points: np.ndarray, s0: float, s1: float) -> np.ndarray:
        """Each point's distance (m) to the path's segments that overlap arc lengths [s0, s1] (k,)."""
        lo = max(0, int(np.searchsorted(self.s_m, s0)) - 1)
        hi = min(len(self.xy) - 1, int(np.searchsorted(self.s_m, s1)) + 1)
        pts = np.asarray(points, dtype=float).reshape(-1, 2)
        if hi <= lo or len(pts) == 0:
            return np.hypot(pts[:, 0] - self.xy[0, 0], pts[:, 1] - self.xy[0, 1])
        return segments_distance(self.xy[lo:hi + 1], pts)

    def max_curvature_between(self, s0: float, s1: float) -> float:
        m = (self.s_m >= s0) & (self.s_m <= s1)
        return float(self.curvature_per_m[m].max()) if m.any() else 0.0

    def piece(self, s0: float, s1: float) -> np.ndarray:
        """The points between two arc lengths (ends interpolated)."""
        s0, s1 = max(0.0, s0), min(self.length_m, s1)
        inner = self.xy[(self.s_m > s0) & (self.s_m < s1)]
        return np.vstack([np.array(self.position_at(s0)), inner, np.array(self.position_at(s1))])

    def offset(self, s_from: float, s_to: float, offset_m: float, ramp_m: float, step_m: float = 1.0) -> np.ndarray:
        """Points of the path shifted ``offset_m`` sideways (left positive) between two arc lengths,
        with smoothstep ramps of ``ramp_m`` at both ends, every ``step_m`` from ``s_from - ramp_m`` to
        ``s_to + ramp_m`` (clamped to the path)."""
        end = min(self.length_m, s_to + ramp_m)
        s = np.arange(max(0.0, s_from - ramp_m), end, step_m)
        if len(s) and end - s[-1] > 1e-9:
            s = np.append(s, end)
        pts = self.poses_at(s)
        w = np.clip(np.minimum((s - (s_from - ramp_m)) / ramp_m, ((s_to + ramp_m) - s) / ramp_m), 0, 1)
        w = w * w * (3 - 2 * w)
        nx, ny = -np.sin(pts[:, 2]), np.cos(pts[:, 2])
        return np.column_stack([pts[:, 0] + w * offset_m * nx, pts[:, 1] + w * offset_m * ny])


@njit(cache=True)
def _nearest_on_segments(pts, lo, hi, x, y):
    """The segment i in [lo, hi) of polyline ``pts`` closest to (x, y) (the first of equals): (i, fraction
    along it, its length, the distance, the side's sign: > 0 left)."""
    best_k, best_t, best_l2, best = lo, 0.0, 1e-18, np.inf
    for i in range(lo, hi):
        ax, ay = pts[i, 0], pts[i, 1]
        dx, dy = pts[i + 1, 0] - ax, pts[i + 1, 1] - ay
        l2 = max(dx * dx + dy * dy, 1e-18)
        t = min(max(((x - ax) * dx + (y - ay) * dy) / l2, 0.0), 1.0)
        dist = np.hypot(ax + t * dx - x, ay + t * dy - y)
        if dist < best:
            best_k, best_t, best_l2, best = i, t, l2, dist
    ax, ay = pts[best_k, 0], pts[best_k, 1]
    side = (pts[best_k + 1, 0] - ax) * (y - ay) - (pts[best_k + 1, 1] - ay) * (x - ax)
    return best_k, best_t, math.sqrt(best_l2), best, side
