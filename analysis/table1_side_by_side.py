"""Table I's times, this checkout against an older revision, measured side by side.

Usage: ``python analysis/table1_side_by_side.py [--old main] [--runs 10] [--after-first 2000]
[--scenarios S1 S3 ...]``

The older revision is exported (``git archive``) into a temporary folder; two worker processes, one
per code base, each load the scenarios once (``scenarios/paper/`` of this checkout) and plan on request.
The driver hands them the same runs in turn (scenario, seed, planner; which code base goes first
alternates run by run), so a change in the shared machine's load hits both alike. Termination as Table I
(``--after-first`` samples after the first solution, or ``--max-time`` s). Prints, per scenario and
code base, each planner's mean time per run and per sample, the ratios AD-RRT* / RRT* that Table I's
claims are about, and new / old per planner. The numbers of nodes and costs are printed too: a change
that must not alter results shows equal ones.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tarfile
import tempfile
from io import BytesIO
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PLANNERS = ["rrt-star", "ad-rrt-star", "ad-rrt-star:paper"]
SCENARIOS = ["S1", "S2", "S3", "S4", "S5", "S6", "S100"]

WORKER = r"""
import json, sys
sys.path.insert(0, sys.argv[1])
from adrrt_sumo.planner.api import make_planner
from adrrt_sumo.planner.collision import PolygonCollisionChecker
from adrrt_sumo.planning_problem import load_problem
from adrrt_sumo.planner.result import Termination
scenarios, planners = {}, {}
for line in sys.stdin:
    name, seed, planner, after_first, max_time, folder = line.split()
    if name not in scenarios:
        p = load_problem(f"{folder}/{name}.json")
        scenarios[name] = (p, PolygonCollisionChecker.for_problem(p))
    if planner not in planners:
        planners[planner] = make_planner(planner)
    problem, checker = scenarios[name]
    r = planners[planner].solve(problem, checker, Termination(time_budget_s=float(max_time),
                                samples_after_first=int(after_first)), seed=int(seed))
    print(json.dumps({"time_s": r.elapsed_s, "samples": r.samples, "nodes": r.nodes, "cost_m": r.cost_m}), flush=True)
"""


def export(rev: str, into: Path) -> Path:
    data = subprocess.run(["git", "-C", str(ROOT), "archive", rev], check=True, capture_output=True).stdout
    with tarfile.open(fileobj=BytesIO(data)) as tar:
        tar.extractall(into, filter="data")
    return into


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--old", default="main", help="the revision to compare with (default main)")
    parser.add_argument("--runs", type=int, default=10)
    parser.add_argument("--after-first", type=int, default=2000)
    parser.add_argument("--max-time", type=float, default=5.0)
    parser.add_argument("--scenarios", nargs="+", default=SCENARIOS)
    args = parser.parse_args()
    folder = ROOT / "scenarios" / "paper"
    with tempfile.TemporaryDirectory() as tmp:
        trees = {"old": export(args.old, Path(tmp)), "new": ROOT}
        workers = {k: subprocess.Popen([sys.executable, "-c", WORKER, str(root)], stdin=subprocess.PIPE,
                                       stdout=subprocess.PIPE, text=True) for k, root in trees.items()}
        sums: dict = {}
        turn = 0
        for name in args.scenarios:
            for seed in range(args.runs):
                for planner in PLANNERS:
                    order = ("old", "new") if turn % 2 == 0 else ("new", "old")
                    turn += 1
                    for code in order:
                        w = workers[code]
                        w.stdin.write(f"{name} {seed} {planner} {args.after_first} {args.max_time} {folder}\n")
                        w.stdin.flush()
                        r = json.loads(w.stdout.readline())
                        acc = sums.setdefault((name, code, planner), [0.0, 0, 0, 0.0])
                        acc[0] += r["time_s"]
                        acc[1] += r["samples"]
                        acc[2] += r["nodes"]
                        acc[3] += r["cost_m"]
        for w in workers.values():
            w.stdin.close()
            w.wait()
    report(sums, args)


def report(sums: dict, args) -> None:
    n = args.runs
    print(f"# python analysis/table1_side_by_side.py --old {args.old} --runs {n} --after-first {args.after_first} "
          f"--max-time {args.max_time:g} --scenarios {' '.join(args.scenarios)}")
    print("| scenario | code | " + " | ".join(f"{p} ms (us/sample)" for p in PLANNERS)
          + " | ours/RRT* time | paper/RRT* time | ours/RRT* per sample | paper/RRT* per sample | nodes | mean cost |")
    print("|---|---|" + "---|" * (len(PLANNERS) + 6))
    for name in args.scenarios:
        for code in ("old", "new"):
            a = {p: sums[(name, code, p)] for p in PLANNERS}
            ms = {p: 1e3 * v[0] / n for p, v in a.items()}
            us = {p: 1e6 * v[0] / v[1] for p, v in a.items()}
            cells = " | ".join(f"{ms[p]:.2f} ({us[p]:.2f})" for p in PLANNERS)
            ratios = (ms["ad-rrt-star"] / ms["rrt-star"], ms["ad-rrt-star:paper"] / ms["rrt-star"],
                      us["ad-rrt-star"] / us["rrt-star"], us["ad-rrt-star:paper"] / us["rrt-star"])
            nodes = " / ".join(f"{a[p][2] / n:.0f}" for p in PLANNERS)
            costs = " / ".join(f"{a[p][3] / n:.3f}" for p in PLANNERS)
            ratio_cells = " | ".join(f"{x:.2f}" for x in ratios)
            print(f"| {name} | {code} | {cells} | {ratio_cells} | {nodes} | {costs} |")
    print()
    for p in PLANNERS:
        speed = [sums[(s, "old", p)][0] / sums[(s, "new", p)][0] for s in args.scenarios]
        print(f"{p}: old / new time per scenario: " + ", ".join(f"{s} {x:.2f}x" for s, x in zip(args.scenarios, speed)))


if __name__ == "__main__":
    main()
