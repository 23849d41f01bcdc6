"""A drivable path: polyline with arc length, heading and curvature, smoothed from a planner's polyline."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from adrrt_sumo.planner.collision import CollisionChecker
from adrrt_sumo.planner.smoothing import shortcut

__all__ = ["DrivePath", "chaikin", "smooth_polyline", "resample", "CURVATURE_SPAN_M"]

CURVATURE_SPAN_M = 4.0


def resample(points: np.ndarray, step_m: float) -> np.ndarray:
    """Points every ``step_m`` along a polyline (ends kept)."""
    pts = np.asarray(points, dtype=float)
    seg = np.hypot(*np.diff(pts, axis=0).T)
    keep = np.concatenate([[True], seg > 1e-9])
    pts = pts[keep]
    if len(pts) < 2:
        return pts
    s = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(pts, axis=0).T))])
    n = max(2, int(math.ceil(s[-1] / step_m)) + 1)
    t = np.linspace(0, s[-1], n)
    return np.column_stack([np.interp(t, s, pts[:, 0]), np.interp(t, s, pts[:, 1])])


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


def smooth_polyline(path: np.ndarray, checker: CollisionChecker | None, step_m: float = 1.0) -> np.ndarray:
    """Shortcut (when a checker is given), then round the corners; keeps the rounded curve only where its
    segments are still collision-free."""
    p = np.asarray(path, dtype=float)
    if checker is not None and len(p) > 2:
        p = shortcut(p, checker)
    dense = resample(p, max(step_m * 2, 0.5))
    smooth = chaikin(dense, 3)
    if checker is not None and len(smooth) > 1:
        ok = checker.states_valid(smooth).all() and all(
            checker.motion_valid(a, b) for a, b in zip(smooth[:-1], smooth[1:]))
        if not ok:
            return resample(p, step_m)
    return resample(smooth, step_m)


@dataclass(frozen=True, eq=False)
class DrivePath:
    """Points (n, 2) with cumulative distance ``s_m``, heading (rad CCW from east) and curvature (1/m)
    per point (Menger curvature over points about ``CURVATURE_SPAN_M`` apart)."""

    xy: np.ndarray
    s_m: np.ndarray
    heading_rad: np.ndarray
    curvature_per_m: np.ndarray

    @classmethod
    def from_points(cls, points: np.ndarray) -> DrivePath:
        pts = np.asarray(points, dtype=float)
        keep = np.concatenate([[True], np.hypot(*np.diff(pts, axis=0).T) > 1e-6])
        pts = pts[keep]
        d = np.diff(pts, axis=0)
        s = np.concatenate([[0.0], np.cumsum(np.hypot(d[:, 0], d[:, 1]))])
        h = np.arctan2(d[:, 1], d[:, 0]) if len(d) else np.zeros(0)
        h = np.concatenate([h, h[-1:]]) if len(h) else np.zeros(1)
        k = np.zeros(len(pts))
        # Menger curvature over a stencil of about CURVATURE_SPAN_M, so that densely sampled vertices do
        # not turn small kinks into spikes
        spacing = s[-1] / max(len(pts) - 1, 1)
        w = max(1, int(round(CURVATURE_SPAN_M / 2 / max(spacing, 1e-6))))
        if len(pts) >= 2 * w + 1:
            a, b, c = pts[:-2 * w], pts[w:-w], pts[2 * w:]
            ab, bc, ca = (np.hypot(*(b - a).T), np.hypot(*(c - b).T), np.hypot(*(a - c).T))
            cross = np.abs((b - a)[:, 0] * (c - a)[:, 1] - (b - a)[:, 1] * (c - a)[:, 0])
            den = ab * bc * ca
            k[w:-w] = np.where(den > 1e-12, 2 * cross / np.maximum(den, 1e-300), 0.0)
            k[:w], k[-w:] = k[w], k[-w - 1]
        return cls(pts, s, h, k)

    @property
    def length_m(self) -> float:
        return float(self.s_m[-1])

    def pose_at(self, s: float) -> tuple[float, float, float]:
        """(x, y, heading) at arc length ``s`` (clamped); heading interpolated on the circle."""
        s = min(max(s, 0.0), self.length_m)
        i = int(np.clip(np.searchsorted(self.s_m, s, side="right") - 1, 0, len(self.s_m) - 2)) if len(self.s_m) > 1 else 0
        if len(self.s_m) == 1:
            return float(self.xy[0, 0]), float(self.xy[0, 1]), float(self.heading_rad[0])
        ds = self.s_m[i + 1] - self.s_m[i]
        t = (s - self.s_m[i]) / ds if ds > 0 else 0.0
        x = self.xy[i, 0] + t * (self.xy[i + 1, 0] - self.xy[i, 0])
        y = self.xy[i, 1] + t * (self.xy[i + 1, 1] - self.xy[i, 1])
        h0 = self.heading_rad[max(i - 1, 0)] if t < 0.5 else self.heading_rad[i]
        h1 = self.heading_rad[i] if t < 0.5 else self.heading_rad[min(i + 1, len(self.heading_rad) - 1)]
        w = (t + 0.5) if t < 0.5 else (t - 0.5)
        dh = (h1 - h0 + math.pi) % (2 * math.pi) - math.pi
        return float(x), float(y), float(h0 + w * dh)

    def project(self, x: float, y: float, s_hint: float | None = None, window_m: float = 40.0) -> tuple[float, float]:
        """(arc length, distance) of the closest point, searched near ``s_hint`` when given."""
        pts = self.xy
        lo, hi = 0, len(pts) - 1
        if s_hint is not None:
            lo = max(0, int(np.searchsorted(self.s_m, s_hint - window_m)) - 1)
            hi = min(len(pts) - 1, int(np.searchsorted(self.s_m, s_hint + window_m)) + 1)
        a = pts[lo:hi]
        b = pts[lo + 1:hi + 1]
        if len(a) == 0:
            return 0.0, float(math.hypot(x - pts[0, 0], y - pts[0, 1]))
        d = b - a
        L2 = np.maximum((d ** 2).sum(axis=1), 1e-18)
        t = np.clip(((x - a[:, 0]) * d[:, 0] + (y - a[:, 1]) * d[:, 1]) / L2, 0, 1)
        cx, cy = a[:, 0] + t * d[:, 0], a[:, 1] + t * d[:, 1]
        dist = np.hypot(cx - x, cy - y)
        k = int(np.argmin(dist))
        return float(self.s_m[lo + k] + t[k] * math.sqrt(L2[k])), float(dist[k])

    def max_curvature_between(self, s0: float, s1: float) -> float:
        m = (self.s_m >= s0) & (self.s_m <= s1)
        return float(self.curvature_per_m[m].max()) if m.any() else 0.0

    def piece(self, s0: float, s1: float) -> np.ndarray:
        """The points between two arc lengths (ends interpolated)."""
        s0, s1 = max(0.0, s0), min(self.length_m, s1)
        inner = self.xy[(self.s_m > s0) & (self.s_m < s1)]
        a = np.array(self.pose_at(s0)[:2])
        b = np.array(self.pose_at(s1)[:2])
        return np.vstack([a, inner, b])
