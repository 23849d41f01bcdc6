"""The ego among A10KW's own calibrated passenger demand, over several seeds: the trip of
``tests/test_user_scenarios.py::test_a10kw_with_its_own_demand_and_fixed_time_lights`` (256366921#0 ->
256366928#0, departing at 60 s, the game's lights given fixed-time programs), which CI runs at seed 1 only.

Usage: ``python analysis/a10kw_own_demand.py [--seeds 1 2 3 4 5 6] [--out DIR]``

Each seed is one ``adrrt run`` in its own process, plans capped by samples only (``planner.time_budget_s``
raised to 10 s, so load cannot change a run). Prints one row per seed (outcome, collisions by SUMO's check
and by ours, SUMO's SSM conflicts (TTC under 10 s), the minimum TTC and its encounter, travel time) and writes them with the
machine and the command to ``analysis/a10kw_own_demand.md``.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from analysis.machine import describe  # noqa: E402

SCENARIO = """name = "a10kw-demand"
net = "a10kw"
route_files = ["{routes}"]
additional_files = ["fixed.add.xml"]
duration_s = 400.0
[ego]
from = "256366921#0"
to = "256366928#0"
depart_s = 60.0
"""
COLUMNS = ("seed", "outcome", "collisions_sumo", "collisions_own", "ssm_conflicts", "min_ttc_s", "min_ttc_encounter",
           "travel_time_s")


def one(work: Path, seed: int) -> dict:
    out = work / f"seed{seed}"
    subprocess.run([sys.executable, "-m", "adrrt_sumo.cli", "run", str(work / "a10kw_demand.toml"), "--seed",
                    str(seed), "--set", "planner.time_budget_s=10.0", "--out", str(out), "--force"],
                   capture_output=True, text=True, timeout=1800)
    s = json.loads((out / "summary.json").read_text())
    return {"seed": seed, **{k: s.get(k) for k in COLUMNS[1:]}}


def main() -> int:
    from adrrt_sumo.sumo_config import write_fixed_time_lights
    from adrrt_sumo.sumo_home import sumo_home

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3, 4, 5, 6])
    parser.add_argument("--out", default=str(ROOT / "results" / "a10kw_own_demand"))
    parser.add_argument("--report", default=str(ROOT / "analysis" / "a10kw_own_demand.md"))
    args = parser.parse_args()
    game = Path(sumo_home()) / "tools" / "game" / "A10KW"
    work = Path(args.out)
    work.mkdir(parents=True, exist_ok=True)
    write_fixed_time_lights(game / "osm.net.xml", work / "fixed.add.xml", max_phase_s=30.0)
    (work / "a10kw_demand.toml").write_text(SCENARIO.format(routes=(game / "osm.passenger.rou.xml").as_posix()))
    head = [f"# {describe('eclipse-sumo', 'libsumo', 'numba')}",
            f"# python analysis/a10kw_own_demand.py {' '.join(sys.argv[1:])}".rstrip()]
    print("\n".join(head))
    rows = []
    for seed in args.seeds:
        rows.append(one(work, seed))
        print("  ".join(f"{k}={rows[-1][k]}" for k in COLUMNS), flush=True)
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True, cwd=ROOT).stdout.strip()
    table = ["| " + " | ".join(COLUMNS) + " |", "|" + "---|" * len(COLUMNS)]
    table += ["| " + " | ".join("" if r[k] is None else str(r[k]) for k in COLUMNS) + " |" for r in rows]
    crashed = sum(1 for r in rows if r["collisions_sumo"] or r["collisions_own"])
    Path(args.report).write_text("\n".join([
        "# The ego among A10KW's own demand (analysis/a10kw_own_demand.py)", "",
        *(line.lstrip("# ") + "  " for line in head), f"Commit: {commit}", "",
        f"Seeds with a collision by either check: {crashed} of {len(rows)}.", "", *table, ""]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
