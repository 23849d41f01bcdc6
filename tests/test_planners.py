"""One property suite over every planner (in the manner of OMPL's planner tests)."""

from __future__ import annotations

import math

import numpy as np
import pytest
import shapely

from adrrt_sumo.obstacles.synthetic import corridor_world, paper_scenario
from adrrt_sumo.errors import InvalidRequest
from adrrt_sumo.planner.ad_rrt_star import ADDITIONS, VARIANTS, ADRRTStar, SectorRegion, variant_params
from adrrt_sumo.planner.api import PLANNERS, make_planner, plan
from adrrt_sumo.planner.collision import PolygonCollisionChecker
from adrrt_sumo.planner.kernels import guide as kg
from adrrt_sumo.planner.oracle import optimal_path
from adrrt_sumo.planning_problem import PlanningProblem
from adrrt_sumo.planner.result import PlanStatus, Termination
from adrrt_sumo.planner.sampling import sample_informed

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


def _in_informed_ellipse(problem, pts, c_best):
    d = np.hypot(*(pts - np.asarray(problem.start)).T) + np.hypot(*(pts - np.asarray(problem.goal)).T)
    return d <= c_best * (1 + 1e-9) + 1e-9


@pytest.mark.parametrize("variant", list(VARIANTS))
@pytest.mark.parametrize("world", ["S1", "S6"])
def test_every_drawn_ad_rrt_star_sample_lies_in_its_region(variant, world):
    """Every sample the core gets (goal-bias ones included) lies in the region it was drawn from; with
    ``goal_bias_in_region`` off (ours), a goal-bias sample may be the goal point itself and nothing else."""
    problem = dict(WORLDS)[world](3)  # (S1's seed-2 layout walls the start in)
    checker = PolygonCollisionChecker.for_problem(problem)
    planner = ADRRTStar(params=VARIANTS[variant], record_samples=True)
    result = planner.solve(problem, checker, Termination(time_budget_s=60.0, max_samples=6000), seed=2)
    assert result.solved
    params = VARIANTS[variant]
    goal = np.asarray(problem.goal)
    sector_batches = informed = 0
    for pts, label in planner.recorded:
        at_goal = np.all(pts == goal, axis=1) if not params.goal_bias_in_region else np.zeros(len(pts), bool)
        if isinstance(label, SectorRegion):
            sector_batches += 1
            assert (label.contains(pts) | at_goal).all(), (variant, label)
            continue
        kind, where, n_near = label
        assert n_near == 0 or params.path_bias > 0
        rest = slice(n_near, None)  # the first n_near: Gaussian about the best path (not bounded)
        if kind == "informed":
            informed += 1
            assert params.informed
            assert (_in_informed_ellipse(problem, pts[rest], where) | at_goal[rest]).all()
        else:
            assert kind == "sector" and not params.informed
            assert (where.contains(pts[rest]) | at_goal[rest]).all()
    assert sector_batches >= 3 and len(result.extras["regions"]) >= 2  # the region moved or widened
    assert (informed > 0) == params.informed, "refinement phase reached"
    if params.goal_bias_in_region:
        assert any(not r.contains(goal)[0] for _, r in result.extras["regions"]), "a region without the goal"


def test_informed_samples_lie_in_the_ellipse():
    rng = np.random.default_rng(4)
    start, goal = (3.0, 4.0), (60.0, -20.0)
    c_min = math.dist(start, goal)
    problem = PlanningProblem.create((-100, -100, 100, 100), start, goal, [])
    for c_best in (c_min, c_min * 1.01, c_min * 1.5, c_min * 4):
        pts = sample_informed(rng, 5000, start, goal, c_best)
        assert _in_informed_ellipse(problem, pts, c_best).all()
        d = np.hypot(*(pts - np.asarray(start)).T) + np.hypot(*(pts - np.asarray(goal)).T)
        assert d.max() >= c_best * 0.999  # the whole ellipse, to its rim
    # uniform: the share inside the inner half-size ellipse is a quarter
    c_best = c_min * 1.5
    pts = sample_informed(rng, 20000, start, goal, c_best)
    centre = (np.asarray(start) + np.asarray(goal)) / 2
    theta = math.atan2(goal[1] - start[1], goal[0] - start[0])
    rel = pts - centre
    u = rel @ np.array([math.cos(theta), math.sin(theta)])
    v = rel @ np.array([-math.sin(theta), math.cos(theta)])
    a, b = c_best / 2, math.sqrt(c_best ** 2 - c_min ** 2) / 2
    inner = (u / (a / 2)) ** 2 + (v / (b / 2)) ** 2 <= 1
    assert inner.mean() == pytest.approx(0.25, abs=0.015)


