"""Run a sweep: every run of the matrix through an executor, each finished run's row written to the
results dataset at once (one parquet file per run, written atomically), completed runs skipped on resume.

Layout of the output folder::

    sweep.json              the sweep's definition and its run matrix (parameters per run id)
    results/RUN_ID.parquet  one row per finished run (a parquet dataset: pandas.read_parquet("results"))
    runs/RUN_ID/            the run's own outputs (run.log, summary.json, trajectory.csv, fcd.xml, path.png),
                            unless ``--artifacts URL`` puts them elsewhere (each row's ``artifacts`` says where)
    claims/RUN_ID.claim     while a run is in flight: which process runs it (see ``claims``)

Rows are written by the client, the process that runs ``adrrt sweep``, from what the workers send back
(``job``); the workers need no view of this folder. Every row file has the same columns and types
(``report.results.column_types``), so the folder reads as one dataset.
"""

from __future__ import annotations

import json
import logging
import os
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pandas as pd

from adrrt_sumo.files import prepare_out_dir, safe_name, write_atomic, write_text_atomic
from adrrt_sumo.report.results import TIMING_COLUMNS, column_types, load_results
from adrrt_sumo.sweep.claims import Claims
from adrrt_sumo.sweep.executors import Executor
from adrrt_sumo.sweep.job import RETURNED, ArtifactTarget, execute_job, failed_row, make_jobs
from adrrt_sumo.sweep.spec import RunSpec, SweepError, SweepSpec

__all__ = ["run_sweep", "load_results", "merge_sweeps", "parse_shard", "shard_runs", "SweepOutcome", "TIMING_COLUMNS"]

log = logging.getLogger(__name__)


def _row_table(row: dict[str, Any]):
    import pyarrow as pa

    types = column_types()
    fields_ = [pa.field(name, getattr(pa, kind)()) for name, kind in types.items()]
    for name, value in row.items():  # a column this version does not know: its type as given
        if name not in types:
            fields_.append(pa.field(name, pa.array([value]).type if value is not None else pa.string()))
    schema = pa.schema(fields_)
    return pa.Table.from_pylist([{f.name: row.get(f.name) for f in fields_}], schema=schema)


def _write_row(results_dir: Path, row: dict[str, Any]) -> None:
    import pyarrow.parquet as pq

    write_atomic(results_dir / f"{row['run_id']}.parquet", lambda tmp: pq.write_table(_row_table(row), tmp))


@dataclass
class SweepOutcome:
    total: int
    skipped: int
    ran: int
    failed: int
    wall_s: float
    elsewhere: int = 0  # runs another sweep process held (claimed) while this one looked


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


def shard_runs(runs: list[RunSpec], shard: tuple[int, int] | None) -> list[RunSpec]:
    """The runs of shard (I, N): those at matrix positions I-1, I-1+N, ... (all of them for None)."""
    return runs if shard is None else [r for k, r in enumerate(runs) if k % shard[1] == shard[0] - 1]


def parse_shard(text: str) -> tuple[int, int]:
    """``I/N`` (1 <= I <= N) -> (I, N); raises ``SweepError``."""
    try:
        i, n = (int(x) for x in text.split("/"))
    except ValueError:
        raise SweepError(f"--shard {text!r} must be I/N, e.g. 1/4") from None
    if not 1 <= i <= n:
        raise SweepError(f"--shard {text!r}: need 1 <= I <= N")
    return i, n


def _status_of(path: Path) -> str | None:
    try:
        return str(pd.read_parquet(path, columns=["status"]).status.iloc[0])
    except Exception:  # noqa: BLE001 - an unreadable row is re-run
        return None


def _store_returned(out: Path, run_id: str, files: dict[str, bytes]) -> str:
    run_dir = out / "runs" / safe_name(run_id)
    run_dir.mkdir(parents=True, exist_ok=True)
    for name, content in files.items():
        write_atomic(run_dir / safe_name(name), lambda tmp, c=content: tmp.write_bytes(c))
    return str(run_dir)


def _artifacts_column(out: Path, where: str | None) -> str | None:
    """Where the run's artefacts are: relative to the sweep folder when inside it, else as given."""
    if where is None or "://" in where:
        return where
    try:
        return Path(where).resolve().relative_to(out.resolve()).as_posix()
    except ValueError:
        return where


class _Progress:
    """tqdm's bar (a notebook widget in Jupyter) when it is installed, else one line on stderr."""

    def __init__(self, total: int, show: bool) -> None:
        self.show, self.total, self.n, self.failed, self.t0 = show, total, 0, 0, time.perf_counter()
        self.bar = None
        if show:
            try:
                from tqdm.auto import tqdm
                self.bar = tqdm(total=total, unit="run", dynamic_ncols=True, file=sys.stderr)
            except ImportError:
                pass

    def update(self, failed: bool) -> None:
        self.n += 1
        self.failed += failed
        if not self.show:
            return
        if self.bar is not None:
            self.bar.set_postfix(failed=self.failed, refresh=False)
            self.bar.update(1)
            return
        el = time.perf_counter() - self.t0
        eta = el / self.n * (self.total - self.n)
        sys.stderr.write(f"\r{self.n}/{self.total} runs, {self.failed} failed, {el:.0f} s elapsed, ETA {eta:.0f} s ")
        sys.stderr.flush()

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()
        elif self.show and self.total:
            sys.stderr.write("\n")


