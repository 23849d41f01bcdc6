"""Reproduce the paper's Table I: RRT* and AD-RRT* on scenarios S1-S6 and the 100-obstacle case.

Usage: ``python analysis/table1.py [--runs 50] [--after-first 2000] [--out analysis/table1]``

Termination rule (the paper gives none): each run stops ``--after-first`` samples after its first
solution, or at ``--max-time`` seconds (default 5), whichever comes first. Run k of a scenario uses seed k
for both planners; the scenario files are ``scenarios/paper/*.json`` (seed 0 layouts, 100 m x 100 m).
Columns: No. of nodes (mean alive tree nodes at the stop), Time taken (mean s), Total path cost (sum over
the runs, m), Average path cost (m), success rate, mean cost / optimum (visibility-graph oracle). Writes
``table1.csv``, ``table1.md``, ``table1_runs.csv`` and ``benchmark.json`` into ``--out``, with the machine
and the command; ``adrrt report OUT --out REPORT`` reports it like a sweep.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import pandas as pd  # noqa: E402

from adrrt_sumo.planner.api import make_planner  # noqa: E402
from adrrt_sumo.planner.collision import PolygonCollisionChecker  # noqa: E402
from adrrt_sumo.planner.oracle import optimal_path  # noqa: E402
from adrrt_sumo.planner.problem import load_problem  # noqa: E402
from adrrt_sumo.planner.result import Termination  # noqa: E402
from analysis.machine import describe  # noqa: E402

SCENARIOS = ["S1", "S2", "S3", "S4", "S5", "S6", "S100"]
# The paper's Table I (Python, Intel i7): nodes, time (s), average cost for base RRT* and AD-RRT*.
PAPER = {
    "S1": (8174, 21.28, 934.01, 6904, 20.70, 791.13), "S2": None, "S3": (9070, 30.05, 784.52, 8534, 31.42, 770.04),
    "S4": (11803, 78.74, 934.01, 8656, 67.18, 863.48), "S5": (15353, 59.50, 888.52, 10461, 47.55, 836.04),
    "S6": (13198, 56.48, 888.39, 11834, 56.27, 830.62), "S100": (16785, 99.72, 954.15, 12567, 88.23, 893.23),
}


def run(runs: int, after_first: int, max_time: float) -> pd.DataFrame:
    rows = []
    term = Termination(time_budget_s=max_time, samples_after_first=after_first)
    for name in SCENARIOS:
        problem = load_problem(ROOT / "scenarios" / "paper" / f"{name}.json")
        checker = PolygonCollisionChecker.for_problem(problem)
        optimum = optimal_path(problem, checker).cost_m
        for planner in ("rrt-star", "ad-rrt-star"):
            for seed in range(runs):
                r = make_planner(planner).solve(problem, checker, term, seed=seed)
                rows.append({"scenario": name, "obstacles": len(problem.obstacles), "planner": planner, "seed": seed,
                             "solved": r.solved, "nodes": r.nodes, "time_s": r.elapsed_s,
                             "time_to_first_s": r.time_to_first_s, "cost_m": r.cost_m, "optimum_m": optimum})
    return pd.DataFrame(rows)


def summarise(df: pd.DataFrame) -> pd.DataFrame:
    out = []
    for (name, planner), g in df.groupby(["scenario", "planner"], sort=False):
        solved = g[g.solved]
        out.append({
            "scenario": name, "obstacles": int(g.obstacles.iloc[0]), "planner": planner,
            "nodes": round(g.nodes.mean(), 1), "time_s": round(g.time_s.mean(), 4),
            "total_cost_m": round(solved.cost_m.sum(), 2), "average_cost_m": round(solved.cost_m.mean(), 3),
            "success_rate": round(len(solved) / len(g), 3),
            "cost_over_optimum": round((solved.cost_m / solved.optimum_m).mean(), 4),
            "median_time_to_first_ms": round(1000 * solved.time_to_first_s.median(), 2),
            "optimum_m": round(g.optimum_m.iloc[0], 3),
        })
    return pd.DataFrame(out)


def markdown(summary: pd.DataFrame, header: str) -> str:
    lines = [header, "",
             "| scenario | N | planner | No. of nodes | Time taken (s) | Total path cost (m) | Average path cost (m) |"
             " success | cost / optimum | median first (ms) | paper nodes | paper time (s) | paper avg cost |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for _, r in summary.iterrows():
        paper = PAPER.get(r.scenario)
        if paper:
            pn, pt, pc = paper[:3] if r.planner == "rrt-star" else paper[3:]
            ptxt = f"{pn} | {pt} | {pc}"
        else:
            ptxt = "- | - | -"
        lines.append(f"| {r.scenario} | {r.obstacles} | {r.planner} | {r.nodes:.0f} | {r.time_s:.4f} | "
                     f"{r.total_cost_m:.2f} | {r.average_cost_m:.3f} | {r.success_rate:.2f} | "
                     f"{r.cost_over_optimum:.4f} | {r.median_time_to_first_ms:.2f} | {ptxt} |")
    lines.append("")
    lines.append("Paper columns: Table I of the seed paper (its map units, Python on an Intel i7; its S2 row is "
                 "missing and its first RRT* average is inconsistent, see shared notes). Costs are not comparable "
                 "across the two (different maps); nodes, times and the RRT* vs AD-RRT* direction are.")
    return "\n".join(lines) + "\n"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=50)
    parser.add_argument("--after-first", type=int, default=2000)
    parser.add_argument("--max-time", type=float, default=5.0)
    parser.add_argument("--out", default=str(ROOT / "analysis" / "table1"))
    args = parser.parse_args()
    cmd = (f"python analysis/table1.py --runs {args.runs} --after-first {args.after_first} "
           f"--max-time {args.max_time}")
    header = (f"# Table I, reproduced\n\nMachine: {describe('numpy', 'numba')}\n\nCommand: `{cmd}`\n\n"
              f"Termination: {args.after_first} samples after the first solution or {args.max_time:g} s. "
              f"Seeds 0..{args.runs - 1} (seed k for run k, both planners). Map 100 m x 100 m, obstacles of "
              f"2-6 m side (2-4 m in S2, S3), robot radius 0.5 m (`scenarios/paper/`).")
    df = run(args.runs, args.after_first, args.max_time)
    summary = summarise(df)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    summary.to_csv(out / "table1.csv", index=False)
    df.to_csv(out / "table1_runs.csv", index=False)
    termination = (f"{args.after_first} samples after the first solution or {args.max_time:g} s; seeds "
                   f"0..{args.runs - 1} (seed k for run k, both planners)")
    (out / "benchmark.json").write_text(json.dumps({  # makes the folder readable by `adrrt report`
        "name": "Table I (scenarios/paper)", "runs_file": "table1_runs.csv", "command": cmd,
        "machine": describe("numpy", "numba"), "termination": termination}, indent=1) + "\n")
    text = markdown(summary, header)
    (out / "table1.md").write_text(text)
    print(text)
    ok = True
    for name in SCENARIOS:
        a = summary[(summary.scenario == name) & (summary.planner == "ad-rrt-star")].iloc[0]
        b = summary[(summary.scenario == name) & (summary.planner == "rrt-star")].iloc[0]
        fewer, cheaper = a.nodes < b.nodes, a.average_cost_m < b.average_cost_m
        ok &= fewer and cheaper
        print(f"{name}: AD-RRT* fewer nodes {fewer}, lower average cost {cheaper}, "
              f"time ratio AD/RRT* {a.time_s / b.time_s:.2f}")
    ratios = []
    for _, r in summary.iterrows():
        paper = PAPER.get(r.scenario)
        if paper:
            ratios.append((paper[1] if r.planner == "rrt-star" else paper[4]) / r.time_s)
    print(f"speed-up over the paper's time, row by row (same scenario, same planner): "
          f"min {min(ratios):.0f}x, median {sorted(ratios)[len(ratios) // 2]:.0f}x")
    print("claims hold in every row" if ok else "claims do NOT hold in every row")


if __name__ == "__main__":
    main()
