"""The ego in SUMO: its insertion, its pose read and written back (the only place where SUMO's front
bumper and navigation angle meet our centre and math heading), and what SUMO's own driver reports
about it in the baseline."""

from __future__ import annotations

import math
from dataclasses import dataclass

from adrrt_sumo.errors import SimulationError
from adrrt_sumo.metrics.safety import time_to_collision_s

__all__ = ["EGO_ID", "sumo_to_centre", "centre_to_sumo", "depart_pos_m", "SumoEgo", "BaselineObservation"]

EGO_ID = "ego"
JUMP_SLACK = 1.5  # a written pose may move at most this multiple of max speed x step (+ JUMP_MARGIN_M)
JUMP_MARGIN_M = 0.5


def sumo_to_centre(front_x: float, front_y: float, angle_deg: float, length_m: float) -> tuple[float, float, float]:
    """SUMO front bumper + navigation angle (degrees clockwise from north) -> (centre x, centre y,
    heading in radians CCW from east).

    >>> [round(v, 6) for v in sumo_to_centre(10.0, 0.0, 90.0, 4.0)]
    [8.0, 0.0, 0.0]
    """
    heading = math.radians(90.0 - angle_deg)
    return (front_x - 0.5 * length_m * math.cos(heading), front_y - 0.5 * length_m * math.sin(heading), heading)


def centre_to_sumo(cx: float, cy: float, heading_rad: float, length_m: float) -> tuple[float, float, float]:
    """Centre + heading (radians CCW from east) -> (front bumper x, y, navigation angle in degrees
    clockwise from north, in [0, 360)).

    >>> [round(v, 6) for v in centre_to_sumo(8.0, 0.0, 0.0, 4.0)]
    [10.0, 0.0, 90.0]
    """
    fx = cx + 0.5 * length_m * math.cos(heading_rad)
    fy = cy + 0.5 * length_m * math.sin(heading_rad)
    return fx, fy, (90.0 - math.degrees(heading_rad)) % 360.0


def depart_pos_m(origin_pos_m: float | None, edge_length_m: float, length_m: float) -> float:
    """SUMO's departPos (the FRONT bumper's position on the first edge, m) that puts the whole ego on its
    first lane at or after the route's origin: SUMO inserts a vehicle at departPos 0 with its body behind
    the lane's start, where the reference path (which starts at the origin) cannot hold its centre, and
    the first pose written from the reference jumped ~2 m (SUMO then logged an emergency braking of 58 m/s2).

    >>> depart_pos_m(None, 200.0, 4.5), depart_pos_m(30.0, 200.0, 4.5), depart_pos_m(0.0, 3.0, 4.5)
    (4.5, 30.0, 3.0)
    """
    return min(max(origin_pos_m or 0.0, length_m), edge_length_m)


@dataclass(frozen=True)
class BaselineObservation:
    """One step of SUMO's own driver: front bumper position and navigation angle (degrees clockwise from
    north), speed and acceleration, gap (SUMO's leader query: bumper to bumper less the leader's minGap)
    and TTC to its leader (inf without one), the road and lane it is on, its route index."""

    front_x_m: float
    front_y_m: float
    angle_deg: float
    speed_mps: float
    accel_mps2: float
    gap_m: float
    ttc_s: float
    road_id: str
    lane_index: int
    route_index: int


