"""``JunctionRightOfWay``: SUMO's right of way at the route's junctions around a base policy (the geometric
rule), which still decides for every vehicle that is not a junction conflict settled here.

Each step, the links near the ego are taken as the lights have them (``signal_rules.live_link``); the
vehicles that yield to the ego, that it clears first, or (priority foes) that leave the conflict before
it gets there are no conflict (``junction_rules``); and at the
first line ahead the ego may be held: at a minor or stop link by ``minor_command``, at a signalised one
by ``signal_command`` (runners, and the oncoming traffic of a permissive turn), and at any link whose
exit is blocked by ``exit_blocked``.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace

from adrrt_sumo.decision.junction_links import JunctionLink
from adrrt_sumo.decision.junction_rules import (JunctionParams, LineCommand, allway_command, ego_clears_first,
                                                exit_blocked, foe_gaps, minor_command, stands_at_foe_line,
                                                yields_to_ego)
from adrrt_sumo.decision.right_of_way import EgoOnPath, RightOfWay, Yield
from adrrt_sumo.decision.signal_rules import driving, live_link, runners, signal_command
from adrrt_sumo.obstacles.obstacle_set import VehicleState

__all__ = ["JunctionRightOfWay"]


@dataclass
class JunctionRightOfWay:
    """``base`` (the geometric rule) among the vehicles that are no junction conflict, with the ego's line
    at the first link ahead; ``links``: the route's ``JunctionLink`` records; ``v_max_mps``: the ego's
    top speed; ``step_s``: the time between two decisions. Remembers at which stop lines the ego has
    stood, and at an all-way stop since when it and each foe at its line have stood there (the first to
    stand goes first; one that still stands ``allway_patience_s`` after the ego stood is taken to have let
    it go, as SUMO's cars do when they see it waiting longer)."""

    base: RightOfWay
    links: tuple[JunctionLink, ...]
    v_max_mps: float = 13.89
    params: JunctionParams = JunctionParams()
    step_s: float = 0.1
    allway_patience_s: float = 2.0
    _stood: set[str] = field(default_factory=set)
    _tick: int = 0
    _ego_stood: dict[str, int] = field(default_factory=dict)  # all-way stop junction -> the tick the ego stood from
    _foe_stood: dict[tuple[str, str], int] = field(default_factory=dict)  # (junction, foe id) -> the same

    def decide(self, ego: EgoOnPath, vehicles: Sequence[VehicleState], leader_ids: set[str],
               signals: Mapping[str, str] | None = None) -> Yield:
        self._tick += 1
        if ego.s_route_m is None:
            return self.base.decide(ego, vehicles, leader_ids, signals)
        front = ego.s_route_m + ego.length_m / 2
        rear = ego.s_route_m - ego.length_m / 2
        near = [k for k in self.links if k.entry_m - front <= self.params.lookahead_m and rear <= k.exit_m]
        pairs = [(k, live_link(k, (signals or {}).get(k.tls, "")) if k.tls else None) for k in near]
        pairs = [(k if live is None else live.link, live) for k, live in pairs if live is not None or not k.tls]
        near = [k for k, _ in pairs]
        if not near:
            return self.base.decide(ego, vehicles, leader_ids, signals)
        for k in near:
            if k.state == "w":
                self._note_standing(k, vehicles)
        # at an all-way stop every foe stops at its line: one that still can is no conflict, as on a minor link
        stops = [replace(k, yielding=k.yielding + k.foes) if k.state == "w" else k for k in near]
        exempt = {v.id for v in vehicles for k in stops if yields_to_ego(v, k, self.params) or
                  ego_clears_first(k.entry_m - front, ego, v, k, self.params)}
        exempt |= {vid for k, live in pairs for vid in self._gone(k, live, k.entry_m - front, ego, vehicles)}
        y = self.base.decide(ego, [v for v in vehicles if v.id not in exempt], leader_ids, signals)
        ahead, live = next(((k, live) for k, live in pairs if front <= k.entry_m + 0.5), (None, None))
        if ahead is None:
            return y
        to_line = ahead.entry_m - front
        if ego.speed_mps < 0.1 and to_line < 3.0:
            self._stood.add(ahead.junction)
            self._ego_stood.setdefault(ahead.junction, self._tick)
        command, waits = self._line(ahead, live, to_line, ego, vehicles)
        blocker = exit_blocked(ahead, vehicles, ego.length_m, self.params)
        v = ego.speed_mps
        if blocker is not None and to_line > -0.5 and v * v / (2.0 * max(to_line, 0.1)) <= self.params.ego_stop_decel_mps2:
            command, waits = LineCommand(max(to_line, 0.0), 0.0), waits | {blocker}
        if command is None:
            return y
        return replace(y, to=y.to | waits, line_m=command.gap_m, line_speed_mps=command.speed_mps)

    def _gone(self, link: JunctionLink, live, to_line_m: float, ego: EgoOnPath,
              vehicles: Sequence[VehicleState]) -> frozenset[str]:
        """The priority foes (and runners) of ``link`` that leave the conflict before the ego gets there."""
        p = self.params if live is None else driving(live, self.v_max_mps, self.params)
        gone = foe_gaps(link.foes, vehicles, to_line_m, ego, self.v_max_mps, p)[1]
        if live is not None and live.red:
            gone |= foe_gaps(live.red, runners(live, vehicles, self.params), to_line_m, ego, self.v_max_mps, p)[1]
        return gone

    def _line(self, link: JunctionLink, live, to_line_m: float, ego: EgoOnPath,
              vehicles: Sequence[VehicleState]) -> tuple[LineCommand | None, frozenset[str]]:
        """The command at ``link``'s line (``live``: its light's record, None when unsignalised)."""
        if live is not None and link.state != "s":
            return signal_command(live, to_line_m, ego, self.v_max_mps, vehicles, self.params)
        if link.state == "w" and link.junction in self._ego_stood:
            return allway_command(link, to_line_m, vehicles, self._first_at(link), self.params)
        if link.minor:
            return minor_command(link, to_line_m, ego, self.v_max_mps, vehicles, link.junction in self._stood,
                                 self.params)
        return None, frozenset()

    def _note_standing(self, link: JunctionLink, vehicles: Sequence[VehicleState]) -> None:
        """Since when each foe of all-way stop ``link`` stands at its line (forgotten once it moves off)."""
        standing = {v.id for v in vehicles if stands_at_foe_line(v, link, p=self.params)}
        for key in [key for key in self._foe_stood if key[0] == link.junction and key[1] not in standing]:
            del self._foe_stood[key]
        for vid in standing:
            self._foe_stood.setdefault((link.junction, vid), self._tick)

    def _first_at(self, link: JunctionLink) -> frozenset[str]:
        """The foes standing at their lines of all-way stop ``link`` since before the ego stood at its own
        (while the ego has stood there for less than ``allway_patience_s``)."""
        ego_from = self._ego_stood[link.junction]
        if (self._tick - ego_from) * self.step_s >= self.allway_patience_s:
            return frozenset()
        return frozenset(vid for (j, vid), since in self._foe_stood.items() if j == link.junction and since < ego_from)
