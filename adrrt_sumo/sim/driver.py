"""One driven vehicle's life in a SUMO run, behind one interface (``Driver``): begin at its departure,
step once per SUMO step on the shared ``StepSnapshot``, hand back to SUMO on arrival, end.

A run's loop (``sim.closed_loop`` for one ego, ``sim.fleet`` for many) owns the SUMO stepping and composes
drivers; a driver owns its vehicle's decisions, write-back and record. Two kinds:
``sim.planning_driver.PlanningDriver`` (our planners) and ``sim.sumo_driver.SumoDriver`` (SUMO's own
driver models: the baseline). What both share lives here: route progress, and how a trip ends (arrived,
timeout, blocked, removed by SUMO).
"""

from __future__ import annotations

import logging
import math
from abc import ABC, abstractmethod
from collections.abc import Callable
from dataclasses import dataclass, replace

from adrrt_sumo.decision.right_of_way import Yield
from adrrt_sumo.decision.stall import StallClock, red_ahead
from adrrt_sumo.geometry import box
from adrrt_sumo.maneuver.corridor import RouteCorridor
from adrrt_sumo.metrics.recorder import RunRecorder
from adrrt_sumo.metrics.safety import nearest_clearance
from adrrt_sumo.metrics.summary import RunSummary
from adrrt_sumo.network.lane_graph import LaneGraph
from adrrt_sumo.obstacles.drivable import DrivableArea
from adrrt_sumo.obstacles.obstacle_set import ObstacleSet
from adrrt_sumo.obstacles.relevance import MeetingLanes, RouteMeetings
from adrrt_sumo.obstacles.snapshot import StepSnapshot
from adrrt_sumo.route.route import Route
from adrrt_sumo.scenario import EgoSpec, PlannerSpec
from adrrt_sumo.sim.ego import SumoEgo, depart_pos_m
from adrrt_sumo.sim.session import SumoSession
from adrrt_sumo.sim.traffic_view import LiveTraffic
from adrrt_sumo.trajectory.speed import LongitudinalController

__all__ = ["Driver", "DriverSetup", "TripParams", "Say"]

log = logging.getLogger(__name__)

Say = Callable[..., None]  # logging.Logger.log's signature: (level, message, *args)


@dataclass(frozen=True)
class TripParams:
    """How a trip is followed (m, s).

    Route progress is the position's projection on the reference within ``route_back_m`` behind the
    progress before and at most ``route_search_m`` ahead. The vehicle is stuck when its progress grew by
    less than ``stall_progress_m`` in ``stall_s``, not counting the time the next light of its route, at
    most ``red_queue_m`` ahead, said stop (``decision.stall``); a light phase longer than ``long_phase_s`` on the route
    is said at the start. It has arrived within ``arrival_m`` of the reference's end with its front (in any
    lane, as SUMO arrives), or within ``missing_slack_m`` when SUMO removed it."""

    route_search_m: float = 60.0
    route_back_m: float = 5.0
    stall_s: float = 60.0
    stall_progress_m: float = 0.5
    red_queue_m: float = 150.0
    long_phase_s: float = 300.0
    arrival_m: float = 1.0
    missing_slack_m: float = 5.0


@dataclass(frozen=True)
class DriverSetup:
    """What one driver is given: its vehicle (``ego.vehicle_id`` None: our own ego, inserted by us as
    ``vehicle_id``), its route, the planner settings, the driver's name, its seed, and the run's step
    length and end (s); ``s_start_m``: where on its route it enters."""

    vehicle_id: str
    ego: EgoSpec
    route: Route
    planner: PlannerSpec
    driver: str
    seed: int
    step_length_s: float
    duration_s: float
    s_start_m: float = 0.0


