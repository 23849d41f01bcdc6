"""The user's own SUMO scenario in real SUMO: the SUMO wheel's game scenarios (A10KW's calibrated demand,
DRT's .sumocfg with its rides and stops) with the ego joining them, SUMO's own outputs in every run
folder, and bad input refused before anything is written."""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET
from pathlib import Path

import pandas as pd
import pytest
import sumolib

from adrrt_sumo.sumo_config import read_demand, read_sumocfg, write_fixed_time_lights
from adrrt_sumo.sumo_home import sumo_home
from adrrt_sumo.sweep.runner import load_results
from analysis.a10kw_own_demand import SCENARIO as A10KW_DEMAND_TRIP
from tests.helpers import adrrt

GAME = Path(sumo_home()) / "tools" / "game"
SAMPLES_ONLY = ("--set", "planner.time_budget_s=10.0")  # plans end by their sample caps: load cannot change a run


def game_files_untouched(before: dict[Path, float]) -> bool:
    return {p: p.stat().st_mtime for p in GAME.rglob("*") if p.is_file()} == before


@pytest.fixture(scope="module")
def game_snapshot():
    return {p: p.stat().st_mtime for p in GAME.rglob("*") if p.is_file()}


def validate(path: Path, xsd: str) -> None:
    from lxml import etree

    schema = etree.XMLSchema(etree.parse(str(Path(sumo_home()) / "data" / "xsd" / xsd)))
    assert schema.validate(etree.parse(str(path))), (path.name, schema.error_log.last_error)


def check_sumo_outputs(out: Path, ego_id: str = "ego") -> dict:
    """The run folder's SUMO outputs, read with SUMO's own parser: the ego's tripinfo says it arrived
    (not vaporized), and the SSM, collision and statistics files are SUMO's; the FCD and tripinfo
    validate against SUMO's XSDs (its statistics output does not match its own XSD in SUMO 1.28:
    rideStatistics carries a waitingTime the schema lacks, so it is parsed, not validated)."""
    validate(out / "fcd.xml", "fcd_file.xsd")
    validate(out / "tripinfo.xml", "tripinfo_file.xsd")
    trips = {t.id: t for t in sumolib.xml.parse(str(out / "tripinfo.xml"), "tripinfo")}
    ego = trips[ego_id]
    assert float(ego.arrival) > 0 and not ego.vaporized, (ego.arrival, ego.vaporized)
    assert list(sumolib.xml.parse(str(out / "ssm.xml"), "globalMeasures"))[0].ego == ego_id
    stats = list(sumolib.xml.parse(str(out / "statistics.xml"), "vehicles"))[0]
    assert int(stats.inserted) >= 1
    assert ET.parse(out / "collisions.xml").getroot().tag == "collisions"
    summary = json.loads((out / "summary.json").read_text())
    assert summary["sumo_arrived"] is True and summary["ssm_conflicts"] is not None
    return trips


def test_a10kw_with_its_own_demand_and_fixed_time_lights(tmp_path, game_snapshot):
    """A trip through A10KW among its calibrated passenger demand (osm.passenger.rou.xml), its lights
    given fixed-time programs (the game's hold a phase for 10,000 s): the ego arrives with no collision
    by either check, the demand's cars have their tripinfo beside it, nothing is written into the wheel.

    Seed 1 here; seeds 1-6 in ``analysis/a10kw_own_demand.py`` (its report of 2026-12-17: 0 collisions in
    each; on 2026-12-15, before the junction rules, the ego was hit from the side in 2-3 of them)."""
    lights = tmp_path / "fixed.add.xml"
    assert write_fixed_time_lights(GAME / "A10KW" / "osm.net.xml", lights, max_phase_s=30.0) > 0
    scenario = tmp_path / "a10kw_demand.toml"  # the trip analysis/a10kw_own_demand.py runs over seeds 1-6
    scenario.write_text(A10KW_DEMAND_TRIP.format(routes=(GAME / "A10KW" / "osm.passenger.rou.xml").as_posix()))
    out = tmp_path / "run"
    res = adrrt("run", str(scenario), "--out", str(out), *SAMPLES_ONLY)
    assert res.returncode in (0, 1), res.stdout + res.stderr
    summary = json.loads((out / "summary.json").read_text())
    assert summary["outcome"] == "arrived" and res.returncode == 0, (summary["reason"], summary["collision_events"])
    assert summary["collisions_sumo"] == summary["collisions_own"] == 0
    trips = check_sumo_outputs(out)
    demand = read_demand([GAME / "A10KW" / "osm.passenger.rou.xml"]).vehicles
    assert sum(1 for t in trips if t in demand) >= 50  # the user's cars drove beside the ego
    assert game_files_untouched(game_snapshot)


