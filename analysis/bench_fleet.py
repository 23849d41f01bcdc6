"""Fleet speed: wall time per simulated second against the number of automated vehicles, beside SUMO alone.

Usage: ``python analysis/bench_fleet.py [--counts 1 5 20 50] [--seed 1] [--rounds 1] [--planner ad-rrt-star]
[--replan clock [on-change]]``

With two replan rules (``[planner] replan``) each count runs under both in the same round, one after the
other, and each rule gets its own report (``bench_fleet-<rule>.md``), so the two are measured side by side.

The default grid at the demo's density (15 veh/h/km, inserted for 300 s: 55 vehicles at seed 1), run until
the demand is done. Each configuration runs as ``adrrt run`` of a fleet scenario with ``count = N`` in its
own process (libsumo: one simulation per process), one after the other, rounds in alternating order so
that drifting load on a shared host hits every count alike; the median round is reported. Beside them:

- ``SUMO alone``: the same fleet run with ``count = 0``: SUMO with the same options and outputs (tripinfo,
  SSM on every vehicle, collisions) and the fleet loop's per-step reads, no automated vehicle;
- ``bare SUMO``: libsumo stepping the same route file with no outputs at all (the floor).

The loop's wall time is SUMO's steps plus every automated vehicle's step (perception, planning, control,
write-back), per simulated second; its ratio to SUMO alone is the target's measure (20 vehicles at no more
than 3x), and the cost per automated vehicle-step says whether the cost grows linearly with the count.
Writes ``analysis/fleet/bench_fleet.{json,md}``.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import textwrap
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from analysis.machine import describe  # noqa: E402

SCENARIO = textwrap.dedent("""
    name = "bench-fleet"
    net = "grid"
    duration_s = 900.0
    seed = {seed}
    [automated]
    count = {count}
    [traffic]
    density_veh_per_h_per_km = 15.0
    end_s = 300.0
    [planner]
    replan = "{replan}"
""")

BARE = textwrap.dedent("""
    import json, sys, time
    from adrrt_sumo.network.catalog import resolve_network
    from adrrt_sumo.sim.session import SumoSession
    with SumoSession(resolve_network("grid"), route_files=[sys.argv[1]], step_length_s=0.1, seed=int(sys.argv[2]),
                     end_s=float(sys.argv[3])) as session:
        traci = session.traci
        wall = time.perf_counter()
        while traci.simulation.getMinExpectedNumber() > 0:
            traci.simulationStep()
        wall = time.perf_counter() - wall
        print(json.dumps({"wall_s": wall, "sim_s": traci.simulation.getTime()}))
