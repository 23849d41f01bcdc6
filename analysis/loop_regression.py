"""Same loop, same results: every shipped scenario for seeds 1-5 (our planner and SUMO's driver), compared
field by field with a recorded reference.

Usage::

    python analysis/loop_regression.py --record analysis/loop_regression/reference.json   # before a change
    python analysis/loop_regression.py                                                     # after it: compare

Plans are capped by samples only here (``planner.time_budget_s`` raised to 10 s), so a loaded machine
cannot change a seed's run; the timing fields (wall times, planning times, the loop's ``wall_*`` breakdown) are left out of the comparison.
Exit code 1 when any run differs, with every differing field printed.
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
DRIVERS = ["ad-rrt-star", "rrt-star", "sumo"]
TIMING = {"wall_time_s", "ego_wall_time_s", "planning_time_p50_ms", "planning_time_p95_ms", "planning_time_max_ms",
          "plans_time_capped"}
REFERENCE = ROOT / "analysis" / "loop_regression" / "reference.json"


def one(scenario: str, driver: str, seed: int, out: Path) -> dict:
    run_dir = out / f"{scenario}-{driver}-seed{seed}"
    (run_dir / "summary.json").unlink(missing_ok=True)
    launch_run([str(ROOT / "scenarios" / f"{scenario}.toml"), "--planner", driver, "--seed", str(seed),
                "--set", "planner.time_budget_s=10.0", "--out", str(run_dir), "--force"], run_dir, timeout_s=1800.0)
    try:
        summary = json.loads((run_dir / "summary.json").read_text())
    except (OSError, json.JSONDecodeError) as exc:
        summary = {"outcome": "error", "reason": f"no summary: {exc}"}
    return {k: v for k, v in summary.items() if k not in TIMING and not k.startswith("wall_")}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--record", metavar="FILE", help="write the summaries to FILE instead of comparing")
    parser.add_argument("--reference", default=str(REFERENCE))
    parser.add_argument("--seeds", type=int, default=5)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--scenarios", nargs="+", default=SCENARIOS)
    parser.add_argument("--out", default=str(ROOT / "results" / "loop_regression"))
    args = parser.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    print(f"# {describe('eclipse-sumo', 'libsumo', 'numba')}")
    print(f"# python analysis/loop_regression.py {' '.join(sys.argv[1:])}")
    jobs = [(sc, d, seed) for sc in args.scenarios for d in DRIVERS for seed in range(1, args.seeds + 1)]
    with ThreadPoolExecutor(args.workers) as pool:
        results = list(pool.map(lambda j: one(*j, out), jobs))
    got = {f"{sc}/{d}/{seed}": r for (sc, d, seed), r in zip(jobs, results)}
    if args.record:
        Path(args.record).parent.mkdir(parents=True, exist_ok=True)
        Path(args.record).write_text(json.dumps(got, indent=1, sort_keys=True) + "\n")
        print(f"recorded {len(got)} runs to {args.record}")
        return 0
    reference = json.loads(Path(args.reference).read_text())
    differing = 0
    for key, row in got.items():
        ref = reference.get(key)
        if ref is None:
            print(f"{key}: not in the reference")
            differing += 1
            continue
        # fields added since the reference was recorded are not compared; removed ones are
        diffs = {k: (ref.get(k), row.get(k)) for k in sorted(ref) if ref.get(k) != row.get(k)}
        if diffs:
            differing += 1
            print(f"{key}: " + "; ".join(f"{k} {a!r} -> {b!r}" for k, a, b in
                                         ((k, *v) for k, v in diffs.items()))[:2000])
    print(f"{len(got) - differing} of {len(got)} runs identical to the reference (all fields but timing)")
    return 1 if differing else 0


if __name__ == "__main__":
    sys.exit(main())
