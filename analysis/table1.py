"""Reproduce the paper's Table I: base RRT* and AD-RRT* in both variants (``ad-rrt-star``: ours, with
our additions; ``ad-rrt-star:paper``: Algorithm 1 as written) on scenarios S1-S6 and the 100-obstacle case.

Usage: ``python analysis/table1.py [--runs 50] [--after-first 2000] [--budget-seeds 10] [--out analysis/table1]``

Termination rule (the paper gives none): each run stops ``--after-first`` samples after its first
solution, or at ``--max-time`` seconds (default 5), whichever comes first. Run k of a scenario uses seed k
for every planner, the planners alternating run by run; the scenario files are ``scenarios/paper/*.json``
(seed 0 layouts, 100 m x 100 m). Columns: No. of nodes (mean alive tree nodes at the stop, and all nodes
grown), Time taken (mean s), Total path cost (sum over the runs, m), Average path cost (m), success rate,
mean cost / optimum (visibility-graph oracle). Then the paper's claims, row by row and variant by variant
(fewer nodes, lower average cost, less time), the speed-up over the paper's times per run and per node, and
at fixed budgets (``--budgets``, read from one run of the longest per seed on the first
``--budget-seeds`` seeds) which planner is cheaper. Writes ``table1.csv``, ``table1.md``,
``table1_runs.csv``, ``budgets.csv`` and ``benchmark.json`` into ``--out``, with the machine and the
command; ``adrrt report OUT --out REPORT`` reports it like a sweep.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from adrrt_sumo.planner.ad_rrt_star import ADRRTStar  # noqa: E402
from adrrt_sumo.planner.api import make_planner  # noqa: E402
from adrrt_sumo.planner.collision import PolygonCollisionChecker  # noqa: E402
from adrrt_sumo.planner.oracle import optimal_path  # noqa: E402
from adrrt_sumo.planning_problem import load_problem  # noqa: E402
from adrrt_sumo.planner.result import Termination  # noqa: E402
from analysis.machine import describe  # noqa: E402

SCENARIOS = ["S1", "S2", "S3", "S4", "S5", "S6", "S100"]
PLANNERS = ["rrt-star", "ad-rrt-star", "ad-rrt-star:paper"]
VARIANT_OF = {"ad-rrt-star": "ours", "ad-rrt-star:paper": "paper"}
# The paper's Table I (Python, Intel i7): nodes, time (s), average cost for base RRT* and AD-RRT*.
PAPER = {
    "S1": (8174, 21.28, 934.01, 6904, 20.70, 791.13), "S2": None, "S3": (9070, 30.05, 784.52, 8534, 31.42, 770.04),
    "S4": (11803, 78.74, 934.01, 8656, 67.18, 863.48), "S5": (15353, 59.50, 888.52, 10461, 47.55, 836.04),
    "S6": (13198, 56.48, 888.39, 11834, 56.27, 830.62), "S100": (16785, 99.72, 954.15, 12567, 88.23, 893.23),
}
PAPER_ROWS = [n for n in SCENARIOS if PAPER[n]]
GUIDE_NOTE = {True: "searched in the first run of a scenario and reused by its later runs (the same path)",
              False: "searched in every run"}


def _problems():
    for name in SCENARIOS:
        problem = load_problem(ROOT / "scenarios" / "paper" / f"{name}.json")
        checker = PolygonCollisionChecker.for_problem(problem)
        yield name, problem, checker, optimal_path(problem, checker).cost_m


def make_planners(reuse_guide: bool = True) -> dict:
    """The three planners; ``reuse_guide=False``: AD-RRT* searches its grid guide in every run, not once per
    scenario (``ADRRTStar(reuse_guide=...)``; the results are the same)."""
    planners = {p: make_planner(p) for p in PLANNERS}
    if not reuse_guide:
        planners = {p: ADRRTStar(a.core, a.params, reuse_guide=False) if isinstance(a, ADRRTStar) else a
                    for p, a in planners.items()}
    return planners


def run(runs: int, after_first: int, max_time: float, reuse_guide: bool = True) -> pd.DataFrame:
    rows = []
    term = Termination(time_budget_s=max_time, samples_after_first=after_first)
    planners = make_planners(reuse_guide)
    for name, problem, checker, optimum in _problems():
        for seed in range(runs):
            for planner, algo in planners.items():
                r = algo.solve(problem, checker, term, seed=seed)
                rows.append({"scenario": name, "obstacles": len(problem.obstacles), "planner": planner, "seed": seed,
                             "solved": r.solved, "nodes": r.nodes, "nodes_grown": r.nodes_grown,
                             "samples": r.samples, "time_s": r.elapsed_s, "time_to_first_s": r.time_to_first_s,
                             "samples_to_first": r.samples_to_first, "cost_m": r.cost_m,
                             "optimum_m": optimum, "widenings": r.ad_rrt_star.widenings if r.ad_rrt_star else 0})
    return pd.DataFrame(rows)


def run_budgets(seeds: int, budgets: list[float], reuse_guide: bool = True) -> pd.DataFrame:
    """Cost at each budget, read from one run of the longest budget per planner and seed."""
    rows = []
    term = Termination(time_budget_s=max(budgets))
    planners = make_planners(reuse_guide)
    for name, problem, checker, optimum in _problems():
        for seed in range(seeds):
            for planner, algo in planners.items():
                r = algo.solve(problem, checker, term, seed=seed)
                for b in budgets:
                    rows.append({"scenario": name, "planner": planner, "seed": seed, "budget_s": b,
                                 "cost_over_optimum": r.cost_at(b) / optimum})
    return pd.DataFrame(rows)


def summarise(df: pd.DataFrame) -> pd.DataFrame:
    out = []
    for (name, planner), g in df.groupby(["scenario", "planner"], sort=False):
        solved = g[g.solved]
        out.append({
            "scenario": name, "obstacles": int(g.obstacles.iloc[0]), "planner": planner,
            "nodes": round(g.nodes.mean(), 1), "nodes_grown": round(g.nodes_grown.mean(), 1),
            "time_s": round(g.time_s.mean(), 5), "us_per_sample": round(1e6 * g.time_s.sum() / g.samples.sum(), 3),
            "total_cost_m": round(solved.cost_m.sum(), 2), "average_cost_m": round(solved.cost_m.mean(), 3),
            "success_rate": round(len(solved) / len(g), 3),
            "cost_over_optimum": round((solved.cost_m / solved.optimum_m).mean(), 4),
            "median_time_to_first_ms": round(1000 * solved.time_to_first_s.median(), 2),
            "median_samples_to_first": float(solved.samples_to_first.median()),
            "widened_share": round((g.widenings > 0).mean(), 3),
            "optimum_m": round(g.optimum_m.iloc[0], 3),
        })
    return pd.DataFrame(out)


def markdown(summary: pd.DataFrame, header: str) -> str:
    lines = [header, "",
             "| scenario | N | planner | No. of nodes (alive / grown) | Time taken (s) | us / sample | "
             "Total path cost (m) | Average path cost (m) | success | cost / optimum | median first (ms) | "
             "angle widened | paper nodes | paper time (s) | paper avg cost |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for _, r in summary.iterrows():
        paper = PAPER.get(r.scenario)
        if paper:
            pn, pt, pc = paper[:3] if r.planner == "rrt-star" else paper[3:]
            ptxt = f"{pn} | {pt} | {pc}"
        else:
            ptxt = "- | - | -"
        widened = "-" if r.planner == "rrt-star" else f"{r.widened_share:.2f}"
        lines.append(f"| {r.scenario} | {r.obstacles} | {r.planner} | {r.nodes:.0f} / {r.nodes_grown:.0f} | "
                     f"{r.time_s:.4f} | {r.us_per_sample:.2f} | {r.total_cost_m:.2f} | {r.average_cost_m:.3f} | "
                     f"{r.success_rate:.2f} | {r.cost_over_optimum:.4f} | {r.median_time_to_first_ms:.2f} | "
                     f"{widened} | {ptxt} |")
    lines.append("")
    lines.append("Paper columns: Table I of the seed paper (its map units, Python on an Intel i7; its S2 row is "
                 "missing and its first RRT* average is inconsistent, see shared notes). Costs are not comparable "
                 "across the two (different maps); nodes, times and the RRT* vs AD-RRT* direction are. "
                 "\"angle widened\": the share of runs in which AD-RRT*'s angle grew at least once.")
    return "\n".join(lines) + "\n"


def claims(summary: pd.DataFrame) -> list[str]:
    """The paper's claims, row by row (its six rows) and variant by variant, in words and figures."""
    out = ["## The paper's claims, variant by variant", "",
           "Over the paper's six rows (S1, S3, S4, S5, S6, S100; S2 is ours) under the termination rule above. "
           "The paper: AD-RRT* has fewer nodes and a lower average cost in every row, and takes less time in five "
           "of six.", ""]
    base = summary[summary.planner == "rrt-star"].set_index("scenario")
    for planner, variant in VARIANT_OF.items():
        a = summary[summary.planner == planner].set_index("scenario")
        rows = {"fewer nodes (alive at the stop)": [n for n in PAPER_ROWS if a.nodes[n] < base.nodes[n]],
                "fewer nodes grown": [n for n in PAPER_ROWS if a.nodes_grown[n] < base.nodes_grown[n]],
                "lower average cost": [n for n in PAPER_ROWS if a.average_cost_m[n] < base.average_cost_m[n]],
                "less time": [n for n in PAPER_ROWS if a.time_s[n] < base.time_s[n]],
                "less time per sample": [n for n in PAPER_ROWS if a.us_per_sample[n] < base.us_per_sample[n]]}
        out.append(f"**{variant}** (`{planner}`):")
        out.append("")
        for what, hold in rows.items():
            target = 5 if what == "less time" else 6
            verdict = "holds" if len(hold) >= target else "does not hold"
            if what in ("fewer nodes grown", "less time per sample"):
                verdict = "(not a paper claim)"
            ratios = ", ".join(f"{n} {getattr(a, _col(what))[n] / getattr(base, _col(what))[n]:.2f}x"
                               for n in PAPER_ROWS)
            out.append(f"- {what}: {len(hold)} of 6 rows {verdict} (AD-RRT* / RRT*: {ratios})")
        out.append("")
    return out


