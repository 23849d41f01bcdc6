"""Live SUMO traffic as one ``StepSnapshot`` a step: for every watched vehicle (an ego, or each automated
vehicle of a fleet) a context subscription gives the vehicles within its perception radius (front bumper
and navigation angle converted to centre and math heading; SUMO's acceleration of the last step); the
walking persons within that radius come from one subscription per person (SUMO merges a second context
subscription's results into the first's, keyed by id, so persons are not read that way), as
``VehicleState`` values of kind ``"pedestrian"`` with the id ``person:ID``; persons riding in a vehicle
are left out. The watched lights' states are read once."""

from __future__ import annotations

import math
import re

import numpy as np

from adrrt_sumo.obstacles.obstacle_set import VehicleState
from adrrt_sumo.obstacles.snapshot import StepSnapshot
from adrrt_sumo.sim.ego import sumo_to_centre

__all__ = ["LiveTraffic", "PERSON_PREFIX"]

PERSON_PREFIX = "person:"
# SUMO's names of the lanes of a walking area (":J_w0_0")
_WALKING_AREA = re.compile(r"^:.*_w\d+_\d+$")


class LiveTraffic:
    """The vehicles around each watched vehicle and the watched lights' states, read from SUMO once a step."""

    def __init__(self, traci) -> None:
        tc = traci.constants
        self._vars = [tc.VAR_POSITION, tc.VAR_ANGLE, tc.VAR_LENGTH, tc.VAR_WIDTH, tc.VAR_SPEED, tc.VAR_LANE_ID,
                      tc.VAR_LANEPOSITION, tc.VAR_ACCELERATION]
        self._person_vars = [tc.VAR_POSITION, tc.VAR_ANGLE, tc.VAR_SPEED, tc.VAR_LANE_ID, tc.VAR_LANEPOSITION,
                             tc.VAR_VEHICLE]
        self._persons_subscribed: set[str] = set()
        self._person_size: dict[str, tuple[float, float]] = {}
        self._traci = traci
        self._watched: list[str] = []
        self._radius: dict[str, float] = {}
        self._tls: dict[str, int] = {}  # light -> how many watched vehicles need it

    def watch(self, vehicle_id: str, radius_m: float, tls_ids=()) -> None:
        """Perceive around ``vehicle_id`` within ``radius_m`` from the next step on, and read ``tls_ids``."""
        tc = self._traci.constants
        self._traci.vehicle.subscribeContext(vehicle_id, tc.CMD_GET_VEHICLE_VARIABLE, radius_m, self._vars)
        self._watched.append(vehicle_id)
        self._radius[vehicle_id] = radius_m
        for tls in dict.fromkeys(tls_ids):
            self._tls[tls] = self._tls.get(tls, 0) + 1

    def unwatch(self, vehicle_id: str, tls_ids=()) -> None:
        """Stop perceiving around ``vehicle_id`` (its subscription ends with it in SUMO)."""
        self._watched.remove(vehicle_id)
        self._radius.pop(vehicle_id, None)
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
        persons = self._walking() if self._watched else []
        where = np.array([(q.x_m, q.y_m) for q in persons]).reshape(-1, 2)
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
            if persons and ego in present:
                ex, ey = data[ego][p] if ego in data else self._traci.vehicle.getPosition(ego)
                r = self._radius[ego]
                for i in np.flatnonzero(((where[:, 0] - ex) ** 2 + (where[:, 1] - ey) ** 2) <= r * r):
                    vehicles.setdefault(persons[i].id, persons[i])
                    seen.append(persons[i].id)
            seen_by[ego] = tuple(seen)
        get_state = self._traci.trafficlight.getRedYellowGreenState
        return StepSnapshot(time_s, vehicles, seen_by, frozenset(present), {tls: get_state(tls) for tls in self._tls})

    def _walking(self) -> list[VehicleState]:
        """Every person of the network that walks or stands (not riding), as a pedestrian ``VehicleState``;
        one on a walking area with its next edge (the junction rules count it as a crossing's foe only
        when that is the crossing)."""
        person = self._traci.person
        ids = person.getIDList()
        if not ids:
            self._persons_subscribed.clear()
            return []
        alive = set(ids)
        self._persons_subscribed &= alive
        for pid in ids:
            if pid not in self._persons_subscribed:
                person.subscribe(pid, self._person_vars)
                self._persons_subscribed.add(pid)
        results = person.getAllSubscriptionResults()
        pos, ang, spd, lane, lpos, veh = self._person_vars
        out = []
        for pid in ids:
            d = results.get(pid)
            if not d or d.get(veh) or pos not in d:
                continue
            size = self._person_size.get(pid)
            if size is None:
                size = self._person_size[pid] = (person.getLength(pid), person.getWidth(pid))
            lane_id = d[lane]
            after = person.getNextEdge(pid) if _WALKING_AREA.match(lane_id) else ""
            x, y = d[pos][:2]
            out.append(VehicleState(PERSON_PREFIX + pid, x, y, math.radians(90.0 - d[ang]), size[0], size[1], d[spd],
                                    lane_id, d[lpos], 0.0, kind="pedestrian", next_edge=after))
        if len(self._person_size) > 4 * len(alive) + 1000:  # forget the sizes of persons long gone
            self._person_size = {k: sz for k, sz in self._person_size.items() if k in alive}
        return out
