"""``adrrt replay RUN_DIR``: a finished run again, in sumo-gui (or a headless SUMO), from the run folder
alone: ``run.sumocfg`` (the simulation as the run set it up: network, demand, additional files, seed,
options), ``replay.json`` (how the ego entered) and ``trajectory.csv`` (the poses written to SUMO, put
back each step by ``moveToXY``). The ego's poses are the run's exactly; the other traffic is SUMO's and
reacts to them. As in the run, each pose is hinted onto the lane the run names for it (keepRoute=2) and
SUMO is told the speed along that lane (``sim.lane_speed``), so that it logs no emergency braking of the
ego where the run logged none (mapped onto its route's nearest lane instead, keepRoute=3, the replay of
fokr_bs_demo's junction 38 logged two)."""

from __future__ import annotations

import json
import math
from pathlib import Path

from adrrt_sumo.errors import ScenarioError, SimulationError
from adrrt_sumo.sim.ego import centre_to_sumo
from adrrt_sumo.sim.lane_speed import LaneSpeed
from adrrt_sumo.sim.session import start_sumo
from adrrt_sumo.sumo_home import sumo_binary, sumo_environ

__all__ = ["replay_run", "REPLAY_META"]

REPLAY_META = "replay.json"


def _run_end_s(run_dir: Path, last_pose_s: float) -> float:
    """When the run's SUMO stopped (its statistics' end), or the last pose's time without them: after an
    arrival the run let SUMO move the ego out for a step or more."""
    import xml.etree.ElementTree as ET

    try:
        performance = ET.parse(run_dir / "statistics.xml").getroot().find("performance")
        return max(float(performance.get("end")), last_pose_s)
    except (OSError, ET.ParseError, AttributeError, TypeError, ValueError):
        return last_pose_s


def _additional_into(run_dir: Path, out_dir: Path) -> list[str]:
    """The run's additional files with their outputs (detectors, a user's tlsstate or netstate dumps) sent
    to ``out_dir``: the run's copies name the run folder's files by absolute path, and a replay rewrote them."""
    import xml.etree.ElementTree as ET

    from adrrt_sumo.sumo_config import redirect_additional_outputs

    here = (run_dir / "run.sumocfg").resolve().parent
    values = [el.get("value", "") for el in ET.parse(run_dir / "run.sumocfg").getroot().iter("additional-files")]
    files = tuple(p if p.is_absolute() else here / p for v in values for p in map(Path, v.split(",")) if v)
    loaded, moved = redirect_additional_outputs(files, out_dir)
    return ["--additional-files", ",".join(str(p) for p in loaded)] if moved else []


def _lanes_driven(traci, rows) -> LaneSpeed:
    """SUMO's lane positions along the edges the run's rows name, in the order driven."""
    edges = [str(e) for e in dict.fromkeys(rows.edge) if isinstance(e, str) and e]
    return LaneSpeed(traci.lane, [f"{e}_0" for e in edges])


def _lane_and_speed(traci, lanes: LaneSpeed, place, ego: str, fx: float, fy: float) -> tuple[str, int, float]:
    """(edge, lane index) to hint ``moveToXY`` with for a row's front point (inside a junction: the
    internal edge's nearest lane), and the speed along that lane from where SUMO has the ego now."""
    edge, lane_index, speed = place
    if edge in ("", "nan"):
        return "", -1, speed
    if lane_index is None or not math.isfinite(float(lane_index)):
        lane_id = lanes.nearest_lane(edge, traci.edge.getLaneNumber(edge), fx, fy)
    else:
        lane_id = f"{edge}_{int(lane_index)}"
    v = traci.vehicle
    return edge, int(lane_id.rsplit("_", 1)[1]), lanes.speed_mps(
        lane_id, fx, fy, speed, traci.simulation.getDeltaT(), lanes.now(v, ego), lanes.allowed_mps(lane_id, v, ego))


