"""Compile (or load from numba's cache) every kernel once per process, before anything is timed."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import shapely

from adrrt_sumo.planner.ad_rrt_star import ADRRTStar
from adrrt_sumo.planner.collision import PolygonCollisionChecker
from adrrt_sumo.planner.kernels import guide as kg
from adrrt_sumo.planner.kernels import tree as kt
from adrrt_sumo.planner.kernels import tree_arrays as ka
from adrrt_sumo.planner.kernels.search import grow_batches
from adrrt_sumo.planning_problem import PlanningProblem
from adrrt_sumo.planner.result import Termination
from adrrt_sumo.planner.rrt_star import RRTStar
from adrrt_sumo.planner.tree import Tree

__all__ = ["warm_up"]

_WARM = [False]


def _compiled_before() -> bool:
    """Whether numba's on-disk cache holds the kernels (wherever numba keeps it: beside the package, or
    in its user cache folder when the package's is read-only)."""
    try:
        return all(Path(f._cache._cache_file._index_path).is_file() for f in (kt.extend_tree, kg.grid_astar, grow_batches))
    except AttributeError:  # another numba's internals: look beside the package
        return any((Path(kg.__file__).parent / "__pycache__").glob("*.nbi"))


def warm_up() -> None:
    """Run every kernel on a tiny problem, then one short run of each planner, so that no planner's
    timed run pays for compilation. Cheap after the first call in a process (``make_planner`` and the
    closed loop call it)."""
    if _WARM[0]:
        return
    _WARM[0] = True
    if not _compiled_before():  # said on stderr whatever it is (a terminal, a log): the wait is long
        print("adrrt: compiling the planner core (first run only, a minute or so)...", file=sys.stderr,
              flush=True)
    space = shapely.Polygon([(0, 0), (10, 0), (10, 10), (0, 10)]).buffer(-0.1)
    checker = PolygonCollisionChecker((0, 0, 10, 10), [shapely.box(4, 4, 6, 6)], space=space)
    cd = checker.kernel_data()
    checker.states_valid(np.array([[1.0, 1.0], [5.0, 5.0]]))
    checker.motions_valid(np.array([1.0, 1.0]), np.array([[9.0, 9.0], [2.0, 2.0]]))
    checker.path_motions_valid(np.array([[1.0, 1.0], [2.0, 2.0], [9.0, 9.0]]))
    tree = Tree(np.array([1.0, 1.0]), (0, 0, 10, 10), cell_m=1.0, capacity=64)
    samples = np.array([[2.0, 2.0], [9.0, 9.0], [3.0, 8.0], [8.0, 2.0]])
    kt.extend_tree(tree.arrays, cd, samples, 1.0, 5.0, 9.0, 9.0, 1.0, 0.0, np.zeros(4, dtype=np.int64))
    ka.best_goal(tree.arrays, 9.0, 9.0)
    kt.prune_tree(tree.arrays, 9.0, 9.0, 1e9)
    kt.rebuild_grid(tree.arrays)
    ka.path_indices(tree.parent, 1, tree.stack)
    kg.grid_astar(cd, 0.0, 0.0, 1.0, 10, 10, 1, 1, 8, 8, 1.0)
    kg.project_polyline(samples, np.arange(4.0), samples)
    kg.advance_scan(samples, np.arange(4.0), tree.X, np.array([0, -1], dtype=np.int64), 0.5)
    kg.polyline_cum(samples)
    kg.place_points(np.zeros((2, 2)), np.array([True, False]), 1.0, 2.0)
    kg.sector_points(np.zeros((2, 2)), 0, np.full(6, 0.5), 0.0, 0.0, 0.0, 1.0, 0.5, 0.1)
    kg.sector_contains(samples, 0.0, 0.0, 0.0, 1.0, 0.5, 0.1, 1e-9)
    kg.ellipse_points(np.zeros((2, 2)), 0, np.full(4, 0.5), 0.0, 0.0, 0.0, 2.0, 1.0)
    kg.polyline_points(np.zeros((2, 2)), 0, samples, np.arange(4.0), np.array([0.5, 2.5]))
    problem = PlanningProblem.create((0, 0, 20, 10), (1, 5), (19, 5), [[(8, 2), (12, 2), (12, 8), (8, 8)]])
    small = PolygonCollisionChecker.for_problem(problem)
    kinematic = PlanningProblem.create((0, 0, 20, 10), (1, 5), (19, 5), [[(8, 2), (12, 2), (12, 4), (8, 4)]],
                                       min_turn_radius_m=2.0, start_heading_rad=0.0, goal_heading_rad=0.0)
    for p in (problem, kinematic):
        small = PolygonCollisionChecker.for_problem(p)
        for planner in (ADRRTStar(), RRTStar()):
            planner.solve(p, small, Termination(time_budget_s=5.0, max_samples=600))
