"""A scenario's values: frozen dataclasses, each checked when it is made (``ScenarioError`` naming the
key at fault). The file's format and its reading: ``adrrt_sumo/scenario/__init__.py`` and ``loading``."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

from adrrt_sumo.errors import InvalidRequest, ScenarioError
from adrrt_sumo.planner.names import PLANNER_NAMES, driver_name
from adrrt_sumo.planner.params import VARIANTS, params_from_table

__all__ = ["EgoSpec", "AutomatedSpec", "draw_uniform", "TrafficSpec", "ScriptedVehicle", "PlannerSpec", "SumoInput",
           "Scenario", "SEED_MAX", "STEP_LENGTH_RANGE_S", "DURATION_MAX_S", "RESERVED_IDS", "LIGHTS_MODES"]


SEED_MAX = 2 ** 31 - 1  # SUMO's --seed is a 32-bit integer
STEP_LENGTH_RANGE_S = (0.001, 1.0)
DURATION_MAX_S = 1.0e6
RESERVED_IDS = ("ego",)  # the loop's own vehicle
LIGHTS_MODES = ("auto", "fixed", "as-is")  # see sim/lights.py


def _positive(obj, *names: str) -> None:
    for n in names:
        v = getattr(obj, n)
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or v <= 0:
            raise ScenarioError(f"{n} must be a positive finite number, got {v!r}")


def _non_negative(obj, *names: str) -> None:
    for n in names:
        v = getattr(obj, n)
        if v is None:
            continue
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or v < 0:
            raise ScenarioError(f"{n} must be a finite number >= 0, got {v!r}")


@dataclass(frozen=True)
class EgoSpec:
    origin: str
    destination: str
    depart_s: float = 2.0
    depart_speed_mps: float = 8.0
    length_m: float = 4.5
    width_m: float = 1.8
    max_speed_mps: float = 13.89
    max_accel_mps2: float = 2.0
    comfort_decel_mps2: float = 3.0
    max_lat_accel_mps2: float = 2.5
    min_turn_radius_m: float = 5.0
    vehicle_id: str | None = None  # a vehicle of the user's demand taken over at its departure

    def __post_init__(self) -> None:
        _positive(self, "length_m", "width_m", "max_speed_mps", "max_accel_mps2", "comfort_decel_mps2",
                  "max_lat_accel_mps2", "min_turn_radius_m")
        _non_negative(self, "depart_s", "depart_speed_mps")
        if self.depart_speed_mps > self.max_speed_mps:
            raise ScenarioError(f"depart_speed_mps {self.depart_speed_mps:g} is above max_speed_mps "
                                f"{self.max_speed_mps:g}")


@dataclass(frozen=True)
class TrafficSpec:
    density_veh_per_h_per_km: float = 0.0
    end_s: float = 150.0

    def __post_init__(self) -> None:
        _non_negative(self, "density_veh_per_h_per_km")
        _positive(self, "end_s")


@dataclass(frozen=True)
class ScriptedVehicle:
    id: str
    route: tuple[str, ...]
    depart_s: float = 0.0
    depart_lane: int = 0
    depart_pos_m: float = 0.0
    max_speed_mps: float = 13.89
    stop_lane: int | None = None
    stop_pos_m: float | None = None
    stop_duration_s: float = 1000.0

    def __post_init__(self) -> None:
        if not isinstance(self.id, str) or not self.id:
            raise ScenarioError(f"id must be a non-empty string, got {self.id!r}")
        if self.id in RESERVED_IDS:
            raise ScenarioError(f"id {self.id!r} is the ego's own; give the vehicle another id")
        if not self.route or not all(isinstance(e, str) and e for e in self.route):
            raise ScenarioError(f"route must be a non-empty list of edge ids, got {self.route!r}")
        _non_negative(self, "depart_s", "depart_pos_m", "stop_pos_m", "stop_duration_s")
        _positive(self, "max_speed_mps")
        for n in ("depart_lane", "stop_lane"):
            v = getattr(self, n)
            if v is not None and (isinstance(v, bool) or not isinstance(v, int) or v < 0):
                raise ScenarioError(f"{n} must be a lane index >= 0, got {v!r}")


@dataclass(frozen=True)
class AutomatedSpec:
    """The scenario's ``[automated]``: which vehicles of the demand our planner drives (``share``: that
    fraction of the vehicles the route files name, those with the lowest draws from the seed and their
    ids, so the automated vehicles at a smaller share are among those at a larger one, and each vehicle
    SUMO makes from a flow with that probability; or ``count``: the first ``count`` to depart), filtered
    by ``vtype``, ``route_file`` (a file name) and ``vclass``; and their limits."""

    share: float | None = None
    count: int | None = None
    vtype: str | None = None
    route_file: str | None = None
    vclass: str = "passenger"
    max_lat_accel_mps2: float = 2.5
    min_turn_radius_m: float = 5.0
    routes: str = "astar"  # "astar": its own A* route between its route's ends; "demand": its route as given

    def __post_init__(self) -> None:
        if self.routes not in ("astar", "demand"):
            raise ScenarioError(f"routes must be 'astar' (its own A* route) or 'demand' (the route it has), "
                                f"got {self.routes!r}")
        if (self.share is None) == (self.count is None):
            raise ScenarioError("give share (0-1) or count, not both" if self.share is not None else
                                "give share (0-1) or count (the first vehicles to depart)")
        if self.share is not None and not 0.0 <= self.share <= 1.0:
            raise ScenarioError(f"share must lie in [0, 1], got {self.share:g}")
        _positive(self, "max_lat_accel_mps2", "min_turn_radius_m")

    def chooses(self, seed: int, vehicle_id: str, departed_before: int) -> bool:
        """Whether the vehicle ``vehicle_id`` (that passed the filters, after ``departed_before`` others
        that did) is automated in a run with ``seed``."""
        if self.count is not None:
            return departed_before < self.count
        return draw_uniform(seed, vehicle_id) < self.share


def draw_uniform(seed: int, key: str) -> float:
    """A number in [0, 1) fixed by ``seed`` and ``key`` (the same on every machine and Python).

    >>> draw_uniform(1, "bg0") == draw_uniform(1, "bg0") != draw_uniform(2, "bg0")
    True
    """
    import hashlib

    digest = hashlib.sha256(f"{seed}:{key}".encode()).digest()
    return int.from_bytes(digest[:8], "big") / 2 ** 64


REPLAN_RULES = ("clock", "on-change")  # decision.replan: ClockOrBlocked, OnChange


@dataclass(frozen=True)
class PlannerSpec:
    """The scenario's ``[planner]``; ``variant`` and ``ad_rrt_star`` (the ``[planner.ad_rrt_star]`` table,
    field -> value, see ``planner/params.py``) set AD-RRT*'s parameters and are ignored by RRT*."""

    name: str = "ad-rrt-star"
    variant: str = "ours"
    replan_hz: float = 5.0
    replan: str = "clock"
    time_budget_s: float = 0.05
    max_samples: int = 1000
    samples_after_first: int = 150
    lookahead_m: float = 35.0
    perception_radius_m: float = 80.0
    prediction_horizon_s: float = 1.0
    ad_rrt_star: tuple[tuple[str, Any], ...] = ()

    def __post_init__(self) -> None:
        if self.name not in PLANNER_NAMES:
            raise ScenarioError(f"name {self.name!r} is not one of {', '.join(PLANNER_NAMES)}")
        if self.variant not in VARIANTS:
            raise ScenarioError(f"variant {self.variant!r} is not one of {', '.join(VARIANTS)}")
        try:
            params_from_table(self.variant, dict(self.ad_rrt_star), "ad_rrt_star")
        except InvalidRequest as exc:
            raise ScenarioError(exc.message) from None
        _positive(self, "replan_hz", "time_budget_s", "lookahead_m", "perception_radius_m")
        _non_negative(self, "prediction_horizon_s")
        if self.replan not in REPLAN_RULES:
            raise ScenarioError(f"replan {self.replan!r} is not one of {', '.join(REPLAN_RULES)}")
        if self.replan_hz < 5.0:
            raise ScenarioError(f"replan_hz must be at least 5, got {self.replan_hz:g}")
        if isinstance(self.max_samples, bool) or not isinstance(self.max_samples, int) or self.max_samples < 1:
            raise ScenarioError(f"max_samples must be an integer >= 1, got {self.max_samples!r}")
        s = self.samples_after_first
        if isinstance(s, bool) or not isinstance(s, int) or s < 0:
            raise ScenarioError(f"samples_after_first must be an integer >= 0, got {s!r}")

    @property
    def driver(self) -> str:
        """The driver's name: ``ad-rrt-star:paper`` for the paper variant, else the planner's."""
        return driver_name(self.name, self.variant if self.name == "ad-rrt-star" else None)


