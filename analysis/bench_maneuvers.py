"""Driveable maneuvers, measured on the poses written to SUMO: every shipped scenario and the real-network
trips in ``analysis/maneuvers/trips/`` (A10KW, bs3d, DRT from the SUMO wheel), over seeds, for our
planners and SUMO's driver on the same trip and traffic.

Usage: ``python analysis/bench_maneuvers.py [--seeds 10] [--workers 2] [--drivers ad-rrt-star rrt-star sumo]
[--trips NAME ...] [--set KEY=VALUE ...]`` (``--set`` overrides scenario keys for our planners, e.g.
``ego.max_lat_accel_mps2=5.5``, the lateral acceleration netconvert gives SUMO's drivers in junctions)

Per trip and driver: runs arrived, collisions by each check (SUMO's, our exact overlap), the driven
lateral acceleration (max over the seeds; median of the per-run p95), the smallest driven turn radius,
the median per-run jerk p95, the median travel time and its ratio to SUMO's driver's median on the same
trip, replans kept for each reason (share of all replans), planning p95 (median and max over the runs),
the tracker's largest offset from its path, and the turns on the route tighter than the ego can take.
Plans are capped by samples (``planner.time_budget_s`` raised to 10 s), so a loaded machine cannot change
a seed's run; the planning times are the wall clock of this machine. Writes
``analysis/maneuvers/maneuvers.md`` (with the command, machine and seeds) and ``runs.csv``.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from adrrt_sumo.sweep.launch import launch_run  # noqa: E402
from analysis.machine import describe  # noqa: E402

SHIPPED = ["grid_three_turns", "grid_dense", "arterial_overtake", "arterial_left_turn", "drt_trip"]
TRIPS_DIR = ROOT / "analysis" / "maneuvers" / "trips"
OUT = ROOT / "analysis" / "maneuvers"
REASONS = ("too_sharp", "too_late", "no_solution", "blocked_ends", "no_free_region")


def scenario_files() -> list[tuple[str, Path]]:
    out = [(name, ROOT / "scenarios" / f"{name}.toml") for name in SHIPPED]
    out += [(p.stem, p) for p in sorted(TRIPS_DIR.glob("*.toml"))]
    return out


def one(name: str, path: Path, driver: str, seed: int, runs_dir: Path, overrides: tuple[str, ...] = (),
        reuse: tuple[str, ...] = ()) -> dict:
    run_dir = runs_dir / f"{name}-{driver}-seed{seed}"
    if driver in reuse and (run_dir / "summary.json").is_file():
        return {"trip": name, "driver": driver, "seed": seed, **json.loads((run_dir / "summary.json").read_text())}
    (run_dir / "summary.json").unlink(missing_ok=True)
    sets = [a for kv in overrides for a in ("--set", kv)] if driver != "sumo" else []
    launch_run([str(path), "--planner", driver, "--seed", str(seed), "--set", "planner.time_budget_s=10.0", *sets,
                "--out", str(run_dir), "--force"], run_dir, timeout_s=1800.0)
    try:
        summary = json.loads((run_dir / "summary.json").read_text())
    except (OSError, json.JSONDecodeError) as exc:
        summary = {"outcome": "error", "reason": f"no summary: {exc}"}
    return {"trip": name, "driver": driver, "seed": seed, **summary}


def _median(values):
    values = [v for v in values if v is not None]
    return statistics.median(values) if values else None


def _fmt(v, digits=2):
    return "-" if v is None else f"{v:.{digits}f}"


def table(rows: list[dict], limits: dict[str, tuple[float, float]]) -> list[str]:
    lines = ["| trip | driver | arrived | collisions SUMO / ours | lat. accel max (p95 median) m/s2 | limit | "
             "min radius m | limit | jerk p95 m/s3 | travel s (x SUMO's) | kept: too sharp / too late / unsolved / "
             "blocked ends / no region | planning p95 ms (median, max) | off path max m | tight turns |",
             "|" + "---|" * 14]
    trips = list(dict.fromkeys(r["trip"] for r in rows))
    drivers = list(dict.fromkeys(r["driver"] for r in rows))
    for trip in trips:
        sumo_tt = _median([r.get("travel_time_s") for r in rows if r["trip"] == trip and r["driver"] == "sumo"])
        for driver in drivers:
            rs = [r for r in rows if r["trip"] == trip and r["driver"] == driver]
            if not rs:
                continue
            arrived = sum(1 for r in rs if r.get("outcome") == "arrived")
            lat_max = max((r["max_lat_accel_mps2"] for r in rs if r.get("max_lat_accel_mps2") is not None), default=None)
            radius = min((r["min_turn_radius_m"] for r in rs if r.get("min_turn_radius_m") is not None), default=None)
            tt = _median([r.get("travel_time_s") for r in rs])
            ratio = f" ({tt / sumo_tt:.2f})" if tt is not None and sumo_tt else ""
            replans = sum(r.get("replans", 0) for r in rs)
            kept = " / ".join(f"{sum(r.get('replans_' + k, 0) for r in rs)}" for k in REASONS)
            sharp = sum(r.get("replans_too_sharp", 0) + r.get("replans_too_late", 0) for r in rs)
            kept += f" of {replans}" + (f" ({sharp / replans:.1%} too sharp or too late)" if replans else "")
            p95 = [r.get("planning_time_p95_ms") for r in rs if r.get("planning_time_p95_ms") is not None]
            off = max((r["max_tracking_error_m"] for r in rs if r.get("max_tracking_error_m") is not None), default=None)
            lat_limit, radius_limit = limits[trip]
            lines.append(
                f"| {trip} | {driver} | {arrived}/{len(rs)} | {sum(r.get('collisions_sumo', 0) for r in rs)} / "
                f"{sum(r.get('collisions_own', 0) for r in rs)} | {_fmt(lat_max)} "
                f"({_fmt(_median([r.get('p95_lat_accel_mps2') for r in rs]))}) | {lat_limit:g} | {_fmt(radius)} | "
                f"{radius_limit:g} | {_fmt(_median([r.get('p95_abs_jerk_mps3') for r in rs]))} | {_fmt(tt, 1)}{ratio} | "
                f"{kept if driver != 'sumo' else '-'} | "
                f"{_fmt(_median(p95), 1) + ', ' + _fmt(max(p95), 1) if p95 else '-'} | {_fmt(off)} | "
                f"{rs[0].get('tight_turns_on_route', 0) if driver != 'sumo' else '-'} |")
    return lines


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=10)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--drivers", nargs="+", default=["ad-rrt-star", "rrt-star", "sumo"])
    parser.add_argument("--trips", nargs="+", help="only these (file stems)")
    parser.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE",
                        help="a scenario key for our planners' runs (repeatable)")
    parser.add_argument("--reuse", nargs="*", default=[], metavar="DRIVER",
                        help="read these drivers' runs already in the runs folder instead of running them again "
                             "(e.g. sumo, when only our planner changed)")
    parser.add_argument("--out", default=str(OUT))
    args = parser.parse_args()
    from adrrt_sumo.scenario import load_scenario

    out = Path(args.out)
    runs_dir = ROOT / "results" / ("bench_maneuvers" + ("-" + "-".join(args.overrides) if args.overrides else ""))
    runs_dir.mkdir(parents=True, exist_ok=True)
    trips = [(n, p) for n, p in scenario_files() if not args.trips or n in args.trips]
    from adrrt_sumo.scenario import parse_override

    def ego_limits(p):
        ego = load_scenario(p, dict(parse_override(kv) for kv in args.overrides)).ego
        return ego.max_lat_accel_mps2, ego.min_turn_radius_m

    limits = {n: ego_limits(p) for n, p in trips}
    header = [f"# {describe('eclipse-sumo', 'libsumo', 'numba')}",
              f"# python analysis/bench_maneuvers.py {' '.join(sys.argv[1:])}".rstrip(),
              f"# seeds 1-{args.seeds}, drivers {', '.join(args.drivers)}"
              + (f", our planners with {', '.join(args.overrides)}" if args.overrides else "")]
    print("\n".join(header), flush=True)
    jobs = [(n, p, d, s) for n, p in trips for d in args.drivers for s in range(1, args.seeds + 1)]
    t0 = time.perf_counter()
    with ThreadPoolExecutor(args.workers) as pool:
        rows = list(pool.map(lambda j: one(*j, runs_dir, tuple(args.overrides), tuple(args.reuse)), jobs))
    lines = table(rows, limits)
    print("\n".join(lines))
    failed = [f"{r['trip']} {r['driver']} seed {r['seed']}: {r.get('outcome')} ({r.get('reason', '')})"
              for r in rows if r.get("outcome") != "arrived"]
    footer = [f"\n{len(rows)} runs in {time.perf_counter() - t0:.0f} s."]
    if failed:
        footer += ["", "Runs that did not arrive:", ""] + [f"- {f}" for f in failed]
    print("\n".join(footer))
    out.mkdir(parents=True, exist_ok=True)
    (out / "maneuvers.md").write_text("\n".join(["# Driveable maneuvers (analysis/bench_maneuvers.py)", "",
                                                 *[h.lstrip("# ") + "  " for h in header], "", *lines, *footer]) + "\n")
    import pandas as pd

    pd.DataFrame(rows).drop(columns=["collision_events"], errors="ignore").to_csv(out / "runs.csv", index=False)
    return 0


if __name__ == "__main__":
    sys.exit(main())
