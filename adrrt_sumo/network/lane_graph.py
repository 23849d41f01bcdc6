"""The lane-level road graph: a networkx DiGraph whose nodes are the lanes a vehicle class may use.

Arcs
----
- ``kind="connection"``: a SUMO connection lane -> lane through a junction, with its direction code
  (``s l r t L R``), junction id, internal ("via") lanes and their length.
- ``kind="lane_change"``: between adjacent lanes of the same edge that both allow the class.

Every arc carries two costs: ``length_m`` and ``time_s``. Entering a lane through a connection costs the
via length plus the target edge's length (so a path's cost counts every lane after the first in full,
like sumolib's router); a lane change costs ``lane_change_penalty_m`` (time: that distance at the lane's
speed).
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import Any

import networkx as nx
import numpy as np
import shapely
import sumolib
from sumolib.net.lane import SUMO_VEHICLE_CLASSES

from adrrt_sumo.errors import VehicleClassError
from adrrt_sumo.network.reading import read_network

__all__ = ["LaneGraph", "build_lane_graph", "load_lane_graph", "DEFAULT_LANE_CHANGE_PENALTY_M"]

DEFAULT_LANE_CHANGE_PENALTY_M = 10.0
COST_ATTRIBUTES = {"distance": "length_m", "time": "time_s"}


@dataclass(frozen=True, eq=False)
class LaneGraph:
    """A lane-level graph plus the lookups that routing needs.

    ``edge_end_xy`` maps every edge id that has a node to one fixed point of that edge (the end of its
    first allowed lane); the A* heuristic measures straight lines between these points.
    """

    graph: nx.DiGraph
    net: sumolib.net.Net = field(repr=False)
    vclass: str
    lane_change_penalty_m: float
    edge_lanes: dict[str, tuple[str, ...]] = field(repr=False)
    edge_end_xy: dict[str, tuple[float, float]] = field(repr=False)

    @property
    def net_path(self) -> Path | None:
        return getattr(self.net, "adrrt_path", None)

    @cached_property
    def _shapes(self) -> dict[str, np.ndarray]:
        return {}

    @cached_property
    def snap_index(self) -> tuple[shapely.STRtree, list[str], list[shapely.LineString]]:
        """A shapely STRtree over the graph's lane centre lines, with the lane ids and lines it holds."""
        lane_ids = list(self.graph.nodes)
        lines = [shapely.LineString(self.shape_of(lid)) for lid in lane_ids]
        return shapely.STRtree(lines), lane_ids, lines

    @cached_property
    def _lines(self) -> dict[str, shapely.LineString]:
        return {}

    def line_of(self, lane_id: str) -> shapely.LineString:
        """``shape_of`` as a shapely line (cached)."""
        lines = self._lines
        if lane_id not in lines:
            lines[lane_id] = shapely.LineString(self.shape_of(lane_id))
        return lines[lane_id]

    def shape_of(self, lane_id: str) -> np.ndarray:
        """Centre line of any lane, internal ones included, as an (n, 2) array (cached)."""
        shapes = self._shapes
        if lane_id not in shapes:
            shapes[lane_id] = np.asarray(self.net.getLane(lane_id).getShape(), dtype=float)[:, :2]
        return shapes[lane_id]

    def heuristic_scale(self, cost: str) -> float:
        """Smallest ratio of arc cost to the straight-line displacement of the arc's edge points.

        For every arc (u, v): cost(u, v) >= scale * |p(u) - p(v)|, so ``scale * |p(n) - p(target)|``
        never overestimates the remaining cost and is consistent (triangle inequality).
        """
        return self._scales[COST_ATTRIBUTES[cost]]

    @cached_property
    def _scales(self) -> dict[str, float]:
        scales = {}
        nodes = self.graph.nodes
        for attr in COST_ATTRIBUTES.values():
            best = math.inf
            for u, v, data in self.graph.edges(data=True):
                if data["kind"] != "connection":
                    continue
                pu = self.edge_end_xy[nodes[u]["edge"]]
                pv = self.edge_end_xy[nodes[v]["edge"]]
                d = math.hypot(pu[0] - pv[0], pu[1] - pv[1])
                if d > 1e-9:
                    best = min(best, data[attr] / d)
            scales[attr] = 0.0 if best == math.inf else best
        return scales


def _via_chain(net: sumolib.net.Net, via_id: str, cache: dict[str, tuple[tuple[str, ...], float, float]]):
    """Internal lanes from ``via_id`` to the next normal lane: (ids, length_m, time_s)."""
    if via_id in cache:
        return cache[via_id]
    ids: list[str] = []
    length = 0.0
    time = 0.0
    lane_id = via_id
    while lane_id:
        lane = net.getLane(lane_id)
        ids.append(lane_id)
        length += lane.getLength()
        time += lane.getLength() / lane.getSpeed()
        outgoing = lane.getOutgoing()
        lane_id = outgoing[0].getViaLaneID() if outgoing else ""
    cache[via_id] = (tuple(ids), length, time)
    return cache[via_id]


