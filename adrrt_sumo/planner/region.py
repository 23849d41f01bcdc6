"""AD-RRT*'s geometry: the connectivity region (a circular sector with a lateral band) and the global path
it follows, in metres and radians (counter-clockwise from east)."""

from __future__ import annotations

import bisect
import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from adrrt_sumo.planner.kernels import guide as kg

__all__ = ["SectorRegion", "GlobalPath", "project_on_polyline"]


@dataclass(frozen=True)
class SectorRegion:
    """The connectivity region at one moment: apex (x, y), axis (rad, CCW from east), radius, half-angle
    and lateral band, all in metres and radians."""

    apex: tuple[float, float]
    axis_rad: float
    length_m: float
    half_angle_rad: float
    band_m: float
    guide_piece: tuple[tuple[float, float], ...] = ()

    @property
    def tip(self) -> tuple[float, float]:
        """The point on the axis at full length (always in the region)."""
        return (self.apex[0] + self.length_m * math.cos(self.axis_rad),
                self.apex[1] + self.length_m * math.sin(self.axis_rad))

    def contains(self, pts: np.ndarray, tol: float = 1e-9) -> np.ndarray:
        """Whether points lie in the region (the sector widened sideways by the band)."""
        pts = np.ascontiguousarray(np.asarray(pts, dtype=np.float64).reshape(-1, 2))
        in_sector = kg.sector_contains(pts, float(self.apex[0]), float(self.apex[1]), float(self.axis_rad),
                                       float(self.length_m), float(self.half_angle_rad), float(self.band_m), tol)
        if len(self.guide_piece) >= 2:
            piece = np.asarray(self.guide_piece)
            cum = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(piece, axis=0).T))])
            s = project_on_polyline(piece, cum, pts)
            on = np.column_stack([np.interp(s, cum, piece[:, 0]), np.interp(s, cum, piece[:, 1])])
            in_sector |= np.hypot(*(on - pts).T) <= 1e-6
        return in_sector


def project_on_polyline(poly: np.ndarray, cum: np.ndarray, pts: np.ndarray, with_distance: bool = False):
    """Arc length along ``poly`` of each point's closest point on it (and the distance to it)."""
    s, dist = kg.project_polyline(np.ascontiguousarray(poly, dtype=np.float64),
                                  np.ascontiguousarray(cum, dtype=np.float64),
                                  np.ascontiguousarray(np.asarray(pts, dtype=np.float64).reshape(-1, 2)))
    return (s, dist) if with_distance else s


@dataclass(frozen=True, eq=False)
class GlobalPath:
    """The global path the region follows (ending at the goal): ``points`` (n, 2), their arc lengths
    ``cum`` (m), and ``source``, how it was found."""

    points: np.ndarray
    cum: np.ndarray
    source: str

    @classmethod
    def through(cls, points: np.ndarray, goal, source: str) -> GlobalPath:
        """``points``, with ``goal`` appended unless they end there."""
        gx, gy = float(goal[0]), float(goal[1])
        if math.hypot(float(points[-1][0]) - gx, float(points[-1][1]) - gy) > 1e-9:
            points = np.vstack([points, (gx, gy)])
        points = np.ascontiguousarray(points, dtype=np.float64)
        return cls(points, kg.polyline_cum(points), source)

    @cached_property
    def _cum_list(self) -> list[float]:
        return self.cum.tolist()

    @cached_property
    def _point_list(self) -> list[tuple[float, float]]:
        return [tuple(p) for p in self.points.tolist()]

    @property
    def length_m(self) -> float:
        return self._cum_list[-1]

    def point_at(self, s: float) -> tuple[float, float]:
        """The point at arc length ``s`` (clamped to the path), metres."""
        cum, pts = self._cum_list, self._point_list
        s = min(max(s, 0.0), cum[-1])
        i = min(max(bisect.bisect_right(cum, s) - 1, 0), len(cum) - 2)
        span = cum[i + 1] - cum[i]
        t = (s - cum[i]) / span if span > 0 else 0.0
        (ax, ay), (bx, by) = pts[i], pts[i + 1]
        return (ax + t * (bx - ax), ay + t * (by - ay))

    def vertices_between(self, s0: float, s1: float) -> list[tuple[float, float]]:
        """The path's vertices strictly between arc lengths ``s0`` and ``s1``."""
        return [p for c, p in zip(self._cum_list, self._point_list) if s0 < c < s1]
