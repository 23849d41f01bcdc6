"""Many automated vehicles in one SUMO run: a share of the demand driven by our planner, the rest by SUMO.

Each step, after SUMO's step::

    SUMO's collisions (whole traffic)  ->  departures: each vehicle the scenario's ``[automated]`` chooses
    gets its own A* route and its own ``Driver`` (``sim.driver``: perception, decisions, write-back, record)
    ->  one ``StepSnapshot`` of the traffic, shared by every driver
    ->  every automated vehicle's step, each seeing the others as SUMO has them
    ->  the fleet's right of way (``decision.right_of_way.YieldLedger``) committed once all have decided

No coordinator: each plan is its own. With ``driver="sumo"`` the same vehicles are chosen and SUMO drives
them (the control group), measured the same way. The run ends when the demand is done or at
``duration_s``; then SUMO's tripinfo, SSM (a device on every vehicle) and statistics give the traffic's
metrics (``metrics.fleet``).
"""

from __future__ import annotations

import logging
import time
from pathlib import Path

from adrrt_sumo.decision.right_of_way import YieldLedger
from adrrt_sumo.errors import AdrrtError, RouteError, ScenarioError, errors_into
from adrrt_sumo.metrics.fleet import FleetSummary, PairCollisions, fleet_metrics
from adrrt_sumo.metrics.summary import RunSummary
from adrrt_sumo.planner.names import SUMO_DRIVER
from adrrt_sumo.planner.warmup import warm_up
from adrrt_sumo.route.route import plan_route
from adrrt_sumo.route.snapping import parse_place
from adrrt_sumo.scenario import EgoSpec, Scenario
from adrrt_sumo.sim.closed_loop import make_driver
from adrrt_sumo.sim.driver import Driver, DriverSetup
from adrrt_sumo.sim.inputs import PreparedRun, prepare_inputs
from adrrt_sumo.sim.run_files import FLEET_OUTPUTS, user_sumo_args, write_demand, write_fleet_outputs
from adrrt_sumo.sim.session import SumoSession
from adrrt_sumo.sim.traffic_view import LiveTraffic

__all__ = ["run_fleet", "prepare_fleet", "FleetLoop", "FLEET_OUTPUTS", "choose_listed"]

log = logging.getLogger(__name__)
# the vehicle classes our planner drives: cars, routed on the lanes passenger cars may use
CAR_CLASSES = ("passenger", "private", "taxi", "evehicle", "hov", "emergency", "authority", "vip", "custom1",
               "custom2")
SEED_STRIDE = 10007  # an automated vehicle's planner seed: run seed x this + its departure rank


def prepare_fleet(scenario: Scenario, planner: str | None = None) -> PreparedRun:
    """What can fail on bad input, before anything is written (as ``closed_loop.prepare_run``)."""
    if scenario.automated is None:
        raise ScenarioError(f"{scenario.source or scenario.name} has no [automated] table")
    prepared, demand = prepare_inputs(scenario, planner)
    a = scenario.automated
    where = scenario.source or scenario.name
    if a.vtype is not None:
        known = {"DEFAULT_VEHTYPE", *(demand.vtypes if demand is not None else ())}
        if a.vtype not in known:
            raise ScenarioError(f"{where}: automated.vtype {a.vtype!r} is not a vType of the demand "
                                f"({', '.join(sorted(known)[:8])}{' ...' if len(known) > 8 else ''})")
    if a.vclass not in CAR_CLASSES:
        raise ScenarioError(f"{where}: automated.vclass {a.vclass!r}: our planner drives cars, on the passenger "
                            f"lanes ({', '.join(CAR_CLASSES)})")
    if a.route_file is not None:
        names = {Path(p).name for p in prepared.route_files}
        generated = {"background.rou.xml"} if scenario.traffic.density_veh_per_h_per_km > 0 else set()
        if a.route_file not in names | generated:
            raise ScenarioError(f"{scenario.source or scenario.name}: automated.route_file {a.route_file!r} is not one "
                                f"of the scenario's route files ({', '.join(sorted(names | generated)) or 'none'})")
    return prepared


