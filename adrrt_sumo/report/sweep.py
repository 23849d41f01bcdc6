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
from adrrt_sumo.report.stats import mean_ci95_clipped as _mean_ci, wilson95
from adrrt_sumo.report.results import load_results
from adrrt_sumo.report.tables import markdown_table

__all__ = ["summary_table", "write_report", "METRICS"]

UNIT_TEXT = {"mps2": "m/s²", "mps3": "m/s³"}  # units as the column names spell them -> as printed

# metric column -> (label, unit); every one is >= 0, so intervals are clipped at 0
METRICS = {
    "travel_time_s": ("travel time", "s"),
    "planning_time_p95_ms": ("planning time p95", "ms"),
    "nodes_per_plan_mean": ("nodes per plan", ""),
    "min_gap_m": ("minimum gap", "m"),
    "lane_changes": ("lane changes", ""),
    "p95_lat_accel_mps2": ("lateral acceleration p95 (driven)", "mps2"),
    "max_lat_accel_mps2": ("lateral acceleration max (driven)", "mps2"),
    "p95_abs_jerk_mps3": ("jerk p95 (driven)", "mps3"),
}


def _succeeded(g: pd.DataFrame) -> pd.Series:
    """Runs that arrived without a collision (a failed run did not)."""
    arrived = g["arrived"].astype("boolean").fillna(False) if "arrived" in g else pd.Series(False, index=g.index)
    if "collisions" in g:
        crashed = g["collisions"].fillna(0) > 0
    else:  # rows written before the distinct count existed
        crashed = (g.get("collisions_sumo", 0) + g.get("collisions_own", 0)) > 0
    return (g.status == "ok") & arrived.astype(bool) & ~crashed


def summary_table(df: pd.DataFrame) -> pd.DataFrame:
    """One row per (scenario, planner, density): runs, success rate (arrived without collision) with its
    Wilson 95 % interval, collisions (distinct crashes), and for each metric the mean over seeds with its
    95 % interval (Student's t, clipped at 0; none from one seed) and ``*_n``, the number of runs it is
    over (travel time: the arrived runs; minimum gap: the runs that had a leader), the same aggregation
    the plots show; also the worst minimum gap and TTC over the seeds."""
    rows = []
    df = _with_axes(df)
    for (scenario, planner, density, scale), g in df.groupby(
            ["scenario", "planner", "density_veh_per_h_per_km", "demand_scale"], dropna=False):
        ok = g[g.status == "ok"]
        won = _succeeded(g)
        rate, rate_lo, rate_hi = wilson95(int(won.sum()), len(g))
        coll = ok["collisions"].fillna(0).sum() if "collisions" in ok else \
            ok.get("collisions_sumo", pd.Series(dtype=float)).fillna(0).sum()
        row = {"scenario": scenario, "planner": planner, "density_veh_per_h_per_km": density,
               "demand_scale": scale, "runs": len(g),
               "failed_runs": int((g.status != "ok").sum()), "success_rate": round(rate, 3),
               "success_ci95_low": round(rate_lo, 3), "success_ci95_high": round(rate_hi, 3),
               "collisions": int(coll)}
        arrived = ok[ok["arrived"].astype("boolean").fillna(False).astype(bool)] if "arrived" in ok else ok
        for col, (_, unit) in METRICS.items():
            source = arrived if col == "travel_time_s" else ok
            m, lo, hi = _mean_ci(source[col]) if col in source else (math.nan,) * 3
            base = (col.removesuffix(f"_{unit}") if unit else col).removesuffix("_mean")
            suffix = f"_{unit}" if unit else ""
            row.update({f"{base}_mean{suffix}": round(m, 3), f"{base}_ci95_low{suffix}": round(lo, 3),
                        f"{base}_ci95_high{suffix}": round(hi, 3),
                        f"{base}_n": int(source[col].notna().sum()) if col in source else 0})
        for col in ("min_gap_m", "min_ttc_s"):
            worst = ok[col].min() if col in ok and ok[col].notna().any() else math.nan
            row[f"worst_{col}"] = round(float(worst), 3)
        if "path_cost_mean_m" in ok:
            row["path_cost_mean_m"] = round(float(ok["path_cost_mean_m"].mean()), 2)
        rows.append(row)
    table = pd.DataFrame(rows).sort_values(["scenario", "planner", "density_veh_per_h_per_km", "demand_scale"])
    if table["demand_scale"].isna().all():  # a density sweep: the column it never used stays out
        table = table.drop(columns="demand_scale")
    return table.reset_index(drop=True)


