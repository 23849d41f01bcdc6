"""Post-processing of a planned polyline: collision-free shortcuts, and its curvature (1/m)."""

from __future__ import annotations

import numpy as np

from adrrt_sumo.geometry import menger_curvature, polyline_length
from adrrt_sumo.planner.kernels.collision import shortcut_indices
from adrrt_sumo.planner.collision import CollisionChecker

__all__ = ["shortcut", "path_length", "max_curvature"]


def path_length(path: np.ndarray) -> float:
    return polyline_length(np.asarray(path, dtype=float))


def shortcut(path: np.ndarray, checker: CollisionChecker) -> np.ndarray:
    """Greedy shortcutting: from each kept vertex jump to the farthest later vertex in straight sight.

    The result is never longer (triangle inequality) and every new segment is collision-free (one
    compiled call on the checker's ``kernel_data``).
    """
    path = np.asarray(path, dtype=float)
    if len(path) <= 2:
        return path.copy()
    return path[shortcut_indices(checker.kernel_data(), np.ascontiguousarray(path))]


def max_curvature(path: np.ndarray) -> float:
    """Largest Menger curvature (1 / radius of the circle through three consecutive vertices), 1/m.

    A polyline's true curvature is infinite at every kink; this is the curvature a car would need to
    pass through the vertices with a circle arc, the figure to compare with its turning radius.
    """
    p = np.asarray(path, dtype=float)
    if len(p) < 3:
        return 0.0
    return float(menger_curvature(p[:-2], p[1:-1], p[2:]).max())
