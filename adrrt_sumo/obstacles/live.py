"""Live SUMO traffic as obstacles: vehicles around the ego (a context subscription) as oriented boxes,
predicted along their lanes, and the drivable area along the ego's route.

Angles: SUMO reports degrees clockwise from north and the front bumper's position; everything here is
the vehicle's centre and radians counter-clockwise from east.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import shapely

from adrrt_sumo.network.lane_graph import LaneGraph

__all__ = ["VehicleState", "sumo_to_centre", "centre_to_sumo", "TrafficView", "DrivableArea", "box"]

_VARS = None


def box(cx: float, cy: float, heading_rad: float, length_m: float, width_m: float) -> shapely.Polygon:
    c, s = math.cos(heading_rad), math.sin(heading_rad)
    hl, hw = length_m / 2, width_m / 2
    return shapely.Polygon([(cx + c * dx - s * dy, cy + s * dx + c * dy)
                            for dx, dy in ((-hl, -hw), (hl, -hw), (hl, hw), (-hl, hw))])


def sumo_to_centre(front_x: float, front_y: float, angle_deg: float, length_m: float) -> tuple[float, float, float]:
    """SUMO front bumper + navigation angle -> (centre x, centre y, heading rad CCW from east)."""
    heading = math.radians(90.0 - angle_deg)
    return (front_x - 0.5 * length_m * math.cos(heading), front_y - 0.5 * length_m * math.sin(heading), heading)


def centre_to_sumo(cx: float, cy: float, heading_rad: float, length_m: float) -> tuple[float, float, float]:
    """Centre + heading -> (front bumper x, y, navigation angle in degrees clockwise from north)."""
    fx = cx + 0.5 * length_m * math.cos(heading_rad)
    fy = cy + 0.5 * length_m * math.sin(heading_rad)
    return fx, fy, (90.0 - math.degrees(heading_rad)) % 360.0


@dataclass(frozen=True)
class VehicleState:
    """One other vehicle, at its centre, heading in radians CCW from east."""

    id: str
    x_m: float
    y_m: float
    heading_rad: float
    length_m: float
    width_m: float
    speed_mps: float
    lane_id: str
    lane_pos_m: float

    def footprint(self, grow_length_m: float = 0.0, grow_width_m: float = 0.0) -> shapely.Polygon:
        return box(self.x_m, self.y_m, self.heading_rad, self.length_m + grow_length_m, self.width_m + grow_width_m)

    def predicted(self, horizon_s: float, lane_graph: LaneGraph | None, grow_length_m: float = 0.0,
                  accel_mps2: float = 0.0) -> shapely.Polygon:
        """The region it may cover within ``horizon_s`` at its current speed (plus ``accel_mps2`` of
        acceleration), following its lane's centre line when the lane is known (the hull of its boxes at
        0, H/2 and H)."""
        travel = self.speed_mps * horizon_s + 0.5 * accel_mps2 * horizon_s ** 2
        boxes = [self.footprint(grow_length_m)]
        if travel > 0.05:
            shape = None
            if lane_graph is not None and self.lane_id:
                try:
                    shape = lane_graph.shape_of(self.lane_id)
                except (KeyError, IndexError, ValueError):
                    shape = None
            for frac in (0.5, 1.0):
                if shape is not None and len(shape) >= 2:
                    line = shapely.LineString(shape)
                    s0 = line.project(shapely.Point(self.x_m, self.y_m))
                    if s0 + frac * travel <= line.length:
                        p = line.interpolate(s0 + frac * travel)
                        q = line.interpolate(min(line.length, s0 + frac * travel + 0.5))
                        h = math.atan2(q.y - p.y, q.x - p.x) if q.distance(p) > 1e-6 else self.heading_rad
                        boxes.append(box(p.x, p.y, h, self.length_m + grow_length_m, self.width_m))
                        continue
                boxes.append(box(self.x_m + frac * travel * math.cos(self.heading_rad),
                                 self.y_m + frac * travel * math.sin(self.heading_rad), self.heading_rad,
                                 self.length_m + grow_length_m, self.width_m))
        return shapely.union_all(boxes).convex_hull if len(boxes) > 1 else boxes[0]


class TrafficView:
    """A context subscription around the ego: every step, the other vehicles within ``radius_m``."""

    def __init__(self, traci, ego_id: str, radius_m: float) -> None:
        tc = traci.constants
        self._vars = [tc.VAR_POSITION, tc.VAR_ANGLE, tc.VAR_LENGTH, tc.VAR_WIDTH, tc.VAR_SPEED, tc.VAR_LANE_ID,
                      tc.VAR_LANEPOSITION]
        self._traci = traci
        self.ego_id = ego_id
        traci.vehicle.subscribeContext(ego_id, tc.CMD_GET_VEHICLE_VARIABLE, radius_m, self._vars)

    def read(self) -> list[VehicleState]:
        out = []
        data = self._traci.vehicle.getContextSubscriptionResults(self.ego_id) or {}
        p, a, ln, w, v, lane, lpos = self._vars
        for vid, d in data.items():
            if vid == self.ego_id:
                continue
            cx, cy, h = sumo_to_centre(d[p][0], d[p][1], d[a], d[ln])
            out.append(VehicleState(vid, cx, cy, h, d[ln], d[w], d[v], d[lane], d[lpos]))
        return out


class DrivableArea:
    """Where the ego may drive on its route: every lane of the route's edges (all run the route's way),
    and the internal lanes of every connection from one route edge to the next, each buffered by half its
    width (flat caps). Lanes of other edges, opposite directions and junction corners stay out, so a plan
    never cuts a turn across oncoming lanes. ``around`` clips it to a box."""

    def __init__(self, lane_graph: LaneGraph, route_edges) -> None:
        net = lane_graph.net
        graph = lane_graph.graph
        edges = list(route_edges)
        lanes: set[str] = set()
        for e in edges:
            lanes.update(lane_graph.edge_lanes[e])
        for a, b in zip(edges, edges[1:]):
            for lane in lane_graph.edge_lanes[a]:
                for v, data in graph._succ[lane].items():
                    if data["kind"] == "connection" and graph.nodes[v]["edge"] == b:
                        lanes.update(data["via"])
        pieces = []
        for lane_id in lanes:
            shape = lane_graph.shape_of(lane_id)
            if len(shape) >= 2:
                width = net.getLane(lane_id).getWidth()
                pieces.append(shapely.buffer(shapely.LineString(shape), width / 2, cap_style="flat"))
        # a morphological closing (grow, then shrink, by 0.5 m) seals the slits left where lanes' flat caps
        # meet: shrunk by the ego's radius, a slit would become a wall across the road
        self.area = shapely.buffer(shapely.buffer(shapely.union_all(pieces), 0.5, join_style="mitre"), -0.5,
                                   join_style="mitre")
        shapely.prepare(self.area)

    def around(self, xmin: float, ymin: float, xmax: float, ymax: float) -> shapely.Geometry:
        return shapely.clip_by_rect(self.area, xmin, ymin, xmax, ymax)

    def contains(self, x: float, y: float) -> bool:
        return bool(shapely.contains_xy(self.area, x, y))


def path_blocked(path_xy: np.ndarray, obstacles: list[shapely.Polygon], half_width_m: float) -> bool:
    """Whether a polyline, widened by ``half_width_m``, touches any of the polygons."""
    if len(path_xy) < 2 or not obstacles:
        return False
    corridor = shapely.buffer(shapely.LineString(path_xy), half_width_m)
    return any(corridor.intersects(o) for o in obstacles)