class SumoEgo:
    """The ego vehicle ``ego_id`` in a running libsumo simulation (``traci`` is the libsumo module)."""

    def __init__(self, traci, *, length_m: float, max_speed_mps: float, step_length_s: float,
                 ego_id: str = EGO_ID) -> None:
        self._traci = traci
        self.id = ego_id
        self.length_m = length_m
        self._max_step_m = max_speed_mps * step_length_s * JUMP_SLACK + JUMP_MARGIN_M
        self._last_front: tuple[float, float] | None = None

    def insert(self, route_edges, *, type_id: str, depart_s: float, depart_lane: int, depart_pos_m: float,
               depart_speed_mps: float) -> None:
        """Add the ego on its whole route (so other drivers see where it goes); it exists after the
        next simulation step at or after ``depart_s``."""
        self._traci.route.add(f"{self.id}_route", list(route_edges))
        self._traci.vehicle.add(self.id, f"{self.id}_route", typeID=type_id, depart=f"{depart_s:g}",
                                departLane=str(depart_lane), departPos=f"{depart_pos_m:g}",
                                departSpeed=f"{depart_speed_mps:g}")

    def present(self) -> bool:
        return self.id in self._traci.vehicle.getIDList()

    def departed_now(self) -> bool:
        """Whether the ego entered the network in the last step (cheaper than ``present`` with many
        vehicles: the list holds only this step's departures)."""
        return self.id in self._traci.simulation.getDepartedIDList()

    def take_control(self) -> None:
        """SUMO's own car-following and lane-changing stop acting on the ego."""
        self._traci.vehicle.setSpeedMode(self.id, 0)
        self._traci.vehicle.setLaneChangeMode(self.id, 0)

    def centre_pose(self) -> tuple[float, float, float]:
        """(centre x, centre y, heading rad CCW from east) as SUMO has it now."""
        fx, fy = self._traci.vehicle.getPosition(self.id)
        return sumo_to_centre(fx, fy, self._traci.vehicle.getAngle(self.id), self.length_m)

    def speed_mps(self) -> float:
        return self._traci.vehicle.getSpeed(self.id)

    def write_pose(self, cx: float, cy: float, heading_rad: float, edge: str, lane_index: int, time_s: float,
                   speed_mps: float | None = None) -> None:
        """Move the ego to a centre pose (takes effect at the next step; keepRoute=2 keeps the exact
        pose; ``edge``, ``lane_index``: the lane SUMO should map it onto; ``speed_mps``: the speed SUMO's
        other drivers then react to, which SUMO compares with the speed it derives from the move).
        Raises ``SimulationError`` for a non-finite pose or one that jumps farther than the ego
        could drive in a step."""
        fx, fy, angle = centre_to_sumo(cx, cy, heading_rad, self.length_m)
        if not all(math.isfinite(v) for v in (fx, fy, angle)):
            raise SimulationError(f"non-finite ego pose at t={time_s:g} s")
        if self._last_front is not None and math.dist(self._last_front, (fx, fy)) > self._max_step_m:
            raise SimulationError(f"ego pose jumped {math.dist(self._last_front, (fx, fy)):.2f} m at t={time_s:g} s")
        self._last_front = (fx, fy)
        self._traci.vehicle.moveToXY(self.id, edge, lane_index, fx, fy, angle, 2)
        if speed_mps is not None:  # SUMO's drivers (and its log) see the speed driven, not one implied by the move
            self._traci.vehicle.setPreviousSpeed(self.id, speed_mps)

    def keep_route(self, route_edges, step_index: int) -> bool:
        """Give SUMO back the ego's remaining route when its mapping of a moved pose replaced it (SUMO
        sets a route of the edge it mapped onto and the next one at junctions; a one-edge route ends the
        ego at that edge's end). ``step_index`` is where the ego is in ``route_edges``. Returns whether
        the route was restored; inside a junction SUMO may refuse (its internal lane can lead elsewhere),
        and the next step outside it tries again."""
        v = self._traci.vehicle
        current = v.getRoute(self.id)
        if current and current[-1] == route_edges[-1] and len(current) >= len(route_edges) - step_index:
            return False
        if v.getRoadID(self.id).startswith(":"):
            return False
        on = current[v.getRouteIndex(self.id)] if current else None
        for i in range(max(step_index - 1, 0), min(step_index + 2, len(route_edges))):  # the nearest pass
            if route_edges[i] == on:
                try:
                    v.setRoute(self.id, list(route_edges[i:]))
                except self._traci.TraCIException:
                    return False
                return True
        return False

    def release(self, speed_mps: float | None = None) -> None:
        """Hand the ego back to SUMO's own driver (its default speed and lane-change modes), at
        ``speed_mps`` when given (else at the speed SUMO implied from the last moved pose, which a pose
        mapped onto the lane can make jump)."""
        if speed_mps is not None:
            self._traci.vehicle.setPreviousSpeed(self.id, speed_mps)
        self._traci.vehicle.setSpeedMode(self.id, 31)
        self._traci.vehicle.setLaneChangeMode(self.id, 1621)

    def coast_out(self, speed_mps: float) -> None:
        """On arrival: SUMO moves the ego on at ``speed_mps``, its safe-speed checks still off, so that it
        leaves the network through its route's end as an arrival. Handed to SUMO's driver a metre before a
        dead end at full speed, it braked at 9 m/s2 to stop at the lane's end (an emergency in its log)."""
        self._traci.vehicle.setPreviousSpeed(self.id, speed_mps)
        self._traci.vehicle.setSpeed(self.id, speed_mps)

    def remove(self) -> None:
        """Take the ego out (SUMO's tripinfo then says "vaporized")."""
        if self.present():
            self._traci.vehicle.remove(self.id)

    def observe_sumo_driver(self, leader_range_m: float = 100.0) -> BaselineObservation:
        """What SUMO's own driver did this step (the baseline)."""
        v = self._traci.vehicle
        fx, fy = v.getPosition(self.id)
        speed = v.getSpeed(self.id)
        leader = v.getLeader(self.id, leader_range_m)
        gap, ttc = math.inf, math.inf
        if leader:
            gap = leader[1] + v.getMinGap(self.id)  # SUMO leaves the follower's minGap out of it
            ttc = time_to_collision_s(gap, speed - v.getSpeed(leader[0]))  # 0, not negative, when gap <= 0
        return BaselineObservation(fx, fy, v.getAngle(self.id), speed, v.getAcceleration(self.id), gap, ttc,
                                   v.getRoadID(self.id), v.getLaneIndex(self.id), v.getRouteIndex(self.id))
