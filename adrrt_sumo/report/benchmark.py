"""Reports of a synthetic planner benchmark (Table I, ``analysis/table1.py``) the way sweeps are
reported: a pandas table per scenario and planner with 95 % intervals over the seeds, a plot, and a
markdown report with the command and the machine.

A benchmark folder holds ``benchmark.json`` (``name``, ``runs_file``, ``command``, ``machine``,
``termination``) and the runs file it names: one row per run with at least ``scenario``, ``planner``,
``seed``, ``solved``, ``nodes``, ``time_s``, ``time_to_first_s``, ``cost_m`` and ``optimum_m``.
"""

from __future__ import annotations

import json
import math
import os
from pathlib import Path

import numpy as np
import pandas as pd

from adrrt_sumo.errors import AdrrtError
from adrrt_sumo.files import prepare_out_dir
from adrrt_sumo.report.stats import ci95

__all__ = ["is_benchmark", "load_benchmark", "benchmark_table", "write_benchmark_report"]

REQUIRED = ("scenario", "planner", "seed", "solved", "nodes", "time_s", "time_to_first_s", "cost_m", "optimum_m")
# plotted column -> (label, unit)
PLOTTED = {"nodes": ("tree nodes", ""), "time_s": ("time taken", "s"), "time_to_first_ms": ("time to first", "ms"),
           "cost_over_optimum": ("path cost / optimum", "")}


def is_benchmark(folder: str | os.PathLike[str]) -> bool:
    return (Path(folder) / "benchmark.json").is_file()


def _meta(folder: Path) -> dict:
    path = folder / "benchmark.json"
    try:
        meta = json.loads(path.read_text())
    except (OSError, json.JSONDecodeError) as exc:
        raise AdrrtError(f"{path}: not a readable benchmark description ({exc})") from None
    if not isinstance(meta, dict) or not isinstance(meta.get("runs_file"), str):
        raise AdrrtError(f"{path}: needs a 'runs_file' naming the runs CSV")
    return meta


def load_benchmark(folder: str | os.PathLike[str]) -> pd.DataFrame:
    """A benchmark folder's runs as a DataFrame (plus ``time_to_first_ms`` and ``cost_over_optimum``,
    NaN for unsolved runs)."""
    folder = Path(folder)
    runs = folder / _meta(folder)["runs_file"]
    try:
        df = pd.read_csv(runs)
    except (OSError, pd.errors.ParserError, pd.errors.EmptyDataError) as exc:
        raise AdrrtError(f"{runs}: cannot read the benchmark runs ({exc})") from None
    missing = [c for c in REQUIRED if c not in df.columns]
    if missing:
        raise AdrrtError(f"{runs}: missing column(s) {', '.join(missing)}")
    solved = df.solved.astype(bool)
    df["solved"] = solved
    df["time_to_first_ms"] = np.where(solved, 1000.0 * df.time_to_first_s.astype(float), np.nan)
    df["cost_over_optimum"] = np.where(solved, df.cost_m.astype(float) / df.optimum_m.astype(float), np.nan)
    return df


def benchmark_table(df: pd.DataFrame) -> pd.DataFrame:
    """One row per (scenario, planner), scenarios in their order of appearance: runs, success rate,
    nodes and time taken (mean and 95 % interval), time to the first solution (median, p95), total and
    average path cost of the solved runs (m), cost / optimum (mean and 95 % interval)."""
    rows = []
    for (scenario, planner), g in df.groupby(["scenario", "planner"], sort=False):
        solved = g[g.solved]
        nodes, nodes_lo, nodes_hi = ci95(g.nodes)
        t, t_lo, t_hi = ci95(g.time_s)
        cost, cost_lo, cost_hi = ci95(solved.cost_m)
        ratio, ratio_lo, ratio_hi = ci95(solved.cost_over_optimum)
        first = solved.time_to_first_ms.dropna()
        rows.append({
            "scenario": scenario, "planner": planner, "runs": len(g),
            "success_rate": round(len(solved) / len(g), 3),
            "nodes_mean": round(nodes, 1), "nodes_ci95_low": round(nodes_lo, 1), "nodes_ci95_high": round(nodes_hi, 1),
            "time_mean_s": round(t, 5), "time_ci95_low_s": round(t_lo, 5), "time_ci95_high_s": round(t_hi, 5),
            "time_to_first_p50_ms": round(float(first.median()), 3) if len(first) else math.nan,
            "time_to_first_p95_ms": round(float(first.quantile(0.95)), 3) if len(first) else math.nan,
            "total_cost_m": round(float(solved.cost_m.sum()), 2),
            "average_cost_m": round(cost, 3), "average_cost_ci95_low_m": round(cost_lo, 3),
            "average_cost_ci95_high_m": round(cost_hi, 3),
            "cost_over_optimum_mean": round(ratio, 4), "cost_over_optimum_ci95_low": round(ratio_lo, 4),
            "cost_over_optimum_ci95_high": round(ratio_hi, 4),
        })
    return pd.DataFrame(rows)


def _plot(df: pd.DataFrame, path: Path, title: str) -> Path:
    from adrrt_sumo.report.plots import pyplot

    plt = pyplot()
    scenarios = list(dict.fromkeys(df.scenario))
    planners = list(dict.fromkeys(df.planner))
    fig, axes = plt.subplots(1, len(PLOTTED), figsize=(4.2 * len(PLOTTED), 3.6))
    width = 0.8 / max(1, len(planners))
    for ax, (col, (label, unit)) in zip(axes, PLOTTED.items()):
        for k, planner in enumerate(planners):
            stats = [ci95(df[(df.scenario == s) & (df.planner == planner)][col]) for s in scenarios]
            m, lo, hi = (np.array(x, dtype=float) for x in zip(*stats))
            x = np.arange(len(scenarios)) + (k - (len(planners) - 1) / 2) * width
            ax.errorbar(x, m, yerr=[m - lo, hi - m], fmt="o", capsize=3, label=planner)
        ax.set_xticks(np.arange(len(scenarios)), scenarios)
        ax.set_ylabel(f"{label} [{unit}]" if unit else label)
        ax.set_title(f"{label} (mean, 95 % interval)", fontsize=9)
    axes[0].legend(fontsize=8)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return path


def write_benchmark_report(folder: str | os.PathLike[str], out_dir: str | os.PathLike[str]) -> Path:
    """``summary.csv``, ``runs.csv``, ``benchmark.png`` and ``report.md`` for a benchmark folder;
    returns the markdown report's path."""
    from adrrt_sumo.report.tables import markdown_table

    folder = Path(folder)
    meta = _meta(folder)
    df = load_benchmark(folder)
    out = prepare_out_dir(out_dir)
    table = benchmark_table(df)
    table.to_csv(out / "summary.csv", index=False)
    df.to_csv(out / "runs.csv", index=False)
    name = meta.get("name", folder.name)
    plot = _plot(df, out / "benchmark.png", name)
    lines = [f"# Planner benchmark report: {name}", "",
             f"Results: `{folder}` ({len(df)} runs, {int((~df.solved).sum())} unsolved).", "",
             f"Command: `{meta.get('command', '?')}`", "", f"Machine: {meta.get('machine', '?')}", "",
             f"Termination: {meta.get('termination', '?')}", "",
             "## Per scenario and planner", "", markdown_table(table), "",
             "Means with 95 % intervals over the seeds (Student's t); costs over the solved runs.", "",
             "## Plot", "", f"![{plot.stem}]({plot.name})"]
    path = out / "report.md"
    path.write_text("\n".join(lines) + "\n")
    return path
