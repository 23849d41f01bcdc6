"""Short real closed-loop runs in SUMO (libsumo, each in its own process as libsumo requires)."""

from __future__ import annotations

import json
import math
import re
import subprocess
import xml.etree.ElementTree as ET
import sys
import textwrap
from pathlib import Path

import pandas as pd
import pytest
from helpers import adrrt

ROOT = Path(__file__).resolve().parents[1]




def run(scenario: Path, out: Path, *extra: str) -> tuple[dict, pd.DataFrame]:
    res = adrrt("run", str(scenario), "--out", str(out), *extra)
    assert res.returncode in (0, 1), res.stderr
    summary = json.loads((out / "summary.json").read_text())
    return summary, pd.read_csv(out / "trajectory.csv")


def test_lane_changes_around_slow_and_stopped_vehicles(tmp_path):
    summary, traj = run(ROOT / "scenarios" / "arterial_overtake.toml", tmp_path)
    assert summary["outcome"] == "arrived", summary["reason"]
    assert summary["collisions_sumo"] == 0 and summary["collisions_own"] == 0
    assert summary["lane_changes"] >= 2
    # path.png marks the lane changes the summary counts, by the same definition, from trajectory.csv
    from adrrt_sumo.report.plots import run_lane_changes

    rows = [{k: (None if isinstance(v, float) and math.isnan(v) else v) for k, v in r.items()}
            for r in traj.to_dict("records")]
    assert len(run_lane_changes(rows)) == summary["lane_changes"]
    # the ego stops at the second crossing's red light: the jerk bound holds on the poses written to SUMO
    assert summary["max_abs_jerk_mps3"] <= 20.0 * 1.02
    assert summary["replans"] > 0 and summary["planning_time_p50_ms"] is not None
    # the stopped car stands in lane 0 of J1_J2 at 160 m: the ego passes it in another lane
    passing = traj[(traj.edge == "J1_J2") & (traj.route_s_m.between(500 + 150, 500 + 170))]
    assert len(passing) > 0 and (passing.lane_index >= 1).all()
    # beside it the ego has no leader (gap_m is blank) but a clearance, box to box, to the stopped car
    beside = traj[(traj.clearance_to == "stopped") & (traj.clearance_m < 1.0)]
    assert len(beside) >= 3 and beside.gap_m.isna().all(), beside
    assert 0.2 < beside.clearance_m.min(), beside.clearance_m.min()
    assert summary["own_min_clearance_m"] <= beside.clearance_m.min() and summary["min_clearance_vehicle"]
    for name in ("summary.json", "trajectory.csv", "fcd.xml", "path.png"):
        assert (tmp_path / name).stat().st_size > 0


def test_left_turn_at_a_signal_after_two_lane_changes(tmp_path):
    summary, traj = run(ROOT / "scenarios" / "arterial_left_turn.toml", tmp_path)
    assert summary["outcome"] == "arrived", summary["reason"]
    assert summary["turns_made"] == 1 and summary["turns_on_route"] == 1
    assert summary["lane_changes"] >= 2
    assert summary["collisions_sumo"] == 0 and summary["collisions_own"] == 0
    assert traj.edge.iloc[-1] == "J1_N1"
    before_turn = traj[traj.edge == "W_J1"]
    assert before_turn.lane_index.iloc[0] == 0 and before_turn.lane_index.iloc[-1] == 2


def test_the_paper_variant_set_in_the_scenario_drives_the_left_turn(tmp_path):
    """``[planner] variant = "paper"`` and a ``[planner.ad_rrt_star]`` key reach the planner of every
    replan (the summary names both), and Algorithm 1 as written drives the trip."""
    summary, traj = run(ROOT / "scenarios" / "arterial_left_turn.toml", tmp_path, "--set", 'planner.variant="paper"',
                        "--set", "planner.ad_rrt_star.stall_samples=32")
    assert summary["driver"] == "ad-rrt-star:paper" and "results" not in str(tmp_path)
    assert summary["planner_params"].split(", ") == [
        "stall_samples=32", "guide=roads", "guide_bias=0.0", "informed=False", "path_bias=0.0", "prune=at_return",
        "radius_doubling=False", "goal_bias_in_region=True"]
    assert summary["outcome"] == "arrived", summary["reason"]
    assert summary["turns_made"] == 1 and summary["collisions_sumo"] == 0 and summary["collisions_own"] == 0
    assert traj.edge.iloc[-1] == "J1_N1"


