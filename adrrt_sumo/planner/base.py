"""The run loop shared by every sampling planner: batches of samples go through the compiled RRT*
core; planners differ only in where they sample and in what they do between batches."""

from __future__ import annotations

import math
import time
from abc import ABC, abstractmethod
from dataclasses import dataclass

import numpy as np

from adrrt_sumo.planner.kernels import dubins as kd
from adrrt_sumo.planner.kernels import guide as kg
from adrrt_sumo.planner.kernels.tree import best_goal, extend_tree
from adrrt_sumo.planner.collision import CollisionChecker
from adrrt_sumo.planning_problem import PlanningProblem
from adrrt_sumo.planner.result import PlanResult, PlanStatus, Termination
from adrrt_sumo.planner.tree import Tree

__all__ = ["SamplingPlanner", "CoreParams", "near_gamma"]


def near_gamma(free_area_m2: float, factor: float) -> float:
    """RRT*'s gamma in 2D: ``factor`` x the bound 2 (1 + 1/d)^(1/d) (mu(X_free) / zeta_d)^(1/d)
    (Karaman and Frazzoli 2011, Theorem 38), d = 2, zeta_2 = pi."""
    return factor * 2.0 * math.sqrt(1.5) * math.sqrt(max(free_area_m2, 1e-9) / math.pi)


@dataclass(frozen=True)
class CoreParams:
    """Parameters of the RRT* core.

    step_m: Steer's delta_q (None: 1/40 of the map's larger side). gamma_factor: multiple of the
    near-radius bound (> 1 keeps asymptotic optimality). goal_bias: share of samples at the goal point.
    For problems with a turning radius (Dubins steering): ``chord_tol_m``, how far an arc may leave the
    chords it is checked (and returned) as; ``goal_radius_turns``, the distance from the goal, in turning
    radii, within which a node tries a curve to the goal pose; ``step_turns``, Steer's step in turning
    radii when that is longer than ``step_m`` (a curve much shorter than its radius can barely turn:
    almost every sample would need a loop); ``max_detour_turns``, how much longer than its chord (in
    turning radii) a curve may be and still be tried (longer ones are loops); ``near_k_factor``: ChooseParent
    checks at most k log(n) candidates, the cheapest first (k-nearest RRT* takes k > e (1 + 1/3) = 3.6
    neighbours in the three dimensions of a pose); a sample's heading is the guide's (the
    problem's guide, else the straight line from start to goal) at the sample's projection on it, plus
    a normal jitter of ``heading_jitter_rad``, and the goal's own heading for goal-bias samples.
    """

    step_m: float | None = None
    gamma_factor: float = 1.1
    goal_bias: float = 0.05
    chord_tol_m: float = 0.01
    goal_radius_turns: float = 2.0
    step_turns: float = 2.0
    max_detour_turns: float = math.pi
    near_k_factor: float = 4.0
    heading_jitter_rad: float = 0.1


