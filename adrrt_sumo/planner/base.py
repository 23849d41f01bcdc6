"""The run loop shared by every sampling planner: batches of samples go through the compiled RRT*
core; planners differ only in where they sample and in what they do between batches.

A planner holds its parameters only. Each ``solve`` makes its own ``Run`` (the problem, the steering
chosen for it, the tree and the best path so far) and the planner's own per-run state (``_begin``), and
hands both to every hook, so one instance can solve any number of problems, one after another or from
several threads, each as a fresh instance would.
"""

from __future__ import annotations

import math
import time
from abc import ABC, abstractmethod
from dataclasses import dataclass, field
from typing import Generic, TypeVar

import numpy as np

from adrrt_sumo.planner.collision import CollisionChecker
from adrrt_sumo.planner.fused import FusedLoop
from adrrt_sumo.planner.kernels.calls import BoundKernel
from adrrt_sumo.planner.kernels.guide import place_points
from adrrt_sumo.planner.kernels.loop_layout import IMPROVED, LIMIT
from adrrt_sumo.planner.params import CoreParams
from adrrt_sumo.planning_problem import PlanningProblem
from adrrt_sumo.planner.result import ADRRTStarReport, PlanResult, PlanStatus, StopReason, Termination
from adrrt_sumo.planner.steering import Steering, steering_for
from adrrt_sumo.planner.tree import Tree

__all__ = ["SamplingPlanner", "CoreParams", "Run", "near_gamma"]

StateT = TypeVar("StateT")


def near_gamma(free_area_m2: float, factor: float) -> float:
    """RRT*'s gamma in 2D: ``factor`` x the bound 2 (1 + 1/d)^(1/d) (mu(X_free) / zeta_d)^(1/d)
    (Karaman and Frazzoli 2011, Theorem 38), d = 2, zeta_2 = pi."""
    return factor * 2.0 * math.sqrt(1.5) * math.sqrt(max(free_area_m2, 1e-9) / math.pi)


@dataclass(eq=False)
class Run:
    """One ``solve``'s state, shared by the loop and the hooks: the problem, its steering, the tree, the
    cheapest goal node after the last batch (``best_node``, -1: none) and the best cost so far (m), the
    samples drawn, and when the first path came (``time_first_s`` from ``t0``, ``samples_at_first``)."""

    problem: PlanningProblem
    checker: CollisionChecker
    rng: np.random.Generator
    step_m: float
    steering: Steering
    tree: Tree
    t0: float
    best_node: int = -1
    best_cost: float = math.inf
    samples_done: int = 0
    samples_at_first: int | None = None
    time_first_s: float | None = None
    trace: list[tuple[float, float]] = field(default_factory=list)
    place_points: BoundKernel = field(default_factory=lambda: BoundKernel(place_points))

    def goal_path(self, node: int) -> np.ndarray:
        """The path (n, 2) from the root through ``node`` to the exact goal (for curves, their chords)."""
        return self.steering.goal_path(self.tree, node)[0]


def _limit_reached(term: Termination, run: Run) -> StopReason | None:
    """The limit of ``term`` the run has reached before its next batch, if any."""
    if time.perf_counter() - run.t0 >= term.time_budget_s:
        return StopReason.TIME
    if run.tree.n_alive >= term.max_nodes:
        return StopReason.NODES
    if term.max_samples is not None and run.samples_done >= term.max_samples:
        return StopReason.SAMPLES
    if run.samples_at_first is not None and term.samples_after_first is not None and \
            run.samples_done - run.samples_at_first >= term.samples_after_first:
        return StopReason.SAMPLES_AFTER_FIRST
    return None


def _batch_size(term: Termination, run: Run, batch: int) -> int:
    """The next batch: ``batch`` samples, no more than any limit of ``term`` leaves (at least one)."""
    k = batch
    if term.max_samples is not None:
        k = min(k, term.max_samples - run.samples_done)
    if run.samples_at_first is not None and term.samples_after_first is not None:
        k = min(k, term.samples_after_first - (run.samples_done - run.samples_at_first))
    return max(1, min(k, term.max_nodes - run.tree.n_alive))


