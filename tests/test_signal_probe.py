"""Right of way at a signalised junction in real SUMO (issue 24): a 4-arm junction C with a light
(netconvert), one lane each way at 13.9 m/s, the major road W-E, and a fixed program: N-S green 20 s,
amber 3 s, W-E green 30 s (its left turns permissive, ``g``), amber 3 s. The ego comes from W; one
scripted SUMO car meets it. Each run is its own process (libsumo), 70 s simulated."""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET
from pathlib import Path
from types import SimpleNamespace

import numpy as np
from helpers import FOUR_ARM_EDGES, adrrt, four_arm_nodes

from adrrt_sumo.sumo_home import run_sumo_tool

NODES = four_arm_nodes("traffic_light")
EDGES = FOUR_ARM_EDGES
# link indices: N_C 0-2, E_C 3-5, S_C 6-8, W_C 9-11 (right, straight, left)
LIGHTS = """<additional><tlLogic id="C" type="static" programID="probe" offset="0">
  <phase duration="20" state="GGgrrrGGgrrr"/> <phase duration="3" state="yyyrrryyyrrr"/>
  <phase duration="30" state="rrrGGgrrrGGg"/> <phase duration="3" state="rrryyyrrryyy"/>
</tlLogic></additional>"""
LINE_M = 192.8  # every approach's stop line on its lane


def network(d: Path) -> Path:
    (d / "x.nod.xml").write_text(NODES)
    (d / "x.edg.xml").write_text(EDGES)
    run_sumo_tool("netconvert", "--node-files", str(d / "x.nod.xml"), "--edge-files", str(d / "x.edg.xml"),
                  "--no-turnarounds", "-o", str(d / "tls.net.xml"))
    (d / "lights.add.xml").write_text(LIGHTS)
    return d / "tls.net.xml"


def probe(d: Path, ego_to: str, routes_xml: str = "<routes/>", vehicles_toml: str = "", planner: str = "ad-rrt-star"):
    """The ego W_C -> ``ego_to`` departing at 20 s at 13.89 m/s (at its line at ~34 s, W-E green);
    (summary, {vehicle: [(time, speed, lane, pos)]} from SUMO's FCD, the ego's id)."""
    network(d)
    (d / "foes.rou.xml").write_text(routes_xml)
    (d / "probe.toml").write_text(f"""name = "signal-probe"
net = "tls.net.xml"
duration_s = 70.0
seed = 1
route_files = ["foes.rou.xml"]
additional_files = ["lights.add.xml"]
[ego]
from = "W_C"
to = "{ego_to}"
depart_s = 20.0
depart_speed_mps = 13.89
{vehicles_toml}""")
    out = d / "out"
    res = adrrt("run", str(d / "probe.toml"), "--out", str(out), "--fcd-radius", "150", "--seed", "1",
                "--planner", planner)
    assert res.returncode == 0, res.stdout + res.stderr
    fcd: dict[str, list] = {}
    for ts in ET.parse(out / "fcd.xml").getroot().iter("timestep"):
        for v in ts.iter("vehicle"):
            fcd.setdefault(v.get("id"), []).append((float(ts.get("time")), float(v.get("speed")), v.get("lane"),
                                                    float(v.get("pos"))))
    summary = json.loads((out / "summary.json").read_text())
    return summary, fcd, summary["vehicle_id"] if "vehicle_id" in summary else next(
        k for k in fcd if k not in ("oncoming", "queue"))


def inside(rows) -> list:
    return [r for r in rows if r[2].startswith(":")]


def test_a_permissive_left_turn_waits_for_the_oncoming_car_and_then_goes(tmp_path):
    """The ego turns left W -> N on its ``g`` link; SUMO's car comes straight from E on its ``G`` link
    and reaches its line 1.3 s before the ego would. Before the rule the ego entered 0.1 s after it
    and stood inside the junction (braking at 5.8 m/s^2); SUMO's driver as the ego slows to
    3.0 m/s at its line and turns behind it (PET 1.7 s, travel 34.5 s)."""
    routes = """<routes><vehicle id="oncoming" depart="21.5" departSpeed="13.89" departPos="0">
      <route edges="E_C C_W"/></vehicle></routes>"""
    summary, fcd, ego = probe(tmp_path, "C_N", routes)
    assert summary["collisions"] == 0 and summary["arrived"]
    oncoming_out = inside(fcd["oncoming"])[-1][0]
    assert min(v for _, v, _, _ in fcd["oncoming"]) > 13.5  # SUMO's car never had to slow
    assert inside(fcd[ego])[0][0] > oncoming_out  # it waited for the oncoming car ...
    # ... before its line: it does not stand inside the junction (before the rule: 0.2 s after it left)
    assert not [t for t, v, _, _ in inside(fcd[ego]) if v < 0.3 and t <= oncoming_out + 2.0]
    assert summary["max_decel_mps2"] <= 4.0
    assert summary["travel_time_s"] < 40.0  # ... and then went (38.0 s)


