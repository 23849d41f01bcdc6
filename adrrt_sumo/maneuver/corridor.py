"""The route as the loop drives it: the reference path with its corners rounded, where each junction
is entered, the signalised stop lines, and lane lookups along it."""

from __future__ import annotations

from dataclasses import dataclass

import shapely

from adrrt_sumo.network.lane_graph import LaneGraph
from adrrt_sumo.route.route import Route
from adrrt_sumo.trajectory.path import LanePath, chaikin, resample

__all__ = ["RouteCorridor", "StopLine"]

DEFAULT_SPEED_LIMIT_MPS = 13.89  # where the reference path is not on a lane of the graph
DEFAULT_LANE_WIDTH_M = 3.2


@dataclass(frozen=True)
class StopLine:
    """A signalised junction entry: arc length on the reference path, the light and its link index."""

    s_m: float
    tls_id: str
    link_index: int


@dataclass(frozen=True, eq=False)
class RouteCorridor:
    """``reference``: the route's reference path with the corners where lanes meet internal lanes
    rounded for driving (resampled at 2 m, three Chaikin passes, resampled at 1 m). ``junction_entries_m``:
    arc length where each of the route's turns (one per junction) is entered. ``stop_lines``: the
    signalised ones among them."""

    lane_graph: LaneGraph
    route: Route
    reference: LanePath
    junction_entries_m: tuple[float, ...]
    stop_lines: tuple[StopLine, ...]
    route_edges: frozenset[str]

    @classmethod
    def from_route(cls, lane_graph: LaneGraph, route: Route) -> RouteCorridor:
        ref = LanePath.from_points(resample(chaikin(resample(route.reference_path.xy, 2.0), 3), 1.0))
        entries = []
        hint = 0.0
        for t in route.turns:
            end = lane_graph.shape_of(t.from_lane)[-1]
            hint, _ = ref.local_coordinates(float(end[0]), float(end[1]), s_hint=hint, window_m=400)
            entries.append(hint)
        stops = tuple(StopLine(s, t.tls, t.tl_link) for s, t in zip(entries, route.turns) if t.tls and t.tl_link >= 0)
        return cls(lane_graph, route, ref, tuple(entries), stops, frozenset(route.edges))

    def lane_near(self, x: float, y: float) -> tuple[str, int]:
        """(edge, lane index) of the lane nearest to a point (any lane of the graph)."""
        tree, lane_ids, _ = self.lane_graph.snap_index
        hit = tree.query_nearest(shapely.Point(x, y))
        node = self.lane_graph.graph.nodes[lane_ids[int(hit[0])]]
        return node["edge"], node["index"]

    def lane_at(self, s_m: float) -> tuple[str, int]:
        """(edge, lane index) of the reference path at arc length ``s_m``."""
        return self.lane_near(*self.reference.position_at(s_m))

    def lane_on_route(self, x: float, y: float, s_m: float) -> tuple[str, int]:
        """The lane nearest to a point, or, where that lane is not on the route (near a junction it can
        be a crossing street's), the reference path's lane half a metre past ``s_m``."""
        edge, index = self.lane_near(x, y)
        if edge not in self.route_edges:
            edge, index = self.lane_at(min(s_m + 0.5, self.reference.length_m))
        return edge, index

    def _lane_attr(self, s_m: float, key: str, default: float) -> float:
        edge, idx = self.lane_at(s_m)
        lane = f"{edge}_{idx}"
        return self.lane_graph.graph.nodes[lane][key] if lane in self.lane_graph.graph else default

    def speed_limit_at(self, s_m: float) -> float:
        return self._lane_attr(s_m, "speed_mps", DEFAULT_SPEED_LIMIT_MPS)

    def lane_width_at(self, s_m: float) -> float:
        return self._lane_attr(s_m, "width_m", DEFAULT_LANE_WIDTH_M)

    def has_lane(self, edge: str, index: int) -> bool:
        return f"{edge}_{index}" in self.lane_graph.graph

    def turns_made(self, s_m: float, past_m: float = 5.0) -> int:
        """Turns (not straight on) whose junction entry lies more than ``past_m`` behind ``s_m``."""
        return sum(1 for s_entry, turn in zip(self.junction_entries_m, self.route.turns)
                   if turn.kind != "straight" and s_m > s_entry + past_m)
