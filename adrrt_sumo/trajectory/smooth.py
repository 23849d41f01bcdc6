"""From a planner's path to a drivable one: a polyline gets collision-free shortcuts, then rounded
corners; a path of Dubins curves gets shortcuts by Dubins curves (which keep its curvature bound)."""

from __future__ import annotations

import numpy as np

from adrrt_sumo.planner.collision import CollisionChecker
from adrrt_sumo.planner.kernels import dubins as kd
from adrrt_sumo.planner.smoothing import shortcut
from adrrt_sumo.lane_path import chaikin, resample

__all__ = ["smooth_polyline", "shorten_curves"]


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


def shorten_curves(poses: np.ndarray, checker: CollisionChecker, radius_m: float, chord_step_m: float,
                   step_m: float = 1.0, relaxed_radius_m: float | None = None, stretch: float = 1.1) -> np.ndarray:
    """The points every ``step_m`` of a path of Dubins curves through ``poses`` (k, 3: x, y, heading),
    after greedy shortcuts by single free curves of ``radius_m`` (``kernels.dubins.shortcut_poses``,
    checked as chords ``chord_step_m`` apart, as the planner checks them). With ``relaxed_radius_m``,
    each curve then takes the widest free radius up to it (``kernels.dubins.relax_radii``, at most
    ``stretch`` times longer), so the path turns at ``radius_m`` only where it has to."""
    p = np.ascontiguousarray(poses, dtype=float)
    cd = checker.kernel_data()
    keep = kd.shortcut_poses(cd, p, float(radius_m), float(chord_step_m))
    kept = np.ascontiguousarray(p[keep])
    if relaxed_radius_m is not None and relaxed_radius_m > radius_m:
        radii = kd.relax_radii(cd, kept, float(radius_m), float(relaxed_radius_m), float(chord_step_m), float(stretch))
    else:
        radii = np.full(len(kept) - 1, float(radius_m))
    pts = kd.path_points(kept, radii, float(chord_step_m))
    return resample(pts[:, :2], step_m)