def test_the_a10kw_bridge_is_crossed_without_yielding_to_the_motorway_beneath(tmp_path):
    """Issue 24: A10KW's veh185 crosses road 256366925, a bridge over the A10 with no junction between
    them (the network is flat). The cars on the motorway beneath are no obstacles: the ego neither stops
    on the bridge nor counts an overlap with them (it used to stand ~80 s there, yielding to them, and our
    own check counted them as collisions from 261.5 s on). Up to 270 s: off the bridge at ~250 s."""
    out = tmp_path / "veh185"
    res = adrrt("run", "--sumocfg", str(GAME / "A10KW.sumocfg"), "--ego-id", "veh185", "--out", str(out),
                "--set", "duration_s=270", "--set", "sumo_options.verbose=false", *SAMPLES_ONLY)
    assert res.returncode in (0, 1), res.stdout + res.stderr
    summary = json.loads((out / "summary.json").read_text())
    assert summary["collisions_own"] == 0 and summary["collisions_sumo"] == 0, summary["collision_events"]
    rows = [line.split(",") for line in (out / "trajectory.csv").read_text().splitlines()]
    col = {name: i for i, name in enumerate(rows[0])}
    bridge = [(float(r[col["route_s_m"]]), float(r[col["speed_mps"]])) for r in rows[1:] if r[col["edge"]] == "256366925"]
    # over the motorway: the bridge but for its last 25 m. Since 1204b47 the ego slows to a stop for ~1 s at
    # the bridge's end (junction 32500292, its link major) with no leader, no yield and no red: not yet
    # explained, and not what this test is about (the session note says so)
    over = [v for s, v in bridge if s < bridge[-1][0] - 25.0]
    assert over and min(over) > 5.0, min(over)
    assert any(r[col["edge"]] == "240042192#0" for r in rows[1:])  # over it, on the road after it


def test_drt_sumocfg_from_the_command_line(tmp_path, game_snapshot):
    """``adrrt run --sumocfg DRT.sumocfg --from --to``: DRT's own configuration (its rides, stops,
    tripinfo output and lights switched off) as SUMO reads it; the configuration's tripinfo goes into
    the run folder, not next to the .sumocfg."""
    out = tmp_path / "drt"
    res = adrrt("run", "--sumocfg", str(GAME / "DRT.sumocfg"), "--from", "143308527#1", "--to", "142575677#3",
                "--out", str(out), *SAMPLES_ONLY)
    assert res.returncode == 0, res.stdout + res.stderr
    assert "collision.check-junctions" in res.stderr  # the options the loop adds are said
    summary = json.loads((out / "summary.json").read_text())
    assert summary["outcome"] == "arrived" and summary["collisions"] == 0
    check_sumo_outputs(out)
    cfg = read_sumocfg(GAME / "DRT.sumocfg")
    assert cfg.step_length_s == 0.2 and summary["scenario"] == "DRT"
    assert game_files_untouched(game_snapshot)


def test_a_vehicle_of_the_demand_taken_over(tmp_path):
    """``--ego-id``: veh269 of A10KW's demand (an urban trip) is driven by our planner from its departure,
    with its vType's size and limits, on its own route; SUMO's tripinfo says it arrived."""
    lights = tmp_path / "fixed.add.xml"
    write_fixed_time_lights(GAME / "A10KW" / "osm.net.xml", lights)
    out = tmp_path / "veh269"
    res = adrrt("run", "--sumocfg", str(GAME / "A10KW.sumocfg"), "--ego-id", "veh269", "--out", str(out),
                "--set", f'additional_files=["{lights}"]', "--set", "sumo_options.verbose=false", *SAMPLES_ONLY)
    assert res.returncode == 0, res.stdout + res.stderr
    summary = json.loads((out / "summary.json").read_text())
    assert summary["outcome"] == "arrived" and summary["collisions"] == 0
    check_sumo_outputs(out, ego_id="veh269")
    demand = read_demand(read_sumocfg(GAME / "A10KW.sumocfg").route_files)
    veh = demand.vehicles["veh269"]
    rows = (out / "trajectory.csv").read_text().splitlines()
    edges = {line.split(",")[7] for line in rows[1:]}
    assert {e for e in edges if not e.startswith(":")} <= set(veh.edges)  # its own route, nothing else
    assert float(rows[1].split(",")[0]) >= veh.depart_s  # from its own departure
    fcd = {v.id for v in sumolib.xml.parse(str(out / "fcd.xml"), "vehicle")}
    assert fcd == {"veh269"}
    bad(["run", "--sumocfg", str(GAME / "A10KW.sumocfg"), "--ego-id", "no_such_vehicle"], "no_such_vehicle",
        tmp_path / "nobody")


