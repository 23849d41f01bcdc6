"""When to replan: a ``ReplanTrigger`` answers "replan now?" with a reason, from plain values (the time,
the last plan's time, the committed path ahead, the other vehicles). Reasons are a closed set
(``ReplanReason``), counted in a run's summary (``replans_by_<reason>``).

``ClockOrBlocked`` is the loop's rule: at a fixed rate, or at once (but not twice in a step) when a moving
vehicle touches the path just ahead. ``OnChange`` replans when something changed instead: a vehicle newly
in the way of the committed path (now or within a second at its speed), the planned stretch running short
of what the ego needs to stop or to see the next decision, or a safety interval passed.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from enum import Enum
from typing import Protocol

import shapely
import shapely.affinity

from adrrt_sumo.lane_path import LanePath
from adrrt_sumo.obstacles.obstacle_set import VehicleState

__all__ = ["ReplanReason", "ReplanTrigger", "BlockingParams", "ClockOrBlocked", "ChangeParams", "OnChange"]


class ReplanReason(Enum):
    """Why a replan starts (the value names the summary's ``replans_by_<value>`` counter)."""

    CLOCK = "clock"  # the replanning rate's interval passed
    BLOCKED = "blocked"  # a moving vehicle touches the committed path just ahead
    NEW_CONFLICT = "new_conflict"  # a vehicle not in the way at the last plan is in the way of the path ahead
    SHORT_REACH = "short_reach"  # the planned stretch ahead is shorter than the ego needs to stop or to see ahead
    NOT_FREE = "not_free"  # a vehicle other than a leader is in the way, or the ego yields: replanned at the clock's rate


class ReplanTrigger(Protocol):
    """``path``: the committed path, the ego at ``s_m`` on it (centre ``ego_xy``, ``speed_mps``);
    ``yielding_to``: whom the right of way made it yield to at its last step; ``leader_ids``: the vehicles
    it followed then; ``accel_mps2``: its acceleration then."""

    def due(self, time_s: float, last_plan_s: float, path: LanePath, s_m: float, ego_xy: tuple[float, float],
            vehicles: Sequence[VehicleState], speed_mps: float = 0.0, yielding_to: frozenset[str] = frozenset(),
            leader_ids: frozenset[str] = frozenset(), accel_mps2: float = 0.0) -> ReplanReason | None: ...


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
            vehicles: Sequence[VehicleState], speed_mps: float = 0.0, yielding_to: frozenset[str] = frozenset(),
            leader_ids: frozenset[str] = frozenset(), accel_mps2: float = 0.0) -> ReplanReason | None:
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


@dataclass(frozen=True)
class ChangeParams:
    """``OnChange``'s thresholds (m, s, m/s^2). A vehicle is in the way when its box, or the box it reaches
    within ``predict_s`` at its speed along its heading, touches the next ``look_min_m`` (or
    ``look_time_s`` of driving, if longer) of the committed path widened by half the ego's width plus
    ``margin_m``, within ``radius_m`` of the ego plus that look distance. The planned stretch runs short
    when what is left of the last plan's ``lookahead_m`` (or of the committed path, if it ends sooner) is
    less than the ego's stopping distance at ``decel_mps2`` plus ``stop_margin_m``, or than ``min_share``
    of the lookahead. While a vehicle other than a leader it follows is in the way, the ego yields to
    one, or it brakes at ``braking_mps2`` or more, every ``busy_interval_s`` (the clock's rate: the
    committed path may be what runs into it or what it brakes for). At the latest every ``interval_s``."""

    interval_s: float = 1.0
    busy_interval_s: float = 0.2
    braking_mps2: float = 0.5
    predict_s: float = 1.0
    look_min_m: float = 25.0
    look_time_s: float = 3.0
    margin_m: float = 0.2
    radius_m: float = 30.0
    decel_mps2: float = 4.5
    stop_margin_m: float = 5.0
    min_share: float = 0.5


