"""One replan of the ego's committed path: target (``maneuver.target``) -> local problem
(``maneuver.local_problem``) -> plan (``planner.api``) -> smooth (``trajectory.smooth``) -> stitch
(``trajectory.stitch``), and the checks that keep the old path instead (``PlanRejection``).

``Replanner.replan`` takes the ego's state and the step's obstacles as arguments and returns a
``Replan`` value (the new path, or why there is none, and what the planner spent); it records nothing
and talks to no simulator.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from enum import Enum

from adrrt_sumo.lane_path import LanePath
from adrrt_sumo.maneuver.corridor import RouteCorridor
from adrrt_sumo.maneuver.local_problem import LocalProblemParams, NoLocalProblem, build_local_problem
from adrrt_sumo.maneuver.target import choose_target, local_guide
from adrrt_sumo.network.lane_graph import LaneGraph
from adrrt_sumo.obstacles.obstacle_set import ObstacleSet
from adrrt_sumo.planner.api import plan
from adrrt_sumo.planner.base import SamplingPlanner
from adrrt_sumo.planner.collision import PolygonCollisionChecker
from adrrt_sumo.planner.result import Termination
from adrrt_sumo.trajectory.smooth import shorten_curves, smooth_polyline
from adrrt_sumo.trajectory.speed import LongitudinalController
from adrrt_sumo.trajectory.stitch import stitch
from adrrt_sumo.trajectory.track import PathTracker

__all__ = ["PlanRejection", "Replan", "ReplanParams", "VehicleLimits", "Replanner"]

PLAN_RADIUS_LANE_SHARE = 0.8  # a plan may turn this much tighter than the guide's sharpest curve
TOO_SHARP_TOLERANCE = 1.02  # a plan's curvature may exceed 1 / min_turn_radius_m by this factor (sampling)


class PlanRejection(Enum):
    """Why a replan keeps the previous path (the value names the summary's ``replans_<value>`` counter)."""

    NO_FREE_REGION = "no_free_region"  # no drivable region around the ego holds it
    BLOCKED_ENDS = "blocked_ends"  # no free start and goal (a vehicle right there)
    NO_SOLUTION = "no_solution"  # the planner found no path within its budget
    TOO_SHARP = "too_sharp"  # the smoothed plan bends tighter than the ego's minimum turning radius
    TOO_LATE = "too_late"  # the plan curves too soon for the ego to slow down comfortably (the old does not)


@dataclass(frozen=True)
class VehicleLimits:
    """The ego's size and limits (m, m/s, m/s^2)."""

    length_m: float
    width_m: float
    max_speed_mps: float
    max_accel_mps2: float
    comfort_decel_mps2: float
    max_lat_accel_mps2: float
    min_turn_radius_m: float


@dataclass(frozen=True)
class ReplanParams:
    """A replan starts ``stitch_time_s`` of driving ahead (at least ``stitch_min_m``), found on the
    reference within ``stitch_search_m``; it aims ``lookahead_m`` ahead. Plans get ``cell_m`` checker
    cells and the ``termination`` caps; their turning radius allows for the speed ``plan_speed_margin_s``
    of full acceleration from now; their drivable area is the route's from ``drivable_behind_m`` behind the
    start to ``drivable_ahead_m`` past the lookahead."""

    lookahead_m: float
    termination: Termination
    problem: LocalProblemParams = LocalProblemParams()
    stitch_time_s: float = 0.3
    stitch_min_m: float = 0.5
    stitch_search_m: float = 40.0
    cell_m: float = 2.0
    plan_speed_margin_s: float = 1.0
    drivable_behind_m: float = 20.0
    drivable_ahead_m: float = 30.0


@dataclass(frozen=True)
class Replan:
    """The outcome: ``path`` to commit (None: keep the old one, ``rejected`` says why, or the goal is right
    ahead when both are None); what the planner spent when it ran."""

    path: LanePath | None = None
    rejected: PlanRejection | None = None
    planned: bool = False
    planning_time_s: float = 0.0
    nodes: int = 0
    time_capped: bool = False
    cost_m: float | None = None


class Replanner:
    """Plans the ego's path along ``corridor`` with ``planner``; ``speed`` judges the braking a path needs."""

    def __init__(self, planner: SamplingPlanner, corridor: RouteCorridor, lane_graph: LaneGraph,
                 limits: VehicleLimits, speed: LongitudinalController, params: ReplanParams) -> None:
        self.planner, self.corridor, self.lg = planner, corridor, lane_graph
        self.limits, self.speed, self.p = limits, speed, params
        self.ref = corridor.reference

    def replan(self, ego: PathTracker, obstacles: ObstacleSet, s_route_m: float, seed: int) -> Replan:
        p, e = self.p, self.limits
        s_stitch = ego.s_m + max(ego.speed_mps * p.stitch_time_s, p.stitch_min_m)
        start = ego.path.pose_at(s_stitch)
        s_start, _ = self.ref.local_coordinates(start[0], start[1], s_hint=s_route_m, window_m=p.stitch_search_m)
        target = choose_target(self.corridor, obstacles, s_start, p.lookahead_m, e.length_m)
        guide = local_guide(target, self.corridor, s_start, start[:2], p.lookahead_m)
        if guide is None:
            return Replan()  # the goal is right ahead: keep the path
        try:
            problem = build_local_problem(start, guide, obstacles, self.lg, e.length_m, e.width_m, p.problem,
                                          min_turn_radius_m=self._plan_radius(ego, s_start),
                                          route_s_m=(s_start - p.drivable_behind_m,
                                                     s_start + p.lookahead_m + p.drivable_ahead_m))
        except NoLocalProblem as exc:
            return Replan(rejected=PlanRejection(exc.reason))
        checker = PolygonCollisionChecker(problem.bounds, problem.grown_obstacles, problem.space, cell_m=p.cell_m)
        t0 = time.perf_counter()
        result = plan(problem, self.planner, checker=checker, seed=seed, termination=p.termination)
        spent = dict(planned=True, planning_time_s=time.perf_counter() - t0, nodes=result.nodes,
                     time_capped=result.stopped_by == "time")
        if not result.solved:
            return Replan(rejected=PlanRejection.NO_SOLUTION, **spent)
        spent["cost_m"] = result.cost_m
        # a curvature-bounded plan is driven as planned (a shortcut would cut its curves)
        if problem.kinematic:
            smooth = shorten_curves(result.extras["poses"], checker, problem.min_turn_radius_m,
                                    result.extras["chord_step_m"], relaxed_radius_m=self.comfortable_radius(ego))
        else:
            smooth = smooth_polyline(result.path, checker, step_m=1.0)
        bend = LanePath.from_points(smooth).curvature_per_m.max() if len(smooth) > 2 else 0.0
        if bend > TOO_SHARP_TOLERANCE / e.min_turn_radius_m:  # sharper than the ego can turn: keep the old path
            return Replan(rejected=PlanRejection.TOO_SHARP, **spent)
        new = stitch(ego.path, ego.s_m, s_stitch, smooth, problem.goal, target.path, self.ref)
        if self._needs_hard_braking(new, ego):  # a curve too close to slow down for: keep the old path
            return Replan(rejected=PlanRejection.TOO_LATE, **spent)
        return Replan(path=new, **spent)

    def comfortable_radius(self, ego: PathTracker) -> float:
        """The turning radius (m) at which the ego keeps its lateral acceleration bound at the speed it
        may reach within ``plan_speed_margin_s`` (the plan starts ahead, and a replan can come late),
        never below ``min_turn_radius_m``."""
        e = self.limits
        v = min(ego.speed_mps + e.max_accel_mps2 * self.p.plan_speed_margin_s, e.max_speed_mps)
        return max(e.min_turn_radius_m, v ** 2 / e.max_lat_accel_mps2)

    def _plan_radius(self, ego: PathTracker, s_start_m: float) -> float:
        """The turning radius (m) a plan may use: the comfortable one, but no wider than the route's own
        sharpest curve over the plan's stretch (the ego slows for that), and never below
        ``min_turn_radius_m``. Its curves widen again where they can (``shorten_curves``)."""
        k_route = self.ref.max_curvature_between(s_start_m, s_start_m + self.p.lookahead_m + 10.0)
        lane = 1.0 / k_route if k_route > 1e-9 else math.inf
        return max(self.limits.min_turn_radius_m, min(self.comfortable_radius(ego), PLAN_RADIUS_LANE_SHARE * lane))

    def _needs_hard_braking(self, path: LanePath, ego: PathTracker) -> bool:
        """Whether ``path`` would make the ego brake harder than ``comfort_decel_mps2`` for a curve, when its
        committed path does not."""
        comfort = self.limits.comfort_decel_mps2
        s_new, _ = path.local_coordinates(ego.x_m, ego.y_m, s_hint=0.0, window_m=20.0)
        if self.speed.curve_decel(path, s_new, ego.speed_mps) >= -comfort:
            return False
        return self.speed.curve_decel(ego.path, ego.s_m, ego.speed_mps) >= -comfort
