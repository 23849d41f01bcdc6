"""The ``adrrt`` command line. Errors become one line on stderr and exit code 2, no traceback."""

from __future__ import annotations

import argparse
import json
import logging
import math
import sys
from collections.abc import Sequence

from adrrt_sumo.errors import EXIT_BAD_INPUT, AdrrtError, run_guarded
from adrrt_sumo.sim.command import RUN_DESCRIPTION, add_run_arguments, run_command

__all__ = ["main"]

PLOT_FORMATS = {".png", ".pdf", ".svg", ".jpg", ".jpeg"}
PLACE_OPTIONS = ("--from", "--to")  # their values are often OpenStreetMap edge ids such as -7782975#3


def _join_negative_places(argv: list[str]) -> list[str]:
    """``--from -123#0`` as ``--from=-123#0`` (argparse would take the id for an option).

    >>> _join_negative_places(["route", "--from", "-7782975#3", "--to", "B"])
    ['route', '--from=-7782975#3', '--to', 'B']
    """
    out: list[str] = []
    i = 0
    while i < len(argv):
        if argv[i] in PLACE_OPTIONS and i + 1 < len(argv) and argv[i + 1].startswith("-") and \
                not argv[i + 1].startswith("--"):
            out.append(f"{argv[i]}={argv[i + 1]}")
            i += 2
            continue
        out.append(argv[i])
        i += 1
    return out


def _cmd_nets(args: argparse.Namespace) -> int:
    from adrrt_sumo.network.catalog import default_network, network_index

    default = default_network()
    for entry in network_index().values():
        mark = "*" if entry.name == default else " "
        print(f"{mark} {entry.name:<9} {entry.description}  [{entry.origin}]")
    print("(* default; any other .net.xml or .net.xml.gz path works too)")
    return 0


def _cmd_route(args: argparse.Namespace) -> int:
    from adrrt_sumo.network.lane_graph import load_lane_graph
    from adrrt_sumo.errors import NoRoute
    from adrrt_sumo.route.route import plan_route, u_turn_note
    from adrrt_sumo.route.snapping import parse_place

    if args.u_turn_penalty is not None and not (math.isfinite(args.u_turn_penalty) and args.u_turn_penalty >= 0):
        raise AdrrtError(f"--u-turn-penalty must be a finite number >= 0, got {args.u_turn_penalty:g}")
    if not (math.isfinite(args.lane_change_penalty) and args.lane_change_penalty >= 0):
        raise AdrrtError(f"--lane-change-penalty must be a finite number >= 0, got {args.lane_change_penalty:g}")
    _check_plot_path(args.plot)
    lane_graph = load_lane_graph(args.net, vclass=args.vclass, lane_change_penalty_m=args.lane_change_penalty)
    origin, destination = parse_place(args.origin), parse_place(args.destination)
    options = dict(cost=args.cost, forbidden_edges=args.forbid or ())
    u_free = not args.allow_u_turns and args.u_turn_penalty is None
    try:
        route = plan_route(lane_graph, origin, destination, allow_u_turns=args.allow_u_turns,
                           u_turn_penalty=args.u_turn_penalty, **options)
    except NoRoute as exc:
        note = u_turn_note(lane_graph, origin, destination, None, **options) if u_free else None
        raise NoRoute(f"{exc}; {note} (--u-turn-penalty or --allow-u-turns takes it)" if note else str(exc)) \
            from None
    note = u_turn_note(lane_graph, origin, destination, route, **options) if u_free else None
    if note:
        print(f"adrrt: note: {note} (--u-turn-penalty or --allow-u-turns takes it)", file=sys.stderr)
    if args.plot:
        from adrrt_sumo.report.plots import plot_route

        plot_route(lane_graph, route, args.plot)
    if args.json:
        data = route.to_dict()
        if not args.with_geometry:
            data.pop("reference_path")
        print(json.dumps(data, indent=2))
        return 0
    for anchor, word in ((route.origin, "from"), (route.destination, "to")):
        snap = f" (snapped {anchor.snap_distance_m:.1f} m)" if anchor.snap_distance_m > 0 else ""
        pos = f" at {anchor.pos_m:.1f} m" if anchor.pos_m is not None else ""
        print(f"{word:>4} {anchor.query} -> edge {anchor.edge}{pos}{snap}")
    events = [(t.at_m, 0, t) for t in route.turns if t.kind != "straight"]
    events += [(c.earliest_m, 1, c) for c in route.lane_changes]
    for _, _, ev in sorted(events, key=lambda e: (e[0], e[1])):
        if hasattr(ev, "junction"):
            light = f", signal {ev.tls}" if ev.tls else ""
            print(f"{ev.at_m:8.1f} m  {ev.kind:<12} at junction {ev.junction} into {ev.to_edge}{light}")
        else:
            print(f"{ev.earliest_m:8.1f} m  lane change {ev.side} on {ev.edge}: lane {ev.from_index} -> "
                  f"{ev.to_index} before {ev.latest_m:.1f} m ({ev.reason})")
    straight = sum(1 for t in route.turns if t.kind == "straight")
    print(f"{len(route.edges)} edges, {len(route.turns)} junctions ({straight} straight), "
          f"{len(route.lane_changes)} lane changes")
    print(f"length {route.length_m:.1f} m, free-flow time {route.time_s:.1f} s")
    if args.plot:
        print(f"plot written to {args.plot}")
    return 0


