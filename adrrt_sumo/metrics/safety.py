"""Per-step safety checks: SUMO's collision reports (deduplicated) and our own exact footprint overlap,
and the gap and time-to-collision to the vehicle ahead."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import shapely

from adrrt_sumo.obstacles.obstacle_set import VehicleState

__all__ = ["CollisionLog", "footprint_overlaps", "nearest_clearance", "CLEARANCE_RANGE_M", "gap_and_ttc",
           "time_to_collision_s"]

CLEARANCE_RANGE_M = 5.0  # the clearance is measured to the vehicles whose boxes come this close to the ego's


@dataclass
class CollisionLog:
    """Collision events involving the ego, each counted once however many steps the overlap lasts."""

    ego_id: str
    sumo_events: list[dict] = field(default_factory=list)
    own_events: list[dict] = field(default_factory=list)
    _sumo_active: set = field(default_factory=set)
    _own_active: set = field(default_factory=set)

    def record_sumo(self, time_s: float, collisions) -> None:
        now = set()
        for c in collisions:
            if self.ego_id not in (c.collider, c.victim):
                continue
            other = c.victim if c.collider == self.ego_id else c.collider
            now.add(other)
            if other not in self._sumo_active:
                self.sumo_events.append({"time_s": round(time_s, 3), "other": other, "type": c.type,
                                         "lane": c.lane})
        self._sumo_active = now

    def record_own(self, time_s: float, overlapping: list[str]) -> None:
        now = set(overlapping)
        for other in sorted(now - self._own_active):
            self.own_events.append({"time_s": round(time_s, 3), "other": other})
        self._own_active = now


def footprint_overlaps(ego: shapely.Polygon, others: list[VehicleState]) -> list[str]:
    """Ids of the vehicles whose box overlaps the ego's (exact polygon test)."""
    hits = []
    centre = ego.centroid
    cx, cy = centre.x, centre.y
    # two boxes overlap only when their centres are closer than the sum of their circumradii
    ego_r = max(math.hypot(x - cx, y - cy) for x, y in ego.exterior.coords)
    for v in others:
        if math.hypot(v.x_m - cx, v.y_m - cy) > ego_r + 0.5 * math.hypot(v.length_m, v.width_m) + 1e-6:
            continue
        if ego.intersects(v.footprint()):
            hits.append(v.id)
    return hits


def nearest_clearance(ego: shapely.Polygon, others: list[VehicleState],
                      range_m: float = CLEARANCE_RANGE_M) -> tuple[float, str] | None:
    """(the smallest distance between the ego's box and another vehicle's box, m; that vehicle) over the
    vehicles within ``range_m`` of the ego's box, in any direction: a car beside the ego while it passes
    has a clearance where it has no gap along the lane; 0 when the boxes touch or overlap; None when no
    vehicle is that close.

    >>> from adrrt_sumo.geometry import box
    >>> beside = VehicleState("b", 0.0, 2.5, 0.0, 4.5, 1.8, 0.0)
    >>> nearest_clearance(box(0.0, 0.0, 0.0, 4.5, 1.8), [beside])
    (0.7, 'b')
    """
    centre = ego.centroid
    cx, cy = centre.x, centre.y
    ego_r = max(math.hypot(x - cx, y - cy) for x, y in ego.exterior.coords)
    best: tuple[float, str] | None = None
    for v in others:
        if math.hypot(v.x_m - cx, v.y_m - cy) > ego_r + 0.5 * math.hypot(v.length_m, v.width_m) + range_m:
            continue
        d = ego.distance(v.footprint())
        if d <= range_m and (best is None or d < best[0]):
            best = (round(d, 3), v.id)
    return best


def time_to_collision_s(gap_m: float, closing_mps: float) -> float:
    """Time to collision (s) at a bumper-to-bumper ``gap_m`` closing at ``closing_mps``: never negative;
    0 when the boxes touch or overlap (gap <= 0), inf when not closing in. The one definition for every
    driver: SUMO's leader gap, which the baseline reads, can be negative (a leader that overlaps along
    the lane), and a negative gap over a small closing speed made a fokr_bs_demo run report a TTC of
    -1716.9 s.

    >>> time_to_collision_s(10.0, 2.0), time_to_collision_s(-1.7, 0.001), time_to_collision_s(5.0, -1.0)
    (5.0, 0.0, inf)
    """
    if gap_m <= 0:
        return 0.0
    return gap_m / closing_mps if closing_mps > 1e-6 else math.inf


def gap_and_ttc(ego_s_m: float, ego_speed_mps: float, ego_length_m: float, leaders) -> tuple[float, float]:
    """Bumper-to-bumper gap (m) and time to collision (s) to the nearest leader along the ego's path.

    ``leaders`` are ``adrrt_sumo.trajectory.speed.Leader``s (arc length of the leader's centre on the
    ego's path, its length, its speed along the path). Returns (inf, inf) with no leader; TTC is inf
    when not closing in, 0 when the boxes touch.
    """
    best_gap, best_ttc = math.inf, math.inf
    for leader in leaders:
        s, length, speed = leader.s_m, leader.length_m, leader.speed_mps
        gap = s - ego_s_m - 0.5 * (length + ego_length_m)
        if gap < best_gap:
            best_gap, best_ttc = gap, time_to_collision_s(gap, ego_speed_mps - speed)
    return best_gap, best_ttc
