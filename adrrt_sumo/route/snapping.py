"""Turning an origin or destination (edge id, lane id, or x, y) into lanes and a position."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import shapely

from adrrt_sumo.errors import PositionFarFromLane, UnknownEdge, UnknownLane
from adrrt_sumo.network.lane_graph import LaneGraph

__all__ = ["Place", "Anchor", "resolve_place", "parse_place", "DEFAULT_MAX_SNAP_M"]

DEFAULT_MAX_SNAP_M = 25.0

Place = str | tuple[float, float]
"""An edge id, a lane id, ``"edge:ID"``, ``"lane:ID"``, or an (x, y) position in network metres."""


@dataclass(frozen=True)
class Anchor:
    """Where a route starts or ends.

    ``lanes`` are the lanes it may use there (all allowed lanes of an edge, or one lane); ``pos_m`` is the
    position along the edge (None: the edge's start for an origin, its end for a destination);
    ``snap_distance_m`` is how far an (x, y) query was from the lane it snapped to (0 for ids).
    """

    query: str
    edge: str
    lanes: tuple[str, ...]
    pos_m: float | None
    snap_distance_m: float


def parse_place(text: str) -> Place:
    """CLI text to a place: ``"x,y"`` becomes a position, anything else stays an id."""
    parts = text.split(",")
    if len(parts) == 2:
        try:
            return (float(parts[0]), float(parts[1]))
        except ValueError:
            pass
    return text


def resolve_place(lane_graph: LaneGraph, place: Place, *, max_snap_m: float = DEFAULT_MAX_SNAP_M) -> Anchor:
    """Resolve a place against the lane graph.

    Raises ``UnknownEdge`` / ``UnknownLane`` for ids that are not usable lanes of the class, and
    ``PositionFarFromLane`` for a position farther than ``max_snap_m`` from every allowed lane.
    """
    net_name = lane_graph.net_path or "the network"
    if isinstance(place, tuple):
        return _snap(lane_graph, place, max_snap_m)
    text = place
    kind = None
    if text.startswith(("edge:", "lane:")):
        kind, text = text.split(":", 1)
    nodes = lane_graph.graph.nodes
    if kind in (None, "edge") and text in lane_graph.edge_lanes:
        return Anchor(place, text, lane_graph.edge_lanes[text], None, 0.0)
    if kind in (None, "lane") and text in nodes:
        return Anchor(place, nodes[text]["edge"], (text,), None, 0.0)
    if kind == "lane" or (kind is None and lane_graph.net.hasEdge(text.rsplit("_", 1)[0]) and "_" in text):
        if _lane_exists(lane_graph, text):
            raise UnknownLane(f"lane {text!r} of {net_name} does not allow vehicle class {lane_graph.vclass!r}")
        raise UnknownLane(f"unknown lane {text!r} in {net_name}")
    if lane_graph.net.hasEdge(text):
        raise UnknownEdge(f"edge {text!r} of {net_name} has no lane for vehicle class {lane_graph.vclass!r}")
    raise UnknownEdge(f"unknown edge or lane {text!r} in {net_name}")


def _lane_exists(lane_graph: LaneGraph, lane_id: str) -> bool:
    try:
        lane_graph.net.getLane(lane_id)
    except (KeyError, IndexError, ValueError):
        return False
    return True


def _snap(lane_graph: LaneGraph, xy: tuple[float, float], max_snap_m: float) -> Anchor:
    x, y = float(xy[0]), float(xy[1])
    if not (np.isfinite(x) and np.isfinite(y)):
        raise PositionFarFromLane(f"position {xy!r} is not finite")
    tree, lane_ids, lines = lane_graph.snap_index
    point = shapely.Point(x, y)
    hits, dists = tree.query_nearest(point, max_distance=max_snap_m, return_distance=True, all_matches=False)
    if len(hits) == 0:
        raise PositionFarFromLane(
            f"position ({x:g}, {y:g}) is more than {max_snap_m:g} m from every {lane_graph.vclass} lane"
            f" of {lane_graph.net_path or 'the network'}"
        )
    i = int(hits[0])
    lane_id = lane_ids[i]
    line = lines[i]
    node = lane_graph.graph.nodes[lane_id]
    geom_len = line.length
    pos = line.project(point) * (node["length_m"] / geom_len if geom_len > 0 else 1.0)
    return Anchor(f"{x:g},{y:g}", node["edge"], (lane_id,), float(pos), float(dists[0]))
