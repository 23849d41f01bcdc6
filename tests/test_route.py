"""Route values: turns, lane-change plan, reference geometry, options and bad input."""

from __future__ import annotations

import math

import numpy as np
import pytest

from adrrt_sumo.errors import NoRoute, PositionFarFromLane, RouteError, UnknownEdge, UnknownLane
from adrrt_sumo.route.route import TURN_WORDS, plan_route, u_turn_note, u_turn_radius_m
from helpers import ROUTING_NETS, lane_graph, od_pairs


def check_route(g, route):
    net = g.net
    nodes = g.graph.nodes
    # a valid SUMO route: consecutive edges are connected for the class
    for a, b in zip(route.edges, route.edges[1:]):
        assert net.getEdge(b) in net.getEdge(a).getAllowedOutgoing("passenger"), (a, b)
    assert route.lanes[0] in route.origin.lanes and route.lanes[-1] in route.destination.lanes
    assert len(route.turns) == len(route.edges) - 1
    at = [t.at_m for t in route.turns]
    assert at == sorted(at) and all(0 <= x <= route.length_m for x in at)
    for t in route.turns:
        assert t.kind == TURN_WORDS[t.dir]
        assert nodes[t.from_lane]["index"] in t.lanes_ok
        assert net.getEdge(t.from_edge).getToNode().getID() == t.junction
    for c in route.lane_changes:
        assert abs(c.to_index - c.from_index) == 1
        assert c.earliest_m <= c.latest_m
        assert c.side == ("left" if c.to_index > c.from_index else "right")
    # the reference path runs from the origin to the destination through the junctions, without gaps
    rp = route.reference_path
    steps = np.hypot(np.diff(rp.x_m), np.diff(rp.y_m))
    assert np.all(np.diff(rp.s_m) > 0)
    assert rp.length_m == pytest.approx(route.length_m, rel=0.08, abs=3.0)
    assert np.all(np.isfinite(rp.heading_rad))
    first = g.shape_of(route.lanes[0])
    last = g.shape_of(route.lanes[-1])
    if route.origin.pos_m is None:
        assert math.dist(rp.xy[0], first[0]) < 0.5
    if route.destination.pos_m is None:
        assert math.dist(rp.xy[-1], last[-1]) < 0.5
    # no jump larger than the longest straight piece of a lane shape
    longest = max(np.hypot(*np.diff(g.shape_of(lane), axis=0).T).max() for lane in set(route.lanes))
    longest = max([longest] + [np.hypot(*np.diff(g.shape_of(v), axis=0).T).max()
                               for t in route.turns for v in t.via])
    assert steps.max() <= longest + 1e-6


@pytest.mark.parametrize("name", ROUTING_NETS)
def test_route_properties(name):
    g = lane_graph(name)
    checked = 0
    for origin, destination in od_pairs(g, 150, seed=3):
        try:
            route = plan_route(g, origin, destination)
        except NoRoute:
            continue
        check_route(g, route)
        assert not any(t.dir == "t" for t in route.turns)
        checked += 1
    assert checked >= 30


def test_grid_left_turn_needs_turn_lane():
    g = lane_graph("grid")
    route = plan_route(g, "A0A1", "D3D4")
    kinds = [t.kind for t in route.turns if t.kind != "straight"]
    assert kinds == ["right", "left"]
    left = next(t for t in route.turns if t.kind == "left")
    # left turns leave from the dedicated (leftmost) turn lane only
    n_lanes = g.net.getEdge(left.from_edge).getLaneNumber()
    assert left.lanes_ok == (n_lanes - 1,)
    assert g.graph.nodes[left.from_lane]["index"] == n_lanes - 1
    assert left.tls  # signalised
    assert route.lane_changes and route.lane_changes[-1].reason.startswith("left at junction D3")
    check_route(g, route)


def test_positions_are_snapped_and_lengths_follow():
    g = lane_graph("grid")
    whole = plan_route(g, "A0A1", "D3D4")
    lane = whole.lanes[0]
    shape = g.shape_of(lane)
    mid = (shape[0] + shape[-1]) / 2 + np.array([1.0, 0.0])  # 1 m beside the lane centre
    route = plan_route(g, (float(mid[0]), float(mid[1])), "D3D4")
    assert route.origin.snap_distance_m == pytest.approx(1.0, abs=0.05)
    assert route.origin.pos_m == pytest.approx(g.graph.nodes[lane]["length_m"] / 2, abs=1.0)
    assert route.length_m == pytest.approx(whole.length_m - route.origin.pos_m, abs=1e-6)
    check_route(g, route)
    with pytest.raises(PositionFarFromLane, match=r"position \(5000, 5000\)"):
        plan_route(g, (5000.0, 5000.0), "D3D4")
    with pytest.raises(PositionFarFromLane):
        plan_route(g, (float("nan"), 0.0), "D3D4")