def run_fleet(scenario: Scenario, out_dir: Path, *, planner: str | None = None, seed: int | None = None,
              prepared: PreparedRun | None = None) -> FleetSummary:
    """Run a fleet scenario into ``out_dir``: ``summary.json`` (the fleet's and the traffic's metrics),
    ``vehicles.csv`` (one row per automated vehicle), ``trajectories.csv`` (their poses as written) and
    SUMO's outputs. A SUMO error mid-run ends it with outcome ``error``."""
    prepared = prepared or prepare_fleet(scenario, planner)
    driver = planner or scenario.planner.driver
    seed = scenario.seed if seed is None else seed
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    a = scenario.automated
    summary = FleetSummary(scenario=scenario.name, driver=driver, seed=seed, share=a.share, count=a.count,
                           begin_s=scenario.begin_s)
    t_wall = time.perf_counter()
    loop = None
    with errors_into(summary):
        if driver != SUMO_DRIVER:
            warm_up()  # compile or load the planner core before the first vehicle needs it
        routes = write_demand(scenario, prepared.net_path, out_dir, seed, with_ego=False)
        files = {str(p): Path(p).name for p in [*prepared.route_files, *routes]}
        with SumoSession(prepared.net_path, route_files=[*prepared.route_files, *routes],
                         step_length_s=scenario.step_length_s, seed=seed, end_s=scenario.duration_s + 1,
                         outputs_dir=out_dir, ssm_vehicles="all", demand_scale=scenario.demand_scale,
                         **user_sumo_args(prepared, out_dir, "libsumo")) as session:
            summary.begin_s = session.time_s()  # SUMO's clock at the begin: simulated time counts from it
            loop = FleetLoop(session, prepared, driver, seed, summary, files)
            loop.run()
    summary.wall_time_s = round(time.perf_counter() - t_wall, 3)
    drivers = loop.finished if loop is not None else []
    fleet_metrics(summary, out_dir, [(d.vehicle_id, d.summary) for d in drivers],
                  loop.collisions if loop is not None else PairCollisions(), loop.chosen if loop is not None else set())
    write_fleet_outputs(out_dir, summary, drivers)
    return summary


def choose_listed(demand, spec, seed: int) -> tuple[dict[str, str], tuple[frozenset[str], list[str]] | None]:
    """(vehicle id or "flow:ID" -> its file's name; with ``spec.share``: (the automated vehicles among
    those the route files name, the ones eligible), else None). The automated ones are the
    ``round(share x n)`` of the n eligible (their vType's vClass, vType and file pass the filters) with the
    lowest draws, so the share is exact and a smaller share's vehicles are among a larger one's.
    Vehicles the files do not name one by one (flows, ``--scale`` copies) are drawn one by one."""
    from adrrt_sumo.scenario import draw_uniform

    origin = {vid: Path(v.file).name for vid, v in demand.vehicles.items()}
    origin.update({f"flow:{fid}": Path(f).name for fid, f in demand.flows.items()})
    if spec.share is None:
        return origin, None
    eligible = sorted(vid for vid, v in demand.vehicles.items()
                      if demand.vtypes.get(v.type_id, {}).get("vClass", "passenger") == spec.vclass
                      and (spec.vtype is None or v.type_id == spec.vtype)
                      and (spec.route_file is None or origin[vid] == spec.route_file))
    eligible.sort(key=lambda vid: draw_uniform(seed, vid))
    return origin, (frozenset(eligible[:round(spec.share * len(eligible))]), eligible)


