"""The closed loop: SUMO steps, live obstacles, AD-RRT* (or RRT*) maneuvers, write-back, metrics.

Each step (``step_length_s``), for our planners::

    snapshot (sim.traffic_view)  ->  own collision check (metrics.safety)
    -> when due (``replan_hz``) or blocked: target (maneuver.target) -> local problem
       (maneuver.local_problem) -> plan (planner.api) -> smooth (trajectory.smooth) -> stitch
       (trajectory.stitch)
    -> speed (trajectory.speed) -> track (trajectory.track) -> write back (sim.ego) -> record
       (metrics.recorder)

With ``driver="sumo"`` SUMO's own driver models drive the ego (the baseline) and the loop only records.
"""

from __future__ import annotations

import logging
import math
import time
from dataclasses import dataclass, field, replace
from pathlib import Path

import shapely

from adrrt_sumo.files import write_text_atomic
from adrrt_sumo.errors import AdrrtError, NoRoute, ScenarioError, SimulationError, errors_into
from adrrt_sumo.geometry import box
from adrrt_sumo.maneuver.corridor import RouteCorridor
from adrrt_sumo.maneuver.local_problem import LocalProblemParams, NoLocalProblem, build_local_problem
from adrrt_sumo.maneuver.target import choose_target, local_guide
from adrrt_sumo.metrics.recorder import RunRecorder
from adrrt_sumo.metrics.safety import footprint_overlaps, gap_and_ttc
from adrrt_sumo.metrics.summary import RunSummary
from adrrt_sumo.network.catalog import resolve_network
from adrrt_sumo.network.lane_graph import LaneGraph, load_lane_graph
from adrrt_sumo.obstacles.drivable import DrivableArea
from adrrt_sumo.obstacles.obstacle_set import ObstacleSet
from adrrt_sumo.planner.api import DRIVERS, make_planner, plan
from adrrt_sumo.planner.names import SUMO_DRIVER, split_driver
from adrrt_sumo.planner.params import params_difference
from adrrt_sumo.planner.collision import PolygonCollisionChecker
from adrrt_sumo.planner.result import Termination
from adrrt_sumo.planner.warmup import warm_up
from adrrt_sumo.route.route import Route, plan_route, u_turn_note
from adrrt_sumo.route.snapping import parse_place
from adrrt_sumo.metrics.sumo_outputs import read_ssm, read_tripinfo
from adrrt_sumo.scenario import Scenario
from adrrt_sumo.sumo_config import (LOOP_NEEDS, SumoConfig, loop_options, output_options, read_demand, read_sumocfg,
                                    redirect_additional_outputs, runnable_config, write_run_config)
from adrrt_sumo.sim.ego import EGO_ID, SumoEgo, sumo_to_centre
from adrrt_sumo.sim.routes_xml import EGO_IDM_TYPE, write_scripted_routes
from adrrt_sumo.sim.session import SumoSession
from adrrt_sumo.sim.traffic import generate_background_traffic
from adrrt_sumo.sim.traffic_view import LiveTraffic
from adrrt_sumo.trajectory.track import PathTracker, TrackerParams
from adrrt_sumo.trajectory.path import LanePath
from adrrt_sumo.trajectory.smooth import shorten_curves, smooth_polyline
from adrrt_sumo.trajectory.speed import LongitudinalController
from adrrt_sumo.trajectory.stitch import stitch

__all__ = ["RunSummary", "prepare_run", "run_scenario", "EGO_ID", "LoopParams", "RUN_OUTPUTS"]

log = logging.getLogger(__name__)

PLAN_RADIUS_LANE_SHARE = 0.8  # a plan may turn this much tighter than the guide's sharpest curve
TIGHT_TURN_FACTOR = 1.05  # a route stretch is said to be too tight beyond this share of 1 / min_turn_radius_m
TOO_SHARP_TOLERANCE = 1.02  # a plan's curvature may exceed 1 / min_turn_radius_m by this factor (sampling)

# the files a run writes into its folder (an earlier run's are replaced only when asked)
RUN_OUTPUTS = ("summary.json", "trajectory.csv", "fcd.xml", "path.png", "scripted.rou.xml", "background.rou.xml",
               "background.trips.xml", "background.rou.alt.xml", "tripinfo.xml", "ssm.xml", "collisions.xml",
               "statistics.xml", "run.sumocfg", "replay.json", "user.sumocfg")


@dataclass(frozen=True)
class LoopParams:
    """The loop's own constants (m, s, m/s).

    A replan starts ``stitch_time_s`` of driving ahead (at least ``stitch_min_m``). The path counts as
    blocked when a moving vehicle (faster than ``blocking_speed_mps``, within ``blocking_radius_m``)
    touches the next ``blocking_look_m`` of it widened by half the ego's width plus
    ``blocking_margin_m``. The ego is stuck when its route progress (measured on its positions, not on the
speed the loop reports) grew by less than ``stall_progress_m`` in ``stall_s``; a light phase longer than
``long_phase_s`` on the route is said at the start. It has arrived within
    ``arrival_m`` of the reference's end with its front (in any lane, as SUMO arrives) (``missing_slack_m`` when SUMO removed it). Plans get ``cell_m``
    checker cells (they stop ``planner.samples_after_first`` samples after their first solution); their turning radius
    allows for the speed ``plan_speed_margin_s`` of full acceleration from now, and their drivable area
    is the route's from ``drivable_behind_m`` behind the start to ``drivable_ahead_m`` past the lookahead.
    """

    stitch_time_s: float = 0.3
    stitch_min_m: float = 0.5
    blocking_look_m: float = 25.0
    blocking_margin_m: float = 0.2
    blocking_speed_mps: float = 0.5
    blocking_radius_m: float = 30.0
    route_search_m: float = 60.0
    route_back_m: float = 5.0
    stitch_search_m: float = 40.0
    stall_s: float = 60.0
    stall_progress_m: float = 0.5
    long_phase_s: float = 300.0
    arrival_m: float = 1.0
    missing_slack_m: float = 5.0
    cell_m: float = 2.0
    plan_speed_margin_s: float = 1.0
    drivable_behind_m: float = 20.0
    drivable_ahead_m: float = 30.0
    seed_stride: int = 100003