def test_same_edge_forward_and_loop():
    g = lane_graph("grid")
    lane = g.edge_lanes["A1A2"][0]
    shape = g.shape_of(lane)
    p1 = tuple(shape[0] + 0.25 * (shape[-1] - shape[0]))
    p2 = tuple(shape[0] + 0.75 * (shape[-1] - shape[0]))
    forward = plan_route(g, p1, p2)
    assert forward.edges == ("A1A2",) and forward.turns == ()
    assert forward.length_m == pytest.approx(0.5 * g.graph.nodes[lane]["length_m"], rel=0.02)
    loop = plan_route(g, p2, p1)
    assert loop.edges[0] == loop.edges[-1] == "A1A2" and len(loop.edges) > 3
    check_route(g, loop)


def test_u_turns_forbidden_by_default_and_allowed_on_request():
    g = lane_graph("grid")
    # B1B2.160.00 ends at junction B2, where B2B1 starts back south: a U-turn there is shortest
    with_u = plan_route(g, "B1B2.160.00", "B2B1", allow_u_turns=True)
    assert [t.dir for t in with_u.turns] == ["t"]
    without = plan_route(g, "B1B2.160.00", "B2B1")
    assert "t" not in [t.dir for t in without.turns]
    assert without.length_m > with_u.length_m
    # at a penalty: taken while it pays (the cost carries the penalty), not once it costs more than the detour
    cheap = plan_route(g, "B1B2.160.00", "B2B1", u_turn_penalty=50.0)
    assert [t.dir for t in cheap.turns] == ["t"] and cheap.cost == pytest.approx(with_u.cost + 50.0)
    dear = plan_route(g, "B1B2.160.00", "B2B1", u_turn_penalty=without.cost - with_u.cost + 1.0)
    assert dear.edges == without.edges
    with pytest.raises(RouteError, match="U-turn penalty must be a finite number >= 0"):
        plan_route(g, "B1B2.160.00", "B2B1", u_turn_penalty=-1.0)


def test_a_u_turn_left_out_is_said_with_its_junction_and_radius():
    g = lane_graph("grid")
    without = plan_route(g, "B1B2.160.00", "B2B1")
    note = u_turn_note(g, "B1B2.160.00", "B2B1", without, 5.0)
    assert "avoids a U-turn at junction B2 (B1B2.160.00 -> B2B1, radius" in note
    assert "tighter than the ego's 5 m" in note and f"{without.length_m:.0f} m instead of" in note
    radius = u_turn_radius_m(g, plan_route(g, "B1B2.160.00", "B2B1", allow_u_turns=True).turns[0])
    assert 0.5 < radius < 5.0  # a turnaround between opposite lanes: far tighter than a car turns
    assert u_turn_note(g, "A0A1", "D3D4", plan_route(g, "A0A1", "D3D4")) is None  # no U-turn would help


def test_forbidden_edges_are_avoided():
    g = lane_graph("grid")
    base = plan_route(g, "A0A1", "D3D4")
    blocked = base.edges[3]
    detour = plan_route(g, "A0A1", "D3D4", forbidden_edges=[blocked])
    assert blocked not in detour.edges
    assert detour.length_m >= base.length_m
    with pytest.raises(RouteError, match="forbidden"):
        plan_route(g, "A0A1", "D3D4", forbidden_edges=["D3D4"])


def test_time_and_distance_costs():
    g = lane_graph("drt")
    for origin, destination in od_pairs(g, 40, seed=5):
        try:
            by_distance = plan_route(g, origin, destination, cost="distance")
        except NoRoute:
            continue
        by_time = plan_route(g, origin, destination, cost="time")
        assert by_time.time_s <= by_distance.time_s + 1e-6 + 10.0 / 5  # lane-change penalties aside
        assert by_distance.length_m <= by_time.length_m + 10.0 * len(by_time.lane_changes) + 1e-6


def test_callable_weight_can_hide_arcs():
    g = lane_graph("grid")
    base = plan_route(g, "A0A1", "D3D4")
    no_left = plan_route(g, "A0A1", "D3D4",
                         cost=lambda u, v, d: None if d["dir"] == "l" else d["length_m"])
    assert "left" not in [t.kind for t in no_left.turns]
    assert no_left.cost_kind == "custom" and no_left.length_m > base.length_m
    check_route(g, no_left)


def test_bad_ids():
    g = lane_graph("grid")
    with pytest.raises(UnknownEdge, match="'nope'"):
        plan_route(g, "nope", "D3D4")
    with pytest.raises(UnknownLane, match="'A0A1_7'"):
        plan_route(g, "A0A1", "A0A1_7")
    with pytest.raises(UnknownLane, match="lane 'A0A1_7'"):
        plan_route(g, "A0A1", "lane:A0A1_7")


def test_unreachable_destination():
    g = lane_graph("arterial")
    # J1_W ends at the western dead end: without U-turns nothing is reachable from it
    with pytest.raises(NoRoute, match="from 'J1_W' to 'J2_E'.*without U-turns"):
        plan_route(g, "J1_W", "J2_E")
