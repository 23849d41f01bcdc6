"""A* returns optimal routes: same cost as Dijkstra, and as SUMO's own router (sumolib)."""

from __future__ import annotations

import math

import networkx as nx
import pytest
import sumolib

from adrrt_sumo.errors import NoRoute
from adrrt_sumo.route.route import plan_route
from helpers import ROUTING_NETS, lane_graph, od_pairs

N_PAIRS = 200


def dijkstra_cost(g, origin: str, destination: str, attr: str, allow_u_turns: bool) -> float:
    """Reference optimum by networkx's multi-source Dijkstra over the same lane graph."""
    G = g.graph

    def weight(u, v, d):
        if not allow_u_turns and d["dir"] == "t":
            return None
        return d[attr]

    dist = nx.single_source_dijkstra_path_length(G, origin, weight=weight)
    return dist.get(destination, math.inf)


@pytest.mark.parametrize("name", ROUTING_NETS)
@pytest.mark.parametrize("cost,attr", [("distance", "length_m"), ("time", "time_s")])
def test_astar_cost_equals_dijkstra(name, cost, attr):
    g = lane_graph(name)
    reachable = 0
    for origin, destination in od_pairs(g, 10 * N_PAIRS, seed=7):
        if reachable == N_PAIRS:
            break
        expected = dijkstra_cost(g, origin, destination, attr, allow_u_turns=False)
        if math.isinf(expected):
            with pytest.raises(NoRoute):
                plan_route(g, origin, destination, cost=cost)
            continue
        route = plan_route(g, origin, destination, cost=cost)
        reachable += 1
        assert route.cost == pytest.approx(expected, rel=1e-12, abs=1e-9), (origin, destination)
        # the reported objective is the sum of the arcs actually taken
        arcs = sum(g.graph.edges[u, v][attr] for u, v in zip(route.lanes, route.lanes[1:]))
        assert route.cost == pytest.approx(arcs, rel=1e-12, abs=1e-9)
    assert reachable == N_PAIRS, f"only {reachable} reachable pairs on {name}"


@pytest.mark.parametrize("name", ROUTING_NETS)
def test_route_length_equals_sumolib_shortest_path(name):
    """Lane-change penalty 0 and U-turns allowed: our length equals sumolib's cost with internal lanes."""
    g = lane_graph(name, penalty=0.0)
    # sumolib's routing cache (on by default) resumes an earlier search from the same origin and can
    # then return a longer route than the optimum (seen on spider: 1133.16 m where 1126.93 m exists),
    # so SUMO's router runs uncached here.
    net = sumolib.net.readNet(str(g.net_path), withInternal=True, maxcache=0)
    compared = 0
    nodes = g.graph.nodes
    for origin, destination in od_pairs(g, 10 * N_PAIRS, seed=11):
        if compared == N_PAIRS:
            break
        path, cost = net.getShortestPath(net.getEdge(nodes[origin]["edge"]), net.getEdge(nodes[destination]["edge"]),
                                         vClass="passenger", withInternal=True)
        if path is None:
            with pytest.raises(NoRoute):
                plan_route(g, origin, destination, allow_u_turns=True)
            continue
        route = plan_route(g, origin, destination, allow_u_turns=True)
        assert route.length_m == pytest.approx(cost, rel=1e-6), (origin, destination)
        normal = [e.getID() for e in path if e.getFunction() == ""]
        if route.edges != tuple(normal):  # equal-cost alternatives are fine, a cheaper one is not
            assert route.length_m <= cost * (1 + 1e-6)
        compared += 1
    assert compared == N_PAIRS
