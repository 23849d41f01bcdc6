"""A run of a sweep as data: everything a worker needs to run it, and the row it sends back.

A ``RunJob`` carries the scenario file's content and the files it names (the network: its bytes, or for
a network of the SUMO wheel its path inside the wheel and its hash), the run's overrides, seed and time
limit, and where the run's artefacts go. A worker with the package installed and nothing else (no source
checkout, no view of the client's folders) runs it with ``execute_job`` and returns the row; the client
writes the row.

Artefacts (run.log, summary.json, trajectory.csv, fcd.xml, path.png) go to one of:

- ``folder``: a folder the worker can write (the sweep's ``runs/`` for the local pool, or a shared
  folder); the run writes there directly.
- ``fsspec``: any fsspec URL (``s3://bucket/sweep``, ``sftp://host/path``...); the run writes into a
  temporary folder on the worker, which is then uploaded.
- ``return``: back to the client with the row, which writes them under the sweep's ``runs/``.
"""

from __future__ import annotations

import hashlib
import json
import platform
import socket
import tempfile
import time
from dataclasses import dataclass
from datetime import datetime, timezone
from functools import lru_cache
from importlib import metadata
from pathlib import Path
from typing import Any

from adrrt_sumo.report.results import VERSIONED
from adrrt_sumo.sweep.launch import launch_run
from adrrt_sumo.sweep.spec import RunSpec, SweepError

__all__ = ["ShippedFile", "ArtifactTarget", "RunJob", "make_jobs", "execute_job", "failed_row", "RETURNED",
           "VERSIONED", "package_versions", "versions_line"]

RETURNED = "_artifact_files"  # the row key that carries returned artefacts (popped by the client)


@dataclass(frozen=True)
class ShippedFile:
    """A file the scenario names, for the scenario key ``key``: its content, or (for a file of the SUMO
    wheel, present on every worker) its path relative to SUMO_HOME; ``sha256`` either way. A user's
    ``.sumocfg`` outside the wheel names its files relative to itself, so it goes by ``absolute_path``
    (the workers must see the client's files, as on the local pool or a shared file system)."""

    key: str
    name: str
    sha256: str
    content: bytes | None = None
    sumo_relative: str | None = None
    absolute_path: str | None = None


@dataclass(frozen=True)
class ArtifactTarget:
    """Where a run's artefacts go: ``kind`` is ``folder`` (``location`` a folder path), ``fsspec``
    (``location`` a URL) or ``return``."""

    kind: str
    location: str = ""

    def __post_init__(self) -> None:
        if self.kind not in ("folder", "fsspec", "return"):
            raise ValueError(f"artefact target kind {self.kind!r}")

    @classmethod
    def parse(cls, url: str) -> ArtifactTarget:
        """``--artifacts URL``: a folder path or ``file://`` URL, else any fsspec URL."""
        if "://" not in url:
            return cls("folder", str(Path(url).resolve()))
        if url.startswith("file://"):
            return cls("folder", url[len("file://"):])
        return cls("fsspec", url.rstrip("/"))


@dataclass(frozen=True)
class RunJob:
    run: RunSpec
    scenario_file: str  # the client's path, for messages only
    scenario_content: bytes
    files: tuple[ShippedFile, ...]
    timeout_s: float
    artifacts: ArtifactTarget


