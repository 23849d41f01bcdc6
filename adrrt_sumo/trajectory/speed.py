"""Longitudinal control along the driven path: IDM towards the lane's speed limit, behind the leaders
in the ego's corridor, short of the point where the right-of-way decision (``decision.right_of_way``) says
it yields, stopping at red lights, and capped so that every curve ahead can be reached at the
lateral-acceleration bound."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from adrrt_sumo.obstacles.obstacle_set import ObstacleSet
from adrrt_sumo.lane_path import LanePath

__all__ = ["IDM", "Leader", "SpeedParams", "LongitudinalController"]


@dataclass(frozen=True)
class IDM:
    """Treiber's IDM. Units: m, s, m/s, m/s^2."""

    max_accel_mps2: float = 2.0
    comfort_decel_mps2: float = 3.0
    min_gap_m: float = 2.5
    time_headway_s: float = 1.3
    delta: float = 4.0
    max_decel_mps2: float = 8.0

    def accel(self, v: float, v_desired: float, gap_m: float | None = None, leader_speed_mps: float = 0.0) -> float:
        """Acceleration for speed ``v`` behind a leader ``gap_m`` ahead (None: free road).

        >>> IDM().accel(0.0, 10.0), round(IDM().accel(10.0, 10.0, 5.0, 0.0), 3)
        (2.0, -8.0)
        """
        v0 = max(v_desired, 0.1)
        free = 1.0 - (max(v, 0.0) / v0) ** self.delta
        inter = 0.0
        if gap_m is not None:
            dv = v - leader_speed_mps
            s_star = self.min_gap_m + max(0.0, v * self.time_headway_s + v * dv /
                                          (2 * math.sqrt(self.max_accel_mps2 * self.comfort_decel_mps2)))
            inter = (s_star / max(gap_m, 0.1)) ** 2
        a = self.max_accel_mps2 * (free - inter)
        return max(-self.max_decel_mps2, a)


@dataclass(frozen=True)
class Leader:
    """A vehicle in the ego's corridor ahead: its centre's arc length on the ego's path, its length,
    and its speed along the path."""

    id: str
    s_m: float
    length_m: float
    speed_mps: float


@dataclass(frozen=True)
class SpeedParams:
    """Units: m, s, m/s^2.

    Leaders: vehicles between ``leader_behind_m`` behind and ``leader_ahead_m`` ahead whose centre is
    within half the two widths plus ``leader_lateral_margin_m`` of the path. Lights: looked at within
    ``light_range_m``; the ego stops
    ``stop_before_m`` short of the line. Curves: looked at over the braking distance plus
    ``curve_extra_m``; the deceleration that brings the speed down to each point's bound is applied
    as such (IDM alone lets the speed overshoot a lower desired speed), planned to start
    ``brake_onset_s`` late (the jerk bound ramps the braking up). A junction line's lower speed is
    braked for from when it needs ``line_onset_mps2`` (as SUMO's drivers slow for a minor link).
    """

    leader_behind_m: float = 2.0
    leader_ahead_m: float = 90.0
    leader_lateral_margin_m: float = 0.2
    leader_search_m: float = 30.0
    light_range_m: float = 120.0
    stop_before_m: float = 1.0
    curve_extra_m: float = 15.0
    brake_onset_s: float = 0.4
    line_onset_mps2: float = 2.0


