"""From a planner's polyline to a drivable one: collision-free shortcuts, then rounded corners."""

from __future__ import annotations

import numpy as np

from adrrt_sumo.planner.collision import CollisionChecker
from adrrt_sumo.planner.smoothing import shortcut
from adrrt_sumo.trajectory.path import chaikin, resample

__all__ = ["smooth_polyline"]


def smooth_polyline(path: np.ndarray, checker: CollisionChecker | None, step_m: float = 1.0) -> np.ndarray:
    """Shortcut (when a checker is given), then round the corners (points every ``step_m``); keeps the
    rounded curve only where its segments are still collision-free, else the shortcut path."""
    p = np.asarray(path, dtype=float)
    if checker is not None and len(p) > 2:
        p = shortcut(p, checker)
    dense = resample(p, max(step_m * 2, 0.5))
    smooth = chaikin(dense, 3)
    if checker is not None and len(smooth) > 1:
        ok = checker.states_valid(smooth).all() and checker.path_motions_valid(smooth).all()
        if not ok:
            return resample(p, step_m)
    return resample(smooth, step_m)
