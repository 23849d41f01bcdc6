"""Matplotlib figures: the network with a route and its turns."""

from __future__ import annotations

import os
from typing import TYPE_CHECKING

from adrrt_sumo.errors import AdrrtError

if TYPE_CHECKING:
    from adrrt_sumo.network.lane_graph import LaneGraph
    from adrrt_sumo.route.route import Route

__all__ = ["pyplot", "plot_route", "plot_plan", "plot_run", "run_lane_changes", "labels_inside", "draw_problem",
           "draw_result", "draw_sector"]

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
    ax.add_collection(LineCollection(lines, colors="0.75", linewidths=0.8, label="lanes (centre lines)"))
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
        ax.annotate(turn.kind, (x, y), textcoords="offset points", xytext=(8, 8), fontsize=8, zorder=6,
                    bbox={"boxstyle": "round,pad=0.2", "fc": "white", "ec": "0.6", "alpha": 0.9})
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
    labels_inside(fig)
    fig.savefig(out_path, dpi=110)
    plt.close(fig)


def draw_problem(ax, problem) -> None:
    """Obstacles (grown in light red, original in dark), bounds, start and goal on a matplotlib axis."""
    from matplotlib.patches import Polygon as MplPolygon

    margin = getattr(problem, "robot_radius_m", 0.0) or 0.0
    for k, poly in enumerate(problem.grown_obstacles):
        ax.add_patch(MplPolygon(list(poly.exterior.coords), closed=True, fc="#f4c2c2", ec="none",
                                label=(f"obstacle margin ({margin:g} m robot radius)" if margin else
                                       "obstacle as the planner sees it") if k == 0 else None))
    for k, ring in enumerate(problem.obstacles):
        ax.add_patch(MplPolygon(ring, closed=True, fc="#8b1a1a", ec="none", label="obstacle" if k == 0 else None))
    if problem.drivable is not None:
        xy = list(problem.drivable) + [problem.drivable[0]]
        ax.plot(*zip(*xy), color="0.3", lw=1, label="drivable area")
    xmin, ymin, xmax, ymax = problem.bounds
    ax.plot([xmin, xmax, xmax, xmin, xmin], [ymin, ymin, ymax, ymax, ymin], color="0.2", lw=1)
    ax.plot(*problem.start, "o", color="green", ms=8, zorder=5, ls="none", label="start")
    ax.plot(*problem.goal, "*", color="black", ms=12, zorder=5, ls="none", label="goal")
    ax.set_aspect("equal")
    ax.set_xlim(xmin - 1, xmax + 1)
    ax.set_ylim(ymin - 1, ymax + 1)


def draw_sector(ax, region, **style) -> list[tuple[float, float]]:
    """AD-RRT*'s connectivity region (a ``SectorRegion``) as an outline; its points."""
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
    return pts


def draw_result(ax, result, *, tree_colour="tab:blue", path_colour="crimson", label=None) -> None:
    """A planner's tree and best path."""
    from matplotlib.collections import LineCollection

    if result.tree is not None and len(result.tree.xy) > 1:
        ax.add_collection(LineCollection(result.tree.segments(), colors=tree_colour, linewidths=0.3, alpha=0.6))
        ax.plot([], [], color=tree_colour, lw=1.2, label=f"tree ({len(result.tree.xy)} nodes)")  # a visible key
    if result.solved:
        ax.plot(result.path[:, 0], result.path[:, 1], color=path_colour, lw=2.2, zorder=4,
                label=label or f"{result.planner}: {result.cost_m:.2f} m, {result.nodes} nodes")