class LongitudinalController:
    """The ego's acceleration each step (see the module docstring); the ego is ``length_m`` x
    ``width_m`` with the given limits."""

    def __init__(self, *, length_m: float, width_m: float, max_accel_mps2: float, comfort_decel_mps2: float,
                 max_lat_accel_mps2: float, params: SpeedParams = SpeedParams()) -> None:
        self.idm = IDM(max_accel_mps2=max_accel_mps2, comfort_decel_mps2=comfort_decel_mps2)
        self.length_m = length_m
        self.width_m = width_m
        self.comfort_decel_mps2 = comfort_decel_mps2
        self.max_lat_accel_mps2 = max_lat_accel_mps2
        self.p = params

    def leaders(self, path: LanePath, s_m: float, vehicles) -> list[Leader]:
        """Vehicles in the ego's corridor ahead of arc length ``s_m`` on ``path``."""
        out = []
        if not vehicles:
            return out
        cx, cy, ch = path.pose_at(s_m)
        p = self.p
        # a vehicle farther from every segment its search window can hold than a leader may be is none
        near = path.distances_to(np.array([(v.x_m, v.y_m) for v in vehicles]), s_m - p.leader_behind_m -
                                 p.leader_search_m, s_m + p.leader_ahead_m + p.leader_search_m)
        for v, dist in zip(vehicles, near):
            lateral_max = 0.5 * (self.width_m + v.width_m) + p.leader_lateral_margin_m
            if dist > lateral_max + 1e-6:
                continue
            rel = (v.x_m - cx) * math.cos(ch) + (v.y_m - cy) * math.sin(ch)
            if rel < -p.leader_behind_m or rel > p.leader_ahead_m:
                continue
            s, d = path.local_coordinates(v.x_m, v.y_m, s_hint=s_m + rel, window_m=p.leader_search_m)
            if s <= s_m or abs(d) > lateral_max:
                continue
            _, _, ph = path.pose_at(s)
            out.append(Leader(v.id, s, v.length_m, v.speed_mps * math.cos(v.heading_rad - ph)))
        return out

    def curve_cap(self, path: LanePath, s_m: float, speed_mps: float) -> float:
        """Highest speed from which every point ahead can be reached at its lateral-acceleration bound
        with comfortable braking: min over points i of sqrt(v_i^2 + 2 b d_i)."""
        b = self.comfort_decel_mps2
        reach = speed_mps ** 2 / (2 * b) + self.p.curve_extra_m
        m = (path.s_m >= s_m) & (path.s_m <= s_m + reach)
        if not m.any():
            return math.inf
        k = np.maximum(path.curvature_per_m[m], path.driven_curvature_per_m[m])  # the sharper of the two
        d = path.s_m[m] - s_m
        v_curve = np.sqrt(self.max_lat_accel_mps2 / np.maximum(k, 1e-9))
        return float(np.min(np.sqrt(v_curve ** 2 + 2 * b * d)))

    def curve_decel(self, path: LanePath, s_m: float, speed_mps: float) -> float:
        """The deceleration (m/s^2, <= 0) that brings the speed to the lateral-acceleration bound of every
        point ahead by the time it is reached (0 when none needs braking)."""
        v = speed_mps
        reach = v ** 2 / (2 * self.comfort_decel_mps2) + self.p.curve_extra_m
        m = (path.s_m >= s_m) & (path.s_m <= s_m + reach)
        if not m.any():
            return 0.0
        k = np.maximum(path.curvature_per_m[m], path.driven_curvature_per_m[m])
        d = np.maximum(path.s_m[m] - s_m - v * self.p.brake_onset_s, 0.5)
        v_curve2 = self.max_lat_accel_mps2 / np.maximum(k, 1e-9)
        return float(min(np.min((v_curve2 - v * v) / (2 * d)), 0.0))

    def next_stop_line(self, stop_lines, s_route_m: float):
        """(the next of the ``StopLine``s, in route order, that the ego's front has not passed by more than
        half a metre, the distance from its front to it), or None."""
        for stop in stop_lines:
            dist = stop.s_m - s_route_m - self.length_m / 2
            if dist >= -0.5:
                return stop, dist
        return None

    def red_light_gap(self, stop_lines, obstacles: ObstacleSet, s_route_m: float, speed_mps: float) -> float | None:
        """Distance from the ego's front to the next stop line (``StopLine``s in route order) whose light
        says stop (red, or amber when the ego can still stop comfortably), else None."""
        nxt = self.next_stop_line(stop_lines, s_route_m)
        if nxt is None or nxt[1] > self.p.light_range_m:
            return None
        stop, dist = nxt
        c = obstacles.signal(stop.tls_id, stop.link_index)
        if c in "rRu" or (c in "yY" and dist > speed_mps * speed_mps / (2 * self.comfort_decel_mps2)):
            return max(dist, 0.0)
        return None

    def accel(self, path: LanePath, s_m: float, speed_mps: float, v_limit_mps: float, leaders: list[Leader],
              gap_m: float, conflict_m: float | None, stop_gap_m: float | None,
              curvature_now_per_m: float = 0.0, line: tuple[float, float] | None = None,
              conflict_speed_mps: float = 0.0) -> float:
        """The acceleration (m/s^2): IDM towards min(limit, curve cap) behind the nearest leader
        (``gap_m`` to it), no more than IDM short of a conflict (behind it as behind a leader at
        ``conflict_speed_mps``, its speed along the path), a constant deceleration that ends
        ``stop_before_m`` before a red light's stop line, and one that brings the speed down to
        ``line``'s (gap m, speed m/s; speed 0: a stop like a red light's; a lower speed from when it
        needs more than ``line_onset_mps2``)."""
        v = speed_mps
        v_des = min(v_limit_mps, self.curve_cap(path, s_m, v))
        lead = min(leaders, key=lambda l: l.s_m) if leaders else None
        a = self.idm.accel(v, v_des, None if lead is None else gap_m, 0.0 if lead is None else lead.speed_mps)
        brake = self.curve_decel(path, s_m, v)
        if brake < 0.0:
            a = min(a, max(brake, -self.idm.max_decel_mps2))
        k_now = abs(curvature_now_per_m)
        if k_now > 1e-9 and v * v * k_now > self.max_lat_accel_mps2:  # turning now too fast: brake, comfortably
            a = min(a, -self.comfort_decel_mps2)
        if conflict_m is not None:  # a vehicle predicted to cross or merge into the path: stay short of it
            a = min(a, self.idm.accel(v, v_des, conflict_m, conflict_speed_mps))
        if line is not None:
            a = self._line_accel(a, v, *line)
        if stop_gap_m is not None:
            # a constant deceleration that ends at the stop line, or IDM's hardest braking when closer
            sb = self.p.stop_before_m
            need = -v ** 2 / (2 * max(stop_gap_m - sb, 0.1)) if stop_gap_m > sb + 0.5 else -self.idm.max_decel_mps2
            a = min(a, max(need, -self.idm.max_decel_mps2)) if v > 0.05 else min(a, 0.0)
        return a

    def _line_accel(self, a: float, v: float, gap_m: float, speed_mps: float) -> float:
        """``a`` capped so that the speed is down to ``speed_mps`` ``gap_m`` ahead (0: stopped
        ``stop_before_m`` short of it) at a constant deceleration."""
        sb = self.p.stop_before_m if speed_mps <= 0.0 else 0.0
        if speed_mps <= 0.0 and v <= 0.05:
            return min(a, 0.0)
        if v <= speed_mps:
            return a
        room = gap_m - sb
        if speed_mps > 0.0 and room <= 0.5:
            return min(a, 0.0)  # at the point already, a little fast: no faster
        need = (speed_mps ** 2 - v ** 2) / (2 * room) if room > 0.5 else -self.idm.max_decel_mps2
        if speed_mps > 0.0 and need >= -self.p.line_onset_mps2:
            return a  # slowing to a speed starts late; a stop starts at once, as at a red light
        return min(a, max(need, -self.idm.max_decel_mps2))
