"""The ego as a car on its committed path: a kinematic path tracker whose poses are reachable one from
the next.

Each step the tracker reads where the ego stands against the path (arc length ``s``, lateral error
``e``, heading error), commands a curvature (the path's own ahead of the ego, plus a feedback that
closes the errors over ``lookahead_m``), bounds it by the ego's turning radius, by its lateral
acceleration at the speed driven and by a steering rate, and moves the ego on that circular arc. The
pose written to SUMO is the result, so the driven curvature never exceeds ``1 / min_turn_radius_m`` and
the heading never jumps, whatever the path.

The reference point is the vehicle's centre (a unicycle: the rear-axle offset of a bicycle model is
left out, it changes where on the body the arc is drawn, not the arc's radius).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from adrrt_sumo.lane_path import LanePath

__all__ = ["TrackerParams", "PathTracker", "VERTEX_SPAN_M"]

VERTEX_SPAN_M = 0.5  # a polyline's turn at a vertex is taken as a curve this far either side of it


def _wrap(a: float) -> float:
    return (a + math.pi) % (2 * math.pi) - math.pi


def _frenet(path: LanePath, x: float, y: float, s_hint: float | None, window_m: float) -> tuple[float, float]:
    """(arc length, signed lateral offset) of a point; before the path's start or past its end, against
    the first or last segment's line (the distance to the end point would not be a lateral offset)."""
    s, d = path.local_coordinates(x, y, s_hint=s_hint, window_m=window_m)
    if len(path.s_m) >= 2 and (s <= 1e-9 or s >= path.length_m - 1e-9):
        i = 0 if s <= 1e-9 else len(path.s_m) - 2
        (ax, ay), h = path.xy[i], float(path.heading_rad[i])
        along = (x - ax) * math.cos(h) + (y - ay) * math.sin(h)
        d = -(x - ax) * math.sin(h) + (y - ay) * math.cos(h)
        s = float(path.s_m[i]) + along if (along < 0 or i > 0) else s
    return s, d


def stop_ramp_floor(speed_mps: float, jerk_mps3: float, dt_s: float) -> float:
    """The hardest braking (m/s2, <= 0) from which the deceleration can still ease off to 0, at
    ``jerk_mps3``, before the speed reaches 0: a1 with v0 + a1 dt >= a1^2 / (2 J). Braking to a standstill
    without it ends the deceleration within one step (4.7 m/s2 to 0: a jerk of 41 m/s3, 24 as measured
    on the demo's poses).

    >>> round(stop_ramp_floor(0.8, 20.0, 0.1), 3), round(stop_ramp_floor(10.0, 20.0, 0.1), 2)
    (-4.0, -18.1)
    """
    jdt = jerk_mps3 * dt_s
    return jdt - math.sqrt(jdt * jdt + 2.0 * jerk_mps3 * max(speed_mps, 0.0))


@dataclass(frozen=True)
class TrackerParams:
    """The car's limits and the tracker's gains (m, s, rad).

    ``min_turn_radius_m`` and ``max_lat_accel_mps2`` (at the speed driven) bound the curvature: where the
    path is sharper than that at the ego's speed (a plan made late, the speed profile had no time to brake
    for it), the ego runs wide of it rather than past its limits; ``max_curvature_rate_per_m_s`` is the
    steering rate (curvature per second),
    lower at speed so that the lateral acceleration changes by at most ``max_lat_jerk_mps3``;
    ``lookahead_min_m`` / ``lookahead_time_s`` set the distance over which errors close (critically
    damped); ``max_jerk_mps3`` bounds how fast the acceleration changes, ``emergency_jerk_mps3`` when the
    command is to brake harder than ``comfort_decel_mps2`` and when such braking is released.
    """

    min_turn_radius_m: float = 5.0
    max_lat_accel_mps2: float = 2.5
    max_curvature_rate_per_m_s: float = 0.5
    max_lat_jerk_mps3: float = 5.0
    lookahead_min_m: float = 4.0
    lookahead_time_s: float = 1.5
    max_jerk_mps3: float = 4.0
    emergency_jerk_mps3: float = 20.0
    comfort_decel_mps2: float = 3.0


