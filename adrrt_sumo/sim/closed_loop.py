"""The single-ego closed loop: SUMO steps, one ``Driver`` drives the ego, outputs are written.

Each step the loop steps SUMO, reads the step's ``StepSnapshot`` (``sim.traffic_view``) and hands it to
the driver: ``sim.planning_driver.PlanningDriver`` for our planners, ``sim.sumo_driver.SumoDriver`` for
SUMO's own driver (the baseline). Inputs are checked by ``sim.inputs`` before anything is written; the
run's files are ``sim.run_files``'.
"""

from __future__ import annotations

import time
from pathlib import Path

from adrrt_sumo.errors import SimulationError, errors_into
from adrrt_sumo.metrics.summary import RunSummary
from adrrt_sumo.planner.names import SUMO_DRIVER
from adrrt_sumo.scenario import Scenario
from adrrt_sumo.sim.driver import Driver, DriverSetup
from adrrt_sumo.sim.ego import EGO_ID
from adrrt_sumo.sim.inputs import PreparedRun, prepare_run
from adrrt_sumo.sim.insertion import never_inserted_reason
from adrrt_sumo.sim.planning_driver import PlanningDriver
from adrrt_sumo.sim.run_files import (RUN_OUTPUTS, read_sumo_outputs, user_sumo_args, write_demand,
                                      write_replay_files, write_run_outputs)
from adrrt_sumo.sim.session import SumoSession
from adrrt_sumo.sim.sumo_driver import SumoDriver
from adrrt_sumo.sim.traffic_view import LiveTraffic

__all__ = ["RunSummary", "prepare_run", "run_scenario", "EGO_ID", "RUN_OUTPUTS", "make_driver", "SingleEgoLoop"]


def make_driver(session: SumoSession, prepared: PreparedRun, setup: DriverSetup, summary: RunSummary,
                **kwargs) -> Driver:
    """The driver of ``setup.driver``: SUMO's own for ``"sumo"``, else ours with that planner."""
    kind = SumoDriver if setup.driver == SUMO_DRIVER else PlanningDriver
    return kind(session, prepared.lane_graph, setup, summary, **kwargs)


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
    driver_name = planner or scenario.planner.driver
    seed = scenario.seed if seed is None else seed
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    summary = RunSummary(scenario=scenario.name, driver=driver_name, seed=seed, ego_id=ego_id,
                         route_length_m=prepared.route.reference_path.length_m,
                         turns_on_route=sum(1 for t in prepared.route.turns if t.kind != "straight"),
                         begin_s=scenario.begin_s)
    driver = None
    t_wall = time.perf_counter()
    with errors_into(summary):
        routes = write_demand(scenario, prepared.net_path, out_dir, seed, with_ego=True)
        with SumoSession(prepared.net_path, route_files=[*prepared.route_files, *routes],
                         step_length_s=scenario.step_length_s, seed=seed,
                         fcd_path=out_dir / "fcd.xml" if write_outputs else None, fcd_vehicles=(ego_id,),
                         fcd_radius_m=fcd_radius_m, end_s=scenario.duration_s + 1,
                         outputs_dir=out_dir if write_outputs else None, ssm_vehicles=(ego_id,),
                         demand_scale=scenario.demand_scale, interface=interface,
                         **user_sumo_args(prepared, out_dir, interface)) as session:
            summary.begin_s = session.time_s()  # SUMO's clock at the begin: simulated time counts from it
            if write_outputs:
                write_replay_files(out_dir, session.args, prepared, driver_name, fcd_radius_m)
            setup = DriverSetup(ego_id, scenario.ego, prepared.route, scenario.planner, driver_name, seed,
                                scenario.step_length_s, scenario.duration_s)
            driver = make_driver(session, prepared, setup, summary)
            SingleEgoLoop(session, driver).run()
    summary.wall_time_s = round(time.perf_counter() - t_wall, 3)
    if write_outputs:
        read_sumo_outputs(out_dir, summary, ego_id)
        write_run_outputs(out_dir, summary, driver.rows if driver is not None else [], prepared)
    return summary


class SingleEgoLoop:
    """Steps SUMO for one driver until its trip ends (arrived, timeout, blocked, error)."""

    def __init__(self, session: SumoSession, driver: Driver) -> None:
        self.session, self.driver = session, driver
        self.traffic = LiveTraffic(session.traci)

    def run(self) -> None:
        driver, session = self.driver, self.session
        driver.insert()
        try:
            t = self._wait_for_departure()
            driver.begin(t, self.traffic)
            session.follow_in_gui(driver.vehicle_id)  # sumo-gui only: its view tracks the ego
            clock = driver.rec.clock
            while True:
                clock.lap("other")
                t = session.step()
                clock.lap("sumo_step")
                if driver.step(t, self.traffic.snapshot(t), session.collisions(), session.vehicle_count()):
                    break
            if driver.summary.arrived and driver.ego.present():
                self._drive_out()
        finally:
            driver.end()

    def _wait_for_departure(self) -> float:
        """Step until the ego is in the network; the time (s) then."""
        while True:
            t = self.session.step()
            self.driver.rec.tick(t)
            if self.driver.ego.departed_now():
                return t
            if t > self.driver.setup.duration_s:  # SUMO tried each step until now (as for its own vehicles)
                setup = self.driver.setup
                raise SimulationError(never_inserted_reason(self.session.traci, setup.vehicle_id, setup.ego.depart_s,
                                                            t, setup.route.edges[0] if setup.route.edges else None))

    def _drive_out(self, limit_s: float = 3.0) -> None:
        """After the hand-back: SUMO drives the ego its last metre, so that SUMO arrives it and its
        tripinfo is an arrival (a TraCI removal is written as "vaporized"); after ``limit_s``, it is
        removed."""
        for _ in range(int(round(limit_s / self.driver.dt))):
            self.session.step()
            if not self.driver.ego.present():
                return
        self.driver.ego.remove()
