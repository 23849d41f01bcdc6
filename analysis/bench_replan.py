"""When to replan: the clock (``[planner] replan = "clock"``, 5 Hz or when blocked) against replanning when
something changed (``replan = "on-change"``, ``decision.replan.OnChange``), side by side on every shipped
scenario, seeds 1-5, for both of our planners.

Usage::

    python analysis/bench_replan.py [--seeds 5] [--workers 2] [--scenarios ...] [--clock-from-reference]

Plans are capped by samples only (``planner.time_budget_s`` raised to 10 s, as in ``loop_regression.py``), so
a loaded machine changes no run's outcome. ``--clock-from-reference`` takes the clock's rows from the loop
regression's recorded reference (the same runs, ``analysis/loop_regression/reference.json``) instead of running
them again; the planning-time columns are then only the on-change runs'.

The question (issue 26): are safety and travel time as good with fewer replans? Per scenario and planner:
arrivals, collisions (SUMO's and our own check), travel time (on-change / clock, per run and the worst), the
smallest TTC and the replans. Writes ``analysis/replan/bench_replan.{json,md}``.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from adrrt_sumo.sweep.launch import launch_run  # noqa: E402
from analysis.loop_regression import REFERENCE, SCENARIOS  # noqa: E402
from analysis.machine import describe  # noqa: E402

DRIVERS = ["ad-rrt-star", "rrt-star"]
RULES = ["clock", "on-change"]
FIELDS = ["outcome", "travel_time_s", "collisions_sumo", "collisions_own", "min_ttc_s", "replans", "lane_changes",
          "wall_planning_s", "ego_wall_time_s", "max_abs_jerk_mps3"]


def one(scenario: str, driver: str, seed: int, rule: str, out: Path) -> dict:
    run_dir = out / f"{scenario}-{driver}-seed{seed}-{rule}"
    (run_dir / "summary.json").unlink(missing_ok=True)
    launch_run([str(ROOT / "scenarios" / f"{scenario}.toml"), "--planner", driver, "--seed", str(seed),
                "--set", "planner.time_budget_s=10.0", "--set", f'planner.replan="{rule}"', "--out", str(run_dir),
                "--force"], run_dir, timeout_s=1800.0)
    try:
        summary = json.loads((run_dir / "summary.json").read_text())
    except (OSError, json.JSONDecodeError) as exc:
        summary = {"outcome": "error", "reason": f"no summary: {exc}"}
    return {k: summary.get(k) for k in FIELDS}


def _ratio(a, b):
    return None if a in (None, 0) or b is None else b / a


def table(rows: dict) -> list[str]:
    lines = ["| scenario | planner | runs | arrived clock / on-change | collisions SUMO+own clock / on-change | "
             "travel time on-change / clock: median, worst | min TTC s clock / on-change | replans clock / on-change |",
             "|---|---|---|---|---|---|---|---|"]
    for sc_driver in sorted({"/".join(k.split("/")[:2]) for k in rows}):
        runs = [(rows[k]["clock"], rows[k]["on-change"]) for k in sorted(rows) if k.startswith(sc_driver + "/")]
        arrived = [sum(r[i]["outcome"] == "arrived" for r in runs) for i in (0, 1)]
        coll = [sum((r[i]["collisions_sumo"] or 0) + (r[i]["collisions_own"] or 0) for r in runs) for i in (0, 1)]
        ratios = [x for c, o in runs if (x := _ratio(c["travel_time_s"], o["travel_time_s"])) is not None]
        ttc = [min((r[i]["min_ttc_s"] for r in runs if r[i]["min_ttc_s"] is not None), default=None) for i in (0, 1)]
        replans = [sum(r[i]["replans"] or 0 for r in runs) for i in (0, 1)]
        med = f"{statistics.median(ratios):.3f}, {max(ratios):.3f}" if ratios else "-"
        sc, driver = sc_driver.split("/")
        lines.append(f"| {sc} | {driver} | {len(runs)} | {arrived[0]} / {arrived[1]} | {coll[0]} / {coll[1]} | {med} | "
                     f"{ttc[0]} / {ttc[1]} | {replans[0]} / {replans[1]} ({replans[1] / max(replans[0], 1):.2f}) |")
    return lines


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=5)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--scenarios", nargs="+", default=SCENARIOS)
    parser.add_argument("--clock-from-reference", action="store_true")
    parser.add_argument("--out", default=str(ROOT / "results" / "bench_replan"))
    parser.add_argument("--report", default=str(ROOT / "analysis" / "replan"))
    args = parser.parse_args()
    out, report = Path(args.out), Path(args.report)
    out.mkdir(parents=True, exist_ok=True)
    header = [f"# {describe('eclipse-sumo', 'libsumo', 'numba')}",
              f"# python analysis/bench_replan.py {' '.join(sys.argv[1:])}"]
    print("\n".join(header))
    rules = ["on-change"] if args.clock_from_reference else RULES
    jobs = [(sc, d, seed, rule) for sc in args.scenarios for d in DRIVERS for seed in range(1, args.seeds + 1)
            for rule in rules]
    with ThreadPoolExecutor(args.workers) as pool:
        results = list(pool.map(lambda j: one(*j, out), jobs))
    rows: dict[str, dict] = {}
    for (sc, d, seed, rule), r in zip(jobs, results):
        rows.setdefault(f"{sc}/{d}/{seed}", {})[rule] = r
    if args.clock_from_reference:
        reference = json.loads(REFERENCE.read_text())
        for key, r in rows.items():
            r["clock"] = {k: reference[key].get(k) for k in FIELDS}
    lines = header + [""] + table(rows)
    report.mkdir(parents=True, exist_ok=True)
    (report / "bench_replan.json").write_text(json.dumps(rows, indent=1, sort_keys=True) + "\n")
    (report / "bench_replan.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines[2:]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
