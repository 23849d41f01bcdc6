"""The lane graph holds exactly the lanes and connections a vehicle class may use."""

from __future__ import annotations


import pytest

from adrrt_sumo.errors import VehicleClassError
from adrrt_sumo.network.lane_graph import build_lane_graph
from adrrt_sumo.network.reading import read_network
from adrrt_sumo.sumo_home import run_sumo_tool
from helpers import ROUTING_NETS, lane_graph


@pytest.fixture(scope="module")
def tiny_net(tmp_path_factory):
    """A hand-built T: west -> centre (2 lanes, 100 m), centre -> north and centre -> east (1 lane),
    sidewalks and crossings guessed, plus a rail line; built by netconvert from plain XML."""
    d = tmp_path_factory.mktemp("tiny")
    (d / "n.nod.xml").write_text(
        '<nodes><node id="w" x="0" y="0"/><node id="c" x="100" y="0" type="priority"/>'
        '<node id="n" x="100" y="100"/><node id="e" x="200" y="0"/>'
        '<node id="r1" x="0" y="50"/><node id="r2" x="200" y="50"/></nodes>')
    (d / "n.edg.xml").write_text(
        '<edges><edge id="wc" from="w" to="c" numLanes="2" speed="10" allow="passenger truck bus"/>'
        '<edge id="cn" from="c" to="n" numLanes="1" speed="10" allow="passenger truck bus"/>'
        '<edge id="ce" from="c" to="e" numLanes="1" speed="20" allow="passenger truck bus"/>'
        '<edge id="rail" from="r1" to="r2" numLanes="1" speed="30" allow="rail"/></edges>')
    out = d / "tiny.net.xml"
    run_sumo_tool("netconvert", "-n", str(d / "n.nod.xml"), "-e", str(d / "n.edg.xml"),
                  "--sidewalks.guess", "true", "--crossings.guess", "true", "--no-turnarounds", "true",
                  "-o", str(out))
    return out


def test_tiny_network_known_graph(tiny_net):
    g = build_lane_graph(read_network(tiny_net), lane_change_penalty_m=7.0)
    net = g.net
    car_lanes = {lane.getID() for e in net.getEdges(withInternal=False) for lane in e.getLanes()
                 if lane.allows("passenger")}
    assert set(g.graph.nodes) == car_lanes
    assert {g.graph.nodes[n]["edge"] for n in g.graph.nodes} == {"wc", "cn", "ce"}
    # lane change arcs between the two car lanes of wc, both ways, with the penalty
    car_wc = sorted(g.edge_lanes["wc"])
    assert len(car_wc) == 2
    a, b = car_wc
    assert g.graph.edges[a, b]["kind"] == "lane_change" and g.graph.edges[a, b]["length_m"] == 7.0
    assert g.graph.edges[b, a]["kind"] == "lane_change"
    conns = [(u, v, d) for u, v, d in g.graph.edges(data=True) if d["kind"] == "connection"]
    dirs = {(g.graph.nodes[v]["edge"], d["dir"]) for u, v, d in conns}
    assert dirs == {("cn", "l"), ("ce", "s")}
    for u, v, d in conns:
        assert d["junction"] == "c"
        assert d["via"] and all(lane.startswith(":c_") for lane in d["via"])
        via_len = sum(net.getLane(x).getLength() for x in d["via"])
        assert d["via_length_m"] == pytest.approx(via_len)
        assert d["length_m"] == pytest.approx(via_len + net.getEdge(g.graph.nodes[v]["edge"]).getLength())
        to_speed = g.graph.nodes[v]["speed_mps"]
        assert d["time_s"] > net.getEdge(g.graph.nodes[v]["edge"]).getLength() / to_speed


def test_rail_only_class(tiny_net):
    g = build_lane_graph(read_network(tiny_net), vclass="rail")
    assert {g.graph.nodes[n]["edge"] for n in g.graph.nodes} == {"rail"}


def test_class_no_lane_allows(tiny_net):
    with pytest.raises(VehicleClassError, match="no lane .* allows vehicle class 'ship'"):
        build_lane_graph(read_network(tiny_net), vclass="ship")
    with pytest.raises(VehicleClassError, match="unknown vehicle class 'hovercraft'"):
        build_lane_graph(read_network(tiny_net), vclass="hovercraft")


@pytest.mark.parametrize("name", ROUTING_NETS)
def test_no_walking_areas_crossings_or_forbidden_lanes(name):
    g = lane_graph(name)
    net = g.net
    for lane_id, data in g.graph.nodes(data=True):
        lane = net.getLane(lane_id)
        assert lane.getEdge().getFunction() == "", lane_id
        assert lane.allows("passenger"), lane_id
    for u, v, data in g.graph.edges(data=True):
        for via in data["via"]:
            assert net.getLane(via).allows("passenger"), via
        if data["kind"] == "lane_change":
            assert g.graph.nodes[u]["edge"] == g.graph.nodes[v]["edge"]
            assert abs(g.graph.nodes[u]["index"] - g.graph.nodes[v]["index"]) == 1
        else:
            assert data["dir"] in {"s", "l", "r", "t", "L", "R"}


def test_drt_has_pedestrian_parts_that_are_left_out():
    g = lane_graph("drt")
    net = g.net
    special = [e for e in net.getEdges(withInternal=True) if e.getFunction() in ("walkingarea", "crossing")]
    footways = [e for e in net.getEdges(withInternal=False) if not e.allows("passenger")]
    assert special and footways  # the filter has something to filter
    assert not any(e.getLanes()[0].getID() in g.graph for e in special + footways)
