"""Planner benchmark on corridor worlds (200 m x 60 m, 50 and 100 random boxes of 4-12 m by 2-8 m grown
by 1 m, start and goal at the two ends), 10 seeds each, every planner on the same exact checker.

Usage: ``python analysis/bench_planners.py [--seeds 10] [--budgets 0.05 0.1 0.5 2] [--no-ompl]``

Prints per world size and planner: solved fraction and median cost / optimum at each budget (optimum:
the visibility-graph oracle), median and max time to the first solution, and median nodes at the
largest budget. Our planners run once per world for the largest budget and are read off their cost trace
at the smaller ones (they are anytime); OMPL's RRTstar, InformedRRTstar and BITstar (when the ``ompl``
package is installed) run once per budget, plus once until their first solution, with our exact checker
as their state validity checker and motion validator (Python callbacks). OMPL's time to the first
solution is the smallest budget of the ladder 2, 5, 10, 20, 50, 100, 200, 500 ms, 1, 2 s at which a
separate run returned a path (an upper bound: OMPL hands its path over only when solve() returns).
"""

from __future__ import annotations

import argparse
import math
import os
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from adrrt_sumo.obstacles.synthetic import corridor_world  # noqa: E402
from adrrt_sumo.planner.ad_rrt_star import ADRRTStar  # noqa: E402
from adrrt_sumo.planner.collision import PolygonCollisionChecker  # noqa: E402
from adrrt_sumo.planner.oracle import optimal_path  # noqa: E402
from adrrt_sumo.planner.result import Termination  # noqa: E402
from adrrt_sumo.planner.rrt_star import RRTStar  # noqa: E402
from adrrt_sumo.planner.warmup import warm_up  # noqa: E402
from analysis.machine import describe  # noqa: E402


TTF_LADDER_S = (0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0, 2.0)


def ompl_runner(name: str):
    from ompl import base as ob
    from ompl import geometric as og
    from ompl import util as ou

    ou.setLogLevel(ou.LOG_NONE)

    def run(problem, checker, budget_s: float, until_first: bool = False):
        space = ob.RealVectorStateSpace(2)
        b = ob.RealVectorBounds(2)
        xmin, ymin, xmax, ymax = problem.bounds
        b.setLow(0, xmin)
        b.setHigh(0, xmax)
        b.setLow(1, ymin)
        b.setHigh(1, ymax)
        space.setBounds(b)
        si = ob.SpaceInformation(space)
        si.setStateValidityChecker(lambda s: checker.state_valid((s[0], s[1])))

        class Motion(ob.MotionValidator):
            def checkMotion(self, s1, s2, *rest):
                return checker.motion_valid((s1[0], s1[1]), (s2[0], s2[1]))

        mv = Motion(si)
        si.setMotionValidator(mv)
        si.setup()
        start = space.allocState()
        start[0], start[1] = problem.start
        goal = space.allocState()
        goal[0], goal[1] = problem.goal
        pdef = ob.ProblemDefinition(si)
        pdef.setStartAndGoalStates(start, goal, problem.goal_tolerance_m)
        pdef.setOptimizationObjective(ob.PathLengthOptimizationObjective(si))
        planner = getattr(og, name)(si)
        planner.setProblemDefinition(pdef)
        planner.setup()
        t0 = time.perf_counter()
        if until_first:
            cond = ob.plannerOrTerminationCondition(ob.timedPlannerTerminationCondition(budget_s),
                                                    ob.exactSolnPlannerTerminationCondition(pdef))
            planner.solve(cond)
        else:
            planner.solve(budget_s)
        elapsed = time.perf_counter() - t0
        if not pdef.hasExactSolution():
            return math.inf, elapsed, 0
        path = pdef.getSolutionPath()
        pts = [(path.getState(i)[0], path.getState(i)[1]) for i in range(path.getStateCount())]
        cost = sum(math.dist(a, c) for a, c in zip(pts, pts[1:])) + math.dist(pts[-1], problem.goal)
        data = ob.PlannerData(si)
        planner.getPlannerData(data)
        return cost, elapsed, data.numVertices()

    return run


