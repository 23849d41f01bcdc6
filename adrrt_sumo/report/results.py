"""A sweep's results dataset (``results/RUN_ID.parquet``, one row per finished run): its columns and
their types, and reading it back.

Every row file has the same columns and types (``column_types``), so the folder reads as one dataset;
``sweep/runner`` writes the rows.
"""

from __future__ import annotations

import os
from pathlib import Path

import pandas as pd

from adrrt_sumo.errors import SweepError

__all__ = ["load_results", "column_types", "TIMING_COLUMNS", "VERSIONED"]

# columns that depend on the machine and its load, not on the run's inputs (plans_time_capped counts the
# plans that hit their time ceiling: nonzero means the run itself depended on the load)
TIMING_COLUMNS = ("wall_time_s", "ego_wall_time_s", "planning_time_p50_ms", "planning_time_p95_ms",
                  "planning_time_max_ms", "run_wall_s", "host", "finished_at", "plans_time_capped", "wall_sumo_step_s",
                  "wall_perception_s", "wall_planning_s", "wall_collision_check_s", "wall_speed_control_s",
                  "wall_write_back_s", "wall_other_s", "artifacts",
                  # a fleet's
                  "wall_automated_s", "wall_per_sim_s_ms", "wall_per_automated_step_ms", "av_planning_time_p95_ms",
                  "av_plans_time_capped")
# the packages whose version each row records (its ``version_<package>`` columns)
VERSIONED = ("adrrt-sumo", "eclipse-sumo", "libsumo", "numba", "numpy", "shapely", "pandas")


def column_types() -> dict[str, str]:
    """Every column a row can have and its type, so that all files of the results dataset share one
    schema (a run whose summary lacks a value, or a failed run with no summary at all, stores nulls)."""
    from dataclasses import fields

    from adrrt_sumo.metrics.fleet import FleetSummary
    from adrrt_sumo.metrics.summary import RunSummary

    kinds = {"str": "string", "bool": "bool_", "int": "int64"}
    types = {"run_id": "string", "scenario": "string", "density_veh_per_h_per_km": "float64",
             "demand_scale": "float64", "share": "float64", "seed": "int64",
             "planner": "string", "overrides": "string"}
    for f in (*fields(RunSummary), *fields(FleetSummary)):
        kind = str(f.type).split(" | ")[0]
        if f.name not in types and f.name not in ("collision_events", "vehicles"):
            if kind in kinds:
                types[f.name] = kinds[kind]
            elif kind == "float":
                types[f.name] = "float64"
    types.update({f"version_{name.replace('-', '_')}": "string" for name in VERSIONED})
    types.update(status="string", failure="string", run_wall_s="float64", host="string", versions="string",
                 python="string", finished_at="string", artifacts="string")
    return types


def _not_a_sweep(folder: Path) -> str:
    """Why ``folder`` has no sweep results, in one line."""
    what = "a folder `adrrt sweep --out` wrote, or a planner benchmark's with benchmark.json"
    if not folder.exists():
        return f"{folder} does not exist (give {what})"
    if not folder.is_dir():
        return f"{folder} is a file, not a sweep's folder (give {what})"
    if (folder / "results").is_dir():
        return f"{folder} is a sweep's folder with no finished run yet ({folder / 'results'} is empty)"
    runs = sorted(p.name for p in folder.iterdir() if (p / "summary.json").is_file())
    if (folder / "summary.json").is_file():
        return f"{folder} is one run's folder, not a sweep's (its summary.json is the run's result; give {what})"
    if runs:
        return (f"{folder} holds run folders ({runs[0]}{f' and {len(runs) - 1} more' if len(runs) > 1 else ''}), "
                f"not a sweep: `adrrt report {folder / runs[0]}` reports one run; for many, give {what}")
    return f"{folder} is not a sweep's folder (no results/ in it; give {what})"


def load_results(out_dir: str | os.PathLike[str]) -> pd.DataFrame:
    """Every finished run's row of a sweep folder (its ``results`` dataset) as one DataFrame."""
    folder = Path(out_dir)
    results = folder / "results"
    files = sorted(results.glob("*.parquet"))
    if not files:
        raise SweepError(_not_a_sweep(folder))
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
    for name, kind in column_types().items():
        if kind == "bool_" and name in df:
            df[name] = df[name].astype("boolean")
    if "finished_at" in df:
        df["finished_at"] = pd.to_datetime(df["finished_at"], errors="coerce", utc=True)
    return df
