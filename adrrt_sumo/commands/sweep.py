"""``adrrt sweep``, ``merge`` and ``report``: many runs, their shards gathered, their report."""

from __future__ import annotations

import argparse
import sys

from adrrt_sumo.errors import AdrrtError

__all__ = ["sweep_command", "add_sweep_arguments", "merge_command", "add_merge_arguments", "report_command",
           "add_report_arguments"]


def sweep_command(args: argparse.Namespace) -> int:
    from adrrt_sumo.files import check_out_dir, prepare_out_dir
    from adrrt_sumo.sweep.executors import make_executor
    from adrrt_sumo.sweep.job import ArtifactTarget
    from adrrt_sumo.sweep.runner import parse_shard, run_sweep, shard_runs
    from adrrt_sumo.sweep.spec import load_sweep

    spec = load_sweep(args.sweep)
    runs = spec.runs()
    shard = parse_shard(args.shard) if args.shard is not None else None
    runs = shard_runs(runs, shard)
    if args.jobqueue_config is not None and args.jobqueue is None:
        raise AdrrtError("--jobqueue-config needs --jobqueue slurm|pbs|sge")
    if args.dry_run:
        _print_dry_run(args, spec, runs, shard)
        return 0
    _check_executor_arguments(args)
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


def _print_dry_run(args: argparse.Namespace, spec, runs, shard: tuple[int, int] | None) -> None:
    """``--dry-run``: the jobqueue's job script (with ``--jobqueue``), then the run matrix."""
    from adrrt_sumo.sweep.executors import jobqueue_cluster

    if args.jobqueue is not None:
        cluster, jobs = jobqueue_cluster(args.jobqueue, args.jobqueue_config)
        try:
            print(f"# {jobs} job(s) of this script would be submitted ({type(cluster).__name__}):")
            print(cluster.job_script())
        finally:
            cluster.close()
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


def _check_executor_arguments(args: argparse.Namespace) -> None:
    """Refuse a bad or contradictory choice of where the runs go, before anything starts."""
    from adrrt_sumo.sweep.executors import check_scheduler_address

    if args.workers is not None and args.workers < 1:
        raise AdrrtError(f"--workers must be >= 1, got {args.workers}")
    if args.dask_local is not None and args.dask_local < 1:
        raise AdrrtError(f"--dask-local must be >= 1 worker, got {args.dask_local}")
    if sum(x is not None for x in (args.workers, args.scheduler, args.dask_local, args.jobqueue)) > 1:
        raise AdrrtError("choose one of --workers, --dask-local, --scheduler and --jobqueue")
    if args.scheduler is not None:
        check_scheduler_address(args.scheduler)


def merge_command(args: argparse.Namespace) -> int:
    from adrrt_sumo.sweep.runner import merge_sweeps

    merged, kept = merge_sweeps(args.out, args.shards)
    print(f"{merged} row(s) merged into {args.out}, {kept} already there")
    return 0


def report_command(args: argparse.Namespace) -> int:
    """``adrrt report``: a sweep's (or a planner benchmark's) report into ``--out`` (default
    ``RESULTS_DIR/report``); one run's folder as one screen of text on stdout (and with ``--out`` in
    ``report.md`` there too)."""
    from pathlib import Path

    from adrrt_sumo.report.benchmark import is_benchmark, write_benchmark_report
    from adrrt_sumo.report.sweep import write_report

    results = Path(args.results)
    if (results / "summary.json").is_file() and not (results / "results").is_dir():
        return _report_run(results, args.out)
    out = args.out if args.out is not None else results / "report"
    # a sweep's results folder, or a planner benchmark's (analysis/table1.py writes one)
    path = (write_benchmark_report if is_benchmark(results) else write_report)(results, out)
    print(f"report written to {path}")
    return 0


def _report_run(folder, out) -> int:
    """One run's folder: what ``adrrt run`` printed at its end, and the files it holds."""
    import contextlib
    import io
    from pathlib import Path

    from adrrt_sumo.files import prepare_out_dir
    from adrrt_sumo.metrics.fleet import FleetSummary
    from adrrt_sumo.metrics.read import read_summary
    from adrrt_sumo.sim.command import print_fleet, print_summary

    summary = read_summary(folder / "summary.json")
    text = io.StringIO()
    with contextlib.redirect_stdout(text):
        (print_fleet if isinstance(summary, FleetSummary) else print_summary)(summary, folder)
        files = sorted(p.name for p in folder.iterdir() if p.is_file())
        print(f"files: {', '.join(files)}")
        if (folder / "path.png").is_file():
            print(f"the driven path: {folder / 'path.png'}")
    print(text.getvalue(), end="")
    if out is not None:
        path = Path(prepare_out_dir(out)) / "report.md"
        path.write_text(f"# Run {folder.name}\n\n```\n{text.getvalue()}```\n")
        print(f"report written to {path}")
    return 0


def add_sweep_arguments(p: argparse.ArgumentParser) -> None:
    """The arguments of ``adrrt sweep``."""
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


def add_merge_arguments(p: argparse.ArgumentParser) -> None:
    """The arguments of ``adrrt merge``."""
    p.add_argument("shards", nargs="+", metavar="SHARD_DIR")
    p.add_argument("--out", required=True, metavar="DIR")


def add_report_arguments(p: argparse.ArgumentParser) -> None:
    """The arguments of ``adrrt report``."""
    p.add_argument("results", metavar="RESULTS_DIR", help="a sweep's --out folder (or a planner benchmark's), or "
                   "one run's folder (printed as text)")
    p.add_argument("--out", metavar="REPORT_DIR", help="where the report goes (default: RESULTS_DIR/report; "
                   "for one run's folder: stdout only)")