def _col(what: str) -> str:
    return {"fewer nodes (alive at the stop)": "nodes", "fewer nodes grown": "nodes_grown",
            "lower average cost": "average_cost_m", "less time": "time_s", "less time per sample": "us_per_sample"}[what]


def speedups(summary: pd.DataFrame) -> list[str]:
    """Our times against the paper's, per run and per node (same scenario, same planner)."""
    out = ["## Speed against the paper's implementation", "",
           "Same scenario, same planner (the paper's AD-RRT* against each of our variants); per node divides each "
           "time by that row's No. of nodes (ours: alive at the stop, then all grown).", "",
           "| scenario | planner | per run | per node (alive) | per node (grown) |", "|---|---|---|---|---|"]
    per_run, per_node, per_grown, larger = [], [], [], []
    for _, r in summary.iterrows():
        paper = PAPER.get(r.scenario)
        if not paper:
            continue
        pn, pt = (paper[0], paper[1]) if r.planner == "rrt-star" else (paper[3], paper[4])
        run_x = pt / r.time_s
        node_x = (pt / pn) / (r.time_s / r.nodes)
        grown_x = (pt / pn) / (r.time_s / r.nodes_grown)
        per_run.append(run_x)
        per_node.append(node_x)
        per_grown.append(grown_x)
        larger.append(pn / r.nodes_grown)
        out.append(f"| {r.scenario} | {r.planner} | {run_x:,.0f}x | {node_x:,.0f}x | {grown_x:,.0f}x |")
    def span(xs):
        return f"{min(xs):,.0f}x to {max(xs):,.0f}x (median {np.median(xs):,.0f}x), below 1000x in " \
               f"{sum(x < 1000 for x in xs)} of {len(xs)} rows"

    out += ["", f"Per run: {span(per_run)}. Per node alive at the stop: {span(per_node)}. Per node grown: "
                f"{span(per_grown)}. The paper's trees hold {min(larger):.1f}x to {max(larger):.1f}x as many nodes "
                f"as ours grow under our termination rule, so the per-run figure overstates the speed-up of the "
                f"implementation; per node grown is the fairer figure (per node alive is lower for the variants "
                f"that prune, whose trees at the stop keep only the nodes that can still shorten the path).", ""]
    return out