def _check_plot_path(path: str | None) -> None:
    """Refuse a plot file that could not be written, before any work is done."""
    if path is None:
        return
    from pathlib import Path

    p = Path(path)
    if p.suffix.lower() not in PLOT_FORMATS:
        raise AdrrtError(f"--plot {path}: unknown picture format {p.suffix or '(none)'!r}; use one of "
                         f"{', '.join(sorted(PLOT_FORMATS))}")
    if not p.parent.is_dir():
        raise AdrrtError(f"--plot {path}: folder {p.parent} does not exist")
    if p.is_dir():
        raise AdrrtError(f"--plot {path} is a folder")


def _cmd_plan(args: argparse.Namespace) -> int:

    from adrrt_sumo.planner.api import make_planner, plan
    from adrrt_sumo.planner.names import driver_name, split_driver
    from adrrt_sumo.planning_problem import load_problem
    from adrrt_sumo.planner.result import Termination
    from adrrt_sumo.scenario import parse_override

    _check_plot_path(args.plot)
    params = {}
    for text in args.param:
        key, value = parse_override(text)
        params[key] = value
    planner = make_planner(args.planner, variant=args.variant, params=params)
    problem = load_problem(args.problem)
    term = Termination(time_budget_s=args.time_budget, max_nodes=args.max_nodes, max_samples=args.max_samples,
                       samples_after_first=args.samples_after_first)
    result = plan(problem, planner, seed=args.seed, smooth=args.smooth, termination=term)
    base, named = split_driver(args.planner)
    label = driver_name(base, args.variant or named)  # ad-rrt-star:paper for the paper variant
    if args.plot:
        from adrrt_sumo.report.plots import plot_plan

        plot_plan(problem, result, args.plot,
                  title=f"{problem.name or 'problem'}: {label} ({result.status.value})")
    if args.json:
        data = result.to_dict()
        data["driver"] = label
        print(json.dumps(data))
    else:
        print(f"{label}: {result.status.value}{' (' + result.message + ')' if result.message else ''}")
        if result.solved:
            print(f"cost {result.cost_m:.3f} m (straight line {problem.straight_line_m:.3f} m), "
                  f"{len(result.path)} waypoints")
            if args.smooth:
                print(f"shortcut {result.extras['smoothed_cost_m']:.3f} m, max curvature "
                      f"{result.extras['max_curvature_per_m']:.3f} -> "
                      f"{result.extras['smoothed_max_curvature_per_m']:.3f} 1/m")
        ttf = "-" if result.time_to_first_s is None else f"{result.time_to_first_s * 1000:.2f} ms"
        print(f"nodes {result.nodes}, samples {result.samples}, first solution {ttf}, "
              f"elapsed {result.elapsed_s * 1000:.1f} ms, seed {result.seed}")
        if args.plot:
            print(f"plot written to {args.plot}")
    if result.status.name == "INVALID_PROBLEM":
        return EXIT_BAD_INPUT
    return 0 if result.solved and math.isfinite(result.cost_m) else 1