def fmt(values):
    finite = [v for v in values if math.isfinite(v)]
    if len(finite) < len(values) / 2:
        return "   -   "
    return f"{statistics.median(values):7.4f}"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=10)
    parser.add_argument("--budgets", type=float, nargs="+", default=[0.05, 0.1, 0.5, 2.0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[50, 100])
    parser.add_argument("--no-ompl", action="store_true")
    args = parser.parse_args()
    warm_up()  # compile the kernels before anything is timed
    print(f"# {describe('numpy', 'numba', 'shapely', 'ompl')}")
    print(f"# python analysis/bench_planners.py --seeds {args.seeds} --budgets {' '.join(map(str, args.budgets))}"
          f" --sizes {' '.join(map(str, args.sizes))}{' --no-ompl' if args.no_ompl else ''}")
    print("# worlds: corridor_world(n, seed) for seed in 0..seeds-1; planner seed = world seed")
    ours = {"ad-rrt-star": ADRRTStar, "rrt-star": RRTStar}
    ompl_names = []
    if not args.no_ompl:
        try:
            import ompl  # noqa: F401

            ompl_names = ["RRTstar", "InformedRRTstar", "BITstar"]
        except ImportError:
            print("# ompl not installed: pip install 'adrrt-sumo[ompl]' to compare")
    big = max(args.budgets)
    header = "planner            solved@" + "/".join(f"{b:g}" for b in args.budgets) + "   " + \
        "  ".join(f"c/opt@{b:<5g}" for b in args.budgets) + "  ttf med / max (ms)   nodes"
    for n in args.sizes:
        worlds = [corridor_world(n, s) for s in range(args.seeds)]
        checkers = [PolygonCollisionChecker.for_problem(w) for w in worlds]
        optima = [optimal_path(w, c).cost_m for w, c in zip(worlds, checkers)]
        print(f"\n## {n} boxes, {args.seeds} worlds; optimum median {statistics.median(optima):.2f} m")
        print(header)
        for name, cls in ours.items():
            ratios = {b: [] for b in args.budgets}
            ttf, nodes = [], []
            for seed, (w, c, opt) in enumerate(zip(worlds, checkers, optima)):
                r = cls().solve(w, c, Termination(time_budget_s=big), seed=seed)
                for b in args.budgets:
                    ratios[b].append(r.cost_at(b) / opt)
                ttf.append(r.time_to_first_s if r.time_to_first_s is not None else math.inf)
                nodes.append(r.nodes)
            report(name, args.budgets, ratios, ttf, nodes)
        for name in ompl_names:
            run = ompl_runner(name)
            ratios = {b: [] for b in args.budgets}
            ttf, nodes = [], []
            for w, c, opt in zip(worlds, checkers, optima):
                for b in args.budgets:
                    cost, _, nv = run(w, c, b, until_first=False)
                    ratios[b].append(cost / opt)
                    if b == big:
                        nodes.append(nv)
                # OMPL's RRTstar family hands its path to the problem definition only when solve()
                # returns, so the first-solution time is found on a ladder of budgets (an upper bound)
                ttf.append(math.inf)
                for rung in TTF_LADDER_S:
                    if rung > big:
                        break
                    cost, el, _ = run(w, c, rung, until_first=False)
                    if math.isfinite(cost):
                        ttf[-1] = rung
                        break
            report(f"ompl {name}", args.budgets, ratios, ttf, nodes)


def report(name, budgets, ratios, ttf, nodes):
    solved = "/".join(f"{sum(math.isfinite(v) for v in ratios[b])}" for b in budgets)
    cols = "  ".join(f"{fmt(ratios[b]):>11}" for b in budgets)
    finite = [t for t in ttf if math.isfinite(t)]
    t_med = statistics.median(ttf) * 1000 if len(finite) > len(ttf) / 2 else math.inf
    t_max = max(ttf) * 1000
    print(f"{name:<18} {solved:<16} {cols}  {t_med:7.2f} / {t_max:7.2f}   {int(statistics.median(nodes)):>6}")


if __name__ == "__main__":
    main()
    # OMPL's nanobind bindings report "leaked instances" at interpreter shutdown (a known nanobind
    # message for objects held by C++); the figures are printed, so leave without the noise
    sys.stdout.flush()
    os._exit(0)
