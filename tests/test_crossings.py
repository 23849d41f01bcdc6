"""Pedestrians and bicycles at a four-arm priority junction in real SUMO. Pedestrians: sidewalks and two
crossings that have priority over the cars (netconvert's ``priority="true"``), and two of SUMO's
pedestrians crossing the ego's exit arm from either side as it arrives. SUMO's cars wait for them; before
pedestrians were perceived, the ego ran one of them over (SUMO logged the collision, our check saw none).
Bicycles: a bike lane beside the ego's lane, ridden straight on while the ego turns right across it."""

from __future__ import annotations

import json
from pathlib import Path
from types import SimpleNamespace

import pandas as pd
import pytest
from helpers import FOUR_ARM_EDGES, adrrt, four_arm_nodes

from adrrt_sumo.sumo_home import run_sumo_tool

CROSSINGS = """<connections>
  <crossing node="C" edges="C_E E_C" priority="true"/>
  <crossing node="C" edges="W_C C_W" priority="true"/>
</connections>"""
# p0 comes from the north side (it walks the crossing against its lane's direction), p1 from the south
PERSONS = """<routes>
  <person id="p0" depart="13.0" departPos="183"><walk from="E_C" to="C_E" arrivalPos="20"/></person>
  <person id="p1" depart="14.0" departPos="8"><walk from="C_E" to="E_C" arrivalPos="150"/></person>
</routes>"""
CONFIG = """<configuration>
  <input><net-file value="zebra.net.xml"/><route-files value="persons.rou.xml"/></input>
  <time><begin value="0"/><end value="90"/><step-length value="0.2"/></time>
</configuration>"""


def zebra_net(folder: Path) -> Path:
    (folder / "x.nod.xml").write_text(four_arm_nodes("priority"))
    (folder / "x.edg.xml").write_text(FOUR_ARM_EDGES)
    (folder / "x.con.xml").write_text(CROSSINGS)
    run_sumo_tool("netconvert", "--node-files", str(folder / "x.nod.xml"), "--edge-files", str(folder / "x.edg.xml"),
                  "--connection-files", str(folder / "x.con.xml"), "--sidewalks.guess",
                  "--sidewalks.guess.max-speed", "20", "--walkingareas", "--no-turnarounds",
                  "-o", str(folder / "zebra.net.xml"))
    return folder / "zebra.net.xml"


def test_a_crossing_is_a_link_of_the_junction_walked_both_ways(tmp_path):
    """SUMO's request matrix has each crossing as a link from a walking area onto the crossing lane: the
    ego's straight link yields to both crossings it passes (they have priority), each with its crossing
    lane as its path and the walking area at its far end."""
    import sumolib

    from adrrt_sumo.decision.junction_links import junction_links

    net = sumolib.net.readNet(str(zebra_net(tmp_path)), withInternal=True)
    conn = next(c for c in net.getLane("W_C_1").getOutgoing() if c.getToLane().getID() == "C_E_1")
    turn = SimpleNamespace(tls="", junction="C", from_lane="W_C_1", to_lane="C_E_1", via=(conn.getViaLaneID(),))
    (link,) = junction_links(net, [turn], [192.8], [207.2])
    assert link.state == "m"  # every car link yields to the crossings
    crossings = {f.crossing: f for f in link.foes if f.crossing}
    assert set(crossings) == {":C_c0", ":C_c1"}
    for f in crossings.values():
        assert f.via == ((f.crossing + "_0", 0.0),) and f.far_lane.startswith(":C_w")
        assert 0.0 <= f.foe_in_m < f.foe_out_m <= net.getLane(f.crossing + "_0").getLength() + 1e-6
    # the entry arm's crossing is met first, the exit arm's last
    assert crossings[":C_c1"].ego_in_m < crossings[":C_c0"].ego_in_m


def test_the_ego_waits_at_its_line_for_pedestrians_on_a_zebra_crossing(tmp_path):
    zebra_net(tmp_path)
    (tmp_path / "persons.rou.xml").write_text(PERSONS)
    (tmp_path / "zebra.sumocfg").write_text(CONFIG)
    res = adrrt("run", "--sumocfg", "zebra.sumocfg", "--from", "W_C", "--to", "C_E", "--depart", "6", "--seed", "1",
                "--out", "out", "--baseline", cwd=tmp_path)
    assert res.returncode == 0, res.stdout + res.stderr
    ours = json.loads((tmp_path / "out" / "summary.json").read_text())
    sumo = json.loads((tmp_path / "out" / "baseline-sumo" / "summary.json").read_text())
    assert ours["arrived"] and ours["collisions_sumo"] == 0 and ours["collisions"] == 0
    assert ours["own_min_clearance_m"] > 1.0 and ours["min_clearance_vehicle"].startswith("person:")
    traj = pd.read_csv(tmp_path / "out" / "trajectory.csv")
    # it stands on its own lane before its line (not inside the junction) while they cross ...
    standing = traj[traj["speed_mps"] < 0.1]
    assert len(standing) > 0 and (standing["edge"] == "W_C").all()
    # ... and is not much later than SUMO's driver, who waits for them too
    assert sumo["arrived"] and ours["travel_time_s"] <= 1.10 * sumo["travel_time_s"]


BIKE = """<routes>
  <vType id="bike" vClass="bicycle"/>
  <vehicle id="b0" type="bike" depart="0" departLane="0" departPos="40" departSpeed="max">
    <route edges="W_C C_E"/>
  </vehicle>
</routes>"""


def test_turning_right_across_a_bike_lane_the_ego_lets_the_bicycle_through(tmp_path):
    """netconvert's bike lanes (``--bikelanes.guess``) on the same junction: the ego's right turn W -> S is
    a minor link that yields to the straight link of the bike lane beside it (SUMO's request matrix), and
    a bicycle rides it straight on as the ego arrives. The ego lets it through with room to spare (SUMO's
    driver as the ego: PET 0.99 s, 0.88 m; 41.4 s against ours 43.6 s, seed 1)."""
    (tmp_path / "x.nod.xml").write_text(four_arm_nodes("priority"))
    (tmp_path / "x.edg.xml").write_text(FOUR_ARM_EDGES)
    run_sumo_tool("netconvert", "--node-files", str(tmp_path / "x.nod.xml"), "--edge-files", str(tmp_path / "x.edg.xml"),
                  "--bikelanes.guess", "--bikelanes.guess.max-speed", "20", "--no-turnarounds",
                  "-o", str(tmp_path / "bikes.net.xml"))
    (tmp_path / "bikes.rou.xml").write_text(BIKE)
    (tmp_path / "bikes.sumocfg").write_text(CONFIG.replace("zebra.net.xml", "bikes.net.xml").replace(
        "persons.rou.xml", "bikes.rou.xml"))
    res = adrrt("run", "--sumocfg", "bikes.sumocfg", "--from", "W_C", "--to", "C_S", "--depart", "6", "--seed", "1",
                "--out", "out", cwd=tmp_path)
    assert res.returncode == 0, res.stdout + res.stderr
    s = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert s["arrived"] and s["collisions"] == 0 and s["collisions_sumo"] == 0 and s["turns_made"] == 1
    assert s["ssm_min_pet_s"] is None or s["ssm_min_pet_s"] >= 1.5
    assert s["own_min_clearance_m"] is None or s["own_min_clearance_m"] >= 1.0
    assert s["max_decel_mps2"] <= 3.0
