"""Run a sweep: every run of the matrix through an executor, each finished run's row written to the
results dataset at once (one parquet file per run, written atomically), completed runs skipped on resume.

Layout of the output folder::

    sweep.json              the sweep's definition and its run matrix (parameters per run id)
    results/RUN_ID.parquet  one row per finished run (a parquet dataset: pandas.read_parquet("results"))
    runs/RUN_ID/            the run's own outputs (run.log, summary.json, trajectory.csv, fcd.xml, path.png)

Every row file has the same columns and types (``_column_types``), so the folder reads as one dataset.
"""

from __future__ import annotations

import json
import os
import platform
import socket
import sys
import time
from dataclasses import dataclass
from datetime import datetime, timezone
from importlib import metadata
from pathlib import Path
from typing import Any

import pandas as pd

from adrrt_sumo.files import prepare_out_dir, write_atomic, write_text_atomic
from adrrt_sumo.sweep.executors import Executor
from adrrt_sumo.sweep.launch import launch_run
from adrrt_sumo.sweep.spec import RunSpec, SweepError, SweepSpec

__all__ = ["execute_run", "run_sweep", "load_results", "SweepOutcome", "TIMING_COLUMNS"]

# columns that depend on the machine and its load, not on the run's inputs (plans_time_capped counts the
# plans that hit their time ceiling: nonzero means the run itself depended on the load)
TIMING_COLUMNS = ("wall_time_s", "ego_wall_time_s", "planning_time_p50_ms", "planning_time_p95_ms",
                  "planning_time_max_ms", "run_wall_s", "host", "finished_at", "plans_time_capped", "wall_sumo_step_s",
                  "wall_perception_s", "wall_planning_s", "wall_collision_check_s", "wall_speed_control_s",
                  "wall_write_back_s", "wall_other_s")


VERSIONED = ("adrrt-sumo", "eclipse-sumo", "libsumo", "numba", "numpy", "shapely", "pandas")


def _package_versions() -> dict[str, str | None]:
    """``version_<package>`` columns (None where the package is missing)."""
    out: dict[str, str | None] = {}
    for name in VERSIONED:
        try:
            out[f"version_{name.replace('-', '_')}"] = metadata.version(name)
        except metadata.PackageNotFoundError:
            out[f"version_{name.replace('-', '_')}"] = None
    return out


def _versions() -> str:
    """The same versions as one line, for the report."""
    return ", ".join(f"{k[8:].replace('_', '-')} {v}" for k, v in _package_versions().items() if v)


def execute_run(job: tuple[RunSpec, str, float]) -> dict[str, Any]:
    """Run one closed-loop run (the job: the run, the sweep's folder, the time limit in seconds) in its
    own process (``launch.launch_run``) and return its row (never raises for a failed run)."""
    run, out_dir, timeout = job
    run_dir = Path(out_dir) / "runs" / run.run_id
    argv = [run.scenario, "--planner", run.planner, "--seed", str(run.seed), "--out", str(run_dir), "--force",
            "--set", f"traffic.density_veh_per_h_per_km={run.density_veh_per_h_per_km!r}"]
    for key, value in run.overrides:
        argv += ["--set", f"{key}={json.dumps(value)}"]
    t0 = time.perf_counter()
    row: dict[str, Any] = {"run_id": run.run_id, **{k: v for k, v in run.params.items() if k != "overrides"},
                           "overrides": json.dumps(dict(run.overrides), sort_keys=True)}
    summary_path = run_dir / "summary.json"
    summary_path.unlink(missing_ok=True)  # a retried run must not report an earlier attempt's summary
    ended = launch_run(argv, run_dir, timeout)
    if ended.exit_code is None:
        row.update(status="failed", failure=f"timeout after {timeout:g} s")
    elif ended.exit_code < 0:
        row.update(status="failed", failure=f"run process killed by signal {-ended.exit_code}")
    elif ended.exit_code == 2 or not summary_path.exists():
        row.update(status="failed", failure=(ended.last_line or f"exit code {ended.exit_code}, no output")[:300])
    else:
        summary = json.loads(summary_path.read_text())
        summary.pop("collision_events", None)
        summary.pop("seed", None)
        row.update({k: v for k, v in summary.items() if k not in row})
        row["status"] = "failed" if summary.get("outcome") == "error" else "ok"
        row["failure"] = summary.get("reason", "") if row["status"] == "failed" else ""
    row.update(run_wall_s=round(time.perf_counter() - t0, 3), host=socket.gethostname(), versions=_versions(), **_package_versions(),
               python=platform.python_version(),
               finished_at=datetime.now(timezone.utc).isoformat(timespec="seconds"))
    return row


def _column_types() -> dict[str, str]:
    """Every column a row can have and its type, so that all files of the results dataset share one
    schema (a run whose summary lacks a value, or a failed run with no summary at all, stores nulls)."""
    from dataclasses import fields

    from adrrt_sumo.metrics.summary import RunSummary

    kinds = {"str": "string", "bool": "bool_", "int": "int64"}
    types = {"run_id": "string", "scenario": "string", "density_veh_per_h_per_km": "float64", "seed": "int64",
             "planner": "string", "overrides": "string"}
    for f in fields(RunSummary):
        kind = str(f.type).split(" | ")[0]
        if f.name not in types and f.name not in ("collision_events",):
            if kind in kinds:
                types[f.name] = kinds[kind]
            elif kind == "float":
                types[f.name] = "float64"
    types.update({f"version_{name.replace('-', '_')}": "string" for name in VERSIONED})
    types.update(status="string", failure="string", run_wall_s="float64", host="string", versions="string",
                 python="string", finished_at="string")
    return types