class PathTracker:
    """The ego's pose (centre, heading), speed and curvature, tracking ``path``. ``s_m`` is the ego's arc
    length on the path (its projection), ``lateral_error_m`` its signed offset (left positive)."""

    def __init__(self, path: LanePath, pose: tuple[float, float, float], speed_mps: float,
                 params: TrackerParams = TrackerParams(), s_hint_m: float | None = None) -> None:
        """``s_hint_m``: where on the path to look for the ego (within 40 m), for a path that passes the
        same place twice."""
        self.p = params
        self.x_m, self.y_m, self.heading_rad = (float(v) for v in pose)
        self.speed_mps = float(speed_mps)
        self.accel_mps2 = 0.0
        self.curvature_per_m = 0.0
        self.path = path
        self.s_m, self.lateral_error_m = _frenet(path, self.x_m, self.y_m, s_hint_m, 40.0)

    def pose(self) -> tuple[float, float, float]:
        """(x, y, heading rad CCW from east) of the ego's centre now."""
        return self.x_m, self.y_m, self.heading_rad

    def commit(self, path: LanePath) -> None:
        """Track a new path (it starts at, or near, the ego's position now)."""
        self.path = path
        self.s_m, self.lateral_error_m = _frenet(path, self.x_m, self.y_m, 0.0, 20.0)

    def lookahead_m(self) -> float:
        return max(self.p.lookahead_min_m, self.p.lookahead_time_s * self.speed_mps)

    def advance(self, accel_mps2: float, dt_s: float, max_speed_mps: float) -> None:
        """One step: the acceleration asked for (jerk-bounded), then one arc at the commanded curvature."""
        p = self.p
        # an emergency brake comes off as fast as it went on: eased off at the comfort jerk, 8 m/s2 takes 2 s
        # to release, in which the ego stopped dead where the command had long asked to speed up again
        # (fkk_in's 4_right.5, braking for a lane jog at 14 m/s, stood still in its junction)
        hard = min(accel_mps2, self.accel_mps2) < -p.comfort_decel_mps2
        jerk = p.emergency_jerk_mps3 if hard else p.max_jerk_mps3
        a = min(max(accel_mps2, self.accel_mps2 - jerk * dt_s), self.accel_mps2 + jerk * dt_s)
        v0 = self.speed_mps
        a = max(a, stop_ramp_floor(v0, p.emergency_jerk_mps3, dt_s))  # a stop eases off the brake in time
        v1 = min(max(0.0, v0 + a * dt_s), max_speed_mps)
        v1 = 0.0 if v1 < 1e-6 else v1  # the ramp's last step leaves a rounding error, not a crawl
        self.accel_mps2 = (v1 - v0) / dt_s
        self.speed_mps = v1
        ds = 0.5 * (v0 + v1) * dt_s
        if ds <= 0.0:
            return
        kappa = self._curvature(ds, dt_s)
        self.curvature_per_m = kappa
        h0 = self.heading_rad
        h1 = h0 + kappa * ds
        if abs(kappa * ds) > 1e-9:
            self.x_m += (math.sin(h1) - math.sin(h0)) / kappa
            self.y_m -= (math.cos(h1) - math.cos(h0)) / kappa
        else:
            self.x_m += ds * math.cos(h0 + 0.5 * kappa * ds)
            self.y_m += ds * math.sin(h0 + 0.5 * kappa * ds)
        self.heading_rad = _wrap(h1)
        self.s_m, self.lateral_error_m = _frenet(self.path, self.x_m, self.y_m, self.s_m, 10.0 + ds)

    def _curvature(self, ds: float, dt_s: float) -> float:
        """The curvature for the next ``ds`` metres: feed-forward plus error feedback, bounded."""
        p, path = self.p, self.path
        k_max = 1.0 / p.min_turn_radius_m
        s = self.s_m
        beyond = s >= path.length_m - 1e-9
        if beyond:  # past the path's end (the destination reached at speed): straight on
            k_ff, h_path, e = 0.0, float(path.heading_rad[-1]), 0.0
        else:
            h_path = self._path_heading(s)
            k_ff = self._path_curvature(s, s + ds)
            e = self.lateral_error_m
        look = self.lookahead_m()
        herr = _wrap(self.heading_rad - h_path)
        k_fb = -(2.0 / look) * math.sin(herr) - e / (look * look)
        v = max(ds / dt_s, self.speed_mps, 1e-3)  # the step's own speed: braking, it exceeds the end speed
        k_lat = p.max_lat_accel_mps2 / (v * v)
        bound = min(k_max, k_lat)
        k = min(max(k_ff + k_fb, -bound), bound)
        rate = min(p.max_curvature_rate_per_m_s, p.max_lat_jerk_mps3 / (v * v)) * dt_s
        return min(max(k, self.curvature_per_m - rate), self.curvature_per_m + rate)

    def _path_heading(self, s: float) -> float:
        """The path's heading at ``s`` as ``_path_curvature`` turns it: a segment's own heading, ramping
        through each vertex's turn over its span (``_vertex_span``). A path the loop commits starts at the
        ego, mid-curve: the first chord's heading leads the curve's tangent there by half its turn, and
        that lead biased the feedback the same way at every step."""
        sv, hv = self.path.s_m, self.path.heading_rad
        n = len(sv)
        if n < 3:
            return float(hv[0])
        j = min(max(int(np.searchsorted(sv, s, side="left")), 1), n - 2)  # the vertex at or after s
        if j > 1 and s - sv[j - 1] < sv[j] - s:
            j -= 1  # the nearer one
        span = self._vertex_span(j)
        if span is None or not span[0] <= s <= span[1]:
            seg = min(max(int(np.searchsorted(sv, s, side="right")) - 1, 0), n - 2)
            return float(hv[seg])
        _, _, turn, half = span
        return float(hv[j - 1]) + turn * (s - (sv[j] - half)) / (2.0 * half)

    def _path_curvature(self, s0: float, s1: float) -> float:
        """The path's mean signed curvature over [``s0``, ``s1``]: each vertex's turn spread over its span
        (``_vertex_span``), integrated over the stretch the step drives. Sampled at one point instead, a
        step that falls between two vertices' spans turns by nothing: on a path replanned every step,
        whose first vertex lay beyond the step's middle, the ego drove a whole left turn on error feedback
        alone and ran 1.4 m wide into the lane beside it (fkk_in's double left turn at gneJ21, 4_left0.16
        seed 1)."""
        sv = self.path.s_m
        n = len(sv)
        if n < 3 or s1 <= s0:
            return 0.0
        lo = max(int(np.searchsorted(sv, s0 - VERTEX_SPAN_M, side="left")), 1)
        hi = min(int(np.searchsorted(sv, s1 + VERTEX_SPAN_M, side="right")), n - 1)
        total = 0.0
        for j in range(lo, hi):
            span = self._vertex_span(j)
            if span is not None:
                inside = min(s1, span[1]) - max(s0, span[0])
                if inside > 0.0:
                    total += span[2] * inside / (2.0 * span[3])
        return total / (s1 - s0)

    def _vertex_span(self, j: int) -> tuple[float, float, float, float] | None:
        """(start, end, turn rad, half m) of inner vertex ``j``'s turn: spread over ``half`` either side of
        it (``VERTEX_SPAN_M``, or the half segments when shorter), the heading ramping from ``j - half``
        at ``turn / (2 half)``; the first vertex's span reaches back to the path's start when the first segment is
        no longer than a span (a path the loop commits begins at the ego, mid-curve: its first stretch
        turns as its first vertex). None for a vertex with no span (a zero-length segment beside it)."""
        sv, hv = self.path.s_m, self.path.heading_rad
        half = min(VERTEX_SPAN_M, 0.5 * (sv[j] - sv[j - 1]), 0.5 * (sv[j + 1] - sv[j]))
        if half <= 1e-9:
            return None
        start = sv[0] if j == 1 and sv[1] - sv[0] <= 2.0 * VERTEX_SPAN_M + 1e-9 else sv[j] - half
        return start, sv[j] + half, _wrap(float(hv[j] - hv[j - 1])), half