def test_the_ego_does_not_enter_a_junction_whose_exit_is_blocked(tmp_path):
    """W -> E straight at its green; SUMO's car stands on C_E with its rear 2 m past the junction from
    25 s to 37 s. Before the rule the ego followed it into the junction and stood there with its rear
    across the N-S lanes; SUMO's driver as the ego waits at its line (at 191-192 m)."""
    queue = """[[vehicles]]
id = "queue"
route = ["C_E"]
depart_s = 25.0
stop_lane = 0
stop_pos_m = 7.0
stop_duration_s = 12.0
"""
    summary, fcd, ego = probe(tmp_path, "C_E", vehicles_toml=queue)
    assert summary["collisions"] == 0 and summary["arrived"]
    stood = [(lane, pos) for _, v, lane, pos in fcd[ego] if v < 0.3]
    assert stood, "the ego never waited for the blocked exit"
    assert all(lane == "W_C_0" and pos > LINE_M - 8.0 for lane, pos in stood), stood  # at its line


def probe_links(to_edge: str):
    """The probe network (sumolib, with internal lanes) and the ``JunctionLink`` of W_C -> ``to_edge``."""
    import tempfile

    import sumolib

    from adrrt_sumo.decision.junction_links import junction_links

    with tempfile.TemporaryDirectory() as d:
        net = sumolib.net.readNet(str(network(Path(d))), withInternal=True)
    conn = next(c for c in net.getLane("W_C_0").getOutgoing() if c.getToLane().getID() == f"{to_edge}_0")
    via, lane = [], conn.getViaLaneID()
    while lane:  # the left turn's internal lanes continue into each other
        via.append(lane)
        nxt = net.getLane(lane).getOutgoing()[0]
        lane = nxt.getViaLaneID() or (nxt.getToLane().getID() if nxt.getToLane().getID().startswith(":") else "")
    turn = SimpleNamespace(tls="C", junction="C", from_lane="W_C_0", to_lane=f"{to_edge}_0", via=tuple(via),
                           tl_link=conn.getTLLinkIndex())
    links = junction_links(net, [turn], [LINE_M], [LINE_M + 14.4])
    assert len(links) == 1 and links[0].tls == "C" and links[0].tl_link == conn.getTLLinkIndex()
    return net, links


def test_the_light_s_state_makes_the_link():
    """SUMO's response at the probe's light: at W-E green the left turn W -> N (``g``) yields to the
    oncoming E_C links that are green (straight and right turn), and the straight W -> E (``G``) is
    yielded to by the oncoming left turn (``g``) and by every N-S link (red)."""
    from adrrt_sumo.decision.signal_rules import live_link

    green = "rrrGGgrrrGGg"
    _, (left,) = probe_links("C_N")
    live = live_link(left, green)
    assert live.link.state == "m" and {f.tl_link for f in live.link.foes} == {3, 4}
    _, (straight,) = probe_links("C_E")
    live = live_link(straight, green)
    assert live.link.state == "M" and live.link.foes == ()
    assert {f.tl_link for f in live.red} == {1, 2, 6, 7, 8} and 5 not in {f.tl_link for f in live.red}
    assert live_link(straight, "") is None  # the light not read: the base rule


def test_at_a_fresh_green_the_ego_waits_for_a_car_that_runs_the_red():
    """The #6152 case, on the probe's links (sumolib's request matrix, no simulation): the ego stands at
    its line as W-E turns green; SUMO's car from S, on its now red link, is 15 m before its line at
    13.9 m/s and not braking (it needs 6.4 m/s^2 to stop: it will run the red). The ego waits for it at
    its line; one that can still stop comfortably (40 m before its line) it does not wait for, nor for
    one standing at the line. Before the rule signalised junctions had no record: nothing held the
    ego, and the geometric rule does not see a car 1.6 s away."""
    from adrrt_sumo.decision.junction_row import JunctionRightOfWay
    from adrrt_sumo.decision.right_of_way import EgoOnPath, GeometricRightOfWay, Yield
    from adrrt_sumo.lane_path import LanePath
    from adrrt_sumo.obstacles.obstacle_set import VehicleState

    net, links = probe_links("C_E")
    rule = JunctionRightOfWay(GeometricRightOfWay(None), links)
    path = LanePath.from_points(np.array([xy[:2] for lane in ("W_C_0", "C_E_0") for xy in net.getLane(lane).getShape()]))
    s = LINE_M - 0.5 - 2.25
    ego = EgoOnPath("ego", path, s, 0.0, 4.5, 1.8, 3.0, s_route_m=s)
    x, y0 = net.getLane("S_C_0").getShape()[-1][:2]

    def from_south(to_line_m, speed_mps, accel_mps2=0.0):
        return VehicleState("runner", x, y0 - to_line_m - 2.25, 1.5708, 4.5, 1.8, speed_mps, "S_C_0",
                            LINE_M - to_line_m, accel_mps2)

    green = {"C": "rrrGGgrrrGGg"}
    held = rule.decide(ego, [from_south(15.0, 13.9)], set(), green)
    assert held.line_m is not None and held.line_speed_mps == 0.0 and "runner" in held.to
    assert rule.decide(ego, [from_south(40.0, 13.9)], set(), green) == Yield()
    assert rule.decide(ego, [from_south(0.5, 0.0)], set(), green) == Yield()
