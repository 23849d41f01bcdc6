"""Closed-loop scenarios: a TOML file, validated once, into frozen dataclasses.

Format (every key but ``net``, ``ego.from`` and ``ego.to`` has a default)::

    name = "arterial-slow-and-stopped"
    description = "..."
    net = "arterial"                 # index name or .net.xml path (relative to the file)
    step_length_s = 0.1
    duration_s = 150.0               # simulated time limit
    seed = 1                         # SUMO's and the traffic generator's seed (``--seed`` overrides)
    lights = "auto"                  # "auto": fixed-time copies of programs that hold a phase > 300 s;
                                     # "fixed": of every light's; "as-is" (sim/lights.py; ``--lights``)

    [ego]
    from = "W_J1"                    # edge id, lane id or "x,y" (as for `adrrt route`)
    to = "J2_E"
    depart_s = 2.0                   # when the ego enters
    depart_speed_mps = 8.0
    length_m = 4.5
    width_m = 1.8
    max_speed_mps = 13.89
    max_accel_mps2 = 2.0
    comfort_decel_mps2 = 3.0
    max_lat_accel_mps2 = 2.5
    min_turn_radius_m = 5.0

    [traffic]                        # background traffic (randomTrips), seeded
    density_veh_per_h_per_km = 0.0   # insertion density; 0: none
    end_s = 150.0

    [[vehicles]]                     # scripted vehicles (slow or stopped ones)
    id = "slow"
    route = ["W_J1", "J1_J2"]
    depart_s = 0.0
    depart_lane = 1
    depart_pos_m = 60.0
    max_speed_mps = 4.0              # a slow vehicle
    stop_lane = 1                    # optional: stop on the first route edge ...
    stop_pos_m = 120.0               # ... at this position, for stop_duration_s
    stop_duration_s = 1000.0

    [automated]                      # optional: a share of the traffic driven by our planner (sim.fleet)
    share = 0.2                      # this fraction of the demand's vehicles (drawn with the seed; a flow's
                                     # vehicles each with this probability), or: count = 5 (the first 5 to depart)
    vtype = "passenger_av"           # optional: only vehicles of this vType
    route_file = "background.rou.xml"  # optional: only vehicles of this route file (its name)
    vclass = "passenger"             # only vehicles of this vehicle class (a car's turning radius)
    max_lat_accel_mps2 = 2.5         # their limits (their size, acceleration and top speed: their vType's)
    min_turn_radius_m = 5.0
    routes = "astar"                 # its own A* route between its route's ends, or "demand": the route it
                                     # has (the same trip as without automation: the driving compared alone)
    # a scenario with [automated] has no [ego]: the automated vehicles are the egos

    [planner]
    name = "ad-rrt-star"             # or "rrt-star"
    replan_hz = 5.0
    max_samples = 1000               # per plan: the cap that normally ends a plan (reproducible)
    samples_after_first = 150        # per plan: refinement samples once a path is found
    time_budget_s = 0.05             # per plan: a ceiling in case the cap is slow to reach
    lookahead_m = 35.0
    perception_radius_m = 80.0
    prediction_horizon_s = 1.0
"""

from __future__ import annotations

import math
import os
import tomllib
from dataclasses import dataclass, field, fields
from pathlib import Path
from typing import Any

from adrrt_sumo.errors import InvalidRequest, ScenarioError
from adrrt_sumo.planner.names import PLANNER_NAMES, driver_name
from adrrt_sumo.planner.params import VARIANTS, params_from_table

__all__ = ["EgoSpec", "AutomatedSpec", "draw_uniform", "TrafficSpec", "ScriptedVehicle", "PlannerSpec", "SumoInput", "Scenario", "load_scenario",
           "scenario_from_dict", "parse_override", "apply_overrides"]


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


@dataclass(frozen=True)
class PlannerSpec:
    """The scenario's ``[planner]``; ``variant`` and ``ad_rrt_star`` (the ``[planner.ad_rrt_star]`` table,
    field -> value, see ``planner/params.py``) set AD-RRT*'s parameters and are ignored by RRT*."""

    name: str = "ad-rrt-star"
    variant: str = "ours"
    replan_hz: float = 5.0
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


