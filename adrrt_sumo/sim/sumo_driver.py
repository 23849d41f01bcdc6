"""SUMO's own driver models drive the vehicle (the baseline): the driver only observes and records it,
in the same columns as our ego's rows (its centre, math heading, empty cells where nothing is ahead)."""

from __future__ import annotations

import math

from adrrt_sumo.obstacles.obstacle_set import ObstacleSet
from adrrt_sumo.sim.driver import Driver
from adrrt_sumo.sim.ego import sumo_to_centre
from adrrt_sumo.sim.routes_xml import EGO_IDM_TYPE

__all__ = ["SumoDriver"]


class SumoDriver(Driver):
    """The baseline: SUMO drives; our own ego (not a vehicle of the demand) gets our controller's IDM
    parameters (``EGO_IDM_TYPE``), so that the comparison is between the drivers, not their settings."""

    def _take(self, t: float) -> None:
        if self.setup.ego.vehicle_id is None:
            self.session.traci.vehicle.setType(self.vehicle_id, EGO_IDM_TYPE)

    def _drive(self, t: float, obstacles: ObstacleSet) -> tuple[bool, float]:
        obs = self.ego.observe_sumo_driver()
        internal = obs.road_id.startswith(":")
        lane = None if internal else (obs.road_id, obs.lane_index)
        self.rec.ego_step((obs.front_x_m, obs.front_y_m), lane, obs.gap_m, obs.ttc_s)
        cx, cy, h = sumo_to_centre(obs.front_x_m, obs.front_y_m, obs.angle_deg, self.setup.ego.length_m)
        self.s_route_m = self._progress(cx, cy, self.s_route_m)
        self.rec.pose(t, cx, cy, h)
        self.rec.row(time_s=round(t, 3), x_m=round(cx, 3), y_m=round(cy, 3), heading_rad=round(h, 4),
                     speed_mps=round(obs.speed_mps, 3), accel_mps2=round(obs.accel_mps2, 3),
                     route_s_m=round(self.s_route_m, 2), edge=obs.road_id,
                     lane_index=None if internal else obs.lane_index,
                     gap_m=round(obs.gap_m, 2) if math.isfinite(obs.gap_m) else None,
                     ttc_s=round(obs.ttc_s, 2) if math.isfinite(obs.ttc_s) else None, replanned=False)
        self.rec.summary.turns_made = sum(1 for tt in self.route.turns if tt.kind != "straight"
                                          and tt.to_edge in self.route.edges[:obs.route_index + 1])
        return False, self.ego.speed_mps()

    def _left_early(self) -> bool:
        return False
