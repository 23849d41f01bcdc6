"""A run's files: the demand it adds (scripted vehicles, generated background traffic), the SUMO options for
the user's own files, and the outputs it writes (``summary.json``, ``trajectory.csv`` or a fleet's
``vehicles.csv`` and ``trajectories.csv``, ``path.png``, ``run.sumocfg`` and ``replay.json``), written
once for the single-ego loop and the fleet."""

from __future__ import annotations

import json
import logging
from pathlib import Path

from adrrt_sumo.errors import AdrrtError
from adrrt_sumo.files import write_text_atomic
from adrrt_sumo.metrics.sumo_outputs import read_ssm, read_tripinfo
from adrrt_sumo.metrics.summary import RunSummary
from adrrt_sumo.planner.names import SUMO_DRIVER
from adrrt_sumo.scenario import Scenario
from adrrt_sumo.sim.ego import EGO_ID, depart_pos_m
from adrrt_sumo.sim.inputs import PreparedRun
from adrrt_sumo.sim.lights import LIGHTS_FILE, fixed_lights
from adrrt_sumo.sim.routes_xml import write_scripted_routes
from adrrt_sumo.sim.traffic import generate_background_traffic
from adrrt_sumo.sumo_config import LOOP_NEEDS, loop_options, output_options, redirect_additional_outputs, \
    runnable_config, write_run_config

__all__ = ["SUMO_LOG", "RUN_OUTPUTS", "FLEET_OUTPUTS", "write_demand", "user_sumo_args", "write_replay_files",
           "read_sumo_outputs", "write_run_outputs", "write_fleet_outputs"]

log = logging.getLogger(__name__)

SUMO_LOG = "sumo.log"  # SUMO's own messages, for a run of a user's configuration

# the files a run writes into its folder (an earlier run's are replaced only when asked)
RUN_OUTPUTS = ("summary.json", "trajectory.csv", "fcd.xml", "path.png", "scripted.rou.xml", "background.rou.xml",
               "background.trips.xml", "background.rou.alt.xml", "tripinfo.xml", "ssm.xml", "collisions.xml",
               "statistics.xml", "run.sumocfg", "replay.json", "user.sumocfg", LIGHTS_FILE, SUMO_LOG)
FLEET_OUTPUTS = ("summary.json", "vehicles.csv", "trajectories.csv", "scripted.rou.xml", "background.rou.xml",
                 "background.trips.xml", "background.rou.alt.xml", "tripinfo.xml", "ssm.xml", "collisions.xml",
                 "statistics.xml", LIGHTS_FILE, SUMO_LOG)


def write_demand(scenario: Scenario, net_path: Path, out_dir: Path, seed: int, *, with_ego: bool) -> list[Path]:
    """The route files the run adds to the user's: ``scripted.rou.xml`` (the scenario's scripted
    vehicles, and with ``with_ego`` the ego's vType; written only when it has something to hold) and the
    generated background traffic, in ``out_dir``."""
    routes = []
    if with_ego or scenario.vehicles:
        routes.append(out_dir / "scripted.rou.xml")
        write_scripted_routes(scenario, routes[-1])
    bg = generate_background_traffic(net_path, out_dir, seed=seed,
                                     density_veh_per_h_per_km=scenario.traffic.density_veh_per_h_per_km,
                                     end_s=scenario.traffic.end_s)
    if bg is not None:
        routes.append(bg)
    return routes


def user_sumo_args(prepared: PreparedRun, out_dir: Path, interface: str) -> dict:
    """The SumoSession arguments for the user's own SUMO files and options (none for our own scenarios):
    the .sumocfg, the additional files (a copy in ``out_dir`` for those that write outputs), the loop's
    options and the user's, each change said once."""
    where = prepared.scenario.source or prepared.scenario.name
    lights = fixed_lights(prepared.scenario.lights, prepared.net_path, prepared.additional_files, out_dir, where)
    if not (prepared.sumo_config or prepared.additional_files or prepared.sumo_options):
        return {} if lights is None else {"additional_files": [lights]}
    options = dict(prepared.sumo_options)
    extra, notes = loop_options(options, out_dir, where)
    given = dict(prepared.scenario.sumo.options)
    for name, value in given.items():  # the scenario's own options, after the loop's (they do not clash)
        if name not in LOOP_NEEDS and name not in output_options(given):
            extra += [f"--{name}", value]
    additional, moved = redirect_additional_outputs(prepared.additional_files, out_dir)
    additional += [lights] if lights is not None else []  # loaded last: its programs replace the others' 
    if moved:
        notes.append(f"the additional files' outputs ({', '.join(moved)}) in the run folder")
    lateral = None if "lateral-resolution" in options else 0.8
    if lateral is not None:
        notes.append("--lateral-resolution 0.8 (the sublane model, so that other drivers see a lane change)")
    # SUMO's messages (a configuration's verbose loading report, its statistics) go to a log in the run
    # folder (the user's own log is moved there already), not to our stdout; warnings and errors still
    # go to stderr as well; a scenario's own sumo_options.verbose is the user's choice (and SUMO refuses
    # an option given twice)
    extra += [] if "verbose" in given else ["--verbose", "false"]
    if not any(options.get(name) for name in ("log", "log-file")):
        extra += ["--log", str(out_dir / SUMO_LOG)]
        notes.append(f"its messages in {SUMO_LOG} (in the run folder), not on stdout")
    if notes:
        log.warning("%s: SUMO runs with %s", where, "; ".join(notes))
    config = runnable_config(prepared.sumo_config, out_dir, gui=interface == "gui") if prepared.sumo_config else None
    return {"config_path": config,
            "additional_files": additional, "extra_args": extra, "lateral_resolution_m": lateral}


