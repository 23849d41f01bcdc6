"""Curvature-bounded planning: the Dubins kernel against its definition, and every planner on problems
with a turning radius (paths leave at the start's heading, arrive at the goal's, never turn tighter than
the radius, and pass an independent collision check)."""

from __future__ import annotations

import json
import math
import subprocess
import sys

import numpy as np
import pytest
import shapely

from adrrt_sumo.errors import InvalidProblem
from adrrt_sumo.planner.api import PLANNERS, make_planner
from adrrt_sumo.planner.collision import PolygonCollisionChecker
from adrrt_sumo.planner.kernels import dubins as kd
from adrrt_sumo.obstacles.synthetic import lane_change_problem
from adrrt_sumo.planning_problem import PlanningProblem, problem_from_dict, problem_to_dict, save_problem
from adrrt_sumo.planner.result import PlanStatus, Termination

CAPPED = Termination(time_budget_s=60.0, max_samples=3000)


def test_dubins_curves_end_at_the_target_pose_and_are_never_beaten_by_a_feasible_word():
    rng = np.random.default_rng(7)
    for _ in range(3000):
        x0, y0, x1, y1 = rng.uniform(-20, 20, 4)
        h0, h1 = rng.uniform(-4, 4, 2)
        rho = rng.uniform(0.5, 8)
        length, w, t, p, q = kd.shortest(x0, y0, h0, x1, y1, h1, rho)
        x, y, h = kd.pose_on(x0, y0, h0, rho, w, t, p, q, length)
        assert math.hypot(x - x1, y - y1) < 1e-6
        assert abs((h - h1 + math.pi) % (2 * math.pi) - math.pi) < 1e-6
        assert length >= math.hypot(x1 - x0, y1 - y0) - 1e-9
        # any word with any piece lengths is a feasible curve between its ends: the shortest is no longer
        word = int(rng.integers(6))
        t, p, q = rng.uniform(0, 2 * math.pi, 3)
        if kd.WORDS[word, 1] == 0:
            p = rng.uniform(0, 10)
        total = (t + p + q) * rho
        xe, ye, he = kd.pose_on(x0, y0, h0, rho, word, t, p, q, total)
        assert kd.shortest(x0, y0, h0, xe, ye, he, rho)[0] <= total + 1e-7


def test_a_straight_line_is_not_read_as_a_loop():
    # headings a rounding error apart: LSL's first arc must be 0, not 2 pi
    length, *_ = kd.shortest(271.8469790261283, 396.78698571774385, 0.00040028985251553165,
                             306.8469790261283, 396.8, 0.0, 70.0)
    assert length == pytest.approx(35.0, abs=1e-3)
    assert kd.shortest(0.0, 0.0, 0.0, 0.0, 0.0, math.pi, 1.0)[0] == pytest.approx(7 * math.pi / 3)
    assert kd.shortest(3.0, 4.0, 1.2, 3.0, 4.0, 1.2, 5.0)[0] == 0.0  # the same pose: no curve, not a circle




def turn_problem(seed: int) -> PlanningProblem:
    """A 90-degree left turn through an L-shaped street 8 m wide, radius 6 m."""
    street = shapely.union(shapely.box(-5.0, -4.0, 24.0, 4.0), shapely.box(16.0, -4.0, 24.0, 40.0))
    return PlanningProblem.create((-5.0, -4.0, 24.0, 40.0), (0.0, 0.0), (20.0, 35.0), [], robot_radius_m=1.0,
                                  guide=[(0.0, 0.0), (20.0, 0.0), (20.0, 35.0)],
                                  drivable=list(street.exterior.coords)[:-1], min_turn_radius_m=6.0,
                                  start_heading_rad=0.0, goal_heading_rad=math.pi / 2)


def turn_within_radius(path: np.ndarray, radius_m: float, chord_step_m: float) -> bool:
    """Whether a polyline is the chords of a curve that never turns tighter than ``radius_m``: arcs are
    cut into chords of at most ``chord_step_m`` (only straight pieces are longer), and the turn at a vertex
    is the half-angles of the two arcs meeting there, asin(chord / 2 radius) each (0 for a straight)."""
    seg = np.diff(path, axis=0)
    chord = np.minimum(np.hypot(seg[:, 0], seg[:, 1]), chord_step_m)
    half = np.arcsin(np.minimum(chord / (2 * radius_m), 1.0))
    turn = np.abs((np.diff(np.arctan2(seg[:, 1], seg[:, 0])) + math.pi) % (2 * math.pi) - math.pi)
    return bool((turn <= (half[:-1] + half[1:]) * (1 + 1e-6) + 1e-9).all())


def test_the_turn_check_rejects_a_kink_and_accepts_an_arc():
    arc = np.array([[5 * math.sin(a), 5 - 5 * math.cos(a)] for a in np.linspace(0, math.pi / 2, 40)])
    step = float(np.hypot(*(arc[1] - arc[0])))
    assert turn_within_radius(arc, 5.0, step) and not turn_within_radius(arc, 5.5, step)
    kink = np.array([[0.0, 0.0], [20.0, 0.0], [20.0, 20.0]])
    assert not turn_within_radius(kink, 5.0, 1.4)


@pytest.fixture(scope="module")
def runs():
    out = []
    for make in (lane_change_problem, turn_problem):
        for seed in (0, 1, 2):
            problem = make(seed)
            checker = PolygonCollisionChecker.for_problem(problem)
            for name in PLANNERS:
                out.append((make.__name__, seed, name, problem, make_planner(name).solve(problem, checker, CAPPED,
                                                                                      seed=seed)))
    return out


