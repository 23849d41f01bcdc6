"""Which other vehicles a vehicle on a route can meet: only those count as obstacles.

SUMO's vehicles meet only where the network joins their lanes: on the same edge (a lane or its
neighbours) and at a junction (its internal lanes and every edge that enters or leaves it). Two lanes that
cross in the plane with no junction between them (a bridge over a motorway, a tunnel beneath a street)
never conflict, whether or not the network has z. ``MeetingLanes`` is that rule for one route: a vehicle
counts when its lane is one of

- the lanes of the route's edges and of the edges beside them (the opposite direction between the same
  two junctions, a lane's ``neigh`` lane),
- the lanes of every edge that enters or leaves a junction the route passes (its first edge's start and
  every edge's end), and those junctions' internal lanes,

or when its lane is unknown (empty, off the road, not in the network): then it counts, to be safe.
``RouteMeetings`` keeps that rule edge by edge, so that a vehicle counts only while the route's edge (or
junction) it can be met on lies near the ego along the route: a route that leaves a motorway and then
crosses it on a bridge would otherwise meet the motorway's cars beneath the bridge (A10KW's
222448597#0 -> 308396219 over 240042212, which the same route drove before: fleet cars stopped on the
bridge for them and our check counted overlaps with them). Built once per route; ``keeps`` is what
``StepSnapshot.obstacles_for`` filters with, so planning, right of way, the replan trigger, leaders and
our own collision check all see the same vehicles.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
import weakref
from dataclasses import dataclass, field

import sumolib

from adrrt_sumo.obstacles.obstacle_set import VehicleState

__all__ = ["MeetingLanes", "RouteMeetings"]


@dataclass(frozen=True)
class MeetingLanes:
    """``lanes``: the lane ids (internal ones included) on which a vehicle can meet the route's vehicle;
    ``known``: every lane id of the network (shared by all routes on it). A vehicle on a known lane that
    is not in ``lanes`` cannot meet it; one on an unknown lane counts."""

    lanes: frozenset[str]
    known: frozenset[str]

    @classmethod
    def along(cls, net: sumolib.net.Net, route_edges: Sequence[str]) -> MeetingLanes:
        """The rule (module docstring) for ``route_edges`` on ``net`` (read with its internal lanes, as
        ``network.reading.read_network`` does).

        Examples
        --------
        >>> from adrrt_sumo.network.reading import read_network
        >>> net = read_network("grid")
        >>> near = MeetingLanes.along(net, ["A0A1", "A0A1.160.00", "A1B1"])
        >>> near.keeps_lane("A0A1_0"), near.keeps_lane("B1A1.160.00_0")  # on the route; into its junction A1
        (True, True)
        >>> near.keeps_lane("C3D3_0"), near.keeps_lane(""), near.keeps_lane("not_a_lane")
        (False, True, True)
        """
        return RouteMeetings.along(net, route_edges).around(0, len(route_edges) - 1)

    def keeps_lane(self, lane_id: str) -> bool:
        """Whether a vehicle on ``lane_id`` can meet the route's vehicle (an unknown lane: yes)."""
        return lane_id in self.lanes or lane_id not in self.known

    def keeps(self, vehicle: VehicleState) -> bool:
        """Whether ``vehicle`` can meet the route's vehicle."""
        return self.keeps_lane(vehicle.lane_id)

    def filter(self, vehicles: Iterable[VehicleState]) -> tuple[VehicleState, ...]:
        """The vehicles of ``vehicles`` it keeps, in their order."""
        return tuple(v for v in vehicles if self.keeps_lane(v.lane_id))


@dataclass
class RouteMeetings:
    """``MeetingLanes`` of a route edge by edge: ``steps[i]`` holds the lanes where a vehicle can meet the
    route's vehicle on its edge i (that edge's road lanes and the junctions at its two ends)."""

    steps: tuple[frozenset[str], ...]
    known: frozenset[str]
    _cache: dict = field(default_factory=dict, repr=False, compare=False)  # (first, last) -> MeetingLanes

    @classmethod
    def along(cls, net: sumolib.net.Net, route_edges: Sequence[str]) -> RouteMeetings:
        """The rule (module docstring) for each edge of ``route_edges`` on ``net``.

        >>> from adrrt_sumo.network.reading import read_network
        >>> edges = ["A0A1", "A0A1.160.00", "A1B1", "A1B1.160.00"]
        >>> route = RouteMeetings.along(read_network("grid"), edges)
        >>> route.around(0, 1).keeps_lane("A1B1_0"), route.around(2, 3).keeps_lane("A0A1_0")
        (True, False)
        """
        known = _net_lanes(net)
        steps = []
        for e in route_edges:
            edge = net.getEdge(e)
            lanes = _road_lanes(edge)
            for node in (edge.getFromNode(), edge.getToNode()):
                lanes |= _junction_lanes(net, node)
            steps.append(frozenset(lanes))
        return cls(tuple(steps), known)

    def around(self, first: int, last: int) -> MeetingLanes:
        """The lanes of edges ``first`` to ``last`` (clamped to the route) as one ``MeetingLanes``."""
        first, last = max(first, 0), min(last, len(self.steps) - 1)
        key = (first, last)
        if key not in self._cache:
            self._cache[key] = MeetingLanes(frozenset().union(*self.steps[first:last + 1]), self.known)
        return self._cache[key]


_NET_LANES: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()  # net -> every lane id of it


def _net_lanes(net: sumolib.net.Net) -> frozenset[str]:
    """Every lane id of ``net``, internal ones included (computed once per network)."""
    if net not in _NET_LANES:
        _NET_LANES[net] = frozenset(lane.getID() for edge in net.getEdges(withInternal=True)
                                    for lane in edge.getLanes())
    return _NET_LANES[net]


def _road_lanes(edge) -> set[str]:
    """The lanes of ``edge``, of the opposite edge between its two junctions, and its lanes' ``neigh``
    (opposite-direction) lanes."""
    lanes = {lane.getID() for lane in edge.getLanes()}
    for other in edge.getToNode().getOutgoing():
        if other.getToNode() is edge.getFromNode():
            lanes.update(lane.getID() for lane in other.getLanes())
    for lane in edge.getLanes():
        neigh = lane.getNeigh()
        if neigh is not None:
            lanes.add(neigh.getID())
    return lanes


def _junction_lanes(net: sumolib.net.Net, node) -> set[str]:
    """The lanes of every edge into or out of ``node`` (internal edges included) and its internal lanes:
    those of its ``intLanes`` and every via chain of its connections (lanes after an internal junction are
    not in ``intLanes``)."""
    lanes = set(node.getInternal())
    for edge in (*node.getIncoming(), *node.getOutgoing()):
        lanes.update(lane.getID() for lane in edge.getLanes())
    for edge in node.getIncoming():
        for lane in edge.getLanes():
            for conn in lane.getOutgoing():
                via = conn.getViaLaneID()
                while via and via not in lanes:
                    lanes.add(via)
                    outgoing = net.getLane(via).getOutgoing()
                    via = outgoing[0].getViaLaneID() if outgoing else ""
    return lanes
