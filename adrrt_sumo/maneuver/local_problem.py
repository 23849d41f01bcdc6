"""The local planning problem of one replan: from the ego (at the stitch point) to the end of the
guide, inside the drivable area around it, around the other vehicles' predicted footprints."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import shapely

from adrrt_sumo.errors import AdrrtError, InvalidProblem
from adrrt_sumo.geometry import in_frame
from adrrt_sumo.network.lane_graph import LaneGraph
from adrrt_sumo.obstacles.obstacle_set import ObstacleSet
from adrrt_sumo.planning_problem import PlanningProblem

__all__ = ["LocalProblemParams", "NoLocalProblem", "build_local_problem"]


@dataclass(frozen=True)
class LocalProblemParams:
    """Units: m, s, m/s^2.

    The problem's box is the guide and the start grown by ``margin_m``; vehicles whose centre lies
    within ``vehicle_margin_m`` more are obstacles, each the region it may cover within
    ``prediction_horizon_s`` (at up to ``predicted_accel_mps2``), grown by the ego's length; a follower
    (more than one ego length behind, within ``follower_lateral_m`` of the start's line) is left out,
    it brakes for us. The ego is a disc of half its width plus ``clearance_m``. The goal region is
    ``goal_tolerance_m``; when start or goal is not free, the goal is pulled back along the guide in
    steps of ``goal_backoff_points`` points. The drivable outline is simplified by ``simplify_m``.
    """

    prediction_horizon_s: float = 1.0
    margin_m: float = 12.0
    vehicle_margin_m: float = 10.0
    follower_lateral_m: float = 2.0
    predicted_accel_mps2: float = 1.5
    clearance_m: float = 0.4
    goal_tolerance_m: float = 1.5
    goal_backoff_points: int = 3
    simplify_m: float = 0.05


class NoLocalProblem(AdrrtError):
    """No problem could be built; ``reason`` is ``"no_free_region"`` (no drivable region holds the
    start) or ``"blocked_ends"`` (no free start and goal, a vehicle right there)."""

    def __init__(self, reason: str) -> None:
        super().__init__(f"no local problem: {reason}")
        self.reason = reason


def build_local_problem(start_pose: tuple[float, float, float], guide: np.ndarray, obstacles: ObstacleSet,
                        lane_graph: LaneGraph, ego_length_m: float, ego_width_m: float,
                        params: LocalProblemParams = LocalProblemParams(),
                        min_turn_radius_m: float | None = None,
                        route_s_m: tuple[float, float] | None = None) -> PlanningProblem:
    """The problem from ``start_pose`` (x, y, heading rad) to ``guide[-1]`` along ``guide``; with
    ``min_turn_radius_m``, paths must be curves of that radius or wider that leave at the start's
    heading and arrive along the guide's last segment; with ``route_s_m`` (from, to), the drivable area
    is the route's over that stretch only. Raises ``NoLocalProblem``."""
    sx, sy, sh = start_pose
    span = np.vstack([guide, [[sx, sy]]])
    xmin, ymin = span.min(axis=0) - params.margin_m
    xmax, ymax = span.max(axis=0) + params.margin_m
    area = obstacles.drivable.around(xmin, ymin, xmax, ymax, route_s_m)
    radius = ego_width_m / 2 + params.clearance_m
    region = max(getattr(area, "geoms", [area]), key=lambda g: g.area if g.contains(shapely.Point(sx, sy)) else -1.0)
    if region.is_empty or not isinstance(region, shapely.Polygon):
        raise NoLocalProblem("no_free_region")
    outline = shapely.simplify(shapely.Polygon(region.exterior), params.simplify_m)
    drivable = list(outline.exterior.coords)[:-1]
    vm = params.vehicle_margin_m
    horizon, grow, accel = params.prediction_horizon_s, ego_length_m, params.predicted_accel_mps2
    polygons = []
    for v in obstacles.vehicles:
        if not (xmin - vm <= v.x_m <= xmax + vm and ymin - vm <= v.y_m <= ymax + vm):
            continue
        rel, left = in_frame(v.x_m, v.y_m, sx, sy, sh)
        if rel < -ego_length_m and abs(left) < params.follower_lateral_m:
            continue
        # grown by the radius with mitred corners (at most twice the radius), a vehicle that stays this
        # far from the drivable outline never touches the space the ego may use: it changes no answer
        reach = v.predicted_reach_m(horizon, lane_graph, grow_length_m=grow, accel_mps2=accel) + 2 * radius
        if outline.distance(shapely.Point(v.x_m, v.y_m)) > reach + 1e-6:
            continue
        poly = v.predicted(horizon, lane_graph, grow_length_m=grow, accel_mps2=accel)
        polygons.append(shapely.get_coordinates(poly.exterior)[:-1])
    for hole in region.interiors:
        polygons.append(shapely.get_coordinates(hole)[:-1])
    bounds = (xmin, ymin, xmax, ymax)

    try:
        problem = PlanningProblem.create(bounds, (sx, sy), tuple(guide[-1]), polygons, robot_radius_m=radius,
                                         goal_tolerance_m=params.goal_tolerance_m, guide=[tuple(p) for p in guide],
                                         drivable=drivable, check_ends=False, min_turn_radius_m=min_turn_radius_m,
                                         start_heading_rad=sh if min_turn_radius_m else None,
                                         goal_heading_rad=_heading(guide, len(guide) - 1) if min_turn_radius_m
                                         else None)
    except InvalidProblem:
        raise NoLocalProblem("blocked_ends") from None
    if not problem.point_free(problem.start):
        raise NoLocalProblem("blocked_ends")
    if problem.point_free(problem.goal):
        return problem
    # the goal is taken: pull it back along the guide
    for back in range(len(guide) - 2, 0, -params.goal_backoff_points):
        if problem.point_free(tuple(guide[back])):
            return problem.with_goal(tuple(guide[back]), [tuple(p) for p in guide[:back + 1]],
                                     goal_heading_rad=_heading(guide, back) if min_turn_radius_m else None)
    raise NoLocalProblem("blocked_ends")


def _heading(guide: np.ndarray, i: int) -> float:
    """The guide's heading (rad) arriving at point ``i`` (leaving it, for the first point)."""
    a, b = (guide[i - 1], guide[i]) if i > 0 else (guide[0], guide[1])
    return math.atan2(b[1] - a[1], b[0] - a[0])
