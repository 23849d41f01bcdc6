"""How the RRT* core joins poses, chosen once per problem: straight segments between points, or Dubins
curves of the problem's turning radius between headed poses (x, y in metres, heading in radians CCW
from east). Each strategy holds one problem's constants only; a planner makes a new one per run."""

from __future__ import annotations

import math
from abc import ABC, abstractmethod

import numpy as np

from adrrt_sumo.planner.kernels import dubins as kd
from adrrt_sumo.planner.kernels import guide as kg
from adrrt_sumo.planner.kernels.calls import BoundKernel
from adrrt_sumo.planner.kernels.tree import extend_tree
from adrrt_sumo.planner.kernels.tree_arrays import best_goal
from adrrt_sumo.planner.params import CoreParams
from adrrt_sumo.planning_problem import PlanningProblem
from adrrt_sumo.planner.result import DubinsReport
from adrrt_sumo.planner.tree import Tree

__all__ = ["Steering", "StraightSteering", "DubinsSteering", "steering_for"]


class Steering(ABC):
    """Steer, the goal test and the path read-out for one problem."""

    def __init__(self, problem: PlanningProblem, cell_m: float) -> None:
        self.problem = problem
        self.cell_m = cell_m  # the tree's grid buckets

    def new_tree(self, capacity: int = 4096) -> Tree:
        """The tree with its root at the start, room for ``capacity`` nodes (it grows when it needs to)."""
        return Tree(np.asarray(self.problem.start, dtype=float), self.problem.bounds, cell_m=self.cell_m,
                    capacity=capacity)

    @abstractmethod
    def headed(self, rng: np.random.Generator, pts: np.ndarray, goal_mask: np.ndarray) -> np.ndarray:
        """The batch the core gets for samples ``pts`` (k, 2), of which ``goal_mask`` are the goal."""

    @abstractmethod
    def extend(self, tree: Tree, cd, samples: np.ndarray, gamma: float, cap_density: float,
               accepted: np.ndarray) -> None:
        """Grow ``tree`` by one batch (``accepted[i]``: the node sample i became, or -1); ``cap_density``
        bounds the near set (``kernels.tree.near_cap``; 0: no bound)."""

    @abstractmethod
    def best_goal(self, tree: Tree) -> tuple[int, float]:
        """(node, cost to the goal) of the cheapest path in the tree, or (-1, inf)."""

    @abstractmethod
    def goal_path(self, tree: Tree, node: int) -> tuple[np.ndarray, np.ndarray | None]:
        """The path (n, 2) from the root through ``node`` to the exact goal, and the poses (k, 3) it was
        made from (None for straight segments)."""

    def report(self, poses: np.ndarray | None) -> DubinsReport | None:
        """The steering's part of the result (None for straight segments)."""
        return None


class StraightSteering(Steering):
    """Steer by at most ``step_m`` along the straight line; the goal is reached within its tolerance."""

    def __init__(self, problem: PlanningProblem, step_m: float) -> None:
        super().__init__(problem, step_m)
        self.step_m = step_m
        self.goal = problem.goal
        self._extend, self._best = BoundKernel(extend_tree), BoundKernel(best_goal)

    def headed(self, rng, pts, goal_mask):
        return pts

    def extend(self, tree, cd, samples, gamma, cap_density, accepted) -> None:
        gx, gy = self.goal
        self._extend(tree.arrays, cd, samples, self.step_m, gamma, gx, gy, self.problem.goal_tolerance_m, cap_density,
                     accepted)

    def best_goal(self, tree):
        node, cost = self._best(tree.arrays, *self.goal)
        return int(node), float(cost)

    def goal_path(self, tree, node):
        path = tree.path_to(node)
        if math.dist(path[-1], self.problem.goal) > 0:
            path = np.vstack([path, self.problem.goal])
        return path, None


