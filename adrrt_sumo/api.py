"""The Python API, for scripts and notebooks: run a scenario, run a sweep, read what they wrote.

>>> from adrrt_sumo import api                                   # doctest: +SKIP
>>> result = api.run("arterial_overtake", seed=2, out="results/overtake-2")  # doctest: +SKIP
>>> result.summary.outcome, result.summary.travel_time_s        # doctest: +SKIP
>>> result.trajectory[["time_s", "x_m", "y_m", "speed_mps"]]     # doctest: +SKIP

Each run is its own ``adrrt run`` process (libsumo holds one simulation per process, and a run that
fails or is interrupted cannot take the notebook's kernel with it); its folder is then read back.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pandas as pd

from adrrt_sumo.errors import AdrrtError, ScenarioError
from adrrt_sumo.metrics.fleet import FleetSummary
from adrrt_sumo.metrics.read import read_summary
from adrrt_sumo.metrics.summary import RunSummary

__all__ = ["RunResult", "run", "read_run", "run_sweep", "read_sweep"]


@dataclass(frozen=True)
class RunResult:
    """One run's results: ``summary`` (a ``RunSummary``, or a ``FleetSummary`` for a scenario with
    ``[automated]``), ``trajectory`` (``trajectory.csv``: one row per step; a fleet's
    ``trajectories.csv``, with a ``vehicle`` column), the run's ``folder`` and its exit ``code`` (0
    arrived, 1 not, 130 interrupted)."""

    summary: RunSummary | FleetSummary
    trajectory: pd.DataFrame
    folder: Path
    code: int = 0


def read_run(folder: str | os.PathLike[str]) -> RunResult:
    """A finished run's folder (``summary.json`` and its trajectory) read back; raises ``ScenarioError``
    naming the folder when it holds no run."""
    folder = Path(folder)
    path = folder / "summary.json"
    if not path.is_file():
        raise ScenarioError(f"{folder} is not a run's folder (no summary.json)")
    summary = read_summary(path)
    name = "trajectories.csv" if isinstance(summary, FleetSummary) else "trajectory.csv"
    table = pd.read_csv(folder / name) if (folder / name).is_file() and (folder / name).stat().st_size > 1 \
        else pd.DataFrame()
    if "lane_index" in table:
        table["lane_index"] = table["lane_index"].astype("Int64")
    outcome = summary.outcome
    return RunResult(summary, table, folder, 0 if outcome == "arrived" else 130 if outcome == "interrupted" else 1)


def run(scenario: str | os.PathLike[str] | None = None, *, sumocfg: str | os.PathLike[str] | None = None,
        ego_id: str | None = None, origin: str | None = None, destination: str | None = None,
        planner: str | None = None, seed: int | None = None, out: str | os.PathLike[str] | None = None,
        force: bool = False, lights: str | None = None, set: dict[str, Any] | None = None) -> RunResult:
    """Run one scenario as ``adrrt run`` does and read its folder: ``scenario`` a scenario file or a
    shipped scenario's name, or ``sumocfg`` with ``ego_id`` (or ``origin`` and ``destination``);
    ``set`` overrides scenario keys (``{"duration_s": 60}``). ``out`` is the run's folder; without it,
    ``adrrt run``'s own default, ``results/NAME-PLANNER-seedK`` under the current folder (reused by the
    next run of the same name, planner and seed, as on the command line). Bad input raises ``AdrrtError``
    with the command's one-line message; nothing is written then."""
    from adrrt_sumo.sim.command import run_folder

    if (scenario is None) == (sumocfg is None):
        raise ScenarioError("give a scenario (a file or a shipped scenario's name) or sumocfg=, not both")
    argv = [str(scenario)] if scenario is not None else ["--sumocfg", str(sumocfg)]
    for flag, value in (("--ego-id", ego_id), ("--from", origin), ("--to", destination), ("--planner", planner),
                        ("--seed", seed), ("--lights", lights)):
        if value is not None:
            argv.append(f"{flag}={value}")
    for key, value in (set or {}).items():
        argv += ["--set", f"{key}={json.dumps(value)}"]
    if out is None:  # the command line's default folder, which it reuses (as --force would)
        out, force = run_folder(argv), True
    argv += [f"--out={out}"] + (["--force"] if force else [])
    done = subprocess.run([sys.executable, "-m", "adrrt_sumo.sim.command", *argv], capture_output=True, text=True,
                          env={**os.environ, "ADRRT_NO_PROGRESS": "1"})
    if done.returncode == 2 or not (Path(out) / "summary.json").is_file():
        lines = [ln for ln in done.stderr.splitlines() if ln.startswith("adrrt: error:")]
        raise AdrrtError(lines[-1].removeprefix("adrrt: error: ") if lines else
                         (done.stderr.strip().splitlines() or [f"adrrt run exited with {done.returncode}"])[-1])
    result = read_run(out)
    return RunResult(result.summary, result.trajectory, result.folder, done.returncode)


def run_sweep(sweep: str | os.PathLike[str], out: str | os.PathLike[str], *, workers: int | None = None,
              retry_failed: bool = False, progress: bool | None = None) -> pd.DataFrame:
    """Run a sweep file's missing runs into ``out`` on ``workers`` local processes (default: the
    machine's cores) and return every finished run's row (``read_sweep``). Call it under ``if __name__
    == "__main__":`` in a script (multiprocessing's rule)."""
    from adrrt_sumo.files import prepare_out_dir
    from adrrt_sumo.sweep.executors import make_executor
    from adrrt_sumo.sweep.runner import run_sweep as _run_sweep
    from adrrt_sumo.sweep.spec import load_sweep

    spec = load_sweep(sweep)
    executor = make_executor(workers)
    try:
        prepare_out_dir(out)
        _run_sweep(spec, out, executor, retry_failed=retry_failed, progress=progress)
    finally:
        executor.close()
    return read_sweep(out)


def read_sweep(folder: str | os.PathLike[str]) -> pd.DataFrame:
    """A sweep folder's rows (one per run: its parameters, status and every summary metric)."""
    from adrrt_sumo.sweep.runner import load_results

    return load_results(folder)
