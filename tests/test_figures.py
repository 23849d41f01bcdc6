"""Figures that once looked wrong, each pinned: a TTC is never negative, the minimum TTC and the minimum gap
name their pairs, the driven lateral acceleration is measured on the path driven (not on SUMO's lane-segment
angles and sideways steps), the same way for both drivers."""

from __future__ import annotations

import json
import math
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from helpers import adrrt

ROOT = Path(__file__).resolve().parents[1]


def test_a_time_to_collision_is_never_negative():
    from adrrt_sumo.metrics.safety import gap_and_ttc, time_to_collision_s
    from adrrt_sumo.trajectory.speed import Leader

    # SUMO's leader gap can be negative (an overlap along the lane): a tiny closing speed made -1716.9 s
    assert time_to_collision_s(-1.7169, 0.001) == 0.0
    assert time_to_collision_s(0.0, 5.0) == 0.0 and time_to_collision_s(3.0, 0.0) == math.inf
    gaps = np.linspace(-5, 50, 56)
    for closing in (-3.0, 0.0, 1e-7, 1e-3, 1.0, 20.0):
        assert all(time_to_collision_s(g, closing) >= 0 for g in gaps)
    overlap = Leader(id="a", s_m=3.0, length_m=5.0, speed_mps=9.999)
    gap, ttc = gap_and_ttc(0.0, 10.0, 5.0, [overlap])
    assert gap < 0 and ttc == 0.0


def test_lateral_acceleration_is_measured_on_the_path_not_on_lane_segment_steps():
    """A car driving at 10 m/s along a lane polyline whose segment angle flips by 6 degrees every 10 m (as
    SUMO's lane shapes kink), then a sublane lane change at SUMO's default 1 m/s sideways (started and
    stopped at once): per-step differences of the angle read over 10 m/s2; measured on the positions
    fitted over 1 s it is what a car following that path would feel, and a plain circle still reads
    v^2 / R."""
    from adrrt_sumo.metrics.driven import driven_metrics

    dt, v = 0.1, 10.0
    t = np.arange(0, 20, dt)
    s = v * t
    kink = np.where(np.floor(s / 10.0) % 2 == 0, 0.0, np.radians(6.0))  # the segment angle flips every 10 m
    x = np.cumsum(np.r_[0.0, v * dt * np.cos(kink[:-1])])
    y = np.cumsum(np.r_[0.0, v * dt * np.sin(kink[:-1])])
    y += np.clip((t - 10.0) * 1.0, 0.0, 3.2)  # the lane change
    seen = driven_metrics(t, x, y, kink)
    per_step = np.abs(v * np.diff(kink) / dt).max()
    assert per_step > 10.0  # what step-to-step headings would say
    assert seen.max_lat_accel_mps2 < 0.5 * per_step
    phi = 8.0 * t / 20.0
    circle = driven_metrics(t, 20 * np.cos(phi), 20 * np.sin(phi))
    assert circle.max_lat_accel_mps2 == pytest.approx(3.2, rel=0.01)


@pytest.fixture(scope="module")
def sumo_driver_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("sumo-driver")
    res = adrrt("run", str(ROOT / "scenarios" / "grid_three_turns.toml"), "--planner", "sumo", "--out", str(out))
    assert res.returncode == 0, res.stderr
    return out, json.loads((out / "summary.json").read_text()), res.stdout


def test_the_minimum_ttc_and_gap_name_their_pairs(sumo_driver_run):
    """SUMO's SSM minimum TTC (any conflict) and minimum gap (the leader in the ego's lane) are two
    measures of possibly two pairs: the summary names each one's foe, time and (TTC) kind, as ssm.xml has them."""
    out, s, stdout = sumo_driver_run
    root = ET.parse(out / "ssm.xml").getroot()
    gap = min(root.iter("minSGAP"), key=lambda g: float(g.get("value")))
    assert s["min_gap_m"] == pytest.approx(float(gap.get("value")))
    assert s["min_gap_leader"] == gap.get("leader") and s["min_gap_time_s"] == pytest.approx(float(gap.get("time")))
    conflicts = root.findall("conflict")
    assert conflicts, "the seed-1 demo trip has one SSM conflict for SUMO's driver"
    worst = min(conflicts, key=lambda c: float(c.find("minTTC").get("value")))
    assert s["min_ttc_s"] == pytest.approx(float(worst.find("minTTC").get("value")))
    assert s["min_ttc_foe"] == worst.get("foe") and s["min_ttc_time_s"] == pytest.approx(
        float(worst.find("minTTC").get("time")))
    assert s["min_ttc_encounter"] and not s["min_ttc_encounter"].startswith("type")
    assert f"with {s['min_ttc_foe']}" in stdout and f"to {s['min_gap_leader']}" in stdout
    assert s["own_min_ttc_s"] is None or s["own_min_ttc_s"] >= 0