def plot_plan(problem, result, out_path, title: str | None = None) -> None:
    """One planner run over its problem: obstacles, tree, path, guide and last sector (AD-RRT*)."""
    plt = pyplot()
    xmin, ymin, xmax, ymax = problem.bounds
    w = 9
    fig, ax = plt.subplots(figsize=(w + 3, max(3.0, w * (ymax - ymin) / (xmax - xmin)) + 0.8))
    draw_problem(ax, problem)
    draw_result(ax, result)
    search = result.ad_rrt_star
    if search is not None and len(search.guide):
        ax.plot(*search.guide.T, color="tab:green", lw=1, ls=":", label="guide (global path)")
    if search is not None and search.regions:  # the region may reach past the bounds: the view grows to show all of it
        pts = draw_sector(ax, search.regions[-1][1], label="last connectivity region")
        px, py = zip(*pts)
        ax.set_xlim(min(xmin - 1, min(px) - 1), max(xmax + 1, max(px) + 1))
        ax.set_ylim(min(ymin - 1, min(py) - 1), max(ymax + 1, max(py) + 1))
    if result.smoothing is not None:
        ax.plot(*result.smoothing.path.T, color="orange", lw=1.5, label=f"shortcut: {result.smoothing.cost_m:.2f} m")
    ax.set_title(title or f"{problem.name or 'problem'}: {result.planner} ({result.status.value})")
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    fig.tight_layout()
    fig.savefig(out_path, dpi=110, bbox_inches="tight")  # the legend sits outside the axes
    plt.close(fig)


VIEW_PAD_M = 40.0  # path.png shows the driven path and this much around it
LANE_MARGIN_M = 60.0  # lanes this far beyond the view are left out of the picture (they would not show)
STRIP_RATIO = 4.0  # a driven path this many times longer one way than the other gets zoomed panels
ZOOM_CLUSTER_M = 100.0  # events closer than this along x (or y) share a zoomed panel
MAX_ZOOMS = 3


def _lanes_of_rows(rows) -> list[tuple[str, int] | None]:
    out = []
    for r in rows:
        lane = r.get("lane_index")
        out.append(None if lane is None or lane != lane else (r.get("edge"), int(lane)))  # NaN != NaN
    return out


def run_lane_changes(rows, step_length_s: float | None = None) -> list[int]:
    """The rows at which the ego entered a lane it changed into: those the run's recorder marked
    (``lane_change``, the very events the summary counts), or for rows without that column (an older
    trajectory.csv) the same definition applied again (``metrics.recorder.LaneChangeCounter``)."""
    from adrrt_sumo.metrics.recorder import lane_changes_at

    if rows and all("lane_change" in r for r in rows):
        return [i for i, r in enumerate(rows) if r["lane_change"] is True or r["lane_change"] == 1]

    if step_length_s is None:
        import numpy as np

        t = np.asarray([r["time_s"] for r in rows], dtype=float)
        step_length_s = float(np.median(np.diff(t))) if len(t) > 1 else 0.1
    return lane_changes_at(_lanes_of_rows(rows), step_length_s)