class DubinsSteering(Steering):
    """Dubins curves of radius ``rho`` between poses, checked (and returned) as chords within
    ``core.chord_tol_m`` of the arcs; a sample's heading follows the guide (see ``CoreParams``)."""

    def __init__(self, problem: PlanningProblem, core: CoreParams, step_m: float) -> None:
        rho = float(problem.min_turn_radius_m)
        # buckets a quarter of the curves' step: their Near radius is long, and buckets of the short step
        # would have each query scan thousands of empty cells
        super().__init__(problem, max(step_m, core.step_turns * problem.min_turn_radius_m / 4))
        self.core = core
        self.rho = rho
        self.chord_m = float(kd.chord_step(rho, core.chord_tol_m))
        self.goal_radius_m = max(problem.goal_tolerance_m, core.goal_radius_turns * rho)
        self.step_m = max(step_m, core.step_turns * rho)
        self.goal_heading_rad = float(problem.goal_heading_rad)
        g = np.ascontiguousarray(problem.guide if problem.guide is not None else (problem.start, problem.goal),
                                 dtype=float)
        (sx, sy), (gx, gy) = problem.start, problem.goal
        self.hguide, self.hcum = kg.distinct_polyline(g, float(sx), float(sy), float(gx), float(gy))
        d = np.diff(self.hguide, axis=0)
        self.hheading = np.arctan2(d[:, 1], d[:, 0])
        self._extend, self._best = BoundKernel(kd.extend_tree_dubins), BoundKernel(kd.best_goal_dubins)
        self._project = BoundKernel(kg.project_polyline)

    def new_tree(self, capacity: int = 4096) -> Tree:
        tree = super().new_tree(capacity)
        tree.TH[0] = self.problem.start_heading_rad
        return tree

    def headed(self, rng, pts, goal_mask):
        """Poses (k, 3): the guide's heading at each sample's projection on it, plus a normal jitter; the
        goal's heading for goal samples."""
        s = self._project(self.hguide, self.hcum, np.ascontiguousarray(pts))[0]
        seg = np.clip(np.searchsorted(self.hcum, s, side="right") - 1, 0, len(self.hheading) - 1)
        h = self.hheading[seg]
        if self.core.heading_jitter_rad > 0:
            h = h + rng.normal(0.0, self.core.heading_jitter_rad, len(h))
        h[goal_mask] = self.goal_heading_rad
        return np.column_stack([pts, h])

    def extend(self, tree, cd, samples, gamma, cap_density, accepted) -> None:
        p, core, rho = self.problem, self.core, self.rho
        gx, gy = p.goal
        self._extend(tree.arrays, tree.TH, tree.goal_len, cd, samples, self.step_m, gamma, rho, self.chord_m,
                              gx, gy, p.goal_heading_rad, self.goal_radius_m, core.max_detour_turns * rho,
                     core.near_k_factor, cap_density, accepted)

    def best_goal(self, tree):
        node, cost = self._best(tree.arrays, tree.goal_len)
        return int(node), float(cost)

    def goal_path(self, tree, node):
        p = self.problem
        poses = np.vstack([tree.path_to(node, with_heading=True), [[*p.goal, p.goal_heading_rad]]])
        radii = np.full(len(poses) - 1, p.min_turn_radius_m)
        return kd.path_points(np.ascontiguousarray(poses), radii, self.chord_m)[:, :2], poses

    def report(self, poses):
        return DubinsReport(f"Dubins curves of radius {self.problem.min_turn_radius_m:g} m, chords within "
                            f"{self.core.chord_tol_m:g} m", self.chord_m, poses)


def steering_for(problem: PlanningProblem, core: CoreParams, step_m: float) -> Steering:
    """Dubins curves for a problem with a turning radius, else straight segments.

    Examples
    --------
    >>> from adrrt_sumo.planning_problem import PlanningProblem
    >>> point = PlanningProblem.create((0, 0, 20, 10), (1, 5), (19, 5))
    >>> type(steering_for(point, CoreParams(), 0.5)).__name__
    'StraightSteering'
    >>> car = PlanningProblem.create((0, 0, 20, 10), (1, 5), (19, 5), min_turn_radius_m=2.0,
    ...                              start_heading_rad=0.0, goal_heading_rad=0.0)
    >>> type(steering_for(car, CoreParams(), 0.5)).__name__
    'DubinsSteering'
    """
    return DubinsSteering(problem, core, step_m) if problem.kinematic else StraightSteering(problem, step_m)