@dataclass(frozen=True)
class PreparedRun:
    scenario: Scenario
    net_path: Path
    lane_graph: LaneGraph
    route: Route | None  # None: a fleet's (each automated vehicle has its own)
    sumo_config: SumoConfig | None = None
    route_files: tuple[Path, ...] = ()  # the user's demand (the .sumocfg's, then the scenario's)
    additional_files: tuple[Path, ...] = ()
    sumo_options: tuple[tuple[str, str], ...] = ()  # the .sumocfg's and the scenario's, by name


def prepare_inputs(scenario: Scenario, planner: str | None = None) -> tuple[PreparedRun, object]:
    """What every run checks before anything is written: the planner's name, the network, the user's
    SUMO files and options, the demand's edges and the scripted vehicles. A ``PreparedRun`` without a
    route yet, and the demand (``sumo_config.Demand``, None without route files)."""
    name = planner or scenario.planner.driver
    if name not in DRIVERS:
        raise ScenarioError(f"unknown planner {name!r}; choose from {', '.join(DRIVERS)}")
    net_path = resolve_network(scenario.net)
    lane_graph = load_lane_graph(net_path)
    where = scenario.source or scenario.name
    cfg = read_sumocfg(scenario.sumo.config) if scenario.sumo.config else None
    route_files = (cfg.route_files if cfg else ()) + tuple(Path(p) for p in scenario.sumo.route_files)
    additional = (cfg.additional_files if cfg else ()) + tuple(Path(p) for p in scenario.sumo.additional_files)
    options = {**(cfg.options if cfg else {}), **dict(scenario.sumo.options)}
    loop_options(options, Path("."), where)  # a user option the loop cannot work with fails here
    demand = read_demand(route_files) if route_files else None
    if demand is not None:
        _check_demand(demand, lane_graph, options, where)
    for v in scenario.vehicles:
        _check_scripted_vehicle(scenario, lane_graph, v)
    return PreparedRun(scenario, net_path, lane_graph, None, cfg, route_files, additional,
                       tuple(options.items())), demand


def prepare_run(scenario: Scenario, planner: str | None = None) -> PreparedRun:
    """Everything that can fail on bad input, before anything is written: network, route, scripted
    vehicles' edges, planner name."""
    if scenario.ego is None:
        raise ScenarioError(f"{scenario.source or scenario.name} has no [ego]: a scenario with [automated] is run "
                            "by sim.fleet.run_fleet (adrrt run does that)")
    inputs, demand = prepare_inputs(scenario, planner)
    lane_graph, route_files, where = inputs.lane_graph, inputs.route_files, scenario.source or scenario.name
    taken = None
    if scenario.ego.vehicle_id is not None:
        scenario, taken = _take_over(scenario, demand, route_files, where)
    origin, destination = parse_place(scenario.ego.origin), parse_place(scenario.ego.destination)
    r_min = scenario.ego.min_turn_radius_m
    forbidden = ()
    if taken is not None and not taken.is_trip:  # its own route: every other edge closed to the search
        forbidden = [e.getID() for e in lane_graph.net.getEdges() if e.getID() not in set(taken.edges)]
    try:  # U-turns are left out: a turnaround is far tighter than a car turns (1.5-5 m on real networks)
        route = plan_route(lane_graph, origin, destination, forbidden_edges=forbidden)
    except NoRoute as exc:
        note = u_turn_note(lane_graph, origin, destination, None, r_min)
        raise NoRoute(f"{exc}; {note}, which the closed loop does not drive" if note else str(exc)) from None
    note = u_turn_note(lane_graph, origin, destination, route, r_min)
    if note:
        log.warning("%s", note)
    if taken is not None and not taken.is_trip and tuple(route.edges) != tuple(taken.edges):
        raise ScenarioError(f"{where}: vehicle {taken.id!r}'s route cannot be driven as one path on the lanes "
                            f"(it goes {' '.join(taken.edges[:6])}{' ...' if len(taken.edges) > 6 else ''})")
    return replace(inputs, scenario=scenario, route=route)


def _take_over(scenario: Scenario, demand, route_files, where: str):
    """The scenario with its ego made the demand's vehicle ``ego.vehicle_id``: its departure, its route's
    ends (unless the scenario gives them) and its vType's length, width, acceleration, deceleration and
    top speed (SUMO's defaults where the vType leaves them out); and that vehicle."""
    vid = scenario.ego.vehicle_id
    v = demand.vehicles.get(vid) if demand is not None else None
    if v is None:
        files = ", ".join(Path(f).name for f in route_files) or "no route files"
        raise ScenarioError(f"{where}: ego id {vid!r} is not a vehicle or trip of the demand ({files})")
    if v.depart_s is None or not v.edges:
        raise ScenarioError(f"{where}: vehicle {vid!r} has no fixed departure time or no route to take over")
    vt = demand.vtypes.get(v.type_id, {})

    def num(key: str, default: float) -> float:
        try:
            return float(vt.get(key, default))
        except ValueError:
            raise ScenarioError(f"{where}: vType {v.type_id!r} has {key}={vt[key]!r}, not a number") from None

    e = scenario.ego
    top = num("maxSpeed", 55.56)
    try:
        ego = replace(e, origin=v.edges[0] if e.origin == "(its route)" else e.origin,
                      destination=v.edges[-1] if e.destination == "(its route)" else e.destination,
                      depart_s=v.depart_s, length_m=num("length", 5.0), width_m=num("width", 1.8),
                      max_accel_mps2=num("accel", 2.6), comfort_decel_mps2=num("decel", 4.5), max_speed_mps=top,
                      depart_speed_mps=min(e.depart_speed_mps, top))
        return replace(scenario, ego=ego), v
    except ScenarioError as exc:
        raise ScenarioError(f"{where}: taking over {vid!r}: {exc.message}") from None