def test_follower_brakes_for_the_ego(tmp_path):
    scenario = tmp_path / "follow.toml"
    scenario.write_text(textwrap.dedent("""
        name = "follower"
        net = "arterial"
        duration_s = 200.0
        [ego]
        from = "W_J1_0"
        to = "J1_J2"
        depart_s = 1.0
        [[vehicles]]
        id = "block0"
        route = ["W_J1", "J1_J2"]
        depart_lane = 0
        depart_pos_m = 195.0
        stop_lane = 0
        stop_pos_m = 200.0
        stop_duration_s = 25.0
        [[vehicles]]
        id = "block1"
        route = ["W_J1", "J1_J2"]
        depart_lane = 1
        depart_pos_m = 195.0
        stop_lane = 1
        stop_pos_m = 200.0
        stop_duration_s = 25.0
        [[vehicles]]
        id = "follower"
        route = ["W_J1", "J1_J2"]
        depart_s = 4.0
        depart_lane = 0
        depart_pos_m = 0.0
    """))
    out = tmp_path / "out"
    summary, traj = run(scenario, out, "--fcd-radius", "100")
    assert summary["collisions_sumo"] == 0 and summary["collisions_own"] == 0
    assert summary["outcome"] == "arrived", summary["reason"]
    # the ego waited behind the two stopped cars (no safe gap to pass) ...
    assert traj.speed_mps.min() < 0.5
    # ... and the follower, whose only leader was the ego, slowed down behind it and never reached it
    import xml.etree.ElementTree as ET

    follower_speed, gaps = [], []
    for step in ET.parse(out / "fcd.xml").getroot():
        vs = {v.get("id"): v for v in step}
        if "follower" in vs and "ego" in vs and vs["follower"].get("lane") == "W_J1_0":
            follower_speed.append(float(vs["follower"].get("speed")))
            gaps.append(float(vs["ego"].get("x")) - float(vs["follower"].get("x")))
    assert follower_speed and max(follower_speed) > 8.0 and min(follower_speed) < 1.0
    assert min(gaps) > 4.5  # front-bumper distance greater than a car length: no contact


def test_deliberate_overlap_is_reported_by_both_checks(tmp_path):
    res = subprocess.run([sys.executable, str(ROOT / "tests" / "scripts" / "overlap_probe.py"), str(tmp_path)],
                         capture_output=True, text=True, timeout=300)
    assert res.returncode == 0, res.stderr
    seen = json.loads(res.stdout.strip().splitlines()[-1])
    assert any(e["other"] == "parked" for e in seen["sumo"])
    assert [e["other"] for e in seen["own"]] == ["parked"]  # counted once while the overlap lasts
    assert seen["own_steps"] == 5


@pytest.mark.parametrize("step_length_s", [0.1, 0.5])
def test_sumo_logs_no_emergency_braking_of_the_ego_at_its_takeover_or_its_arrival(tmp_path, step_length_s):
    """SUMO infers the ego's speed from each moved pose. Before: the first pose written from the reference
    jumped 2.2 m (SUMO logged an implied 22 m/s and then an emergency braking of 58 m/s2), and handed back
    to SUMO's driver 0.3 m before a dead end at full speed the ego braked at 9 m/s2 to stop at the lane's
    end. Then, at 0.5 s steps (A10KW's), the last pose lay up to a step's drive past the route's end: SUMO
    put the front at the lane's end and derived a speed that much lower (18.4 m/s2 here, 13.5 m/s2 for
    A10KW's veh185). Now the first pose follows on from where SUMO has the ego, every pose carries the
    speed along its lane, and a pose that reaches the route's end is not written: SUMO moves the ego out."""
    res = subprocess.run([sys.executable, str(ROOT / "tests" / "scripts" / "emergency_probe.py"), str(tmp_path),
                          str(step_length_s)], capture_output=True, text=True, timeout=600)
    assert res.returncode == 0, res.stderr[-2000:]
    seen = json.loads(res.stdout.strip().splitlines()[-1])
    assert seen["outcome"] == "arrived" and seen["sumo_arrived"] is True
    assert seen["warnings"] == []


