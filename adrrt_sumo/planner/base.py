"""The run loop shared by every sampling planner: batches of samples go through the compiled RRT*
core; planners differ only in where they sample and in what they do between batches."""

from __future__ import annotations

import math
import time
from abc import ABC, abstractmethod
from dataclasses import dataclass

import numpy as np

from adrrt_sumo.planner.kernels.tree import best_goal, extend_tree
from adrrt_sumo.planner.collision import CollisionChecker
from adrrt_sumo.planner.problem import PlanningProblem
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
    """

    step_m: float | None = None
    gamma_factor: float = 1.1
    goal_bias: float = 0.05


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

    def _extras(self) -> dict:
        return {}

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
        tree = Tree(np.asarray(problem.start, dtype=float), problem.bounds, cell_m=step, capacity=4096)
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
            if self.core.goal_bias > 0:
                goal_mask = rng.random(k) < self.core.goal_bias
                samples[goal_mask] = (gx, gy)
            samples = np.ascontiguousarray(samples)
            tree.ensure_capacity(k + 1)
            extend_tree(tree.arrays, cd, samples, step, gamma, gx, gy, tol, accepted[:k])
            samples_done += k
            node, cost = best_goal(tree.arrays, gx, gy)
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
            self._after_batch(tree, samples, accepted[:k], best_cost, improved)
            batch = min(256, batch * 2) if time_first is not None or samples_done > 512 else 32
        elapsed = time.perf_counter() - t0
        if best_node >= 0:
            best_node, best_cost = (int(v) if i == 0 else float(v) for i, v in enumerate(best_goal(tree.arrays, gx, gy)))
        if best_node >= 0:
            path = tree.path_to(best_node)
            if math.dist(path[-1], (gx, gy)) > 0:
                path = np.vstack([path, [gx, gy]])
            status = PlanStatus.SOLVED
        else:
            path = np.zeros((0, 2))
            status = PlanStatus.NO_SOLUTION
        return PlanResult(
            planner=self.name, status=status, path=path, cost_m=best_cost, nodes=tree.n_alive,
            samples=samples_done, time_to_first_s=time_first, elapsed_s=elapsed, cost_trace=tuple(trace),
            seed=seed, tree=tree.snapshot(), extras=self._extras(), stopped_by=stopped_by,
        )
