"""When to replan: a ``ReplanTrigger`` answers "replan now?" with a reason, from plain values (the time,
the last plan's time, the committed path ahead, the other vehicles). Reasons are a closed set
(``ReplanReason``), counted in a run's summary (``replans_by_<reason>``).

``ClockOrBlocked`` is the loop's rule: at a fixed rate, or at once (but not twice in a step) when a moving
vehicle touches the path just ahead.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from enum import Enum
from typing import Protocol

import shapely

from adrrt_sumo.lane_path import LanePath
from adrrt_sumo.obstacles.obstacle_set import VehicleState

__all__ = ["ReplanReason", "ReplanTrigger", "BlockingParams", "ClockOrBlocked"]


class ReplanReason(Enum):
    """Why a replan starts (the value names the summary's ``replans_by_<value>`` counter)."""

    CLOCK = "clock"  # the replanning rate's interval passed
    BLOCKED = "blocked"  # a moving vehicle touches the committed path just ahead


class ReplanTrigger(Protocol):
    def due(self, time_s: float, last_plan_s: float, path: LanePath, s_m: float, ego_xy: tuple[float, float],
            vehicles: Sequence[VehicleState]) -> ReplanReason | None: ...


@dataclass(frozen=True)
class BlockingParams:
    """The path counts as blocked when a moving vehicle (faster than ``speed_mps``, within ``radius_m`` of
    the ego's centre) touches the next ``look_m`` of it widened by half the ego's width plus ``margin_m``."""

    look_m: float = 25.0
    margin_m: float = 0.2
    speed_mps: float = 0.5
    radius_m: float = 30.0


class ClockOrBlocked:
    """Every ``1 / replan_hz`` s, or when blocked (at most once a step of ``step_s``); the ego is
    ``width_m`` wide."""

    def __init__(self, replan_hz: float, step_s: float, width_m: float, params: BlockingParams = BlockingParams()):
        self.interval_s, self.step_s, self.width_m, self.p = 1.0 / replan_hz, step_s, width_m, params

    def due(self, time_s: float, last_plan_s: float, path: LanePath, s_m: float, ego_xy: tuple[float, float],
            vehicles: Sequence[VehicleState]) -> ReplanReason | None:
        if time_s - last_plan_s >= self.interval_s - 1e-9:
            return ReplanReason.CLOCK
        if time_s - last_plan_s < self.step_s:
            return None
        return ReplanReason.BLOCKED if self.blocked(path, s_m, ego_xy, vehicles) else None

    def blocked(self, path: LanePath, s_m: float, ego_xy: tuple[float, float],
                vehicles: Sequence[VehicleState]) -> bool:
        p = self.p
        ahead = path.piece(s_m, s_m + p.look_m)
        if len(ahead) < 2:
            return False
        corridor = shapely.buffer(shapely.LineString(ahead), self.width_m / 2 + p.margin_m)
        cx, cy = ego_xy
        return any(shapely.intersects(corridor, v.footprint()) for v in vehicles
                   if v.speed_mps > p.speed_mps and math.hypot(v.x_m - cx, v.y_m - cy) < p.radius_m)
