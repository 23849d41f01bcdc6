"""Many automated vehicles in one real SUMO run (libsumo, in its own process), and how they are chosen."""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET
from pathlib import Path

import pandas as pd
import pytest

from adrrt_sumo.network.catalog import resolve_network
from adrrt_sumo.scenario import AutomatedSpec
from adrrt_sumo.sim.fleet import choose_listed
from adrrt_sumo.sim.traffic import generate_background_traffic
from adrrt_sumo.sumo_config import read_demand
from helpers import adrrt

ROOT = Path(__file__).resolve().parents[1]
SCENARIO = ROOT / "scenarios" / "grid_penetration.toml"


def test_five_automated_vehicles_on_the_grid_arrive_without_collisions(tmp_path):
    out = tmp_path / "run"
    scenario = tmp_path / "five.toml"  # the shipped scenario with a count in place of its share
    scenario.write_text(SCENARIO.read_text().replace("share = 0.2", "count = 5"))
    res = adrrt("run", str(scenario), "--out", str(out))
    assert res.returncode == 0, res.stdout + res.stderr
    s = json.loads((out / "summary.json").read_text())
    assert s["kind"] == "fleet" and s["outcome"] == "arrived", s["reason"]
    assert s["automated"] == 5 and s["automated_arrived"] == 5 and s["not_automated"] == 0
    assert s["collisions"] == s["collisions_sumo"] == s["collisions_own"] == s["traffic_collisions_sumo"] == 0
    assert ET.parse(out / "collisions.xml").getroot().findall("collision") == []
    # the five are the first five of the demand to depart, each driven by our planner within its limits
    demand = read_demand([out / "background.rou.xml"])
    av = pd.read_csv(out / "vehicles.csv")
    first = sorted(demand.vehicles.values(), key=lambda v: (v.depart_s, v.id))[:5]
    assert set(av.vehicle) <= set(demand.vehicles) and len(av) == 5
    assert sorted(v.depart_s for v in first) == sorted(demand.vehicles[v].depart_s for v in av.vehicle)
    assert (av.outcome == "arrived").all() and (av.replans > 10).all() and (av.sumo_arrived == True).all()  # noqa: E712
    assert (av.max_lat_accel_mps2 <= 2.5 + 1e-6).all() and (av.min_turn_radius_m.fillna(float("inf")) >= 5.0 - 0.01).all()  # NaN: straight
    # their poses, as written, move them along (no vehicle stands in for another)
    tr = pd.read_csv(out / "trajectories.csv")
    assert set(tr.vehicle) == set(av.vehicle)
    for vid, g in tr.groupby("vehicle"):
        assert g.route_s_m.iloc[-1] > 0.9 * float(av.loc[av.vehicle == vid, "route_length_m"].iloc[0])
    # SUMO's tripinfo holds every vehicle of the demand, each arrived (none vaporized or unfinished)
    trips = {t.get("id"): t for t in ET.parse(out / "tripinfo.xml").getroot().iter("tripinfo")}
    assert set(trips) == set(demand.vehicles)
    assert all(float(t.get("arrival")) >= 0 and not t.get("vaporized") for t in trips.values())
    assert s["vehicles_departed"] == s["vehicles_arrived"] == len(demand.vehicles)
    assert s["delay_sumo_driven_mean_s"] is not None and s["delay_automated_mean_s"] is not None
    assert "5/5 arrived" in res.stdout and "per automated vehicle per step" in res.stdout


def test_shares_are_exact_and_nested_and_filters_apply(tmp_path):
    bg = generate_background_traffic(resolve_network("grid"), tmp_path, density_veh_per_h_per_km=15.0, end_s=150.0,
                                     seed=3)
    demand = read_demand([bg])
    n = len(demand.vehicles)
    picked = {}
    for share in (0.0, 0.05, 0.2, 0.5, 1.0):
        _, (chosen, eligible) = choose_listed(demand, AutomatedSpec(share=share), seed=3)
        assert len(eligible) == n and len(chosen) == round(share * n)
        picked[share] = chosen
    assert picked[0.0] <= picked[0.05] <= picked[0.2] <= picked[0.5] <= picked[1.0] == set(demand.vehicles)
    assert choose_listed(demand, AutomatedSpec(share=0.5), seed=4)[1][0] != picked[0.5]  # the seed draws them
    assert choose_listed(demand, AutomatedSpec(share=0.5, route_file="other.rou.xml"), seed=3)[1][0] == frozenset()
    assert choose_listed(demand, AutomatedSpec(share=0.5, vclass="truck"), seed=3)[1][0] == frozenset()
    assert choose_listed(demand, AutomatedSpec(count=3), seed=3)[1] is None  # count: the first to depart