def run_sweep(spec: SweepSpec, out_dir: str | os.PathLike[str], executor: Executor, *, retry_failed: bool = False,
              force: bool = False, progress: bool | None = None, shard: tuple[int, int] | None = None,
              artifacts: ArtifactTarget | None = None) -> SweepOutcome:
    """Run the missing runs of ``spec`` into ``out_dir`` (failed ones too with ``retry_failed``); with
    ``shard`` (I, N) only the runs at matrix positions I-1, I-1+N, ... The run's artefacts go to
    ``artifacts``; by default the sweep's ``runs/`` folder, written by the runs themselves when the
    executor's workers share this machine's files, else sent back with each row."""
    out = prepare_out_dir(out_dir)
    results = out / "results"
    results.mkdir(parents=True, exist_ok=True)
    runs = spec.runs()
    _check_manifest(spec, out, runs, force)
    runs = shard_runs(runs, shard)
    done = {f.stem: _status_of(f) for f in results.glob("*.parquet")}
    todo = [r for r in runs if done.get(r.run_id) is None or (retry_failed and done[r.run_id] != "ok")]
    if artifacts is None:
        artifacts = ArtifactTarget("folder", str((out / "runs").resolve())) if executor.shares_files \
            else ArtifactTarget("return")
    log.info("%d runs, %d to do, on %s; artefacts: %s %s", len(runs), len(todo), executor.description,
             artifacts.kind, artifacts.location)
    jobs = make_jobs(todo, spec.timeout_s, artifacts)
    claims = Claims(out / "claims")
    bar = _Progress(len(todo), sys.stderr.isatty() if progress is None else progress)
    t0 = time.perf_counter()
    taken = _Claimed(jobs, claims, results, retry_failed)
    finished = failed = 0
    try:
        for job, row in executor.map_unordered(execute_job, iter(taken)):
            ok = _record(out, results, claims, job, row)
            finished += 1
            failed += not ok
            bar.update(not ok)
    finally:
        bar.close()
        claims.close()
    return SweepOutcome(len(runs), len(runs) - len(todo), finished, failed, time.perf_counter() - t0, taken.elsewhere)


class _Claimed:
    """The jobs this sweep process takes, in order: those no other process holds (a claim) or finished
    meanwhile; ``elsewhere`` counts the others."""

    def __init__(self, jobs, claims: Claims, results: Path, retry_failed: bool) -> None:
        self.jobs, self.claims, self.results, self.retry_failed = jobs, claims, results, retry_failed
        self.elsewhere = 0

    def __iter__(self):
        for job in self.jobs:
            run_id = job.run.run_id
            if not self.claims.take(run_id):
                self.elsewhere += 1
                log.info("%s: another sweep process runs it", run_id)
                continue
            status = _status_of(self.results / f"{run_id}.parquet")  # finished meanwhile by another process?
            if status == "ok" or (status is not None and not self.retry_failed):
                self.claims.release(run_id)
                self.elsewhere += 1
                continue
            log.info("%s: started", run_id)
            yield job


def _record(out: Path, results: Path, claims: Claims, job, row) -> bool:
    """Write a finished job's row (its returned artefacts into the sweep's ``runs/``) and release its
    claim; whether the run is ok."""
    if isinstance(row, BaseException):
        row = failed_row(job.run, f"worker lost: {type(row).__name__}: {row}")
    files = row.pop(RETURNED, None)
    if files is not None:
        row["artifacts"] = _store_returned(out, job.run.run_id, files)
    row["artifacts"] = _artifacts_column(out, row.get("artifacts"))
    _write_row(results, row)
    claims.release(job.run.run_id)
    log.info("%s: %s %s", job.run.run_id, row.get("status"), row.get("failure") or "")
    return row.get("status") == "ok"


def merge_sweeps(out_dir: str | os.PathLike[str], shard_dirs: list[str]) -> tuple[int, int]:
    """Gather the rows (and the run folders) of sweep folders of one sweep (shards run into separate
    folders) into ``out_dir``. Refuses folders of different sweeps. Returns (rows merged, rows already
    there and kept)."""
    import shutil

    from adrrt_sumo.files import check_out_dir

    check_out_dir(out_dir)
    out = Path(out_dir)
    manifests = []
    for d in shard_dirs:
        m = Path(d) / "sweep.json"
        if not m.is_file():
            raise SweepError(f"{d} is not a sweep folder (no sweep.json)")
        try:
            manifests.append(json.loads(m.read_text()))
        except (ValueError, UnicodeDecodeError):
            raise SweepError(f"{m} is not a sweep's manifest (not JSON)") from None
    mine = out / "sweep.json"
    if mine.is_file():
        manifests.insert(0, json.loads(mine.read_text()))
    first = manifests[0]
    for d, m in zip(([str(out)] if mine.is_file() else []) + shard_dirs, manifests):
        if m.get("runs") != first.get("runs"):
            raise SweepError(f"{d} holds another sweep than {shard_dirs[0]} (its run matrix differs)")
    out = prepare_out_dir(out_dir)
    if not mine.is_file():
        write_text_atomic(mine, json.dumps(first, indent=1, default=str))
    (out / "results").mkdir(exist_ok=True)
    merged = kept = 0
    for d in shard_dirs:
        for f in sorted((Path(d) / "results").glob("*.parquet")):
            target = out / "results" / f.name
            if target.exists() and _status_of(target) == "ok":
                kept += 1
                continue
            write_atomic(target, lambda tmp, src=f: shutil.copyfile(src, tmp))
            merged += 1
            runs = Path(d) / "runs" / f.stem
            if runs.is_dir() and Path(d).resolve() != out.resolve():
                shutil.copytree(runs, out / "runs" / f.stem, dirs_exist_ok=True)
    return merged, kept
