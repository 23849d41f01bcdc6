"""The loop over TraCI (what ``adrrt run --gui`` uses, here with a headless SUMO) gives the same run as over
libsumo, and ``adrrt replay`` puts a finished run's ego back on the poses it was written, from the run
folder alone."""

from __future__ import annotations

import math
import shutil
import xml.etree.ElementTree as ET
from pathlib import Path

import sumolib

from tests.helpers import adrrt

SCENARIO = str(Path(__file__).resolve().parents[1] / "scenarios" / "grid_dense.toml")
SHORT = ("--set", "duration_s=40.0", "--set", "planner.time_budget_s=10.0", "--fcd-radius", "80")


def positions(fcd) -> dict[tuple[float, str], tuple[float, float]]:
    return {(float(t.time), v.id): (float(v.x), float(v.y))
            for t in sumolib.xml.parse(str(fcd), "timestep") for v in (t.vehicle or [])}


def body(path) -> list[str]:
    """An output's lines after SUMO's header comment (which names the interface and the paths)."""
    text = path.read_text()
    return text[text.index("-->") + 3:].splitlines()


def test_traci_and_libsumo_give_the_same_run(tmp_path):
    runs = {}
    for how in ("libsumo", "traci"):
        out = tmp_path / how
        res = adrrt("run", SCENARIO, "--out", str(out), *SHORT,
                    *(["--traci"] if how == "traci" else []))
        assert res.returncode in (0, 1), res.stdout + res.stderr  # 10 s after its departure: a timeout, not an error
        runs[how] = out
    a, b = runs["libsumo"], runs["traci"]
    assert body(a / "fcd.xml") == body(b / "fcd.xml")
    assert len({vid for _, vid in positions(a / "fcd.xml")}) > 3  # the ego and traffic around it
    assert (a / "trajectory.csv").read_text() == (b / "trajectory.csv").read_text()


def test_replay_puts_the_ego_back_on_its_poses(tmp_path):
    run = tmp_path / "run"
    res = adrrt("run", SCENARIO, "--out", str(run), *SHORT)
    assert res.returncode in (0, 1), res.stdout + res.stderr
    moved = tmp_path / "moved"  # the folder is self-contained: it replays after a move
    shutil.move(str(run), moved)
    rep = adrrt("replay", str(moved), "--headless")
    assert rep.returncode == 0, rep.stdout + rep.stderr
    ran = {t: p for (t, vid), p in positions(moved / "fcd.xml").items() if vid == "ego"}
    again = {t: p for (t, vid), p in positions(moved / "replay" / "fcd.xml").items() if vid == "ego"}
    common = set(ran) & set(again)
    assert len(common) >= 0.95 * len(ran) > 50
    assert max(math.dist(ran[t], again[t]) for t in common) <= 0.011  # FCD rounds to 1 cm
    # the same demand is inserted, and the same trips are written (unfinished ones included, as the run's)
    stats = [ET.parse(d / "statistics.xml").getroot().find("vehicles").attrib for d in (moved, moved / "replay")]
    assert stats[0]["inserted"] == stats[1]["inserted"] and int(stats[0]["inserted"]) > 10
    trips = [{t.get("id") for t in ET.parse(d / "tripinfo.xml").getroot().iter("tripinfo")}
             for d in (moved, moved / "replay")]
    assert trips[0] == trips[1]
    bad = adrrt("replay", str(tmp_path), "--headless")
    assert bad.returncode == 2 and "not a finished run folder" in bad.stderr
