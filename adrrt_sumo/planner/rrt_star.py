"""Base RRT* (Karaman and Frazzoli 2011): uniform samples over the whole map, a small goal bias."""

from __future__ import annotations

import numpy as np

from adrrt_sumo.planner.base import SamplingPlanner
from adrrt_sumo.planner.sampling import sample_box

__all__ = ["RRTStar"]


class RRTStar(SamplingPlanner):
    """The baseline: the shared RRT* core with uniform sampling over the problem's bounds."""

    name = "rrt-star"

    def _begin(self, problem, checker, rng, step_m) -> None:
        self._bounds = problem.bounds

    def _draw(self, rng: np.random.Generator, k: int) -> np.ndarray:
        return sample_box(rng, k, self._bounds)
