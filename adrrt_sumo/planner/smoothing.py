"""Post-processing of a planned polyline: collision-free shortcuts, and its curvature (1/m)."""

from __future__ import annotations

import numpy as np

from adrrt_sumo.planner.collision import CollisionChecker

__all__ = ["shortcut", "path_length", "max_curvature"]


def path_length(path: np.ndarray) -> float:
    path = np.asarray(path, dtype=float)
    return float(np.hypot(*np.diff(path, axis=0).T).sum()) if len(path) > 1 else 0.0


def shortcut(path: np.ndarray, checker: CollisionChecker) -> np.ndarray:
    """Greedy shortcutting: from each kept vertex jump to the farthest later vertex in straight sight.

    The result is never longer (triangle inequality) and every new segment passed ``motions_valid``.
    """
    path = np.asarray(path, dtype=float)
    if len(path) <= 2:
        return path.copy()
    if hasattr(checker, "kernel_data"):  # the compiled checker: the same greedy rule in one call
        from adrrt_sumo.planner import _kernels as _k

        return path[_k.shortcut_indices(checker.kernel_data(), np.ascontiguousarray(path))]
    out = [path[0]]
    i = 0
    n = len(path)
    while i < n - 1:
        ok = checker.motions_valid(path[i], path[i + 1:])
        j = i + 1 + int(np.flatnonzero(ok)[-1]) if ok.any() else i + 1
        out.append(path[j])
        i = j
    return np.asarray(out)


def max_curvature(path: np.ndarray) -> float:
    """Largest Menger curvature (1 / radius of the circle through three consecutive vertices), 1/m.

    A polyline's true curvature is infinite at every kink; this is the curvature a car would need to
    pass through the vertices with a circle arc, the figure to compare with its turning radius.
    """
    p = np.asarray(path, dtype=float)
    if len(p) < 3:
        return 0.0
    a, b, c = p[:-2], p[1:-1], p[2:]
    ab = np.hypot(*(b - a).T)
    bc = np.hypot(*(c - b).T)
    ca = np.hypot(*(a - c).T)
    cross = np.abs((b - a)[:, 0] * (c - a)[:, 1] - (b - a)[:, 1] * (c - a)[:, 0])
    denom = ab * bc * ca
    k = np.where(denom > 1e-12, 2.0 * cross / np.maximum(denom, 1e-300), 0.0)
    return float(k.max())