FOKR_EGO = "1695567604691660"  # fokr_bs_demo's car from -3 to 5: a left turn through junction 38's two internal lanes


def _fokr_ego_only(tmp_path: Path) -> Path:
    """fokr_bs_demo with its network, vehicle types and lights, and of its demand only the one car (the
    ego's own warnings come from its poses, not its neighbours), 60 s from 15:00."""
    from adrrt_sumo.sumo_home import sumo_home

    game = Path(sumo_home()) / "tools" / "game" / "fokr_bs_demo"
    (tmp_path / "ego.trips.xml").write_text(
        f'<routes>\n    <trip id="{FOKR_EGO}" depart="54001.116" type="veh_car" from="-3" to="5" departLane="5" '
        'departPos="13.059" departSpeed="7.724" speedFactor="1.000" arrivalPos="max"/>\n</routes>\n')
    cfg = tmp_path / "fokr_ego.sumocfg"
    cfg.write_text(textwrap.dedent(f"""\
        <sumoConfiguration>
            <input>
                <net-file value="{game / 'fokr_bs.net.xml.gz'}"/>
                <route-files value="ego.trips.xml"/>
                <additional-files value="{game / 'vtypes_default.add.xml'},{game / 'signalPlan.add.xml'}"/>
            </input>
            <time><begin value="54000"/><end value="54060"/><step-length value="0.05"/></time>
        </sumoConfiguration>
        """))
    return cfg


@pytest.mark.parametrize("planner", ["ad-rrt-star", "sumo"])
def test_sumo_logs_no_emergency_braking_of_an_ego_turning_through_a_junction(tmp_path, planner):
    """SUMO derives a moved vehicle's speed from its lane position, the lane's nearest point to the front:
    beside an internal lane's centre line that lags the speed driven, stands still at the polyline's
    corners, and was capped at other connections' limits when the pose was mapped onto their lanes.
    Before: 19 warnings of 10-89 m/s2 in junction 38 (and at 0.05 s steps 0.45 m/s less than the speed set
    is already an emergency). Now the pose is hinted onto the route's internal lane, SUMO is told the speed
    along that lane, and the ego keeps to the internal lane's limit. SUMO's own driver logs none either.
    The replay (before: 10 warnings in the same junction) tells SUMO the same speeds."""
    res = adrrt("run", "--sumocfg", str(_fokr_ego_only(tmp_path)), "--ego-id", FOKR_EGO, "--planner", planner,
                "--out", str(tmp_path / "run"))
    assert res.returncode == 0, res.stderr[-2000:]
    assert json.loads((tmp_path / "run" / "summary.json").read_text())["turns_made"] == 1
    assert [ln for ln in res.stderr.splitlines() if "emergency braking" in ln or "implied speed" in ln] == []
    rep = adrrt("replay", str(tmp_path / "run"), "--headless")  # the replay writes the poses as the run did
    assert rep.returncode == 0, rep.stderr[-2000:]
    assert [ln for ln in rep.stderr.splitlines() if "emergency braking" in ln or "implied speed" in ln] == []


def test_ego_moved_off_its_lanes_is_still_present(tmp_path):
    """SUMO leaves an ego moved off its lanes out of its own context subscription (an A10KW run was
    scored "removed" in a junction corner this way); the traffic view must not take it for gone."""
    res = subprocess.run([sys.executable, str(ROOT / "tests" / "scripts" / "off_lane_probe.py"), str(tmp_path)],
                         capture_output=True, text=True, timeout=300)
    assert res.returncode == 0, res.stderr
    steps = json.loads(res.stdout.strip().splitlines()[-1])
    assert [s["lane_pos_m"] > -1e6 for s in steps] == [True, False, False, True]  # off its lanes in steps 2-3
    assert not steps[1]["in_subscription"]  # the case that fooled the view
    assert all(s["ego_present"] for s in steps)
    assert all(s["others"] == ["other"] for s in steps)