def write_replay_files(out_dir: Path, args: list[str], prepared: PreparedRun, driver: str,
                        fcd_radius_m: float) -> None:
    """``run.sumocfg`` (the simulation as this run set it up) and ``replay.json`` (how the ego enters
    and whether its poses were written), for ``adrrt replay``."""
    sc = prepared.scenario
    write_run_config(args, out_dir / "run.sumocfg")
    first = prepared.lane_graph.graph.nodes[prepared.route.lanes[0]]
    insert = None if sc.ego.vehicle_id else {
        "edges": list(prepared.route.edges), "type_id": "ego_type", "depart_s": sc.ego.depart_s,
        "depart_lane": first["index"],
        "depart_pos_m": depart_pos_m(prepared.route.origin.pos_m, first["length_m"], sc.ego.length_m),
        "depart_speed_mps": sc.ego.depart_speed_mps}
    meta = {"ego_id": sc.ego.vehicle_id or EGO_ID, "length_m": sc.ego.length_m, "moved": driver != SUMO_DRIVER,
            "insert": insert, "fcd_radius_m": fcd_radius_m, "end_s": sc.duration_s}
    write_text_atomic(out_dir / "replay.json", json.dumps(meta, indent=1) + "\n")


def read_sumo_outputs(out_dir: Path, summary: RunSummary, ego_id: str) -> None:
    """The summary's gap and TTC from SUMO's SSM device (one definition for every driver), and SUMO's
    tripinfo of the ego."""
    ssm = read_ssm(out_dir / "ssm.xml")
    if ssm is not None:
        summary.min_gap_m, summary.min_ttc_s = ssm.min_gap_m, ssm.min_ttc_s
        summary.min_gap_leader, summary.min_gap_time_s = ssm.min_gap_leader, ssm.min_gap_time_s
        summary.min_ttc_foe, summary.min_ttc_time_s, summary.min_ttc_encounter = \
            ssm.min_ttc_foe, ssm.min_ttc_time_s, ssm.min_ttc_encounter
        summary.ssm_conflicts, summary.ssm_max_drac_mps2, summary.ssm_min_pet_s = \
            ssm.conflicts, ssm.max_drac_mps2, ssm.min_pet_s
    trip = read_tripinfo(out_dir / "tripinfo.xml", ego_id)
    if trip is not None:
        summary.sumo_arrived = trip.arrived
        summary.sumo_route_length_m = round(trip.route_length_m, 2)
        summary.sumo_time_loss_s = round(trip.time_loss_s, 2)


def write_run_outputs(out_dir: Path, summary: RunSummary, rows: list[dict], prepared: PreparedRun) -> None:
    write_text_atomic(out_dir / "summary.json", json.dumps(summary.to_dict(), indent=2) + "\n")
    _trajectory_table(rows).to_csv(out_dir / "trajectory.csv", index=False)
    try:
        from adrrt_sumo.report.plots import plot_run

        plot_run(prepared.lane_graph, prepared.route, rows, summary, out_dir / "path.png")
    except AdrrtError:
        pass  # matplotlib not installed: the other outputs stand


def write_fleet_outputs(out_dir: Path, summary, drivers) -> None:
    """A fleet's ``summary.json``, ``vehicles.csv`` (one row per automated vehicle) and
    ``trajectories.csv`` (every automated vehicle's rows)."""
    import pandas as pd

    write_text_atomic(out_dir / "summary.json", json.dumps(summary.to_dict(), indent=2) + "\n")
    pd.DataFrame(summary.vehicles).to_csv(out_dir / "vehicles.csv", index=False)
    _trajectory_table([{"vehicle": d.vehicle_id, **row} for d in drivers for row in d.rows]).to_csv(
        out_dir / "trajectories.csv", index=False)


def _trajectory_table(rows: list[dict]):
    import pandas as pd

    table = pd.DataFrame(rows)
    if "lane_index" in table:  # empty inside junctions: integers with gaps, not floats
        table["lane_index"] = table["lane_index"].astype("Int64")
    return table
