"""Taking over a vehicle of the user's own demand where SUMO put it (real SUMO, the wheel's game scenarios
as shipped): the first pose we write continues from SUMO's, on the lane and at the place along its first
edge where SUMO inserted it (found by analysis/bench_takeovers.py: A10KW's demand departs at "last", far
along the first edge; bs3d's and fkk_in's flows insert side by side on lanes other than the route's)."""

from __future__ import annotations

import json
import math
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from adrrt_sumo.sumo_home import sumo_home
from tests.helpers import adrrt

GAME = Path(sumo_home()) / "tools" / "game"


def ego_fcd(run: Path, ego: str) -> list[tuple[float, float, float, str]]:
    """(time, x, y, lane) of the ego's front in the run's FCD, SUMO's insertion first."""
    out = []
    for step in ET.parse(run / "fcd.xml").getroot().iter("timestep"):
        for v in step.iter("vehicle"):
            if v.get("id") == ego:
                out.append((float(step.get("time")), float(v.get("x")), float(v.get("y")), v.get("lane")))
    return out


@pytest.mark.parametrize("config, ego, end_s", [
    ("bs3d.sumocfg", "2_horizontal.2", 56.0),  # inserted on lane 1 of 61734682#3 beside 2_right.1; route: lane 0
    ("A10KW.sumocfg", "veh103", 106.0),  # departPos="last": 1136 m along its first edge
])
def test_the_first_pose_continues_from_where_sumo_inserted_the_vehicle(tmp_path, config, ego, end_s):
    out = tmp_path / "run"
    res = adrrt("run", "--sumocfg", str(GAME / config), "--ego-id", ego, "--seed", "1",
                "--set", "planner.time_budget_s=10.0", "--set", f"duration_s={end_s}", "--out", str(out))
    assert res.returncode in (0, 1), res.stderr[-2000:]
    summary = json.loads((out / "summary.json").read_text())
    assert summary["collisions_sumo"] == 0 and summary["collisions_own"] == 0, summary["collision_events"]
    track = ego_fcd(out, ego)
    assert len(track) >= 4
    dt = track[1][0] - track[0][0]
    for (t0, x0, y0, lane0), (t1, x1, y1, lane1) in zip(track, track[1:4]):
        # a step's drive at most (before the fix: 192-773 m back along A10KW's edge, a lane sideways on bs3d)
        assert math.dist((x0, y0), (x1, y1)) <= 36.0 * dt + 0.5, (t0, t1)
    first_lanes = {lane for _, _, _, lane in track[:4]}
    assert len(first_lanes) == 1, track[:4]  # it stays on the lane SUMO inserted it on until a plan moves it


def test_a_vehicle_inserted_on_another_lane_that_serves_its_route_keeps_that_lane(tmp_path):
    """A10KW's veh_mw233 (departLane "free") enters lane 1 of a three-lane motorway whose route needs no lane
    change from any lane; the route, planned before SUMO chose the lane, started on lane 0. Before: the ego
    changed lanes at once, braking from 28 to 8 m/s to merge behind the cars in lane 0 and then standing in
    front of a car closing in from behind (TTC 0.29 s). Now its lanes are planned again from lane 1."""
    out = tmp_path / "run"
    res = adrrt("run", "--sumocfg", str(GAME / "A10KW.sumocfg"), "--ego-id", "veh_mw233", "--seed", "1",
                "--set", "planner.time_budget_s=10.0", "--set", "duration_s=176", "--out", str(out))
    assert res.returncode in (0, 1), res.stderr[-2000:]
    summary = json.loads((out / "summary.json").read_text())
    assert summary["collisions_sumo"] == 0 and summary["collisions_own"] == 0, summary["collision_events"]
    assert summary["lane_changes"] == 0
    lanes = [lane for _, _, _, lane in ego_fcd(out, "veh_mw233")]
    assert lanes[0] == "290296351_1" and len(lanes) > 15
    assert {lane for lane in lanes if not lane.startswith(":")} <= {"290296351_1", "240042212_2"}, lanes


def test_in_a_double_left_turn_the_ego_keeps_its_lane_beside_a_sumo_car(tmp_path):
    """fkk_in's gneJ21 (two left-turn lanes side by side, as shipped), flow vehicle 4_left0.16 in the inner
    lane with SUMO's 4_left0.17 turning beside it in the outer one. Before the tracker drove the stretch's
    curvature, it ran 1.4 m wide into the outer lane and touched 4_left0.17 (our check; off its path by up
    to 1.85 m)."""
    out = tmp_path / "run"
    res = adrrt("run", "--sumocfg", str(GAME / "fkk_in.sumocfg"), "--ego-id", "4_left0.16", "--seed", "1",
                "--set", "planner.time_budget_s=10.0", "--set", "duration_s=212", "--out", str(out))
    assert res.returncode in (0, 1), res.stderr[-2000:]
    summary = json.loads((out / "summary.json").read_text())
    assert summary["turns_made"] == 1, summary["reason"]
    assert summary["collisions_sumo"] == 0 and summary["collisions_own"] == 0, summary["collision_events"]
    assert summary["max_tracking_error_m"] < 0.6


def test_a_route_over_a_bridge_across_the_motorway_it_left_meets_no_car_beneath(tmp_path):
    """A10KW's veh39 leaves the A10 (240042212) at a ramp and crosses over it on 308396219 (no junction
    joins them). Before the obstacles were chosen by the route's stretch near the ego, the motorway's cars
    beneath the bridge were its obstacles: our check counted 26 overlaps with them (SUMO none)."""
    out = tmp_path / "run"
    res = adrrt("run", "--sumocfg", str(GAME / "A10KW.sumocfg"), "--ego-id", "veh39", "--seed", "1",
                "--set", "planner.time_budget_s=10.0", "--set", "duration_s=400", "--out", str(out))
    assert res.returncode in (0, 1), res.stderr[-2000:]
    summary = json.loads((out / "summary.json").read_text())
    assert summary["arrived"], summary["reason"]
    assert summary["collisions_sumo"] == 0 and summary["collisions_own"] == 0, summary["collision_events"][:3]
