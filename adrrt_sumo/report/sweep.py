"""Sweep reports: pandas tables per scenario and planner versus density, plots, and a markdown report."""

from __future__ import annotations

import json
import math
import os
import platform
from pathlib import Path

import numpy as np
import pandas as pd

from adrrt_sumo.files import prepare_out_dir, safe_name
from adrrt_sumo.report.stats import ci95
from adrrt_sumo.report.tables import markdown_table
from adrrt_sumo.sweep.runner import load_results

__all__ = ["summary_table", "write_report", "METRICS"]

# metric column -> (label, unit)
METRICS = {
    "travel_time_s": ("travel time", "s"),
    "planning_time_p95_ms": ("planning time p95", "ms"),
    "nodes_per_plan_mean": ("nodes per plan", ""),
    "min_gap_m": ("minimum gap", "m"),
    "lane_changes": ("lane changes", ""),
}


def summary_table(df: pd.DataFrame) -> pd.DataFrame:
    """One row per (scenario, planner, density): success rate, collisions, travel time mean and 95 %
    interval over seeds, planning time p50/p95, nodes per plan, path cost, minimum gap and TTC, lane
    changes."""
    rows = []
    for (scenario, planner, density), g in df.groupby(["scenario", "planner", "density_veh_per_h_per_km"]):
        ok = g[g.status == "ok"]
        arrived = ok[ok.get("arrived", pd.Series(dtype=bool)).fillna(False).astype(bool)] if "arrived" in ok else ok
        tt, lo, hi = ci95(arrived["travel_time_s"]) if "travel_time_s" in arrived else (math.nan,) * 3
        coll = int(ok.get("collisions_sumo", pd.Series(dtype=float)).fillna(0).sum() +
                   ok.get("collisions_own", pd.Series(dtype=float)).fillna(0).sum())
        rows.append({
            "scenario": scenario, "planner": planner, "density_veh_per_h_per_km": density, "runs": len(g),
            "failed_runs": int((g.status != "ok").sum()),
            "success_rate": round(len(arrived) / len(g), 3) if len(g) else math.nan,
            "collisions": coll,
            "travel_time_mean_s": round(tt, 2), "travel_time_ci95_low_s": round(lo, 2),
            "travel_time_ci95_high_s": round(hi, 2),
            "planning_p50_ms": round(float(ok["planning_time_p50_ms"].median()), 3) if "planning_time_p50_ms" in ok and ok["planning_time_p50_ms"].notna().any() else math.nan,
            "planning_p95_ms": round(float(ok["planning_time_p95_ms"].median()), 3) if "planning_time_p95_ms" in ok and ok["planning_time_p95_ms"].notna().any() else math.nan,
            "nodes_per_plan": round(float(ok["nodes_per_plan_mean"].mean()), 1) if "nodes_per_plan_mean" in ok and ok["nodes_per_plan_mean"].notna().any() else math.nan,
            "path_cost_m": round(float(ok["path_cost_mean_m"].mean()), 2) if "path_cost_mean_m" in ok and ok["path_cost_mean_m"].notna().any() else math.nan,
            "min_gap_m": round(float(ok["min_gap_m"].min()), 2) if "min_gap_m" in ok and ok["min_gap_m"].notna().any() else math.nan,
            "min_ttc_s": round(float(ok["min_ttc_s"].min()), 2) if "min_ttc_s" in ok and ok["min_ttc_s"].notna().any() else math.nan,
            "lane_changes_mean": round(float(ok["lane_changes"].mean()), 2) if "lane_changes" in ok and len(ok) else math.nan,
        })
    return pd.DataFrame(rows).sort_values(["scenario", "planner", "density_veh_per_h_per_km"]).reset_index(drop=True)


def _plots(df: pd.DataFrame, out: Path) -> list[Path]:
    from adrrt_sumo.report.plots import pyplot

    plt = pyplot()
    paths = []
    ok = df[df.status == "ok"]
    for scenario, g in ok.groupby("scenario"):
        fig, axes = plt.subplots(1, len(METRICS) + 1, figsize=(4 * (len(METRICS) + 1), 3.6))
        for ax, (col, (label, unit)) in zip(axes, METRICS.items()):
            for planner, gp in g.groupby("planner"):
                if col not in gp or gp[col].isna().all():
                    continue
                stats = [(d, *ci95(gd[col])) for d, gd in gp.groupby("density_veh_per_h_per_km")]
                d, m, lo, hi = (np.array(x, dtype=float) for x in zip(*stats))
                ax.plot(d, m, marker="o", label=planner)
                ax.fill_between(d, lo, hi, alpha=0.2)
            ax.set_xlabel("density [veh/h/km]")
            ax.set_ylabel(f"{label} [{unit}]" if unit else label)
            ax.set_title(label, fontsize=9)
        ax = axes[-1]
        for planner, gp in df[df.scenario == scenario].groupby("planner"):
            rate = gp.groupby("density_veh_per_h_per_km").apply(
                lambda x: float((x.status == "ok").mul(x.get("arrived", True)).astype(bool).mean()), include_groups=False)
            ax.plot(rate.index, rate.values, marker="o", label=planner)
        ax.set_ylim(-0.05, 1.05)
        ax.set_xlabel("density [veh/h/km]")
        ax.set_title("success rate", fontsize=9)
        axes[0].legend(fontsize=8)
        fig.suptitle(scenario)
        fig.tight_layout()
        path = out / f"{safe_name(scenario)}.png"
        fig.savefig(path, dpi=90)
        plt.close(fig)
        paths.append(path)
    return paths


def write_report(results_dir: str | os.PathLike[str], out_dir: str | os.PathLike[str]) -> Path:
    """Tables (CSV and markdown) and plots for a sweep folder; returns the markdown report's path."""
    df = load_results(results_dir)
    out = prepare_out_dir(out_dir)
    table = summary_table(df)
    table.to_csv(out / "summary.csv", index=False)
    df.to_csv(out / "runs.csv", index=False)
    plots = _plots(df, out)
    manifest = Path(results_dir) / "sweep.json"
    definition = json.loads(manifest.read_text()).get("definition", {}) if manifest.exists() else {}
    versions = sorted(set(df["versions"].dropna())) if "versions" in df else []
    hosts = sorted(set(df["host"].dropna())) if "host" in df else []
    lines = [f"# Sweep report: {definition.get('name', Path(results_dir).name)}", "",
             f"Results: `{results_dir}` ({len(df)} runs, {int((df.status != 'ok').sum())} failed). "
             f"Hosts: {', '.join(hosts)}. Report made on {platform.node()} ({platform.platform()}).", "",
             f"Software: {'; '.join(versions)}", "", "## Sweep definition", "", "```json",
             json.dumps(definition, indent=1, default=str), "```", "", "## Summary per scenario, planner and density",
             "", markdown_table(table), ""]
    failed = df[df.status != "ok"]
    if len(failed):
        lines += ["## Failed runs", ""] + [f"- {r.run_id}: {r.failure}" for r in failed.itertuples()] + [""]
    lines += ["## Plots", ""] + [f"![{p.stem}]({p.name})" for p in plots]
    path = out / "report.md"
    path.write_text("\n".join(lines) + "\n")
    return path