def test_sumo_drivers_lateral_acceleration_is_measured_as_ours(sumo_driver_run):
    """The summary's driven figures for SUMO's driver are ``driven_metrics`` of its trajectory's centres,
    the function our ego's are measured with; on the grid trip they stay within what a car can do
    (the per-step heading measure said 13.6 m/s2 at the lane split before the turn lane)."""
    from adrrt_sumo.metrics.driven import driven_metrics

    out, s, _ = sumo_driver_run
    traj = pd.read_csv(out / "trajectory.csv")
    again = driven_metrics(traj.time_s, traj.x_m, traj.y_m)
    assert again.max_lat_accel_mps2 == pytest.approx(s["max_lat_accel_mps2"], rel=0.02, abs=0.02)
    assert s["max_lat_accel_mps2"] < 8.0


def test_a_long_turn_label_is_moved_inside_its_axes_and_off_its_marker():
    """A turn's label at the view's edge (cross's 'left at 0' reached into the colour bar; an
    OpenStreetMap junction id is a long cluster name) is moved back inside the axes, clear of the point
    it names."""
    from adrrt_sumo.report.plots import labels_inside, pyplot

    plt = pyplot()
    fig, ax = plt.subplots(figsize=(8, 3))
    ax.set_xlim(0, 200)
    ax.set_ylim(150, 230)
    label = ax.annotate("left at cluster_25245787_266236…", (186.0, 199.0), xytext=(28, 0), textcoords="offset points",
                        ha="left", va="center", fontsize=8, bbox={"boxstyle": "round,pad=0.2", "fc": "white"},
                        arrowprops={"arrowstyle": "-"})
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    frame = ax.get_window_extent(renderer)
    assert label.get_bbox_patch().get_window_extent(renderer).x1 > frame.x1  # it spills
    labels_inside(fig)
    fig.canvas.draw()
    moved = label.get_bbox_patch().get_window_extent(renderer)
    assert frame.x0 <= moved.x0 and moved.x1 <= frame.x1 and frame.y0 <= moved.y0 and moved.y1 <= frame.y1
    px, py = ax.transData.transform(label.xy)
    assert not (moved.x0 <= px <= moved.x1 and moved.y0 <= py <= moved.y1)  # not over its marker
    plt.close(fig)


def test_path_png_marks_the_very_lane_changes_the_summary_counts():
    """The recorder flags the row of each lane change it counts (``lane_change`` in trajectory.csv), and
    path.png draws those rows: a swing into lane 1 for 0.5 s after a tight turn is neither counted nor
    drawn; the same definition applied again to the rows' lanes finds the same rows."""
    from adrrt_sumo.metrics.recorder import RunRecorder, lane_changes_at
    from adrrt_sumo.metrics.summary import RunSummary
    from adrrt_sumo.report.plots import run_lane_changes

    lanes = [("a", 0)] * 20 + [None] * 5 + [("b", 1)] * 5 + [("b", 0)] * 20 + [("b", 1)] * 15 + [("b", 0)] * 3
    rec = RunRecorder(RunSummary("s", "ad-rrt-star", 1), "ego", 0.1)
    for k, lane in enumerate(lanes):
        rec.tick(k * 0.1)
        rec.ego_step((k * 1.0, 0.0), lane, math.inf, math.inf)
        rec.row(time_s=round(k * 0.1, 3), x_m=k * 1.0, y_m=0.0, speed_mps=10.0, edge=lane and lane[0],
                lane_index=lane and lane[1])
    flagged = [i for i, r in enumerate(rec.rows) if r["lane_change"]]
    assert rec.summary.lane_changes == 1 and flagged == [50]  # the swing (rows 25-29) is not one
    assert run_lane_changes(rec.rows) == flagged == lane_changes_at(lanes, 0.1)
    # read back from trajectory.csv (pandas' booleans), the same rows
    table = pd.DataFrame(rec.rows)
    assert run_lane_changes(table.to_dict("records")) == flagged