def bad(args, culprit, out: Path | None = None):
    res = adrrt(*args)
    assert res.returncode == 2, (args, res.stdout, res.stderr)
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and culprit in lines[0] and "Traceback" not in res.stderr, res.stderr
    if out is not None:
        assert not out.exists()


def test_bad_scenarios_exit_2_and_write_nothing(tmp_path):
    base = (ROOT / "scenarios" / "arterial_left_turn.toml").read_text()
    cases = {
        "unknown_edge": (base.replace('to = "J1_N1"', 'to = "J9_X"'), "'J9_X'"),
        "unreachable": (base.replace('from = "W_J1_0"', 'from = "J1_W"').replace('to = "J1_N1"', 'to = "J2_E"'),
                        "no route"),
        "missing_net": (base.replace('net = "arterial"', 'net = "nowhere.net.xml"'), "nowhere.net.xml"),
        "bad_planner": (base + '\n[planner]\nname = "rrt"\n', "'rrt'"),
        "bad_key": (base.replace("depart_s = 1.0", "depart_time = 1.0"), "depart_time"),
        "malformed": ("name = \n", "not valid TOML"),
        "slow_replan": (base + '\n[planner]\nreplan_hz = 2.0\n', "replan_hz"),
    }
    for name, (text, culprit) in cases.items():
        path = tmp_path / f"{name}.toml"
        path.write_text(text)
        out = tmp_path / f"out_{name}"
        bad(["run", str(path), "--out", str(out)], culprit, out)
    bad(["run", str(tmp_path / "absent.toml")], "absent.toml")
    good = tmp_path / "unreachable.toml"
    bad(["run", str(ROOT / "scenarios" / "arterial_left_turn.toml"), "--planner", "magic",
         "--out", str(tmp_path / "o")], "'magic'", tmp_path / "o")
    del good


def test_sumo_error_is_a_failed_summary_with_outputs(tmp_path):
    scenario = tmp_path / "broken.toml"
    scenario.write_text(textwrap.dedent("""
        name = "broken"
        net = "arterial"
        [ego]
        from = "W_J1"
        to = "J2_E"
        [[vehicles]]
        id = "teleporter"
        route = ["W_J1", "J2_E"]
    """))  # W_J1 and J2_E are not connected: SUMO refuses the scripted route
    out = tmp_path / "out"
    # the CLI refuses this scenario before anything is written ...
    res = adrrt("run", str(scenario), "--out", str(out))
    assert res.returncode == 2 and "does not connect" in res.stderr and not out.exists()
    # ... so skip that check from Python, and let SUMO fail mid-run
    script = textwrap.dedent(f"""
        from pathlib import Path
        from adrrt_sumo.network.catalog import resolve_network
        from adrrt_sumo.network.lane_graph import load_lane_graph
        from adrrt_sumo.route.route import plan_route
        from adrrt_sumo.route.snapping import parse_place
        from adrrt_sumo.scenario import load_scenario
        from adrrt_sumo.sim.closed_loop import PreparedRun, run_scenario
        sc = load_scenario({str(scenario)!r})
        g = load_lane_graph("arterial")
        route = plan_route(g, parse_place("W_J1"), parse_place("J2_E"))
        s = run_scenario(sc, Path({str(out)!r}), prepared=PreparedRun(sc, resolve_network("arterial"), g, route))
        print(s.outcome)
    """)
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    summary = json.loads((out / "summary.json").read_text())
    assert summary["outcome"] == "error" and summary["reason"]
    assert (out / "trajectory.csv").exists()


