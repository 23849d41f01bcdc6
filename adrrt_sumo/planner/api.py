"""One call to plan: ``plan(problem, planner="ad-rrt-star", ...)`` -> ``PlanResult``."""

from __future__ import annotations

import numpy as np

from adrrt_sumo.errors import InvalidRequest
from adrrt_sumo.planner.ad_rrt_star import ADRRTStar
from adrrt_sumo.planner.names import DRIVERS, PAPER_DRIVER, PLANNER_NAMES, split_driver
from adrrt_sumo.planner.params import params_from_table
from adrrt_sumo.planner.base import CoreParams, SamplingPlanner
from adrrt_sumo.planner.collision import CollisionChecker, PolygonCollisionChecker
from adrrt_sumo.planning_problem import PlanningProblem
from adrrt_sumo.planner.result import PlanResult, PlanStatus, Termination
from adrrt_sumo.planner.rrt_star import RRTStar
from adrrt_sumo.planner.warmup import warm_up
from adrrt_sumo.planner.smoothing import max_curvature, path_length, shortcut

__all__ = ["PLANNERS", "DRIVERS", "make_planner", "plan"]

PLANNERS: dict[str, type[SamplingPlanner]] = {"ad-rrt-star": ADRRTStar, "rrt-star": RRTStar}
assert tuple(PLANNERS) == PLANNER_NAMES, "planner/names.py lists the planners this registry holds"


def make_planner(name: str, core: CoreParams | None = None, *, variant: str | None = None,
                 params: dict | None = None) -> SamplingPlanner:
    """A planner by name: ``ad-rrt-star``, ``ad-rrt-star:paper`` or ``rrt-star``. For AD-RRT*,
    ``variant`` (``ours``, the default, or ``paper``) and ``params`` (field -> value, see
    ``planner/params.py``) set its parameters. Raises ``InvalidRequest`` for an unknown name, variant or
    parameter, or a variant given to RRT*."""
    planner, named = split_driver(name)
    if planner not in PLANNERS or (named is not None and planner != "ad-rrt-star"):
        raise InvalidRequest(f"unknown planner {name!r}; choose from {', '.join(PLANNERS)} or {PAPER_DRIVER}")
    if named is not None and variant is not None and named != variant:
        raise InvalidRequest(f"planner {name!r} and variant {variant!r} disagree")
    variant = variant or named
    warm_up()
    if planner == "rrt-star":
        if variant is not None or params:
            raise InvalidRequest("a variant and AD-RRT* parameters apply to ad-rrt-star only, not rrt-star")
        return RRTStar(core)
    return ADRRTStar(core, params_from_table(variant or "ours", dict(params or {}), ""))


def plan(
    problem: PlanningProblem,
    planner: str | SamplingPlanner = "ad-rrt-star",
    *,
    time_budget_s: float = 1.0,
    max_nodes: int = 200_000,
    seed: int = 0,
    smooth: bool = False,
    checker: CollisionChecker | None = None,
    termination: Termination | None = None,
) -> PlanResult:
    """Plan from ``problem.start`` to ``problem.goal``.

    Stops at ``time_budget_s`` or ``max_nodes`` (or ``termination``) and returns the best path so far.
    A start or goal that the checker rejects gives status ``INVALID_PROBLEM`` (a checker for live traffic
    may reject what the problem file allowed). With ``smooth``, ``extras`` holds the shortcut path
    (``smoothed_path``, ``smoothed_cost_m``) and ``max_curvature_per_m`` of both.

    Raises ``InvalidRequest`` for an unknown planner or a bad budget.
    """
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise InvalidRequest(f"seed must be an integer >= 0, got {seed!r}")
    warm_up()
    algo = make_planner(planner) if isinstance(planner, str) else planner
    term = termination or Termination(time_budget_s=time_budget_s, max_nodes=max_nodes)
    checker = checker or PolygonCollisionChecker.for_problem(problem)
    for what, p in (("start", problem.start), ("goal", problem.goal)):
        if not checker.state_valid(np.asarray(p, dtype=float)):
            return PlanResult(algo.name, PlanStatus.INVALID_PROBLEM, np.zeros((0, 2)), float("inf"), 0, 0, None,
                              0.0, (), seed, message=f"{what} {list(p)} is not a valid state for the checker")
    result = algo.solve(problem, checker, term, seed=seed)
    if smooth and result.solved:
        short = shortcut(result.path, checker)
        result.extras.update(smoothed_path=short.tolist(), smoothed_cost_m=path_length(short),
                             max_curvature_per_m=max_curvature(result.path),
                             smoothed_max_curvature_per_m=max_curvature(short))
    return result