@pytest.mark.parametrize("args, match", [
    (["--set", "automated.share=1.5"], "automated: share must lie in [0, 1], got 1.5"),
    (["--set", "automated.count=2"], "give share (0-1) or count, not both"),
    (["--set", "ego.from='A1B1'", "--set", "ego.to='C2C1'"], "not both"),
    (["--set", "automated.route_file='mine.rou.xml'"], "automated.route_file 'mine.rou.xml' is not one of"),
    (["--baseline"], "--baseline is for one ego"),
    (["--set", "automated.vtype='lorry'"], "automated.vtype 'lorry' is not a vType of the demand"),
    (["--set", "automated.vclass='bus'"], "automated.vclass 'bus': our planner drives cars"),
    (["--planner", "rrt"], "unknown planner 'rrt'"),
])
def test_bad_fleet_input_is_one_line_exit_2_and_writes_nothing(tmp_path, args, match):
    out = tmp_path / "run"
    res = adrrt("run", str(SCENARIO), "--out", str(out), *args)
    assert res.returncode == 2, res.stdout + res.stderr
    assert match in res.stderr and "Traceback" not in res.stderr and len(res.stderr.strip().splitlines()) == 1
    assert not out.exists() or not any(out.iterdir())


def test_sumos_driver_on_the_chosen_vehicles_and_their_own_routes_is_the_traffic_without_them(tmp_path):
    """The control group: with ``--planner sumo`` and ``routes = "demand"`` the chosen vehicles are
    measured but SUMO drives them on the routes they have, so every vehicle's trip is the one it makes
    at share 0 (with ``routes = "astar"`` they drive our A* routes, which can differ)."""
    trips = {}
    for share in (0.0, 0.5):
        out = tmp_path / f"share{share}"
        res = adrrt("run", str(SCENARIO), "--planner", "sumo", "--set", f"automated.share={share}",
                    "--set", "automated.routes='demand'", "--set", "traffic.end_s=80.0", "--out", str(out))
        assert res.returncode == 0, res.stdout + res.stderr
        trips[share] = {t.get("id"): (t.get("duration"), t.get("timeLoss"), t.get("routeLength"))
                        for t in ET.parse(out / "tripinfo.xml").getroot().iter("tripinfo")}
    s = json.loads((tmp_path / "share0.5" / "summary.json").read_text())
    assert s["automated"] + s["not_automated"] >= 3 and s["automated"] >= 1 and s["av_replans"] == 0
    assert trips[0.5] == trips[0.0]


@pytest.mark.parametrize("driver", ["rrt-star", "ad-rrt-star:paper"])
def test_every_planner_drives_a_fleet_and_writes_its_outputs(tmp_path, driver):
    """The other planners (and AD-RRT* as the paper wrote it) drive automated vehicles too: the same
    summary, per-vehicle table and trajectories, each naming the planner."""
    out = tmp_path / "run"
    scenario = tmp_path / "two.toml"
    scenario.write_text(SCENARIO.read_text().replace("share = 0.2", "count = 2").replace("end_s = 150.0", "end_s = 40.0"))
    res = adrrt("run", str(scenario), "--planner", driver, "--out", str(out))
    assert res.returncode == 0, res.stdout + res.stderr
    s = json.loads((out / "summary.json").read_text())
    assert s["driver"] == driver and s["outcome"] == "arrived" and s["automated"] == s["automated_arrived"] == 2
    assert s["collisions"] == 0 and s["av_replans"] > 0 and s["av_planning_time_p95_ms"] is not None
    av = pd.read_csv(out / "vehicles.csv")
    assert set(av.driver) == {driver} and (av.replans > 0).all()
    if driver == "ad-rrt-star:paper":
        assert (av.planner_params.str.contains("guide=roads")).all()
    tr = pd.read_csv(out / "trajectories.csv")
    assert set(tr.vehicle) == set(av.vehicle) and tr.x_m.notna().all()
    assert f"[{driver}, count 2, seed 1]: arrived" in res.stdout
