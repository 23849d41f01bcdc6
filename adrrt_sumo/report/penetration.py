"""Penetration-rate reports: the whole traffic's metrics of fleet runs against the share of automated
vehicles, one line per planner (``sumo``: the same vehicles driven by SUMO), mean and 95 % interval over
seeds."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd

from adrrt_sumo.files import safe_name
from adrrt_sumo.report.stats import mean_ci95_clipped as _mean_ci, wilson95

__all__ = ["FLEET_METRICS", "penetration_table", "penetration_plots"]

# column -> (label, unit)
FLEET_METRICS = {
    "delay_mean_s": ("delay (timeLoss), all vehicles", "s"),
    "delay_sumo_driven_mean_s": ("delay, SUMO-driven vehicles", "s"),
    "delay_automated_mean_s": ("delay, automated vehicles", "s"),
    "travel_time_mean_s": ("travel time, all vehicles", "s"),
    "throughput_veh_per_h": ("throughput (arrivals)", "veh/h"),
    "teleports": ("teleports", ""),
    "traffic_collisions_sumo": ("collisions SUMO reported", ""),
    "ssm_conflicts": ("SSM conflicts (TTC < 10 s)", ""),
    "av_planning_time_p95_ms": ("planning p95, worst automated vehicle", "ms"),
    "wall_per_sim_s_ms": ("wall time per simulated second", "ms"),
}


def _ok(g: pd.DataFrame) -> pd.Series:
    """Fleet runs whose automated vehicles all arrived without a collision."""
    return (g.status == "ok") & (g.get("outcome", pd.Series("", index=g.index)) == "arrived")


def penetration_table(df: pd.DataFrame) -> pd.DataFrame:
    """One row per (scenario, planner, density, share): runs, failed runs, the share of runs whose
    automated vehicles all arrived without a collision (Wilson 95 %), automated vehicles per run, and
    each metric's mean and 95 % interval over seeds (Student's t, clipped at 0)."""
    rows = []
    df = df.assign(density_veh_per_h_per_km=df.get("density_veh_per_h_per_km"))
    for (scenario, planner, density, share), g in df.groupby(
            ["scenario", "planner", "density_veh_per_h_per_km", "share"], dropna=False):
        ok = g[g.status == "ok"]
        rate, lo, hi = wilson95(int(_ok(g).sum()), len(g))
        row = {"scenario": scenario, "planner": planner, "density_veh_per_h_per_km": density, "share": share,
               "runs": len(g), "failed_runs": int((g.status != "ok").sum()), "all_arrived_rate": round(rate, 3),
               "all_arrived_ci95_low": round(lo, 3), "all_arrived_ci95_high": round(hi, 3),
               "automated_mean": round(float(ok["automated"].mean()), 2) if len(ok) else math.nan,
               "collisions_with_automated": int(ok["collisions"].fillna(0).sum()) if len(ok) else 0}
        for col in FLEET_METRICS:
            m, clo, chi = _mean_ci(ok[col]) if col in ok else (math.nan,) * 3
            row.update({f"{col}": round(m, 3), f"{col}_ci95_low": round(clo, 3), f"{col}_ci95_high": round(chi, 3)})
        rows.append(row)
    return pd.DataFrame(rows).sort_values(["scenario", "planner", "share"]).reset_index(drop=True)


def penetration_plots(df: pd.DataFrame, out: Path) -> list[Path]:
    """Per scenario, a grid of panels: the share of runs whose automated vehicles all arrived without
    a collision (Wilson interval) and each traffic metric (mean and 95 % interval over seeds) against the
    share of automated vehicles, one line per planner; PDF and 300 dpi PNG. Returns the PNGs."""
    from adrrt_sumo.report.plots import pyplot

    plt = pyplot()
    paths = []
    for scenario, g_all in df.groupby("scenario"):
        g = g_all[g_all.status == "ok"]
        rows = math.ceil((1 + len(FLEET_METRICS)) / 3)
        fig, axes = plt.subplots(rows, 3, figsize=(12, 3.3 * rows))
        axes = axes.ravel()
        for planner, gp in g_all.groupby("planner"):
            pts = [(x, *wilson95(int(_ok(gx).sum()), len(gx))) for x, gx in gp.groupby("share")]
            x, m, lo, hi = (np.array(v, dtype=float) for v in zip(*pts))
            axes[0].plot(x, m, marker="o", label=planner)
            axes[0].fill_between(x, lo, hi, alpha=0.2)
        axes[0].set_ylim(-0.05, 1.05)
        axes[0].set_ylabel("runs: all automated arrived, no collision")
        axes[0].set_title("share of runs, Wilson 95 % interval", fontsize=9)
        for ax, (col, (label, unit)) in zip(axes[1:], FLEET_METRICS.items()):
            for planner, gp in g.groupby("planner"):
                if col not in gp or gp[col].isna().all():
                    continue
                pts = [(x, *_mean_ci(gx[col])) for x, gx in gp.groupby("share")]
                x, m, lo, hi = (np.array(v, dtype=float) for v in zip(*pts))
                ax.plot(x, m, marker="o", label=planner)
                if np.isfinite(lo).any():
                    ax.fill_between(x, lo, hi, alpha=0.2)
            ax.set_ylabel(f"{label} [{unit}]" if unit else label, fontsize=8)
            ax.set_title(f"{label}: mean over seeds, 95 %", fontsize=8)
        for ax in axes[1 + len(FLEET_METRICS):]:
            ax.set_visible(False)
        lo, hi = float(g_all["share"].min()), float(g_all["share"].max())
        margin = 0.04 * (hi - lo) if hi > lo else 0.05
        for ax in axes[:1 + len(FLEET_METRICS)]:
            ax.set_xlim(lo - margin, hi + margin)
            ax.set_xlabel("share of automated vehicles")
            ax.grid(alpha=0.3)
        axes[0].legend(fontsize=8)
        fig.suptitle(f"{scenario}: traffic against the share driven by our planner")
        fig.tight_layout()
        path = out / f"{safe_name(scenario)}-penetration.png"
        fig.savefig(path, dpi=300)
        fig.savefig(path.with_suffix(".pdf"))
        plt.close(fig)
        paths.append(path)
    return paths
