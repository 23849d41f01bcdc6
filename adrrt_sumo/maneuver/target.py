"""Choosing what the ego aims for: the route's reference path (which already moves into the lanes the
turns need), or a pass in the adjacent lane around a slow or stopped leader when that lane has a safe
gap; else a goal short of the leader."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import shapely

from adrrt_sumo.maneuver.corridor import RouteCorridor
from adrrt_sumo.obstacles.obstacle_set import ObstacleSet, VehicleState
from adrrt_sumo.lane_path import LanePath, resample

__all__ = ["TargetParams", "Target", "slow_leader", "passing_path", "choose_target", "local_guide"]


@dataclass(frozen=True)
class TargetParams:
    """How the target is chosen (metres, m/s).

    A vehicle is a slow leader when its centre lies within ``leader_range_m`` ahead on the reference
    and ``leader_lateral_m`` of it, slower than ``slow_speed_fraction`` of the lane's limit (and at least
    ``slow_speed_floor_mps``). A pass shifts the reference one lane width sideways over
    ``pass_half_span_m`` either side of the leader with ramps of ``pass_ramp_m``, starting from the
    reference ``pass_lead_in_m`` before the leader; its lane is safe when no other vehicle's centre is
    within ``pass_clearance_m`` of it; a pass that cannot move back before the route's end stays in that
    lane to the end (a vehicle arrives in any lane of its last edge, as in SUMO). Without a pass the
    goal stays ``stop_short_m`` behind the leader.
    """

    leader_range_m: float = 60.0
    leader_lateral_m: float = 1.6
    slow_speed_fraction: float = 0.4
    slow_speed_floor_mps: float = 2.0
    pass_half_span_m: float = 12.0
    pass_ramp_m: float = 15.0
    pass_lead_in_m: float = 27.0
    pass_run_out_m: float = 5.0
    pass_clearance_m: float = 2.5
    stop_short_m: float = 4.0
    min_guide_m: float = 3.0


@dataclass(frozen=True, eq=False)
class Target:
    """``path``: what to follow (the reference itself, or a passing path). ``goal_s_m``: where the goal
    lies on the reference (None for a pass, whose goal is ``lookahead`` along the passing path)."""

    path: LanePath
    goal_s_m: float | None
    passing: bool


def slow_leader(corridor: RouteCorridor, vehicles, s_start: float,
                params: TargetParams = TargetParams()) -> tuple[float, VehicleState] | None:
    """(arc length on the reference, vehicle) of the nearest slow or stopped vehicle (not a pedestrian) on
    the reference within ``leader_range_m`` ahead of ``s_start``, or None."""
    ref = corridor.reference
    best = None
    mx, my = ref.position_at(s_start + params.leader_range_m / 2)
    # a leader's centre lies within leader_lateral_m of the reference at most half the range from its middle
    near_m = params.leader_range_m / 2 + params.leader_lateral_m + 1e-6
    for v in vehicles:
        if v.pedestrian or math.hypot(v.x_m - mx, v.y_m - my) > near_m:  # a pedestrian is waited for, never passed
            continue
        s, d = ref.local_coordinates(v.x_m, v.y_m, s_hint=s_start + params.leader_range_m / 2,
                                     window_m=params.leader_range_m / 2 + 20.0)
        if s <= s_start or s - s_start > params.leader_range_m or abs(d) > params.leader_lateral_m:
            continue
        if v.speed_mps < max(params.slow_speed_floor_mps, params.slow_speed_fraction * corridor.speed_limit_at(s)):
            if best is None or s < best[0]:
                best = (s, v)
    return best


def passing_path(corridor: RouteCorridor, obstacles: ObstacleSet, s_b: float, blocker: VehicleState,
                 s_start: float, params: TargetParams = TargetParams()) -> LanePath | None:
    """A path in the adjacent lane (left first) past the blocker at ``s_b`` when that lane exists, is
    drivable and has a safe gap; else None."""
    ref = corridor.reference
    edge, idx = corridor.lane_at(s_b)
    width = corridor.lane_width_at(s_b)
    for side in (1, -1):
        if not corridor.has_lane(edge, idx + side):
            continue
        s_to = s_b + params.pass_half_span_m
        to_end = s_to + params.pass_ramp_m + params.pass_run_out_m >= ref.length_m
        if to_end:  # no room to move back before the destination: stay in that lane (any lane arrives)
            s_to = ref.length_m + params.pass_ramp_m
        pts = ref.offset(s_b - params.pass_half_span_m, s_to, side * width, params.pass_ramp_m)
        if len(pts) < 2 or not all(obstacles.drivable.contains(x, y) for x, y in pts[::4]):
            continue
        lane_line = shapely.LineString(pts)
        if any(v.id != blocker.id and lane_line.distance(shapely.Point(v.x_m, v.y_m)) < params.pass_clearance_m
               for v in obstacles.vehicles):
            continue
        lead_in = s_b - params.pass_lead_in_m
        before = ref.piece(max(0.0, s_start), lead_in) if lead_in > s_start else np.zeros((0, 2))
        if to_end:
            return LanePath.from_points(resample(np.vstack([before, pts]), 1.0))
        after_s, _ = ref.local_coordinates(*pts[-1])
        after = ref.piece(after_s, min(after_s + params.pass_run_out_m, ref.length_m))
        return LanePath.from_points(resample(np.vstack([before, pts, after]), 1.0))
    return None


def choose_target(corridor: RouteCorridor, obstacles: ObstacleSet, s_start: float, lookahead_m: float,
                  ego_length_m: float, params: TargetParams = TargetParams()) -> Target:
    """The reference up to ``lookahead_m`` ahead of ``s_start``; around a slow leader, a pass when one
    is safe, else the reference up to ``stop_short_m`` behind the leader."""
    ref = corridor.reference
    goal_s = min(s_start + lookahead_m, ref.length_m)
    blocker = slow_leader(corridor, obstacles.vehicles, s_start, params)
    if blocker is None and goal_s >= ref.length_m:
        # the destination is within reach: a vehicle standing on its last metres, even beside the ego, is
        # passed into another lane of the last edge (one arrives in any lane)
        near_end = ref.length_m - 2 * ego_length_m - params.stop_short_m
        if near_end < s_start:
            blocker = slow_leader(corridor, obstacles.vehicles, near_end, params)
    if blocker is not None:
        s_b, v_b = blocker
        passing = passing_path(corridor, obstacles, s_b, v_b, s_start, params)
        if passing is not None:
            return Target(passing, None, True)
        goal_s = min(goal_s, s_b - v_b.length_m / 2 - ego_length_m / 2 - params.stop_short_m)
    return Target(ref, goal_s, False)


def local_guide(target: Target, corridor: RouteCorridor, s_start: float, start_xy, lookahead_m: float,
                params: TargetParams = TargetParams()) -> np.ndarray | None:
    """The stretch of the target the local plan follows, from the start to its goal (last point);
    None when the goal lies less than ``min_guide_m`` ahead."""
    if not target.passing:
        if target.goal_s_m - s_start < params.min_guide_m:
            return None
        return corridor.reference.piece(s_start, target.goal_s_m)
    ts, _ = target.path.local_coordinates(*start_xy)
    return target.path.piece(ts, min(ts + lookahead_m + 10, target.path.length_m))
