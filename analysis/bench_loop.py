"""Closed-loop speed with dense traffic: wall time per simulated second of the whole loop (SUMO steps,
context queries, planning at >= 5 Hz, write-back) beside bare SUMO stepping the same traffic.

Usage: ``python analysis/bench_loop.py [--density 450] [--seed 1] [--planner ad-rrt-star] [--rounds 2]``

Both run on the default grid from the same generated route file, each in its own process (libsumo: one
simulation per process). By default the two run at the same time, one per core, so that both see the same
machine (on a shared host, load drifts within minutes: sequential runs of bare SUMO alone varied 0.17-0.31 s
per simulated second within ten minutes); ``--sequential`` runs them one after the other in rounds of
alternating order instead. The interval timed is the ego's trip (it departs at 300 s,
when the network has filled up); bare SUMO is timed over the same simulated interval.
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import textwrap
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from analysis.machine import describe  # noqa: E402

BARE = textwrap.dedent("""
    import json, sys, time
    from adrrt_sumo.network.catalog import resolve_network
    from adrrt_sumo.sim.session import SumoSession
    routes, t0, t1 = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
    with SumoSession(resolve_network("grid"), route_files=[routes], step_length_s=0.1, seed=int(sys.argv[4])) as session:
        traci = session.traci
        while traci.simulation.getTime() < t0:
            traci.simulationStep()
        n, wall = 0, time.perf_counter()
        while traci.simulation.getTime() < t1:
            traci.simulationStep()
            n += traci.vehicle.getIDCount()
        wall = time.perf_counter() - wall
        steps = round((t1 - t0) / 0.1)
    print(json.dumps({"wall_s": wall, "sim_s": t1 - t0, "vehicles_mean": n / max(steps, 1)}))
""")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--density", type=float, default=450.0, help="veh/h/km (randomTrips insertion density)")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--planner", default="ad-rrt-star")
    parser.add_argument("--rounds", type=int, default=2, help="rounds of loop and bare SUMO, in alternating order")
    parser.add_argument("--sequential", action="store_true",
                        help="one after the other (alternating order) instead of at the same time")
    parser.add_argument("--out", default=str(ROOT / "results" / "bench_loop"))
    args = parser.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    scenario = out / "dense.toml"
    scenario.write_text(textwrap.dedent(f"""
        name = "bench-loop-dense"
        net = "grid"
        duration_s = 700.0
        seed = {args.seed}
        [ego]
        from = "A1B1"
        to = "C2C1"
        depart_s = 300.0
        [traffic]
        density_veh_per_h_per_km = {args.density}
        end_s = 700.0
    """))
    print(f"# {describe('eclipse-sumo', 'libsumo', 'numba')}")
    print(f"# python analysis/bench_loop.py --density {args.density:g} --seed {args.seed} --planner {args.planner} "
          f"--rounds {args.rounds}{' --sequential' if args.sequential else ''}")
    t = time.perf_counter()
    run_dir = out / "loop"

    def start_loop() -> subprocess.Popen:
        return subprocess.Popen([sys.executable, "-m", "adrrt_sumo.cli", "run", str(scenario), "--planner",
                                 args.planner, "--seed", str(args.seed), "--out", str(run_dir), "--force"],
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)

    def loop_result(proc: subprocess.Popen) -> dict:
        proc.wait()
        return json.loads((run_dir / "summary.json").read_text())

    def start_bare(t1: float) -> subprocess.Popen:
        return subprocess.Popen([sys.executable, "-c", BARE, str(routes), "300.0", str(t1), str(args.seed)],
                                stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)

    def bare_result(proc: subprocess.Popen) -> dict:
        stdout, _ = proc.communicate()
        if proc.returncode != 0:
            raise SystemExit(f"bare SUMO failed (exit {proc.returncode})")
        return json.loads(stdout.strip().splitlines()[-1])

    summary = loop_result(start_loop())  # the first run writes the route file both use
    routes = out / "background.rou.xml"
    routes.write_bytes((run_dir / "background.rou.xml").read_bytes())  # the loop's reruns replace theirs
    t1 = 300.0 + summary["ego_sim_time_s"]
    ratios = []
    for rnd in range(args.rounds):
        if not args.sequential:  # both at once: same machine, same moment
            lp, bp = start_loop(), start_bare(t1)
            summary, b = loop_result(lp), bare_result(bp)
        elif rnd % 2 == 0:  # loop first, then bare SUMO
            summary = loop_result(start_loop())
            b = bare_result(start_bare(t1))
        else:  # bare SUMO first, then the loop
            b = bare_result(start_bare(t1))
            summary = loop_result(start_loop())
        loop_per_s = summary["ego_wall_time_s"] / max(summary["ego_sim_time_s"], 1e-9)
        bare_per_s = b["wall_s"] / max(b["sim_s"], 1e-9)
        ratios.append(loop_per_s / bare_per_s)
        order = "at the same time" if not args.sequential else ("loop, then bare" if rnd % 2 == 0 else
                                                                 "bare, then loop")
        print(f"round {rnd + 1} ({order}): "
              f"loop {loop_per_s:.4f} s per simulated second, bare SUMO {bare_per_s:.4f}; loop / bare {ratios[-1]:.2f}")
    print(f"vehicles in the network (mean over the trip): loop {summary['vehicles_mean']:.0f}, bare "
          f"{b['vehicles_mean']:.0f}")
    print(f"trip: {summary['outcome']}, {summary['ego_sim_time_s']:.1f} s simulated, collisions sumo "
          f"{summary['collisions_sumo']} own {summary['collisions_own']}")
    print(f"loop / bare over {len(ratios)} round(s): median {statistics.median(ratios):.2f} "
          f"(min {min(ratios):.2f}, max {max(ratios):.2f}); target <= 1.3")
    stages = {k[5:-2]: v for k, v in summary.items() if k.startswith("wall_") and k != "wall_time_s"}
    total = sum(stages.values())
    print("where the last loop's time went over the trip: " + ", ".join(
        f"{name.replace('_', ' ')} {v:.2f} s ({100 * v / max(total, 1e-9):.0f} %)" for name, v in stages.items()))
    ours = total - stages.get("sumo_step", 0.0)
    steps = max(round(summary["ego_sim_time_s"] / 0.1), 1)
    print(f"the loop's own work: {1000 * ours / steps:.2f} ms per step; SUMO's step inside the loop "
          f"{stages.get('sumo_step', 0.0) / max(summary['ego_sim_time_s'], 1e-9):.4f} s per simulated second "
          f"(bare, last round: {bare_per_s:.4f})")
    print(f"planning: {summary['replans']} plans, p50 {summary['planning_time_p50_ms']} ms, "
          f"p95 {summary['planning_time_p95_ms']} ms, max {summary['planning_time_max_ms']} ms")
    print(f"(whole benchmark {time.perf_counter() - t:.0f} s wall)")


if __name__ == "__main__":
    main()
