"""How the ego was driven, measured on the centre's positions written to (or, for SUMO's driver, read
from) SUMO each step, the same function for every driver so that the figures compare:

- speed, longitudinal acceleration and jerk from the positions of consecutive steps (differences);
- lateral acceleration and curvature from the path driven at the scale a car's body moves, over a
  centred window of ``SMOOTHING_S`` (at least ``SMOOTHING_MIN_POSES`` poses): the acceleration across
  the direction of travel averaged over the window (``_lateral``), and that over the speed squared.
  Headings are not used: SUMO's driver's heading is the angle of the
  lane segment it is on, which jumps at every kink of a lane's shape, and its sublane lane changes and
  the short internal lanes where a lane splits move it sideways in steps; step-to-step differences read
  those as 13.6 m/s2 on the grid and 20-50 m/s2 on the SUMO wheel's game scenarios. The window reads a
  circle driven at 8 m/s on a 20 m radius 0.3 % low, and a 5 m radius at 3 m/s 0.8 % low."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = ["DrivenMetrics", "driven_metrics", "MIN_SPEED_FOR_CURVATURE_MPS", "SMOOTHING_S", "SMOOTHING_MIN_POSES"]

MIN_SPEED_FOR_CURVATURE_MPS = 1.0  # below this a heading change says little about the path's curvature
SMOOTHING_S = 1.0  # the window of the local fit that lateral acceleration and curvature are measured on
SMOOTHING_MIN_POSES = 5


@dataclass(frozen=True)
class DrivenMetrics:
    """Maxima and 95th percentiles over the steps (None: too few poses to say). Units in the names;
    ``min_turn_radius_m`` is 1 / the largest curvature driven at ``MIN_SPEED_FOR_CURVATURE_MPS`` or more
    (None when the ego drove straight)."""

    max_lat_accel_mps2: float | None
    p95_lat_accel_mps2: float | None
    max_curvature_per_m: float | None
    min_turn_radius_m: float | None
    max_accel_mps2: float | None
    max_decel_mps2: float | None
    p95_abs_jerk_mps3: float | None
    max_abs_jerk_mps3: float | None

    def as_dict(self) -> dict[str, float | None]:
        return {k: (None if v is None else round(v, 4)) for k, v in self.__dict__.items()}


def _p95(values: np.ndarray) -> float | None:
    return float(np.percentile(values, 95)) if len(values) else None


def _max(values: np.ndarray) -> float | None:
    return float(values.max()) if len(values) else None


def _lateral(x: np.ndarray, y: np.ndarray, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """Lateral acceleration (m/s2) and speed (m/s) at the poses with a full window of ``2k`` steps
    (``k dt`` = ``SMOOTHING_S`` / 2): the acceleration is the second difference over ``k`` steps either
    side (an average of the acceleration over the window, weighted by a triangle), its part across the
    direction of travel (the chord of the window); the speed is the path's length over the window by
    its duration. Both are averages, so neither reads past what was driven."""
    k = max(int(round(SMOOTHING_S / dt / 2)), (SMOOTHING_MIN_POSES - 1) // 2)
    if len(x) < 2 * k + 1:
        return np.zeros(0), np.zeros(0)
    h = k * dt
    ax = (x[2 * k:] - 2 * x[k:-k] + x[:-2 * k]) / (h * h)
    ay = (y[2 * k:] - 2 * y[k:-k] + y[:-2 * k]) / (h * h)
    cx, cy = x[2 * k:] - x[:-2 * k], y[2 * k:] - y[:-2 * k]
    chord = np.hypot(cx, cy)
    steps = np.r_[0.0, np.cumsum(np.hypot(np.diff(x), np.diff(y)))]
    speed = (steps[2 * k:] - steps[:-2 * k]) / (2 * h)
    with np.errstate(invalid="ignore", divide="ignore"):
        lat = np.abs(cx * ay - cy * ax) / chord
    return np.where(chord > 1e-6, lat, 0.0), speed


def driven_metrics(time_s, x_m, y_m, heading_rad=None) -> DrivenMetrics:
    """From the centre positions of consecutive, equal steps (``heading_rad`` is accepted and not used:
    see the module's docstring).

    >>> t = np.arange(0, 20, 0.1); phi = 8.0 * t / 20.0
    >>> round(driven_metrics(t, 20 * np.cos(phi), 20 * np.sin(phi)).max_lat_accel_mps2, 3)  # 3.2 exactly
    3.189
    """
    t = np.asarray(time_s, dtype=float)
    x, y = (np.asarray(a, dtype=float) for a in (x_m, y_m))
    if len(t) < 3:
        return DrivenMetrics(*([None] * 8))
    dt = np.diff(t)
    dt = np.where(dt > 0, dt, np.nan)
    v = np.hypot(np.diff(x), np.diff(y)) / dt  # speed over each step
    lat, speed = _lateral(x, y, float(np.nanmedian(dt)))
    moving = speed >= MIN_SPEED_FOR_CURVATURE_MPS
    kappa = lat[moving] / speed[moving] ** 2
    lat = lat[np.isfinite(lat)]
    kappa = kappa[np.isfinite(kappa)]
    a = np.diff(v) / (0.5 * (dt[1:] + dt[:-1]))
    a = a[np.isfinite(a)]
    jerk = np.abs(np.diff(a) / float(np.nanmedian(dt))) if len(a) > 1 else np.zeros(0)
    max_k = _max(kappa)
    return DrivenMetrics(
        max_lat_accel_mps2=_max(lat), p95_lat_accel_mps2=_p95(lat),
        max_curvature_per_m=max_k, min_turn_radius_m=1.0 / max_k if max_k else None,
        max_accel_mps2=float(max(a.max(), 0.0)) if len(a) else None,
        max_decel_mps2=float(max(-a.min(), 0.0)) if len(a) else None,
        p95_abs_jerk_mps3=_p95(jerk), max_abs_jerk_mps3=_max(jerk))
