"""Plane geometry shared by every stage: oriented boxes, polyline arc length, Menger curvature.

Units are metres; headings are radians counter-clockwise from east (SUMO's degrees clockwise from north
are converted at the SUMO boundary only, in ``adrrt_sumo.sim.ego``).
"""

from __future__ import annotations

import math

import numpy as np
import shapely

__all__ = ["box_corners", "box", "in_frame", "cumulative_length", "points_at", "polyline_length",
           "menger_curvature", "segments_distance"]


def in_frame(x: float, y: float, ox: float, oy: float, heading_rad: float) -> tuple[float, float]:
    """(along, left) of point (``x``, ``y``) in the frame at (``ox``, ``oy``) heading ``heading_rad``.

    >>> [round(v, 9) for v in in_frame(1.0, 2.0, 1.0, 0.0, math.pi / 2)]
    [2.0, 0.0]
    """
    dx, dy = x - ox, y - oy
    return dx * math.cos(heading_rad) + dy * math.sin(heading_rad), -dx * math.sin(heading_rad) + dy * math.cos(heading_rad)


def box_corners(cx: float, cy: float, length_m: float, width_m: float,
                heading_rad: float = 0.0) -> list[tuple[float, float]]:
    """Corners of a box centred at (cx, cy), its length along ``heading_rad``, counter-clockwise."""
    c, s = math.cos(heading_rad), math.sin(heading_rad)
    hl, hw = length_m / 2, width_m / 2
    return [(cx + c * dx - s * dy, cy + s * dx + c * dy) for dx, dy in ((-hl, -hw), (hl, -hw), (hl, hw), (-hl, hw))]


def box(cx: float, cy: float, heading_rad: float, length_m: float, width_m: float) -> shapely.Polygon:
    """A vehicle's footprint: ``box_corners`` as a polygon."""
    return shapely.polygons(np.array(box_corners(cx, cy, length_m, width_m, heading_rad)))


def cumulative_length(points: np.ndarray) -> np.ndarray:
    """Arc length at each vertex of a polyline (n, 2), starting at 0."""
    pts = np.asarray(points, dtype=float)
    return np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(pts, axis=0).T))])


def polyline_length(points: np.ndarray) -> float:
    return float(np.hypot(*np.diff(points, axis=0).T).sum()) if len(points) > 1 else 0.0


def points_at(points: np.ndarray, s_m: np.ndarray, at_m) -> np.ndarray:
    """The points (k, 2) at arc lengths ``at_m`` on a polyline whose vertices lie at ``s_m`` (linear
    between vertices, clamped to the ends).

    >>> points_at(np.array([[0.0, 0.0], [10.0, 0.0]]), np.array([0.0, 10.0]), [2.5, 20.0]).tolist()
    [[2.5, 0.0], [10.0, 0.0]]
    """
    at = np.asarray(at_m, dtype=float)
    return np.column_stack([np.interp(at, s_m, points[:, 0]), np.interp(at, s_m, points[:, 1])])


def menger_curvature(a: np.ndarray, b: np.ndarray, c: np.ndarray) -> np.ndarray:
    """Curvature (1/m) of the circle through each triple of points (rows of a, b, c); 0 where they are
    collinear or coincide.

    >>> round(float(menger_curvature(np.array([[1.0, 0.0]]), np.array([[0.0, 1.0]]), np.array([[-1.0, 0.0]]))[0]), 9)
    1.0
    """
    ab, bc, ca = np.hypot(*(b - a).T), np.hypot(*(c - b).T), np.hypot(*(a - c).T)
    cross = np.abs((b - a)[:, 0] * (c - a)[:, 1] - (b - a)[:, 1] * (c - a)[:, 0])
    den = ab * bc * ca
    return np.where(den > 1e-12, 2.0 * cross / np.maximum(den, 1e-300), 0.0)


def segments_distance(polyline: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Each point's distance (m) to the polyline (n >= 2 vertices): (k,) for points (k, 2)."""
    a, b = polyline[:-1], polyline[1:]
    d = b - a
    l2 = np.maximum(d[:, 0] * d[:, 0] + d[:, 1] * d[:, 1], 1e-18)
    rx = points[:, None, 0] - a[None, :, 0]
    ry = points[:, None, 1] - a[None, :, 1]
    t = np.clip((rx * d[None, :, 0] + ry * d[None, :, 1]) / l2[None, :], 0.0, 1.0)
    return np.hypot(rx - t * d[None, :, 0], ry - t * d[None, :, 1]).min(axis=1)