def build_lane_graph(
    net: sumolib.net.Net,
    *,
    vclass: str = "passenger",
    lane_change_penalty_m: float = DEFAULT_LANE_CHANGE_PENALTY_M,
) -> LaneGraph:
    """Build the lane graph of ``net`` for ``vclass``.

    Lanes, connections and internal lanes that the class may not use (footways, rail, walking areas,
    crossings) never appear. Raises ``VehicleClassError`` for an unknown class or one no lane allows.
    """
    if vclass not in SUMO_VEHICLE_CLASSES:
        raise VehicleClassError(f"unknown vehicle class {vclass!r} (SUMO classes: passenger, truck, bus, ...)")
    if not (lane_change_penalty_m >= 0 and math.isfinite(lane_change_penalty_m)):
        raise ValueError(f"lane_change_penalty_m must be finite and >= 0, got {lane_change_penalty_m!r}")
    node_rows, lane_ids, edge_lanes, edge_end = _lanes(net, vclass)
    graph = nx.DiGraph()
    graph.add_nodes_from(node_rows)
    nodes = dict(node_rows)
    arcs = _connection_arcs(net, vclass, lane_ids, nodes)
    arcs.update(_lane_change_arcs(edge_lanes, nodes, lane_change_penalty_m))
    graph.add_edges_from((u, v, data) for (u, v), data in arcs.items())
    return LaneGraph(graph, net, vclass, float(lane_change_penalty_m), edge_lanes, edge_end)


def _lanes(net: sumolib.net.Net, vclass: str):
    """The lanes ``vclass`` may use as graph nodes: (node rows, sumolib Lane -> id, edge -> its lane ids,
    edge -> the end of its first such lane)."""
    edge_lanes: dict[str, tuple[str, ...]] = {}
    edge_end: dict[str, tuple[float, float]] = {}
    lane_ids: dict[Any, str] = {}  # sumolib Lane -> id (Lane.getID() is slow: it searches the edge)
    node_rows = []
    for edge in net.getEdges(withInternal=False):
        if edge.getFunction() != "":
            continue
        eid = edge.getID()
        length = edge.getLength()
        ids = []
        for index, lane in enumerate(edge.getLanes()):
            if not lane.allows(vclass):
                continue
            lid = f"{eid}_{index}"
            lane_ids[lane] = lid
            ids.append(lid)
            node_rows.append((lid, {"edge": eid, "index": index, "length_m": length,
                                    "speed_mps": lane.getSpeed(), "width_m": lane.getWidth()}))
            if len(ids) == 1:
                end = lane.getShape()[-1]
                edge_end[eid] = (end[0], end[1])
        if ids:
            edge_lanes[eid] = tuple(ids)
    if not node_rows:
        path = getattr(net, "adrrt_path", "the network")
        raise VehicleClassError(f"no lane of {path} allows vehicle class {vclass!r}")
    return node_rows, lane_ids, edge_lanes, edge_end


def _connection_arcs(net: sumolib.net.Net, vclass: str, lane_ids: dict, nodes: dict) -> dict:
    """(from lane, to lane) -> the arc of the shortest connection between them ``vclass`` may take."""
    via_cache: dict[str, Any] = {}
    arcs: dict[tuple[str, str], dict[str, Any]] = {}
    for lane, from_id in lane_ids.items():
        junction = lane.getEdge().getToNode().getID()
        for conn in lane.getOutgoing():
            to_id = lane_ids.get(conn.getToLane())
            if to_id is None or not conn.allows(vclass):
                continue
            via_id = conn.getViaLaneID()
            via, via_len, via_time = _via_chain(net, via_id, via_cache) if via_id else ((), 0.0, 0.0)
            to_data = nodes[to_id]
            length_m = via_len + to_data["length_m"]
            old = arcs.get((from_id, to_id))
            if old is not None and old["length_m"] <= length_m:
                continue
            arcs[(from_id, to_id)] = {
                "kind": "connection", "dir": conn.getDirection(), "junction": junction, "via": via,
                "via_length_m": via_len, "length_m": length_m,
                "time_s": via_time + to_data["length_m"] / to_data["speed_mps"], "tls": conn.getTLSID() or "",
                "tl_link": conn.getTLLinkIndex() if conn.getTLSID() else -1,
            }
    return arcs


def _lane_change_arcs(edge_lanes: dict, nodes: dict, penalty_m: float) -> dict:
    """(lane, adjacent lane) -> the lane change's arc, both ways between neighbours of one edge."""
    arcs = {}
    for ids in edge_lanes.values():
        by_index = {nodes[lid]["index"]: lid for lid in ids}
        for idx, lid in by_index.items():
            left = by_index.get(idx + 1)
            if left is None:
                continue
            for a, b, side in ((lid, left, "left"), (left, lid, "right")):
                arcs[(a, b)] = {
                    "kind": "lane_change", "dir": side, "junction": "", "via": (), "via_length_m": 0.0,
                    "length_m": penalty_m, "time_s": penalty_m / nodes[b]["speed_mps"], "tls": "", "tl_link": -1,
                }
    return arcs


def load_lane_graph(
    name_or_path: str | os.PathLike[str],
    *,
    vclass: str = "passenger",
    lane_change_penalty_m: float = DEFAULT_LANE_CHANGE_PENALTY_M,
) -> LaneGraph:
    """Read a network (name or path) and build its lane graph in one call."""
    return build_lane_graph(read_network(name_or_path), vclass=vclass, lane_change_penalty_m=lane_change_penalty_m)
