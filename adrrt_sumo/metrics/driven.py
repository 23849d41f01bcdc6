"""How the ego was driven, measured on the poses written to (or, for SUMO's driver, read from) SUMO each
step: speed, longitudinal acceleration and jerk from the centre's positions, yaw rate from the headings,
and from those the driven curvature (yaw rate / speed) and lateral acceleration (speed x yaw rate). The
same function for every driver, so the figures compare."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = ["DrivenMetrics", "driven_metrics", "MIN_SPEED_FOR_CURVATURE_MPS"]

MIN_SPEED_FOR_CURVATURE_MPS = 1.0  # below this a heading change says little about the path's curvature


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


def driven_metrics(time_s, x_m, y_m, heading_rad) -> DrivenMetrics:
    """From the poses of consecutive steps (centre, heading in radians CCW from east; equal steps)."""
    t = np.asarray(time_s, dtype=float)
    x, y, h = (np.asarray(a, dtype=float) for a in (x_m, y_m, heading_rad))
    if len(t) < 3:
        return DrivenMetrics(*([None] * 8))
    dt = np.diff(t)
    dt = np.where(dt > 0, dt, np.nan)
    v = np.hypot(np.diff(x), np.diff(y)) / dt  # speed over each step
    yaw = (np.diff(h) + math.pi) % (2 * math.pi) - math.pi
    omega = yaw / dt
    moving = v >= MIN_SPEED_FOR_CURVATURE_MPS
    lat = np.abs(v * omega)
    lat = lat[np.isfinite(lat)]
    kappa = np.abs(omega[moving] / v[moving])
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
