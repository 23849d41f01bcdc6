"""``adrrt replay RUN_DIR``: a finished run again, in sumo-gui (or a headless SUMO), from the run folder
alone: ``run.sumocfg`` (the simulation as the run set it up: network, demand, additional files, seed,
options), ``replay.json`` (how the ego entered) and ``trajectory.csv`` (the poses written to SUMO, put
back each step by ``moveToXY``). The ego's poses are the run's exactly; the other traffic is SUMO's and
reacts to them. SUMO maps the replayed ego onto its own route's lanes (keepRoute=3), where the run's
mapping may have strayed onto another edge for a step, so the others' reactions can differ there."""

from __future__ import annotations

import json
import math
from pathlib import Path

from adrrt_sumo.errors import ScenarioError, SimulationError
from adrrt_sumo.sim.ego import centre_to_sumo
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
    out_dir.mkdir(parents=True, exist_ok=True)
    ego, length = meta["ego_id"], float(meta["length_m"])
    for key, value in sumo_environ().items():
        os.environ.setdefault(key, value)
    import traci

    args = [str(sumo_binary("sumo-gui" if gui else "sumo")), "-c", str(run_dir / "run.sumocfg"),
            "--fcd-output", str(out_dir / "fcd.xml"), "--device.fcd.explicit", ego,
            "--tripinfo-output", str(out_dir / "tripinfo.xml"), "--tripinfo-output.write-unfinished", "true",
            "--statistic-output", str(out_dir / "statistics.xml"),
            *_additional_into(run_dir, out_dir)]
    if meta.get("fcd_radius_m"):
        args += ["--device.fcd.radius", f"{meta['fcd_radius_m']:g}"]
    if gui:
        args += ["--start", "true", "--quit-on-end", "true"]
    try:
        start_sumo(traci, args)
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
                traci.vehicle.moveToXY(ego, "", -1, fx, fy, angle, 3)  # exact pose, mapped onto its route
        while t < _run_end_s(run_dir, end) - 1e-9:  # as long as the run went on (after an arrival: the ego leaves)
            traci.simulationStep()
            t = traci.simulation.getTime()
    finally:
        traci.close()
    return out_dir / "fcd.xml"