def _row_table(row: dict[str, Any]):
    import pyarrow as pa

    types = _column_types()
    fields_ = [pa.field(name, getattr(pa, kind)()) for name, kind in types.items()]
    for name, value in row.items():  # a column this version does not know: its type as given
        if name not in types:
            fields_.append(pa.field(name, pa.array([value]).type if value is not None else pa.string()))
    schema = pa.schema(fields_)
    return pa.Table.from_pylist([{f.name: row.get(f.name) for f in fields_}], schema=schema)


def _write_row(results_dir: Path, row: dict[str, Any]) -> None:
    import pyarrow.parquet as pq

    write_atomic(results_dir / f"{row['run_id']}.parquet", lambda tmp: pq.write_table(_row_table(row), tmp))


def load_results(out_dir: str | os.PathLike[str]) -> pd.DataFrame:
    """Every finished run's row of a sweep folder (its ``results`` dataset) as one DataFrame."""
    results = Path(out_dir) / "results"
    files = sorted(results.glob("*.parquet"))
    if not files:
        raise SweepError(f"no results in {results} (neither a sweep folder nor a planner benchmark with "
                         f"benchmark.json)")
    frames = []
    for f in files:
        try:
            frames.append(pd.read_parquet(f))
        except Exception as exc:  # noqa: BLE001 - pyarrow raises several types for a damaged file
            raise SweepError(f"{f} is not a readable results row ({type(exc).__name__}: "
                             f"{str(exc).splitlines()[0][:100] if str(exc) else 'empty'}); delete it and run the "
                             f"sweep again to redo that run") from None
    df = pd.concat(frames, ignore_index=True)
    # one failed run's null must not turn a column of flags into objects: df[df.arrived] keeps working
    for name, kind in _column_types().items():
        if kind == "bool_" and name in df:
            df[name] = df[name].astype("boolean")
    if "finished_at" in df:
        df["finished_at"] = pd.to_datetime(df["finished_at"], errors="coerce", utc=True)
    return df


@dataclass
class SweepOutcome:
    total: int
    skipped: int
    ran: int
    failed: int
    wall_s: float


def _check_manifest(spec: SweepSpec, out: Path, runs: list[RunSpec], force: bool) -> None:
    manifest = out / "sweep.json"
    new = {r.run_id: r.params for r in runs}
    if manifest.exists():
        old = json.loads(manifest.read_text()).get("runs", {})
        gone = sorted(set(old) - set(new))
        if gone and not force:
            raise SweepError(
                f"the sweep changed: {len(gone)} run(s) in {out} have parameters this sweep no longer has "
                f"(e.g. {gone[0]}); use another --out, or --force to keep both")
        new = {**old, **new} if force else new
    write_text_atomic(manifest, json.dumps({"name": spec.name, "source": spec.source, "definition": spec.raw,
                                            "runs": new}, indent=1, default=str))


def run_sweep(spec: SweepSpec, out_dir: str | os.PathLike[str], executor: Executor, *, retry_failed: bool = False,
              force: bool = False, progress: bool | None = None) -> SweepOutcome:
    """Run the missing runs of ``spec`` into ``out_dir`` (failed ones too with ``retry_failed``)."""
    out = prepare_out_dir(out_dir)
    results = out / "results"
    results.mkdir(parents=True, exist_ok=True)
    runs = spec.runs()
    _check_manifest(spec, out, runs, force)
    done: dict[str, str] = {}
    for f in results.glob("*.parquet"):
        try:
            done[f.stem] = str(pd.read_parquet(f, columns=["status"]).status.iloc[0])
        except Exception:  # noqa: BLE001 - an unreadable row is re-run
            continue
    todo = [r for r in runs if r.run_id not in done or (retry_failed and done[r.run_id] != "ok")]
    show = sys.stderr.isatty() if progress is None else progress
    t0 = time.perf_counter()
    finished = failed = 0
    for (run, _, _), row in executor.map_unordered(execute_run, [(r, str(out), spec.timeout_s) for r in todo]):
        if isinstance(row, BaseException):
            row = {"run_id": run.run_id, **{k: v for k, v in run.params.items() if k != "overrides"},
                   "overrides": json.dumps(dict(run.overrides), sort_keys=True), "status": "failed",
                   "failure": f"worker lost: {type(row).__name__}: {row}"[:300]}
        _write_row(results, row)
        finished += 1
        failed += row.get("status") != "ok"
        if show:
            el = time.perf_counter() - t0
            eta = el / finished * (len(todo) - finished)
            sys.stderr.write(f"\r{finished}/{len(todo)} runs, {failed} failed, {el:.0f} s elapsed, ETA {eta:.0f} s ")
            sys.stderr.flush()
    if show and todo:
        sys.stderr.write("\n")
    return SweepOutcome(len(runs), len(runs) - len(todo), finished, failed, time.perf_counter() - t0)