def _check_demand(demand, lane_graph: LaneGraph, options: dict[str, str], where: str) -> None:
    """An edge of the user's demand that the network lacks is an error (SUMO would stop on it), or a
    warning when the options say ``ignore-route-errors`` (SUMO then drops those vehicles)."""
    known = {e.getID() for e in lane_graph.net.getEdges()}
    bad = [(e, what) for e, what in demand.edges.items() if e not in known]
    if not bad:
        return
    e, what = bad[0]
    msg = f"{what} uses edge {e!r}, which is not in the network ({len(bad)} unknown edge(s) in all)"
    if options.get("ignore-route-errors", "false").lower() in ("true", "1", "yes", "on"):
        log.warning("%s: %s; SUMO drops those vehicles (ignore-route-errors)", where, msg)
    else:
        raise ScenarioError(f"{where}: {msg}")


def _check_scripted_vehicle(scenario: Scenario, lane_graph: LaneGraph, v) -> None:
    """What SUMO would reject about a scripted vehicle, said before anything is written."""
    where = f"{scenario.source or scenario.name}: vehicle {v.id!r}"
    for e in v.route:
        if e not in lane_graph.edge_lanes:
            raise ScenarioError(f"{where} uses unknown edge {e!r}")
    graph = lane_graph.graph
    for a, b in zip(v.route, v.route[1:]):
        successors = (w for lane in lane_graph.edge_lanes[a] for w, data in graph.succ[lane].items()
                      if data["kind"] == "connection")
        if not any(graph.nodes[w]["edge"] == b for w in successors):
            raise ScenarioError(f"{where}: its route does not connect {a!r} to {b!r}")
    first = v.route[0]
    lanes = len(lane_graph.edge_lanes[first])
    for name, index in (("depart_lane", v.depart_lane), ("stop_lane", v.stop_lane)):
        if index is not None and index >= lanes:
            raise ScenarioError(f"{where}: {name} {index} does not exist on {first!r} (lanes 0-{lanes - 1})")
    length = graph.nodes[lane_graph.edge_lanes[first][0]]["length_m"]
    for name, pos in (("depart_pos_m", v.depart_pos_m), ("stop_pos_m", v.stop_pos_m)):
        if pos is not None and pos > length:
            raise ScenarioError(f"{where}: {name} {pos:g} lies beyond the end of {first!r} ({length:g} m)")


def run_scenario(scenario: Scenario, out_dir: Path, *, planner: str | None = None, seed: int | None = None,
                 prepared: PreparedRun | None = None, write_outputs: bool = True,
                 fcd_radius_m: float = 0.0, interface: str = "libsumo") -> RunSummary:
    """Run one scenario into ``out_dir`` with ``planner`` (default: the scenario's; ``"sumo"`` lets SUMO's
    own driver models drive the ego as the baseline). Always writes ``summary.json``; a SUMO error mid-run
    ends the run with outcome ``error`` and its reason, with the outputs so far flushed. ``fcd.xml`` holds
    the ego, and the vehicles within ``fcd_radius_m`` of it when that is > 0 (SUMO's radius search costs
    up to ~3 ms a step at 1,000 vehicles)."""
    prepared = prepared or prepare_run(scenario, planner)
    scenario = prepared.scenario  # with a taken-over vehicle's route, departure and size filled in
    ego_id = scenario.ego.vehicle_id or EGO_ID
    driver = planner or scenario.planner.driver
    seed = scenario.seed if seed is None else seed
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    summary = RunSummary(scenario=scenario.name, driver=driver, seed=seed,
                         route_length_m=prepared.route.reference_path.length_m,
                         turns_on_route=sum(1 for t in prepared.route.turns if t.kind != "straight"))
    recorder = RunRecorder(summary, ego_id, scenario.step_length_s)
    t_wall = time.perf_counter()
    with errors_into(summary):
        scripted = out_dir / "scripted.rou.xml"
        write_scripted_routes(scenario, scripted)
        routes = [scripted]
        bg = generate_background_traffic(prepared.net_path, out_dir, seed=seed,
                                         density_veh_per_h_per_km=scenario.traffic.density_veh_per_h_per_km,
                                         end_s=scenario.traffic.end_s)
        if bg is not None:
            routes.append(bg)
        session_args = _user_sumo_args(prepared, out_dir, interface)
        with SumoSession(prepared.net_path, route_files=[*prepared.route_files, *routes],
                         step_length_s=scenario.step_length_s, seed=seed,
                         fcd_path=out_dir / "fcd.xml" if write_outputs else None, fcd_vehicles=(ego_id,),
                         fcd_radius_m=fcd_radius_m, end_s=scenario.duration_s + 1,
                         outputs_dir=out_dir if write_outputs else None, ssm_vehicles=(ego_id,),
                         demand_scale=scenario.demand_scale, interface=interface,
                         **session_args) as session:
            if write_outputs:
                _write_replay_files(out_dir, session.args, prepared, driver, fcd_radius_m)
            ClosedLoop(session, prepared, driver, seed, recorder).run()
    summary.wall_time_s = round(time.perf_counter() - t_wall, 3)
    if write_outputs:
        _read_sumo_outputs(out_dir, summary, ego_id)
        _write_outputs(out_dir, summary, recorder.rows, prepared)
    return summary