def where_time_goes(runs: int, after_first: int, max_time: float, reuse_guide: bool = True) -> list[str]:
    """Per sample: time in the compiled batch loop (drawing, the RRT* core, the region's updates, the
    improvements' work: ``planner.fused.FusedLoop.call``) and in Python around it (a run's set-up and
    read-out), by timing the loop's calls in the same runs; the guide's time per run apart."""
    import time

    import adrrt_sumo.planner.guide as ad  # the grid search behind the guide, reused or not
    from adrrt_sumo.planner.fused import FusedLoop as base  # the compiled loop's caller

    spent = {"core": 0.0, "guide": 0.0}

    def timed(fn, key):
        def wrapper(*a, **k):
            t = time.perf_counter()
            try:
                return fn(*a, **k)
            finally:
                spent[key] += time.perf_counter() - t
        return wrapper

    core, guide = base.call, ad.grid_guide
    base.call, ad.grid_guide = timed(core, "core"), timed(guide, "guide")
    try:
        term = Termination(time_budget_s=max_time, samples_after_first=after_first)
        planners = make_planners(reuse_guide)
        rows = []
        for name, problem, checker, _ in _problems():
            acc = {p: [0.0, 0.0, 0.0, 0] for p in PLANNERS}
            for seed in range(runs):
                for planner, algo in planners.items():
                    spent.update(core=0.0, guide=0.0)
                    r = algo.solve(problem, checker, term, seed=seed)
                    a = acc[planner]
                    a[0] += spent["core"]
                    a[1] += r.elapsed_s - spent["core"] - spent["guide"]
                    a[2] += spent["guide"]
                    a[3] += r.samples
            rows.append((name, acc))
    finally:
        base.call, ad.grid_guide = core, guide
    out = ["## Where the time goes", "",
           f"Microseconds per sample in the compiled batch loop (drawing, the RRT* core, the region's updates, "
           f"pruning and the best path) and in Python around it (a run's set-up and read-out), and the grid "
           f"guide's milliseconds per run ({GUIDE_NOTE[reuse_guide]}), over seeds 0..{runs - 1} under the rule "
           f"above (the loop's calls timed inside the same runs). The loop costs more per sample in AD-RRT*'s "
           f"trees because its samples land where its nodes are dense and its path runs close to the "
           f"obstacles (larger neighbourhoods to rewire, more nodes to scan for the nearest, dearer collision "
           f"checks).", "",
           "| scenario | " + " | ".join(f"{p} loop / Python / guide" for p in PLANNERS) + " |",
           "|---|" + "---|" * len(PLANNERS)]
    for name, acc in rows:
        cells = [f"{1e6 * a[0] / a[3]:.2f} / {1e6 * a[1] / a[3]:.2f} / {1e3 * a[2] / runs:.2f}" for a in acc.values()]
        out.append(f"| {name} | " + " | ".join(cells) + " |")
    return out + [""]


