"""Longitudinal control: the intelligent driver model (IDM) towards the lane's speed limit, capped by
lateral acceleration on curvature, with red lights as stopped leaders."""

from __future__ import annotations

import math
from dataclasses import dataclass

__all__ = ["IDM", "curvature_speed_limit"]


@dataclass(frozen=True)
class IDM:
    """Treiber's IDM. Units: m, s, m/s, m/s^2."""

    max_accel_mps2: float = 2.0
    comfort_decel_mps2: float = 3.0
    min_gap_m: float = 2.5
    time_headway_s: float = 1.3
    delta: float = 4.0
    max_decel_mps2: float = 8.0

    def accel(self, v: float, v_desired: float, gap_m: float | None = None, leader_speed_mps: float = 0.0) -> float:
        """Acceleration for speed ``v`` behind a leader ``gap_m`` ahead (None: free road)."""
        v0 = max(v_desired, 0.1)
        free = 1.0 - (max(v, 0.0) / v0) ** self.delta
        inter = 0.0
        if gap_m is not None:
            dv = v - leader_speed_mps
            s_star = self.min_gap_m + max(0.0, v * self.time_headway_s + v * dv /
                                          (2 * math.sqrt(self.max_accel_mps2 * self.comfort_decel_mps2)))
            inter = (s_star / max(gap_m, 0.1)) ** 2
        a = self.max_accel_mps2 * (free - inter)
        return max(-self.max_decel_mps2, a)


def curvature_speed_limit(curvature_per_m: float, max_lat_accel_mps2: float) -> float:
    """Highest speed with lateral acceleration v^2 k <= the bound."""
    return math.inf if curvature_per_m <= 1e-6 else math.sqrt(max_lat_accel_mps2 / curvature_per_m)