def _user_sumo_args(prepared: PreparedRun, out_dir: Path, interface: str) -> dict:
    """The SumoSession arguments for the user's own SUMO files and options (none for our own scenarios):
    the .sumocfg, the additional files (a copy in ``out_dir`` for those that write outputs), the loop's
    options and the user's, each change said once."""
    if not (prepared.sumo_config or prepared.additional_files or prepared.sumo_options):
        return {}
    where = prepared.scenario.source or prepared.scenario.name
    options = dict(prepared.sumo_options)
    extra, notes = loop_options(options, out_dir, where)
    given = dict(prepared.scenario.sumo.options)
    for name, value in given.items():  # the scenario's own options, after the loop's (they do not clash)
        if name not in LOOP_NEEDS and name not in output_options(given):
            extra += [f"--{name}", value]
    additional, moved = redirect_additional_outputs(prepared.additional_files, out_dir)
    if moved:
        notes.append(f"the additional files' outputs ({', '.join(moved)}) in the run folder")
    lateral = None if "lateral-resolution" in options else 0.8
    if lateral is not None:
        notes.append("--lateral-resolution 0.8 (the sublane model, so that other drivers see a lane change)")
    if notes:
        log.warning("%s: SUMO runs with %s", where, "; ".join(notes))
    config = runnable_config(prepared.sumo_config, out_dir, gui=interface == "gui") if prepared.sumo_config else None
    return {"config_path": config,
            "additional_files": additional, "extra_args": extra, "lateral_resolution_m": lateral}


def _write_replay_files(out_dir: Path, args: list[str], prepared: PreparedRun, driver: str,
                        fcd_radius_m: float) -> None:
    """``run.sumocfg`` (the simulation as this run set it up) and ``replay.json`` (how the ego enters
    and whether its poses were written), for ``adrrt replay``."""
    import json

    sc = prepared.scenario
    write_run_config(args, out_dir / "run.sumocfg")
    first_lane = prepared.lane_graph.graph.nodes[prepared.route.lanes[0]]["index"]
    insert = None if sc.ego.vehicle_id else {
        "edges": list(prepared.route.edges), "type_id": "ego_type", "depart_s": sc.ego.depart_s,
        "depart_lane": first_lane, "depart_pos_m": prepared.route.origin.pos_m or 0.0,
        "depart_speed_mps": sc.ego.depart_speed_mps}
    meta = {"ego_id": sc.ego.vehicle_id or EGO_ID, "length_m": sc.ego.length_m, "moved": driver != SUMO_DRIVER,
            "insert": insert, "fcd_radius_m": fcd_radius_m, "end_s": sc.duration_s}
    write_text_atomic(out_dir / "replay.json", json.dumps(meta, indent=1) + "\n")


def _read_sumo_outputs(out_dir: Path, summary: RunSummary, ego_id: str) -> None:
    """The summary's gap and TTC from SUMO's SSM device (one definition for every driver), and SUMO's
    tripinfo of the ego."""
    ssm = read_ssm(out_dir / "ssm.xml")
    if ssm is not None:
        summary.min_gap_m, summary.min_ttc_s = ssm.min_gap_m, ssm.min_ttc_s
        summary.ssm_conflicts, summary.ssm_max_drac_mps2, summary.ssm_min_pet_s = \
            ssm.conflicts, ssm.max_drac_mps2, ssm.min_pet_s
    trip = read_tripinfo(out_dir / "tripinfo.xml", ego_id)
    if trip is not None:
        summary.sumo_arrived = trip.arrived
        summary.sumo_route_length_m = round(trip.route_length_m, 2)
        summary.sumo_time_loss_s = round(trip.time_loss_s, 2)


def _write_outputs(out_dir: Path, summary: RunSummary, rows: list[dict], prepared: PreparedRun) -> None:
    import json

    import pandas as pd

    write_text_atomic(out_dir / "summary.json", json.dumps(summary.to_dict(), indent=2) + "\n")
    table = pd.DataFrame(rows)
    if "lane_index" in table:  # empty inside junctions: integers with gaps, not floats
        table["lane_index"] = table["lane_index"].astype("Int64")
    table.to_csv(out_dir / "trajectory.csv", index=False)
    try:
        from adrrt_sumo.report.plots import plot_run

        plot_run(prepared.lane_graph, prepared.route, rows, summary, out_dir / "path.png")
    except AdrrtError:
        pass  # matplotlib not installed: the other outputs stand


@dataclass
class YieldRegistry:
    """The automated vehicles of one fleet run: whom each yielded to at its last step (the vehicles its
    conflict check found on its path) and its rank (lower: earlier departure, the right of way). Two
    automated vehicles that yield to each other would wait forever (seen in a junction on the grid with
    50 of them): the one of lower rank goes, the other keeps yielding."""

    yielding: dict = field(default_factory=dict)  # vehicle id -> frozenset of ids it yielded to
    rank: dict = field(default_factory=dict)  # vehicle id -> its rank

    def gives_way(self, other: str, me: str) -> bool:
        """Whether the automated vehicle ``other`` yielded to ``me`` at its last step and ``me`` has the
        right of way over it (False when ``other`` is not automated)."""
        return me in self.yielding.get(other, ()) and self.rank.get(me, math.inf) < self.rank.get(other, math.inf)

    def leave(self, vid: str) -> None:
        self.yielding.pop(vid, None)


