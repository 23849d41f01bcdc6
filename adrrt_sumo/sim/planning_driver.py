"""Our driver: each step, perceive -> decide (replan or not, whom to yield to) -> plan -> track -> write
back -> record::

    snapshot (obstacles.snapshot)  ->  own collision check (metrics.safety)
    -> replan trigger (decision.replan): target -> local problem -> plan -> smooth -> stitch
       (trajectory.replanner)
    -> right of way (decision.right_of_way) -> speed (trajectory.speed) -> track (trajectory.track)
    -> write back (sim.ego) -> record (metrics.recorder)
"""

from __future__ import annotations

import logging
import math

from adrrt_sumo.decision.replan import ClockOrBlocked, OnChange, ReplanTrigger
from adrrt_sumo.decision.junction_links import junction_links
from adrrt_sumo.decision.junction_row import JunctionRightOfWay
from adrrt_sumo.decision.right_of_way import EgoOnPath, FleetRightOfWay, GeometricRightOfWay, RightOfWay, YieldLedger
from adrrt_sumo.geometry import box
from adrrt_sumo.maneuver.local_problem import LocalProblemParams
from adrrt_sumo.trajectory.replanner import ReplanParams, Replanner, VehicleLimits
from adrrt_sumo.metrics.safety import footprint_overlaps, gap_and_ttc
from adrrt_sumo.metrics.summary import RunSummary
from adrrt_sumo.network.lane_graph import LaneGraph
from adrrt_sumo.obstacles.drivable import DrivableArea
from adrrt_sumo.obstacles.obstacle_set import ObstacleSet
from adrrt_sumo.planner.api import make_planner
from adrrt_sumo.planner.names import split_driver
from adrrt_sumo.planner.params import params_difference
from adrrt_sumo.planner.result import Termination
from adrrt_sumo.planner.warmup import warm_up
from adrrt_sumo.route.route import from_lane
from adrrt_sumo.sim.driver import Driver, DriverSetup, Say, TripParams, log
from adrrt_sumo.sim.lane_speed import LaneSpeed
from adrrt_sumo.sim.session import SumoSession
from adrrt_sumo.trajectory.stitch import held_offset
from adrrt_sumo.trajectory.track import PathTracker, TrackerParams

__all__ = ["PlanningDriver", "TIGHT_TURN_FACTOR", "REPLAN_SEED_STRIDE"]

TIGHT_TURN_FACTOR = 1.05  # a route stretch is said to be too tight beyond this share of 1 / min_turn_radius_m
TAKEOVER_OFF_LANE_M = 1.6  # at a takeover, a vehicle this far beside its route's lane is on another lane
TAKEOVER_HOLD_M, TAKEOVER_RAMP_M = 100.0, 30.0  # it keeps to it this far (at most: to the first junction), then eases over
REPLAN_SEED_STRIDE = 100003  # a replan's planner seed: the driver's seed x this + the replan's number


