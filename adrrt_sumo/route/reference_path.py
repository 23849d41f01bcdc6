"""The route's reference path: x, y, heading and arc length through the lanes and junctions."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["ReferencePath", "polyline_length", "cut_polyline", "blend_lanes", "make_reference_path"]


@dataclass(frozen=True, eq=False)
class ReferencePath:
    """A polyline with per-point heading and cumulative distance (read-only arrays).

    ``heading_rad`` is counter-clockwise from east (math convention), the direction of the segment that
    leaves each point (the last point repeats the previous heading). ``s_m`` starts at 0.
    """

    x_m: np.ndarray
    y_m: np.ndarray
    heading_rad: np.ndarray
    s_m: np.ndarray

    @property
    def length_m(self) -> float:
        return float(self.s_m[-1]) if len(self.s_m) else 0.0

    @property
    def xy(self) -> np.ndarray:
        """The points as an (n, 2) array."""
        return np.column_stack([self.x_m, self.y_m])

    def position_at(self, s_m: float) -> tuple[float, float]:
        """The point at arc length ``s_m`` (clamped to the path)."""
        s = float(np.clip(s_m, 0.0, self.length_m))
        return float(np.interp(s, self.s_m, self.x_m)), float(np.interp(s, self.s_m, self.y_m))


def polyline_length(points: np.ndarray) -> float:
    return float(np.hypot(*np.diff(points, axis=0).T).sum()) if len(points) > 1 else 0.0


def cut_polyline(points: np.ndarray, start_frac: float, end_frac: float) -> np.ndarray:
    """The part of a polyline between two fractions of its length (0 <= start <= end <= 1)."""
    seg = np.hypot(*np.diff(points, axis=0).T)
    s = np.concatenate([[0.0], np.cumsum(seg)])
    total = s[-1]
    if total <= 0:
        return points[:1].copy()
    a, b = start_frac * total, end_frac * total
    inside = (s > a) & (s < b)
    pa = np.array([np.interp(a, s, points[:, 0]), np.interp(a, s, points[:, 1])])
    pb = np.array([np.interp(b, s, points[:, 0]), np.interp(b, s, points[:, 1])])
    return np.vstack([pa, points[inside], pb])


def _resample(points: np.ndarray, fracs: np.ndarray) -> np.ndarray:
    seg = np.hypot(*np.diff(points, axis=0).T)
    s = np.concatenate([[0.0], np.cumsum(seg)])
    t = fracs * s[-1]
    return np.column_stack([np.interp(t, s, points[:, 0]), np.interp(t, s, points[:, 1])])


def blend_lanes(shapes: list[np.ndarray], start_frac: float, end_frac: float, step_m: float = 2.0) -> np.ndarray:
    """Drive along one edge through a sequence of parallel lanes (lane changes), as one polyline.

    The lateral move from lane k to lane k+1 happens over an equal share of the middle 80 % of the
    driven part, with a smoothstep blend so the heading stays continuous.
    """
    if len(shapes) == 1:
        return cut_polyline(shapes[0], start_frac, end_frac)
    length = max(polyline_length(s) for s in shapes) * (end_frac - start_frac)
    n = max(int(length / step_m) + 2, 8)
    fracs = np.linspace(start_frac, end_frac, n)
    samples = [_resample(s, fracs) for s in shapes]
    k = len(shapes) - 1
    lo = start_frac + 0.1 * (end_frac - start_frac)
    hi = start_frac + 0.9 * (end_frac - start_frac)
    u = np.clip((fracs - lo) / max(hi - lo, 1e-12), 0.0, 1.0) * k  # 0..k lane progress
    idx = np.minimum(u.astype(int), k - 1)
    t = u - idx
    t = t * t * (3 - 2 * t)
    out = np.empty((n, 2))
    for j in range(k):
        m = idx == j
        out[m] = samples[j][m] * (1 - t[m, None]) + samples[j + 1][m] * t[m, None]
    return out


def make_reference_path(pieces: list[np.ndarray]) -> ReferencePath:
    """Join polylines end to end (dropping repeated points) into a ``ReferencePath``."""
    pts = np.vstack([p for p in pieces if len(p)])
    keep = np.ones(len(pts), dtype=bool)
    keep[1:] = np.hypot(*np.diff(pts, axis=0).T) > 1e-6
    pts = pts[keep]
    d = np.diff(pts, axis=0)
    seg = np.hypot(d[:, 0], d[:, 1])
    s = np.concatenate([[0.0], np.cumsum(seg)])
    heading = np.arctan2(d[:, 1], d[:, 0]) if len(d) else np.zeros(0)
    heading = np.concatenate([heading, heading[-1:] if len(heading) else [0.0]])
    arrays = [pts[:, 0].copy(), pts[:, 1].copy(), heading, s]
    for a in arrays:
        a.setflags(write=False)
    return ReferencePath(*arrays)