@dataclass(frozen=True)
class SumoInput:
    """The user's own SUMO files (absolute paths) and options: ``config`` a ``.sumocfg`` (its network,
    demand, additional files, times and options, as SUMO reads them), ``route_files`` and
    ``additional_files`` loaded with it (or next to ``net``), and ``options`` (name without dashes,
    value) given after it."""

    config: str | None = None
    route_files: tuple[str, ...] = ()
    additional_files: tuple[str, ...] = ()
    options: tuple[tuple[str, str], ...] = ()

    @property
    def used(self) -> bool:
        return bool(self.config or self.route_files or self.additional_files or self.options)


@dataclass(frozen=True)
class Scenario:
    name: str
    net: str
    ego: EgoSpec | None  # None: a fleet scenario (``automated``)
    description: str = ""
    step_length_s: float = 0.1
    duration_s: float = 150.0
    seed: int = 1
    traffic: TrafficSpec = field(default_factory=TrafficSpec)
    vehicles: tuple[ScriptedVehicle, ...] = ()
    planner: PlannerSpec = field(default_factory=PlannerSpec)
    source: str = ""
    sumo: SumoInput = field(default_factory=SumoInput)
    begin_s: float = 0.0
    demand_scale: float = 1.0  # SUMO's --scale on every route file (the user's demand, any background traffic)
    automated: AutomatedSpec | None = None  # a share of the traffic driven by our planner (then no ego)
    lights: str = "auto"  # traffic-light programs: "auto", "fixed" or "as-is" (sim.lights)

    def __post_init__(self) -> None:
        where = self.source or self.name
        try:
            _positive(self, "duration_s", "step_length_s")
            lo, hi = STEP_LENGTH_RANGE_S
            if not lo <= self.step_length_s <= hi:
                raise ScenarioError(f"step_length_s must lie in [{lo:g}, {hi:g}] s, got {self.step_length_s:g}")
            if self.duration_s > DURATION_MAX_S:
                raise ScenarioError(f"duration_s must be at most {DURATION_MAX_S:g} s, got {self.duration_s:g}")
            if isinstance(self.seed, bool) or not isinstance(self.seed, int) or not 0 <= self.seed <= SEED_MAX:
                raise ScenarioError(f"seed must be an integer in [0, {SEED_MAX}] (SUMO's range), got {self.seed!r}")
            if (self.ego is None) == (self.automated is None):
                raise ScenarioError("a scenario has [ego] (one vehicle driven by our planner) or [automated] (a share "
                                    "of its demand), not " + ("both" if self.ego is not None else "neither"))
            if self.duration_s <= self.begin_s:
                raise ScenarioError(f"duration_s {self.duration_s:g} is when the run ends on SUMO's clock, and the "
                                    f"simulation begins at {self.begin_s:g} s: give an end after it (e.g. "
                                    f"duration_s={self.begin_s + 60:g} for a minute)")
            if self.ego is not None and self.ego.depart_s >= self.duration_s:
                raise ScenarioError(f"ego.depart_s {self.ego.depart_s:g} is not before duration_s "
                                    f"{self.duration_s:g}")
            if self.ego is not None and self.ego.depart_s < self.begin_s:
                raise ScenarioError(f"ego.depart_s {self.ego.depart_s:g} is before the simulation begins "
                                    f"({self.begin_s:g} s)")
            _positive(self, "demand_scale")
            if self.lights not in LIGHTS_MODES:
                raise ScenarioError(f"lights must be one of {', '.join(LIGHTS_MODES)}, got {self.lights!r}")
            if self.demand_scale != 1.0 and self.vehicles:
                raise ScenarioError("demand_scale scales every route file, the scripted [[vehicles]] too; "
                                    "use it with the user's own demand only")
            ids = [v.id for v in self.vehicles]
            dup = sorted({i for i in ids if ids.count(i) > 1})
            if dup:
                raise ScenarioError(f"vehicle id {dup[0]!r} is used twice")
        except ScenarioError as exc:
            raise ScenarioError(f"{where}: {exc.message}") from None
