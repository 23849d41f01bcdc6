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
        raise AdrrtError("plotting needs matplotlib: pip install 'adrrt-sumo[plot]'") from None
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