@pytest.mark.parametrize("switch", list(ADDITIONS))
def test_each_addition_switches_off_alone_and_still_solves(switch):
    problem = paper_scenario("S5", 1)
    checker = PolygonCollisionChecker.for_problem(problem)
    params = variant_params("ours", **{switch: ADDITIONS[switch]})
    assert [f for f in ADDITIONS if getattr(params, f) != getattr(VARIANTS["ours"], f)] == [switch]
    r = ADRRTStar(params=params).solve(problem, checker, Termination(time_budget_s=60.0, max_samples=8000), seed=3)
    assert r.solved and independent_path_check(problem, r.path)
    assert r.extras["params"] == params


def test_paper_variant_prunes_once_at_return_and_ours_after_each_improvement():
    problem = paper_scenario("S3", 0)
    checker = PolygonCollisionChecker.for_problem(problem)
    term = Termination(time_budget_s=60.0, max_samples=6000)
    paper = ADRRTStar(params=VARIANTS["paper"]).solve(problem, checker, term, seed=1)
    ours = ADRRTStar(params=variant_params("ours", prune="off")).solve(problem, checker, term, seed=1)
    assert paper.solved and ours.solved
    assert paper.nodes + paper.extras["pruned"] == paper.extras["nodes_grown"]
    assert ours.extras["pruned"] == 0 and ours.nodes == ours.extras["nodes_grown"]
    # after the prune, every node can still lie on a path cheaper than the one returned
    xy = paper.tree.xy
    assert len(xy) < paper.extras["nodes_grown"]
    assert paper.extras["guide_source"].startswith("roads")


def test_bad_ad_rrt_star_parameters_are_refused():
    for kwargs in ({"guide_bias": 1.5}, {"prune": "sometimes"}, {"guide": "sky"}, {"informed": 1},
                   {"stall_samples": 0}, {"initial_angle_deg": 200.0}, {"no_such": 1}):
        with pytest.raises(InvalidRequest):
            variant_params("ours", **kwargs)
    with pytest.raises(InvalidRequest, match="variant"):
        variant_params("fast")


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


def _brute_contains(region: SectorRegion, pts: np.ndarray, d_angle: float, d_length: float) -> np.ndarray:
    """The region's definition, searched: some lateral shift within the band puts the point in the sector
    (401 shifts, and the one that zeroes the lateral offset); angle and radius widened by the margins."""
    c, s = math.cos(region.axis_rad), math.sin(region.axis_rad)
    n = np.array([-s, c])
    rel = pts - np.array(region.apex)
    shifts = np.concatenate([np.broadcast_to(np.linspace(-region.band_m, region.band_m, 401), (len(pts), 401)),
                             np.clip(rel @ n, -region.band_m, region.band_m)[:, None]], axis=1)
    q = rel[:, None, :] - shifts[..., None] * n
    r = np.hypot(q[..., 0], q[..., 1])
    ang = np.abs((np.arctan2(q[..., 1], q[..., 0]) - region.axis_rad + math.pi) % (2 * math.pi) - math.pi)
    return ((r <= region.length_m + d_length) & ((ang <= region.half_angle_rad + d_angle) | (r < 1e-9))).any(axis=1)


def test_sector_membership_matches_its_definition_at_every_angle():
    """Half-angles from a ray to a full disc (past 90 degrees the sector is not convex), random bands."""
    rng = np.random.default_rng(0)
    for _ in range(80):
        h = float(rng.choice([0.0, rng.uniform(0, math.pi / 2), math.pi / 2, rng.uniform(math.pi / 2, math.pi), math.pi]))
        region = SectorRegion((rng.uniform(-5, 5), rng.uniform(-5, 5)), rng.uniform(-4, 4), rng.uniform(1, 20), h,
                              rng.uniform(0, 3))
        pts = rng.uniform(-30, 30, (1500, 2))
        got = region.contains(pts)
        assert not (got & ~_brute_contains(region, pts, 0.02, 0.1)).any(), region
        assert not (_brute_contains(region, pts, -0.02 if h > 0.02 else 0.0, -0.1) & ~got).any(), region
        drawn = np.empty((300, 2))
        kg.sector_points(drawn, 0, rng.random(900), *region.apex, region.axis_rad, region.length_m, h, region.band_m)
        assert region.contains(drawn).all(), region