# the report's own table: the columns that answer a sweep's question (how each planner does as the
# traffic grows); every other column is in summary.csv
READER_METRICS = ("travel_time_s", "min_gap_m", "p95_lat_accel_mps2", "planning_time_p95_ms")


def reader_table(table: pd.DataFrame) -> pd.DataFrame:
    """A few columns of ``summary_table`` for people: the traffic axis, runs, success with its interval,
    crashes, and the means of ``READER_METRICS`` with their intervals; a mean over fewer runs than the
    row's is marked "n=k of N"."""
    axis = "demand_scale" if "demand_scale" in table and table["demand_scale"].notna().any() \
        and not table["density_veh_per_h_per_km"].notna().any() else "density_veh_per_h_per_km"

    def num(v) -> str:
        return "-" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{v:.3g}"

    out = []
    for r in table.to_dict("records"):
        row = {"scenario": r["scenario"], "planner": r["planner"],
               "density [veh/h/km]" if axis.startswith("density") else "demand scale": num(r[axis]),
               "runs": r["runs"],
               "success [95 %]": f"{num(r['success_rate'])} [{num(r['success_ci95_low'])}, "
                                 f"{num(r['success_ci95_high'])}]",
               "crashes": r["collisions"]}
        for col in READER_METRICS:
            label, unit = METRICS[col]
            base = (col.removesuffix(f"_{unit}") if unit else col).removesuffix("_mean")
            suffix = f"_{unit}" if unit else ""
            m, lo, hi = (r.get(f"{base}_{k}{suffix}") for k in ("mean", "ci95_low", "ci95_high"))
            cell = num(m)
            if m is not None and not math.isnan(m) and lo is not None and not math.isnan(lo):
                cell += f" [{num(lo)}, {num(hi)}]"
            n = r.get(f"{base}_n")
            if n and n < r["runs"]:  # none at all (SUMO's driver plans nothing) is just "-"
                cell += f" (n={n} of {r['runs']})"
            row[f"{label} [{UNIT_TEXT.get(unit, unit)}]" if unit else label] = cell
        out.append(row)
    return pd.DataFrame(out)


def _with_axes(df: pd.DataFrame) -> pd.DataFrame:
    """``df`` with both traffic axes as columns (runs of density sweeps have no demand scale)."""
    if "demand_scale" not in df:
        df = df.assign(demand_scale=np.nan)
    return df


def _traffic_axis(df: pd.DataFrame) -> tuple[str, str]:
    """(column, axis label) of the sweep's traffic axis: SUMO's demand scale where it varies, else density."""
    if "demand_scale" in df and (df["demand_scale"].nunique() > 1 or df["density_veh_per_h_per_km"].isna().all()):
        return "demand_scale", "demand scale (SUMO --scale)"
    return "density_veh_per_h_per_km", "background traffic [veh/h/km]"


def _plots(df: pd.DataFrame, out: Path) -> list[Path]:
    """Per scenario, a grid of panels (3 a row): success rate (Wilson interval) and each metric (mean and 95 % interval
    over seeds, the table's numbers) against density, one line per planner; written as PDF and 300 dpi PNG.
    Returns the PNGs."""
    from adrrt_sumo.report.plots import pyplot

    plt = pyplot()
    paths = []
    axis, axis_label = _traffic_axis(df)
    for scenario, g_all in df.groupby("scenario"):
        g = g_all[g_all.status == "ok"]
        rows = math.ceil((1 + len(METRICS)) / 3)
        fig, axes = plt.subplots(rows, 3, figsize=(12, 3.5 * rows))
        axes = axes.ravel()
        ax = axes[0]
        for planner, gp in g_all.groupby("planner"):
            pts = [(d, *wilson95(int(_succeeded(gd).sum()), len(gd))) for d, gd in gp.groupby(axis)]
            d, m, lo, hi = (np.array(x, dtype=float) for x in zip(*pts))
            ax.plot(d, m, marker="o", label=planner)
            ax.fill_between(d, lo, hi, alpha=0.2)
        ax.set_ylim(-0.05, 1.05)
        ax.set_ylabel("success rate")
        ax.set_title("success (arrived, no collision)", fontsize=9)
        for ax, (col, (label, unit)) in zip(axes[1:], METRICS.items()):
            for planner, gp in g.groupby("planner"):
                source = gp[gp["arrived"].astype("boolean").fillna(False).astype(bool)] if col == "travel_time_s" else gp
                if col not in source or source[col].isna().all():
                    continue
                runs = g_all[g_all.planner == planner].groupby(axis).size()
                pts = [(d, *_mean_ci(gd[col]), int(gd[col].notna().sum())) for d, gd in source.groupby(axis)]
                d, m, lo, hi, n = (np.array(x, dtype=float) for x in zip(*pts))
                (line,) = ax.plot(d, m, marker="o", label=planner)
                if np.isfinite(lo).any():
                    ax.fill_between(d, lo, hi, alpha=0.2)
                for di, mi, ni in zip(d, m, n):  # a mean over fewer runs than the others is marked
                    if np.isfinite(mi) and ni < runs.get(di, ni):
                        ax.annotate(f"n={int(ni)} of {int(runs[di])}", (di, mi), xytext=(4, 4),
                                    textcoords="offset points", fontsize=7, color=line.get_color())
            ax.set_ylabel(f"[{UNIT_TEXT.get(unit, unit)}]" if unit else "")
            ax.set_title(label, fontsize=9)
        for ax in axes[1 + len(METRICS):]:
            ax.set_visible(False)
        for ax in axes[:1 + len(METRICS)]:
            ax.set_xlabel(axis_label, fontsize=8)
            ax.grid(alpha=0.3)
        axes[0].legend(fontsize=8)
        fig.suptitle(f"{scenario}: mean over seeds with its 95 % interval (Student's t); success with Wilson's; "
                     "n=k of N: a mean over fewer runs than the others", fontsize=10)
        fig.tight_layout()
        path = out / f"{safe_name(scenario)}.png"
        fig.savefig(path, dpi=300)
        fig.savefig(path.with_suffix(".pdf"))
        plt.close(fig)
        paths.append(path)
    return paths