class PlanningDriver(Driver):
    """A vehicle driven by our planner (``setup.driver``: rrt-star, ad-rrt-star, ad-rrt-star:paper).
    ``right_of_way`` and ``trigger`` are the decision seams (default: SUMO's junction rules at the
    route's junctions, signalised ones by their lights' states, around the geometric rule; and the clock
    or a blocked path). In a fleet, ``ledger`` settles who goes first among the automated vehicles
    (``FleetRightOfWay`` around that policy)."""

    def __init__(self, session: SumoSession, lane_graph: LaneGraph, setup: DriverSetup, summary: RunSummary, *,
                 right_of_way: RightOfWay | None = None, trigger: ReplanTrigger | None = None,
                 ledger: YieldLedger | None = None, trip: TripParams = TripParams(), say: Say = log.log) -> None:
        super().__init__(session, lane_graph, setup, summary, trip=trip, say=say)
        e, ps = setup.ego, setup.planner
        self._given_rules, self._ledger = right_of_way, ledger
        self.trigger = trigger or (OnChange(ps.lookahead_m, self.dt, e.width_m) if ps.replan == "on-change"
                                   else ClockOrBlocked(ps.replan_hz, self.dt, e.width_m))
        warm_up()  # compile or load the planner core now, not inside the first plan
        ad = split_driver(setup.driver)[0] == "ad-rrt-star"
        planner = make_planner(setup.driver, params=dict(ps.ad_rrt_star) if ad else None)
        if ad:
            summary.planner_params = params_difference(planner.params)
        self._planner = planner
        self._limits = VehicleLimits(e.length_m, e.width_m, e.max_speed_mps, e.max_accel_mps2, e.comfort_decel_mps2,
                                     e.max_lat_accel_mps2, e.min_turn_radius_m)
        self._replan_params = ReplanParams(
            lookahead_m=ps.lookahead_m, problem=LocalProblemParams(prediction_horizon_s=ps.prediction_horizon_s),
            termination=Termination(time_budget_s=ps.time_budget_s, max_samples=ps.max_samples,
                                    samples_after_first=ps.samples_after_first))
        self._bind_route()
        self.tracker: PathTracker | None = None  # from the departure on
        self._last_plan_s = -math.inf
        self._leader_ids: frozenset[str] = frozenset()  # whom it followed at its last step

    def _bind_route(self) -> None:
        """What follows from the route's lanes: the drivable area, the junction rules (unless given), the
        replanner, the lane speeds SUMO is told."""
        lg = self.lg
        self._drivable = DrivableArea(lg, self.route.edges, self.corridor.junction_entries_m)
        self.right_of_way = self._given_rules or self._junction_rules(lg)
        if self._ledger is not None:
            self.right_of_way = FleetRightOfWay(self.right_of_way, self._ledger)
        self.replanner = Replanner(self._planner, self.corridor, lg, self._limits, self.speed, self._replan_params)
        self._lane_speed = LaneSpeed(self.session.traci.lane, self._route_lanes())

    def _lanes_as_inserted(self) -> None:
        """SUMO inserts a vehicle of the demand on the lane its ``departLane`` picks ("free", "best",
        "random"...), which the route, planned before, may not start on. Where the route's edges can be
        driven from that lane with no more lane changes, the lanes are planned again from it: else the
        ego would change lanes at once for nothing (A10KW's veh_mw233, seed 1, inserted on lane 1 of a
        three-lane motorway whose route needs none, braked from 28 to 8 m/s at once to merge into lane 0)."""
        lane = self.session.traci.vehicle.getLaneID(self.vehicle_id)
        if lane in self.route.lanes or self.setup.ego.vehicle_id is None:
            return
        alt = from_lane(self.lg, self.route, lane)
        if alt is None or len(alt.lane_changes) > len(self.route.lane_changes):
            return
        self._set_route(alt)
        self._bind_route()

    def _junction_rules(self, lane_graph: LaneGraph) -> JunctionRightOfWay:
        """The geometric rule, with SUMO's right of way at the route's junctions."""
        c = self.corridor
        exits = [ends[-1][0] if ends else s for s, ends in zip(c.junction_entries_m, c.junction_lanes)]
        links = junction_links(lane_graph.net, self.route.turns, c.junction_entries_m, exits)
        return JunctionRightOfWay(GeometricRightOfWay(lane_graph), links, self.setup.ego.max_speed_mps,
                                  step_s=self.dt)

    def _route_lanes(self) -> list[str]:
        """One lane of each of the route's edges in driving order, each junction's internal lanes between."""
        lanes = []
        for i, edge in enumerate(self.route.edges):
            lanes.append([lane for lane in self.route.lanes if lane.rsplit("_", 1)[0] == edge][-1])
            if i < len(self.route.turns):
                lanes += list(self.route.turns[i].via)
        return lanes

    def drivable(self) -> DrivableArea:
        return self._drivable

    def begin(self, t, traffic) -> None:
        super().begin(t, traffic)
        self._say_tight_turns()

    def _take(self, t: float) -> None:
        """SUMO's control ends; the tracker starts on the reference at its heading there (SUMO inserts the
        vehicle along the lane's first segment, which the reference's rounded corners may leave at an
        angle: 41 degrees on bs3d), or, when SUMO inserted it on another lane of its first edge than its
        route's, on that lane (``held_offset``) until a plan takes it across: the first pose would otherwise
        move it a lane sideways in one step, onto whoever departed beside it (bs3d, fkk_in)."""
        self._lanes_as_inserted()
        self.ego.take_control()
        e = self.setup.ego
        cx, cy, _ = self.ego.centre_pose()
        s0, d0 = self.ref.local_coordinates(cx, cy, s_hint=self.s_route_m, window_m=self.trip.route_search_m)
        path, s_on = self.ref, s0
        if abs(d0) > TAKEOVER_OFF_LANE_M:
            ahead = [s for s in self.corridor.junction_entries_m if s > s0]
            hold = max(0.0, min(TAKEOVER_HOLD_M, (ahead[0] - s0 - TAKEOVER_RAMP_M) if ahead else TAKEOVER_HOLD_M))
            path, s_on = held_offset(self.ref, s0, d0, hold, TAKEOVER_RAMP_M), 0.0
        self.tracker = PathTracker(path, path.pose_at(s_on), self.ego.speed_mps(), TrackerParams(
            min_turn_radius_m=e.min_turn_radius_m, max_lat_accel_mps2=e.max_lat_accel_mps2,
            comfort_decel_mps2=e.comfort_decel_mps2), s_hint_m=s_on)
        # unless a pose is written now, SUMO drives the vehicle itself through the next step and the next
        # write puts it back where SUMO already has it: an implied stop, which SUMO logged as emergency
        # braking at 81 m/s2; so the tracker's first step (at the departure speed) is written at once
        self.tracker.advance(0.0, self.dt, e.max_speed_mps)
        self._write_pose(t, self.s_route_m)

    def _drive(self, t: float, obstacles: ObstacleSet) -> tuple[bool, float]:
        ego, e, rec, clock = self.tracker, self.setup.ego, self.rec, self.rec.clock
        others = obstacles.vehicles
        cx, cy, ch = ego.pose()
        rec.own_overlaps(t, footprint_overlaps(box(cx, cy, ch, e.length_m, e.width_m), others))
        s_route = self.s_route_m = self._progress(cx, cy, self.s_route_m)
        rec.summary.turns_made = self.corridor.turns_made(s_route)
        reason = self.trigger.due(t, self._last_plan_s, ego.path, ego.s_m, (cx, cy), others, ego.speed_mps,
                                  self.last_yield.to, self._leader_ids, ego.accel_mps2)
        clock.lap("collision_check")
        if reason is not None:
            self._replan(t, obstacles, s_route, reason)
            clock.lap("planning")
        self._control(obstacles, s_route)
        clock.lap("speed_control")
        arrived = self._write_back(t, s_route, replanned=reason is not None)
        return arrived or s_route + e.length_m / 2 >= self.ref.length_m - self.trip.arrival_m, ego.speed_mps

    def _replan(self, t: float, obstacles: ObstacleSet, s_route: float, reason) -> None:
        rec = self.rec
        number = rec.replan_started(reason)
        out = self.replanner.replan(self.tracker, obstacles, s_route, seed=self.setup.seed * REPLAN_SEED_STRIDE + number)
        rec.replanned(out)
        if out.path is not None:
            self.tracker.commit(out.path)
        self._last_plan_s = t

    def _control(self, obstacles: ObstacleSet, s_route: float) -> None:
        """Leaders, right of way, lights and curves give the acceleration; the tracker advances."""
        ego, e, rec = self.tracker, self.setup.ego, self.rec
        others = obstacles.vehicles
        leaders = self.speed.leaders(ego.path, ego.s_m, others)
        self._leader_ids = frozenset(ld.id for ld in leaders)
        self._gap, self._ttc = gap_and_ttc(ego.s_m, ego.speed_mps, e.length_m, leaders)
        self.last_yield = self.right_of_way.decide(
            EgoOnPath(self.vehicle_id, ego.path, ego.s_m, ego.speed_mps, e.length_m, e.width_m, e.comfort_decel_mps2,
                      s_route),
            others, {ld.id for ld in leaders}, obstacles.signals)
        y = self.last_yield
        v_limit = min(e.max_speed_mps, self.corridor.speed_limit_at(s_route))
        stop_gap = self.speed.red_light_gap(self.corridor.stop_lines, obstacles, s_route, ego.speed_mps)
        a = self.speed.accel(ego.path, ego.s_m, ego.speed_mps, v_limit, leaders, self._gap, y.gap_m, stop_gap,
                             curvature_now_per_m=ego.curvature_per_m,
                             line=None if y.line_m is None else (y.line_m, y.line_speed_mps),
                             conflict_speed_mps=y.gap_speed_mps)
        ego.advance(a, self.dt, e.max_speed_mps)
        err = abs(ego.lateral_error_m)
        if rec.summary.max_tracking_error_m is None or err > rec.summary.max_tracking_error_m:
            rec.summary.max_tracking_error_m = round(err, 3)

    def _write_pose(self, t: float, s_route: float) -> tuple[float, float, float, str, int | None, bool]:
        """The tracker's pose to SUMO, on the lane SUMO names for its front; (x, y, heading, that edge and
        lane index, whether it arrived). A pose whose front reaches the route's end is not written: SUMO
        would put the front at the end of its last lane, short of where it is, and derive a speed that
        much lower (A10KW's veh185, 0.5 s steps, was logged braking at 13.5 m/s2 at its arrival); SUMO moves
        the vehicle out through the end instead (``hand_back``)."""
        nx, ny, nh = self.tracker.pose()
        s_front = self._progress(nx, ny, s_route) + self.setup.ego.length_m / 2
        fx, fy = self._front(nx, ny, nh)
        (edge, lane_index), hint, step = self.corridor.place(fx, fy, s_front)
        if s_front >= self.ref.length_m - self.trip.arrival_m:
            return nx, ny, nh, edge, lane_index, True
        # the speed along the lane SUMO will have the ego on: the speed SUMO derives from the move (module
        # sim.lane_speed); the tracker's own differs beside the lane's centre line and stands at its corners
        ls, v, lane = self._lane_speed, self.session.traci.vehicle, f"{hint[0]}_{hint[1]}"
        speed = ls.speed_mps(lane, fx, fy, self.tracker.speed_mps, self.dt, ls.now(v, self.vehicle_id),
                             ls.allowed_mps(lane, v, self.vehicle_id))
        self.ego.write_pose(nx, ny, nh, *hint, t, speed_mps=speed)
        self.ego.keep_route(self.route.edges, step)
        return nx, ny, nh, edge, lane_index, False

    def _write_back(self, t: float, s_route: float, replanned: bool) -> bool:
        """The new pose to SUMO and the step's record; whether the pose reached the route's end."""
        ego, rec = self.tracker, self.rec
        nx, ny, nh, edge, lane_index, arrived = self._write_pose(t, s_route)
        rec.pose(t, nx, ny, nh)
        rec.clock.lap("write_back")
        gap, ttc = self._gap, self._ttc
        rec.ego_step((nx, ny), None if lane_index is None else (edge, lane_index), gap, ttc)
        rec.row(time_s=round(t, 3), x_m=round(nx, 3), y_m=round(ny, 3), heading_rad=round(nh, 4),
                speed_mps=round(ego.speed_mps, 3), accel_mps2=round(ego.accel_mps2, 3), route_s_m=round(s_route, 2),
                edge=edge, lane_index=lane_index, gap_m=round(gap, 2) if math.isfinite(gap) else None,
                ttc_s=round(ttc, 2) if math.isfinite(ttc) else None, replanned=replanned)
        return arrived

    def _left_early(self) -> bool:
        slack, ego = self.trip.missing_slack_m, self.tracker
        return not (ego.path.length_m - ego.s_m < slack or
                    self.ref.local_coordinates(*ego.pose()[:2])[0] > self.ref.length_m - slack)

    def hand_back(self) -> None:
        """On arrival (the front of this step's pose within ``arrival_m`` of the route's end, that pose not
        written): SUMO moves the vehicle on from its last pose at its speed, out through the route's end."""
        super().hand_back()
        self.ego.coast_out(self.tracker.speed_mps)

    def release(self) -> None:
        self.ego.release(self.tracker.speed_mps if self.tracker is not None else None)

    def _say_tight_turns(self) -> None:
        """Stretches of the route tighter than the vehicle can turn are said now (and counted in the
        summary): the tracker drives them at its radius, a little off the lane's centre."""
        ref, r_min = self.ref, self.setup.ego.min_turn_radius_m
        tight = ref.curvature_per_m > TIGHT_TURN_FACTOR / r_min
        starts = [i for i in range(len(tight)) if tight[i] and (i == 0 or not tight[i - 1])]
        summary = self.rec.summary
        summary.tight_turns_on_route = len(starts)
        if not starts:
            return
        summary.tightest_route_radius_m = round(1.0 / float(ref.curvature_per_m.max()), 2)
        for i in starts:
            j = i
            while j + 1 < len(tight) and tight[j + 1]:
                j += 1
            k = i + int(ref.curvature_per_m[i:j + 1].argmax())
            edge, _ = self.corridor.lane_at(float(ref.s_m[k]))
            self.say(logging.WARNING, "the route turns at radius %.1f m at %.0f m (near %s), tighter than the "
                     "ego's %g m: the ego drives it at %g m, off the lane's centre", 1.0 / ref.curvature_per_m[k],
                     ref.s_m[k], edge, r_min, r_min)
