"""Only the vehicles a route's vehicle can meet are its obstacles (``obstacles.relevance``), without a
simulation: on the shipped grid, and on A10KW's bridge over the A10 (the SUMO wheel's network, flat,
with no junction between the bridge and the motorway beneath)."""

from __future__ import annotations

import functools
from pathlib import Path

import shapely

from adrrt_sumo.geometry import box
from adrrt_sumo.metrics.safety import footprint_overlaps
from adrrt_sumo.network.reading import read_network
from adrrt_sumo.obstacles.obstacle_set import VehicleState
from adrrt_sumo.obstacles.relevance import MeetingLanes
from adrrt_sumo.obstacles.snapshot import StepSnapshot
from adrrt_sumo.sumo_home import sumo_home
from tests.helpers import lane_graph

A10KW = Path(sumo_home()) / "tools" / "game" / "A10KW" / "osm.net.xml"
VEH185 = ("360414561 256366923#0 256366926#0 256366926#1 256366928#0 256366925 240042192#0 151495020 308396220 "
          "264308374 399250313 264308373").split()  # A10KW's veh185: over the bridge 256366925
BRIDGE, MOTORWAY = "256366925", ("4054057", "240042212")


@functools.lru_cache(maxsize=None)
def a10kw():
    return read_network(A10KW)


def test_a_grid_route_meets_its_own_lanes_its_junctions_and_nothing_far():
    g = lane_graph("grid")
    route = ["A0A1", "A0A1.160.00", "A1B1"]
    near = MeetingLanes.along(g.net, route)
    # every lane the ego may drive on (the route's lanes and the internal lanes between them) is one it
    # meets vehicles on
    own = {lane for e in route for lane in g.edge_lanes[e]}
    vias = {via for u, v, d in g.graph.edges(data=True) if d["kind"] == "connection"
            and (g.graph.nodes[u]["edge"], g.graph.nodes[v]["edge"]) in set(zip(route, route[1:])) for via in d["via"]}
    assert vias and own | vias <= near.lanes
    # every edge into and out of junction A1 (the route passes it), and its internal lanes
    a1 = g.net.getNode("A1")
    for edge in (*a1.getIncoming(), *a1.getOutgoing()):
        assert all(near.keeps_lane(lane.getID()) for lane in edge.getLanes()), edge.getID()
    assert set(a1.getInternal()) <= near.lanes
    # the oncoming lanes of the route's road
    assert near.keeps_lane("A1A0_0") and near.keeps_lane("A1A0_1")
    # a road two blocks away, and the internal lanes of a junction the route does not pass: apart
    assert not near.keeps_lane("C3D3_0") and not near.keeps_lane(g.net.getNode("C3").getInternal()[0])
    # unknown lanes count
    assert near.keeps_lane("") and near.keeps_lane("no_such_lane_0")


def test_the_a10kw_bridge_does_not_meet_the_motorway_beneath():
    net = a10kw()
    near = MeetingLanes.along(net, VEH185)
    assert all(near.keeps_lane(lane.getID()) for lane in net.getEdge(BRIDGE).getLanes())
    beneath = [lane.getID() for e in MOTORWAY for lane in net.getEdge(e).getLanes()]
    assert len(beneath) == 8 and not any(near.keeps_lane(lane) for lane in beneath)
    # they do cross in the plane: the reason a 2D rule yielded to them
    bridge_line = shapely.LineString(net.getLane(f"{BRIDGE}_0").getShape())
    assert any(bridge_line.intersects(shapely.LineString(net.getLane(lane).getShape())) for lane in beneath)


def crossing_cars():
    """The ego on the bridge's lane where it crosses the A10's lane 4054057_1, a car on that lane beneath
    it at the same place (centre, heading); another car on the bridge, and one on no known lane."""
    net = a10kw()
    bridge = shapely.LineString(net.getLane(f"{BRIDGE}_0").getShape())
    below = shapely.LineString(net.getLane("4054057_1").getShape())
    x = bridge.intersection(below)
    x = x if x.geom_type == "Point" else x.geoms[0]
    cars = (VehicleState("mw", x.x, x.y, 0.0, 4.5, 1.8, 25.0, "4054057_1"),
            VehicleState("on_bridge", x.x + 1.0, x.y, 0.0, 4.5, 1.8, 10.0, f"{BRIDGE}_1"),
            VehicleState("off_road", x.x - 1.0, x.y, 0.0, 4.5, 1.8, 0.0, ""))
    return x, cars


def test_the_snapshot_hands_a_driver_only_the_vehicles_it_can_meet():
    _, cars = crossing_cars()
    snap = StepSnapshot(1.0, {c.id: c for c in cars}, {"ego": tuple(c.id for c in cars)}, frozenset({"ego"}))
    assert [v.id for v in snap.obstacles_for("ego", None).vehicles] == ["mw", "on_bridge", "off_road"]
    near = MeetingLanes.along(a10kw(), VEH185)
    assert [v.id for v in snap.obstacles_for("ego", None, meets=near).vehicles] == ["on_bridge", "off_road"]


def test_an_overlap_on_the_bridge_and_beneath_it_is_no_collision():
    """Our own footprint check, fed the driver's obstacles (as ``sim.planning_driver`` does): the car on
    the motorway under the ego is no overlap; the two that can meet it are."""
    x, cars = crossing_cars()
    snap = StepSnapshot(1.0, {c.id: c for c in cars}, {"ego": tuple(c.id for c in cars)}, frozenset({"ego"}))
    ego = box(x.x, x.y, 0.0, 4.5, 1.8)
    assert set(footprint_overlaps(ego, snap.obstacles_for("ego", None).vehicles)) >= {"mw"}
    seen = snap.obstacles_for("ego", None, meets=MeetingLanes.along(a10kw(), VEH185)).vehicles
    assert set(footprint_overlaps(ego, seen)) == {"on_bridge", "off_road"}


def test_a_route_that_crosses_over_a_road_it_drove_before_meets_that_road_only_while_near_it():
    """A10KW's veh39: the A10 (240042212), off at a ramp, then over the A10 on 308396219. The route's
    edges as one set hold the motorway, so its cars beneath the bridge counted (26 overlaps by our check
    on that trip, none seen by SUMO); edge by edge, the motorway counts only near the route's stretch on it."""
    from adrrt_sumo.obstacles.relevance import RouteMeetings

    route = "290296351 240042212 151495018 222448597#0 308396219 256366921#0 38234312 256366927".split()
    meetings = RouteMeetings.along(a10kw(), route)
    on_bridge = meetings.around(route.index("308396219"), route.index("308396219"))
    on_motorway = meetings.around(route.index("240042212"), route.index("240042212"))
    assert not on_bridge.keeps_lane("240042212_0") and on_motorway.keeps_lane("240042212_0")
    assert on_bridge.keeps_lane("308396219_1") and meetings.around(0, len(route) - 1).keeps_lane("240042212_0")
