"""The speed SUMO derives for a moved vehicle, predicted from the pose we write, so that the speed we tell
SUMO (``setPreviousSpeed``) is the one its lane position then shows.

SUMO keeps a moved vehicle as a lane and a position along it. It maps each written front bumper point to
the lane's nearest point (the polyline's, corners included: ``nearest_offset_to_point25D(pos, false)`` in
libsumo's ``Helper::moveToXYMap``) and takes the vehicle's speed in that step as the change of that
position along its route over the step (``Influencer::implicitSpeedRemote``). Its emergency-braking check
then compares that speed with the one set before the step: more than ``emergencyDecel x step`` below it
is logged as emergency braking (0.45 m/s at 9 m/s2 and 0.05 s). A point beside a lane's centre line is not
carried along the lane at its own speed: on the outside of a curve the lane position advances more slowly
(by R / (R + offset)), and at each corner of the polyline it stands still while the point passes the
corner's outside. fokr_bs_demo's junction 38, driven 0.3-1.5 m beside its internal lanes, gave 19 such
warnings of 10-89 m/s2 in 26 s. Telling SUMO the speed along its lane instead keeps its two views of the
vehicle (speed, position) the same; other drivers measure gaps along the lanes at that position anyway.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = ["nearest_offset_m", "LanePlace", "LaneSpeed", "SUMO_POSITION_EPS_M"]

SUMO_POSITION_EPS_M = 0.1  # SUMO's POSITION_EPS: a mapped lane position is at most the lane's length less this


def nearest_offset_m(shape: np.ndarray, x: float, y: float) -> tuple[float, float]:
    """(offset along the polyline ``shape`` of its point nearest to (x, y), that distance), corners
    included, the first segment winning a tie (as SUMO's ``PositionVector::nearest_offset_to_point2D``
    with ``perpendicular=false``).

    >>> nearest_offset_m(np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 10.0]]), 11.0, -1.0)
    (10.0, 1.4142135623730951)
    """
    a, b = shape[:-1], shape[1:]
    ab = b - a
    seg = np.hypot(ab[:, 0], ab[:, 1])
    ap = np.array([x, y]) - a
    t = np.clip(np.einsum("ij,ij->i", ap, ab) / np.maximum(seg, 1e-12) ** 2, 0.0, 1.0)
    foot = a + ab * t[:, None]
    dist = np.hypot(foot[:, 0] - x, foot[:, 1] - y)
    k = int(np.argmin(dist))
    return float(np.concatenate(([0.0], np.cumsum(seg)))[k] + t[k] * seg[k]), float(dist[k])


@dataclass(frozen=True)
class LanePlace:
    """Where SUMO will have the vehicle's front: its lane, that lane's edge, and the position along it (m)."""

    lane_id: str
    edge_id: str
    pos_m: float


class LaneSpeed:
    """Predicts SUMO's lane position of each written pose and the speed along the lanes from where SUMO
    has the vehicle now. ``lanes``: one lane of each edge of the route in driving order, the junctions'
    internal lanes included, as SUMO names them; ``lane_api``: the running simulation's ``lane`` domain
    (libsumo's or TraCI's), whose lengths and shapes are the ones SUMO maps with (sumolib's lengths of
    fokr_bs_demo's lanes differ from them by up to 0.1 m)."""

    def __init__(self, lane_api, lanes) -> None:
        self._api = lane_api
        self._lanes = tuple(lanes)
        self._order = {lane.rsplit("_", 1)[0]: k for k, lane in enumerate(self._lanes)}
        self._cache: dict[str, tuple[np.ndarray, float, float, float]] = {}

    def _lane(self, lane_id: str) -> tuple[np.ndarray, float, float, float]:
        """(shape, length, width, length / geometric length)."""
        if lane_id not in self._cache:
            shape = np.asarray(self._api.getShape(lane_id), dtype=float)[:, :2]
            length = self._api.getLength(lane_id)
            geometric = float(np.hypot(*np.diff(shape, axis=0).T).sum())
            self._cache[lane_id] = (shape, length, self._api.getWidth(lane_id), length / max(geometric, 1e-9))
        return self._cache[lane_id]

    def place(self, lane_id: str, x: float, y: float) -> LanePlace | None:
        """SUMO's lane position of a front point moved onto ``lane_id``; None when the point is farther
        from that lane than its width. (Within half its width SUMO maps the point onto the lane it is
        hinted; beyond, it weighs distance and angle to every lane near the point, and on fokr_bs_demo it
        kept the ego on its internal lane up to 1.7 m beside it.)"""
        shape, length, width, factor = self._lane(lane_id)
        offset, dist = nearest_offset_m(shape, x, y)
        if dist > width:
            return None
        pos = max(0.0, min(length - SUMO_POSITION_EPS_M, offset * factor))
        return LanePlace(lane_id, lane_id.rsplit("_", 1)[0], pos)

    def nearest_lane(self, edge_id: str, lane_count: int, x: float, y: float) -> str:
        """The lane of ``edge_id`` (of ``lane_count`` lanes) whose centre line is nearest to (x, y)."""
        lanes = [f"{edge_id}_{k}" for k in range(lane_count)]
        return min(lanes, key=lambda lane: nearest_offset_m(self._lane(lane)[0], x, y)[1])

    def _along_m(self, a: LanePlace, b: LanePlace) -> float | None:
        """Distance along the route from ``a`` to ``b`` (SUMO counts by edge: another lane of the same edge
        is the position's difference); None when ``b`` does not follow ``a`` within two lanes."""
        if a.edge_id == b.edge_id:
            return b.pos_m - a.pos_m
        i, j = self._order.get(a.edge_id), self._order.get(b.edge_id)
        if i is None or j is None or not 0 < j - i <= 3:
            return None
        between = sum(self._lane(lane)[1] for lane in self._lanes[i + 1:j])
        return self._lane(a.lane_id)[1] - a.pos_m + between + b.pos_m

    def speed_mps(self, lane_id: str | None, x: float, y: float, speed_mps: float, dt_s: float,
                  now: LanePlace | None, allowed_mps: float = math.inf) -> float:
        """The speed to tell SUMO for the front point (x, y) written onto ``lane_id`` (None: not known), at
        ``speed_mps`` driven, when SUMO has the vehicle at ``now`` (None: off its lanes): the lane
        position's change over ``dt_s``, or ``speed_mps`` when SUMO's lane cannot be predicted; at most
        ``allowed_mps`` (see ``allowed_mps``), at which SUMO caps the speed it derives."""
        here = self.place(lane_id, x, y) if lane_id is not None else None
        if here is None or now is None:
            return min(speed_mps, allowed_mps)
        along = self._along_m(now, here)
        if along is None or not math.isfinite(along) or along < 0.0:
            return min(speed_mps, allowed_mps)
        return min(along / dt_s, allowed_mps)

    def allowed_mps(self, lane_id: str, vehicle_api, vehicle_id: str) -> float:
        """The speed SUMO allows the vehicle on ``lane_id``: the lane's limit times the vehicle's speed
        factor, at most its top speed (a taken-over car of the demand may have a factor below 1: A10KW's
        veh185 0.96; our own ego's type leaves SUMO's default spread)."""
        return min(self._api.getMaxSpeed(lane_id) * vehicle_api.getSpeedFactor(vehicle_id),
                   vehicle_api.getMaxSpeed(vehicle_id))

    def now(self, vehicle_api, vehicle_id: str) -> LanePlace | None:
        """Where SUMO has the vehicle now (None: off its lanes)."""
        lane_id = vehicle_api.getLaneID(vehicle_id)
        if not lane_id:
            return None
        return LanePlace(lane_id, lane_id.rsplit("_", 1)[0], vehicle_api.getLanePosition(vehicle_id))
