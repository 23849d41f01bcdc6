"""Right of way at a plain priority junction in real SUMO (the probe of issue 24): the major road W-E,
the minor road S-N, one lane each way at 13.9 m/s, and one scripted SUMO car that reaches the junction
within about +-1-3 s of the ego. Each run is its own process (libsumo), about 40 s simulated."""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET
from pathlib import Path

import pandas as pd
import pytest
from helpers import FOUR_ARM_EDGES, adrrt, four_arm_nodes

from adrrt_sumo.sumo_home import run_sumo_tool

NODES = four_arm_nodes("priority")
RIGHT, LEFT = ("E_C", "C_W"), ("W_C", "C_E")  # for the ego on S -> N: a car from its right, from its left
EDGES = FOUR_ARM_EDGES
ROUTES = {"major": ("W_C", "C_E"), "minor": ("S_C", "C_N")}


def probe(tmp_path: Path, ego_road: str, foe_depart_s: float, *, centre: str = "priority",
          foe_route: tuple[str, str] | None = None) -> tuple[dict, pd.DataFrame, dict[str, list]]:
    """Run the ego along ``ego_road`` with SUMO's car on the other road (or on ``foe_route``) departing at
    ``foe_depart_s``, the junction of type ``centre``: (summary, the ego's trajectory, the foe's (time,
    speed, lane) from SUMO's FCD)."""
    (tmp_path / "x.nod.xml").write_text(four_arm_nodes(centre))
    (tmp_path / "x.edg.xml").write_text(EDGES)
    run_sumo_tool("netconvert", "--node-files", str(tmp_path / "x.nod.xml"), "--edge-files",
                  str(tmp_path / "x.edg.xml"), "--no-turnarounds", "-o", str(tmp_path / "cross.net.xml"))
    foe = "minor" if ego_road == "major" else "major"
    (origin, dest), (f_from, f_to) = ROUTES[ego_road], foe_route or ROUTES[foe]
    scenario = tmp_path / "probe.toml"
    scenario.write_text(f"""name = "probe-{ego_road}"
net = "cross.net.xml"
duration_s = 60.0
seed = 1
[ego]
from = "{origin}"
to = "{dest}"
depart_s = {6.0 if ego_road == "major" else 7.0}
depart_speed_mps = 13.89
[[vehicles]]
id = "{foe}"
route = ["{f_from}", "{f_to}"]
depart_s = {foe_depart_s}
depart_lane = 0
depart_pos_m = 0.0
""")
    out = tmp_path / "out"
    res = adrrt("run", str(scenario), "--out", str(out), "--fcd-radius", "150", "--seed", "1")
    assert res.returncode == 0, res.stdout + res.stderr
    foe_rows = [(float(ts.get("time")), float(v.get("speed")), v.get("lane"))
                for ts in ET.parse(out / "fcd.xml").getroot().iter("timestep")
                for v in ts.iter("vehicle") if v.get("id") == foe]
    return json.loads((out / "summary.json").read_text()), pd.read_csv(out / "trajectory.csv"), foe_rows


@pytest.mark.parametrize("minor_depart_s", [0.85, 1.85, 2.85])
def test_on_the_major_road_the_ego_keeps_its_speed_past_a_minor_car_that_yields(tmp_path, minor_depart_s):
    summary, traj, minor = probe(tmp_path, "major", minor_depart_s)
    assert summary["collisions"] == 0
    inside = traj[traj["edge"].astype(str).str.startswith(":")]
    assert len(inside) > 0 and inside["speed_mps"].min() > 13.0  # never slows, let alone stops, inside
    assert traj["speed_mps"].min() > 13.0 and summary["max_decel_mps2"] < 1.0
    assert summary["travel_time_s"] < 29.5  # free flow: 28.5 s (SUMO's driver: 28.5 s)
    assert min(v for _, v, _ in minor) < 7.0  # SUMO's minor car did yield to the ego


@pytest.mark.parametrize("major_depart_s", [1.40, 2.40, 3.40, 4.40])
def test_on_the_minor_road_the_ego_slows_at_its_link_and_waits_for_the_major_car(tmp_path, major_depart_s):
    summary, traj, major = probe(tmp_path, "minor", major_depart_s)
    assert summary["collisions"] == 0 and summary["arrived"]
    pet = summary["ssm_min_pet_s"]
    assert pet is None or pet >= 1.5
    before = traj[traj["edge"] == "S_C"]
    assert before["speed_mps"].min() < 5.0  # slows at its minor link as SUMO's driver does (3.1 m/s)
    assert summary["max_decel_mps2"] <= 3.0  # no hard braking of the ego ...
    first = next(i for i, (_, v, _) in enumerate(major) if v >= 13.0)
    assert min(v for _, v, _ in major[first:]) > 13.0  # ... nor of the major car, once at its speed