""")

STAGES = ("perception", "planning", "collision_check", "speed_control", "write_back")


def fleet_run(out: Path, count: int, seed: int, planner: str, replan: str = "clock") -> dict:
    run_dir = out / f"count{count}"
    run_dir.mkdir(parents=True, exist_ok=True)
    scenario = run_dir / "scenario.toml"
    scenario.write_text(SCENARIO.format(seed=seed, count=count, replan=replan))
    t0 = time.perf_counter()
    done = subprocess.run([sys.executable, "-m", "adrrt_sumo.sim.command", str(scenario), "--planner", planner,
                           "--out", str(run_dir / "run"), "--force"], capture_output=True, text=True)
    process_s = time.perf_counter() - t0
    summary = json.loads((run_dir / "run" / "summary.json").read_text())
    if done.returncode not in (0, 1) or summary["outcome"] == "error":
        raise SystemExit(f"count {count}: {summary['reason'] or done.stderr[-400:]}")
    stages = dict.fromkeys(STAGES, 0.0)
    for v in summary["vehicles"]:
        for st in STAGES:
            stages[st] += v[f"wall_{st}_s"]
    loop_s = summary["wall_sumo_step_s"] + summary["wall_automated_s"]
    return {"count": count, "automated": summary["automated"], "at_once": summary["max_automated_at_once"],
            "outcome": summary["outcome"], "collisions": summary["collisions"],
            "automated_arrived": summary["automated_arrived"], "sim_s": summary["sim_time_s"],
            "loop_ms_per_sim_s": 1000 * loop_s / summary["sim_time_s"],
            "sumo_ms_per_sim_s": 1000 * summary["wall_sumo_step_s"] / summary["sim_time_s"],
            "automated_steps": summary["automated_steps"],
            "ms_per_automated_step": (1000 * summary["wall_automated_s"] / summary["automated_steps"]
                                      if summary["automated_steps"] else None),
            "stages_ms_per_automated_step": {st: 1000 * s / summary["automated_steps"] for st, s in stages.items()}
            if summary["automated_steps"] else {},
            "replans": summary["av_replans"], "planning_p95_ms_worst": summary["av_planning_time_p95_ms"],
            "plans_time_capped": summary["av_plans_time_capped"], "process_s": process_s,
            "routes": str(run_dir / "run" / "background.rou.xml")}


def bare_run(routes: str, seed: int) -> dict:
    done = subprocess.run([sys.executable, "-c", BARE, routes, str(seed), "901"], capture_output=True, text=True,
                          check=True)
    r = json.loads(done.stdout)
    return {"loop_ms_per_sim_s": 1000 * r["wall_s"] / r["sim_s"], "sim_s": r["sim_s"]}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--counts", type=int, nargs="+", default=[1, 5, 20, 50])
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--rounds", type=int, default=1)
    parser.add_argument("--planner", default="ad-rrt-star")
    parser.add_argument("--replan", nargs="+", default=["clock"], choices=["clock", "on-change"])
    parser.add_argument("--out", default=str(ROOT / "results" / "bench_fleet"))
    parser.add_argument("--report", default=str(ROOT / "analysis" / "fleet"))
    parser.add_argument("--report-only", action="store_true", help="rebuild the report from its bench_fleet.json")
    args = parser.parse_args()
    report = Path(args.report)
    if args.report_only:
        saved = json.loads((report / "bench_fleet.json").read_text())
        for key in ("counts", "seed", "rounds", "planner"):
            setattr(args, key, saved["args"][key])
        args.replan = saved["args"].get("replan", ["clock"])[:1]
        rounds = [{(k if k == "bare" else int(k)): v for k, v in r.items()} for r in saved["rounds"]]
        write_report(args, rounds, saved["elapsed_s"], args.replan[0])
        return
    out = Path(args.out)
    order = [0, *args.counts]
    rounds: dict[str, list[dict]] = {rule: [] for rule in args.replan}
    t_start = time.perf_counter()
    for k in range(args.rounds):
        res = {rule: {} for rule in args.replan}
        for count in (order if k % 2 == 0 else order[::-1]):
            for rule in (args.replan if count else args.replan[:1]):  # no automated vehicle: no rule to compare
                r = res[rule][count] = fleet_run(out / f"round{k}" / rule, count, args.seed, args.planner, rule)
                print(f"round {k + 1}: {rule}: count {count}: {r['loop_ms_per_sim_s']:.1f} ms per simulated s "
                      f"({r['automated']} automated, {r['outcome']})", flush=True)
        bare = bare_run(res[args.replan[0]][0]["routes"], args.seed)
        for rule in args.replan:
            res[rule][0] = res[args.replan[0]][0]
            res[rule]["bare"] = bare
            rounds[rule].append(res[rule])
    for rule in args.replan:
        write_report(args, rounds[rule], time.perf_counter() - t_start, rule)


def write_report(args, rounds: list[dict], elapsed_s: float, rule: str = "clock") -> None:
    order = [0, *args.counts]
    med = {}
    for key in [*order, "bare"]:
        runs = sorted((r[key] for r in rounds), key=lambda r: r["loop_ms_per_sim_s"])
        med[key] = runs[len(runs) // 2]
    base = med[0]["loop_ms_per_sim_s"]
    first = med[args.counts[0]]["ms_per_automated_step"]
    lines = ["# Fleet speed: wall time per simulated second against the number of automated vehicles", "",
             f"Command: `python analysis/bench_fleet.py --counts {' '.join(map(str, args.counts))} --seed {args.seed} "
             f"--rounds {args.rounds} --planner {args.planner} --replan {' '.join(args.replan)}` ({elapsed_s:.0f} s); "
             f"this table: replan = \"{rule}\"", "",
             f"Machine: {describe('eclipse-sumo', 'libsumo', 'numba', 'numpy')}", "",
             "The default grid at the demo's density (15 veh/h/km inserted for 300 s), run until the demand is "
             f"done; the median of {args.rounds} round(s) in alternating order. Loop = SUMO's steps + every "
             "automated vehicle's step. SUMO alone = the same run with no automated vehicle (same outputs); "
             "bare SUMO = libsumo stepping the route file with no outputs.", "",
             "| automated (asked) | driven | at once | arrived | collisions | simulated s | loop ms per simulated s "
             "| its range over the rounds | x SUMO alone | SUMO's part ms/s | ms per automated vehicle-step "
             "| x the first count's | replans | planning p95 ms (worst) |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]

    def spread(key) -> str:
        v = [r[key]["loop_ms_per_sim_s"] for r in rounds]
        return f"{min(v):.2f}-{max(v):.2f}"

    b = med["bare"]
    lines.append(f"| bare SUMO | - | - | - | - | {b['sim_s']:.1f} | {b['loop_ms_per_sim_s']:.2f} | {spread('bare')} | "
                 f"{b['loop_ms_per_sim_s'] / base:.2f} | - | - | - | - | - |")
    for count in order:
        r = med[count]
        per = r["ms_per_automated_step"]
        lines.append(
            f"| {'0 (SUMO alone)' if count == 0 else count} | {r['automated']} | {r['at_once']} | "
            f"{r['automated_arrived']} | {r['collisions']} | {r['sim_s']:.1f} | {r['loop_ms_per_sim_s']:.2f} | "
            f"{spread(count)} | {r['loop_ms_per_sim_s'] / base:.2f} | {r['sumo_ms_per_sim_s']:.2f} | "
            f"{'-' if per is None else f'{per:.3f}'} | {'-' if per is None else f'{per / first:.2f}'} | "
            f"{r['replans']} | {'-' if r['planning_p95_ms_worst'] is None else r['planning_p95_ms_worst']} |")
    lines += ["", "Where an automated vehicle-step's time goes (ms):", "",
              "| automated | " + " | ".join(STAGES) + " |", "|---|" + "---|" * len(STAGES)]
    for count in args.counts:
        st = med[count]["stages_ms_per_automated_step"]
        lines.append(f"| {count} | " + " | ".join(f"{st.get(s, 0.0):.3f}" for s in STAGES) + " |")
    target = med.get(20)
    if target is not None:
        ratio = target["loop_ms_per_sim_s"] / base
        lines += ["", f"**Target (20 automated at no more than 3x SUMO alone): {'met' if ratio <= 3 else 'not met'}**, "
                      f"{ratio:.1f}x."]
    per = [med[c]["ms_per_automated_step"] for c in args.counts if med[c]["ms_per_automated_step"]]
    if per:
        lines += [f"**Cost per automated vehicle-step** from {args.counts[0]} to {args.counts[-1]} vehicles: "
                  f"{min(per):.3f}-{max(per):.3f} ms ({max(per) / per[0]:.2f}x the first count's at most): the cost "
                  f"grows {'at most linearly' if max(per) / per[0] <= 1.25 else 'faster than linearly'} with the count."]
    report = Path(args.report)
    report.mkdir(parents=True, exist_ok=True)
    name = "bench_fleet" if args.replan == ["clock"] else f"bench_fleet-{rule}"
    (report / f"{name}.json").write_text(json.dumps({"args": vars(args), "elapsed_s": elapsed_s, "rounds": rounds,
                                                         "median": {str(k): v for k, v in med.items()}},
                                                        indent=1, default=str) + "\n")
    (report / f"{name}.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
