"""Figures like the paper's Fig. 5: per scenario, both planners' trees and paths at an intermediate step
(the moment of the first solution) and at the end, with AD-RRT*'s connectivity regions drawn; and
cost-versus-time curves of both planners.

Usage: ``python analysis/figures.py [--out analysis/figures] [--seed 0] [--after-first 2000]``
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from adrrt_sumo.planner.ad_rrt_star import SectorRegion  # noqa: E402
from adrrt_sumo.planner.api import make_planner  # noqa: E402
from adrrt_sumo.planner.collision import PolygonCollisionChecker  # noqa: E402
from adrrt_sumo.planning_problem import load_problem  # noqa: E402
from adrrt_sumo.planner.result import Termination  # noqa: E402
from adrrt_sumo.report.plots import draw_problem, draw_result, draw_sector, pyplot  # noqa: E402
from analysis.table1 import SCENARIOS  # noqa: E402


def scenario_figure(name: str, seed: int, after_first: int, out: Path) -> Path:
    plt = pyplot()
    problem = load_problem(ROOT / "scenarios" / "paper" / f"{name}.json")
    checker = PolygonCollisionChecker.for_problem(problem)
    fig, axes = plt.subplots(2, 2, figsize=(11, 11))
    for row, planner in enumerate(("rrt-star", "ad-rrt-star")):
        first = make_planner(planner).solve(problem, checker, Termination(time_budget_s=10, stop_at_first=True), seed=seed)
        final = make_planner(planner).solve(problem, checker,
                                            Termination(time_budget_s=10, samples_after_first=after_first), seed=seed)
        for col, (result, when) in enumerate(((first, "(a) first solution"), (final, f"(b) +{after_first} samples"))):
            ax = axes[row, col]
            draw_problem(ax, problem)
            draw_result(ax, result)
            for _, region in result.extras.get("regions", []):
                if isinstance(region, SectorRegion):
                    draw_sector(ax, region, lw=0.8, alpha=0.7)
            if result.extras.get("guide"):
                ax.plot(*zip(*result.extras["guide"]), color="tab:green", lw=1.2, ls=":", label="guide (A*)")
            ax.set_title(f"{planner} {when}: {result.cost_m:.1f} m, {result.nodes} nodes", fontsize=9)
            ax.legend(loc="lower right", fontsize=7)
    fig.suptitle(problem.name, fontsize=11)
    fig.tight_layout()
    path = out / f"{name}.png"
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return path


def cost_time_figure(seeds: int, budget_s: float, out: Path) -> Path:
    plt = pyplot()
    fig, axes = plt.subplots(2, 4, figsize=(16, 7), sharex=True)
    for ax, name in zip(axes.ravel(), SCENARIOS):
        problem = load_problem(ROOT / "scenarios" / "paper" / f"{name}.json")
        checker = PolygonCollisionChecker.for_problem(problem)
        for planner, colour in (("rrt-star", "tab:blue"), ("ad-rrt-star", "tab:red")):
            for seed in range(seeds):
                r = make_planner(planner).solve(problem, checker, Termination(time_budget_s=budget_s), seed=seed)
                if r.cost_trace:
                    t, c = zip(*r.cost_trace)
                    ax.step(list(t) + [r.elapsed_s], list(c) + [c[-1]], where="post", color=colour, alpha=0.5,
                            lw=1, label=planner if seed == 0 else None)
        ax.set_xscale("log")
        ax.set_title(name, fontsize=9)
        ax.set_xlabel("time [s]")
        ax.set_ylabel("best cost [m]")
        ax.legend(fontsize=7)
    axes.ravel()[-1].axis("off")
    fig.suptitle(f"Best path cost over time, {seeds} seeds per planner, {budget_s:g} s budget", fontsize=11)
    fig.tight_layout()
    path = out / "cost_vs_time.png"
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return path


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=str(ROOT / "analysis" / "figures"))
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--after-first", type=int, default=2000)
    parser.add_argument("--curve-seeds", type=int, default=5)
    parser.add_argument("--budget", type=float, default=1.0)
    args = parser.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    for name in SCENARIOS:
        print(scenario_figure(name, args.seed, args.after_first, out))
    print(cost_time_figure(args.curve_seeds, args.budget, out))


if __name__ == "__main__":
    main()
