"""Same planners, same answers: RRT*, AD-RRT* (ours) and AD-RRT* (paper) on the paper's problems, on
curvature-bounded (Dubins) problems and on local problems captured from a closed-loop run, over several
seeds, compared bit for bit with a recorded reference.

Usage::

    python analysis/planner_regression.py --record analysis/planner_regression/reference.json  # before a change
    python analysis/planner_regression.py                                                      # after it: compare
    python analysis/planner_regression.py --reuse     # one planner instance for every run (as the closed loop)
    python analysis/planner_regression.py --capture-loop   # once: write loop_problems.json (runs SUMO)

Every plan is capped by samples only (the time budget is 1e9 s), so a loaded machine cannot change a run.
What is compared, per run: ``to_dict()`` without its timing fields (its keys in order, so the ``--json``
output keeps its shape; floats exact, as JSON writes ``repr``), the cost and the path and poses arrays as
``float.hex``, and a digest of the returned tree. Exit code 1 when any run differs.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import math
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import shapely

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from adrrt_sumo.obstacles.synthetic import lane_change_problem  # noqa: E402
from adrrt_sumo.planner.api import make_planner, plan  # noqa: E402
from adrrt_sumo.planner.collision import PolygonCollisionChecker  # noqa: E402
from adrrt_sumo.planning_problem import PlanningProblem, load_problem, problem_from_dict, problem_to_dict  # noqa: E402
from adrrt_sumo.planner.result import Termination  # noqa: E402

HERE = ROOT / "analysis" / "planner_regression"
REFERENCE = HERE / "reference.json"
LOOP_PROBLEMS = HERE / "loop_problems.json"
PLANNERS = ["rrt-star", "ad-rrt-star", "ad-rrt-star:paper"]
NO_CLOCK = 1e9  # s: never reached, the sample caps end every run
TIMING = {"elapsed_s", "time_to_first_s"}




def turn_problem() -> PlanningProblem:
    """A 90-degree left turn through an L-shaped street 8 m wide, radius 6 m (as the tests)."""
    street = shapely.union(shapely.box(-5.0, -4.0, 24.0, 4.0), shapely.box(16.0, -4.0, 24.0, 40.0))
    return PlanningProblem.create((-5.0, -4.0, 24.0, 40.0), (0.0, 0.0), (20.0, 35.0), [], robot_radius_m=1.0,
                                  guide=[(0.0, 0.0), (20.0, 0.0), (20.0, 35.0)],
                                  drivable=list(street.exterior.coords)[:-1], min_turn_radius_m=6.0,
                                  start_heading_rad=0.0, goal_heading_rad=math.pi / 2)


def cases():
    """(key, problem, checker, termination, seeds, smooth) for every problem."""
    paper = Termination(time_budget_s=NO_CLOCK, max_samples=4000, samples_after_first=2000)
    for path in sorted((ROOT / "scenarios" / "paper").glob("S*.json")):
        problem = load_problem(path)
        yield f"paper/{path.stem}", problem, PolygonCollisionChecker.for_problem(problem), paper, (0, 1, 2, 3, 4), True
    dubins = Termination(time_budget_s=NO_CLOCK, max_samples=3000)
    for key, problem in (("dubins/lane_change0", lane_change_problem(0)), ("dubins/lane_change1", lane_change_problem(1)),
                         ("dubins/lane_change_r8", lane_change_problem(2, 8.0)), ("dubins/turn", turn_problem())):
        yield key, problem, PolygonCollisionChecker.for_problem(problem), dubins, (0, 1, 2), False
    if LOOP_PROBLEMS.exists():
        for i, row in enumerate(json.loads(LOOP_PROBLEMS.read_text())):
            problem = problem_from_dict(row["problem"], f"loop problem {i}")
            checker = PolygonCollisionChecker(problem.bounds, problem.grown_obstacles, problem.space,
                                              cell_m=row["cell_m"])
            term = Termination(time_budget_s=NO_CLOCK, max_samples=row["max_samples"],
                               samples_after_first=row["samples_after_first"])
            yield f"loop/{row['name']}", problem, checker, term, (row["seed"], row["seed"] + 1), False


def hexes(a) -> list:
    return [[float(v).hex() for v in row] for row in np.asarray(a, dtype=float)]


def digest(result) -> str:
    if result.tree is None:
        return ""
    h = hashlib.sha256(np.ascontiguousarray(result.tree.xy).tobytes())
    h.update(np.ascontiguousarray(result.tree.parent).tobytes())
    return h.hexdigest()[:20]


def record_of(result) -> dict:
    data = result.to_dict()
    data["cost_trace"] = [c for _, c in data["cost_trace"]]
    poses = data.get("poses")
    return {"keys": list(data), "to_dict": {k: v for k, v in data.items() if k not in TIMING},
            "cost_hex": float(result.cost_m).hex(), "path_hex": hexes(result.path),
            "poses_hex": hexes(poses) if poses is not None else None, "tree": digest(result)}


def run_all(reuse: bool) -> dict:
    shared = {name: make_planner(name) for name in PLANNERS}
    out = {}
    for key, problem, checker, term, seeds, smooth in cases():
        for name in PLANNERS:
            for seed in seeds:
                planner = shared[name] if reuse else make_planner(name)
                result = plan(problem, planner, checker=checker, termination=term, seed=seed, smooth=smooth)
                out[f"{key}/{name}/{seed}"] = record_of(result)
    return out


def capture_loop(scenarios: list[str], per_scenario: int) -> int:
    """Run each scenario's closed loop (AD-RRT*, seed 1) and keep every few local problems it plans on."""
    from adrrt_sumo.scenario import load_scenario
    from adrrt_sumo.sim import closed_loop
    from adrrt_sumo.trajectory import replanner

    rows: list[dict] = []
    cell_m = replanner.ReplanParams.__dataclass_fields__["cell_m"].default  # the checker cells the loop plans with
    real_plan = replanner.plan
    for scenario in scenarios:
        seen: list[dict] = []

        def spy(problem, planner, *, checker, seed, termination, **kw):
            if len(seen) < 4 * per_scenario:
                seen.append({"problem": problem_to_dict(problem), "cell_m": cell_m, "seed": seed,
                             "max_samples": termination.max_samples,
                             "samples_after_first": termination.samples_after_first})
            return real_plan(problem, planner, checker=checker, seed=seed, termination=termination, **kw)

        replanner.plan = spy
        try:
            sc = load_scenario(ROOT / "scenarios" / f"{scenario}.toml", {"planner.time_budget_s": 10.0})
            with tempfile.TemporaryDirectory() as tmp:
                closed_loop.run_scenario(sc, Path(tmp), planner="ad-rrt-star", seed=1)
        finally:
            replanner.plan = real_plan
        for j, row in enumerate(seen[::4][:per_scenario]):
            problem_from_dict(row["problem"])  # the file must load back
            rows.append({"name": f"{scenario}{j}", **row})
    HERE.mkdir(parents=True, exist_ok=True)
    LOOP_PROBLEMS.write_text(json.dumps(rows, indent=None) + "\n")
    kin = sum(1 for r in rows if "min_turn_radius_m" in r["problem"])
    print(f"captured {len(rows)} local problems ({kin} with a turning radius) to {LOOP_PROBLEMS}")
    return 0


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--record", metavar="FILE", help="write the runs to FILE instead of comparing")
    parser.add_argument("--reference", default=str(REFERENCE))
    parser.add_argument("--reuse", action="store_true", help="one planner instance per planner for every run")
    parser.add_argument("--capture-loop", action="store_true", help="write loop_problems.json (runs SUMO)")
    args = parser.parse_args()
    if args.capture_loop:
        return capture_loop(["arterial_overtake", "grid_three_turns"], 4)
    t0 = time.perf_counter()
    got = run_all(args.reuse)
    print(f"# {len(got)} runs in {time.perf_counter() - t0:.0f} s{' (one instance per planner)' if args.reuse else ''}")
    if args.record:
        Path(args.record).parent.mkdir(parents=True, exist_ok=True)
        Path(args.record).write_text(json.dumps(got, indent=0) + "\n")
        print(f"recorded {len(got)} runs to {args.record}")
        return 0
    reference = json.loads(Path(args.reference).read_text())
    differing = 0
    for key in sorted(set(reference) | set(got)):
        ref, row = reference.get(key), got.get(key)
        if ref is None or row is None:
            print(f"{key}: {'not in the reference' if ref is None else 'missing from this run'}")
            differing += 1
            continue
        diffs = [k for k in ref if ref[k] != row.get(k)]
        diffs += [f"to_dict.{k}" for k in ref["to_dict"] if ref["to_dict"][k] != row["to_dict"].get(k)]
        if diffs:
            differing += 1
            print(f"{key}: differs in {', '.join(diffs)}")
    print(f"{len(reference) - differing} of {len(reference)} runs identical to the reference")
    return 1 if differing else 0


if __name__ == "__main__":
    sys.exit(main())
