"""Right of way as SUMO's junctions define it, over plain values: the ego's ``JunctionLink`` records
(``decision.junction_links``) and the step's ``VehicleState`` values. Each rule is a function of its own:

- ``yields_to_ego``: on a link with priority, a vehicle approaching on a link that must yield to the ego
  is no conflict while it can still stop for its line, comfortably (SUMO's drivers brake at up to their
  4.5 m/s^2 for it), or short of the conflict, harder, once it is seen braking (SUMO's drivers also
  creep in behind a passing car); one speeding up, or that should be braking by now and is not, may
  not have seen the ego (or has decided to go) and stays a conflict, as does one inside the conflict;
- ``ego_clears_first``: nor is one the ego clears the conflict with before it can get there (braking
  for it would only hold the ego in its way);
- ``ego_times``: when the ego, slowing towards its minor link as SUMO's drivers do, reaches and clears
  a stretch past its line;
- ``gap_is_free``: whether a priority foe leaves the ego its clearing time plus a post-encroachment
  margin (or passes well before);
- ``minor_command``: on a minor or stop link, what the ego does at its line: slow to the approach speed
  near it, stop at it (a stop link: first of all), or go;
- ``exit_blocked``: the ego never enters a junction it cannot clear: a vehicle on the lane after it that
  leaves less room than the ego's length and a gap (at the place it can stop at its speed) holds the ego
  at its line, as SUMO's junction blocking rules hold SUMO's drivers.

At a signalised junction ``decision.signal_rules`` makes the step's static record of the light's state.

``decision.junction_row.JunctionRightOfWay`` composes them around a base policy (the geometric rule), which
still decides for every vehicle that is not a junction conflict settled here.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from adrrt_sumo.decision.junction_links import FoeLink, JunctionLink
from adrrt_sumo.decision.right_of_way import EgoOnPath
from adrrt_sumo.obstacles.obstacle_set import VehicleState

__all__ = ["JunctionParams", "yields_to_ego", "ego_clears_first", "foe_distance_m", "pedestrian_distance_m", "ego_times", "gap_is_free",
           "leaves_before", "foe_gaps", "minor_command", "allway_command", "stands_at_foe_line", "exit_blocked", "LineCommand"]


@dataclass(frozen=True)
class JunctionParams:
    """Units: m, s, m/s, m/s^2.

    Foes: a yielding vehicle stops for its line at up to ``foe_comfort_decel_mps2`` (SUMO's default
    decel), at up to ``foe_brake_decel_mps2`` once it brakes harder than ``slowing_mps2``; below
    ``stopped_mps`` it stands. A priority foe is taken to reach the conflict at its speed plus
    ``foe_accel_mps2``, and to pass it slowing on as it slows now (unless it brakes harder than
    ``foe_braking_mps2``: then it may stop). The ego on a minor link slows to ``approach_speed_mps`` by ``visibility_m``
    before its line (SUMO's drivers: 3.1 m/s at 4.6 m), accelerating at ``ego_accel_mps2`` after it,
    and enters only with ``pet_margin_s`` between it and each priority foe in the conflict area; on a
    link with priority it holds on for a yielding foe it clears ``clear_margin_s`` before it arrives; it
    stops at its line unless that needs more than ``ego_stop_decel_mps2``. Links are looked at from
    ``lookahead_m`` before their line. It enters only with room for its length and ``exit_gap_m`` (SUMO's
    minGap) on the lane after the junction."""

    foe_comfort_decel_mps2: float = 4.5
    foe_brake_decel_mps2: float = 7.0
    slowing_mps2: float = 0.5
    stopped_mps: float = 0.3
    foe_accel_mps2: float = 1.0
    approach_speed_mps: float = 3.0
    visibility_m: float = 4.5
    ego_accel_mps2: float = 2.0
    pet_margin_s: float = 1.5
    clear_margin_s: float = 0.0
    ego_stop_decel_mps2: float = 4.0
    lookahead_m: float = 150.0
    time_step_s: float = 0.1
    exit_gap_m: float = 2.5
    foe_braking_mps2: float = 2.0


def yields_to_ego(v: VehicleState, link: JunctionLink, p: JunctionParams = JunctionParams()) -> bool:
    """Whether ``v`` is on a link that must yield to ``link`` (approaching it, or inside the junction
    short of the conflict) and will: it stands, or can still stop short of its line (once braking, or
    inside the junction: short of the conflict) at the deceleration the module docstring says. A
    pedestrian yields only while it is short of its crossing: on it, it walks on (SUMO's do)."""
    for f in link.yielding:
        to_conflict = foe_distance_m(v, f)
        if to_conflict is None:
            continue
        if v.pedestrian and v.lane_id not in (f.approach_lane, f.far_lane):
            return False
        if v.accel_mps2 >= p.slowing_mps2:
            return False  # pulling out or speeding up: not yielding
        if v.speed_mps < p.stopped_mps:
            return True
        braking = v.accel_mps2 <= -p.slowing_mps2
        # braking, it is taken to stop short of the conflict; not yet, short of its line
        room = to_conflict - f.foe_in_m if v.lane_id == f.approach_lane and not braking else to_conflict
        need = v.speed_mps ** 2 / (2.0 * max(room, 0.1))
        return room > 0.0 and need <= (p.foe_brake_decel_mps2 if braking else p.foe_comfort_decel_mps2)
    return False


def ego_clears_first(to_line_m: float, ego: EgoOnPath, v: VehicleState, link: JunctionLink,
                     p: JunctionParams = JunctionParams()) -> bool:
    """Whether the ego, ``to_line_m`` before ``link``'s line (negative: past it) at its speed, leaves the
    conflict with ``v`` (on a link that must yield to it) ``clear_margin_s`` before ``v`` gets there at
    its speed and acceleration (the conflict is already widened by two half cars): braking for it then would only hold
    the ego in its way."""
    for f in link.yielding:
        d = foe_distance_m(v, f)
        if d is None:
            continue
        ego_out_s = (to_line_m + f.ego_out_m + ego.length_m) / max(ego.speed_mps, 1.0)
        accel = max(v.accel_mps2, 0.0)
        arrives_s = foe_arrival_s(d, v.speed_mps, accel) if accel > 1e-3 else d / max(v.speed_mps, 1e-3)
        return d > 0.0 and arrives_s >= ego_out_s + p.clear_margin_s
    return False


def foe_distance_m(v: VehicleState, foe: FoeLink) -> float | None:
    """How far ``v``'s front is from where ``foe``'s path enters the conflict (negative: inside it); None
    when ``v`` is not on that link or its rear has left the conflict. A pedestrian on a crossing: as
    ``pedestrian_distance_m`` says."""
    if foe.crossing and v.pedestrian:
        return pedestrian_distance_m(v, foe)
    if v.lane_id == foe.approach_lane:
        return foe.approach_m - v.lane_pos_m + foe.foe_in_m
    for lane, offset in foe.via:
        if v.lane_id == lane:
            along = offset + v.lane_pos_m
            return None if along - v.length_m > foe.foe_out_m else foe.foe_in_m - along
    return None


def pedestrian_distance_m(v: VehicleState, foe: FoeLink) -> float | None:
    """How far pedestrian ``v`` is from the conflict on ``foe``'s crossing, walking it either way: from a
    walking area at either end whose next edge is the crossing (straight to the crossing's end, then
    along it), or on the crossing towards the conflict (its heading along the crossing's says which way;
    negative inside); None otherwise, and once it has left the conflict.

    >>> f = FoeLink(":C_w2_0", 3.5, ((":C_c0_0", 0.0),), 0.0, 3.6, 12.0, 14.0, crossing=":C_c0",
    ...             crossing_start=(0.0, 0.0), crossing_end=(0.0, 6.4), far_lane=":C_w1_0")
    >>> walker = lambda y, h, lane=":C_c0_0", nxt="": VehicleState("person:p", 0.0, y, h, 0.2, 0.5, 1.3,
    ...                                                           lane, y, kind="pedestrian", next_edge=nxt)
    >>> pedestrian_distance_m(walker(5.0, -math.pi / 2), f), pedestrian_distance_m(walker(5.0, math.pi / 2), f)
    (1.4, None)
    >>> round(pedestrian_distance_m(walker(8.0, -math.pi / 2, ":C_w1_0", ":C_c0"), f), 6)
    4.4
    >>> pedestrian_distance_m(walker(8.0, -math.pi / 2, ":C_w1_0", "C_E"), f) is None  # not using it
    True
    """
    if v.lane_id in (foe.approach_lane, foe.far_lane):
        if v.next_edge != foe.crossing:
            return None
        if v.lane_id == foe.approach_lane:
            return math.dist((v.x_m, v.y_m), foe.crossing_start) + foe.foe_in_m
        return math.dist((v.x_m, v.y_m), foe.crossing_end) + math.dist(foe.crossing_start, foe.crossing_end) - foe.foe_out_m
    for lane, offset in foe.via:
        if v.lane_id != lane:
            continue
        along = offset + v.lane_pos_m
        (sx, sy), (ex, ey) = foe.crossing_start, foe.crossing_end
        forward = (ex - sx) * math.cos(v.heading_rad) + (ey - sy) * math.sin(v.heading_rad) >= 0.0
        if forward:
            return None if along - v.length_m > foe.foe_out_m else foe.foe_in_m - along
        return None if along + v.length_m < foe.foe_in_m else along - foe.foe_out_m
    return None


def ego_times(to_line_m: float, speed_mps: float, v_max_mps: float, distances_m: Sequence[float],
              p: JunctionParams = JunctionParams(), horizon_s: float = 30.0) -> list[float]:
    """When the ego's front, ``to_line_m`` before its line at ``speed_mps``, covers each of
    ``distances_m`` (from its front now), slowing to ``approach_speed_mps`` by ``visibility_m`` before
    the line and accelerating after it (inf: not within ``horizon_s``)."""
    dt, b = p.time_step_s, p.ego_stop_decel_mps2 / 2.0
    slow_until = to_line_m - p.visibility_m
    n = int(horizon_s / dt)
    x, v, xs = 0.0, speed_mps, np.empty(n + 1)
    xs[0] = 0.0
    for i in range(1, n + 1):
        cap = math.sqrt(p.approach_speed_mps ** 2 + 2 * b * (slow_until - x)) if x < slow_until else math.inf
        v_next = min(v + p.ego_accel_mps2 * dt, v_max_mps, max(cap, p.approach_speed_mps))
        x += 0.5 * (v + v_next) * dt
        v = v_next
        xs[i] = x
    return [float(np.argmax(xs >= d) * dt) if xs[-1] >= d else math.inf for d in distances_m]


def foe_arrival_s(distance_m: float, speed_mps: float, accel_mps2: float) -> float:
    """Earliest time a foe ``distance_m`` away at ``speed_mps`` gets there, accelerating at ``accel_mps2``."""
    if distance_m <= 0.0:
        return 0.0
    v = max(speed_mps, 0.0)
    return (-v + math.sqrt(v * v + 2 * accel_mps2 * distance_m)) / accel_mps2


def gap_is_free(foe_m: float, foe: VehicleState, conflict_m: float, ego_in_s: float, ego_out_s: float,
                p: JunctionParams = JunctionParams()) -> bool:
    """Whether a priority foe ``foe_m`` from its conflict entry (``conflict_m`` long on its path) leaves
    the ego, in the conflict from ``ego_in_s`` to ``ego_out_s``, ``pet_margin_s`` either way: it arrives
    after the ego has left, or has left before the ego arrives (``leaves_before``)."""
    if foe_arrival_s(foe_m, foe.speed_mps, p.foe_accel_mps2) >= ego_out_s + p.pet_margin_s:
        return True
    return leaves_before(foe_m, foe, conflict_m, ego_in_s, p)


def leaves_before(foe_m: float, foe: VehicleState, conflict_m: float, ego_in_s: float,
                  p: JunctionParams = JunctionParams()) -> bool:
    """Whether a priority foe (as in ``gap_is_free``), at its speed and slowing on as it slows now, has
    left the conflict ``pet_margin_s`` before the ego arrives at ``ego_in_s``; braking harder than
    ``foe_braking_mps2``, or slower than ``approach_speed_mps``, it may stop in the way. (Taking any
    slowing as "it may stop" held the ego for the dawdling of SUMO's Krauss drivers: their speed
    flickers by +-0.1 m/s a step, -1 m/s^2, at their desired speed.)"""
    if foe.speed_mps < p.approach_speed_mps or foe.accel_mps2 <= -p.foe_braking_mps2:
        return False
    return _pass_s(foe_m + conflict_m + foe.length_m, foe.speed_mps, min(foe.accel_mps2, 0.0)) + p.pet_margin_s <= ego_in_s


def foe_gaps(foes: Sequence[FoeLink], vehicles: Sequence[VehicleState], to_line_m: float, ego: EgoOnPath,
             v_max_mps: float, p: JunctionParams = JunctionParams()) -> tuple[frozenset[str], frozenset[str]]:
    """Of the ``vehicles`` on ``foes``, with the ego ``to_line_m`` before its line driving as ``ego_times``
    says with ``p``: those that leave it no gap (``gap_is_free``), and those that leave the conflict
    before it gets there (``leaves_before``: no conflict for the base rule either, while the ego is short
    of that conflict)."""
    waits, gone = set(), set()
    for foe in foes:
        runs = [(veh, d) for veh in vehicles if (d := foe_distance_m(veh, foe)) is not None]
        if not runs:
            continue
        t_in, t_out = ego_times(to_line_m, ego.speed_mps, v_max_mps,
                                (to_line_m + foe.ego_in_m, to_line_m + foe.ego_out_m + ego.length_m), p)
        conflict = foe.foe_out_m - foe.foe_in_m
        waits.update(veh.id for veh, d in runs if not gap_is_free(d, veh, conflict, t_in, t_out, p))
        if to_line_m + foe.ego_in_m > 0.0:
            gone.update(veh.id for veh, d in runs if leaves_before(d, veh, conflict, t_in, p))
    return frozenset(waits), frozenset(gone - waits)


def _pass_s(distance_m: float, speed_mps: float, accel_mps2: float) -> float:
    """When a vehicle at ``speed_mps`` slowing at ``accel_mps2`` (<= 0) has covered ``distance_m`` (inf: it
    stops short)."""
    if distance_m <= 0.0:
        return 0.0
    if accel_mps2 > -1e-6:
        return distance_m / speed_mps
    disc = speed_mps * speed_mps + 2.0 * accel_mps2 * distance_m
    return math.inf if disc < 0.0 else (speed_mps - math.sqrt(disc)) / -accel_mps2


@dataclass(frozen=True)
class LineCommand:
    """Be at most ``speed_mps`` (0: stop) ``gap_m`` ahead of the ego's front."""

    gap_m: float
    speed_mps: float


def minor_command(link: JunctionLink, to_line_m: float, ego: EgoOnPath, v_max_mps: float,
                  vehicles: Sequence[VehicleState], stopped: bool,
                  p: JunctionParams = JunctionParams()) -> tuple[LineCommand | None, frozenset[str]]:
    """What the ego does at a minor or stop ``link`` ``to_line_m`` ahead of its front (``stopped``: it
    has stood at this line), and the priority foes it waits for. Past its line, or too close to stop
    comfortably, it goes (None)."""
    v = ego.speed_mps
    if to_line_m < -0.5 or (v * v / (2.0 * max(to_line_m, 0.1)) > p.ego_stop_decel_mps2 and v > p.approach_speed_mps):
        return None, frozenset()
    at_line = LineCommand(max(to_line_m, 0.0), 0.0)
    if link.state in "sw" and not stopped:
        return at_line, frozenset()
    waits, _ = foe_gaps(link.foes, vehicles, to_line_m, ego, v_max_mps, p)
    if waits:
        return at_line, waits
    if to_line_m > p.visibility_m:
        return LineCommand(to_line_m - p.visibility_m, p.approach_speed_mps), frozenset()
    return None, frozenset()


def allway_command(link: JunctionLink, to_line_m: float, vehicles: Sequence[VehicleState],
                   stood_first: frozenset[str], p: JunctionParams = JunctionParams()) -> tuple[LineCommand | None,
                                                                                         frozenset[str]]:
    """At an all-way stop ``link``, once the ego has stood at its line ``to_line_m`` ahead: it waits for
    every foe inside the junction short of leaving the conflict, for those of ``stood_first`` (standing
    at their line since before the ego stood there: first come, first served, as SUMO's drivers take
    turns) and for one that can no longer stop for its line at ``foe_comfort_decel_mps2``; else it goes.

    >>> from adrrt_sumo.decision.junction_links import FoeLink
    >>> west = FoeLink("W_C_0", 192.8, ((":C_10_0", 0.0),), 5.0, 9.0, 6.0, 10.0)
    >>> link = JunctionLink("C", "w", 192.8, 207.2, (), (west,))
    >>> at = lambda vid, pos, v, lane="W_C_0": VehicleState(vid, 0.0, 0.0, 0.0, 4.5, 1.8, v, lane, pos)
    >>> allway_command(link, 1.0, [at("first", 191.8, 0.0)], frozenset({"first"}))[1]
    frozenset({'first'})
    >>> allway_command(link, 1.0, [at("later", 191.8, 0.0), at("slowing", 160.0, 8.0)], frozenset())
    (None, frozenset())
    >>> sorted(allway_command(link, 1.0, [at("late", 185.0, 12.0), at("inside", 3.0, 4.0, ":C_10_0")], frozenset())[1])
    ['inside', 'late']
    """
    waits = set()
    for f in link.foes:
        for v in vehicles:
            d = foe_distance_m(v, f)
            if d is None:
                continue
            to_line = d - f.foe_in_m
            if v.lane_id != f.approach_lane or v.id in stood_first:
                waits.add(v.id)
            elif v.speed_mps > p.stopped_mps and v.speed_mps ** 2 / (2.0 * max(to_line, 0.1)) > p.foe_comfort_decel_mps2:
                waits.add(v.id)
    if not waits:
        return None, frozenset()
    return LineCommand(max(to_line_m, 0.0), 0.0), frozenset(waits)


def stands_at_foe_line(v: VehicleState, link: JunctionLink, near_m: float = 5.0,
                       p: JunctionParams = JunctionParams()) -> bool:
    """Whether ``v`` stands within ``near_m`` of its line on the approach of one of ``link``'s foes."""
    return v.speed_mps < p.stopped_mps and any(
        v.lane_id == f.approach_lane and f.approach_m - v.lane_pos_m <= near_m for f in link.foes)


def exit_blocked(link: JunctionLink, vehicles: Sequence[VehicleState], ego_length_m: float,
                 p: JunctionParams = JunctionParams()) -> str | None:
    """The vehicle on ``link``'s lane after the junction that leaves the ego no room there (its rear,
    where it can stop at its speed at ``foe_comfort_decel_mps2``, within the ego's length plus
    ``exit_gap_m`` of the lane's start), or None."""
    for v in vehicles:
        if v.lane_id != link.to_lane:
            continue
        room = v.lane_pos_m - v.length_m + v.speed_mps ** 2 / (2.0 * p.foe_comfort_decel_mps2)
        if room < ego_length_m + p.exit_gap_m:
            return v.id
    return None
