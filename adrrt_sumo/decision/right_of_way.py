"""Right of way: whom the ego yields to on its path ahead, and where it must be able to stop for them.

A ``RightOfWay`` policy sees plain values only: the ego on its committed path (``EgoOnPath``), the other
vehicles as the step's snapshot has them, the ids of its leaders (followed by the speed controller,
so not conflicts) and the states of the lights on its route (id -> SUMO's state string). It answers with a ``Yield``: the distance (m) from the ego's front to the first point of
its path another vehicle may occupy, and the ids it yields to.

- ``GeometricRightOfWay`` (the first policy): every vehicle whose predicted region over a short horizon
  touches the path ahead is a conflict, except those behind the ego: in its own lane they follow it, and
  in a lane the path moves into they let it in if they can follow it there (SUMO's drivers' safe gap:
  ``follower_gap_m``); one closing in too fast for that is waited for, as a lane-changing driver does.
- ``FleetRightOfWay`` wraps a policy for a fleet of automated vehicles: an automated vehicle that yielded to
  this one at the last step, and departed later, is no conflict (two of them yielding to each other would
  wait forever). The ``YieldLedger`` it reads is committed once per step, after every vehicle decided, so no
  decision depends on the order in which the vehicles are stepped.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np
import shapely

from adrrt_sumo.geometry import in_frame, segments_distance
from adrrt_sumo.lane_path import LanePath
from adrrt_sumo.obstacles.obstacle_set import LaneLines, VehicleState

__all__ = ["EgoOnPath", "Yield", "RightOfWay", "ConflictParams", "follower_gap_m", "GeometricRightOfWay",
           "YieldLedger", "FleetRightOfWay"]


@dataclass(frozen=True)
class EgoOnPath:
    """The ego at arc length ``s_m`` of ``path`` (its centre), driving at ``speed_mps``; ``s_route_m``:
    its centre's progress along its route's reference (None: unknown, no junction rule applies)."""

    vehicle_id: str
    path: LanePath
    s_m: float
    speed_mps: float
    length_m: float
    width_m: float
    comfort_decel_mps2: float
    s_route_m: float | None = None


@dataclass(frozen=True)
class Yield:
    """``gap_m``: from the ego's front to the first point of its path it yields at (None: no conflict);
    ``to``: the vehicles it yields to; ``line_m``: from the ego's front to a junction's stop line (or
    a point before it) that it must reach at no more than ``line_speed_mps`` (0: stop there; None: no
    line); ``gap_speed_mps``: the speed along the ego's path there of the vehicle that sets ``gap_m`` (0
    for one that crosses it or comes the other way): one cutting in ahead is followed as a leader, not
    braked for as if it stood there."""

    gap_m: float | None = None
    to: frozenset[str] = frozenset()
    line_m: float | None = None
    line_speed_mps: float = 0.0
    gap_speed_mps: float = 0.0


class RightOfWay(Protocol):
    """Whom the ego yields to, and where."""

    def decide(self, ego: EgoOnPath, vehicles: Sequence[VehicleState], leader_ids: set[str],
               signals: Mapping[str, str] | None = None) -> Yield: ...


@dataclass(frozen=True)
class ConflictParams:
    """The path within the ego's reach (``horizon_s`` at its speed, its braking distance and ``extra_m``)
    against each other vehicle's predicted region over ``horizon_s`` (at up to ``accel_mps2``; a
    pedestrian's over ``pedestrian_horizon_s`` at its speed: it steps off a kerb within a stride, so the
    ego must see it coming from farther than a car's short horizon shows), for the
    vehicles within that reach plus ``search_m`` of the ego; a vehicle behind the ego in another lane lets
    it in with ``follower_gap_m`` at ``follower_headway_s`` and ``follower_decel_mps2`` (m, s, m/s^2)."""

    horizon_s: float = 1.5
    pedestrian_horizon_s: float = 3.0
    extra_m: float = 8.0
    search_m: float = 15.0
    accel_mps2: float = 1.5
    follower_headway_s: float = 1.0
    follower_decel_mps2: float = 4.5


def follower_gap_m(follower_speed_mps: float, ego_speed_mps: float, headway_s: float = 1.0,
                   decel_mps2: float = 4.5) -> float:
    """The gap (m, its front to the ego's rear) a vehicle behind needs to follow the ego, should the ego
    cut in ahead of it: its headway at its speed plus the braking it needs to come down to the ego's
    speed (SUMO's secure gap, at SUMO's default deceleration).

    >>> follower_gap_m(16.0, 11.0), follower_gap_m(10.0, 12.0)
    (31.0, 10.0)
    """
    closing = max(0.0, follower_speed_mps ** 2 - ego_speed_mps ** 2) / (2.0 * decel_mps2)
    return follower_speed_mps * headway_s + closing


class GeometricRightOfWay:
    """Yield to every vehicle (not a leader, not behind the ego) whose predicted region meets the path
    ahead; ``lanes`` gives the other vehicles' lane lines (their predictions follow them)."""

    def __init__(self, lanes: LaneLines | None, params: ConflictParams = ConflictParams()) -> None:
        self.lanes = lanes
        self.p = params

    def decide(self, ego: EgoOnPath, vehicles: Sequence[VehicleState], leader_ids: set[str],
               signals: Mapping[str, str] | None = None) -> Yield:
        path, s_m, speed, p = ego.path, ego.s_m, ego.speed_mps, self.p
        cx, cy, ch = path.pose_at(s_m)
        front = s_m + ego.length_m / 2
        reach = speed * p.horizon_s + speed ** 2 / (2 * ego.comfort_decel_mps2) + p.extra_m
        ahead = path.piece(front, front + reach)
        if len(ahead) < 2:
            return Yield()
        near = [v for v in vehicles if v.id not in leader_ids and
                math.hypot(v.x_m - cx, v.y_m - cy) <= reach + p.search_m]
        if not near:
            return Yield()
        line = shapely.LineString(ahead)
        best, best_speed, hits = None, 0.0, []
        centres_to_path = segments_distance(ahead, np.array([(v.x_m, v.y_m) for v in near]))
        for v, to_path in zip(near, centres_to_path):
            rel, left = in_frame(v.x_m, v.y_m, cx, cy, ch)
            if rel < -ego.length_m / 2 and self._lets_in(v, rel, abs(left), ego):
                continue
            first = self._first_contact(line, v, to_path, ego.width_m)
            if first is not None:
                hits.append(v.id)
                if best is None or first < best:
                    along = 0.0 if v.pedestrian else \
                        v.speed_mps * math.cos(v.heading_rad - path.pose_at(front + first)[2])
                    best, best_speed = first, max(along, 0.0)
        return Yield(best, frozenset(hits), gap_speed_mps=best_speed)

    def _lets_in(self, v: VehicleState, rel_m: float, lateral_m: float, ego: EgoOnPath) -> bool:
        """Whether ``v``, behind the ego (``rel_m`` along its heading from its centre, ``lateral_m`` beside
        it), need not be yielded to: in the ego's lane it follows; beside it, it can follow the ego should
        the path move into its lane (if the path does not, its region never meets the path anyway). A
        vehicle beside the ego whose front is level with the ego's rear or ahead of it is at a gap below
        0: never let in."""
        if lateral_m < (ego.width_m + v.width_m) / 2:
            return True  # a follower in its lane
        gap = -rel_m - ego.length_m / 2 - v.length_m / 2
        return gap >= follower_gap_m(v.speed_mps, ego.speed_mps, self.p.follower_headway_s,
                                     self.p.follower_decel_mps2)

    def _first_contact(self, line: shapely.LineString, v: VehicleState, to_path_m: float,
                       width_m: float) -> float | None:
        """Arc length along ``line`` of the first point that ``v``'s predicted region, widened by half the
        ego's width, covers (None: it covers none)."""
        horizon, accel = (self.p.pedestrian_horizon_s, 0.0) if v.pedestrian else (self.p.horizon_s, self.p.accel_mps2)
        # the region lies within its reach of its centre: a vehicle farther from the path cannot touch it
        bound = v.predicted_reach_m(horizon, self.lanes, accel_mps2=accel) + width_m / 2
        if to_path_m > bound + 1e-6:
            return None
        predicted = v.predicted(horizon, self.lanes, accel_mps2=accel)
        if line.distance(predicted) > width_m / 2 + 1e-9:  # the buffer below lies within that distance
            return None
        hit = line.intersection(shapely.buffer(predicted, width_m / 2))
        if hit.is_empty:
            return None
        return min(line.project(shapely.Point(c)) for g in getattr(hit, "geoms", [hit]) for c in g.coords)


@dataclass
class YieldLedger:
    """Whom each automated vehicle of a fleet yielded to at the last step, and its rank (lower: departed
    earlier, the right of way). ``record`` collects this step's decisions; ``commit`` makes them the last
    step's, once every vehicle has decided."""

    rank: dict[str, int] = field(default_factory=dict)
    _last: dict[str, frozenset[str]] = field(default_factory=dict)
    _now: dict[str, frozenset[str]] = field(default_factory=dict)
    _left: set[str] = field(default_factory=set)

    def gives_way(self, other: str, me: str) -> bool:
        """Whether the automated vehicle ``other`` yielded to ``me`` at the last step and ``me`` has the
        right of way over it (False when ``other`` is not automated)."""
        return me in self._last.get(other, ()) and self.rank.get(me, math.inf) < self.rank.get(other, math.inf)

    def record(self, vehicle_id: str, yielded_to: frozenset[str]) -> None:
        self._now[vehicle_id] = yielded_to

    def leave(self, vehicle_id: str) -> None:
        self._left.add(vehicle_id)

    def commit(self) -> None:
        self._last.update(self._now)
        for vid in self._left:
            self._last.pop(vid, None)
        self._now, self._left = {}, set()

    def last(self) -> Mapping[str, frozenset[str]]:
        return dict(self._last)


class FleetRightOfWay:
    """``base``'s decision among the vehicles that do not give way to the ego by the fleet's ``ledger``."""

    def __init__(self, base: RightOfWay, ledger: YieldLedger) -> None:
        self.base, self.ledger = base, ledger

    def decide(self, ego: EgoOnPath, vehicles: Sequence[VehicleState], leader_ids: set[str],
               signals: Mapping[str, str] | None = None) -> Yield:
        candidates = [v for v in vehicles if not self.ledger.gives_way(v.id, ego.vehicle_id)]
        return self.base.decide(ego, candidates, leader_ids, signals)
