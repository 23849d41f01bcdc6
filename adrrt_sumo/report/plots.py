"""Matplotlib figures: the network with a route and its turns."""

from __future__ import annotations

import os
from typing import TYPE_CHECKING

from adrrt_sumo.errors import AdrrtError

if TYPE_CHECKING:
    from adrrt_sumo.network.lane_graph import LaneGraph
    from adrrt_sumo.route.route import Route

__all__ = ["pyplot", "plot_route"]

TURN_COLOURS = {"left": "tab:blue", "right": "tab:orange", "u-turn": "tab:red", "slight left": "tab:cyan",
                "slight right": "gold"}


def pyplot():
    """matplotlib.pyplot with the non-interactive Agg backend; a clear error when it is missing."""
    try:
        import matplotlib
    except ImportError:
        raise AdrrtError("plotting needs matplotlib, which adrrt-sumo depends on: pip install matplotlib") from None
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def plot_route(lane_graph: LaneGraph, route: Route, out_path: str | os.PathLike[str]) -> None:
    """Draw every lane of the graph in grey, the reference path in red, turns and lane changes marked."""
    plt = pyplot()
    from matplotlib.collections import LineCollection

    fig, ax = plt.subplots(figsize=(9, 9))
    lines = [lane_graph.shape_of(lane) for lane in lane_graph.graph.nodes]
    ax.add_collection(LineCollection(lines, colors="0.75", linewidths=0.8))
    rp = route.reference_path
    ax.plot(rp.x_m, rp.y_m, color="crimson", lw=2.2, label=f"route {route.length_m:.0f} m")
    ax.plot(rp.x_m[:1], rp.y_m[:1], "o", color="green", ms=9, label="origin")
    ax.plot(rp.x_m[-1:], rp.y_m[-1:], "s", color="black", ms=8, label="destination")
    shown = set()
    for turn in route.turns:
        if turn.kind == "straight":
            continue
        x, y = rp.position_at(turn.at_m)
        label = turn.kind if turn.kind not in shown else None
        shown.add(turn.kind)
        ax.plot([x], [y], "^", color=TURN_COLOURS.get(turn.kind, "purple"), ms=10, label=label)
        ax.annotate(turn.kind, (x, y), textcoords="offset points", xytext=(6, 6), fontsize=8)
    for i, change in enumerate(route.lane_changes):
        x, y = rp.position_at(0.5 * (change.earliest_m + change.latest_m))
        ax.plot([x], [y], "D", color="magenta", ms=6, label="lane change" if i == 0 else None)
    ax.set_aspect("equal")
    ax.autoscale()
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(f"{os.path.basename(route.net)}: {route.origin.query} -> {route.destination.query}")
    ax.legend(loc="best", fontsize=8)
    fig.tight_layout()
    fig.savefig(out_path, dpi=110)
    plt.close(fig)


def draw_problem(ax, problem) -> None:
    """Obstacles (grown in light red, original in dark), bounds, start and goal on a matplotlib axis."""
    from matplotlib.patches import Polygon as MplPolygon

    for poly in problem.grown_obstacles:
        ax.add_patch(MplPolygon(list(poly.exterior.coords), closed=True, fc="#f4c2c2", ec="none"))
    for ring in problem.obstacles:
        ax.add_patch(MplPolygon(ring, closed=True, fc="#8b1a1a", ec="none"))
    if problem.drivable is not None:
        xy = list(problem.drivable) + [problem.drivable[0]]
        ax.plot(*zip(*xy), color="0.3", lw=1)
    xmin, ymin, xmax, ymax = problem.bounds
    ax.plot([xmin, xmax, xmax, xmin, xmin], [ymin, ymin, ymax, ymax, ymin], color="0.2", lw=1)
    ax.plot(*problem.start, "o", color="green", ms=8, zorder=5)
    ax.plot(*problem.goal, "*", color="black", ms=12, zorder=5)
    ax.set_aspect("equal")
    ax.set_xlim(xmin - 1, xmax + 1)
    ax.set_ylim(ymin - 1, ymax + 1)


def draw_sector(ax, region, **style) -> None:
    """AD-RRT*'s connectivity region (a ``SectorRegion``) as an outline."""
    import math

    import numpy as np

    a0, a1 = region.axis_rad - region.half_angle_rad, region.axis_rad + region.half_angle_rad
    arc = np.linspace(a0, a1, 60)
    ax_, ay_ = region.apex
    n = (-math.sin(region.axis_rad) * region.band_m, math.cos(region.axis_rad) * region.band_m)
    pts = [(ax_ - n[0], ay_ - n[1])]
    pts += [(ax_ + region.length_m * math.cos(t) - n[0] * (t < region.axis_rad) + n[0] * (t >= region.axis_rad),
             ay_ + region.length_m * math.sin(t) - n[1] * (t < region.axis_rad) + n[1] * (t >= region.axis_rad))
            for t in arc]
    pts += [(ax_ + n[0], ay_ + n[1]), pts[0]]
    ax.plot(*zip(*pts), **({"color": "tab:purple", "lw": 1.2, "ls": "--"} | style))