DEMO_SCENARIO = "grid_three_turns"  # on the shipped default network (sumo_nets/index.toml)


def _cmd_replay(args: argparse.Namespace) -> int:
    from adrrt_sumo.sim.replay import replay_run

    from pathlib import Path

    out = Path(args.out) if args.out else Path(args.run_dir) / "replay"
    fcd = replay_run(Path(args.run_dir), out, gui=not args.headless)
    print(f"replayed {args.run_dir}; its FCD in {fcd}")
    return 0


def _cmd_demo(args: argparse.Namespace) -> int:
    from pathlib import Path

    args.scenario = str(Path(__file__).resolve().parent / "_data" / "scenarios" / f"{DEMO_SCENARIO}.toml")
    args.set = None
    args.planner = None
    args.seed = None
    args.baseline = True
    args.force = True  # the demo's folder is its own: a second demo replaces the first one's outputs
    return run_command(args)


def _cmd_sweep(args: argparse.Namespace) -> int:
    from adrrt_sumo.files import check_out_dir, prepare_out_dir
    from adrrt_sumo.sweep.executors import check_scheduler_address, jobqueue_cluster, make_executor
    from adrrt_sumo.sweep.job import ArtifactTarget
    from adrrt_sumo.sweep.runner import parse_shard, run_sweep, shard_runs
    from adrrt_sumo.sweep.spec import load_sweep

    spec = load_sweep(args.sweep)
    runs = spec.runs()
    shard = parse_shard(args.shard) if args.shard is not None else None
    runs = shard_runs(runs, shard)
    if args.jobqueue_config is not None and args.jobqueue is None:
        raise AdrrtError("--jobqueue-config needs --jobqueue slurm|pbs|sge")
    if args.dry_run and args.jobqueue is not None:
        cluster, jobs = jobqueue_cluster(args.jobqueue, args.jobqueue_config)
        try:
            print(f"# {jobs} job(s) of this script would be submitted ({type(cluster).__name__}):")
            print(cluster.job_script())
        finally:
            cluster.close()
    if args.dry_run:
        part = f", shard {shard[0]}/{shard[1]}" if shard else ""
        axes = [f"{len(spec.scenarios)} scenario(s)", f"{len(spec.densities_veh_per_h_per_km)} densities"]
        axes += [f"{len(spec.scales)} scales"] if spec.scales != (None,) else []
        axes += [f"{len(spec.shares)} shares"] if spec.shares != (None,) else []
        print(f"{spec.name}: {len(runs)} runs{part} ({' x '.join(axes)} x {len(spec.seeds)} seeds x "
              f"{len(spec.planners)} planners)")

        def axis(name, value):
            return "" if value is None else f" {name}={value:g}"

        for r in runs:
            print(f"{r.run_id}  scenario={r.scenario_name}{axis('density', r.density_veh_per_h_per_km)}"
                  f"{axis('scale', r.demand_scale)}{axis('share', r.share)} seed={r.seed} planner={r.planner}")
        return 0
    if args.workers is not None and args.workers < 1:
        raise AdrrtError(f"--workers must be >= 1, got {args.workers}")
    if args.dask_local is not None and args.dask_local < 1:
        raise AdrrtError(f"--dask-local must be >= 1 worker, got {args.dask_local}")
    if sum(x is not None for x in (args.workers, args.scheduler, args.dask_local, args.jobqueue)) > 1:
        raise AdrrtError("choose one of --workers, --dask-local, --scheduler and --jobqueue")
    if args.scheduler is not None:
        check_scheduler_address(args.scheduler)
    artifacts = ArtifactTarget.parse(args.artifacts) if args.artifacts else None
    # nothing is created before every check passed (the cluster reached too)
    check_out_dir(args.out)
    if artifacts is not None and artifacts.kind == "folder":
        check_out_dir(artifacts.location, flag="--artifacts")
    executor = make_executor(args.workers, args.scheduler, args.dask_local, args.jobqueue, args.jobqueue_config)
    if getattr(executor, "dashboard", None):
        print(f"Dask dashboard: {executor.dashboard}", file=sys.stderr, flush=True)
    try:
        prepare_out_dir(args.out)
        if artifacts is not None and artifacts.kind == "folder":
            prepare_out_dir(artifacts.location, flag="--artifacts")
        outcome = run_sweep(spec, args.out, executor, retry_failed=args.retry_failed, force=args.force, shard=shard,
                            artifacts=artifacts)
    finally:
        executor.close()
    other = f", {outcome.elsewhere} held by another sweep process" if outcome.elsewhere else ""
    part = f" (shard {shard[0]}/{shard[1]})" if shard else ""
    print(f"{spec.name}: {outcome.total} runs{part}, {outcome.skipped} already done, {outcome.ran} run now "
          f"({outcome.failed} failed){other} in {outcome.wall_s:.1f} s on {executor.description}; results in "
          f"{args.out}")
    return 0 if outcome.failed == 0 else 1