_NUMBER = (int, float)


def _take(table: dict, cls, where: str, renames: dict[str, str] | None = None, required=()) -> Any:
    if not isinstance(table, dict):
        raise ScenarioError(f"{where} must be a table, got {table!r:.60}")
    renames = renames or {}
    known = {renames.get(f.name, f.name): f for f in fields(cls)}
    unknown = sorted(set(table) - set(known))
    if unknown:
        raise ScenarioError(f"{where}: unknown key(s) {', '.join(unknown)} (known: {', '.join(sorted(known))})")
    for key in required:
        if key not in table:
            raise ScenarioError(f"{where}: missing key {key!r}")
    kwargs = {}
    for key, value in table.items():
        f = known[key]
        kwargs[f.name] = _check(value, f, f"{where}.{key}")
    try:
        return cls(**kwargs)
    except ScenarioError as exc:
        raise ScenarioError(f"{where}: {exc.message}") from None


def _check(value: Any, f, where: str) -> Any:
    t = f.type if isinstance(f.type, str) else getattr(f.type, "__name__", str(f.type))
    if t == "float":
        if isinstance(value, bool) or not isinstance(value, _NUMBER) or not math.isfinite(value):
            raise ScenarioError(f"{where} must be a finite number, got {value!r}")
        if value < 0:
            raise ScenarioError(f"{where} must be >= 0, got {value!r}")
        return float(value)
    if t == "int":
        if isinstance(value, bool) or not isinstance(value, int):
            raise ScenarioError(f"{where} must be an integer, got {value!r}")
        return value
    if t == "int | None":
        if value is not None and (isinstance(value, bool) or not isinstance(value, int) or value < 0):
            raise ScenarioError(f"{where} must be a non-negative integer, got {value!r}")
        return value
    if t == "float | None":
        if value is not None and (isinstance(value, bool) or not isinstance(value, _NUMBER) or value < 0):
            raise ScenarioError(f"{where} must be a number >= 0, got {value!r}")
        return None if value is None else float(value)
    if t == "str | None":
        if value is not None and (not isinstance(value, str) or not value):
            raise ScenarioError(f"{where} must be a non-empty string, got {value!r}")
        return value
    if t == "str":
        if not isinstance(value, str) or not value:
            raise ScenarioError(f"{where} must be a non-empty string, got {value!r}")
        return value
    if t == "tuple[str, ...]":
        if not isinstance(value, list) or not value or not all(isinstance(v, str) and v for v in value):
            raise ScenarioError(f"{where} must be a non-empty list of edge ids, got {value!r}")
        return tuple(value)
    return value


def parse_override(text: str) -> tuple[str, Any]:
    """``"planner.lookahead_m=30"`` -> ("planner.lookahead_m", 30); the value is read as TOML."""
    key, sep, value = text.partition("=")
    if not sep or not key.strip():
        raise ScenarioError(f"override {text!r} must look like key=value (e.g. planner.lookahead_m=30)")
    try:
        parsed = tomllib.loads(f"v = {value.strip()}")["v"]
    except tomllib.TOMLDecodeError:
        parsed = value.strip()
    return key.strip(), parsed


def apply_overrides(raw: dict, overrides: dict[str, Any], name: str) -> None:
    """Set each dotted key of ``overrides`` in the parsed table ``raw`` (in place), creating the tables on
    the way; ``name`` says where ``raw`` came from in errors."""
    for key, value in overrides.items():
        parts = key.split(".")
        table = raw
        for part in parts[:-1]:
            table = table.setdefault(part, {})
            if not isinstance(table, dict):
                raise ScenarioError(f"{name}: override {key!r}: {part!r} is not a table")
        table[parts[-1]] = value