class SamplingPlanner(ABC):
    """A planner sees a problem (start, goal, bounds, guide) and a collision checker, never obstacles."""

    name = "sampling"

    def __init__(self, core: CoreParams | None = None) -> None:
        self.core = core or CoreParams()

    # hooks ------------------------------------------------------------------------------------------------
    @abstractmethod
    def _begin(self, problem: PlanningProblem, checker: CollisionChecker, rng: np.random.Generator,
               step_m: float) -> None:
        """Set up the sampling region (may take time: it counts in the planner's time)."""

    @abstractmethod
    def _draw(self, rng: np.random.Generator, k: int) -> np.ndarray:
        """k samples (k, 2) from the current region."""

    def _after_batch(self, tree: Tree, samples: np.ndarray, accepted: np.ndarray, best_cost: float,
                     improved: bool) -> None:
        """Update the region after a batch (AD-RRT*'s connectivity region)."""

    def _place_goal_samples(self, samples: np.ndarray, mask: np.ndarray) -> np.ndarray:
        """The core's goal bias: ``samples[mask]`` become the goal point. Returns which samples are the
        goal (they get the goal's heading)."""
        samples[mask] = self._goal
        return mask

    def _batch_cap(self) -> int | None:
        """The most samples the next batch may hold (None: the core's doubling schedule alone)."""
        return None

    def _drawn(self, samples: np.ndarray) -> None:
        """Every batch as the core gets it (goal-bias samples placed), before headings are added."""

    def _before_return(self, tree: Tree, best_cost: float) -> None:
        """Last work on the tree before the result is read from it."""

    def _extras(self) -> dict:
        return {}

    def _steering(self, problem: PlanningProblem) -> dict:
        if not self._kinematic:
            return {}
        out = {"steering": f"Dubins curves of radius {problem.min_turn_radius_m:g} m, chords within "
                           f"{self.core.chord_tol_m:g} m", "chord_step_m": self._chord_m}
        if getattr(self, "_poses", None) is not None:
            out["poses"] = self._poses  # the path's tree nodes and the goal: (k, 3) x, y, heading
        return out

    def _sample_headings(self, rng: np.random.Generator, pts: np.ndarray, goal_mask: np.ndarray) -> np.ndarray:
        """Poses (k, 3) for samples ``pts`` (see ``CoreParams``)."""
        s = kg.project_polyline(self._hguide, self._hcum, np.ascontiguousarray(pts))[0]
        seg = np.clip(np.searchsorted(self._hcum, s, side="right") - 1, 0, len(self._hheading) - 1)
        h = self._hheading[seg]
        if self.core.heading_jitter_rad > 0:
            h = h + rng.normal(0.0, self.core.heading_jitter_rad, len(h))
        h[goal_mask] = self._goal_heading
        return np.column_stack([pts, h])

    def _best_goal(self, tree: Tree) -> tuple[int, float]:
        """(node, cost to the goal) of the cheapest path in the tree, or (-1, inf)."""
        if self._kinematic:
            node, cost = kd.best_goal_dubins(tree.arrays, tree.goal_len)
        else:
            node, cost = best_goal(tree.arrays, *self._goal)
        return int(node), float(cost)

    def _goal_path(self, tree: Tree, node: int, problem: PlanningProblem) -> np.ndarray:
        """The path (n, 2) from the root through ``node`` to the exact goal: the tree's segments, or for
        Dubins steering the chord points of its curves."""
        if self._kinematic:
            poses = np.vstack([tree.path_to(node, with_heading=True),
                               [[*problem.goal, problem.goal_heading_rad]]])
            self._poses = poses
            radii = np.full(len(poses) - 1, problem.min_turn_radius_m)
            return kd.path_points(np.ascontiguousarray(poses), radii, self._chord_m)[:, :2]
        path = tree.path_to(node)
        if math.dist(path[-1], problem.goal) > 0:
            path = np.vstack([path, problem.goal])
        return path

    # the loop -------------------------------------------------------------------------------------------
    def solve(self, problem: PlanningProblem, checker: CollisionChecker,
              termination: Termination | None = None, seed: int = 0) -> PlanResult:
        term = termination or Termination()
        rng = np.random.default_rng(seed)
        # the free-space measure is a property of the problem (computed once, like the checker), not
        # planning work: it stays outside the timed part
        gamma = near_gamma(checker.free_area_m2, self.core.gamma_factor)
        t0 = time.perf_counter()
        xmin, ymin, xmax, ymax = problem.bounds
        size = max(xmax - xmin, ymax - ymin)
        step = self.core.step_m or size / 40.0
        gx, gy = problem.goal
        tol = problem.goal_tolerance_m
        cd = checker.kernel_data()
        self._kinematic = problem.kinematic
        # the tree's buckets: Steer's step, or for curves a quarter of theirs (their Near radius is long:
        # buckets of the short step would have each query scan thousands of empty cells)
        cell = max(step, self.core.step_turns * problem.min_turn_radius_m / 4) if self._kinematic else step
        tree = Tree(np.asarray(problem.start, dtype=float), problem.bounds, cell_m=cell, capacity=4096)
        self._poses = None
        self._goal = (gx, gy)
        if self._kinematic:
            rho = float(problem.min_turn_radius_m)
            tree.TH[0] = problem.start_heading_rad
            self._chord_m = float(kd.chord_step(rho, self.core.chord_tol_m))
            goal_radius = max(tol, self.core.goal_radius_turns * rho)
            kin_step = max(step, self.core.step_turns * rho)
            self._goal_heading = float(problem.goal_heading_rad)
            g = np.asarray(problem.guide if problem.guide is not None else (problem.start, problem.goal), dtype=float)
            keep = np.concatenate([[True], np.hypot(*np.diff(g, axis=0).T) > 1e-9])
            g = g[keep] if keep.sum() >= 2 else np.array([problem.start, problem.goal], dtype=float)
            self._hguide = np.ascontiguousarray(g)
            self._hcum = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(g, axis=0).T))])
            self._hheading = np.arctan2(*np.diff(g, axis=0)[:, ::-1].T)
        self._begin(problem, checker, rng, step)
        best_node, best_cost = -1, math.inf
        trace: list[tuple[float, float]] = []
        time_first = None
        samples_done = 0
        samples_at_first = None
        batch = 32
        accepted = np.zeros(1024, dtype=np.int64)
        stopped_by = "first"
        while True:
            elapsed = time.perf_counter() - t0
            if elapsed >= term.time_budget_s:
                stopped_by = "time"
                break
            if tree.n_alive >= term.max_nodes:
                stopped_by = "nodes"
                break
            if term.max_samples is not None and samples_done >= term.max_samples:
                stopped_by = "samples"
                break
            if samples_at_first is not None and term.samples_after_first is not None and \
                    samples_done - samples_at_first >= term.samples_after_first:
                stopped_by = "samples_after_first"
                break
            k = batch
            if term.max_samples is not None:
                k = min(k, term.max_samples - samples_done)
            if samples_at_first is not None and term.samples_after_first is not None:
                k = min(k, term.samples_after_first - (samples_done - samples_at_first))
            k = max(1, min(k, term.max_nodes - tree.n_alive))
            samples = self._draw(rng, k)
            goal_mask = rng.random(k) < self.core.goal_bias if self.core.goal_bias > 0 else np.zeros(k, bool)
            goal_mask = self._place_goal_samples(samples, goal_mask)
            self._drawn(samples)
            if self._kinematic:
                samples = self._sample_headings(rng, samples, goal_mask)
            samples = np.ascontiguousarray(samples)
            tree.ensure_capacity(k + 1)
            if self._kinematic:
                kd.extend_tree_dubins(tree.arrays, tree.TH, tree.goal_len, cd, samples, kin_step, gamma, rho,
                                      self._chord_m, gx, gy, problem.goal_heading_rad, goal_radius,
                                      self.core.max_detour_turns * rho, self.core.near_k_factor, accepted[:k])
            else:
                extend_tree(tree.arrays, cd, samples, step, gamma, gx, gy, tol, accepted[:k])
            samples_done += k
            node, cost = self._best_goal(tree)
            improved = node >= 0 and cost < best_cost - 1e-12
            if improved:
                best_node, best_cost = int(node), float(cost)
                t = time.perf_counter() - t0
                trace.append((t, best_cost))
                if time_first is None:
                    time_first = t
                    samples_at_first = samples_done
                    if term.stop_at_first:
                        break
            elif node >= 0:
                best_node = int(node)
            self._best_node = best_node  # the tree's cheapest goal node after this batch (-1: none)
            self._after_batch(tree, samples, accepted[:k], best_cost, improved)
            batch = min(1024, batch * 2) if time_first is not None or samples_done > 512 else 32
            cap = self._batch_cap()
            if cap is not None:
                batch = min(batch, cap)
        self._before_return(tree, best_cost)
        elapsed = time.perf_counter() - t0
        if best_node >= 0:
            best_node, best_cost = self._best_goal(tree)
        if best_node >= 0:
            path = self._goal_path(tree, best_node, problem)
            status = PlanStatus.SOLVED
        else:
            path = np.zeros((0, 2))
            status = PlanStatus.NO_SOLUTION
        return PlanResult(
            planner=self.name, status=status, path=path, cost_m=best_cost, nodes=tree.n_alive,
            samples=samples_done, time_to_first_s=time_first, elapsed_s=elapsed, cost_trace=tuple(trace),
            seed=seed, tree=tree.snapshot(), extras=self._extras() | self._steering(problem) | {"nodes_grown": tree.n_total,
                                                                    "samples_to_first": samples_at_first},
            stopped_by=stopped_by,
        )