def draw_result(ax, result, *, tree_colour="tab:blue", path_colour="crimson", label=None) -> None:
    """A planner's tree and best path."""
    from matplotlib.collections import LineCollection

    if result.tree is not None and len(result.tree.xy) > 1:
        ax.add_collection(LineCollection(result.tree.segments(), colors=tree_colour, linewidths=0.3, alpha=0.6))
    if result.solved:
        ax.plot(result.path[:, 0], result.path[:, 1], color=path_colour, lw=2.2, zorder=4,
                label=label or f"{result.planner}: {result.cost_m:.2f} m, {result.nodes} nodes")


def plot_plan(problem, result, out_path, title: str | None = None) -> None:
    """One planner run over its problem: obstacles, tree, path, guide and last sector (AD-RRT*)."""
    plt = pyplot()
    xmin, ymin, xmax, ymax = problem.bounds
    w = 11
    fig, ax = plt.subplots(figsize=(w, max(3.0, w * (ymax - ymin) / (xmax - xmin)) + 0.8))
    draw_problem(ax, problem)
    draw_result(ax, result)
    search = result.ad_rrt_star
    if search is not None and len(search.guide):
        ax.plot(*search.guide.T, color="tab:green", lw=1, ls=":", label="guide (global path)")
    if search is not None and search.regions:
        draw_sector(ax, search.regions[-1][1], label="last connectivity region")
    if result.smoothing is not None:
        ax.plot(*result.smoothing.path.T, color="orange", lw=1.5, label=f"shortcut: {result.smoothing.cost_m:.2f} m")
    ax.set_title(title or f"{problem.name or 'problem'}: {result.planner} ({result.status.value})")
    ax.legend(loc="upper left", fontsize=8)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    fig.tight_layout()
    fig.savefig(out_path, dpi=110)
    plt.close(fig)


def plot_run(lane_graph, route, rows, summary, out_path) -> None:
    """The ego's driven path over the network, coloured by speed, with lane changes and turns marked."""
    plt = pyplot()
    from matplotlib.collections import LineCollection

    xs = [r["x_m"] for r in rows]
    ys = [r["y_m"] for r in rows]
    span_x = (max(xs) - min(xs) + 80) if xs else 1.0
    span_y = (max(ys) - min(ys) + 80) if ys else 1.0
    fig, ax = plt.subplots(figsize=(11, min(9.0, max(3.5, 11 * span_y / span_x + 1.0))))
    lines = [lane_graph.shape_of(lane) for lane in lane_graph.graph.nodes]
    ax.add_collection(LineCollection(lines, colors="0.8", linewidths=0.7))
    rp = route.reference_path
    ax.plot(rp.x_m, rp.y_m, color="0.4", lw=1, ls="--", label="route reference path")
    if xs:
        sc = ax.scatter(xs, ys, c=[r["speed_mps"] for r in rows], s=4, cmap="viridis", zorder=3)
        fig.colorbar(sc, ax=ax, label="speed [m/s]", shrink=0.7)
        changes = [(r["x_m"], r["y_m"]) for a, r in zip(rows, rows[1:])
                   if r.get("lane_index") is not None and a.get("lane_index") is not None
                   and r.get("edge") == a.get("edge") and r["lane_index"] != a["lane_index"]]
        if changes:
            ax.plot(*zip(*changes), "D", color="magenta", ms=6, label="lane change", zorder=4)
        ax.plot(xs[0], ys[0], "o", color="black", ms=7, label="start", zorder=5)
        ax.plot(xs[-1], ys[-1], "s", color="black", ms=7, label="end", zorder=5)
        pad = 40
        ax.set_xlim(min(xs) - pad, max(xs) + pad)
        ax.set_ylim(min(ys) - pad, max(ys) + pad)
    for k, turn in enumerate(t for t in route.turns if t.kind != "straight"):
        x, y = rp.position_at(turn.at_m)
        ax.plot(x, y, "^", color=TURN_COLOURS.get(turn.kind, "tab:red"), ms=7, zorder=4,
                label="turn (route)" if k == 0 else None)
        ax.annotate(f"{turn.kind} at {turn.junction}", (x, y), xytext=(6, 6), textcoords="offset points",
                    fontsize=8, color="0.15", bbox={"boxstyle": "round,pad=0.2", "fc": "white", "alpha": 0.8})
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(f"{summary.scenario} ({summary.driver}, seed {summary.seed}): {summary.outcome}"
                 f"{', ' + format(summary.travel_time_s, '.1f') + ' s' if summary.travel_time_s else ''}")
    ax.legend(loc="best", fontsize=8, framealpha=0.9)
    fig.tight_layout()
    fig.savefig(out_path, dpi=150, bbox_inches="tight")
    plt.close(fig)
