"""What every run checks before anything is written: the planner's name, the network, the user's SUMO
files and options, the demand's edges, the scripted vehicles, and the ego's route (a ``PreparedRun``).
Bad input fails here with a typed error naming the file, id or value at fault."""

from __future__ import annotations

import logging
from dataclasses import dataclass, replace
from pathlib import Path

from adrrt_sumo.errors import NoRoute, ScenarioError
from adrrt_sumo.network.catalog import resolve_network
from adrrt_sumo.network.lane_graph import LaneGraph, load_lane_graph
from adrrt_sumo.planner.api import DRIVERS
from adrrt_sumo.route.route import Route, plan_route, u_turn_note
from adrrt_sumo.route.snapping import parse_place
from adrrt_sumo.scenario import Scenario
from adrrt_sumo.sumo_config import SumoConfig, loop_options, read_demand, read_sumocfg

__all__ = ["PreparedRun", "prepare_inputs", "prepare_run"]

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class PreparedRun:
    """A run's checked inputs: the scenario (with a taken-over vehicle's route, departure and size filled
    in), the network and its lane graph, the ego's route, and the user's SUMO files and options."""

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
    v = demand.vehicle(vid) if demand is not None else None  # a flow's too, by the id SUMO gives it (FLOW.N)
    if v is None:
        files = ", ".join(Path(f).name for f in route_files) or "no route files"
        why = demand.why_not(vid) if demand is not None else None
        raise ScenarioError(f"{where}: ego id {vid!r} is not a vehicle or trip of the demand ({files})"
                            + (f": {why}" if why else "") + (f"; its flows name their vehicles FLOWID.N, e.g. "
                            f"{next(iter(demand.flow_specs))}.0" if demand is not None and demand.flow_specs
                            and not why else ""))
    if v.depart_s is None or not v.edges:
        raise ScenarioError(f"{where}: vehicle {vid!r} has no fixed departure time or no route to take over")
    if v.depart_s >= scenario.duration_s:
        raise ScenarioError(f"{where}: vehicle {vid!r} departs at {v.depart_s:g} s, not before the run ends "
                            f"({scenario.duration_s:g} s on SUMO's clock: the configuration's end or duration_s); "
                            f"give a later end, e.g. --set duration_s={v.depart_s + 300:g}")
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
