"""The route: A* on the lane graph from an origin to a destination, as one frozen value.

Heuristic and why it never overestimates
----------------------------------------
Every lane is represented by one fixed point of its edge, p(edge). ``LaneGraph.heuristic_scale`` is the
smallest ratio ``cost(u, v) / |p(u) - p(v)|`` over all connection arcs (lane changes have
``p(u) == p(v)`` and cost >= 0). So for every arc ``cost(u, v) >= k |p(u) - p(v)| >= k (|p(u) - t| -
|p(v) - t|)`` by the triangle inequality: ``h(n) = k |p(n) - t|`` with ``t = p(destination edge)`` is
consistent and 0 at the destination, hence admissible, for the distance cost and the time cost alike
(for distance k is about 1, for time about 1 / the fastest speed). Hiding arcs (U-turns, forbidden
edges) only raises costs, so it stays admissible. A callable weight gets no heuristic (Dijkstra).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Collection
from dataclasses import dataclass, replace
from typing import Any

import networkx as nx
import numpy as np

from adrrt_sumo.errors import NoRoute, RouteError
from adrrt_sumo.network.lane_graph import COST_ATTRIBUTES, LaneGraph
from adrrt_sumo.route.astar import Weight, astar_multi
from adrrt_sumo.route.reference_path import blend_lanes, make_reference_path
from adrrt_sumo.lane_path import LanePath
from adrrt_sumo.route.snapping import DEFAULT_MAX_SNAP_M, Anchor, Place, resolve_place

__all__ = ["Turn", "LaneChange", "Route", "plan_route", "from_lane", "TURN_WORDS"]

TURN_WORDS = {
    "s": "straight",
    "l": "left",
    "r": "right",
    "t": "u-turn",
    "L": "slight left",
    "R": "slight right",
}


@dataclass(frozen=True)
class Turn:
    """One junction passage. ``at_m`` is the route distance where the junction is entered (SUMO lengths);
    ``lanes_ok`` are the lane indices of ``from_edge`` from which this turn can be made."""

    junction: str
    dir: str
    kind: str
    at_m: float
    from_edge: str
    to_edge: str
    from_lane: str
    to_lane: str
    via: tuple[str, ...]
    tls: str
    lanes_ok: tuple[int, ...]
    tl_link: int = -1

    def to_dict(self) -> dict[str, Any]:
        return {
            "junction": self.junction, "dir": self.dir, "kind": self.kind, "at_m": round(self.at_m, 3),
            "from_edge": self.from_edge, "to_edge": self.to_edge, "from_lane": self.from_lane,
            "to_lane": self.to_lane, "via": list(self.via), "tls": self.tls, "tl_link": self.tl_link,
            "lanes_ok": list(self.lanes_ok),
        }


@dataclass(frozen=True)
class LaneChange:
    """The ego must move from lane index ``from_index`` to ``to_index`` on ``edge`` somewhere between
    route distances ``earliest_m`` and ``latest_m`` (the edge's driven part), because of ``reason``."""

    edge: str
    from_index: int
    to_index: int
    side: str
    earliest_m: float
    latest_m: float
    reason: str

    def to_dict(self) -> dict[str, Any]:
        return {
            "edge": self.edge, "from_index": self.from_index, "to_index": self.to_index, "side": self.side,
            "earliest_m": round(self.earliest_m, 3), "latest_m": round(self.latest_m, 3), "reason": self.reason,
        }


@dataclass(frozen=True, eq=False)
class Route:
    """A route on a SUMO network.

    ``edges`` is a valid SUMO route (normal edges only); ``lanes`` is the lane sequence, where two
    consecutive lanes of one edge are a lane change. ``length_m`` and ``time_s`` run from the origin's
    position to the destination's, in SUMO lengths, junctions (internal lanes) included; ``time_s`` is
    at free-flow (speed limit). ``cost`` is the objective A* minimised (lane-change penalties included).
    """

    net: str
    vclass: str
    origin: Anchor
    destination: Anchor
    edges: tuple[str, ...]
    lanes: tuple[str, ...]
    turns: tuple[Turn, ...]
    lane_changes: tuple[LaneChange, ...]
    reference_path: LanePath
    length_m: float
    time_s: float
    cost: float
    cost_kind: str

    def to_dict(self) -> dict[str, Any]:
        rp = self.reference_path
        return {
            "net": self.net,
            "vclass": self.vclass,
            "from": {"query": self.origin.query, "edge": self.origin.edge, "lane": self.lanes[0],
                     "pos_m": self.origin.pos_m, "snap_distance_m": round(self.origin.snap_distance_m, 3)},
            "to": {"query": self.destination.query, "edge": self.destination.edge, "lane": self.lanes[-1],
                   "pos_m": self.destination.pos_m,
                   "snap_distance_m": round(self.destination.snap_distance_m, 3)},
            "edges": list(self.edges),
            "lanes": list(self.lanes),
            "turns": [t.to_dict() for t in self.turns],
            "lane_changes": [c.to_dict() for c in self.lane_changes],
            "length_m": round(self.length_m, 3),
            "time_s": round(self.time_s, 3),
            "cost": self.cost,
            "cost_kind": self.cost_kind,
            "reference_path": {
                "x_m": rp.x_m.round(3).tolist(), "y_m": rp.y_m.round(3).tolist(),
                "heading_rad": rp.heading_rad.round(5).tolist(), "s_m": rp.s_m.round(3).tolist(),
            },
        }


def plan_route(
    lane_graph: LaneGraph,
    origin: Place,
    destination: Place,
    *,
    cost: str | Callable[[str, str, dict[str, Any]], float | None] = "distance",
    allow_u_turns: bool = False,
    forbidden_edges: Collection[str] = (),
    max_snap_m: float = DEFAULT_MAX_SNAP_M,
    u_turn_penalty: float | None = None,
) -> Route:
    """Cheapest route from ``origin`` to ``destination`` (edge ids, lane ids or (x, y) positions).

    ``cost`` is ``"distance"`` (m), ``"time"`` (s at the speed limit) or a callable weight
    ``(u, v, data) -> float | None`` over lane-graph arcs (None hides the arc). U-turns (``dir == "t"``)
    are hidden unless ``allow_u_turns``, or taken at ``u_turn_penalty`` more (in the cost's unit: m or s)
    when that is given; lanes of ``forbidden_edges`` are never entered.

    Raises ``UnknownEdge``, ``UnknownLane``, ``PositionFarFromLane``, or ``NoRoute``.
    """
    o = resolve_place(lane_graph, origin, max_snap_m=max_snap_m)
    d = resolve_place(lane_graph, destination, max_snap_m=max_snap_m)
    return _route_between(lane_graph, o, d, cost=cost, allow_u_turns=allow_u_turns, forbidden_edges=forbidden_edges,
                          u_turn_penalty=u_turn_penalty)


def from_lane(lane_graph: LaneGraph, route: Route, lane: str) -> Route | None:
    """``route`` started from ``lane`` (a lane of its first edge) instead of its own first lane: the same
    edges, origin and destination, its lanes planned again from there (its cost, lane changes as A* places
    them); None when ``lane`` is no lane of its first edge or its edges cannot be driven from it."""
    g = lane_graph.graph
    if lane not in g or g.nodes[lane]["edge"] != route.edges[0]:
        return None
    keep = set(route.edges)
    forbidden = [e for e in lane_graph.edge_lanes if e not in keep]
    try:
        alt = _route_between(lane_graph, replace(route.origin, lanes=(lane,)), route.destination,
                             cost=route.cost_kind if route.cost_kind in COST_ATTRIBUTES else "distance",
                             forbidden_edges=forbidden)
    except RouteError:
        return None
    return alt if alt.edges == route.edges else None


def _route_between(lane_graph: LaneGraph, o: Anchor, d: Anchor, *, cost, allow_u_turns: bool = False,
                   forbidden_edges: Collection[str] = (), u_turn_penalty: float | None = None) -> Route:
    """``plan_route`` between two resolved anchors."""
    forbidden = frozenset(forbidden_edges)
    for anchor, what in ((o, "origin"), (d, "destination")):
        if anchor.edge in forbidden:
            raise RouteError(f"{what} edge {anchor.edge!r} is among the forbidden edges")
    if u_turn_penalty is not None and not (math.isfinite(u_turn_penalty) and u_turn_penalty >= 0):
        raise RouteError(f"the U-turn penalty must be a finite number >= 0, got {u_turn_penalty:g}")
    weight, cost_kind, heuristic = _weight(lane_graph, cost, allow_u_turns, forbidden, d.edge, u_turn_penalty)
    path = None
    if o.edge == d.edge and (o.pos_m or 0.0) <= (d.pos_m if d.pos_m is not None else math.inf):
        # Same edge, destination ahead: only lane changes on this edge.
        def on_edge(u, v, data, _w=weight):
            return _w(u, v, data) if data["kind"] == "lane_change" else None

        try:
            path, total = astar_multi(lane_graph.graph, dict.fromkeys(o.lanes, 0.0), d.lanes, weight=on_edge)
        except nx.NetworkXNoPath:
            path = None
    if path is None:
        sources: dict[str, float] = dict.fromkeys(o.lanes, 0.0)
        prefixes: dict[str, list[str]] = {}
        if o.edge == d.edge:
            sources, prefixes = _leave_edge(lane_graph, o, weight)
        try:
            path, total = astar_multi(lane_graph.graph, sources, d.lanes, weight=weight, heuristic=heuristic)
        except nx.NetworkXNoPath:
            raise NoRoute(
                f"no route for {lane_graph.vclass} from {o.query!r} to {d.query!r} in "
                f"{lane_graph.net_path or 'the network'}"
                + ("" if allow_u_turns or u_turn_penalty is not None else " without U-turns")
                + (f" avoiding {len(forbidden)} forbidden edge(s)" if forbidden else "")
            ) from None
        if prefixes:
            path = prefixes[path[0]] + path
    return _assemble(lane_graph, path, total, cost_kind, o, d)


def _leave_edge(lane_graph: LaneGraph, o: Anchor, weight) -> tuple[dict[str, float], dict[str, list[str]]]:
    """For a loop back to the origin edge: the lanes just past the origin edge's junction, with the cost
    to reach them (lane changes on the origin edge included) and the lane path before them."""
    g = lane_graph.graph

    def lane_change(u, v, data):
        return weight(u, v, data) if data["kind"] == "lane_change" else None

    within, paths = nx.multi_source_dijkstra(g, set(o.lanes), weight=lane_change)
    sources: dict[str, float] = {}
    prefixes: dict[str, list[str]] = {}
    for lane, c in within.items():
        for v, data in g._succ[lane].items():
            w = weight(lane, v, data) if data["kind"] == "connection" else None
            if w is not None and c + w < sources.get(v, math.inf):
                sources[v] = c + w
                prefixes[v] = paths[lane]
    return sources, prefixes


def _weight(lane_graph: LaneGraph, cost, allow_u_turns: bool, forbidden: frozenset[str], target_edge: str,
            u_turn_penalty: float | None = None):
    nodes = lane_graph.graph.nodes
    extra = 0.0 if allow_u_turns else u_turn_penalty  # None: U-turns hidden
    if callable(cost):
        user: Weight = cost

        def weight(u, v, data):
            if data["dir"] == "t" and extra is None:
                return None
            if forbidden and nodes[v]["edge"] in forbidden:
                return None
            w = user(u, v, data)
            return w + extra if (w is not None and data["dir"] == "t") else w

        return weight, "custom", None
    if cost not in COST_ATTRIBUTES:
        raise ValueError(f"cost must be 'distance', 'time' or a callable, got {cost!r}")
    attr = COST_ATTRIBUTES[cost]
    if extra == 0.0 and not forbidden:
        def weight(u, v, data):
            return data[attr]
    else:
        def weight(u, v, data):
            if forbidden and nodes[v]["edge"] in forbidden:
                return None
            if data["dir"] == "t":
                return None if extra is None else data[attr] + extra
            return data[attr]

    scale = lane_graph.heuristic_scale(cost)
    tx, ty = lane_graph.edge_end_xy[target_edge]
    ends = lane_graph.edge_end_xy

    def heuristic(n):
        x, y = ends[nodes[n]["edge"]]
        return scale * math.hypot(x - tx, y - ty)

    return weight, cost, heuristic


def _segments(lane_graph: LaneGraph, path: list[str]) -> tuple[list[list[str]], list[dict[str, Any]]]:
    """The lane path split into per-edge segments (lanes joined by lane changes), and the connection arcs
    that join the segments."""
    g = lane_graph.graph
    segments: list[list[str]] = [[path[0]]]
    connections: list[dict[str, Any]] = []
    for u, v in zip(path, path[1:]):
        data = g.edges[u, v]
        if data["kind"] == "connection":
            connections.append(data)
            segments.append([v])
        else:
            segments[-1].append(v)
    return segments, connections


def _assemble(lane_graph: LaneGraph, path: list[str], cost: float, cost_kind: str, o: Anchor, d: Anchor) -> Route:
    nodes = lane_graph.graph.nodes
    segments, connections = _segments(lane_graph, path)
    turns: list[Turn] = []
    lane_changes: list[LaneChange] = []
    pending: list[LaneChange] = []  # waiting for the next real (non-straight) turn to name their reason
    pieces = []
    s = 0.0
    time_s = 0.0
    n = len(segments)
    for i, seg in enumerate(segments):
        edge = nodes[seg[0]]["edge"]
        length = nodes[seg[0]]["length_m"]
        start = (o.pos_m or 0.0) if i == 0 else 0.0
        end = d.pos_m if (i == n - 1 and d.pos_m is not None) else length
        start, end = min(max(start, 0.0), length), min(max(end, 0.0), length)
        end = max(end, start) if i == 0 and n == 1 else end
        driven = end - start
        seg_start_s, seg_end_s = s, s + driven
        speed = min(nodes[lane]["speed_mps"] for lane in seg)
        time_s += driven / speed
        frac = (start / length, end / length) if length > 0 else (0.0, 1.0)
        pieces.append(blend_lanes([lane_graph.shape_of(lane) for lane in seg], *frac))
        s = seg_end_s
        next_turn = None
        if i < n - 1:
            data = connections[i]
            to_edge = nodes[segments[i + 1][0]]["edge"]
            next_turn = Turn(junction=data["junction"], dir=data["dir"], kind=TURN_WORDS.get(data["dir"], data["dir"]),
                             at_m=s, from_edge=edge, to_edge=to_edge, from_lane=seg[-1], to_lane=segments[i + 1][0],
                             via=data["via"], tls=data["tls"], lanes_ok=_lanes_ok(lane_graph, edge, to_edge),
                             tl_link=data["tl_link"])
            turns.append(next_turn)
            for via in data["via"]:
                pieces.append(lane_graph.shape_of(via))
            s += data["via_length_m"]
            time_s += data["time_s"] - nodes[segments[i + 1][0]]["length_m"] / nodes[segments[i + 1][0]]["speed_mps"]
        pending += [LaneChange(edge, nodes[a]["index"], nodes[b]["index"],
                               "left" if nodes[b]["index"] > nodes[a]["index"] else "right", seg_start_s, seg_end_s, "")
                    for a, b in zip(seg, seg[1:])]
        if next_turn is not None and next_turn.kind != "straight":
            reason = f"{next_turn.kind} at junction {next_turn.junction} into {next_turn.to_edge}"
            lane_changes += [replace(c, reason=reason) for c in pending]
            pending = []
    lane_changes += [replace(c, reason="destination lane") for c in pending]
    edges = tuple(nodes[seg[0]]["edge"] for seg in segments)
    net_name = str(lane_graph.net_path) if lane_graph.net_path else ""
    return Route(net=net_name, vclass=lane_graph.vclass, origin=o, destination=d, edges=edges, lanes=tuple(path),
                 turns=tuple(turns), lane_changes=tuple(lane_changes), reference_path=make_reference_path(pieces),
                 length_m=s, time_s=time_s, cost=cost, cost_kind=cost_kind)


def _lanes_ok(lane_graph: LaneGraph, from_edge: str, to_edge: str) -> tuple[int, ...]:
    g = lane_graph.graph
    nodes = g.nodes
    ok = []
    for lane in lane_graph.edge_lanes[from_edge]:
        if any(data["kind"] == "connection" and nodes[v]["edge"] == to_edge for v, data in g._succ[lane].items()):
            ok.append(nodes[lane]["index"])
    return tuple(ok)


def u_turn_radius_m(lane_graph: LaneGraph, turn: Turn) -> float:
    """The tightest radius (m) of a junction passage's internal lanes (0 when it has none: SUMO jumps)."""
    shapes = [lane_graph.shape_of(v) for v in turn.via]
    pts = np.vstack(shapes) if shapes else np.zeros((0, 2))
    if len(pts) < 3:
        return 0.0
    k = float(LanePath.from_points(pts).curvature_per_m.max())
    return 1.0 / k if k > 1e-9 else math.inf


def u_turn_note(lane_graph: LaneGraph, origin: Place, destination: Place, route: Route | None,
                min_radius_m: float | None = None, **kwargs) -> str | None:
    """When U-turns were left out and a route with one is shorter (by half at least, or the only one): a
    sentence saying so, naming the junction and the turnaround's radius (and that it is tighter than
    ``min_radius_m``, when given); else None. ``kwargs`` go to ``plan_route``."""
    try:
        with_u = plan_route(lane_graph, origin, destination, allow_u_turns=True, **kwargs)
    except RouteError:
        return None
    u_turns = [t for t in with_u.turns if t.dir == "t"]
    if not u_turns or (route is not None and with_u.length_m > 0.5 * route.length_m):
        return None
    t = u_turns[0]
    radius = u_turn_radius_m(lane_graph, t)
    tight = f", tighter than the ego's {min_radius_m:g} m" if min_radius_m is not None and radius < min_radius_m \
        else ""
    where = f"a U-turn at junction {t.junction} ({t.from_edge} -> {t.to_edge}, radius {radius:.1f} m{tight})"
    if route is None:
        return f"the only routes take {where}: {with_u.length_m:.0f} m"
    return f"this route avoids {where}: {route.length_m:.0f} m instead of {with_u.length_m:.0f} m with it"
