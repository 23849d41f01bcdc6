"""The compiled batch loop against the Python one, side by side: every planner on the planner regression's
problems (Table I's scenarios, Dubins problems, local problems captured from the closed loop), each run
once through each loop in alternating order, the same seeds. Prints, per group of problems and planner,
the median time of a run and to its first path in each loop and their ratio, and checks on the way that
both loops return the same result.

Usage: ``python analysis/bench_fused.py [--repeats 3] [--out analysis/fused]``

Runs are capped by samples (as the regression's), so the work is the same in both loops; each time is the
best of ``--repeats`` (the host is shared).
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from adrrt_sumo.planner.ad_rrt_star import ADRRTStar  # noqa: E402
from adrrt_sumo.planner.api import make_planner  # noqa: E402
from adrrt_sumo.planner.rrt_star import RRTStar  # noqa: E402
from analysis.machine import describe  # noqa: E402
from analysis.planner_regression import PLANNERS, cases  # noqa: E402


def loop_planners(name: str) -> tuple:
    """(Python loop, compiled loop) instances of planner ``name``."""
    p = make_planner(name)
    if isinstance(p, ADRRTStar):
        return ADRRTStar(p.core, p.params, fused=False), ADRRTStar(p.core, p.params, fused=True)
    return RRTStar(p.core, fused=False), RRTStar(p.core, fused=True)


def measure(repeats: int) -> dict:
    out: dict = {}
    planners = {name: loop_planners(name) for name in PLANNERS}
    for key, problem, checker, term, seeds, _ in cases():
        group = key.split("/")[0]
        for name, (python, fused) in planners.items():
            for seed in seeds:
                best = {"python": [float("inf"), None], "fused": [float("inf"), None]}
                for r in range(repeats):
                    order = (("python", python), ("fused", fused)) if r % 2 == 0 else (("fused", fused), ("python", python))
                    for label, planner in order:
                        t = time.perf_counter()
                        result = planner.solve(problem, checker, term, seed=seed)
                        dt = time.perf_counter() - t
                        if dt < best[label][0]:
                            best[label] = [dt, result]
                a, b = best["python"][1], best["fused"][1]
                if (a.cost_m, a.nodes, a.samples) != (b.cost_m, b.nodes, b.samples):
                    raise SystemExit(f"{key} {name} seed {seed}: the two loops differ")
                row = out.setdefault((group, name), {"python": [], "fused": [], "first_python": [], "first_fused": []})
                row["python"].append(best["python"][0])
                row["fused"].append(best["fused"][0])
                if a.time_to_first_s is not None:
                    row["first_python"].append(a.time_to_first_s)
                    row["first_fused"].append(b.time_to_first_s)
    return out


def table(out: dict) -> list[str]:
    lines = ["| problems | planner | runs | run, Python loop (ms) | run, compiled loop (ms) | ratio | first path, Python (ms) "
             "| first path, compiled (ms) | ratio |", "|---|---|---|---|---|---|---|---|---|"]
    for (group, name), row in out.items():
        py, fu = statistics.median(row["python"]) * 1e3, statistics.median(row["fused"]) * 1e3
        if row["first_python"]:
            fpy, ffu = statistics.median(row["first_python"]) * 1e3, statistics.median(row["first_fused"]) * 1e3
            first = f"{fpy:.2f} | {ffu:.2f} | {ffu / fpy:.2f}"
        else:
            first = "- | - | -"
        lines.append(f"| {group} | {name} | {len(row['python'])} | {py:.2f} | {fu:.2f} | {fu / py:.2f} | {first} |")
    return lines


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--out", type=Path, default=ROOT / "analysis" / "fused")
    args = parser.parse_args()
    make_planner("rrt-star")  # compiles (or loads) every kernel before anything is timed
    t0 = time.perf_counter()
    out = measure(args.repeats)
    lines = ["# The compiled batch loop against the Python loop (analysis/bench_fused.py)", "", describe("numpy", "numba") + "  ",
             f"python analysis/bench_fused.py --repeats {args.repeats}  ", "",
             "Medians over the runs of each group (each run the best of its repeats; a run's first path as that "
             "run measured it). The same results in both loops (checked run by run).", ""]
    lines += table(out)
    lines += ["", f"{sum(len(r['python']) for r in out.values())} runs a loop in {time.perf_counter() - t0:.0f} s."]
    text = "\n".join(lines) + "\n"
    print(text)
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "bench_fused.md").write_text(text)


if __name__ == "__main__":
    main()