def _paths(raw: dict, key: str, base: Path, where: str) -> tuple[str, ...]:
    value = raw.get(key, [])
    if isinstance(value, str):
        value = [value]
    if not isinstance(value, list) or not all(isinstance(v, str) and v for v in value):
        raise ScenarioError(f"{where}: {key} must be a list of file paths, got {value!r:.80}")
    out = []
    for v in value:
        p = Path(v) if os.path.isabs(v) else base / v
        if not p.is_file():
            raise ScenarioError(f"{where}: {key} names {v!r}, which does not exist ({p})")
        out.append(str(p.resolve()))
    return tuple(out)


def _sumo_input(raw: dict, base: Path, where: str) -> SumoInput:
    config = raw.get("sumocfg")
    if config is not None:
        if not isinstance(config, str) or not config:
            raise ScenarioError(f"{where}: sumocfg must be the path of a .sumocfg file, got {config!r}")
        config = str((Path(config) if os.path.isabs(config) else base / config).resolve())
    options = raw.get("sumo_options", {})
    if not isinstance(options, dict):
        raise ScenarioError(f"{where}: sumo_options must be a table of SUMO options, got {options!r:.80}")
    from adrrt_sumo.sumo_config import SESSION_OPTIONS

    def flat(table, prefix=""):  # TOML reads device.rerouting.probability = 0.5 as nested tables
        for k, v in table.items():
            if isinstance(v, dict):
                yield from flat(v, f"{prefix}{k}.")
            else:
                yield f"{prefix}{k}", v

    pairs = []
    for k, v in flat(options):
        if isinstance(v, list):
            raise ScenarioError(f"{where}: sumo_options.{k} must be a single value, got {v!r:.60}")
        if k.lstrip("-") in SESSION_OPTIONS:
            key = SESSION_OPTIONS[k.lstrip("-")]
            raise ScenarioError(f"{where}: sumo_options.{k} is set by the run itself"
                                + (f" (use {key})" if key else " (it is one of the run's outputs or checks)"))
        pairs.append((k.lstrip("-"), str(v).lower() if isinstance(v, bool) else str(v)))
    return SumoInput(config, _paths(raw, "route_files", base, where), _paths(raw, "additional_files", base, where),
                     tuple(pairs))


def load_scenario(path: str | os.PathLike[str], overrides: dict[str, Any] | None = None) -> Scenario:
    """Read and validate a scenario file, with dotted-key ``overrides`` applied first (validated like the
    file). Raises ``ScenarioError`` naming the file and key at fault."""
    name = os.fspath(path)
    try:
        with open(name, "rb") as f:
            raw = tomllib.load(f)
    except FileNotFoundError:
        raise ScenarioError(f"scenario file not found: {name}") from None
    except tomllib.TOMLDecodeError as exc:
        raise ScenarioError(f"{name} is not valid TOML: {exc}") from None
    except UnicodeDecodeError:
        raise ScenarioError(f"{name} is not a UTF-8 text file") from None
    except IsADirectoryError:
        raise ScenarioError(f"{name} is a folder, not a scenario file") from None
    except OSError as exc:
        raise ScenarioError(f"{name}: {exc.strerror}") from None
    if overrides:
        apply_overrides(raw, overrides, name)
    return scenario_from_dict(raw, name, Path(name).resolve().parent)


TOP_KEYS = {"name", "description", "net", "step_length_s", "duration_s", "seed", "ego", "traffic", "vehicles",
            "planner", "sumocfg", "route_files", "additional_files", "sumo_options", "demand_scale", "automated",
            "lights"}


