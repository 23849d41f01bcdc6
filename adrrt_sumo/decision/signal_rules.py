"""Right of way at a signalised junction, over plain values: the ego's signalised ``JunctionLink``
(``decision.junction_links``), the light's state string and the step's ``VehicleState`` values.

- ``live_link``: the static record of the light's state now. The ego's ``G`` (and amber, red: it has
  passed its line or the red-light stop holds it) is a priority link (``M``): every foe link not green
  must yield to it, as must a ``g`` link that SUMO's response has yield; its ``g`` is a permissive link
  (``m``) that yields to the foe links SUMO's response names while they are green (the oncoming
  traffic of a permissive left turn); ``s`` (green arrow) is a stop link. A foe link that is green with
  no response between the two stays with the base rule. The foe links at red or amber are also kept
  apart (``red``): their vehicles must stop, and one that cannot any more will run the light.
- ``runners``: the vehicles on a red or amber foe link that do not yield (``yields_to_ego``): one that
  cannot stop comfortably for its line, or is inside the junction short of leaving the conflict.
  SUMO's cars run the amber, and the red within ``jmDriveAfterRedTime``, when they cannot brake at
  their decel; and they may not see the ego at all when a light turns from red to green
  (eclipse-sumo/sumo #6152): so the ego, its light just green, waits for such a car.
- ``signal_command``: at the line of a signalised link, what the ego does: wait for each runner and each
  priority foe that leaves it no gap (``junction_rules.foe_gaps``), or go; on a ``g`` link it slows to
  the approach speed near the line as on a minor link (SUMO's drivers: 3.0 m/s on the probe's
  permissive left turn).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace

from adrrt_sumo.decision.junction_links import FoeLink, JunctionLink
from adrrt_sumo.decision.junction_rules import JunctionParams, LineCommand, foe_distance_m, foe_gaps, yields_to_ego
from adrrt_sumo.decision.right_of_way import EgoOnPath
from adrrt_sumo.obstacles.obstacle_set import VehicleState

__all__ = ["LiveLink", "live_link", "runners", "driving", "signal_command", "STOP_STATES"]

STOP_STATES = frozenset("rRuyY")  # red, red-amber, amber: a vehicle must stop if it can
GREEN_MINOR = frozenset("gso")  # permissive green, green arrow (stop first), off blinking


@dataclass(frozen=True)
class LiveLink:
    """``link`` as its light has it now (state ``M``, ``m`` or ``s``, its ``yielding`` and ``foes``
    filled in), and ``red``: its foe links at red or amber."""

    link: JunctionLink
    red: tuple[FoeLink, ...]


def _ego_state(c: str) -> str:
    return "m" if c in "go" else "s" if c == "s" else "M"


def live_link(link: JunctionLink, state: str) -> LiveLink | None:
    """The record of signalised ``link`` under the light's ``state`` string (None: the state does not
    cover its index, as when the light is not read)."""
    if not 0 <= link.tl_link < len(state):
        return None
    ego = _ego_state(state[link.tl_link])
    yields, foes, red, keeps = [], [], [], set()
    for f in link.signal_foes:
        c = state[f.tl_link] if 0 <= f.tl_link < len(state) else "G"
        if c in STOP_STATES:
            yields.append(f)
            red.append(f)
        elif ego != "M" and f.ego_yields:
            foes.append(f)
            keeps.add(f.approach_lane)
        elif (c in GREEN_MINOR or ego != "M") and f.yields:
            yields.append(f)
        else:  # two greens with no response between them: the base rule
            keeps.add(f.approach_lane)
    live = replace(link, state=ego, yielding=tuple(f for f in yields if f.approach_lane not in keeps),
                   foes=tuple(foes))
    return LiveLink(live, tuple(red))


def runners(live: LiveLink, vehicles: Sequence[VehicleState], p: JunctionParams = JunctionParams()) -> list[VehicleState]:
    """The vehicles on ``live``'s red or amber foe links that will not stop for them (see the module)."""
    at_red = replace(live.link, yielding=live.red)
    return [v for v in vehicles if any(foe_distance_m(v, f) is not None for f in live.red)
            and not yields_to_ego(v, at_red, p)]


def driving(live: LiveLink, v_max_mps: float, p: JunctionParams = JunctionParams()) -> JunctionParams:
    """``p`` for the ego's drive through ``live``: on a priority link it does not slow at the line."""
    return p if live.link.state != "M" else replace(p, approach_speed_mps=max(v_max_mps, p.approach_speed_mps))


def signal_command(live: LiveLink, to_line_m: float, ego: EgoOnPath, v_max_mps: float,
                   vehicles: Sequence[VehicleState], p: JunctionParams = JunctionParams()
                   ) -> tuple[LineCommand | None, frozenset[str]]:
    """What the ego does at signalised ``live``'s line ``to_line_m`` ahead of its front, and whom it waits
    for: stop at the line for a runner or a priority foe that leaves no gap; on a permissive link, slow
    to the approach speed by ``visibility_m`` before the line. Past its line, or too close to stop
    comfortably, it goes (None). A stop link (``s``) is the minor rule's (``junction_rules``)."""
    v = ego.speed_mps
    minor = live.link.state != "M"
    if to_line_m < -0.5 or (v * v / (2.0 * max(to_line_m, 0.1)) > p.ego_stop_decel_mps2 and
                            (v > p.approach_speed_mps or not minor)):
        return None, frozenset()
    late = runners(live, vehicles, p)
    waits = foe_gaps(live.red, late, to_line_m, ego, v_max_mps, driving(live, v_max_mps, p))[0] | foe_gaps(
        live.link.foes, vehicles, to_line_m, ego, v_max_mps, driving(live, v_max_mps, p))[0]
    if waits:
        return LineCommand(max(to_line_m, 0.0), 0.0), waits
    if minor and to_line_m > p.visibility_m:
        return LineCommand(to_line_m - p.visibility_m, p.approach_speed_mps), frozenset()
    return None, frozenset()