def _cmd_merge(args: argparse.Namespace) -> int:
    from adrrt_sumo.sweep.runner import merge_sweeps

    merged, kept = merge_sweeps(args.out, args.shards)
    print(f"{merged} row(s) merged into {args.out}, {kept} already there")
    return 0


def _cmd_report(args: argparse.Namespace) -> int:
    from adrrt_sumo.report.benchmark import is_benchmark, write_benchmark_report
    from adrrt_sumo.report.sweep import write_report

    # a sweep's results folder, or a planner benchmark's (analysis/table1.py writes one)
    path = (write_benchmark_report if is_benchmark(args.results) else write_report)(args.results, args.out)
    print(f"report written to {path}")
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="adrrt", description="Route and maneuver planning in SUMO (AD-RRT*).")
    parser.add_argument("-v", "--verbose", action="count", default=0,
                        help="say what happens on stderr (-v: steps, -vv: details)")
    sub = parser.add_subparsers(dest="command", required=True)

    p = sub.add_parser("nets", help="list the networks known by name")
    p.set_defaults(func=_cmd_nets)

    p = sub.add_parser("route", help="lane-level A* route with turns and lane changes")
    p.add_argument("--net", default="grid", help="network name (see `adrrt nets`) or .net.xml path")
    p.add_argument("--from", dest="origin", required=True, help="edge id, lane id, or x,y in metres")
    p.add_argument("--to", dest="destination", required=True, help="edge id, lane id, or x,y in metres")
    p.add_argument("--cost", choices=["distance", "time"], default="distance")
    p.add_argument("--vclass", default="passenger", help="SUMO vehicle class (default passenger)")
    p.add_argument("--lane-change-penalty", type=float, default=10.0, metavar="M",
                   help="cost of one lane change in metres (default 10)")
    p.add_argument("--allow-u-turns", action="store_true", help="take U-turns (turnarounds) at no extra cost")
    p.add_argument("--u-turn-penalty", type=float, metavar="COST",
                   help="take U-turns at this extra cost (m, or s with --cost time); default: none taken")
    p.add_argument("--forbid", nargs="*", metavar="EDGE", help="edges the route must not use")
    p.add_argument("--json", action="store_true", help="print the route as JSON")
    p.add_argument("--with-geometry", action="store_true", help="with --json: include the reference path")
    p.add_argument("--plot", metavar="FILE.png", help="draw the network and the route")
    p.set_defaults(func=_cmd_route)

    p = sub.add_parser("plan", help="plan a 2D problem file with RRT* or AD-RRT*",
                       description="Exit code 0: solved; 1: no solution within the budget; 2: bad input.")
    p.add_argument("problem", metavar="PROBLEM.json")
    p.add_argument("--planner", default="ad-rrt-star", help="ad-rrt-star (default), ad-rrt-star:paper or rrt-star")
    p.add_argument("--variant", choices=["ours", "paper"], default=None,
                   help="AD-RRT* as Algorithm 1 writes it (paper) or with our additions (ours, the default)")
    p.add_argument("--param", action="append", default=[], metavar="KEY=VALUE",
                   help="an AD-RRT* parameter (value as TOML), e.g. --param guide_bias=0 --param prune=off; "
                        "repeatable (see adrrt_sumo/planner/params.py)")
    p.add_argument("--time-budget", type=float, default=1.0, metavar="S", help="seconds (default 1)")
    p.add_argument("--max-nodes", type=int, default=200_000, metavar="N")
    p.add_argument("--max-samples", type=int, default=None, metavar="N", help="stop after N samples")
    p.add_argument("--samples-after-first", type=int, default=None, metavar="N",
                   help="stop N samples after the first path (Table I's rule: 2000)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--smooth", action="store_true", help="also shortcut the path and report its curvature")
    p.add_argument("--json", action="store_true")
    p.add_argument("--plot", metavar="FILE.png")
    p.set_defaults(func=_cmd_plan)

    p = sub.add_parser("run", help="run a closed-loop scenario in SUMO", description=RUN_DESCRIPTION)
    add_run_arguments(p)
    p.set_defaults(func=run_command)

    p = sub.add_parser("sweep", help="run a sweep (scenarios x densities x seeds x planners)",
                       description="Exit code 0: every run finished; 1: some failed; 2: bad input.")
    p.add_argument("sweep", metavar="SWEEP.toml")
    p.add_argument("--out", required=False, default="results/sweep", metavar="DIR")
    p.add_argument("--dry-run", action="store_true", help="print the run matrix and stop")
    p.add_argument("--workers", type=int, help="local worker processes (default: the machine's cores)")
    p.add_argument("--scheduler", metavar="ADDRESS", help="run on an existing Dask cluster")
    p.add_argument("--dask-local", type=int, metavar="N", help="start a local Dask cluster of N workers")
    p.add_argument("--jobqueue", choices=["slurm", "pbs", "sge"],
                   help="start Dask workers as batch jobs through dask-jobqueue")
    p.add_argument("--jobqueue-config", metavar="FILE.toml",
                   help="the jobqueue cluster's arguments (cores, memory, queue, walltime, ...; jobs = N)")
    p.add_argument("--shard", metavar="I/N", help="run only the I-th of N slices of the matrix (job arrays)")
    p.add_argument("--artifacts", metavar="URL",
                   help="where run folders go: a (shared) folder or any fsspec URL (default: DIR/runs, sent "
                        "back to this machine when the workers are elsewhere)")
    p.add_argument("--retry-failed", action="store_true", help="also re-run the runs that failed")
    p.add_argument("--force", action="store_true", help="keep going when the sweep's parameters changed")
    p.set_defaults(func=_cmd_sweep)

    p = sub.add_parser("merge", help="gather the results of sweep shards run into separate folders")
    p.add_argument("shards", nargs="+", metavar="SHARD_DIR")
    p.add_argument("--out", required=True, metavar="DIR")
    p.set_defaults(func=_cmd_merge)

    p = sub.add_parser("report", help="tables, plots and a markdown report of a sweep folder")
    p.add_argument("results", metavar="RESULTS_DIR")
    p.add_argument("--out", required=True, metavar="REPORT_DIR")
    p.set_defaults(func=_cmd_report)

    p = sub.add_parser("replay", help="replay a finished run in sumo-gui (its run.sumocfg, the ego's written poses)",
                       description="Exit code 0: replayed; 2: bad input.")
    p.add_argument("run_dir", metavar="RUN_DIR", help="a run's output folder")
    p.add_argument("--headless", action="store_true", help="SUMO without its GUI (no display needed)")
    p.add_argument("--out", metavar="DIR", help="where the replay's fcd.xml goes (default RUN_DIR/replay)")
    p.set_defaults(func=_cmd_replay)

    p = sub.add_parser("demo", help="the default scenario end to end (three turns through traffic on the default "
                                    "grid), with the SUMO-driver baseline")
    p.add_argument("--out", metavar="DIR")
    p.set_defaults(func=_cmd_demo)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    argv = _join_negative_places(list(sys.argv[1:] if argv is None else argv))
    args = build_parser().parse_args(argv)
    logging.basicConfig(level=(logging.WARNING, logging.INFO, logging.DEBUG)[min(args.verbose, 2)],
                        format="%(asctime)s %(name)s: %(message)s" if args.verbose else "adrrt: warning: %(message)s",
                        datefmt="%H:%M:%S", stream=sys.stderr)
    return run_guarded(args.func, args)


if __name__ == "__main__":
    sys.exit(main())
