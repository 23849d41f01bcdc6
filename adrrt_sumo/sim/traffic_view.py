"""Live SUMO traffic as one ``StepSnapshot`` a step: for every watched vehicle (an ego, or each automated
vehicle of a fleet) a context subscription gives the vehicles within its perception radius (front bumper
and navigation angle converted to centre and math heading; SUMO's acceleration of the last step); the watched lights' states are read once."""

from __future__ import annotations

from adrrt_sumo.obstacles.obstacle_set import VehicleState
from adrrt_sumo.obstacles.snapshot import StepSnapshot
from adrrt_sumo.sim.ego import sumo_to_centre

__all__ = ["LiveTraffic"]


class LiveTraffic:
    """The vehicles around each watched vehicle and the watched lights' states, read from SUMO once a step."""

    def __init__(self, traci) -> None:
        tc = traci.constants
        self._vars = [tc.VAR_POSITION, tc.VAR_ANGLE, tc.VAR_LENGTH, tc.VAR_WIDTH, tc.VAR_SPEED, tc.VAR_LANE_ID,
                      tc.VAR_LANEPOSITION, tc.VAR_ACCELERATION]
        self._traci = traci
        self._watched: list[str] = []
        self._tls: dict[str, int] = {}  # light -> how many watched vehicles need it

    def watch(self, vehicle_id: str, radius_m: float, tls_ids=()) -> None:
        """Perceive around ``vehicle_id`` within ``radius_m`` from the next step on, and read ``tls_ids``."""
        tc = self._traci.constants
        self._traci.vehicle.subscribeContext(vehicle_id, tc.CMD_GET_VEHICLE_VARIABLE, radius_m, self._vars)
        self._watched.append(vehicle_id)
        for tls in dict.fromkeys(tls_ids):
            self._tls[tls] = self._tls.get(tls, 0) + 1

    def unwatch(self, vehicle_id: str, tls_ids=()) -> None:
        """Stop perceiving around ``vehicle_id`` (its subscription ends with it in SUMO)."""
        self._watched.remove(vehicle_id)
        for tls in dict.fromkeys(tls_ids):
            self._tls[tls] -= 1
            if not self._tls[tls]:
                del self._tls[tls]

    def snapshot(self, time_s: float) -> StepSnapshot:
        """The step's traffic. A subscription's results usually hold the watched vehicle itself, but not in
        the step after it was moved off its lanes (SUMO then reports the others only), so a miss is
        confirmed against the vehicle list."""
        vehicles: dict[str, VehicleState] = {}
        seen_by, present = {}, set()
        ids = None
        p, a, ln, w, v, lane, lpos, acc = self._vars
        for ego in self._watched:
            data = self._traci.vehicle.getContextSubscriptionResults(ego) or {}
            if ego not in data:
                ids = set(self._traci.vehicle.getIDList()) if ids is None else ids
            if ego in data or ego in ids:
                present.add(ego)
            seen = []
            for vid, d in data.items():
                if vid == ego:  # the subscription's results include the vehicle itself
                    continue
                if vid not in vehicles:
                    cx, cy, h = sumo_to_centre(d[p][0], d[p][1], d[a], d[ln])
                    vehicles[vid] = VehicleState(vid, cx, cy, h, d[ln], d[w], d[v], d[lane], d[lpos], d[acc])
                seen.append(vid)
            seen_by[ego] = tuple(seen)
        get_state = self._traci.trafficlight.getRedYellowGreenState
        return StepSnapshot(time_s, vehicles, seen_by, frozenset(present), {tls: get_state(tls) for tls in self._tls})