def test_the_junction_records_read_sumo_s_request_matrix(tmp_path):
    """netconvert's priority junction: the major straight link yields to nothing and the minor road's
    lanes yield to it; the minor straight link yields to both major approaches."""
    import sumolib
    from types import SimpleNamespace

    from adrrt_sumo.decision.junction_links import junction_links

    (tmp_path / "x.nod.xml").write_text(NODES)
    (tmp_path / "x.edg.xml").write_text(EDGES)
    run_sumo_tool("netconvert", "--node-files", str(tmp_path / "x.nod.xml"), "--edge-files",
                  str(tmp_path / "x.edg.xml"), "--no-turnarounds", "-o", str(tmp_path / "cross.net.xml"))
    net = sumolib.net.readNet(str(tmp_path / "cross.net.xml"), withInternal=True)
    turn = lambda a, b: SimpleNamespace(tls="", junction="C", from_lane=f"{a}_0", to_lane=f"{b}_0",  # noqa: E731
                                        via=tuple(c.getViaLaneID() for c in net.getLane(f"{a}_0").getOutgoing()
                                                  if c.getToLane().getID() == f"{b}_0"))
    (major,) = junction_links(net, [turn("W_C", "C_E")], [192.8], [207.2])
    assert major.state == "M" and major.foes == ()
    assert {f.approach_lane for f in major.yielding} == {"S_C_0", "N_C_0", "E_C_0"}  # E_C_0: its left turn
    (minor,) = junction_links(net, [turn("S_C", "C_N")], [192.8], [207.2])
    assert minor.state == "m" and {f.approach_lane for f in minor.foes} == {"W_C_0", "E_C_0"}
    assert all(0.0 <= f.ego_in_m < f.ego_out_m <= 14.4 + 1e-6 for f in minor.foes)


@pytest.mark.parametrize("foe_depart_s", [1.40, 3.40])
def test_right_before_left_the_ego_waits_for_a_car_from_its_right(tmp_path, foe_depart_s):
    """A right-before-left junction (SUMO's link state ``=``; A10KW has 92 of them, bs3d 40, DRT 108): on
    S -> N the ego yields to SUMO's car from its right (E -> W), as on a minor link: it slows at its line,
    and enters only with a gap, so that the car from the right never brakes for it and the PET stays at
    1.5 s or more. Before the rule, the ego braked at up to 6.3 m/s2 for it and did not slow at its line."""
    summary, traj, foe = probe(tmp_path, "minor", foe_depart_s, centre="right_before_left", foe_route=RIGHT)
    assert summary["collisions"] == 0 and summary["arrived"]
    pet = summary["ssm_min_pet_s"]
    assert pet is None or pet >= 1.5
    assert traj[traj["edge"] == "S_C"]["speed_mps"].min() < 7.0  # slows at its link, as SUMO's drivers do
    assert summary["max_decel_mps2"] <= 3.0
    first = next(i for i, (_, v, _) in enumerate(foe) if v >= 13.0)
    on_approach = [v for _, v, lane in foe[first:] if lane == "E_C_0"]
    # the car with the right of way slows no more than for its own link (no link has priority here: SUMO's
    # drivers slow for it: 6.14 m/s, the same with SUMO's driver as the ego)
    assert min(on_approach) > 6.0


@pytest.mark.parametrize("foe_depart_s", [1.40])
def test_right_before_left_a_car_from_the_left_yields_to_the_ego(tmp_path, foe_depart_s):
    """The same junction, SUMO's car from the ego's left (W -> E): it yields to the ego, which slows at its
    line (it cannot see far into the junction) but never stops and never brakes hard for it."""
    summary, traj, foe = probe(tmp_path, "minor", foe_depart_s, centre="right_before_left", foe_route=LEFT)
    assert summary["collisions"] == 0 and summary["arrived"]
    assert traj["speed_mps"].iloc[10:].min() > 1.0 and summary["max_decel_mps2"] <= 3.0
    assert min(v for _, v, _ in foe) < 7.0  # SUMO's car from the left did yield to it


@pytest.mark.parametrize("foe_depart_s", [1.40, 9.40])
def test_at_an_all_way_stop_the_ego_stops_and_takes_its_turn(tmp_path, foe_depart_s):
    """An all-way stop (SUMO's link state ``w``): every car stops at its line, then the first to have stood
    goes. The ego on S -> N stops at its line, also with nobody about (before, it drove through at
    13.9 m/s: nothing but the geometric rule looked at a ``w`` link); with SUMO's car from W at its line
    first (9.40), it waits for it, and goes after 2 s if the car is waiting for it in turn (SUMO's does).
    SUMO's driver as the ego: 39.4 s, PET 1.46 s (9.40); ours: 42.4 / 45.2 s (it starts braking for a stop
    from 150 m out, as for a red light), PET 1.39 s (SUMO's car following it through)."""
    summary, traj, foe = probe(tmp_path, "minor", foe_depart_s, centre="allway_stop", foe_route=("W_C", "C_E"))
    assert summary["collisions"] == 0 and summary["collisions_sumo"] == 0 and summary["arrived"]
    assert traj[traj["edge"] == "S_C"]["speed_mps"].min() < 0.1  # it stood at its line
    inside = traj[traj["edge"].astype(str).str.startswith(":")]
    assert inside["speed_mps"].min() > 0.5  # and never stood inside the junction
    assert summary["max_decel_mps2"] <= 3.0
    pet = summary["ssm_min_pet_s"]
    assert pet is None or pet >= 1.0
    assert summary["travel_time_s"] <= 1.2 * 39.4  # SUMO's driver's (measured in both cases)
