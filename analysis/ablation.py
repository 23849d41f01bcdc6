"""Ablation of AD-RRT*: each of our additions to Algorithm 1 switched off alone, the paper variant (all
off), and base RRT*, on the paper's scenarios S1-S6 and S100.

Usage: ``python analysis/ablation.py [--runs 50] [--workers 2] [--out analysis/ablation]``

Two termination rules per run, both on the same seed:

- Table I's: ``--after-first`` (2000) samples after the first path, or 5 s;
- a fixed budget: one run of ``max(--budgets)`` seconds, read at each budget (0.05, 0.2, 1 s) from its
  cost trace (the best cost found by then; a run stopped at that budget would also finish the batch
  under way, at most 256 samples more).

Run k uses seed k for every configuration; configurations alternate run by run, so the machine's load
falls on all of them alike. Columns: success, alive nodes at the stop (``nodes``; the paper's Prune Path
at return shrinks them) and all nodes grown, cost / optimum (visibility-graph oracle), time (s) and
microseconds per sample, samples to the first path, widenings of the angle per run and the share of runs
in which the angle widened at all. Writes ``ablation.md``, ``ablation.csv``, ``ablation_runs.csv`` and
``ablation.png`` into ``--out``, with the machine and the command.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from adrrt_sumo.planner.params import ADDITIONS  # noqa: E402
from analysis.machine import describe  # noqa: E402

SCENARIOS = ["S1", "S2", "S3", "S4", "S5", "S6", "S100"]
# label -> (planner, variant, parameter overrides)
CONFIGS: dict[str, tuple[str, str | None, dict]] = {
    "rrt-star": ("rrt-star", None, {}),
    "ours": ("ad-rrt-star", "ours", {}),
    **{f"ours, {k}={v}": ("ad-rrt-star", "ours", {k: v}) for k, v in ADDITIONS.items()},
    "paper, guide=obstacles": ("ad-rrt-star", "paper", {"guide": "obstacles"}),
    "paper": ("ad-rrt-star", "paper", {}),
}


def _runs(task: tuple[str, int, int, float, tuple[float, ...]]) -> list[dict]:
    """Every configuration on one scenario and seed, under both rules (in a worker process)."""
    from adrrt_sumo.planner.api import make_planner
    from adrrt_sumo.planner.collision import PolygonCollisionChecker
    from adrrt_sumo.planner.oracle import optimal_path
    from adrrt_sumo.planning_problem import load_problem
    from adrrt_sumo.planner.result import Termination

    name, seed, after_first, max_time, budgets = task
    problem, checker, optimum = _problem(name, load_problem, PolygonCollisionChecker, optimal_path)
    rows = []
    for label, (planner, variant, params) in CONFIGS.items():
        for rule, term in (("table1", Termination(time_budget_s=max_time, samples_after_first=after_first)),
                           ("budget", Termination(time_budget_s=max(budgets)))):
            r = make_planner(planner, variant=variant, params=params).solve(problem, checker, term, seed=seed)
            first = r.extras["samples_to_first"]
            base = {"scenario": name, "config": label, "seed": seed, "nodes": r.nodes,
                    "nodes_grown": r.extras["nodes_grown"], "samples": r.samples, "samples_to_first": first,
                    "widenings": r.extras.get("widenings", 0), "lengthenings": r.extras.get("lengthenings", 0),
                    "optimum_m": optimum}
            if rule == "table1":
                rows.append({**base, "rule": "table1", "solved": r.solved, "time_s": r.elapsed_s,
                             "cost_m": r.cost_m})
            else:
                for b in budgets:
                    cost = r.cost_at(b)
                    rows.append({**base, "rule": f"{b:g} s", "solved": bool(np.isfinite(cost)), "time_s": b,
                                 "cost_m": cost})
    return rows


_CACHE: dict = {}


def _problem(name, load_problem, checker_cls, optimal_path):
    if name not in _CACHE:
        problem = load_problem(ROOT / "scenarios" / "paper" / f"{name}.json")
        checker = checker_cls.for_problem(problem)
        _CACHE[name] = (problem, checker, optimal_path(problem, checker).cost_m)
    return _CACHE[name]


def _warm() -> None:
    from adrrt_sumo.planner.warmup import warm_up

    warm_up()


def run(runs: int, after_first: int, max_time: float, budgets: tuple[float, ...], workers: int) -> pd.DataFrame:
    tasks = [(name, seed, after_first, max_time, budgets) for seed in range(runs) for name in SCENARIOS]
    rows: list[dict] = []
    t0 = time.perf_counter()
    with ProcessPoolExecutor(workers, initializer=_warm) as pool:
        for i, chunk in enumerate(pool.map(_runs, tasks)):
            rows.extend(chunk)
            if (i + 1) % len(SCENARIOS) == 0:
                print(f"  seed {(i + 1) // len(SCENARIOS) - 1} done ({time.perf_counter() - t0:.0f} s)", flush=True)
    return pd.DataFrame(rows)


def summarise(df: pd.DataFrame) -> pd.DataFrame:
    out = []
    for (name, rule, label), g in df.groupby(["scenario", "rule", "config"], sort=False):
        solved = g[g.solved]
        ratio = solved.cost_m / solved.optimum_m
        out.append({
            "scenario": name, "rule": rule, "config": label, "runs": len(g),
            "success_rate": round(len(solved) / len(g), 3),
            "cost_over_optimum": round(ratio.mean(), 4) if len(solved) else None,
            "cost_over_optimum_p90": round(ratio.quantile(0.9), 4) if len(solved) else None,
            "nodes": round(g.nodes.mean(), 1), "nodes_grown": round(g.nodes_grown.mean(), 1),
            "time_s": round(g.time_s.mean(), 5),
            "us_per_sample": round(1e6 * g.time_s.sum() / g.samples.sum(), 3) if rule == "table1" else None,
            "samples_to_first": round(g.samples_to_first.dropna().median(), 1)
            if g.samples_to_first.notna().any() else None,
            "widenings": round(g.widenings.mean(), 2), "widened_share": round((g.widenings > 0).mean(), 3),
        })
    return pd.DataFrame(out)


def effects(summary: pd.DataFrame, budgets: tuple[float, ...]) -> list[str]:
    """What switching each addition off does, against ``ours``: cost / optimum and time per run, as ratios
    over the scenarios (computed from the tables below)."""
    rules = ["table1", *(f"{b:g} s" for b in budgets)]
    s = summary.set_index(["scenario", "rule", "config"])
    names = list(dict.fromkeys(summary.scenario))
    labels = [c for c in dict.fromkeys(summary.config) if c not in ("ours", "rrt-star")]
    out = ["## What each addition does", "",
           "Each configuration against `ours`, scenario by scenario: the ratio of mean cost / optimum (above 1: "
           "worse without the addition) under Table I's rule and at each budget, and of time per run under Table "
           "I's rule; given as the range over the seven scenarios and the scenarios where the ratio passes "
           "1.01 (cost) or 1.1 (time). Success below 1 is named.", "",
           "| config | " + " | ".join(f"cost ratio, {r if r != 'table1' else 'Table I rule'}" for r in rules)
           + " | time ratio, Table I rule |", "|---|" + "---|" * (len(rules) + 1)]

    def cell(label, rule, column, flag):
        ratios = {n: s.loc[(n, rule, label), column] / s.loc[(n, rule, "ours"), column] for n in names}
        worse = [n for n, v in ratios.items() if v > flag]
        better = [n for n, v in ratios.items() if v < 1 / flag]
        fails = [n for n in names if s.loc[(n, rule, label), "success_rate"] < 1]
        text = f"{min(ratios.values()):.3f}-{max(ratios.values()):.3f}"
        if worse:
            text += f"; worse in {', '.join(worse)}"
        if better:
            text += f"; better in {', '.join(better)}"
        if fails and column == "cost_over_optimum":
            text += "; unsolved runs in " + ", ".join(f"{n} ({1 - s.loc[(n, rule, label), 'success_rate']:.0%})"
                                                      for n in fails)
        return text

    for label in labels:
        cells = [cell(label, r, "cost_over_optimum", 1.01) for r in rules] + [cell(label, "table1", "time_s", 1.1)]
        out.append(f"| {label} | " + " | ".join(cells) + " |")
    t1 = summary[summary.rule == "table1"].set_index(["scenario", "config"])
    shares = {c: ", ".join(f"{n} {t1.loc[(n, c), 'widened_share']:.2f}" for n in names) for c in ("ours", "paper")}
    out += ["", f"How often the angle widened at all (share of runs, Table I's rule): `paper` {shares['paper']}; "
                f"`ours` {shares['ours']}.", ""]
    return out


def markdown(summary: pd.DataFrame, header: str, budgets: tuple[float, ...]) -> str:
    lines = [header, "", *effects(summary, budgets)]
    t1 = summary[summary.rule == "table1"]
    lines += ["## Table I's rule (2000 samples after the first path)", "",
              "Cost / optimum (mean over the runs; success rate in brackets when below 1), then time per run "
              "in ms and per sample in microseconds, alive nodes at the stop / nodes grown, median samples to "
              "the first path, and how often the angle widened (mean widenings per run; share of runs with "
              "any).", ""]
    for name, g in t1.groupby("scenario", sort=False):
        lines += [f"### {name}", "", "| config | cost / opt | p90 | time (ms) | us / sample | nodes / grown | "
                  "samples to first | widenings (share) |", "|---|---|---|---|---|---|---|---|"]
        for _, r in g.iterrows():
            cost = "-" if r.cost_over_optimum is None or pd.isna(r.cost_over_optimum) else f"{r.cost_over_optimum:.4f}"
            if r.success_rate < 1:
                cost += f" ({r.success_rate:.2f})"
            p90 = "-" if pd.isna(r.cost_over_optimum_p90) else f"{r.cost_over_optimum_p90:.4f}"
            first = "-" if pd.isna(r.samples_to_first) else f"{r.samples_to_first:.0f}"
            lines.append(f"| {r.config} | {cost} | {p90} | {1000 * r.time_s:.2f} | {r.us_per_sample:.2f} | "
                         f"{r.nodes:.0f} / {r.nodes_grown:.0f} | {first} | {r.widenings:.1f} ({r.widened_share:.2f}) |")
        lines.append("")
    lines += ["## Fixed budgets", "", "Cost / optimum at each budget (success rate in brackets when below 1).", ""]
    labels = list(dict.fromkeys(summary.config))
    head = "| scenario | budget | " + " | ".join(labels) + " |"
    lines += [head, "|" + "---|" * (2 + len(labels))]
    for name in dict.fromkeys(summary.scenario):
        for b in budgets:
            g = summary[(summary.scenario == name) & (summary.rule == f"{b:g} s")].set_index("config")
            cells = []
            for label in labels:
                r = g.loc[label]
                c = "-" if pd.isna(r.cost_over_optimum) else f"{r.cost_over_optimum:.4f}"
                if r.success_rate < 1:
                    c += f" ({r.success_rate:.2f})"
                cells.append(c)
            lines.append(f"| {name} | {b:g} s | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def plot(summary: pd.DataFrame, out: Path, budgets: tuple[float, ...]) -> None:
    from adrrt_sumo.report.plots import pyplot

    plt = pyplot()
    rules = ["table1", *(f"{b:g} s" for b in budgets)]
    labels = list(dict.fromkeys(summary.config))
    names = list(dict.fromkeys(summary.scenario))
    fig, axes = plt.subplots(len(rules), 1, figsize=(13, 3.2 * len(rules)), sharex=True)
    width = 0.8 / len(labels)
    cmap = plt.get_cmap("tab20")
    for ax, rule in zip(axes, rules):
        for k, label in enumerate(labels):
            g = summary[(summary.rule == rule) & (summary.config == label)].set_index("scenario")
            ys = [g.loc[n].cost_over_optimum if n in g.index else np.nan for n in names]
            ax.bar(np.arange(len(names)) + (k - len(labels) / 2 + 0.5) * width, ys, width, label=label,
                   color=cmap(k % 20))
        ax.set_ylabel("cost / optimum")
        ax.set_ylim(1.0, None)
        ax.set_title("Table I's rule (2000 samples after the first path)" if rule == "table1" else f"budget {rule}")
        ax.grid(axis="y", alpha=0.3)
    axes[-1].set_xticks(np.arange(len(names)), names)
    axes[0].legend(ncol=4, fontsize=7, loc="upper left")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=50)
    parser.add_argument("--after-first", type=int, default=2000)
    parser.add_argument("--max-time", type=float, default=5.0)
    parser.add_argument("--budgets", type=float, nargs="+", default=[0.05, 0.2, 1.0])
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--out", default=str(ROOT / "analysis" / "ablation"))
    parser.add_argument("--report-only", action="store_true",
                        help="rebuild the report from OUT/ablation_runs.csv and OUT/ablation.json (no runs)")
    args = parser.parse_args()
    budgets = tuple(sorted(args.budgets))
    out = Path(args.out)
    if args.report_only:
        header = json.loads((out / "ablation.json").read_text())["header"]
        summary = summarise(pd.read_csv(out / "ablation_runs.csv"))
        summary.to_csv(out / "ablation.csv", index=False)
        (out / "ablation.md").write_text(markdown(summary, header, budgets))
        plot(summary, out / "ablation.png", budgets)
        print((out / "ablation.md").read_text())
        return
    cmd = (f"python analysis/ablation.py --runs {args.runs} --after-first {args.after_first} --max-time "
           f"{args.max_time:g} --budgets {' '.join(f'{b:g}' for b in budgets)} --workers {args.workers}")
    t0 = time.perf_counter()
    df = run(args.runs, args.after_first, args.max_time, budgets, args.workers)
    wall = time.perf_counter() - t0
    summary = summarise(df)
    out.mkdir(parents=True, exist_ok=True)
    df.to_csv(out / "ablation_runs.csv", index=False)
    summary.to_csv(out / "ablation.csv", index=False)
    header = (f"# AD-RRT* ablation\n\nMachine: {describe('numpy', 'numba')}\n\nCommand: `{cmd}` ({wall:.0f} s, "
              f"{args.workers} worker processes side by side)\n\nSeeds 0..{args.runs - 1} (seed k for run k, every "
              f"configuration); scenarios `scenarios/paper/` (100 m x 100 m, robot radius 0.5 m). Configurations: "
              f"`ours` has every addition on; `ours, X=v` switches one off (v is Algorithm 1's own value); "
              f"`paper` is Algorithm 1 alone (`adrrt_sumo/planner/params.py`), `paper, guide=obstacles` the same "
              f"with our obstacle-aware grid guide. Times are wall clock, so they compare within this run only.")
    (out / "ablation.json").write_text(json.dumps({"command": cmd, "header": header}, indent=1) + "\n")
    (out / "ablation.md").write_text(markdown(summary, header, budgets))
    plot(summary, out / "ablation.png", budgets)
    print((out / "ablation.md").read_text())


if __name__ == "__main__":
    main()
