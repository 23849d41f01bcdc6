"""The drivable area along a route: the lanes the ego may use, as shapely polygons."""

from __future__ import annotations

import math
from collections import OrderedDict

import numpy as np
import shapely

from adrrt_sumo.network.lane_graph import LaneGraph

__all__ = ["DrivableArea"]

UNIONS_KEPT = 64  # a drivable area keeps the unions of this many sets of route steps


class DrivableArea:
    """Where the ego may drive on its route: every lane of the route's edges (all run the route's way),
    and the internal lanes of every connection from one route edge to the next, each buffered by half its
    width (flat caps). Lanes of other edges, opposite directions and junction corners stay out, so a plan
    never cuts a turn across oncoming lanes.

    With ``junction_entries_m`` (the reference path's arc length where the route enters each of its
    junctions, one per pair of consecutive edges), each step of the route (an edge and the connection to
    the next) knows the stretch of the route it covers, and ``around`` can keep only the steps that
    overlap a stretch: where a route passes the same place twice, a plan for the first pass never
    jumps onto the second. The lanes of the last edge run on straight for ``end_extension_m`` past their
    end, so that a goal at the destination (the lane's end) is not inside the wall the end would be."""

    def __init__(self, lane_graph: LaneGraph, route_edges, junction_entries_m=None,
                 end_extension_m: float = 6.0) -> None:
        self._lane_graph = lane_graph
        self._last_lanes = frozenset(lane_graph.edge_lanes[list(route_edges)[-1]]) if len(route_edges) else frozenset()
        self._extension_m = end_extension_m
        edges = list(route_edges)
        graph = lane_graph.graph
        steps: list[set[str]] = []
        for i, e in enumerate(edges):
            lanes = set(lane_graph.edge_lanes[e])
            if i + 1 < len(edges):
                for lane in lane_graph.edge_lanes[e]:
                    for v, data in graph.succ[lane].items():
                        if data["kind"] == "connection" and graph.nodes[v]["edge"] == edges[i + 1]:
                            lanes.update(data["via"])
            steps.append(lanes)
        self._steps = [frozenset(s) for s in steps]
        if junction_entries_m is not None and len(junction_entries_m) == len(edges) - 1:
            entries = [-math.inf, *junction_entries_m, math.inf]
            # step i: from entering edge i (the junction before it) to leaving the junction after it
            self._ranges = [(entries[i], entries[i + 2] if i + 2 < len(entries) else math.inf)
                            for i in range(len(edges))]
        else:
            self._ranges = [(-math.inf, math.inf)] * len(edges)
        self._unions: OrderedDict[tuple[int, ...], shapely.Geometry] = OrderedDict()  # this area's, least recent first
        self.area = self._union(tuple(range(len(edges))))
        shapely.prepare(self.area)

    def _union(self, step_ids: tuple[int, ...]) -> shapely.Geometry:
        """The area of the route's steps ``step_ids`` (the last ``UNIONS_KEPT`` asked for are kept)."""
        if step_ids in self._unions:
            self._unions.move_to_end(step_ids)
            return self._unions[step_ids]
        area = self._unions[step_ids] = self._build_union(step_ids)
        if len(self._unions) > UNIONS_KEPT:
            self._unions.popitem(last=False)
        return area

    def _build_union(self, step_ids: tuple[int, ...]) -> shapely.Geometry:
        lanes = set().union(*(self._steps[i] for i in step_ids)) if step_ids else set()
        net = self._lane_graph.net
        pieces = []
        for lane_id in sorted(lanes):
            shape = self._lane_graph.shape_of(lane_id)
            if len(shape) >= 2 and lane_id in self._last_lanes and self._extension_m > 0:
                d = np.asarray(shape[-1], dtype=float) - np.asarray(shape[-2], dtype=float)
                n = float(np.hypot(*d))
                if n > 1e-9:
                    shape = np.vstack([shape, np.asarray(shape[-1], dtype=float) + d / n * self._extension_m])
            if len(shape) >= 2:
                width = net.getLane(lane_id).getWidth()
                pieces.append(shapely.buffer(shapely.LineString(shape), width / 2, cap_style="flat"))
        # a morphological closing (grow, then shrink, by 0.5 m) seals the slits left where lanes' flat caps
        # meet: shrunk by the ego's radius, a slit would become a wall across the road
        return shapely.buffer(shapely.buffer(shapely.union_all(pieces), 0.5, join_style="mitre"), -0.5,
                              join_style="mitre")

    def around(self, xmin: float, ymin: float, xmax: float, ymax: float,
               route_s_m: tuple[float, float] | None = None) -> shapely.Geometry:
        """The area inside a box; with ``route_s_m`` (from, to), only the route's steps that overlap that
        stretch of the reference path."""
        area = self.area
        if route_s_m is not None:
            lo, hi = route_s_m
            ids = tuple(i for i, (a, b) in enumerate(self._ranges) if a <= hi and b >= lo)
            if len(ids) < len(self._steps):
                area = self._union(ids)
        return shapely.clip_by_rect(area, xmin, ymin, xmax, ymax)

    def contains(self, x: float, y: float) -> bool:
        return bool(shapely.contains_xy(self.area, x, y))