class _RunPicture:
    """What path.png shows of a run, drawn onto any axis (``draw``)."""

    def __init__(self, lane_graph, route, rows, step_length_s: float | None) -> None:
        import numpy as np

        self.xs = np.asarray([r["x_m"] for r in rows], dtype=float)
        self.ys = np.asarray([r["y_m"] for r in rows], dtype=float)
        self.speeds = np.asarray([r["speed_mps"] for r in rows], dtype=float)
        self.rp = rp = route.reference_path
        self.change_xy = [(self.xs[i], self.ys[i]) for i in (run_lane_changes(rows, step_length_s) if rows else [])]
        xs, ys = (self.xs, self.ys) if len(self.xs) else (rp.x_m, rp.y_m)
        self.bounds = x0, x1, y0, y1 = (float(xs.min()), float(xs.max()), float(ys.min()), float(ys.max()))
        # the route's turns in view (a run that ended early has turns it never reached: not drawn, nor
        # in the legend)
        turns = [(t, rp.position_at(t.at_m)) for t in route.turns if t.kind != "straight"]
        turns = [(t, p) for t, p in turns if x0 - VIEW_PAD_M <= p[0] <= x1 + VIEW_PAD_M
                 and y0 - VIEW_PAD_M <= p[1] <= y1 + VIEW_PAD_M]
        self.turns, self.turn_xy = [t for t, _ in turns], [p for _, p in turns]
        self.centre = np.array([0.5 * (self.bounds[0] + self.bounds[1]), 0.5 * (self.bounds[2] + self.bounds[3])])
        # only the lanes that can show (every view of the picture lies within VIEW_PAD_M of the path, a strip's
        # overview within 20 m across it): a city's thousands of others cost drawing time and change no pixel
        m = VIEW_PAD_M + LANE_MARGIN_M
        self.lines = []
        for lane in lane_graph.graph.nodes:
            shape = np.asarray(lane_graph.shape_of(lane), dtype=float)
            if len(shape) and shape[:, 0].max() >= x0 - m and shape[:, 0].min() <= x1 + m and \
                    shape[:, 1].max() >= y0 - m and shape[:, 1].min() <= y1 + m:
                self.lines.append(shape)

    def draw(self, ax, labels: bool, annotate: bool):
        """Lanes, reference, the driven path coloured by speed, markers; the speed scatter (or None)."""
        from matplotlib.collections import LineCollection

        ax.add_collection(LineCollection(self.lines, colors="0.8", linewidths=0.7,
                                         label="lanes (centre lines)" if labels else None))
        ax.plot(self.rp.x_m, self.rp.y_m, color="0.4", lw=1, ls="--", label="route reference path" if labels else None)
        sc = None
        if len(self.xs):
            sc = ax.scatter(self.xs, self.ys, c=self.speeds, s=4, cmap="viridis", vmin=0.0,
                            vmax=max(float(self.speeds.max()), 1.0), zorder=3)
            if self.change_xy:
                ax.plot(*zip(*self.change_xy), "D", color="magenta", ms=6, zorder=4,
                        label=f"lane change ({len(self.change_xy)}, as counted)" if labels else None)
            ax.plot(self.xs[0], self.ys[0], "o", color="black", ms=7, zorder=5, label="start" if labels else None)
            ax.plot(self.xs[-1], self.ys[-1], "s", color="black", ms=7, zorder=5, label="end" if labels else None)
        shown = set()
        for turn, (x, y) in zip(self.turns, self.turn_xy):
            ax.plot(x, y, "^", color=TURN_COLOURS.get(turn.kind, "tab:red"), ms=8, zorder=4, mec="black", mew=0.5,
                    label=f"{turn.kind} turn (route)" if labels and turn.kind not in shown else None)
            shown.add(turn.kind)
            if annotate:
                self._label(ax, turn, x, y)
        ax.set_xlabel("x [m]")
        return sc

    def _label(self, ax, turn, x: float, y: float) -> None:
        """The turn's label away from the path's middle, above every marker, with a pointer."""
        import numpy as np

        d = np.array([x, y]) - self.centre
        d = d / np.linalg.norm(d) if np.linalg.norm(d) > 1.0 else np.array([0.0, 1.0])
        junction = turn.junction if len(turn.junction) <= MAX_LABEL_ID else turn.junction[:MAX_LABEL_ID - 1] + "…"
        ax.annotate(f"{turn.kind} at {junction}", (x, y), xytext=tuple(28 * d), textcoords="offset points",
                    ha="left" if d[0] > 0.3 else "right" if d[0] < -0.3 else "center",
                    va="bottom" if d[1] > 0.3 else "top" if d[1] < -0.3 else "center",
                    fontsize=8, color="0.15", zorder=6, bbox={"boxstyle": "round,pad=0.2", "fc": "white", "alpha": 0.9},
                    arrowprops={"arrowstyle": "-", "color": "0.4", "lw": 0.7})


MAX_LABEL_ID = 24  # a junction id longer than this (OpenStreetMap clusters) is shortened in a label