def _sha256(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


# scenario keys whose value is a list of files
LIST_KEYS = ("route_files", "additional_files")


def _ship(key: str, path: Path) -> ShippedFile:
    from adrrt_sumo.sumo_home import sumo_home

    digest = _sha256(path)
    try:
        rel = path.resolve().relative_to(sumo_home().resolve())
        return ShippedFile(key, path.name, digest, sumo_relative=rel.as_posix())
    except ValueError:
        if key == "sumocfg":
            return ShippedFile(key, path.name, digest, absolute_path=str(path.resolve()))
        return ShippedFile(key, path.name, digest, content=path.read_bytes())


def make_jobs(runs: list[RunSpec], timeout_s: float, artifacts: ArtifactTarget) -> list[RunJob]:
    """The jobs of ``runs``: each scenario file read once, its network resolved as the run would."""
    from adrrt_sumo.network.catalog import resolve_network
    from adrrt_sumo.scenario import load_scenario

    contents: dict[str, bytes] = {}
    nets: dict[str, str] = {}  # (scenario, overrides) -> its network's path
    shipped: dict[str, ShippedFile] = {}
    user_files: dict[str, Any] = {}  # (scenario, overrides) -> its SumoInput
    jobs = []
    for run in runs:
        if run.scenario not in contents:
            contents[run.scenario] = Path(run.scenario).read_bytes()
        key = json.dumps([run.scenario, run.overrides], default=str)
        if key not in nets:  # each (scenario, overrides) read once
            scenario = load_scenario(run.scenario, dict(run.overrides))
            nets[key], user_files[key] = str(resolve_network(scenario.net)), scenario.sumo
        net, sumo = nets[key], user_files[key]
        if net not in shipped:
            shipped[net] = _ship("net", Path(net))
        files = [shipped[net]]
        if sumo.config:
            files = [_ship("sumocfg", Path(sumo.config))]  # its network comes with it
        for list_key in LIST_KEYS:
            for p in getattr(sumo, list_key):
                files.append(shipped.setdefault(f"{list_key}:{p}", _ship(list_key, Path(p))))
        jobs.append(RunJob(run, run.scenario, contents[run.scenario], tuple(files), timeout_s, artifacts))
    return jobs


def package_versions() -> dict[str, str | None]:
    """``version_<package>`` columns (None where the package is missing)."""
    out: dict[str, str | None] = {}
    for name in VERSIONED:
        try:
            out[f"version_{name.replace('-', '_')}"] = metadata.version(name)
        except metadata.PackageNotFoundError:
            out[f"version_{name.replace('-', '_')}"] = None
    return out


def versions_line(versions: dict[str, str | None]) -> str:
    """``package_versions()`` as one line, for the report."""
    return ", ".join(f"{k[8:].replace('_', '-')} {v}" for k, v in versions.items() if v)


def _base_row(run: RunSpec) -> dict[str, Any]:
    return {"run_id": run.run_id, **{k: v for k, v in run.params.items() if k != "overrides"},
            "overrides": json.dumps(dict(run.overrides), sort_keys=True)}


def failed_row(run: RunSpec, failure: str) -> dict[str, Any]:
    """The row of a run that never returned one (its worker lost, an exception around it)."""
    return {**_base_row(run), "status": "failed", "failure": failure[:300], "artifacts": None}


@lru_cache(maxsize=16)
def _sumo_file(relative: str, sha256: str) -> str:
    from adrrt_sumo.sumo_home import sumo_home

    path = sumo_home() / relative
    if not path.is_file():
        raise SweepError(f"this worker's SUMO has no {relative} (SUMO_HOME {sumo_home()})")
    if _sha256(path) != sha256:
        raise SweepError(f"this worker's SUMO has another {relative} than the client's (sha256 differs)")
    return str(path)


def _materialise(job: RunJob, folder: Path) -> list[str]:
    """Write the scenario and its files into ``folder``; the ``--set`` arguments that point the run at
    them."""
    scenario = folder / "scenario" / Path(job.scenario_file).name
    scenario.parent.mkdir(parents=True, exist_ok=True)
    scenario.write_bytes(job.scenario_content)
    argv = [str(scenario)]
    lists: dict[str, list[str]] = {}
    for f in job.files:
        if f.content is not None:
            path = folder / "files" / f"{f.sha256[:16]}-{f.name}"
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_bytes(f.content)
            where = str(path)
        elif f.absolute_path is not None:
            if not Path(f.absolute_path).is_file() or _sha256(Path(f.absolute_path)) != f.sha256:
                raise SweepError(f"this worker does not see the client's {f.absolute_path} (a .sumocfg names its "
                                 "files relative to itself: run on a shared file system)")
            where = f.absolute_path
        else:
            where = _sumo_file(f.sumo_relative, f.sha256)
        if f.key in LIST_KEYS:
            lists.setdefault(f.key, []).append(where)
        else:
            argv += ["--set", f"{f.key}={json.dumps(where)}"]
    for key, paths in lists.items():
        argv += ["--set", f"{key}={json.dumps(paths)}"]
    return argv


def _run_argv(job: RunJob, files_argv: list[str], run_dir: Path) -> list[str]:
    run = job.run
    argv = [files_argv[0], "--planner", run.planner, "--seed", str(run.seed), "--out", str(run_dir), "--force"]
    if run.density_veh_per_h_per_km is not None:
        argv += ["--set", f"traffic.density_veh_per_h_per_km={run.density_veh_per_h_per_km!r}"]
    if run.demand_scale is not None:
        argv += ["--set", f"demand_scale={run.demand_scale!r}"]
    if run.share is not None:
        argv += ["--set", f"automated.share={run.share!r}"]
    for key, value in run.overrides:
        argv += ["--set", f"{key}={json.dumps(value)}"]
    return argv + files_argv[1:]  # the shipped files last: they replace what the scenario names


def _collect(run_dir: Path) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in sorted(run_dir.iterdir()) if p.is_file() and p.name != "run.pid"}