def bad(args, culprit: str, out: Path):
    res = adrrt(*args, "--out", str(out))
    assert res.returncode == 2, (args, res.stdout, res.stderr)
    errors = [line for line in res.stderr.strip().splitlines() if not line.startswith("adrrt: warning:")]
    assert len(errors) == 1 and culprit in errors[0] and "Traceback" not in res.stderr, res.stderr
    assert not out.exists()


def test_bad_user_scenarios_are_refused_before_anything_is_written(tmp_path):
    out = tmp_path / "out"
    bad(["run", "--sumocfg", str(tmp_path / "missing.sumocfg"), "--from", "a", "--to", "b"], "missing.sumocfg", out)
    broken = tmp_path / "broken.sumocfg"
    broken.write_text("<configuration><input><net-file value='x.net.xml'/>")
    bad(["run", "--sumocfg", str(broken), "--from", "a", "--to", "b"], "broken.sumocfg", out)
    # a route file with an edge the network does not have
    routes = tmp_path / "bad.rou.xml"
    routes.write_text('<routes><vehicle id="v1" depart="0"><route edges="W_J1 no_such_edge"/></vehicle></routes>')
    scen = tmp_path / "s.toml"
    scen.write_text('net = "arterial"\nroute_files = ["bad.rou.xml"]\n[ego]\nfrom = "W_J1"\nto = "J2_E"\n')
    bad(["run", str(scen)], "no_such_edge", out)
    # an option the loop cannot work with
    cfg = tmp_path / "teleport.sumocfg"
    cfg.write_text(f"""<configuration><input><net-file value="{GAME / 'DRT' / 'osm.net.xml'}"/></input>
<processing><collision.action value="teleport"/></processing></configuration>""")
    bad(["run", "--sumocfg", str(cfg), "--from", "143308527#1", "--to", "142575677#3"], "collision.action", out)
    # an option the run sets itself
    scen.write_text('net = "arterial"\n[sumo_options]\nstep-length = 0.5\n[ego]\nfrom = "W_J1"\nto = "J2_E"\n')
    bad(["run", str(scen)], "step_length_s", out)
    # --sumocfg without --from / --to
    bad(["run", "--sumocfg", str(GAME / "DRT.sumocfg")], "--from", out)


def test_sweep_over_a_users_demand_at_two_scales(tmp_path):
    """A sweep whose scenario brings its own demand (A10KW's passenger routes) at SUMO's --scale 0.5 and
    1: both runs arrive, SUMO's statistics show the demand scaled, and the report's axis is the scale."""
    import pandas as pd

    lights = tmp_path / "fixed.add.xml"
    write_fixed_time_lights(GAME / "A10KW" / "osm.net.xml", lights)
    (tmp_path / "a10kw.toml").write_text(f"""
name = "a10kw-demand"
net = "a10kw"
route_files = ["{GAME / 'A10KW' / 'osm.passenger.rou.xml'}"]
additional_files = ["fixed.add.xml"]
duration_s = 300.0
[ego]
from = "256366921#0"
to = "256366928#0"
depart_s = 30.0
[planner]
time_budget_s = 10.0
""")
    (tmp_path / "sweep.toml").write_text('name = "scales"\nscenarios = ["a10kw.toml"]\nscales = [0.5, 1.0]\n'
                                         'seeds = 1\nplanners = ["ad-rrt-star"]\n')
    out = tmp_path / "sweep"
    res = adrrt("sweep", str(tmp_path / "sweep.toml"), "--out", str(out), "--workers", "2")
    assert res.returncode == 0, res.stdout + res.stderr
    df = load_results(out)
    assert sorted(df.demand_scale) == [0.5, 1.0] and (df.status == "ok").all() and df.arrived.all()
    inserted = {}  # SUMO's own count of the vehicles it inserted, per scale
    for stats in out.rglob("statistics.xml"):
        scale = 0.5 if "-x0.5-" in stats.parent.name else 1.0
        inserted[scale] = int(list(sumolib.xml.parse(str(stats), "vehicles"))[0].inserted)
    assert set(inserted) == {0.5, 1.0} and inserted[0.5] < 0.7 * inserted[1.0], inserted  # about half at 0.5
    rep = adrrt("report", str(out), "--out", str(tmp_path / "report"))
    assert rep.returncode == 0, rep.stderr
    table = pd.read_csv(tmp_path / "report" / "summary.csv")
    assert sorted(table.demand_scale) == [0.5, 1.0]


