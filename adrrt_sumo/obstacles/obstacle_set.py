"""What the ego perceives at one instant, as a frozen value: the other vehicles (centre, heading,
size, speed, lane), the drivable area along its route, and what the route's traffic lights show.

Every obstacle source (live SUMO traffic in ``adrrt_sumo.sim.traffic_view``, scripted traffic in
``adrrt_sumo.obstacles.synthetic``) hands over an ``ObstacleSet``; the maneuver, planning and speed
stages read nothing else about the world.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Protocol

import shapely

from adrrt_sumo.geometry import box, box_corners
from adrrt_sumo.obstacles.drivable import DrivableArea

__all__ = ["VehicleState", "ObstacleSet", "ObstacleSource", "LaneLines"]


class LaneLines(Protocol):
    """Where a lane runs: its centre line by SUMO lane id (``network.lane_graph.LaneGraph`` is one)."""

    def line_of(self, lane_id: str) -> shapely.LineString: ...


@dataclass(frozen=True)
class VehicleState:
    """One other road user, at its centre, heading in radians CCW from east; ``lane_id`` empty when
    unknown; ``lane_pos_m``: its front's position on that lane (SUMO's); ``accel_mps2``: its
    acceleration in the last step (0 when unknown); ``kind``: ``"vehicle"`` (bicycles too) or
    ``"pedestrian"`` (a walking person of SUMO's, whose id is ``person:`` and SUMO's; its lane is a
    sidewalk, a crossing or a walking area, and its prediction goes straight on, never along a lane);
    ``next_edge``: a pedestrian's next edge on a walking area (SUMO's ``person.getNextEdge``: the
    crossing it is about to use, if any), else empty."""

    id: str
    x_m: float
    y_m: float
    heading_rad: float
    length_m: float
    width_m: float
    speed_mps: float
    lane_id: str = ""
    lane_pos_m: float = 0.0
    accel_mps2: float = 0.0
    kind: str = "vehicle"
    next_edge: str = ""

    @property
    def pedestrian(self) -> bool:
        return self.kind == "pedestrian"

    def footprint(self, grow_length_m: float = 0.0, grow_width_m: float = 0.0) -> shapely.Polygon:
        return box(self.x_m, self.y_m, self.heading_rad, self.length_m + grow_length_m, self.width_m + grow_width_m)

    def predicted(self, horizon_s: float, lanes: LaneLines | None, grow_length_m: float = 0.0,
                  accel_mps2: float = 0.0) -> shapely.Polygon:
        """The region it may cover within ``horizon_s`` at its current speed (plus ``accel_mps2`` of
        acceleration), following its lane's centre line when the lane is known (the hull of its boxes at
        0, H/2 and H)."""
        travel = self.travel_m(horizon_s, accel_mps2)
        if travel <= 0.05:
            return self.footprint(grow_length_m)
        poses = [(self.x_m, self.y_m, self.heading_rad)]
        line, s0, _ = self._lane_facts(lanes)
        for frac in (0.5, 1.0):
            if line is not None:
                if s0 + frac * travel <= line.length:
                    p = line.interpolate(s0 + frac * travel)
                    q = line.interpolate(min(line.length, s0 + frac * travel + 0.5))
                    h = math.atan2(q.y - p.y, q.x - p.x) if q.distance(p) > 1e-6 else self.heading_rad
                    poses.append((p.x, p.y, h))
                    continue
            poses.append((self.x_m + frac * travel * math.cos(self.heading_rad),
                          self.y_m + frac * travel * math.sin(self.heading_rad), self.heading_rad))
        corners = [c for cx, cy, h in poses for c in box_corners(cx, cy, self.length_m + grow_length_m,
                                                                 self.width_m, h)]
        return shapely.convex_hull(shapely.multipoints(corners))  # the hull of the boxes' union

    def travel_m(self, horizon_s: float, accel_mps2: float = 0.0) -> float:
        """How far it goes within ``horizon_s`` at its speed plus ``accel_mps2``."""
        return self.speed_mps * horizon_s + 0.5 * accel_mps2 * horizon_s ** 2

    def _lane_facts(self, lanes: LaneLines | None) -> tuple[shapely.LineString | None, float, float]:
        """Its lane's centre line, the arc length of its centre's projection on it and the centre's
        distance to it (None, 0, 0 when the lane is unknown); remembered for the last lane graph asked
        about."""
        cached = self.__dict__.get("_lane_cache")
        if cached is not None and cached[0] is lanes:
            return cached[1:]
        facts = self._project_on_lane(lanes)
        self.__dict__["_lane_cache"] = (lanes, *facts)  # a value, not state: the same answer each time
        return facts

    def __getstate__(self) -> dict:
        """Pickled without the lane cache (it holds the lanes it was asked about): a plain record."""
        return {k: v for k, v in self.__dict__.items() if k != "_lane_cache"}

    def _project_on_lane(self, lanes: LaneLines | None) -> tuple[shapely.LineString | None, float, float]:
        if lanes is None or not self.lane_id or self.kind == "pedestrian":
            return None, 0.0, 0.0
        try:
            line = lanes.line_of(self.lane_id)
        except (KeyError, IndexError, ValueError, shapely.errors.GEOSException):
            return None, 0.0, 0.0
        if len(line.coords) < 2:
            return None, 0.0, 0.0
        centre = shapely.Point(self.x_m, self.y_m)
        return line, line.project(centre), line.distance(centre)

    def predicted_reach_m(self, horizon_s: float, lanes: LaneLines | None, grow_length_m: float = 0.0,
                          accel_mps2: float = 0.0) -> float:
        """An upper bound on how far from its centre ``predicted`` reaches: its travel (a chord is no
        longer than its arc), its distance to its lane, and half its box's diagonal."""
        travel = self.travel_m(horizon_s, accel_mps2)
        lateral = 0.0
        if travel > 0.05:
            lateral = self._lane_facts(lanes)[2]
        return max(travel, 0.0) + lateral + 0.5 * math.hypot(self.length_m + grow_length_m, self.width_m)


@dataclass(frozen=True, eq=False)
class ObstacleSet:
    """The world around the ego at ``time_s``.

    ``vehicles``: the other vehicles within the perception radius. ``drivable``: where the ego may drive
    (None when nothing plans, as for SUMO's own driver). ``signals``: traffic-light id -> SUMO's state
    string (one character per controlled link: r/R/u stop, y/Y amber, g/G/s/o/O go) for the lights on
    the route.
    """

    time_s: float
    vehicles: tuple[VehicleState, ...] = ()
    drivable: DrivableArea | None = None
    signals: Mapping[str, str] = field(default_factory=lambda: MappingProxyType({}))

    def signal(self, tls_id: str, link_index: int) -> str:
        """The state character of one controlled link ("G" when the light or link is unknown)."""
        state = self.signals.get(tls_id, "")
        return state[link_index] if 0 <= link_index < len(state) else "G"


class ObstacleSource(Protocol):
    """Anything that can say what the world looks like now."""

    def snapshot(self, time_s: float) -> ObstacleSet: ...