def write_report(results_dir: str | os.PathLike[str], out_dir: str | os.PathLike[str]) -> Path:
    """Tables (CSV and markdown) and plots for a sweep folder; returns the markdown report's path."""
    from adrrt_sumo.report.penetration import penetration_plots, penetration_table

    df = load_results(results_dir)
    out = prepare_out_dir(out_dir)
    is_fleet = df["kind"].eq("fleet") if "kind" in df else pd.Series(False, index=df.index)
    if "share" in df:  # a failed fleet run has no kind: its share says it
        is_fleet |= df["share"].notna()
    fleet, single = df[is_fleet], df[~is_fleet]
    df.to_csv(out / "runs.csv", index=False)
    sections, plots = [], []
    if len(single):
        table = summary_table(single)
        table.to_csv(out / "summary.csv", index=False)
        plots += _plots(single, out)
        sections += ["## Summary per scenario, planner and density", "",
                     "Success: arrived without a collision (Wilson 95 % interval); crashes: distinct collisions "
                     "over the runs; other cells: the mean over the runs with its 95 % interval (Student's t; none "
                     "from one run), marked \"n=k of N\" when fewer runs had a value (travel time: the arrived "
                     "runs; minimum gap: the runs with a leader). Every other column (the worst minimum gap and "
                     "TTC among them) is in `summary.csv`; every run in `runs.csv`.", "",
                     markdown_table(reader_table(table)), ""]
    if len(fleet):
        table = penetration_table(fleet)
        table.to_csv(out / "penetration.csv", index=False)
        plots += penetration_plots(fleet, out)
        sections += ["## Traffic against the share of automated vehicles", "",
                     "Per scenario, planner and share: mean over seeds with its 95 % interval (Student's t); "
                     "`sumo` drives the same vehicles with SUMO's own driver. Delay is tripinfo's timeLoss.", "",
                     markdown_table(table), ""]
    manifest = Path(results_dir) / "sweep.json"
    definition = json.loads(manifest.read_text()).get("definition", {}) if manifest.exists() else {}
    versions = sorted(set(df["versions"].dropna())) if "versions" in df else []
    hosts = sorted(set(df["host"].dropna())) if "host" in df else []
    lines = [f"# Sweep report: {definition.get('name', Path(results_dir).name)}", "",
             f"Results: `{results_dir}` ({len(df)} runs, {int((df.status != 'ok').sum())} failed). "
             f"Hosts: {', '.join(hosts)}. Report made on {platform.node()} ({platform.platform()}).", "",
             f"Software: {'; '.join(versions)}", "", "## Sweep definition", "", "```json",
             json.dumps(definition, indent=1, default=str), "```", "", *sections]
    failed = df[df.status != "ok"]
    if len(failed):
        lines += ["## Failed runs", ""] + [f"- {r.run_id}: {r.failure}" for r in failed.itertuples()] + [""]
    lines += ["## Plots", ""] + [f"![{p.stem}]({p.name})" for p in plots]
    path = out / "report.md"
    path.write_text("\n".join(lines) + "\n")
    return path