class SamplingPlanner(ABC, Generic[StateT]):
    """A planner sees a problem (start, goal, bounds, guide) and a collision checker, never obstacles.
    Subclasses say where samples come from; their per-run state (``StateT``) is made by ``_begin``."""

    name = "sampling"

    def __init__(self, core: CoreParams | None = None, fused: bool = True) -> None:
        self.core = core or CoreParams()
        self.fused = fused

    # hooks ------------------------------------------------------------------------------------------------
    @abstractmethod
    def _begin(self, run: Run) -> StateT:
        """This run's sampling state (may take time: it counts in the planner's time)."""

    @abstractmethod
    def _draw(self, run: Run, state: StateT, k: int) -> np.ndarray:
        """k samples (k, 2) from the current region."""

    def _after_batch(self, run: Run, state: StateT, samples: np.ndarray, accepted: np.ndarray,
                     improved: bool) -> None:
        """Update the region after a batch (AD-RRT*'s connectivity region)."""

    def _place_goal_samples(self, run: Run, state: StateT, samples: np.ndarray, mask: np.ndarray) -> np.ndarray:
        """The core's goal bias: ``samples[mask]`` become the goal point. Returns which samples are the
        goal (they get the goal's heading)."""
        gx, gy = run.problem.goal
        run.place_points(samples, mask, gx, gy)  # samples[mask] = goal, in one compiled call
        return mask

    def _batch_cap(self, state: StateT) -> int | None:
        """The most samples the next batch may hold (None: the core's doubling schedule alone)."""
        return None

    def _drawn(self, state: StateT, samples: np.ndarray) -> None:
        """Every batch as the core gets it (goal-bias samples placed), before headings are added."""

    def _before_return(self, run: Run, state: StateT) -> None:
        """Last work on the tree before the result is read from it."""

    def _report(self, run: Run, state: StateT) -> ADRRTStarReport | None:
        """The planner's own part of the result."""
        return None

    def _fused(self, state: StateT) -> bool:
        """Whether this run's batches go through the compiled loop, which knows RRT*'s and AD-RRT*'s
        hooks (those planners say yes while ``fused``); the default keeps them in Python."""
        return False

    def _fused_setup(self, loop: FusedLoop, run: Run, state: StateT) -> None:
        """Before the first compiled call: the planner's constants and state into ``loop`` (RRT*: none,
        its box is the default)."""

    def _fused_pull(self, loop: FusedLoop, run: Run, state: StateT) -> None:
        """After the last compiled call: the planner's state back from ``loop``."""

    # the loop -------------------------------------------------------------------------------------------
    def solve(self, problem: PlanningProblem, checker: CollisionChecker,
              termination: Termination | None = None, seed: int = 0) -> PlanResult:
        """Plan on ``problem`` until a limit of ``termination`` (default ``Termination()``) is reached,
        with ``seed`` seeding the run's random numbers. No call depends on the instance's earlier ones.

        Examples
        --------
        >>> from adrrt_sumo.planner.collision import PolygonCollisionChecker
        >>> from adrrt_sumo.planner.rrt_star import RRTStar
        >>> p = PlanningProblem.create((0, 0, 20, 10), (1, 5), (19, 5), [[(8, 2), (12, 2), (12, 8), (8, 8)]])
        >>> checker, term = PolygonCollisionChecker.for_problem(p), Termination(60.0, max_samples=2000)
        >>> planner = RRTStar()
        >>> a = planner.solve(p, checker, term, seed=1)
        >>> b = planner.solve(p, checker, term, seed=2)
        >>> a.solved, a.stopped_by.value, a.cost_m == RRTStar().solve(p, checker, term, seed=1).cost_m
        (True, 'samples', True)
        """
        term = termination or Termination()
        rng = np.random.default_rng(seed)
        # the free-space measure is a property of the problem (computed once, like the checker), not
        # planning work: it stays outside the timed part
        gamma = near_gamma(checker.free_area_m2, self.core.gamma_factor)
        cap = self.core.near_cap
        cap_density = cap * math.pi / max(checker.free_area_m2, 1e-9) if cap else 0.0
        t0 = time.perf_counter()
        xmin, ymin, xmax, ymax = problem.bounds
        step = self.core.step_m or max(xmax - xmin, ymax - ymin) / 40.0
        steering = steering_for(problem, self.core, step)
        # a run capped by samples never holds more nodes than samples (+ the root): no larger arrays to fill
        capacity = 4096 if term.max_samples is None else min(4096, term.max_samples + 1)
        run = Run(problem, checker, rng, step, steering, steering.new_tree(capacity), t0)
        state = self._begin(run)
        stopped_by = self._grow(run, state, term, gamma, cap_density)
        self._before_return(run, state)
        return self._result(run, state, stopped_by, seed)

    def _grow(self, run: Run, state: StateT, term: Termination, gamma: float, cap_density: float) -> StopReason:
        """Batches until a limit of ``term`` is reached; returns which."""
        if self._fused(state):
            return self._grow_fused(run, state, term, gamma, cap_density)
        cd = run.checker.kernel_data()
        batch = 32
        accepted = np.zeros(1024, dtype=np.int64)
        while True:
            stop = _limit_reached(term, run)
            if stop is not None:
                return stop
            k = _batch_size(term, run, batch)
            samples = self._batch(run, state, k)
            run.tree.ensure_capacity(k + 1)
            run.steering.extend(run.tree, cd, samples, gamma, cap_density, accepted[:k])
            run.samples_done += k
            improved, first = self._take_best(run)
            if first and term.stop_at_first:
                return StopReason.FIRST
            self._after_batch(run, state, samples, accepted[:k], improved)
            batch = min(1024, batch * 2) if run.time_first_s is not None or run.samples_done > 512 else 32
            cap = self._batch_cap(state)
            if cap is not None:
                batch = min(batch, cap)

    def _grow_fused(self, run: Run, state: StateT, term: Termination, gamma: float, cap_density: float) -> StopReason:
        """``_grow`` with the batches in compiled calls (``fused.FusedLoop``); the clock is read between
        calls (at most ``2 CALL_SAMPLES`` samples apart), an improvement is timed and handled here."""
        loop = FusedLoop(run, term, gamma, cap_density, self.core)
        self._fused_setup(loop, run, state)
        try:
            while True:
                if time.perf_counter() - run.t0 >= term.time_budget_s:
                    return StopReason.TIME
                code = loop.call(run)
                if code == IMPROVED or (code == LIMIT and loop.stop_reason() is StopReason.FIRST):
                    t = time.perf_counter() - run.t0
                    run.trace.append((t, run.best_cost))
                    if run.time_first_s is None:
                        run.time_first_s = t
                if code == LIMIT:
                    return loop.stop_reason()
        finally:
            self._fused_pull(loop, run, state)

    def _batch(self, run: Run, state: StateT, k: int) -> np.ndarray:
        """k samples as the core takes them: drawn, goal bias placed, headed by the steering."""
        samples = self._draw(run, state, k)
        goal_bias = self.core.goal_bias
        goal_mask = run.rng.random(k) < goal_bias if goal_bias > 0 else np.zeros(k, bool)
        goal_mask = self._place_goal_samples(run, state, samples, goal_mask)
        self._drawn(state, samples)
        return np.ascontiguousarray(run.steering.headed(run.rng, samples, goal_mask))

    @staticmethod
    def _take_best(run: Run) -> tuple[bool, bool]:
        """Read the tree's cheapest goal node into ``run``; whether the cost improved, and whether this is
        the first path."""
        node, cost = run.steering.best_goal(run.tree)
        improved = node >= 0 and cost < run.best_cost - 1e-12
        first = improved and run.time_first_s is None
        if improved:
            run.best_node, run.best_cost = node, cost
            t = time.perf_counter() - run.t0
            run.trace.append((t, cost))
            if run.time_first_s is None:
                run.time_first_s = t
                run.samples_at_first = run.samples_done
        elif node >= 0:
            run.best_node = node
        return improved, first

    def _result(self, run: Run, state: StateT, stopped_by: StopReason, seed: int) -> PlanResult:
        tree = run.tree
        elapsed = time.perf_counter() - run.t0
        best_node, best_cost = run.best_node, run.best_cost
        if best_node >= 0:
            best_node, best_cost = run.steering.best_goal(tree)
        poses = None
        if best_node >= 0:
            path, poses = run.steering.goal_path(tree, best_node)
            status = PlanStatus.SOLVED
        else:
            path = np.zeros((0, 2))
            status = PlanStatus.NO_SOLUTION
        return PlanResult(
            planner=self.name, status=status, path=path, cost_m=best_cost, nodes=tree.n_alive,
            samples=run.samples_done, time_to_first_s=run.time_first_s, elapsed_s=elapsed,
            cost_trace=tuple(run.trace), seed=seed, tree=tree.snapshot(), stopped_by=stopped_by,
            nodes_grown=tree.n_total, samples_to_first=run.samples_at_first, dubins=run.steering.report(poses),
            ad_rrt_star=self._report(run, state),
        )
