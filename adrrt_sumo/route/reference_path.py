"""The route's reference path: the lanes and junctions it passes, joined into one ``LanePath``."""

from __future__ import annotations

import numpy as np

from adrrt_sumo.geometry import cumulative_length, points_at, polyline_length
from adrrt_sumo.lane_path import LanePath

__all__ = ["cut_polyline", "blend_lanes", "make_reference_path"]


def cut_polyline(points: np.ndarray, start_frac: float, end_frac: float) -> np.ndarray:
    """The part of a polyline between two fractions of its length (0 <= start <= end <= 1)."""
    s = cumulative_length(points)
    total = s[-1]
    if total <= 0:
        return points[:1].copy()
    a, b = start_frac * total, end_frac * total
    inside = (s > a) & (s < b)
    ends = points_at(points, s, [a, b])
    return np.vstack([ends[:1], points[inside], ends[1:]])


def _at_fractions(points: np.ndarray, fracs: np.ndarray) -> np.ndarray:
    s = cumulative_length(points)
    return points_at(points, s, fracs * s[-1])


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
    samples = [_at_fractions(s, fracs) for s in shapes]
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


def make_reference_path(pieces: list[np.ndarray]) -> LanePath:
    """Join polylines end to end (dropping repeated points) into one path."""
    return LanePath.from_points(np.vstack([p for p in pieces if len(p)]))