class Driver(ABC):
    """One vehicle driven in a SUMO run (see the module docstring)."""

    def __init__(self, session: SumoSession, lane_graph: LaneGraph, setup: DriverSetup, summary: RunSummary,
                 *, trip: TripParams = TripParams(), say: Say = log.log) -> None:
        self.session, self.lg, self.setup, self.trip, self.say = session, lane_graph, setup, trip, say
        self.dt = setup.step_length_s
        self._set_route(setup.route)
        e = setup.ego
        self.ego = SumoEgo(session.traci, length_m=e.length_m, max_speed_mps=e.max_speed_mps,
                           step_length_s=self.dt, ego_id=setup.vehicle_id)
        self.speed = LongitudinalController(length_m=e.length_m, width_m=e.width_m, max_accel_mps2=e.max_accel_mps2,
                                            comfort_decel_mps2=e.comfort_decel_mps2,
                                            max_lat_accel_mps2=e.max_lat_accel_mps2)
        self.rec = RunRecorder(summary, setup.vehicle_id, self.dt)
        self.tls_ids = tuple(dict.fromkeys(s.tls_id for s in self.corridor.stop_lines))
        self._meetings = RouteMeetings.along(lane_graph.net, setup.route.edges)  # whom it can meet: its obstacles
        self.s_route_m = setup.s_start_m
        self.depart_s: float | None = None
        self.last_yield = Yield()  # whom it yielded to at its last step (SUMO's driver: unknown, none)
        self._stall = StallClock(self.trip.stall_progress_m)  # time without progress, a red of its route not counted

    def _set_route(self, route: Route) -> None:
        """Follow ``route`` (at the start; or, at the departure, the same edges on other lanes)."""
        self.setup = replace(self.setup, route=route)
        self.route = route
        self.corridor = RouteCorridor.from_route(self.lg, route)
        self.ref = self.corridor.reference

    # what a loop sees --------------------------------------------------------------------------------------
    @property
    def vehicle_id(self) -> str:
        return self.setup.vehicle_id

    @property
    def summary(self) -> RunSummary:
        return self.rec.summary

    @property
    def rows(self) -> list[dict]:
        return self.rec.rows

    def drivable(self) -> DrivableArea | None:
        """The area its plans may use (None: it does not plan)."""
        return None

    def insert(self) -> None:
        """Add our own ego to SUMO (a vehicle of the user's demand enters as the demand says)."""
        if self.setup.ego.vehicle_id is None:
            first = self.lg.graph.nodes[self.route.lanes[0]]
            self.ego.insert(self.route.edges, type_id="ego_type", depart_s=self.setup.ego.depart_s,
                            depart_lane=first["index"],
                            depart_pos_m=depart_pos_m(self.route.origin.pos_m, first["length_m"], self.setup.ego.length_m),
                            depart_speed_mps=self.setup.ego.depart_speed_mps)

    def begin(self, t: float, traffic: LiveTraffic) -> None:
        """The vehicle entered the network in the step that ended at ``t``: ``traffic`` perceives around it
        from now on."""
        self.depart_s = t
        self.rec.departed(t)
        v = self.session.traci.vehicle
        if self.setup.s_start_m == 0.0 and v.getRoadID(self.vehicle_id) == self.route.edges[0]:
            # where on its first edge SUMO inserted it (A10KW's demand departs at "last": 1136 m along veh103's)
            self.s_route_m = max(0.0, v.getLanePosition(self.vehicle_id) - self.setup.ego.length_m / 2)
        self.rec.summary.route_entry_m = round(self.s_route_m, 1)
        traffic.watch(self.vehicle_id, self.setup.planner.perception_radius_m, self.tls_ids)
        self._take(t)
        self._stall.start(t, self.s_route_m)
        self._say_long_lights()

    def step(self, t: float, snapshot: StepSnapshot, collisions, vehicle_count: int) -> bool:
        """One step after SUMO's step to ``t`` (``collisions``: SUMO's reports of that step); True when the
        trip has ended (``summary.outcome`` says how; on arrival ``hand_back`` has run)."""
        rec, setup = self.rec, self.setup
        rec.tick(t)
        obstacles = snapshot.obstacles_for(self.vehicle_id, self.drivable(), self.tls_ids, self.meets_near(self.s_route_m))
        rec.clock.lap("perception")
        rec.sumo_step(t, collisions, vehicle_count)
        if self.vehicle_id not in snapshot.present:
            self._finish_missing(t)
            return True
        rec.clearance(t, nearest_clearance(box(*self.ego.centre_pose(), setup.ego.length_m, setup.ego.width_m),
                                           obstacles.vehicles))
        done, speed = self._drive(t, obstacles)
        self._stall.update(t, self.s_route_m, self._waiting_for_red(obstacles))
        waited = self._stall.stalled_s(t)
        if done:
            self._arrived(t)
            self.hand_back()
            return True
        if t >= setup.duration_s:
            rec.summary.outcome = "timeout"
            begin = rec.summary.begin_s  # the scenario's duration_s is SUMO's clock at the end
            after = f"{setup.duration_s - begin:g} s (SUMO's clock {setup.duration_s:g} s)" if begin else \
                f"{setup.duration_s:g} s"
            rec.summary.reason = f"not arrived after {after}{self._waiting_at(obstacles, waited)}"
            return True
        if waited > self.trip.stall_s:
            rec.summary.outcome = "blocked"
            rec.summary.reason = (f"no progress along the route for {self.trip.stall_s:g} s (at "
                                  f"{self.s_route_m:.0f} m of {self.ref.length_m:.0f} m, reporting "
                                  f"{speed:.1f} m/s){self._waiting_at(obstacles, waited)}")
            return True
        return False

    def meets_near(self, s_route_m: float) -> MeetingLanes:
        """The lanes where it can meet others around ``s_route_m`` along its route: those of the route's
        edges within its perception radius (plus its length) of that point along the route, and their
        junctions (``obstacles.relevance.RouteMeetings``)."""
        reach = self.setup.planner.perception_radius_m + self.setup.ego.length_m
        first = self.corridor.route_step_at(max(s_route_m - reach, 0.0))[0]
        last, inside = self.corridor.route_step_at(s_route_m + reach)
        return self._meetings.around(first, last + 1 if inside else last)

    def hand_back(self) -> None:
        """On arrival: SUMO's odometer of the vehicle is read; SUMO's own driver has it from now on."""
        try:
            self.rec.summary.sumo_distance_m = round(self.session.traci.vehicle.getDistance(self.vehicle_id), 2)
        except self.session.traci.TraCIException:
            pass

    def release(self) -> None:
        """SUMO's driver takes the vehicle on where it is (a trip that ended stuck or failed, in a fleet)."""

    def end(self) -> None:
        """The summary's aggregates, once the trip has ended (also after an error)."""
        try:
            now = self.session.time_s()
        except Exception:  # noqa: BLE001 - SUMO died: the error that did it is the one to report
            now = self.rec.summary.begin_s + self.rec.summary.sim_time_s
        self.rec.finish(now)

    # what each kind does ---------------------------------------------------------------------------------
    @abstractmethod
    def _take(self, t: float) -> None:
        """At the departure: take the vehicle over (or leave it to SUMO)."""

    @abstractmethod
    def _drive(self, t: float, obstacles: ObstacleSet) -> tuple[bool, float]:
        """This step's driving and record; (arrived, the speed it reports, m/s). Updates ``s_route_m``."""

    @abstractmethod
    def _left_early(self) -> bool:
        """Whether a vehicle SUMO removed was still short of its destination."""

    # shared ----------------------------------------------------------------------------------------------
    def _progress(self, x: float, y: float, s_before_m: float) -> float:
        """Route progress (m) at a position: its projection on the reference within ``route_back_m``
        behind the progress before and no farther ahead than the vehicle can drive in two steps (and at
        most ``route_search_m``): a route that comes back past itself must pull the progress neither back
        onto its earlier pass nor forward onto its later one (A10KW's loop crosses itself 60 m on)."""
        back = self.trip.route_back_m
        ahead = min(self.trip.route_search_m, back + 2.0 * self.setup.ego.max_speed_mps * self.dt + 2.0)
        s, _ = self.ref.local_coordinates(x, y, s_hint=s_before_m + (ahead - back) / 2, window_m=(ahead + back) / 2)
        return s

    def _front(self, cx: float, cy: float, heading_rad: float) -> tuple[float, float]:
        """The vehicle's front bumper centre (m) for a centre pose."""
        half = self.setup.ego.length_m / 2
        return cx + half * math.cos(heading_rad), cy + half * math.sin(heading_rad)

    def _say_long_lights(self) -> None:
        """A light on the route that holds a phase for longer than ``long_phase_s`` is said now, not found
        out at the end."""
        by_light: dict[str, list[str]] = {}
        for light, k, duration, state in self.session.long_light_phases(
                [s.tls_id for s in self.corridor.stop_lines], self.trip.long_phase_s):
            by_light.setdefault(light, []).append(f"{k} ({state}) for {duration:g} s")
        for light, phases in by_light.items():
            self.say(logging.WARNING, "traffic light %s on the route holds phase%s %s", light,
                     "s" if len(phases) > 1 else "", ", ".join(phases))

    def _waiting_for_red(self, obstacles: ObstacleSet) -> bool:
        """Whether the next light of the route, within ``red_queue_m``, says stop (the stall clock stands)."""
        nxt = self.speed.next_stop_line(self.corridor.stop_lines, self.s_route_m)
        if nxt is None:
            return False
        stop, dist = nxt
        return red_ahead(dist, obstacles.signal(stop.tls_id, stop.link_index), self.trip.red_queue_m)

    def _waiting_at(self, obstacles: ObstacleSet, waited_s: float) -> str:
        """', waiting ... before traffic light X' when the next stop line ahead is close and its light says
        stop; ``waited_s`` is how long the vehicle has made no progress."""
        nxt = self.speed.next_stop_line(self.corridor.stop_lines, self.s_route_m)
        if nxt is None:
            return ""
        stop, dist = nxt
        if dist <= 30.0 and obstacles.signal(stop.tls_id, stop.link_index) in "rRuyY":
            return f", waiting {dist:.0f} m before traffic light {stop.tls_id}, red" + \
                (f", no progress for the last {waited_s:.0f} s besides its red time" if waited_s >= 1 else "")
        return ""

    def _arrived(self, t: float) -> None:
        self.rec.summary.outcome, self.rec.summary.arrived = "arrived", True
        self.rec.summary.travel_time_s = round(t - self.depart_s, 3)

    def _finish_missing(self, t: float) -> None:
        if self._left_early():
            self.rec.summary.outcome, self.rec.summary.reason = "error", "SUMO removed the ego before its destination"
        else:
            self._arrived(t)