@pytest.mark.parametrize("driver", ["ad-rrt-star", "sumo"])
def test_driven_limits_are_measured_on_the_written_poses_for_both_drivers(tmp_path, driver):
    """Never zero by default: the summary's lateral acceleration, curvature, acceleration and jerk come
    from the poses (our ego's as written to SUMO, SUMO's driver's as read), and agree with trajectory.csv."""
    from adrrt_sumo.metrics.driven import driven_metrics

    res = adrrt("run", str(ROOT / "scenarios" / "arterial_left_turn.toml"), "--out", str(tmp_path), "--planner", driver)
    summary = json.loads((tmp_path / "summary.json").read_text())
    traj = pd.read_csv(tmp_path / "trajectory.csv")
    assert summary["outcome"] == "arrived", summary["reason"]
    # printed beside the scenario's limits, so that a reader sees at once whether they held
    assert f"lateral accel max {summary['max_lat_accel_mps2']:.2f} m/s2" in res.stdout and "limit 2.5)" in res.stdout
    assert "(limit 5 m)" in res.stdout
    for key in ("max_lat_accel_mps2", "p95_lat_accel_mps2", "max_curvature_per_m", "min_turn_radius_m",
                "max_decel_mps2", "p95_abs_jerk_mps3"):
        assert summary[key] is not None and summary[key] > 0, (key, summary[key])
    again = driven_metrics(traj.time_s, traj.x_m, traj.y_m, traj.heading_rad)  # from the rounded file
    assert again.p95_lat_accel_mps2 == pytest.approx(summary["p95_lat_accel_mps2"], rel=0.05, abs=0.05)
    assert again.min_turn_radius_m == pytest.approx(summary["min_turn_radius_m"], rel=0.05)


@pytest.mark.parametrize("driver", ["ad-rrt-star", "sumo"])
def test_a_light_that_holds_red_for_1000_s_is_said_up_front_and_named_at_the_end(tmp_path, driver):
    """bs3d's one light (from the SUMO wheel's game) holds each phase for 1,000 s. With ``--lights as-is``
    the run says so when it starts, and waiting at that red is not taken for being stuck: it ends at its
    duration, naming the light in its reason (before, it ended "blocked" by the 60 s no-progress limit)."""
    scenario = tmp_path / "light.toml"
    scenario.write_text(textwrap.dedent("""
        name = "bs3d-long-light"
        net = "bs3d"
        duration_s = 90.0
        [ego]
        from = "166445405"
        to = "23204862"
        depart_s = 1.0
        [traffic]
        density_veh_per_h_per_km = 0.0
        end_s = 90.0
    """))
    res = adrrt("run", str(scenario), "--planner", driver, "--lights", "as-is", "--out", str(tmp_path / "out"))
    assert res.returncode == 1, res.stderr
    assert re.search(r"adrrt: warning: traffic light cluster_104171179_28142770_28298581_28298587 on the route "
                     r"holds phases? 2 \(\w+\) for 1000 s", res.stderr), res.stderr
    assert res.stderr.count("cluster_104171179_28142770_28298581_28298587 on the route") == 1  # once per light
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert summary["outcome"] == "timeout", summary["reason"]
    assert re.search(r"waiting \d+ m before traffic light cluster_104171179_28142770_28298581_28298587, red",
                     summary["reason"]), summary["reason"]


def fcd_centre_poses(fcd: Path, vehicle: str, length_m: float):
    """The ego's poses as SUMO has them (FCD: front bumper, degrees clockwise from north), as centres."""
    from adrrt_sumo.sim.ego import sumo_to_centre

    out = []
    for step in ET.parse(fcd).getroot():
        for v in step:
            if v.get("id") == vehicle:
                cx, cy, h = sumo_to_centre(float(v.get("x")), float(v.get("y")), float(v.get("angle")), length_m)
                out.append((float(step.get("time")), cx, cy, h, v.get("lane")))
    return out


