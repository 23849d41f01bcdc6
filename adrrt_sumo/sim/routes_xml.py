"""The route file of a scenario's ego type and scripted vehicles, written with an XML library (ids
and values are escaped, never pasted into markup)."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

from adrrt_sumo.scenario import Scenario
from adrrt_sumo.trajectory.speed import IDM

__all__ = ["write_scripted_routes", "EGO_IDM_TYPE"]

SCRIPTED_LC = {"lcStrategic": "-1", "lcSpeedGain": "0", "lcKeepRight": "0", "lcCooperative": "0"}


EGO_IDM_TYPE = "ego_idm"  # the baseline's ego once inserted: our controller's IDM


def write_scripted_routes(scenario: Scenario, path: Path) -> None:
    """``ego_type`` (the ego's size and top speed; none in a fleet scenario) and one vType and vehicle per
    scripted vehicle (which never changes lanes on its own), in departure order, with its stop when it
    has one."""
    root = ET.Element("routes")
    if scenario.ego is not None:
        _ego_types(root, scenario.ego)
    for v in scenario.vehicles:
        ET.SubElement(root, "vType", id=f"scripted_{v.id}", vClass="passenger", color="0,0,1",
                      maxSpeed=f"{v.max_speed_mps:g}", **SCRIPTED_LC)
    for v in sorted(scenario.vehicles, key=lambda v: v.depart_s):
        veh = ET.SubElement(root, "vehicle", id=v.id, type=f"scripted_{v.id}", depart=f"{v.depart_s:g}",
                            departLane=str(v.depart_lane), departPos=f"{v.depart_pos_m:g}", departSpeed="0")
        ET.SubElement(veh, "route", edges=" ".join(v.route))
        if v.stop_pos_m is not None:
            lane = v.stop_lane if v.stop_lane is not None else v.depart_lane
            ET.SubElement(veh, "stop", lane=f"{v.route[0]}_{lane}", endPos=f"{v.stop_pos_m:g}",
                          duration=f"{v.stop_duration_s:g}")
    ET.indent(root, space="    ")
    ET.ElementTree(root).write(path, encoding="UTF-8", xml_declaration=True)


def _ego_types(root: ET.Element, ego) -> None:
    ET.SubElement(root, "vType", id="ego_type", vClass="passenger", length=f"{ego.length_m:g}",
                  width=f"{ego.width_m:g}", maxSpeed=f"{ego.max_speed_mps:g}", color="1,0,0")
    # SUMO's driver (the baseline) follows with the same IDM as our controller, a fair comparison: the ego
    # takes this type once it is in (SUMO's IDM refuses some insertions at speed that its default allows)
    idm = IDM(max_accel_mps2=ego.max_accel_mps2, comfort_decel_mps2=ego.comfort_decel_mps2)
    ET.SubElement(root, "vType", id=EGO_IDM_TYPE, vClass="passenger", length=f"{ego.length_m:g}",
                  width=f"{ego.width_m:g}", maxSpeed=f"{ego.max_speed_mps:g}", color="1,0,0",
                  carFollowModel="IDM", accel=f"{idm.max_accel_mps2:g}", decel=f"{idm.comfort_decel_mps2:g}",
                  emergencyDecel=f"{idm.max_decel_mps2:g}", minGap=f"{idm.min_gap_m:g}",
                  tau=f"{idm.time_headway_s:g}", delta=f"{idm.delta:g}", speedFactor="1", sigma="0")