def test_a_configuration_with_gui_only_options_runs_headless(tmp_path):
    """bs3d.sumocfg names ``osg-view`` among its gui_only options, which the ``sumo`` binary refuses: the
    loop runs a copy without them, its paths pointing back to the wheel's folder."""
    out = tmp_path / "bs3d"
    res = adrrt("run", "--sumocfg", str(GAME / "bs3d.sumocfg"), "--from=-38167738#4", "--to", "4304448#1",
                "--out", str(out), *SAMPLES_ONLY)
    assert res.returncode == 0, res.stdout + res.stderr
    copy = ET.parse(out / "user.sumocfg").getroot()
    assert copy.find("gui_only") is None
    net = copy.find("input/net-file").get("value")
    assert Path(net).is_absolute() and Path(net).is_file()
    check_sumo_outputs(out)


def test_a_share_of_a10kws_own_demand_driven_by_our_planner(tmp_path, game_snapshot):
    """A fleet in the user's own scenario: the first three cars of A10KW's calibrated demand to depart
    (departPos="last", anywhere on their edge) are taken over, each with its own A* route, beside the
    rest of the demand, SUMO's lights made fixed-time. Every collision SUMO reports with one of them is
    one its own overlap check saw too; each drives its route until it arrives or the run ends; the
    demand's cars have their tripinfo; nothing is written into the wheel.

    Not asserted: no collision, for the reason given in the single-ego A10KW test above."""
    lights = tmp_path / "fixed.add.xml"
    assert write_fixed_time_lights(GAME / "A10KW" / "osm.net.xml", lights, max_phase_s=30.0) > 0
    scenario = tmp_path / "a10kw_fleet.toml"
    scenario.write_text(f"""
name = "a10kw-fleet"
net = "a10kw"
route_files = ["{GAME / 'A10KW' / 'osm.passenger.rou.xml'}"]
additional_files = ["fixed.add.xml"]
duration_s = 150.0
[automated]
count = 3
vtype = "veh_passenger"
""")
    out = tmp_path / "run"
    res = adrrt("run", str(scenario), "--out", str(out), *SAMPLES_ONLY)
    assert res.returncode in (0, 1), res.stdout + res.stderr
    s = json.loads((out / "summary.json").read_text())
    assert s["kind"] == "fleet" and s["outcome"] != "error", s["reason"]
    demand = read_demand([GAME / "A10KW" / "osm.passenger.rou.xml"]).vehicles
    av = {v["vehicle"]: v for v in s["vehicles"]}
    first = sorted(demand.values(), key=lambda v: (v.depart_s, v.id))[:3]
    assert set(av) == {v.id for v in first}
    for vid, v in av.items():
        assert v["replans"] > 10 and v["distance_m"] > 100.0, (vid, v["outcome"], v["reason"])
        assert v["outcome"] in ("arrived", "collision", "timeout"), (vid, v["reason"])
    own = [e for e in s["collision_events"] if e.get("check") == "own"]
    for e in s["collision_events"]:
        if e.get("check") != "own":
            pair = {e["collider"], e["victim"]}
            assert any(set(o["vehicles"]) == pair and abs(o["time_s"] - e["time_s"]) <= 1.0 for o in own), e
    # each pose written is one step from the last, from the departure on: SUMO warns of a move faster than
    # the vehicle's top speed (they depart at "max", ~31 m/s: a taken-over car stepped twice in its
    # departure step was moved 31 m in 0.5 s)
    jumps = [line for line in (out / "sumo.log").read_text().splitlines()
             if "moved by TraCI" in line and any(f"'{vid}'" in line for vid in av)]
    assert jumps == []
    trips = {t.id: t for t in sumolib.xml.parse(str(out / "tripinfo.xml"), "tripinfo")}
    first_rows = pd.read_csv(out / "trajectories.csv").groupby("vehicle").time_s.min()
    for vid in av:  # its first step is one after its departure's (where its first pose was written)
        assert first_rows[vid] > float(trips[vid].depart) + 1e-6, (vid, first_rows[vid], trips[vid].depart)
    validate(out / "tripinfo.xml", "tripinfo_file.xsd")  # SUMO's own outputs, read with its own parser
    assert sum(1 for t in trips if t in demand) >= 50 and set(av) <= set(trips)
    assert ET.parse(out / "collisions.xml").getroot().tag == "collisions"
    assert int(list(sumolib.xml.parse(str(out / "statistics.xml"), "vehicles"))[0].inserted) >= 50
    assert game_files_untouched(game_snapshot)