def _sumo_args(run_dir: Path, out_dir: Path, meta: dict, gui: bool) -> list[str]:
    """SUMO's command line for the replay: the run's configuration, the replay's outputs in ``out_dir``."""
    args = [str(sumo_binary("sumo-gui" if gui else "sumo")), "-c", str(run_dir / "run.sumocfg"),
            "--fcd-output", str(out_dir / "fcd.xml"), "--device.fcd.explicit", meta["ego_id"],
            "--tripinfo-output", str(out_dir / "tripinfo.xml"), "--tripinfo-output.write-unfinished", "true",
            "--statistic-output", str(out_dir / "statistics.xml"),
            *_additional_into(run_dir, out_dir),
            "--log", str(out_dir / "sumo.log"), "--verbose", "false"]  # SUMO's messages: not the run's log, not stdout
    if meta.get("fcd_radius_m"):
        args += ["--device.fcd.radius", f"{meta['fcd_radius_m']:g}"]
    if gui:
        args += ["--start", "true", "--quit-on-end", "true"]
    return args


def replay_run(run_dir: Path, out_dir: Path, *, gui: bool = False) -> Path:
    """Replay ``run_dir`` with SUMO over TraCI (``gui``: sumo-gui, which starts playing and closes at the
    end); its FCD (the ego and the vehicles around it) goes to ``out_dir / "fcd.xml"``, returned, and
    SUMO's tripinfo (unfinished trips included, as the run's) and statistics beside it, to compare with the
    run's (A10KW's veh185: 1,602 vehicles inserted in both).
    Raises ``ScenarioError`` naming the file when the folder is not a finished run."""
    import os

    import pandas as pd

    run_dir, out_dir = Path(run_dir), Path(out_dir)
    for name in ("run.sumocfg", REPLAY_META, "trajectory.csv"):
        if not (run_dir / name).is_file():
            raise ScenarioError(f"{run_dir} is not a finished run folder (no {name})")
    meta = json.loads((run_dir / REPLAY_META).read_text())
    rows = pd.read_csv(run_dir / "trajectory.csv")
    poses = {round(float(r.time_s), 3): (float(r.x_m), float(r.y_m), float(r.heading_rad))
             for r in rows.itertuples()} if meta["moved"] else {}
    places = {round(float(r.time_s), 3): (str(r.edge), r.lane_index, float(r.speed_mps)) for r in rows.itertuples()}
    out_dir.mkdir(parents=True, exist_ok=True)
    ego, length = meta["ego_id"], float(meta["length_m"])
    for key, value in sumo_environ().items():
        os.environ.setdefault(key, value)
    import traci

    try:
        start_sumo(traci, _sumo_args(run_dir, out_dir, meta, gui))
    except (traci.TraCIException, traci.FatalTraCIError, OSError) as exc:
        raise SimulationError(f"SUMO did not start for the replay: {exc}") from None
    try:
        insert = meta.get("insert")
        if insert:
            traci.route.add(f"{ego}_route", insert["edges"])
            traci.vehicle.add(ego, f"{ego}_route", typeID=insert["type_id"], depart=f"{insert['depart_s']:g}",
                              departLane=str(insert["depart_lane"]), departPos=f"{insert['depart_pos_m']:g}",
                              departSpeed=f"{insert['depart_speed_mps']:g}")
        end = float(rows.time_s.max()) if len(rows) else float(meta.get("end_s", 0.0))
        lanes = _lanes_driven(traci, rows)
        controlled, t = False, traci.simulation.getTime()
        while t < end + 1e-9:
            traci.simulationStep()
            t = traci.simulation.getTime()
            pose = poses.get(round(t, 3))
            if pose is None or ego not in traci.vehicle.getIDList():
                continue
            if not controlled:
                traci.vehicle.setSpeedMode(ego, 0)
                traci.vehicle.setLaneChangeMode(ego, 0)
                controlled = True
            fx, fy, angle = centre_to_sumo(*pose, length)
            if all(math.isfinite(v) for v in (fx, fy, angle)):
                edge, lane, speed = _lane_and_speed(traci, lanes, places[round(t, 3)], ego, fx, fy)
                traci.vehicle.moveToXY(ego, edge, lane, fx, fy, angle, 2)  # exact pose, on the run's lane
                traci.vehicle.setPreviousSpeed(ego, speed)
        while t < _run_end_s(run_dir, end) - 1e-9:  # as long as the run went on (after an arrival: the ego leaves)
            traci.simulationStep()
            t = traci.simulation.getTime()
    finally:
        traci.close()
    return out_dir / "fcd.xml"
