"""``adrrt plan``: a 2D problem file planned with RRT* or AD-RRT*."""

from __future__ import annotations

import argparse
import json
import math

from adrrt_sumo.commands.common import check_plot_path
from adrrt_sumo.errors import EXIT_BAD_INPUT

__all__ = ["plan_command", "add_plan_arguments"]


def plan_command(args: argparse.Namespace) -> int:

    from adrrt_sumo.planner.api import make_planner, plan
    from adrrt_sumo.planner.names import driver_name, split_driver
    from adrrt_sumo.planning_problem import load_problem
    from adrrt_sumo.planner.result import Termination
    from adrrt_sumo.scenario import parse_override

    check_plot_path(args.plot)
    params = {}
    for text in args.param:
        key, value = parse_override(text)
        params[key] = value
    planner = make_planner(args.planner, variant=args.variant, params=params)
    problem = load_problem(args.problem)
    term = Termination(time_budget_s=args.time_budget, max_nodes=args.max_nodes, max_samples=args.max_samples,
                       samples_after_first=args.samples_after_first)
    result = plan(problem, planner, seed=args.seed, smooth=args.smooth, termination=term)
    base, named = split_driver(args.planner)
    label = driver_name(base, args.variant or named)  # ad-rrt-star:paper for the paper variant
    if args.plot:
        from adrrt_sumo.report.plots import plot_plan

        plot_plan(problem, result, args.plot,
                  title=f"{problem.name or 'problem'}: {label} ({result.status.value})")
    if args.json:
        data = result.to_dict()
        data["driver"] = label
        print(json.dumps(data))
    else:
        print(f"{label}: {result.status.value}{' (' + result.message + ')' if result.message else ''}")
        if result.solved:
            print(f"cost {result.cost_m:.3f} m (straight line {problem.straight_line_m:.3f} m), "
                  f"{len(result.path)} waypoints")
            if args.smooth:
                sm = result.smoothing
                print(f"shortcut {sm.cost_m:.3f} m, max curvature {sm.max_curvature_per_m:.3f} -> "
                      f"{sm.smoothed_max_curvature_per_m:.3f} 1/m")
        ttf = "-" if result.time_to_first_s is None else f"{result.time_to_first_s * 1000:.2f} ms"
        print(f"nodes {result.nodes}, samples {result.samples}, first solution {ttf}, "
              f"elapsed {result.elapsed_s * 1000:.1f} ms, seed {result.seed}")
        if args.plot:
            print(f"plot written to {args.plot}")
    if result.status.name == "INVALID_PROBLEM":
        return EXIT_BAD_INPUT
    return 0 if result.solved and math.isfinite(result.cost_m) else 1


def add_plan_arguments(p: argparse.ArgumentParser) -> None:
    """The arguments of ``adrrt plan``."""
    p.add_argument("problem", metavar="PROBLEM.json")
    p.add_argument("--planner", default="ad-rrt-star", help="ad-rrt-star (default), ad-rrt-star:paper or rrt-star")
    p.add_argument("--variant", choices=["ours", "paper"], default=None,
                   help="AD-RRT* as Algorithm 1 writes it (paper) or with our additions (ours, the default)")
    p.add_argument("--param", action="append", default=[], metavar="KEY=VALUE",
                   help="an AD-RRT* parameter (value as TOML), e.g. --param guide_bias=0 --param prune=off; "
                        "repeatable (see adrrt_sumo/planner/params.py)")
    p.add_argument("--time-budget", type=float, default=1.0, metavar="S", help="seconds (default 1)")
    p.add_argument("--max-nodes", type=int, default=200_000, metavar="N")
    p.add_argument("--max-samples", type=int, default=None, metavar="N", help="stop after N samples")
    p.add_argument("--samples-after-first", type=int, default=None, metavar="N",
                   help="stop N samples after the first path (Table I's rule: 2000)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--smooth", action="store_true", help="also shortcut the path and report its curvature")
    p.add_argument("--json", action="store_true")
    p.add_argument("--plot", metavar="FILE.png")
