"""analysis/bench_takeovers.py on one trip of the wheel's cross scenario: its row is the runs' own figures
(recomputed here from the run folders' files), the vehicle is one the rule admits, and a second call skips
the trip already in the CSV. Plus the junction-yield rule of analysis/takeover_measures.py on A10KW's real
network, and the reading of SUMO's warnings."""

from __future__ import annotations

import csv
import json
import re
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pandas as pd
import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from analysis.takeover_measures import JunctionFoes, count_yields, read_warnings  # noqa: E402


def _bench(tmp_path: Path) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, str(ROOT / "analysis" / "bench_takeovers.py"), "--seeds", "1",
                           "--per-seed", "1", "--scenarios", "cross", "--out", str(tmp_path / "out"), "--runs",
                           str(tmp_path / "runs")], capture_output=True, text=True, timeout=900)


def test_one_cross_trip_gives_a_real_row_and_is_not_run_twice(tmp_path):
    done = _bench(tmp_path)
    assert done.returncode == 0, done.stderr[-2000:]
    rows = list(csv.DictReader(open(tmp_path / "out" / "takeovers.csv")))
    assert len(rows) == 1
    row = rows[0]
    vid, seed = row["vehicle"], int(row["seed"])
    # the rule: a flow's vehicle departing in cross's window (0-200 s), a car by SUMO's draw at that seed
    assert re.fullmatch(r"\w+\.\d+", vid) and 0.0 <= float(row["depart_s"]) <= 200.0
    for tag, driver in (("ours", "ad-rrt-star"), ("sumo", "sumo")):
        run = tmp_path / "runs" / "cross" / f"{vid}-seed{seed}-{driver}"
        s = json.loads((run / "summary.json").read_text())
        assert s["ego_id"] == vid and s["driver"] == driver and s["seed"] == seed
        assert row[f"{tag}_outcome"] == s["outcome"] and row[f"{tag}_collisions_sumo"] == str(s["collisions_sumo"])
        assert row[f"{tag}_collisions_own"] == str(s["collisions_own"])
        assert row[f"{tag}_travel_time_s"] == str(s["travel_time_s"])
        # the vehicle SUMO inserted is the car the rule chose (its vType as drawn in the run itself)
        types = {el.get("type") for el in ET.parse(run / "fcd.xml").getroot().iter("vehicle") if el.get("id") == vid}
        assert types == {"passenger"} and row[f"{tag}_vtype"] == "passenger"
        # SSM conflicts under 1.5 s, counted here from the file
        ttcs = [c.find("minTTC").get("value") for c in ET.parse(run / "ssm.xml").getroot().iter("conflict")]
        assert row[f"{tag}_ssm_conflicts"] == str(len(ttcs))
        assert row[f"{tag}_ssm_under_1_5"] == str(sum(1 for v in ttcs if v not in ("NA", None) and float(v) < 1.5))
        # the ego's emergency brakings in SUMO's log, from its departure on
        depart = pd.read_csv(run / "trajectory.csv").time_s.iloc[0] - 0.2
        log = (run / "run.log").read_text()
        mine = [float(t) for t in re.findall(rf"Vehicle '{re.escape(vid)}' performs emergency braking.*?time=(\d+\.\d+)",
                                             log) if float(t) >= depart - 1e-6]
        assert int(row[f"{tag}_ego_ebrake"]) + int(row[f"{tag}_ego_ebrake_handback"]) == len(mine)
        assert float(row[f"{tag}_wall_s"]) > 0
    assert row["sumo_outcome"] == "arrived"  # SUMO's driver arrives on cross's uncongested first minutes
    text = (tmp_path / "out" / "takeovers.md").read_text()
    assert "Trips finished: 1 of 1 planned" in text and f"| cross | 1 | {vid} |" in text
    assert "Commit: " in text and "Machine: " in text and "--scenarios cross" in text
    stamp = (tmp_path / "runs" / "cross" / f"{vid}-seed{seed}-sumo" / "summary.json").stat().st_mtime_ns
    again = _bench(tmp_path)
    assert again.returncode == 0 and "1 trips planned, 1 already done" in again.stdout
    assert len(list(csv.DictReader(open(tmp_path / "out" / "takeovers.csv")))) == 1
    assert (tmp_path / "runs" / "cross" / f"{vid}-seed{seed}-sumo" / "summary.json").stat().st_mtime_ns == stamp


