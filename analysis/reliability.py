"""Reliability of the closed loop: every shipped scenario over many seeds, each run in its own process
(forked from a warm server, as in sweeps: ``adrrt_sumo.sweep.launch``).

Usage: ``python analysis/reliability.py [--seeds 20] [--workers 2] [--planner ad-rrt-star] [--out results/reliability]``

Prints per scenario: runs, arrivals, collisions (SUMO-reported and own check), outcomes of the runs that
did not arrive with their reasons, and mean travel time; writes every run's summary under ``--out``.
"""

from __future__ import annotations

import argparse
import json
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from adrrt_sumo.sweep.launch import launch_run  # noqa: E402
from analysis.machine import describe  # noqa: E402

SCENARIOS = ["arterial_overtake", "arterial_left_turn", "grid_three_turns", "grid_dense", "drt_trip"]


def one(scenario: str, seed: int, planner: str, out: Path) -> dict:
    run_dir = out / f"{scenario}-{planner}-seed{seed}"
    (run_dir / "summary.json").unlink(missing_ok=True)
    launch_run([str(ROOT / "scenarios" / f"{scenario}.toml"), "--planner", planner, "--seed", str(seed),
                "--out", str(run_dir), "--force"], run_dir, timeout_s=1800.0)
    try:
        return json.loads((run_dir / "summary.json").read_text())
    except (OSError, json.JSONDecodeError) as exc:
        return {"scenario": scenario, "seed": seed, "outcome": "error", "reason": f"no summary: {exc}"}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=20)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--planner", default="ad-rrt-star")
    parser.add_argument("--scenarios", nargs="+", default=SCENARIOS)
    parser.add_argument("--out", default=str(ROOT / "results" / "reliability"))
    args = parser.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    print(f"# {describe('eclipse-sumo', 'libsumo', 'numba')}")
    print(f"# python analysis/reliability.py --seeds {args.seeds} --workers {args.workers} --planner {args.planner}"
          f" --scenarios {' '.join(args.scenarios)}")
    jobs = [(sc, seed) for sc in args.scenarios for seed in range(1, args.seeds + 1)]
    with ThreadPoolExecutor(args.workers) as pool:
        results = list(pool.map(lambda j: one(j[0], j[1], args.planner, out), jobs))
    total_runs = total_arrived = total_coll = 0
    for sc in args.scenarios:
        rows = [r for (s, _), r in zip(jobs, results) if s == sc]
        arrived = [r for r in rows if r.get("outcome") == "arrived"]
        coll_sumo = sum(r.get("collisions_sumo", 0) for r in rows)
        coll_own = sum(r.get("collisions_own", 0) for r in rows)
        tt = [r["travel_time_s"] for r in arrived if r.get("travel_time_s") is not None]
        p95 = [r["planning_time_p95_ms"] for r in rows if r.get("planning_time_p95_ms") is not None]
        print(f"{sc:<20} runs {len(rows):>3}  arrived {len(arrived):>3}  collisions sumo {coll_sumo} own {coll_own}"
              f"  mean travel {sum(tt) / len(tt) if tt else float('nan'):7.1f} s"
              f"  planning p95 max {max(p95) if p95 else float('nan'):.1f} ms")
        for (s, seed), r in zip(jobs, results):
            if s == sc and (r.get("outcome") != "arrived" or r.get("collisions_sumo") or r.get("collisions_own")):
                print(f"    seed {seed}: {r.get('outcome')} {r.get('reason', '')} "
                      f"{json.dumps(r.get('collision_events', []))[:300]}")
        total_runs += len(rows)
        total_arrived += len(arrived)
        total_coll += coll_sumo + coll_own
    print(f"total: {total_arrived}/{total_runs} arrived ({100 * total_arrived / max(total_runs, 1):.1f} %), "
          f"{total_coll} ego collisions")


if __name__ == "__main__":
    main()
