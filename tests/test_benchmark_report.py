"""The synthetic planner benchmark (Table I) reported the way sweeps are: `adrrt report` on the folder
analysis/table1.py writes."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pandas as pd

from helpers import adrrt

ROOT = Path(__file__).resolve().parents[1]


def test_table1_folder_reports_like_a_sweep(tmp_path):
    bench = tmp_path / "table1"
    done = subprocess.run([sys.executable, str(ROOT / "analysis" / "table1.py"), "--runs", "4", "--after-first",
                           "300", "--budget-seeds", "1", "--budgets", "0.02", "0.05", "--out", str(bench)],
                          capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr
    meta = json.loads((bench / "benchmark.json").read_text())
    assert meta["runs_file"] == "table1_runs.csv" and "--runs 4" in meta["command"]
    rep = adrrt("report", str(bench), "--out", str(tmp_path / "report"))
    assert rep.returncode == 0, rep.stderr
    table = pd.read_csv(tmp_path / "report" / "summary.csv")
    runs = pd.read_csv(bench / "table1_runs.csv")
    assert len(table) == 7 * 3 and (table.runs == 4).all()
    assert set(table.planner) == {"rrt-star", "ad-rrt-star", "ad-rrt-star:paper"}
    text = (bench / "table1.md").read_text()
    for heading in ("## The paper's claims, variant by variant", "**ours**", "**paper**", "- less time:",
                    "Per node grown:", "## At fixed budgets"):
        assert heading in text, heading
    budgets = pd.read_csv(bench / "budgets.csv")
    assert len(budgets) == 7 * 3 * 2 and set(budgets.budget_s) == {0.02, 0.05}
    # the report's figures are the runs' own, recomputed here independently
    for row in table.itertuples():
        g = runs[(runs.scenario == row.scenario) & (runs.planner == row.planner)]
        solved = g[g.solved]
        assert row.success_rate == round(len(solved) / len(g), 3)
        assert abs(row.nodes_mean - g.nodes.mean()) <= 0.05 + 1e-9  # rounded to 0.1
        assert abs(row.total_cost_m - solved.cost_m.sum()) <= 0.005
        assert abs(row.cost_over_optimum_mean - (solved.cost_m / solved.optimum_m).mean()) <= 5e-5
        assert row.nodes_ci95_low <= row.nodes_mean <= row.nodes_ci95_high
        assert row.cost_over_optimum_ci95_low <= row.cost_over_optimum_mean <= row.cost_over_optimum_ci95_high
        # Student's t interval, recomputed: half-width t(n-1) s / sqrt(n)
        ratios = (solved.cost_m / solved.optimum_m).to_numpy()
        half = {4: 3.182, 3: 4.303, 2: 12.706}[len(ratios)] * ratios.std(ddof=1) / len(ratios) ** 0.5
        assert abs(row.cost_over_optimum_ci95_high - (ratios.mean() + half)) <= 5e-5
    assert (pd.read_csv(tmp_path / "report" / "runs.csv").cost_over_optimum.dropna() >= 1 - 1e-9).all()
    text = (tmp_path / "report" / "report.md").read_text()
    assert meta["command"] in text and "benchmark.png" in text
    assert (tmp_path / "report" / "benchmark.png").stat().st_size > 10_000
    # without --out the report goes into the results folder, and says where
    rep = adrrt("report", str(bench))
    assert rep.returncode == 0 and str(bench / "report" / "report.md") in rep.stdout, rep.stdout + rep.stderr
    assert (bench / "report" / "summary.csv").read_text() == (tmp_path / "report" / "summary.csv").read_text()


def test_report_of_a_folder_that_is_neither(tmp_path):
    res = adrrt("report", str(tmp_path), "--out", str(tmp_path / "report"))
    assert res.returncode == 2 and len(res.stderr.strip().splitlines()) == 1
    assert "benchmark.json" in res.stderr
    res = adrrt("report", str(tmp_path))  # the default --out is not made for a folder that has no report
    assert res.returncode == 2 and len(res.stderr.strip().splitlines()) == 1 and not (tmp_path / "report").exists()
    (tmp_path / "run").mkdir()
    (tmp_path / "run" / "summary.json").write_text('{"outcome": "arrived"}')  # not a run's summary
    res = adrrt("report", str(tmp_path / "run"))
    assert res.returncode == 2 and "summary.json" in res.stderr and len(res.stderr.strip().splitlines()) == 1
    (tmp_path / "benchmark.json").write_text("{not json")
    res = adrrt("report", str(tmp_path), "--out", str(tmp_path / "report"))
    assert res.returncode == 2 and "benchmark.json" in res.stderr and len(res.stderr.strip().splitlines()) == 1