def test_left_turn_and_lane_changes_drive_within_the_ego_limits_in_sumo(tmp_path):
    """The poses SUMO received (its FCD) turn no tighter than min_turn_radius_m and keep the lateral
    acceleration under max_lat_accel_mps2 (5 % tolerance), and the plans were driveable as planned;
    inside the junction the trajectory names the internal edge SUMO has the ego on."""
    from adrrt_sumo.metrics.driven import driven_metrics

    # plans capped by samples only, so that a loaded machine cannot change the run
    summary, traj = run(ROOT / "scenarios" / "arterial_left_turn.toml", tmp_path, "--set", "planner.time_budget_s=10")
    assert summary["outcome"] == "arrived" and summary["collisions"] == 0, summary["reason"]
    assert summary["lane_changes"] >= 2 and summary["turns_made"] == 1
    assert summary["max_lat_accel_mps2"] <= 2.5 * 1.05 and summary["min_turn_radius_m"] >= 5.0 * 0.95
    assert summary["replans_too_sharp"] + summary["replans_too_late"] <= 0.05 * summary["replans"]
    poses = fcd_centre_poses(tmp_path / "fcd.xml", "ego", 5.0)
    t, x, y, h = (list(c) for c in zip(*[p[:4] for p in poses]))
    seen = driven_metrics(t, x, y, h)  # FCD rounds positions to 0.01 m: a little noisier than our own
    assert seen.min_turn_radius_m >= 5.0 * 0.95 and seen.max_lat_accel_mps2 <= 2.5 * 1.1, seen
    by_time = {round(p[0], 1): p[4].rsplit("_", 1)[0] for p in poses}
    rows = [(r.edge, by_time.get(round(r.time_s + 0.1, 1))) for r in traj.itertuples()]  # written, then seen
    rows = [(ours, sumo) for ours, sumo in rows if sumo is not None]
    assert sum(ours == sumo for ours, sumo in rows) >= 0.9 * len(rows)
    inside = [ours for ours, sumo in rows if sumo.startswith(":")]
    assert inside and sum(o.startswith(":") for o in inside) >= 0.8 * len(inside)


@pytest.mark.parametrize("trip", ["a10kw_loop", "a10kw_shift"])
def test_real_network_trips_that_tripped_the_loop_arrive(tmp_path, trip):
    """A10KW from the SUMO wheel: a route that passes the same junction twice, and one whose lane shifts
    across the last junction to a lane where a car stands; both arrive, without a collision, within the
    ego's limits."""
    summary, traj = run(ROOT / "analysis" / "maneuvers" / "trips" / f"{trip}.toml", tmp_path,
                        "--set", "planner.time_budget_s=10")  # capped by samples: the same run on a loaded box
    assert summary["outcome"] == "arrived", summary["reason"]
    assert summary["collisions_sumo"] == 0 and summary["collisions_own"] == 0
    assert summary["min_turn_radius_m"] >= 5.0 * 0.95 and summary["max_lat_accel_mps2"] <= 2.5 * 1.05
    assert summary["tight_turns_on_route"] > 0  # A10KW's ramps turn at 1.5-4.5 m: said, not cut
    # progress grew with the ego's positions the whole way: no jump onto the route's later pass
    assert (traj.route_s_m.diff().dropna() > -1.0).all() and math.isclose(traj.route_s_m.max(),
                                                                         summary["route_length_m"], rel_tol=0.02)


def test_a_trip_only_a_u_turn_reaches_is_refused_before_the_run(tmp_path):
    """The arterial's western dead end is left only by its turnaround (radius 1.6 m, the ego turns at 5 m):
    refused up front, naming the junction, exit 2, nothing written."""
    scenario = tmp_path / "uturn.toml"
    scenario.write_text(textwrap.dedent("""
        name = "u-turn-only"
        net = "arterial"
        duration_s = 100.0
        [ego]
        from = "J1_W"
        to = "J2_E"
    """))
    res = adrrt("run", str(scenario), "--out", str(tmp_path / "out"))
    assert res.returncode == 2 and "Traceback" not in res.stderr
    assert "the only routes take a U-turn at junction W" in res.stderr and "tighter than the ego's 5 m" in res.stderr
    assert "which the closed loop does not drive" in res.stderr
    assert not (tmp_path / "out").exists()
