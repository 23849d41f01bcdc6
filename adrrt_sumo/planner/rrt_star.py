"""Base RRT* (Karaman and Frazzoli 2011): uniform samples over the whole map, a small goal bias."""

from __future__ import annotations

import numpy as np

from adrrt_sumo.planner.base import Run, SamplingPlanner
from adrrt_sumo.planner.sampling import sample_box

__all__ = ["RRTStar"]


class RRTStar(SamplingPlanner[None]):
    """The baseline: the shared RRT* core with uniform sampling over the problem's bounds."""

    name = "rrt-star"

    def _begin(self, run: Run) -> None:
        return None

    def _draw(self, run: Run, state: None, k: int) -> np.ndarray:
        return sample_box(run.rng, k, run.problem.bounds)

    def _fused(self, state: None) -> bool:
        return self.fused