def _upload(run_dir: Path, url: str) -> None:
    try:
        import fsspec
    except ImportError:
        raise SweepError("--artifacts with a URL needs fsspec: pip install fsspec (and its backend)") from None
    fs, root = fsspec.core.url_to_fs(url)
    fs.makedirs(root, exist_ok=True)
    for p in sorted(run_dir.iterdir()):
        if p.is_file() and p.name != "run.pid":
            fs.put_file(str(p), f"{root}/{p.name}")


def execute_job(job: RunJob) -> dict[str, Any]:
    """Run one job in its own ``adrrt run`` process and return its row (never raises for a failed run:
    the row says why)."""
    run, t0 = job.run, time.perf_counter()
    row = _base_row(run)
    with tempfile.TemporaryDirectory(prefix=f"adrrt-{run.run_id[:40]}-") as tmp:
        tmp_dir = Path(tmp)
        if job.artifacts.kind == "folder":
            run_dir = Path(job.artifacts.location) / run.run_id
            row["artifacts"] = str(run_dir)
        else:
            run_dir = tmp_dir / "run"
            row["artifacts"] = f"{job.artifacts.location}/{run.run_id}" if job.artifacts.kind == "fsspec" else None
        try:
            files_argv = _materialise(job, tmp_dir)
        except (SweepError, OSError) as exc:
            row.update(status="failed", failure=str(exc)[:300])
            return _finish(row, t0)
        summary_path = run_dir / "summary.json"
        summary_path.unlink(missing_ok=True)  # a retried run must not report an earlier attempt's summary
        ended = launch_run(_run_argv(job, files_argv, run_dir), run_dir, job.timeout_s)
        if ended.exit_code is None:
            row.update(status="failed", failure=f"timeout after {job.timeout_s:g} s")
        elif ended.exit_code < 0:
            row.update(status="failed", failure=f"run process killed by signal {-ended.exit_code}")
        elif ended.exit_code == 2 or not summary_path.exists():
            row.update(status="failed", failure=(ended.last_line or f"exit code {ended.exit_code}, no output")[:300])
        else:
            summary = json.loads(summary_path.read_text())
            summary.pop("collision_events", None)
            summary.pop("vehicles", None)  # a fleet's per-vehicle rows stay in its vehicles.csv
            summary.pop("seed", None)
            share = summary.pop("share", None)
            if row.get("share") is None and share is not None:  # a fleet scenario run at its own share
                row["share"] = share
            row.update({k: v for k, v in summary.items() if k not in row})
            # an interrupted run (Ctrl-C reached it) is not a result: run again with the sweep
            row["status"] = "failed" if summary.get("outcome") in ("error", "interrupted") else "ok"
            row["failure"] = summary.get("reason", "") if row["status"] == "failed" else ""
        if job.artifacts.kind == "return" and run_dir.is_dir():
            row[RETURNED] = _collect(run_dir)
        elif job.artifacts.kind == "fsspec" and run_dir.is_dir():
            try:
                _upload(run_dir, row["artifacts"])
            except Exception as exc:  # noqa: BLE001 - a store that refuses is this run's failure, not the sweep's
                row.update(status="failed", failure=f"artefacts not stored at {row['artifacts']}: "
                                                     f"{type(exc).__name__}: {exc}"[:300], artifacts=None)
    return _finish(row, t0)


def _finish(row: dict[str, Any], t0: float) -> dict[str, Any]:
    versions = package_versions()
    row.update(run_wall_s=round(time.perf_counter() - t0, 3), host=socket.gethostname(),
               versions=versions_line(versions), **versions, python=platform.python_version(),
               finished_at=datetime.now(timezone.utc).isoformat(timespec="seconds"))
    return row
