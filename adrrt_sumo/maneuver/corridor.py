"""The route as the loop drives it: the reference path with its corners rounded, where each junction
is entered, the signalised stop lines, and lane lookups along it."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import shapely

from adrrt_sumo.geometry import segments_distance
from adrrt_sumo.network.lane_graph import LaneGraph
from adrrt_sumo.route.route import Route
from adrrt_sumo.lane_path import LanePath, chaikin, fillet, resample

__all__ = ["RouteCorridor", "StopLine"]

DEFAULT_SPEED_LIMIT_MPS = 13.89  # where the reference path is not on a lane of the graph
DEFAULT_LANE_WIDTH_M = 3.2
REFERENCE_CORNER_OFFSET_M = 0.3  # how far from a lane polyline's vertex the reference may round it


@dataclass(frozen=True)
class StopLine:
    """A signalised junction entry: arc length on the reference path, the light and its link index."""

    s_m: float
    tls_id: str
    link_index: int


@dataclass(frozen=True, eq=False)
class RouteCorridor:
    """``reference``: the route's reference path rounded for driving (each vertex filleted within
    ``REFERENCE_CORNER_OFFSET_M`` of it, resampled at 2 m, three Chaikin passes, resampled at 1 m). ``junction_entries_m``:
    arc length where each of the route's turns (one per junction) is entered. ``stop_lines``: the
    signalised ones among them."""

    lane_graph: LaneGraph
    route: Route
    reference: LanePath
    junction_entries_m: tuple[float, ...]
    stop_lines: tuple[StopLine, ...]
    route_edges: frozenset[str]
    junction_lanes: tuple[tuple[tuple[float, str], ...], ...] = ()

    @classmethod
    def from_route(cls, lane_graph: LaneGraph, route: Route) -> RouteCorridor:
        # lane polylines kink a few degrees at their vertices: rounded within REFERENCE_CORNER_OFFSET_M
        # of the lane centre, they are driven at speed rather than at a 10-25 m radius
        rounded = fillet(route.reference_path.xy, REFERENCE_CORNER_OFFSET_M)
        ref = LanePath.from_points(resample(chaikin(resample(rounded, 2.0), 3), 1.0))
        entries = []
        for t in route.turns:  # near the route distance SUMO gives (the rounded reference is a little shorter)
            end = lane_graph.shape_of(t.from_lane)[-1]
            s, _ = ref.local_coordinates(float(end[0]), float(end[1]), s_hint=t.at_m, window_m=60.0)
            entries.append(s)
        stops = tuple(StopLine(s, t.tls, t.tl_link) for s, t in zip(entries, route.turns) if t.tls and t.tl_link >= 0)
        # inside each junction: where each of its internal lanes ends on the reference (SUMO lengths)
        junction_lanes = []
        for s_entry, t in zip(entries, route.turns):
            ends, s = [], s_entry
            for via in t.via:
                s += float(np.hypot(*np.diff(lane_graph.shape_of(via), axis=0).T).sum())
                ends.append((s, via))
            junction_lanes.append(tuple(ends))
        return cls(lane_graph, route, ref, tuple(entries), stops, frozenset(route.edges), tuple(junction_lanes))

    def internal_lane_at(self, s_m: float) -> str | None:
        """The internal lane (``:J_k_i``) of the route's connection at arc length ``s_m`` when that lies
        inside a junction, else None."""
        for s_entry, ends in zip(self.junction_entries_m, self.junction_lanes):
            if ends and s_entry <= s_m < ends[-1][0]:
                return next(via for s_end, via in ends if s_m < s_end)
        return None

    def route_step_at(self, s_m: float) -> tuple[int, bool]:
        """(i, inside): the route's edge i at arc length ``s_m``, or, with ``inside``, its junction i
        (between edges i and i + 1)."""
        for i, (s_entry, ends) in enumerate(zip(self.junction_entries_m, self.junction_lanes)):
            if s_m < s_entry:
                return i, False
            if ends and s_m < ends[-1][0]:
                return i, True
        return len(self.route.edges) - 1, False

    def _nearest_lane_of(self, edge: str, x: float, y: float) -> int:
        lanes = self.lane_graph.edge_lanes[edge]
        point = np.array([[x, y]])
        dist = [float(segments_distance(self.lane_graph.shape_of(lane), point)[0]) for lane in lanes]
        return self.lane_graph.graph.nodes[lanes[int(np.argmin(dist))]]["index"]

    def place(self, x: float, y: float, s_m: float) -> tuple[tuple[str, int | None], tuple[str, int], int]:
        """Where a point at arc length ``s_m`` is on the route: (its label as SUMO's outputs name it,
        the hint to give ``moveToXY``, the route step). The label is (internal edge, None) inside a junction
        (SUMO's FCD shows its internal lane), else (the route's edge there, its lane nearest to the point):
        never a crossing or oncoming edge. The hint is the route's lane there, inside a junction its
        internal lane: SUMO's mapping prefers the lane named so when the point is within half its width,
        and keeps the ego's route (hinted with the edge after the junction, SUMO mapped poses inside
        fokr_bs_demo's junction 38 onto other connections' internal lanes, gave the ego their one-edge
        routes and capped its speed at their limits)."""
        i, inside = self.route_step_at(s_m)
        if inside:
            via = self.internal_lane_at(s_m)
            edge, index = via.rsplit("_", 1)
            return (edge, None), (edge, int(index)), i
        edge = self.route.edges[i]
        lane = self._nearest_lane_of(edge, x, y)
        return (edge, lane), (edge, lane), i

    def lane_near(self, x: float, y: float) -> tuple[str, int]:
        """(edge, lane index) of the lane nearest to a point (any lane of the graph)."""
        tree, lane_ids, _ = self.lane_graph.snap_index
        hit = tree.query_nearest(shapely.Point(x, y))
        node = self.lane_graph.graph.nodes[lane_ids[int(hit[0])]]
        return node["edge"], node["index"]

    def lane_at(self, s_m: float) -> tuple[str, int]:
        """(edge, lane index) of the reference path at arc length ``s_m``."""
        return self.lane_near(*self.reference.position_at(s_m))

    def _lane_attr(self, s_m: float, key: str, default: float) -> float:
        edge, idx = self.lane_at(s_m)
        lane = f"{edge}_{idx}"
        return self.lane_graph.graph.nodes[lane][key] if lane in self.lane_graph.graph else default

    def speed_limit_at(self, s_m: float) -> float:
        """The speed limit (m/s) at arc length ``s_m``: inside a junction its internal lane's (SUMO caps the
        speed it derives for a moved vehicle at its lane's limit: driven 10% over it through fokr_bs_demo's
        junction 38, the ego was logged as braking at 10-17 m/s2)."""
        via = self.internal_lane_at(s_m)
        if via is not None:
            return float(self.lane_graph.net.getLane(via).getSpeed())
        return self._lane_attr(s_m, "speed_mps", DEFAULT_SPEED_LIMIT_MPS)

    def lane_width_at(self, s_m: float) -> float:
        return self._lane_attr(s_m, "width_m", DEFAULT_LANE_WIDTH_M)

    def has_lane(self, edge: str, index: int) -> bool:
        return f"{edge}_{index}" in self.lane_graph.graph

    def turns_made(self, s_m: float, past_m: float = 5.0) -> int:
        """Turns (not straight on) whose junction entry lies more than ``past_m`` behind ``s_m``."""
        return sum(1 for s_entry, turn in zip(self.junction_entries_m, self.route.turns)
                   if turn.kind != "straight" and s_m > s_entry + past_m)
