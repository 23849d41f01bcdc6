"""The ego on its committed path: where it is (arc length), how fast it goes, and one step forward."""

from __future__ import annotations

import math

from adrrt_sumo.trajectory.path import LanePath

__all__ = ["PathFollower"]


class PathFollower:
    """Arc length ``s_m`` on ``path``, speed ``speed_mps`` and the last step's ``accel_mps2``."""

    def __init__(self, path: LanePath, s_m: float, speed_mps: float) -> None:
        self.path = path
        self.s_m = s_m
        self.speed_mps = speed_mps
        self.accel_mps2 = 0.0

    def pose(self) -> tuple[float, float, float]:
        """(x, y, heading rad CCW from east) of the ego's centre now; past the path's end (the route's
        destination, reached at speed) straight on along its last heading, as a car that drives on."""
        x, y, h = self.path.pose_at(self.s_m)
        beyond = self.s_m - self.path.length_m
        if beyond > 0:
            x, y = x + beyond * math.cos(h), y + beyond * math.sin(h)
        return x, y, h

    def commit(self, path: LanePath) -> None:
        """Follow a new path that starts at the ego's position now."""
        self.path = path
        self.s_m = 0.0

    def advance(self, accel_mps2: float, dt_s: float, max_speed_mps: float) -> None:
        """One step at ``accel_mps2`` (speed kept in [0, max])."""
        v_new = min(max(0.0, self.speed_mps + accel_mps2 * dt_s), max_speed_mps)
        self.accel_mps2 = (v_new - self.speed_mps) / dt_s
        self.speed_mps = v_new
        self.s_m = self.s_m + self.speed_mps * dt_s
