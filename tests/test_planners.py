"""One property suite over every planner (in the manner of OMPL's planner tests)."""

from __future__ import annotations

import math

import numpy as np
import pytest
import shapely

from adrrt_sumo.obstacles.synthetic import corridor_world, paper_scenario
from adrrt_sumo.planner.ad_rrt_star import ADRRTStar, SectorRegion
from adrrt_sumo.planner.api import PLANNERS, make_planner, plan
from adrrt_sumo.planner.collision import PolygonCollisionChecker
from adrrt_sumo.planner.oracle import optimal_path
from adrrt_sumo.planner.problem import PlanningProblem
from adrrt_sumo.planner.result import PlanStatus, Termination

DETERMINISTIC = Termination(time_budget_s=120.0, max_samples=20_000)
WORLDS = [("corridor50", lambda s: corridor_world(50, s)), ("corridor100", lambda s: corridor_world(100, s)),
          ("S1", lambda s: paper_scenario("S1", s)), ("S6", lambda s: paper_scenario("S6", s))]


def independent_path_check(problem: PlanningProblem, path: np.ndarray) -> bool:
    """Shapely, not our checker: the polyline stays in the space and touches no grown obstacle."""
    line = shapely.LineString(path)
    if not shapely.covers(problem.space, line):
        return False
    return not any(shapely.intersects(line, g) for g in problem.grown_obstacles)


@pytest.fixture(scope="module")
def runs():
    """Each planner on each world (two seeds), 20,000 samples each (a sample cap, not the clock, so the
    outcome does not depend on the machine's speed), with the oracle's optimum."""
    out = []
    for wname, make in WORLDS:
        for seed in (0, 1):
            problem = make(seed)
            checker = PolygonCollisionChecker.for_problem(problem)
            opt = optimal_path(problem, checker)
            for pname in PLANNERS:
                result = make_planner(pname).solve(problem, checker, DETERMINISTIC, seed=seed)
                out.append((wname, seed, pname, problem, opt, result))
    return out


def test_every_planner_solves_and_paths_are_independently_collision_free(runs):
    for wname, seed, pname, problem, opt, r in runs:
        assert r.status is PlanStatus.SOLVED, (wname, seed, pname)
        assert np.allclose(r.path[0], problem.start) and np.allclose(r.path[-1], problem.goal)
        assert independent_path_check(problem, r.path), (wname, seed, pname)
        length = float(np.hypot(*np.diff(r.path, axis=0).T).sum())
        assert r.cost_m == pytest.approx(length, rel=1e-9)


def test_cost_never_below_the_optimum(runs):
    for wname, seed, pname, problem, opt, r in runs:
        assert math.isfinite(opt.cost_m)
        assert r.cost_m >= opt.cost_m * (1 - 1e-9) - 1e-6, (wname, seed, pname, r.cost_m, opt.cost_m)
        assert opt.cost_m >= problem.straight_line_m - 1e-9


def test_best_cost_never_gets_worse_during_a_run(runs):
    for wname, seed, pname, problem, opt, r in runs:
        times = [t for t, _ in r.cost_trace]
        costs = [c for _, c in r.cost_trace]
        assert times == sorted(times) and len(costs) >= 1
        assert all(b < a for a, b in zip(costs, costs[1:])), (wname, pname, costs)
        assert costs[-1] == pytest.approx(r.cost_m)
        assert r.time_to_first_s == pytest.approx(times[0])
        assert r.cost_at(0.0) == math.inf or r.cost_at(0.0) >= r.cost_m


@pytest.mark.parametrize("pname", list(PLANNERS))
def test_same_seed_same_path(pname):
    problem = corridor_world(50, 3)
    checker = PolygonCollisionChecker.for_problem(problem)
    term = Termination(time_budget_s=30.0, max_samples=8000)
    a = make_planner(pname).solve(problem, checker, term, seed=5)
    b = make_planner(pname).solve(problem, checker, term, seed=5)
    c = make_planner(pname).solve(problem, checker, term, seed=6)
    assert a.solved and np.array_equal(a.path, b.path) and a.nodes == b.nodes
    assert not np.array_equal(a.path, c.path)


def test_ad_rrt_star_samples_lie_in_the_current_region():
    problem = corridor_world(100, 2)
    checker = PolygonCollisionChecker.for_problem(problem)
    planner = ADRRTStar(record_samples=True)
    planner.solve(problem, checker, Termination(time_budget_s=30.0, max_samples=6000), seed=2)
    sector_batches = [(pts, region) for pts, region in planner.recorded if isinstance(region, SectorRegion)]
    assert len(sector_batches) >= 3
    regions = {id(region) for _, region in sector_batches}
    assert len(regions) >= 2  # the region moved or widened during the search
    for pts, region in sector_batches:
        assert region.contains(pts).all()
    informed = [(pts, region) for pts, region in planner.recorded if not isinstance(region, SectorRegion)]
    assert informed, "refinement phase reached"


def test_node_cap_and_stop_at_first():
    problem = corridor_world(50, 0)
    checker = PolygonCollisionChecker.for_problem(problem)
    for pname in PLANNERS:
        capped = make_planner(pname).solve(problem, checker, Termination(time_budget_s=10.0, max_nodes=500), seed=1)
        assert capped.nodes <= 500
        first = make_planner(pname).solve(problem, checker, Termination(time_budget_s=10.0, stop_at_first=True),
                                         seed=1)
        assert first.solved and len(first.cost_trace) == 1


def test_unsolvable_problem_reports_no_solution():
    wall = [[(9, -1), (11, -1), (11, 11), (9, 11)]]
    problem = PlanningProblem.create((0, 0, 20, 10), (2, 5), (18, 5), wall)
    for pname in PLANNERS:
        r = plan(problem, pname, termination=Termination(time_budget_s=60.0, max_samples=3000))
        assert r.status is PlanStatus.NO_SOLUTION and r.path.shape == (0, 2) and r.cost_m == math.inf
    assert optimal_path(problem).cost_m == math.inf


def test_smoothing_shortens_and_stays_valid():
    problem = corridor_world(100, 1)
    r = plan(problem, "rrt-star", termination=DETERMINISTIC, smooth=True)
    assert r.solved
    short = np.asarray(r.extras["smoothed_path"])
    assert independent_path_check(problem, short)
    assert r.extras["smoothed_cost_m"] <= r.cost_m + 1e-6
    assert r.extras["smoothed_max_curvature_per_m"] <= r.extras["max_curvature_per_m"] + 1e-9


def test_checker_rejecting_the_start_gives_invalid_problem():
    problem = corridor_world(50, 0)
    blocker = shapely.Point(problem.start).buffer(0.5)
    checker = PolygonCollisionChecker(problem.bounds, list(problem.grown_obstacles) + [blocker])
    r = plan(problem, checker=checker, time_budget_s=0.1)
    assert r.status is PlanStatus.INVALID_PROBLEM and "start" in r.message