class FleetLoop:
    """Steps SUMO; gives each vehicle the scenario chooses a ``Driver`` at its departure and steps it until
    its trip ends. ``files``: route file path -> its name (for the ``route_file`` filter)."""

    def __init__(self, session: SumoSession, prepared: PreparedRun, driver: str, seed: int, summary: FleetSummary,
                 files: dict[str, str]) -> None:
        self.session, self.prepared, self.driver, self.seed, self.summary = session, prepared, driver, seed, summary
        self.sc = prepared.scenario
        self.spec = self.sc.automated
        self.traffic = LiveTraffic(session.traci)
        self.active: list[Driver] = []
        self.finished: list[Driver] = []
        self.chosen: set[str] = set()  # automated (or, with SUMO's driver, the control group)
        self.not_taken: dict[str, str] = {}  # chosen but left to SUMO: why
        self.collisions = PairCollisions()
        self.ledger = YieldLedger()
        self._passed = 0  # departed vehicles that passed the filters
        self._routes: dict[tuple[str, ...], object] = {}
        from adrrt_sumo.sumo_config import read_demand

        self._origin_file, self._drawn = choose_listed(read_demand([Path(p) for p in files]), self.spec, seed)
        if self._drawn is not None:
            summary.eligible_listed = len(self._drawn[1])
            self._drawn = self._drawn[0]

    def _file_of(self, vid: str) -> str | None:
        if vid in self._origin_file:
            return self._origin_file[vid]
        flow = vid.rsplit(".", 1)[0]
        return self._origin_file.get(f"flow:{flow}")

    def run(self) -> None:
        traci, s = self.session.traci, self.summary
        wall = {"sumo": 0.0, "automated": 0.0}
        steps = 0
        try:
            while True:
                t0 = time.perf_counter()
                t = self.session.step()
                collisions = self.session.collisions()
                count = self.session.vehicle_count()
                self.collisions.record(t, collisions)
                departed = traci.simulation.getDepartedIDList()
                t1 = time.perf_counter()
                wall["sumo"] += t1 - t0
                # the drivers on the road step first; a vehicle that departed in this step is taken over
                # after them (its first pose written now, its first step after SUMO's next): stepped in
                # this step too, it was moved twice, two steps ahead (A10KW: 31 m in 0.5 s, logged by SUMO
                # as an implied 62 m/s)
                s.automated_steps += len(self.active)
                self._step_drivers(t, collisions, count)
                for vid in departed:
                    self._consider(vid, t)
                wall["automated"] += time.perf_counter() - t1
                steps += 1
                s.max_automated_at_once = max(s.max_automated_at_once, len(self.active))
                s.sim_time_s = round(t - s.begin_s, 3)  # every step: an interrupted run says how far it got
                if traci.simulation.getMinExpectedNumber() == 0 or t >= self.sc.duration_s:
                    break
        finally:
            for d in self.active:  # still driving when the run ended (an error, or the time limit)
                if d.summary.outcome == "error" and not d.summary.reason:
                    d.summary.reason = "still driving when the run ended"
                d.end()
                self.finished.append(d)
            self.active = []
            s.steps = steps
            s.wall_sumo_step_s = round(wall["sumo"], 3)
            s.wall_automated_s = round(wall["automated"], 3)
            s.not_automated = len(self.not_taken)
            s.eligible_departed = self._passed
            s.not_automated_reasons = "; ".join(f"{v}: {r}" for v, r in list(self.not_taken.items())[:5])

    def _step_drivers(self, t: float, collisions, count: int) -> None:
        """Every active driver's step on one snapshot; then the step's yields become the ledger's."""
        snapshot = self.traffic.snapshot(t)
        for d in list(self.active):
            d.rec.clock.resume()
            try:
                ended = d.step(t, snapshot, collisions, count)
            except AdrrtError as exc:  # this vehicle's run fails
                d.summary.outcome, d.summary.reason = "error", str(exc)
                ended = True
            self.ledger.record(d.vehicle_id, d.last_yield.to)
            if ended:
                if d.summary.outcome != "arrived":  # stuck or failed: SUMO drives it on
                    try:
                        d.release()
                    except self.session.traci.TraCIException:
                        pass  # it has left the network
                self.ledger.leave(d.vehicle_id)
                self.traffic.unwatch(d.vehicle_id, d.tls_ids)
                d.end()
                self.active.remove(d)
                self.finished.append(d)
        self.ledger.commit()

    def _consider(self, vid: str, t: float) -> None:
        """A vehicle that departed this step: automated when it passes the filters and the draw."""
        traci, spec = self.session.traci, self.spec
        v = traci.vehicle
        if v.getVehicleClass(vid) != spec.vclass:
            return
        if spec.vtype is not None and v.getTypeID(vid) != spec.vtype:
            return
        if spec.route_file is not None and self._file_of(vid) != spec.route_file:
            return
        rank = self._passed
        self._passed += 1
        listed = self._drawn is not None and vid in self._origin_file
        if not (vid in self._drawn if listed else spec.chooses(self.seed, vid, rank)):
            return
        self.chosen.add(vid)
        try:
            driver = self._driver(vid, t, rank)
        except (RouteError, ScenarioError) as exc:
            self.not_taken[vid] = exc.message if hasattr(exc, "message") else str(exc)
            log.info("%s stays with SUMO's driver: %s", vid, self.not_taken[vid])
            return
        driver.begin(t, self.traffic)
        self.active.append(driver)

    def _route(self, vid: str):
        """Vehicle ``vid``'s route: its own A* route from where it is to its route's last edge (or, with
        ``routes = "demand"``, its demand route as one path on the lanes); computed once per trip."""
        v = self.session.traci.vehicle
        given = tuple(v.getRoute(vid)[v.getRouteIndex(vid):])
        origin, destination = v.getRoadID(vid), given[-1]
        demand = self.spec.routes == "demand"
        key = given if demand else (origin, destination)
        if key not in self._routes:
            lg = self.prepared.lane_graph
            forbidden = set(lg.edge_lanes).difference(given) if demand else ()
            try:
                route = plan_route(lg, parse_place(origin), parse_place(destination), forbidden_edges=forbidden)
                if demand and tuple(route.edges) != given:
                    raise RouteError(f"its route cannot be driven as one path on the lanes ({' '.join(given[:6])}"
                                     f"{' ...' if len(given) > 6 else ''})")
                self._routes[key] = route
            except AdrrtError as exc:
                self._routes[key] = exc
        route = self._routes[key]
        if isinstance(route, Exception):
            raise RouteError(f"no route for it from {origin} to {destination}: {route}")
        return route

    def _driver(self, vid: str, t: float, rank: int) -> Driver:
        """The driver of vehicle ``vid``: its route, its vType's size, acceleration, deceleration and top
        speed, the scenario's limits; SUMO's route made ours, so that others see where it goes."""
        v = self.session.traci.vehicle
        route = self._route(vid)
        spec = self.spec
        top = v.getMaxSpeed(vid)
        ego = EgoSpec(route.edges[0], route.edges[-1], depart_s=t, depart_speed_mps=min(v.getSpeed(vid), top),
                      length_m=v.getLength(vid), width_m=v.getWidth(vid), max_speed_mps=top,
                      max_accel_mps2=v.getAccel(vid), comfort_decel_mps2=v.getDecel(vid),
                      max_lat_accel_mps2=spec.max_lat_accel_mps2, min_turn_radius_m=spec.min_turn_radius_m,
                      vehicle_id=vid)
        summary = RunSummary(scenario=self.sc.name, driver=self.driver, seed=self.seed * SEED_STRIDE + rank,
                             ego_id=vid,
                             route_length_m=route.reference_path.length_m,
                             turns_on_route=sum(1 for tt in route.turns if tt.kind != "straight"))
        setup = DriverSetup(vid, ego, route, self.sc.planner, self.driver, summary.seed, self.sc.step_length_s,
                            self.sc.duration_s, s_start_m=v.getLanePosition(vid))  # where on its first edge it entered
        say = lambda level, msg, *args: log.debug(f"{vid}: {msg}", *args)  # noqa: E731 - the summary counts them
        kwargs = {} if self.driver == SUMO_DRIVER else \
            {"ledger": self.ledger}  # SUMO's right of way at its junctions, as a single ego has
        driver = make_driver(self.session, self.prepared, setup, summary, say=say, **kwargs)
        if self.driver != SUMO_DRIVER:
            self.ledger.rank[vid] = rank
        if tuple(v.getRoute(vid)) != tuple(route.edges):
            v.setRoute(vid, list(route.edges))
        return driver