class ClosedLoop:
    """One run: ``run()`` steps SUMO until the ego arrives, times out, stalls or fails."""

    def __init__(self, session: SumoSession, prepared: PreparedRun, driver: str, seed: int,
                 recorder: RunRecorder, params: LoopParams = LoopParams()) -> None:
        sc = prepared.scenario
        self.session = session
        self.sc = sc
        self.driver = driver
        self.seed = seed
        self.rec = recorder
        self.p = params
        self.dt = sc.step_length_s
        self.lg = prepared.lane_graph
        self.route = prepared.route
        self.corridor = RouteCorridor.from_route(self.lg, self.route)
        self.ref = self.corridor.reference
        self.ego = SumoEgo(session.traci, length_m=sc.ego.length_m, max_speed_mps=sc.ego.max_speed_mps,
                           step_length_s=self.dt, ego_id=sc.ego.vehicle_id or EGO_ID)
        self.speed = LongitudinalController(length_m=sc.ego.length_m, width_m=sc.ego.width_m,
                                            max_accel_mps2=sc.ego.max_accel_mps2,
                                            comfort_decel_mps2=sc.ego.comfort_decel_mps2,
                                            max_lat_accel_mps2=sc.ego.max_lat_accel_mps2, lane_graph=self.lg)
        self.problem_params = LocalProblemParams(prediction_horizon_s=sc.planner.prediction_horizon_s)
        self.plans = driver != SUMO_DRIVER
        self.drivable = DrivableArea(self.lg, self.route.edges, self.corridor.junction_entries_m) \
            if self.plans else None
        self._s_route = 0.0
        self._last_plan = -math.inf
        self.depart_s: float | None = None  # set by begin()
        self.traffic: LiveTraffic | None = None
        self.follower: PathTracker | None = None  # None: SUMO's driver drives
        self.say = log.log  # what the run says at its start (a fleet says it per vehicle at debug level)
        self.fleet: YieldRegistry | None = None  # set by a fleet: the automated vehicles' right of way
        if self.plans:
            warm_up()  # compile or load the planner core now, not inside the first plan
            ad = split_driver(driver)[0] == "ad-rrt-star"
            self.planner = make_planner(driver, params=dict(sc.planner.ad_rrt_star) if ad else None)
            if ad:
                recorder.summary.planner_params = params_difference(self.planner.params)

    def run(self) -> None:
        rec = self.rec
        self.insert()
        try:
            t = self._wait_for_departure()
            self.begin(t)
            clock = rec.clock
            while True:
                clock.lap("other")
                t = self.session.step()
                clock.lap("sumo_step")
                if self.step(t, self.session.collisions(), self.session.vehicle_count()):
                    break
            if rec.summary.arrived and self.ego.present():
                self._drive_out()
        finally:
            self.end()

    # one vehicle's life, for this loop and for a fleet (sim.fleet), which steps SUMO itself -----------
    def insert(self) -> None:
        """Add our own ego (a vehicle of the user's demand enters as the demand says)."""
        if self.sc.ego.vehicle_id is None:
            first_lane = self.lg.graph.nodes[self.route.lanes[0]]["index"]
            self.ego.insert(self.route.edges, type_id="ego_type", depart_s=self.sc.ego.depart_s,
                            depart_lane=first_lane, depart_pos_m=self.route.origin.pos_m or 0.0,
                            depart_speed_mps=self.sc.ego.depart_speed_mps)

    def begin(self, t: float) -> None:
        """The ego entered the network in the step that ended at ``t``: perception starts and, for our
        planners, control is taken from SUMO."""
        self.depart_s, self.traffic, self.follower = self._depart(t)
        self._mark_t, self._mark_s = self.depart_s, self._s_route  # the last time the ego made progress
        self._say_long_lights()
        if self.plans:
            self._say_tight_turns()

    def step(self, t: float, collisions, vehicle_count: int) -> bool:
        """One step after SUMO's step to ``t`` (``collisions``: SUMO's reports of that step); True when
        the run has ended (``summary.outcome`` says how: on arrival, ``hand_back`` comes next)."""
        sc, rec, clock, follower = self.sc, self.rec, self.rec.clock, self.follower
        rec.tick(t)
        obstacles = self.traffic.snapshot(t)
        clock.lap("perception")
        rec.sumo_step(t, collisions, vehicle_count)
        if not self.traffic.ego_present:
            self._finish_missing(follower, t, self.depart_s)
            return True
        if follower is None:
            done, speed = self._baseline_step(t), self.ego.speed_mps()
        else:
            done, speed = self._ego_step(follower, obstacles, t), follower.speed_mps
        if self._s_route > self._mark_s + self.p.stall_progress_m:
            self._mark_t, self._mark_s = t, self._s_route
        if done:
            self._arrived(t, self.depart_s)
            self.hand_back()
            return True
        if t >= sc.duration_s:
            rec.summary.outcome = "timeout"
            rec.summary.reason = f"not arrived after {sc.duration_s:g} s{self._waiting_at(obstacles, t - self._mark_t)}"
            return True
        if t - self._mark_t > self.p.stall_s:
            rec.summary.outcome = "blocked"
            rec.summary.reason = (f"no progress along the route for {self.p.stall_s:g} s (at "
                                  f"{self._s_route:.0f} m of {self.ref.length_m:.0f} m, reporting "
                                  f"{speed:.1f} m/s){self._waiting_at(obstacles, t - self._mark_t)}")
            return True
        return False

    def end(self) -> None:
        """The summary's aggregates, once the run has ended (also after an error)."""
        try:
            now = self.session.time_s()
        except Exception:  # noqa: BLE001 - SUMO died: the error that did it is the one to report
            now = self.rec.summary.sim_time_s
        self.rec.finish(now)

    def _front(self, cx: float, cy: float, heading_rad: float) -> tuple[float, float]:
        """The ego's front bumper centre (m) for a centre pose."""
        half = self.sc.ego.length_m / 2
        return cx + half * math.cos(heading_rad), cy + half * math.sin(heading_rad)

    def _drive_out(self, limit_s: float = 3.0) -> None:
        """After ``hand_back``: SUMO drives the ego its last metre, so that SUMO arrives it and its
        tripinfo is an arrival (a TraCI removal is written as "vaporized"); after ``limit_s``, it is
        removed."""
        for _ in range(int(round(limit_s / self.dt))):
            self.session.step()
            if not self.ego.present():
                return
        self.ego.remove()

    def hand_back(self) -> None:
        """On arrival (its front within ``arrival_m`` of the route's end): SUMO's odometer of the ego is
        read, this step's pose (which may lie past the end) is written onto the route, and SUMO's own
        driver takes the ego for its last metre."""
        follower = self.follower
        try:
            self.rec.summary.sumo_distance_m = round(self.session.traci.vehicle.getDistance(self.ego.id), 2)
        except self.session.traci.TraCIException:
            pass
        if follower is not None:
            nx, ny, nh = follower.pose()
            _, hint, _ = self.corridor.place(*self._front(nx, ny, nh), self.ref.length_m)
            self.ego.write_pose(nx, ny, nh, *hint, self.session.time_s(), on_route=True)
            self.ego.release()

    def _wait_for_departure(self) -> float:
        """Step until the ego is in the network; the time (s) then."""
        while True:
            t = self.session.step()
            self.rec.tick(t)
            if self.ego.departed_now():
                return t
            if t > self.sc.duration_s:
                raise SimulationError("the ego was never inserted")

    def _depart(self, t: float) -> tuple[float, LiveTraffic, PathTracker | None]:
        self.rec.departed(t)
        traffic = LiveTraffic(self.session.traci, self.ego.id, self.sc.planner.perception_radius_m,
                              drivable=self.drivable, tls_ids=[s.tls_id for s in self.corridor.stop_lines])
        follower = None
        if not self.plans and self.sc.ego.vehicle_id is None:  # SUMO's driver, with our controller's IDM
            self.session.traci.vehicle.setType(self.ego.id, EGO_IDM_TYPE)
        if self.plans:
            self.ego.take_control()
            e = self.sc.ego
            # the ego starts on the reference at its heading there: SUMO inserts it along the lane's first
            # segment, which the reference's rounded corners may leave at an angle (41 degrees on bs3d)
            cx, cy, _ = self.ego.centre_pose()
            s0, _ = self.ref.local_coordinates(cx, cy, s_hint=self._s_route, window_m=self.p.route_search_m)
            follower = PathTracker(self.ref, self.ref.pose_at(s0), self.ego.speed_mps(), TrackerParams(
                min_turn_radius_m=e.min_turn_radius_m, max_lat_accel_mps2=e.max_lat_accel_mps2,
                comfort_decel_mps2=e.comfort_decel_mps2), s_hint_m=s0)
        return t, traffic, follower

    def _progress(self, x: float, y: float, s_before_m: float) -> float:
        """Route progress (m) at a position: its projection on the reference within ``route_back_m``
        behind the progress before and no farther ahead than the ego can drive in two steps (and at most
        ``route_search_m``): a route that comes back past itself must pull the progress neither back onto
        its earlier pass nor forward onto its later one (A10KW's loop crosses itself 60 m on)."""
        back = self.p.route_back_m
        ahead = min(self.p.route_search_m, back + 2.0 * self.sc.ego.max_speed_mps * self.dt + 2.0)
        s, _ = self.ref.local_coordinates(x, y, s_hint=s_before_m + (ahead - back) / 2, window_m=(ahead + back) / 2)
        return s

    def _say_long_lights(self) -> None:
        """A light on the route that holds a phase for longer than ``long_phase_s`` is said now, not found
        out at the end."""
        tls = [s.tls_id for s in self.corridor.stop_lines]
        by_light: dict[str, list[str]] = {}
        for light, k, duration, state in self.session.long_light_phases(tls, self.p.long_phase_s):
            by_light.setdefault(light, []).append(f"{k} ({state}) for {duration:g} s")
        for light, phases in by_light.items():
            self.say(logging.WARNING, "traffic light %s on the route holds phase%s %s", light, "s" if len(phases) > 1 else "",
                        ", ".join(phases))

    def _say_tight_turns(self) -> None:
        """Stretches of the route tighter than the ego can turn are said now (and counted in the summary):
        the tracker drives them at the ego's radius, a little off the lane's centre."""
        ref, r_min = self.ref, self.sc.ego.min_turn_radius_m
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
            self.say(logging.WARNING, "the route turns at radius %.1f m at %.0f m (near %s), tighter than the ego's "
                     "%g m: the ego drives it at %g m, off the lane's centre", 1.0 / ref.curvature_per_m[k],
                     ref.s_m[k], edge, r_min, r_min)

    def _waiting_at(self, obstacles: ObstacleSet, waited_s: float) -> str:
        """', waiting ... before traffic light X' when the next stop line ahead is close and its light says
        stop; ``waited_s`` is how long the ego has made no progress."""
        nxt = self.speed.next_stop_line(self.corridor.stop_lines, self._s_route)
        if nxt is None:
            return ""
        stop, dist = nxt
        if dist <= 30.0 and obstacles.signal(stop.tls_id, stop.link_index) in "rRuyY":
            return f", waiting {dist:.0f} m before traffic light {stop.tls_id}, red, for the last {waited_s:.0f} s"
        return ""

    def _arrived(self, t: float, depart_s: float) -> None:
        self.rec.summary.outcome, self.rec.summary.arrived = "arrived", True
        self.rec.summary.travel_time_s = round(t - depart_s, 3)

    def _finish_missing(self, follower: PathTracker | None, t: float, depart_s: float) -> None:
        slack = self.p.missing_slack_m
        if follower is None or follower.path.length_m - follower.s_m < slack or \
                self.ref.local_coordinates(*follower.pose()[:2])[0] > self.ref.length_m - slack:
            self._arrived(t, depart_s)
        else:
            self.rec.summary.outcome, self.rec.summary.reason = "error", "SUMO removed the ego before its destination"

    # SUMO's own driver (baseline) ------------------------------------------------------------------------
    def _baseline_step(self, t: float) -> bool:
        obs = self.ego.observe_sumo_driver()
        internal = obs.road_id.startswith(":")
        lane = None if internal else (obs.road_id, obs.lane_index)
        self.rec.ego_step((obs.front_x_m, obs.front_y_m), lane, obs.gap_m, obs.ttc_s)
        # the same columns as our ego's rows: the centre, math heading, empty cells where nothing is ahead
        cx, cy, h = sumo_to_centre(obs.front_x_m, obs.front_y_m, obs.angle_deg, self.sc.ego.length_m)
        self._s_route = self._progress(cx, cy, self._s_route)
        self.rec.pose(t, cx, cy, h)
        self.rec.row(time_s=round(t, 3), x_m=round(cx, 3), y_m=round(cy, 3), heading_rad=round(h, 4),
                     speed_mps=round(obs.speed_mps, 3), accel_mps2=round(obs.accel_mps2, 3),
                     route_s_m=round(self._s_route, 2), edge=obs.road_id,
                     lane_index=None if internal else obs.lane_index,
                     gap_m=round(obs.gap_m, 2) if math.isfinite(obs.gap_m) else None,
                     ttc_s=round(obs.ttc_s, 2) if math.isfinite(obs.ttc_s) else None, replanned=False)
        self.rec.summary.turns_made = sum(1 for tt in self.route.turns if tt.kind != "straight"
                                          and tt.to_edge in self.route.edges[:obs.route_index + 1])
        return False

    # our ego ---------------------------------------------------------------------------------------------
    def _ego_step(self, ego: PathTracker, obstacles: ObstacleSet, t: float) -> bool:
        sc, rec, clock = self.sc, self.rec, self.rec.clock
        others = obstacles.vehicles
        cx, cy, ch = ego.pose()
        rec.own_overlaps(t, footprint_overlaps(box(cx, cy, ch, sc.ego.length_m, sc.ego.width_m), others))
        s_route = self._progress(cx, cy, self._s_route)
        self._s_route = s_route
        rec.summary.turns_made = self.corridor.turns_made(s_route)
        planned = False
        due = self._replan_due(ego, others, t, cx, cy)
        clock.lap("collision_check")
        if due:
            self._replan(ego, obstacles, s_route)
            self._last_plan = t
            planned = True
            clock.lap("planning")
        # longitudinal control
        leaders = self.speed.leaders(ego.path, ego.s_m, others)
        gap, ttc = gap_and_ttc(ego.s_m, ego.speed_mps, sc.ego.length_m, leaders)
        hits, candidates = None, others
        if self.fleet is not None:  # automated vehicles that give way to this one are not its conflicts
            hits, candidates = [], [v for v in others if not self.fleet.gives_way(v.id, self.ego.id)]
        conflict = self.speed.conflict_gap(ego.path, ego.s_m, ego.speed_mps, candidates, {ld.id for ld in leaders},
                                           hits)
        if self.fleet is not None:
            self.fleet.yielding[self.ego.id] = frozenset(hits)
        v_limit = min(sc.ego.max_speed_mps, self.corridor.speed_limit_at(s_route))
        stop_gap = self.speed.red_light_gap(self.corridor.stop_lines, obstacles, s_route, ego.speed_mps)
        a = self.speed.accel(ego.path, ego.s_m, ego.speed_mps, v_limit, leaders, gap, conflict, stop_gap,
                             curvature_now_per_m=ego.curvature_per_m)
        ego.advance(a, self.dt, sc.ego.max_speed_mps)
        err = abs(ego.lateral_error_m)
        if rec.summary.max_tracking_error_m is None or err > rec.summary.max_tracking_error_m:
            rec.summary.max_tracking_error_m = round(err, 3)
        clock.lap("speed_control")
        # write-back
        nx, ny, nh = ego.pose()
        # where its front is, as SUMO names a vehicle's lane
        s_new = self._progress(nx, ny, s_route)
        fx, fy = self._front(nx, ny, nh)
        s_front = s_new + sc.ego.length_m / 2
        (edge, lane_index), hint, step = self.corridor.place(fx, fy, s_front)
        # at the route's end a pose past it would be mapped onto whatever edge lies there (and SUMO would
        # give the ego that edge as its route): mapped onto the route instead
        self.ego.write_pose(nx, ny, nh, *hint, t, on_route=s_front > self.ref.length_m - self.p.arrival_m)
        self.ego.keep_route(self.route.edges, step)
        rec.pose(t, nx, ny, nh)
        clock.lap("write_back")
        rec.ego_step((nx, ny), None if lane_index is None else (edge, lane_index), gap, ttc)
        rec.row(time_s=round(t, 3), x_m=round(nx, 3), y_m=round(ny, 3), heading_rad=round(nh, 4),
                speed_mps=round(ego.speed_mps, 3), accel_mps2=round(ego.accel_mps2, 3), route_s_m=round(s_route, 2),
                edge=edge, lane_index=lane_index, gap_m=round(gap, 2) if math.isfinite(gap) else None,
                ttc_s=round(ttc, 2) if math.isfinite(ttc) else None, replanned=planned)
        return s_route + sc.ego.length_m / 2 >= self.ref.length_m - self.p.arrival_m  # its front, as SUMO has it

    def _replan_due(self, ego: PathTracker, others, t: float, cx: float, cy: float) -> bool:
        """At the fixed rate, or at once (but not twice in a step) when a moving vehicle touches the
        path just ahead."""
        p = self.p
        if t - self._last_plan >= 1.0 / self.sc.planner.replan_hz - 1e-9:
            return True
        if t - self._last_plan < self.dt:
            return False
        ahead = ego.path.piece(ego.s_m, ego.s_m + p.blocking_look_m)
        if len(ahead) < 2:
            return False
        corridor = shapely.buffer(shapely.LineString(ahead), self.sc.ego.width_m / 2 + p.blocking_margin_m)
        return any(shapely.intersects(corridor, v.footprint()) for v in others
                   if v.speed_mps > p.blocking_speed_mps and math.hypot(v.x_m - cx, v.y_m - cy) < p.blocking_radius_m)

    # planning --------------------------------------------------------------------------------------------
    def _comfortable_radius(self, ego: PathTracker) -> float:
        """The turning radius (m) at which the ego keeps its lateral acceleration bound at the speed it
        may reach within ``plan_speed_margin_s`` (the plan starts ahead, and a replan can come late),
        never below ``min_turn_radius_m``."""
        e = self.sc.ego
        v = min(ego.speed_mps + e.max_accel_mps2 * self.p.plan_speed_margin_s, e.max_speed_mps)
        return max(e.min_turn_radius_m, v ** 2 / e.max_lat_accel_mps2)

    def _plan_radius(self, ego: PathTracker, s_start_m: float) -> float:
        """The turning radius (m) a plan may use: the comfortable one, but no wider than the route's own
        sharpest curve over the plan's stretch (the ego slows for that), and never below
        ``min_turn_radius_m``. Its curves widen again where they can (``shorten_curves``)."""
        k_route = self.ref.max_curvature_between(s_start_m, s_start_m + self.sc.planner.lookahead_m + 10.0)
        lane = 1.0 / k_route if k_route > 1e-9 else math.inf
        return max(self.sc.ego.min_turn_radius_m, min(self._comfortable_radius(ego), PLAN_RADIUS_LANE_SHARE * lane))

    def _replan(self, ego: PathTracker, obstacles: ObstacleSet, s_route: float) -> None:
        sc, ps, rec, p = self.sc, self.sc.planner, self.rec, self.p
        replan_no = rec.replan_started()
        s_stitch = ego.s_m + max(ego.speed_mps * p.stitch_time_s, p.stitch_min_m)
        start = ego.path.pose_at(s_stitch)
        s_start, _ = self.ref.local_coordinates(start[0], start[1], s_hint=s_route, window_m=p.stitch_search_m)
        target = choose_target(self.corridor, obstacles, s_start, ps.lookahead_m, sc.ego.length_m)
        guide = local_guide(target, self.corridor, s_start, start[:2], ps.lookahead_m)
        if guide is None:
            return  # the goal is right ahead: keep the path
        try:
            problem = build_local_problem(start, guide, obstacles, self.lg, sc.ego.length_m, sc.ego.width_m,
                                          self.problem_params,
                                          min_turn_radius_m=self._plan_radius(ego, s_start),
                                          route_s_m=(s_start - p.drivable_behind_m,
                                                     s_start + ps.lookahead_m + p.drivable_ahead_m))
        except NoLocalProblem as exc:
            rec.replan_failed(exc.reason)
            return
        checker = PolygonCollisionChecker(problem.bounds, problem.grown_obstacles, problem.space, cell_m=p.cell_m)
        t0 = time.perf_counter()
        result = plan(problem, self.planner, checker=checker, seed=self.seed * p.seed_stride + replan_no,
                      termination=Termination(time_budget_s=ps.time_budget_s, max_samples=ps.max_samples,
                                              samples_after_first=ps.samples_after_first))
        rec.planned(time.perf_counter() - t0, result.nodes, result.stopped_by == "time")
        if not result.solved:
            rec.replan_failed("no_solution")
            return
        rec.solved(result.cost_m)
        # a curvature-bounded plan is driven as planned (a shortcut would cut its curves)
        if problem.kinematic:
            smooth = shorten_curves(result.dubins.poses, checker, problem.min_turn_radius_m,
                                    result.dubins.chord_step_m, relaxed_radius_m=self._comfortable_radius(ego))
        else:
            smooth = smooth_polyline(result.path, checker, step_m=1.0)
        bend = LanePath.from_points(smooth).curvature_per_m.max() if len(smooth) > 2 else 0.0
        if bend > TOO_SHARP_TOLERANCE / sc.ego.min_turn_radius_m:  # sharper than the ego can turn: keep the old path
            rec.replan_failed("too_sharp")
            return
        new = stitch(ego.path, ego.s_m, s_stitch, smooth, problem.goal, target.path, self.ref)
        if self._needs_hard_braking(new, ego):  # a curve too close to slow down for: keep the old path
            rec.replan_failed("too_late")
            return
        ego.commit(new)

    def _needs_hard_braking(self, path: LanePath, ego: PathTracker) -> bool:
        """Whether ``path`` would make the ego brake harder than ``comfort_decel_mps2`` for a curve, when its
        committed path does not."""
        comfort = self.sc.ego.comfort_decel_mps2
        s_new, _ = path.local_coordinates(ego.x_m, ego.y_m, s_hint=0.0, window_m=20.0)
        if self.speed.curve_decel(path, s_new, ego.speed_mps) >= -comfort:
            return False
        return self.speed.curve_decel(ego.path, ego.s_m, ego.speed_mps) >= -comfort
