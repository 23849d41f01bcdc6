"""The exact checker agrees with shapely; the oracle is right where the answer is known by hand."""

from __future__ import annotations

import math

import numpy as np
import pytest
import shapely
import shapely.affinity

from adrrt_sumo.obstacles.synthetic import corridor_world
from adrrt_sumo.planner.collision import PolygonCollisionChecker
from adrrt_sumo.planner.oracle import optimal_path
from adrrt_sumo.planning_problem import PlanningProblem
from adrrt_sumo.planner.smoothing import max_curvature


@pytest.mark.parametrize("with_space", [False, True])
def test_checker_matches_shapely_on_random_points_and_segments(with_space):
    problem = corridor_world(100, 9)
    space = shapely.Polygon([(0, 0), (200, 0), (200, 40), (120, 60), (0, 45)]) if with_space else None
    checker = PolygonCollisionChecker(problem.bounds, problem.grown_obstacles, space=space)
    blocked = shapely.union_all(problem.grown_obstacles)
    if space is not None:
        blocked = shapely.union(blocked, shapely.difference(shapely.box(*problem.bounds), space))
    rng = np.random.default_rng(0)
    pts = rng.uniform((0, 0), (200, 60), (20000, 2))
    expected = ~shapely.intersects_xy(blocked, pts[:, 0], pts[:, 1])
    assert (checker.states_valid(pts) == expected).all()
    a = pts[expected][:4000]
    b = a + rng.normal(0, 6, a.shape)
    keep = checker.states_valid(b)
    a, b = a[keep], b[keep]
    segs = shapely.linestrings(np.stack([a, b], axis=1))
    expected_seg = ~shapely.intersects(blocked, segs)
    assert 0.05 < expected_seg.mean() < 0.98  # both kinds occur
    assert (checker.segments_valid(a, b) == expected_seg).all()
    # the batched call agrees with single calls
    centre = a[0]
    near = b[:64]
    assert (checker.motions_valid(centre, near) == np.array([checker.motion_valid(centre, q) for q in near])).all()


@pytest.mark.parametrize("seed", range(6))
def test_checker_matches_shapely_when_the_space_lies_inside_the_bounds(seed):
    """As in the closed loop: a drivable strip that stays away from the bounds, vehicles on and off it.
    (The grid once let points outside the space through in cells that an obstacle touched.)"""
    rng = np.random.default_rng(seed)
    bounds = (0.0, 0.0, 60.0, 30.0)
    line = shapely.LineString(rng.uniform((5, 8), (55, 22), (4, 2)))
    space = shapely.buffer(line, rng.uniform(2.0, 6.0))
    obstacles = [shapely.Polygon(shapely.box(x, y, x + 4.5, y + 1.8)) for x, y in rng.uniform((-5, -5), (60, 30), (12, 2))]
    obstacles = [shapely.affinity.rotate(o, rng.uniform(0, 180)) for o in obstacles]
    checker = PolygonCollisionChecker(bounds, obstacles, space=space, cell_m=float(rng.uniform(0.7, 3.0)))
    pts = rng.uniform((0, 0), (60, 30), (20000, 2))
    expected = shapely.intersects_xy(space, pts[:, 0], pts[:, 1]) & \
        ~shapely.intersects_xy(shapely.union_all(obstacles), pts[:, 0], pts[:, 1])
    assert 0.05 < expected.mean() < 0.95
    assert (checker.states_valid(pts) == expected).all()


def test_touching_and_collinear_segments():
    box = shapely.box(4, 4, 6, 6)
    c = PolygonCollisionChecker((0, 0, 10, 10), [box])
    assert not c.motion_valid((0, 4), (10, 4))      # runs along an edge: touching is a collision
    assert not c.motion_valid((2, 2), (4, 4))       # ends on a corner
    assert c.motion_valid((0, 3.999), (10, 3.999))
    assert c.motion_valid((0, 4), (3.9, 4))         # collinear with an edge but short of it
    assert not c.state_valid((5, 5)) and c.state_valid((3, 3)) and not c.state_valid((11, 5))


def test_oracle_straight_line_without_obstacles():
    p = PlanningProblem.create((0, 0, 10, 10), (1, 1), (9, 5))
    assert optimal_path(p).cost_m == pytest.approx(math.hypot(8, 4))


def test_oracle_around_one_box():
    # start and goal on the box's axis: the optimum touches two corners
    p = PlanningProblem.create((0, 0, 20, 20), (2, 10), (18, 10), [[(8, 7), (12, 7), (12, 13), (8, 13)]])
    expected = 2 * math.hypot(6, 3) + 4
    assert optimal_path(p).cost_m == pytest.approx(expected, abs=1e-4)


def test_oracle_through_a_gap_and_with_a_robot_radius():
    wall = [[(9, 0), (11, 0), (11, 4), (9, 4)], [(9, 6), (11, 6), (11, 10), (9, 10)]]
    p = PlanningProblem.create((0, 0, 20, 10), (2, 5), (18, 5), wall)
    assert optimal_path(p).cost_m == pytest.approx(16.0, abs=1e-4)
    # a 1.5 m robot no longer fits through the 2 m gap
    q = PlanningProblem.create((0, 0, 20, 10), (2, 5), (18, 5), wall, robot_radius_m=1.5)
    assert optimal_path(q).cost_m == math.inf
    # a 0.5 m robot goes straight through; its grown walls are mitred boxes
    r = PlanningProblem.create((0, 0, 20, 10), (2, 5), (18, 5), wall, robot_radius_m=0.5)
    assert optimal_path(r).cost_m == pytest.approx(16.0, abs=1e-4)


def test_menger_curvature():
    # three points on a circle of radius 5
    pts = np.array([[5 * math.cos(t), 5 * math.sin(t)] for t in (0.0, 0.3, 0.6)])
    assert max_curvature(pts) == pytest.approx(0.2)
    assert max_curvature(np.array([[0, 0], [1, 0], [2, 0]])) == 0.0