@pytest.fixture(scope="module")
def a10kw_foes() -> JunctionFoes:
    import sumo

    return JunctionFoes(Path(sumo.SUMO_HOME) / "tools" / "game" / "A10KW" / "osm.net.xml")


def _priority_pair(foes: JunctionFoes) -> tuple[str, str]:
    """Two via lanes of an unsignalised junction of A10KW, the first's link with priority over the second's."""
    for a, ca in foes.by_via.items():
        node = ca.getFrom().getToNode()
        if node.getType().startswith("traffic_light"):
            continue
        for b, cb in foes.by_via.items():
            if cb.getFrom().getToNode() is node and foes.relation(a, b) == "ego":
                return a, b
    raise AssertionError("A10KW has no unsignalised junction with a priority conflict")


def _fcd(ego_lane: str, foe_lane: str, foe_in_s: float, foe_min_speed: float) -> pd.DataFrame:
    rows = [(t / 2, "ego", 0.0, 0.0, 10.0, ego_lane if t == 20 else "x_0", "passenger") for t in range(0, 30)]
    rows += [(t / 2, "foe", 0.0, 0.0, foe_min_speed if t / 2 == foe_in_s - 2 else 8.0,
              foe_lane if t / 2 == foe_in_s else "y_0", "passenger") for t in range(0, 30)]
    return pd.DataFrame(rows, columns=["time", "id", "x", "y", "speed", "lane", "type"])


def test_a_foe_that_slows_and_enters_after_the_ego_yielded(a10kw_foes):
    ego_lane, foe_lane = _priority_pair(a10kw_foes)
    assert count_yields(_fcd(ego_lane, foe_lane, 13.0, 0.5), "ego", a10kw_foes) == (1, 0)
    assert count_yields(_fcd(ego_lane, foe_lane, 13.0, 6.0), "ego", a10kw_foes) == (0, 0)  # it never slowed
    assert count_yields(_fcd(ego_lane, foe_lane, 8.0, 0.5), "ego", a10kw_foes) == (0, 0)  # it went first
    # the other way round: the car that slowed had the link with priority over the ego's
    assert count_yields(_fcd(foe_lane, ego_lane, 13.0, 0.5), "ego", a10kw_foes) == (1, 1)


def test_sumo_warnings_are_read_with_their_times(tmp_path):
    log = tmp_path / "run.log"
    log.write_text("Warning: Vehicle 'veh103' performs emergency braking on lane ':34160979_0_0' with decel=10.21, "
                   "wished=4.50, severity=1.27, time=157.50.\nWarning: Vehicle 'a.1' performs emergency braking on "
                   "lane '2si_0' with decel=9.00, wished=4.50, severity=1.00, time=104.20.\nsomething else\n")
    assert read_warnings(log) == [("veh103", ":34160979_0_0", 10.21, 157.5), ("a.1", "2si_0", 9.0, 104.2)]


def test_the_report_quotes_the_causes_analysed_by_hand_under_their_trips():
    """``analysis/takeovers/explained.toml`` holds what a trip's row cannot say; the report quotes each
    under its own trip (the shipped results: every explained trip is in them), and nowhere else."""
    from analysis.bench_takeovers import read_rows
    from analysis.takeover_report import explanations, failures, numeric

    out = ROOT / "analysis" / "takeovers"
    known = explanations(out)
    lines = failures(numeric(read_rows(out / "takeovers.csv")), known)
    assert known and sum(1 for line in lines if line.startswith("  - analysed at ")) == len(known)
    for key, entry in known.items():
        scenario, vehicle, seed = key.split()
        i = next(i for i, line in enumerate(lines) if line.startswith(f"- {scenario} {vehicle} seed {seed} "))
        assert lines[i + 1] == f"  - analysed at {entry['at']}: {entry['why']}"
    assert not any("analysed at" in line for line in failures(numeric(read_rows(out / "takeovers.csv"))))
