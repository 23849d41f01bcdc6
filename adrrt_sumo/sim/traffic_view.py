"""Live SUMO traffic as an ``ObstacleSource``: the vehicles around the ego from a context subscription
(front bumper and navigation angle converted to centre and math heading), and the route's lights."""

from __future__ import annotations

from types import MappingProxyType

from adrrt_sumo.obstacles.drivable import DrivableArea
from adrrt_sumo.obstacles.obstacle_set import ObstacleSet, VehicleState
from adrrt_sumo.sim.ego import sumo_to_centre

__all__ = ["LiveTraffic"]


class LiveTraffic:
    """Every step, the other vehicles within ``radius_m`` of ``ego_id`` and the states of the traffic
    lights ``tls_ids``; ``drivable`` is passed through unchanged."""

    def __init__(self, traci, ego_id: str, radius_m: float, *, drivable: DrivableArea | None = None,
                 tls_ids=()) -> None:
        tc = traci.constants
        self._vars = [tc.VAR_POSITION, tc.VAR_ANGLE, tc.VAR_LENGTH, tc.VAR_WIDTH, tc.VAR_SPEED, tc.VAR_LANE_ID,
                      tc.VAR_LANEPOSITION]
        self._traci = traci
        self.ego_id = ego_id
        self._drivable = drivable
        self._tls = tuple(dict.fromkeys(tls_ids))
        self.ego_present = True
        traci.vehicle.subscribeContext(ego_id, tc.CMD_GET_VEHICLE_VARIABLE, radius_m, self._vars)

    def vehicles(self) -> tuple[VehicleState, ...]:
        """The other vehicles now; sets ``ego_present``. The subscription's results usually hold the ego
        itself, but not in the step after it was moved off its lanes (SUMO then reports the others
        only), so a miss is confirmed against the vehicle list."""
        data = self._traci.vehicle.getContextSubscriptionResults(self.ego_id) or {}
        self.ego_present = self.ego_id in data or self.ego_id in self._traci.vehicle.getIDList()
        p, a, ln, w, v, lane, lpos = self._vars
        out = []
        for vid, d in data.items():
            if vid == self.ego_id:  # the subscription's results include the ego itself
                continue
            cx, cy, h = sumo_to_centre(d[p][0], d[p][1], d[a], d[ln])
            out.append(VehicleState(vid, cx, cy, h, d[ln], d[w], d[v], d[lane], d[lpos]))
        return tuple(out)

    def snapshot(self, time_s: float) -> ObstacleSet:
        get_state = self._traci.trafficlight.getRedYellowGreenState
        signals = MappingProxyType({tls: get_state(tls) for tls in self._tls})
        return ObstacleSet(time_s, self.vehicles(), self._drivable, signals)