def labels_inside(fig, margin_px: float = 4.0) -> None:
    """Move every annotation's text (a turn's label) that reaches past its axes' edge back inside, along
    its pointer; call once the figure's layout is final."""
    from matplotlib.text import Annotation, Text

    if not any(isinstance(t, Annotation) for ax in fig.axes for t in ax.texts):
        return  # nothing to move: no layout pass needed (it is a whole draw of the figure)
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    to_points = 72.0 / fig.dpi
    for ax in fig.axes:
        box = ax.get_window_extent(renderer)
        for text in ax.texts:
            if not isinstance(text, Annotation) or not text.get_visible() or text.get_anncoords() != "offset points":
                continue
            bb = Text.get_window_extent(text, renderer)
            patch = text.get_bbox_patch()
            if patch is not None:
                bb = patch.get_window_extent(renderer)
            dx = max(0.0, box.x0 + margin_px - bb.x0) + min(0.0, box.x1 - margin_px - bb.x1)
            dy = max(0.0, box.y0 + margin_px - bb.y0) + min(0.0, box.y1 - margin_px - bb.y1)
            px, py = ax.transData.transform(text.xy)
            clear = 10.0  # pixels between the moved label and the point it names (not over its marker)
            if bb.x0 + dx - clear < px < bb.x1 + dx + clear and bb.y0 + dy - clear < py < bb.y1 + dy + clear:
                above = py + clear - (bb.y0 + dy)
                below = py - clear - (bb.y1 + dy)
                dy += above if bb.y1 + dy + above < box.y1 - margin_px else below
            if dx or dy:
                ox, oy = text.xyann
                text.xyann = (ox + dx * to_points, oy + dy * to_points)


def plot_run(lane_graph, route, rows, summary, out_path, step_length_s: float | None = None) -> None:
    """The ego's driven path over the network, coloured by speed, with its lane changes (those the
    summary counts) and the route's turns marked. A long thin path (an arterial) gets a stretched
    overview and equal-aspect zoomed panels where the lane changes and turns are."""
    plt = pyplot()
    pic = _RunPicture(lane_graph, route, rows, step_length_s)
    x0, x1, y0, y1 = pic.bounds
    pad = VIEW_PAD_M
    span_x, span_y = x1 - x0 + 2 * pad, y1 - y0 + 2 * pad
    title = (f"{summary.scenario} ({summary.driver}, seed {summary.seed}): {summary.outcome}"
             f"{', ' + format(summary.travel_time_s, '.1f') + ' s' if summary.travel_time_s else ''}"
             f"; {summary.lane_changes} lane change(s)")
    if max(span_x / span_y, span_y / span_x) > STRIP_RATIO:
        fig = _plot_strip(plt, pic, title, span_x >= span_y, pad)
    else:
        fig, ax = plt.subplots(figsize=(11, min(9.0, max(3.5, 11 * span_y / span_x + 1.0))))
        sc = pic.draw(ax, True, True)
        ax.set_xlim(x0 - pad, x1 + pad)
        ax.set_ylim(y0 - pad, y1 + pad)
        ax.set_aspect("equal")
        ax.set_ylabel("y [m]")
        ax.set_title(title)
        ax.legend(loc="best", fontsize=8, framealpha=0.9)
        if sc is not None:
            fig.colorbar(sc, ax=ax, label="speed [m/s]", shrink=0.7)
    labels_inside(fig)
    fig.savefig(out_path, dpi=150, bbox_inches="tight")
    plt.close(fig)


