"""SUMO's junction model for one route, as plain records: for each junction the route passes, the state of
its link (``M`` major, ``m`` minor, ``s`` stop, ``=`` right before left, ...), the approach lanes whose vehicles must yield to it,
and the links it must yield to with where the two paths meet.

Read once per route from sumolib's network (a connection's ``getState``, the junction's request matrix:
``forbids`` is SUMO's ``response``, ``areFoes`` its ``foes``); the right-of-way rules
(``decision.junction_rules``) then see only these records and the step's ``VehicleState`` values.
At a signalised junction the states change with the light: its record holds every link whose path meets
the ego's (``signal_foes``), each with its index in the light's state and SUMO's response between the two
(which holds for the signal's states as well: a ``g`` link yields to the links its response names);
``decision.signal_rules`` makes the static record of the light's state at each step.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace

import shapely

__all__ = ["FoeLink", "JunctionLink", "junction_links", "RULED_STATES"]

# the link states the junction rules handle (others: the geometric rule); "=": right before left, where the
# request matrix has each link yield to the links from its right, and no link has priority (SUMO's drivers
# approach it as a minor link); "w": all-way stop, where every link stops and then the first to have
# stood goes (its matrix has every link yield to every foe)
RULED_STATES = frozenset("Mms=w")


@dataclass(frozen=True)
class FoeLink:
    """A link of the junction whose path meets the ego's. ``approach_lane``: the lane it leaves, of
    ``approach_m`` (its stop line at the lane's end); ``via``: its internal lanes, each with the distance
    (m) from the stop line to the lane's start; its path overlaps the ego's between ``foe_in_m`` and
    ``foe_out_m`` past its line, and the ego's between ``ego_in_m`` and ``ego_out_m`` past the ego's line.
    A pedestrian crossing's link leaves a walking area for the crossing (SUMO's request matrix has them
    as links too)."""

    approach_lane: str
    approach_m: float
    via: tuple[tuple[str, float], ...]
    foe_in_m: float
    foe_out_m: float
    ego_in_m: float
    ego_out_m: float
    tl_link: int = -1  # signalised: its index in the light's state
    ego_yields: bool = False  # signalised: SUMO's response has the ego's link yield to it
    yields: bool = False  # signalised: SUMO's response has it yield to the ego's link
    # a pedestrian crossing (``via`` is its lane): the crossing edge, its centre line's ends (start: where
    # the link from ``approach_lane`` enters it) and the walking area at its far end; pedestrians walk it
    # both ways
    crossing: str = ""
    crossing_start: tuple[float, float] = (0.0, 0.0)
    crossing_end: tuple[float, float] = (0.0, 0.0)
    far_lane: str = ""


@dataclass(frozen=True)
class JunctionLink:
    """The ego's link through junction ``junction``: SUMO's ``state`` of it, the arc lengths (on the
    route's reference) of its stop line (``entry_m``) and of the junction's far side (``exit_m``);
    ``yielding``: the links that must yield to it, from the approach lanes whose every link that meets
    the ego's must; ``foes``: the links it must yield to; ``to_lane``: the lane it leads into. At a
    signalised junction, ``tls`` and ``tl_link`` name the ego's light and its index there, and
    ``signal_foes`` holds every link whose path meets the ego's (``yielding`` and ``foes`` are empty)."""

    junction: str
    state: str
    entry_m: float
    exit_m: float
    yielding: tuple[FoeLink, ...]
    foes: tuple[FoeLink, ...]
    to_lane: str = ""
    tls: str = ""
    tl_link: int = -1
    signal_foes: tuple[FoeLink, ...] = ()

    @property
    def minor(self) -> bool:
        """Whether the ego must yield here (a minor or stop link, right before left, all-way stop: to its
        ``foes``)."""
        return self.state in "ms=w"


def _path_line(net, lanes: Sequence[str]) -> shapely.LineString:
    pts = [xy[:2] for lane in lanes for xy in net.getLane(lane).getShape()]
    return shapely.LineString(pts)


def _overlap(line: shapely.LineString, other: shapely.LineString, half_width_m: float) -> tuple[float, float]:
    """(first, last) arc length of ``line`` within ``half_width_m`` of ``other`` (the whole line when they
    keep apart: a foe by SUMO's matrix is one, whatever its drawn shape says)."""
    hit = line.intersection(other.buffer(half_width_m))
    coords = [c for g in getattr(hit, "geoms", [hit]) for c in getattr(g, "coords", [])]
    if not coords:
        return 0.0, line.length
    s = [line.project(shapely.Point(c)) for c in coords]
    return min(s), max(s)


def _connection(net, from_lane: str, to_lane: str):
    for c in net.getLane(from_lane).getOutgoing():
        if c.getToLane().getID() == to_lane:
            return c
    return None


def _foe_link(net, conn, ego_line: shapely.LineString, half_width_m: float, **signal) -> FoeLink:
    via, lanes, offset = [], [], 0.0
    lane_id = conn.getViaLaneID()
    if not lane_id and conn.getToLane().getEdge().getFunction() == "crossing":
        lane_id = conn.getToLane().getID()  # a walking area's link onto a crossing: the crossing is its path
    while lane_id:  # an internal lane with an internal junction continues into the next one
        via.append((lane_id, offset))
        lanes.append(lane_id)
        lane = net.getLane(lane_id)
        offset += lane.getLength()
        nxt = lane.getOutgoing()
        lane_id = nxt[0].getViaLaneID() if nxt and nxt[0].getViaLaneID() else (
            nxt[0].getToLane().getID() if nxt and nxt[0].getToLane().getEdge().getFunction() == "internal" else "")
    foe_line = _path_line(net, lanes) if lanes else shapely.LineString(
        [conn.getFromLane().getShape()[-1][:2], conn.getToLane().getShape()[0][:2]])
    f_in, f_out = _overlap(foe_line, ego_line, half_width_m)
    e_in, e_out = _overlap(ego_line, foe_line, half_width_m)
    approach = conn.getFromLane()
    first = net.getLane(via[0][0]) if via else None
    if first is not None and first.getEdge().getFunction() == "crossing":
        shape = first.getShape()
        far = first.getOutgoing()
        signal.update(crossing=first.getEdge().getID(), crossing_start=tuple(shape[0][:2]),
                      crossing_end=tuple(shape[-1][:2]), far_lane=far[0].getToLane().getID() if far else "")
    return FoeLink(approach.getID(), approach.getLength(), tuple(via), f_in, f_out, e_in, e_out, **signal)


def junction_links(net, turns, entries_m: Sequence[float], exits_m: Sequence[float],
                   half_width_m: float = 2.0) -> tuple[JunctionLink, ...]:
    """A ``JunctionLink`` for each of the route's ``turns`` (``route.Turn``) at a signalised junction, or
    at an unsignalised one whose link state is one of ``RULED_STATES``, at the reference arc lengths
    ``entries_m`` / ``exits_m``;
    two paths meet where they come within ``half_width_m`` twice (two half cars and a margin).
    ``net`` is sumolib's network read with its internal lanes."""
    out = []
    for turn, entry, exit_ in zip(turns, entries_m, exits_m):
        conn = _connection(net, turn.from_lane, turn.to_lane)
        if conn is None or not (turn.tls and conn.getTLLinkIndex() >= 0 or conn.getState() in RULED_STATES):
            continue
        node = net.getNode(turn.junction)
        me = node.getLinkIndex(conn)
        if me < 0:
            continue
        try:
            link = _link(net, node, conn, me, turn, half_width_m)
        except (KeyError, IndexError):  # a junction without SUMO's request matrix: the geometric rule
            continue
        out.append(replace(link, entry_m=float(entry), exit_m=float(exit_)))
    return tuple(out)


def _link(net, node, conn, me: int, turn, half_width_m: float) -> JunctionLink:
    """The ``JunctionLink`` of ``conn`` (link ``me`` of ``node``), its arc lengths left at 0."""
    ego_line = _path_line(net, turn.via) if turn.via else shapely.LineString(
        [conn.getFromLane().getShape()[-1][:2], conn.getToLane().getShape()[0][:2]])
    if turn.tls:
        return _signal_link(net, node, conn, me, turn, ego_line, half_width_m)
    yields, keeps, foes = [], set(), []
    for edge in node.getIncoming():
        for lane in edge.getLanes():
            for other in lane.getOutgoing():
                k = node.getLinkIndex(other)
                if k < 0 or k == me or not node.areFoes(me, k):
                    continue
                if node.forbids(other, conn):  # the ego's link yields to it
                    foes.append(_foe_link(net, other, ego_line, half_width_m))
                    keeps.add(lane.getID())
                elif node.forbids(conn, other):
                    yields.append(_foe_link(net, other, ego_line, half_width_m))
                else:
                    keeps.add(lane.getID())
    return JunctionLink(turn.junction, conn.getState(), 0.0, 0.0,
                        tuple(f for f in yields if f.approach_lane not in keeps), tuple(foes), turn.to_lane)


def _signal_link(net, node, conn, me: int, turn, ego_line: shapely.LineString, half_width_m: float) -> JunctionLink:
    """The signalised ``JunctionLink`` of ``conn``: every link of ``node`` that is a foe of link ``me`` by
    SUMO's matrix, with its light index and the response either way."""
    foes = []
    for edge in node.getIncoming():
        for lane in edge.getLanes():
            for other in lane.getOutgoing():
                k = node.getLinkIndex(other)
                if k < 0 or k == me or not node.areFoes(me, k) or other.getTLLinkIndex() < 0:
                    continue
                foes.append(_foe_link(net, other, ego_line, half_width_m, tl_link=other.getTLLinkIndex(),
                                      ego_yields=node.forbids(other, conn), yields=node.forbids(conn, other)))
    return JunctionLink(turn.junction, conn.getState(), 0.0, 0.0, (), (), turn.to_lane, conn.getTLSID(),
                        conn.getTLLinkIndex(), tuple(foes))
