"""``adrrt run``: its arguments and what it does, importable without the rest of the CLI (a sweep's run
processes start here: ``python -m adrrt_sumo.sim.command SCENARIO.toml ...`` is ``adrrt run ...``)."""

from __future__ import annotations

import argparse
import os
import sys
from collections.abc import Sequence

from adrrt_sumo.errors import run_guarded

__all__ = ["RUN_DESCRIPTION", "add_run_arguments", "run_command", "main"]

RUN_DESCRIPTION = "Exit code 0: arrived without collision; 1: not; 2: bad input."


def add_run_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("scenario", metavar="SCENARIO.toml")
    p.add_argument("--planner", help="ad-rrt-star, rrt-star, or sumo (SUMO's own driver)")
    p.add_argument("--seed", type=int)
    p.add_argument("--out", metavar="DIR", help="output folder (default results/NAME-PLANNER-seedK)")
    p.add_argument("--baseline", action="store_true", help="also drive the trip with SUMO's own driver")
    p.add_argument("--set", action="append", metavar="KEY=VALUE",
                   help="override a scenario key (dotted, value as TOML), e.g. --set planner.lookahead_m=30")


def _print_summary(summary, out_dir) -> None:
    s = summary
    print(f"{s.scenario} [{s.driver}, seed {s.seed}]: {s.outcome}{' (' + s.reason + ')' if s.reason else ''}")
    if s.travel_time_s is not None:
        print(f"travel time {s.travel_time_s:.1f} s, distance {s.distance_m:.1f} m of {s.route_length_m:.1f} m")
    print(f"lane changes {s.lane_changes}, turns {s.turns_made}/{s.turns_on_route}, collisions sumo {s.collisions_sumo}"
          f" own {s.collisions_own}, min gap {s.min_gap_m if s.min_gap_m is not None else '-'} m, "
          f"min TTC {s.min_ttc_s if s.min_ttc_s is not None else '-'} s")
    if s.replans:
        kept = ", ".join(f"{getattr(s, 'replans_' + key)} {label}" for key, label in (
            ("too_sharp", "too sharp to drive"), ("no_solution", "unsolved"), ("blocked_ends", "start/goal blocked"),
            ("no_free_region", "no free region")) if getattr(s, "replans_" + key))
        print(f"replans {s.replans} ({s.replans_failed} kept the previous path{': ' + kept if kept else ''}), "
              f"planning p50 {s.planning_time_p50_ms} ms "
              f"p95 {s.planning_time_p95_ms} ms max {s.planning_time_max_ms} ms, nodes/plan {s.nodes_per_plan_mean}")
    print(f"{s.sim_time_s:.1f} s simulated in {s.wall_time_s:.1f} s; outputs in {out_dir}")


def run_command(args: argparse.Namespace) -> int:
    """``adrrt run``: one closed-loop run (and with ``--baseline`` SUMO's driver on the same trip)."""
    from pathlib import Path

    from adrrt_sumo.scenario import load_scenario, parse_override
    from adrrt_sumo.sim.closed_loop import prepare_run, run_scenario

    overrides = dict(parse_override(o) for o in (getattr(args, "set", None) or []))
    scenario = load_scenario(args.scenario, overrides)
    planner = args.planner or scenario.planner.name
    prepared = prepare_run(scenario, planner)  # bad input fails here, before anything is written
    seed = scenario.seed if args.seed is None else args.seed
    out = Path(args.out) if args.out else Path("results") / f"{scenario.name}-{planner}-seed{seed}"
    summary = run_scenario(scenario, out, planner=planner, seed=seed, prepared=prepared)
    _print_summary(summary, out)
    if args.baseline and planner != "sumo":
        # libsumo runs one simulation per process (a second start in the same process can crash), so the
        # baseline runs in a child process
        import subprocess

        base_out = out / "baseline-sumo"
        sets = [x for o in (getattr(args, "set", None) or []) for x in ("--set", o)]
        subprocess.run([sys.executable, "-m", "adrrt_sumo.sim.command", str(args.scenario), "--planner", "sumo",
                        "--seed", str(seed), "--out", str(base_out), *sets], check=False)
    return 0 if summary.outcome == "arrived" and not (summary.collisions_sumo or summary.collisions_own) else 1


def main(argv: Sequence[str] | None = None) -> int:
    """``adrrt run`` with ``argv``; a process started by a sweep dies with the process named in
    ``ADRRT_DIE_WITH`` (see ``adrrt_sumo.lifeline``)."""
    if os.environ.get("ADRRT_DIE_WITH", "").isdigit():
        from adrrt_sumo.lifeline import die_with

        die_with(int(os.environ.pop("ADRRT_DIE_WITH")))
    parser = argparse.ArgumentParser(prog="adrrt run", description=RUN_DESCRIPTION)
    add_run_arguments(parser)
    return run_guarded(run_command, parser.parse_args(argv))


if __name__ == "__main__":
    sys.exit(main())