def _plot_strip(plt, pic: _RunPicture, title: str, along_x: bool, pad: float):
    """A long thin path: an overview stretched across the road, and to-scale panels where things happen."""
    x0, x1, y0, y1 = pic.bounds
    zooms = _zoom_windows([*pic.change_xy, *pic.turn_xy], pic.bounds, along_x=along_x)
    fig = plt.figure(figsize=(12, 6.0))
    grid = fig.add_gridspec(2, max(len(zooms), 1), height_ratios=[1.0, 1.0])
    ax = fig.add_subplot(grid[0, :])
    sc = pic.draw(ax, True, False)
    if along_x:
        half = max(0.5 * (y1 - y0) + 16.0, 20.0)
        ax.set_xlim(x0 - pad, x1 + pad)
        ax.set_ylim(pic.centre[1] - half, pic.centre[1] + half)
    else:
        half = max(0.5 * (x1 - x0) + 16.0, 20.0)
        ax.set_ylim(y0 - pad, y1 + pad)
        ax.set_xlim(pic.centre[0] - half, pic.centre[0] + half)
    ax.set_aspect("auto")
    ax.set_ylabel("y [m]")
    ax.set_title(f"{title}\noverview, not to scale (stretched across the road); below: to scale", fontsize=10)
    ax.legend(loc="upper left", bbox_to_anchor=(1.0, 1.0), fontsize=8, framealpha=0.9)
    for k, (zx0, zx1, zy0, zy1) in enumerate(zooms):
        axz = fig.add_subplot(grid[1, k])
        pic.draw(axz, False, True)
        axz.set_xlim(zx0, zx1)
        axz.set_ylim(zy0, zy1)
        axz.set_aspect("equal", adjustable="box")
        axz.set_title(f"x {zx0:.0f}-{zx1:.0f} m, y {zy0:.0f}-{zy1:.0f} m", fontsize=9)
        if k == 0:
            axz.set_ylabel("y [m]")
        ax.add_patch(_rectangle(zx0, zy0, zx1 - zx0, zy1 - zy0))
    if sc is not None:
        # low on the right, below the overview's legend
        fig.colorbar(sc, ax=fig.axes, label="speed [m/s]", shrink=0.5, anchor=(0.0, 0.15))
    return fig


def _rectangle(x, y, w, h):
    from matplotlib.patches import Rectangle

    return Rectangle((x, y), w, h, fill=False, ec="tab:red", lw=1.0, ls=":", zorder=6)


def _zoom_windows(points, bounds, along_x: bool) -> list[tuple[float, float, float, float]]:
    """Up to ``MAX_ZOOMS`` windows (x0, x1, y0, y1) round clusters of ``points`` along the path's long
    axis, each at least ``ZOOM_CLUSTER_M`` long; the path's middle when there are no points."""
    x0, x1, y0, y1 = bounds
    k = 0 if along_x else 1
    pts = sorted(points, key=lambda p: p[k])
    clusters: list[list] = []
    for p in pts:
        if clusters and p[k] - clusters[-1][-1][k] < ZOOM_CLUSTER_M:
            clusters[-1].append(p)
        else:
            clusters.append([p])
    while len(clusters) > MAX_ZOOMS:  # merge the two closest neighbours
        gaps = [clusters[i + 1][0][k] - clusters[i][-1][k] for i in range(len(clusters) - 1)]
        i = gaps.index(min(gaps))
        clusters[i:i + 2] = [clusters[i] + clusters[i + 1]]
    if not clusters:
        clusters = [[(0.5 * (x0 + x1), 0.5 * (y0 + y1))]]
    out = []
    for c in clusters:
        lo, hi = c[0][k] - 20.0, c[-1][k] + 20.0
        if hi - lo < ZOOM_CLUSTER_M:
            mid = 0.5 * (lo + hi)
            lo, hi = mid - ZOOM_CLUSTER_M / 2, mid + ZOOM_CLUSTER_M / 2
        across = (y0, y1) if along_x else (x0, x1)
        mid = 0.5 * (across[0] + across[1])
        half = max(0.5 * (across[1] - across[0]) + 10.0, 14.0)
        out.append((lo, hi, mid - half, mid + half) if along_x else (mid - half, mid + half, lo, hi))
    return out