def _reach_box(v: VehicleState, predict_s: float) -> shapely.Geometry:
    """Its box now and ``predict_s`` ahead along its heading at its speed (their hull)."""
    now = v.footprint()
    d = v.speed_mps * predict_s
    if d < 0.05:
        return now
    later = shapely.affinity.translate(now, d * math.cos(v.heading_rad), d * math.sin(v.heading_rad))
    return shapely.convex_hull(shapely.union(now, later))


class OnChange:
    """Replans when something changed (``ChangeParams``); the ego is ``width_m`` wide and its plans aim
    ``lookahead_m`` ahead; at most once a step of ``step_s``. Stateful: one per driven vehicle."""

    def __init__(self, lookahead_m: float, step_s: float, width_m: float, params: ChangeParams = ChangeParams()):
        self.lookahead_m, self.step_s, self.width_m, self.p = lookahead_m, step_s, width_m, params
        self._plan_s_m = -math.inf  # where the ego was (on its path) at the last plan
        self._plan_path: LanePath | None = None
        self._in_way: frozenset[str] = frozenset()

    def due(self, time_s: float, last_plan_s: float, path: LanePath, s_m: float, ego_xy: tuple[float, float],
            vehicles: Sequence[VehicleState], speed_mps: float = 0.0, yielding_to: frozenset[str] = frozenset(),
            leader_ids: frozenset[str] = frozenset(), accel_mps2: float = 0.0) -> ReplanReason | None:
        if path is not self._plan_path:  # a new plan was committed: distances count from where it started
            self._plan_path, self._plan_s_m = path, s_m
        if time_s - last_plan_s < self.step_s - 1e-9:
            return None
        busy = bool(yielding_to) or accel_mps2 <= -self.p.braking_mps2
        reason = self._reason(time_s, last_plan_s, path, s_m, ego_xy, vehicles, speed_mps, busy, leader_ids)
        if reason is not None:  # a plan that fails keeps the path: its reach counts from here all the same
            self._plan_s_m = s_m
        return reason

    def _reason(self, time_s: float, last_plan_s: float, path: LanePath, s_m: float, ego_xy: tuple[float, float],
                vehicles: Sequence[VehicleState], speed_mps: float, busy: bool,
                leader_ids: frozenset[str]) -> ReplanReason | None:
        in_way = self.in_way(path, s_m, ego_xy, vehicles, speed_mps)
        new, self._in_way = bool(in_way - self._in_way), in_way
        if new:
            return ReplanReason.NEW_CONFLICT
        since_s = time_s - last_plan_s
        if (busy or in_way - leader_ids) and since_s >= self.p.busy_interval_s - 1e-9:
            return ReplanReason.NOT_FREE
        if since_s >= self.p.interval_s - 1e-9:
            return ReplanReason.CLOCK
        # what is left of the plan's reach, and of the path itself (a lane-change target's path may end sooner)
        left_m = min(self.lookahead_m - (s_m - self._plan_s_m), path.length_m - s_m)
        need_m = max(speed_mps ** 2 / (2 * self.p.decel_mps2) + self.p.stop_margin_m, self.p.min_share * self.lookahead_m)
        return ReplanReason.SHORT_REACH if left_m < need_m else None

    def in_way(self, path: LanePath, s_m: float, ego_xy: tuple[float, float], vehicles: Sequence[VehicleState],
               speed_mps: float) -> frozenset[str]:
        """The ids of the vehicles in the way of the path ahead (``ChangeParams``)."""
        p = self.p
        look = max(p.look_min_m, speed_mps * p.look_time_s)
        ahead = path.piece(s_m, s_m + look)
        if len(ahead) < 2:
            return frozenset()
        cx, cy = ego_xy
        near = [v for v in vehicles if math.hypot(v.x_m - cx, v.y_m - cy) < p.radius_m + look]
        if not near:
            return frozenset()
        corridor = shapely.buffer(shapely.LineString(ahead), self.width_m / 2 + p.margin_m)
        shapely.prepare(corridor)
        return frozenset(v.id for v in near if shapely.intersects(corridor, _reach_box(v, p.predict_s)))
