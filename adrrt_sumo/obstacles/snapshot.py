"""The traffic at one step as plain values, built once and shared by every driver of the step.

A ``StepSnapshot`` holds each perceived vehicle once (``VehicleState``: centre, heading, size, speed,
lane), which of them each watched vehicle sees (its perception radius, in the order SUMO lists them),
which watched vehicles are in the network, and the state of every watched traffic light. It holds no
network, graph or simulator handle, so it pickles small (a worker process that has the network loaded
needs nothing else); ``obstacles_for`` joins it with one driver's drivable area into the ``ObstacleSet``
the maneuver, planning and speed stages read, keeping only the vehicles that driver can meet.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from types import MappingProxyType

from adrrt_sumo.obstacles.drivable import DrivableArea
from adrrt_sumo.obstacles.obstacle_set import ObstacleSet, VehicleState
from adrrt_sumo.obstacles.relevance import MeetingLanes

__all__ = ["StepSnapshot"]


@dataclass(frozen=True, eq=False)
class StepSnapshot:
    """``vehicles``: id -> state of every vehicle some watched vehicle sees; ``seen_by``: watched vehicle
    -> the ids it sees (itself left out); ``present``: the watched vehicles in the network;
    ``signals``: traffic-light id -> SUMO's state string. Read-only by contract."""

    time_s: float
    vehicles: dict[str, VehicleState] = field(default_factory=dict)
    seen_by: dict[str, tuple[str, ...]] = field(default_factory=dict)
    present: frozenset[str] = frozenset()
    signals: dict[str, str] = field(default_factory=dict)

    def around(self, vehicle_id: str) -> tuple[VehicleState, ...]:
        """The vehicles ``vehicle_id`` sees now."""
        return tuple(self.vehicles[v] for v in self.seen_by.get(vehicle_id, ()))

    def obstacles_for(self, vehicle_id: str, drivable: DrivableArea | None, tls_ids=(),
                      meets: MeetingLanes | None = None) -> ObstacleSet:
        """What ``vehicle_id`` perceives: the vehicles around it that it can meet (``meets``, the rule of
        ``obstacles.relevance`` for its route; None: all of them), its drivable area and the lights
        ``tls_ids`` (those on its route)."""
        signals = MappingProxyType({tls: self.signals[tls] for tls in tls_ids if tls in self.signals})
        around = self.around(vehicle_id)
        return ObstacleSet(self.time_s, around if meets is None else meets.filter(around), drivable, signals)