def scenario_from_dict(raw: dict, name: str, base: Path) -> Scenario:
    """A scenario from a parsed TOML table; ``name`` says where it came from in errors, relative paths
    resolve against ``base``. With ``sumocfg``, the network, begin, step length and end come from the
    configuration unless the table gives them."""
    from adrrt_sumo.sumo_config import read_sumocfg

    unknown = sorted(set(raw) - TOP_KEYS)
    if unknown:
        raise ScenarioError(f"{name}: unknown key(s) {', '.join(unknown)} (known: {', '.join(sorted(TOP_KEYS))})")
    sumo = _sumo_input(raw, base, name)
    cfg = read_sumocfg(sumo.config) if sumo.config else None
    raw = dict(raw)
    if cfg is not None:
        if "net" in raw and isinstance(raw["net"], str) and raw["net"] and \
                Path(raw["net"] if os.path.isabs(raw["net"]) else base / raw["net"]).resolve() != cfg.net_path:
            raise ScenarioError(f"{name}: net {raw['net']!r} is not the net-file of sumocfg ({cfg.net_path})")
        raw["net"] = str(cfg.net_path)
        raw.setdefault("step_length_s", cfg.step_length_s)
        raw.setdefault("duration_s", cfg.end_s if cfg.end_s is not None else cfg.begin_s + 3600.0)
    if "net" not in raw or not isinstance(raw["net"], str):
        raise ScenarioError(f"{name}: missing key 'net' (a network name or .net.xml path) or 'sumocfg'")
    automated = None
    if "automated" in raw:
        automated = _take(raw["automated"], AutomatedSpec, f"{name}: automated")
        if "ego" in raw:
            raise ScenarioError(f"{name}: a scenario has [ego] (one vehicle driven by our planner) or [automated] "
                                "(a share of its demand), not both")
    elif "ego" not in raw or not isinstance(raw["ego"], dict):
        raise ScenarioError(f"{name}: missing table [ego] (or [automated], a share of the demand)")
    ego = None
    if automated is None:
        ego_table = dict(raw["ego"])
        if ego_table.get("id") is not None:  # a vehicle of the demand: its route and departure unless given
            ego_table.setdefault("from", "(its route)")
            ego_table.setdefault("to", "(its route)")
        ego = _take(ego_table, EgoSpec, f"{name}: ego", {"origin": "from", "destination": "to", "vehicle_id": "id"},
                    ("from", "to"))
    traffic = _take(raw.get("traffic", {}), TrafficSpec, f"{name}: traffic")
    vehicles = raw.get("vehicles", [])
    if not isinstance(vehicles, list):
        raise ScenarioError(f"{name}: vehicles must be an array of tables [[vehicles]]")
    scripted = tuple(_take(v, ScriptedVehicle, f"{name}: vehicles[{i}]", required=("id", "route"))
                     for i, v in enumerate(vehicles))
    planner_table = raw.get("planner", {})
    if isinstance(planner_table, dict) and "ad_rrt_star" in planner_table:
        planner_table = dict(planner_table)
        table = planner_table.pop("ad_rrt_star")
        if not isinstance(table, dict):
            raise ScenarioError(f"{name}: planner.ad_rrt_star must be a table, got {table!r:.60}")
        planner_table["ad_rrt_star"] = tuple(sorted(table.items()))
    planner = _take(planner_table, PlannerSpec, f"{name}: planner")
    net = raw["net"]
    if net.endswith((".net.xml", ".net.xml.gz")) and not os.path.isabs(net):
        net = str(base / net)
    scalars = {}
    for key, kind in (("step_length_s", float), ("duration_s", float), ("seed", int), ("demand_scale", float)):
        if key in raw:
            v = raw[key]
            if isinstance(v, bool) or not isinstance(v, (int, float) if kind is float else int) or \
                    (kind is float and not math.isfinite(v)) or v <= 0:
                raise ScenarioError(f"{name}: {key} must be a positive {'number' if kind is float else 'integer'},"
                                    f" got {v!r}")
            scalars[key] = kind(v)
    lights = raw.get("lights", "auto")
    if lights not in LIGHTS_MODES:
        raise ScenarioError(f"{name}: lights must be one of {', '.join(LIGHTS_MODES)}, got {lights!r}")
    return Scenario(name=str(raw.get("name", Path(name).stem)), net=net, ego=ego, lights=lights,
                    description=str(raw.get("description", "")), traffic=traffic, vehicles=scripted,
                    planner=planner, source=name, sumo=sumo, begin_s=cfg.begin_s if cfg else 0.0, automated=automated,
                    **scalars)