def budget_lines(b: pd.DataFrame, seeds: int) -> list[str]:
    if b.empty:
        return []
    out = ["## At fixed budgets", "",
           f"Mean cost / optimum at each budget (seeds 0..{seeds - 1}; inf: no path yet in some run), read from one "
           f"run of {b.budget_s.max():g} s per planner and seed. Bold: the cheapest of the three.", "",
           "| scenario | budget | " + " | ".join(PLANNERS) + " | cheaper than RRT* |",
           "|---|---|" + "---|" * len(PLANNERS) + "---|"]
    g = b.groupby(["scenario", "budget_s", "planner"], sort=False).cost_over_optimum.mean()
    crossovers = []
    for name in SCENARIOS:
        for budget in sorted(b.budget_s.unique()):
            vals = {p: g[(name, budget, p)] for p in PLANNERS}
            best = min(vals.values())
            cells = [f"**{v:.4f}**" if v == best else f"{v:.4f}" for v in vals.values()]
            cheaper = [VARIANT_OF[p] for p in PLANNERS[1:] if vals[p] < vals["rrt-star"]]
            if len(cheaper) < 2:
                crossovers.append(f"{name} at {budget:g} s (RRT* cheaper than "
                                  f"{' and '.join(VARIANT_OF[p] for p in PLANNERS[1:] if VARIANT_OF[p] not in cheaper)})")
            out.append(f"| {name} | {budget:g} s | " + " | ".join(cells) + f" | {', '.join(cheaper) or 'neither'} |")
    out += ["", "Where RRT* is the cheaper at a fixed budget: " + ("; ".join(crossovers) if crossovers else "nowhere")
            + ".", ""]
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=50)
    parser.add_argument("--after-first", type=int, default=2000)
    parser.add_argument("--max-time", type=float, default=5.0)
    parser.add_argument("--budget-seeds", type=int, default=10, help="seeds of the fixed-budget runs (0: none)")
    parser.add_argument("--budgets", type=float, nargs="+", default=[0.05, 0.2, 1.0])
    parser.add_argument("--out", default=str(ROOT / "analysis" / "table1"))
    parser.add_argument("--no-guide-reuse", dest="reuse_guide", action="store_false",
                        help="AD-RRT* searches its grid guide in every run (default: once per scenario)")
    args = parser.parse_args()
    budgets = sorted(args.budgets)
    cmd = (f"python analysis/table1.py --runs {args.runs} --after-first {args.after_first} "
           f"--max-time {args.max_time:g} --budget-seeds {args.budget_seeds} "
           f"--budgets {' '.join(f'{b:g}' for b in budgets)}{'' if args.reuse_guide else ' --no-guide-reuse'}")
    header = (f"# Table I, reproduced\n\nMachine: {describe('numpy', 'numba')}\n\nCommand: `{cmd}`\n\n"
              f"Termination: {args.after_first} samples after the first solution or {args.max_time:g} s. "
              f"Seeds 0..{args.runs - 1} (seed k for run k, every planner). Map 100 m x 100 m, obstacles of "
              f"2-6 m side (2-4 m in S2, S3), robot radius 0.5 m (`scenarios/paper/`). Planners: base RRT*; "
              f"`ad-rrt-star`, our variant (obstacle-aware grid guide, "
              f"{GUIDE_NOTE[args.reuse_guide]}, "
              f"guide-point samples, informed and "
              f"path-biased refinement, Prune Path after every improvement, radius doubling); "
              f"`ad-rrt-star:paper`, Algorithm 1 as written (straight-line road guide, samples and goal bias "
              f"inside the sector, Prune Path once before Return); `adrrt_sumo/planner/params.py`.")
    df = run(args.runs, args.after_first, args.max_time, args.reuse_guide)
    summary = summarise(df)
    b = run_budgets(args.budget_seeds, budgets, args.reuse_guide) if args.budget_seeds > 0 else pd.DataFrame()
    split = where_time_goes(min(args.runs, 10), args.after_first, args.max_time, args.reuse_guide)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    summary.to_csv(out / "table1.csv", index=False)
    df.to_csv(out / "table1_runs.csv", index=False)
    b.to_csv(out / "budgets.csv", index=False)
    termination = (f"{args.after_first} samples after the first solution or {args.max_time:g} s; seeds "
                   f"0..{args.runs - 1} (seed k for run k, every planner)")
    (out / "benchmark.json").write_text(json.dumps({  # makes the folder readable by `adrrt report`
        "name": "Table I (scenarios/paper)", "runs_file": "table1_runs.csv", "command": cmd,
        "machine": describe("numpy", "numba"), "termination": termination}, indent=1) + "\n")
    text = markdown(summary, header) + "\n" + "\n".join(claims(summary) + split + speedups(summary)
                                                       + budget_lines(b, args.budget_seeds))
    (out / "table1.md").write_text(text)
    print(text)


if __name__ == "__main__":
    main()
