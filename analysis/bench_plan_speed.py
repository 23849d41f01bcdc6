"""This checkout's planners against another commit's, side by side: the planner regression's problems
(Table I's scenarios, Dubins problems, local problems captured from the closed loop) and bench_planners'
corridor worlds (50 and 100 boxes, seeds 0-4, 2000 samples after the first path, 20,000 at most), every planner and seed, timed in one process per commit, the two processes taking turns round by round on the same machine.

Usage: ``python analysis/bench_plan_speed.py --against c2dcace [--rounds 3]``

Prints per group of problems and planner the median and p95 time of a plan (each plan the best of its
rounds) and the median time to its first path, in each commit, with their ratios; the group ``loop`` is
the plans the closed loop makes. Runs are capped by samples, so both commits do the same work where their results agree.
The other commit is checked out into a temporary git worktree (removed afterwards).
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import tempfile
import textwrap
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from analysis.machine import describe  # noqa: E402

# one round in a commit's checkout: every case once, the time of each plan (s) by case/planner/seed
ROUND = textwrap.dedent("""
    import json, sys, time
    sys.path.insert(0, sys.argv[1])
    from analysis.planner_regression import PLANNERS, cases
    from adrrt_sumo.obstacles.synthetic import corridor_world
    from adrrt_sumo.planner.api import make_planner
    from adrrt_sumo.planner.collision import PolygonCollisionChecker
    from adrrt_sumo.planner.result import Termination
    planners = {name: make_planner(name) for name in PLANNERS}
    corridor = Termination(time_budget_s=1e9, max_samples=20000, samples_after_first=2000)
    corridors = [(f"corridor/{n}-{s}", p, PolygonCollisionChecker.for_problem(p), corridor, (s,), False)
                 for n in (50, 100) for s in range(5) for p in [corridor_world(n, s)]]
    out = {}
    for key, problem, checker, term, seeds, _ in list(cases()) + corridors:
        for name, planner in planners.items():
            planner.solve(problem, checker, term, seed=seeds[0])  # the guide search, once per problem
            for seed in seeds:
                t = time.perf_counter()
                r = planner.solve(problem, checker, term, seed=seed)
                out[f"{key}|{name}|{seed}"] = [time.perf_counter() - t, r.cost_m, r.time_to_first_s]
    print(json.dumps(out))
""")


def one_round(root: Path) -> dict:
    done = subprocess.run([sys.executable, "-c", ROUND, str(root)], capture_output=True, text=True, check=True)
    return json.loads(done.stdout.strip().splitlines()[-1])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--against", required=True, help="the other commit (any git revision)")
    parser.add_argument("--rounds", type=int, default=3)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        other = Path(tmp) / "other"
        subprocess.run(["git", "-C", str(ROOT), "worktree", "add", "--detach", str(other), args.against],
                       check=True, capture_output=True)
        try:
            best: dict = {"this": {}, "other": {}}
            for r in range(args.rounds):
                order = (("this", ROOT), ("other", other)) if r % 2 == 0 else (("other", other), ("this", ROOT))
                for label, root in order:
                    for k, (t, cost, first) in one_round(root).items():
                        prev = best[label].get(k)
                        if prev is None or t < prev[0]:
                            best[label][k] = [t, cost, first]
        finally:
            subprocess.run(["git", "-C", str(ROOT), "worktree", "remove", "--force", str(other)], capture_output=True)
    groups: dict = {}
    same = 0
    for k, (t, cost, first) in best["this"].items():
        t_other, cost_other, first_other = best["other"][k]
        key, name, _ = k.split("|")
        groups.setdefault((key.split("/")[0], name), []).append((t, t_other, first, first_other))
        same += cost == cost_other
    print(f"{describe('numpy', 'numba')}\npython analysis/bench_plan_speed.py --against {args.against} "
          f"--rounds {args.rounds}\n")
    print("| problems | planner | plans | this commit (ms) | other (ms) | ratio | this p95 (ms) | other p95 (ms) "
          "| first path, this (ms) | other (ms) | ratio |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for (group, name), rows in groups.items():
        this, other_t = [r[0] * 1e3 for r in rows], [r[1] * 1e3 for r in rows]
        p95 = (lambda xs: statistics.quantiles(xs, n=20)[-1] if len(xs) >= 2 else xs[0])
        firsts = [(r[2] * 1e3, r[3] * 1e3) for r in rows if r[2] is not None and r[3] is not None]
        f_this = statistics.median(a for a, _ in firsts) if firsts else float("nan")
        f_other = statistics.median(b for _, b in firsts) if firsts else float("nan")
        print(f"| {group} | {name} | {len(rows)} | {statistics.median(this):.2f} | {statistics.median(other_t):.2f} | "
              f"{statistics.median(this) / statistics.median(other_t):.2f} | {p95(this):.2f} | {p95(other_t):.2f} | "
              f"{f_this:.2f} | {f_other:.2f} | {f_this / f_other:.2f} |")
    print(f"\n{same} of {len(best['this'])} plans at the same cost in both commits.")


if __name__ == "__main__":
    main()