def test_every_planner_drives_curves_the_ego_can_turn(runs):
    for world, seed, name, problem, r in runs:
        where = (world, seed, name)
        assert r.status is PlanStatus.SOLVED, where
        path = r.path
        assert np.allclose(path[0], problem.start) and np.allclose(path[-1], problem.goal, atol=1e-6), where
        first = math.atan2(*(path[1] - path[0])[::-1])
        last = math.atan2(*(path[-1] - path[-2])[::-1])
        # chords of an arc: the first chord is half the chord step's angle off the start's heading
        tol = r.dubins.chord_step_m / problem.min_turn_radius_m
        assert abs(first - problem.start_heading_rad) <= tol and abs(last - problem.goal_heading_rad) <= tol, where
        seg = np.diff(path, axis=0)
        lengths = np.hypot(seg[:, 0], seg[:, 1])
        assert turn_within_radius(path, problem.min_turn_radius_m, r.dubins.chord_step_m), where
        # independently (shapely): the chords stay in the space and touch no grown obstacle
        line = shapely.LineString(path)
        assert shapely.covers(problem.space, line) and not any(line.intersects(g) for g in problem.grown_obstacles)
        # the cost is the curves' length: a little more than their chords'
        assert lengths.sum() <= r.cost_m <= lengths.sum() * 1.001, where


def test_shortened_curves_widen_where_there_is_room_and_stay_free(runs):
    """Each planner's lane change and turn, shortened with curves widened up to 60 m: never tighter than
    the plan's radius, still inside the space (exact shapely check), and the lane change (which has room)
    turns gentler than at the plan's radius."""
    from adrrt_sumo.lane_path import LanePath
    from adrrt_sumo.trajectory.smooth import shorten_curves
    for world, seed, name, problem, r in runs:
        checker = PolygonCollisionChecker.for_problem(problem)
        args = (r.dubins.poses, checker, problem.min_turn_radius_m, r.dubins.chord_step_m)
        tight, wide = shorten_curves(*args, step_m=0.25), shorten_curves(*args, step_m=0.25, relaxed_radius_m=60.0)
        for path in (tight, wide):
            assert np.allclose(path[0], problem.start) and np.allclose(path[-1], problem.goal, atol=1e-6)
            line = shapely.LineString(path)
            assert shapely.covers(problem.space, line) and not any(line.intersects(g) for g in problem.grown_obstacles)
        cd = checker.kernel_data()
        poses = np.ascontiguousarray(r.dubins.poses)
        kept = np.ascontiguousarray(poses[kd.shortcut_poses(cd, poses, problem.min_turn_radius_m, r.dubins.chord_step_m)])
        radii = kd.relax_radii(cd, kept, problem.min_turn_radius_m, 60.0, r.dubins.chord_step_m, 1.1)
        assert len(radii) == len(kept) - 1 and radii.min() >= problem.min_turn_radius_m, (world, seed, name)
        k_tight = LanePath.from_points(tight).curvature_per_m.max()
        k_wide = LanePath.from_points(wide).curvature_per_m.max()
        if world == "lane_change_problem":  # room to move over gently
            assert radii.max() >= 30.0 and k_wide < k_tight, (world, seed, name, radii, k_wide, k_tight)


def test_a_tighter_turn_than_the_street_allows_has_no_solution():
    problem = turn_problem(0)
    d = problem_to_dict(problem)
    d["min_turn_radius_m"] = 14.0  # the street's outer edge is 8 m from the inner corner
    tight = problem_from_dict(d)
    checker = PolygonCollisionChecker.for_problem(tight)
    for name in PLANNERS:
        assert make_planner(name).solve(tight, checker, CAPPED, seed=0).status is PlanStatus.NO_SOLUTION


@pytest.mark.parametrize("name", list(PLANNERS))
def test_same_seed_same_curves(name):
    problem = lane_change_problem(3)
    checker = PolygonCollisionChecker.for_problem(problem)
    a = make_planner(name).solve(problem, checker, CAPPED, seed=5)
    b = make_planner(name).solve(problem, checker, CAPPED, seed=5)
    assert a.solved and np.array_equal(a.path, b.path)


def test_headings_are_needed_with_a_turning_radius():
    d = problem_to_dict(lane_change_problem(0))
    del d["goal_heading_rad"]
    with pytest.raises(InvalidProblem, match="goal_heading_rad is needed"):
        problem_from_dict(d)
    d = problem_to_dict(lane_change_problem(0))
    del d["min_turn_radius_m"]
    with pytest.raises(InvalidProblem, match="need min_turn_radius_m"):
        problem_from_dict(d)


def test_cli_prints_curves_that_pass_the_same_exact_check(tmp_path):
    problem = lane_change_problem(1)
    save_problem(problem, tmp_path / "p.json")
    for name in PLANNERS:
        done = subprocess.run([sys.executable, "-m", "adrrt_sumo.cli", "plan", str(tmp_path / "p.json"), "--planner",
                               name, "--json", "--seed", "2", "--max-nodes", "3000"],
                              capture_output=True, text=True, timeout=300)
        assert done.returncode == 0, done.stderr
        out = json.loads(done.stdout)
        path = np.array(out["path"])
        checker = PolygonCollisionChecker.for_problem(problem)
        assert checker.states_valid(path).all() and checker.path_motions_valid(path).all()
        assert out["steering"].startswith("Dubins curves of radius 5 m")
        plot = tmp_path / f"{name}.png"
        drawn = subprocess.run([sys.executable, "-m", "adrrt_sumo.cli", "plan", str(tmp_path / "p.json"), "--planner",
                                name, "--seed", "2", "--max-nodes", "3000", "--plot", str(plot)],
                               capture_output=True, text=True, timeout=300)
        assert drawn.returncode == 0, drawn.stderr
        assert plot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and plot.stat().st_size > 10_000
