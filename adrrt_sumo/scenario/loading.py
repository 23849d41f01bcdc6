"""Reading a scenario file: the TOML, with dotted-key overrides applied first, validated once into the
dataclasses of ``spec`` (every error a ``ScenarioError`` naming the file and the key)."""

from __future__ import annotations

import math
import os
import tomllib
from dataclasses import fields
from pathlib import Path
from typing import Any

from adrrt_sumo.errors import ScenarioError
from adrrt_sumo.scenario.spec import (LIGHTS_MODES, AutomatedSpec, EgoSpec, PlannerSpec, Scenario, ScriptedVehicle,
                                      SumoInput, TrafficSpec)

__all__ = ["load_scenario", "scenario_from_dict", "parse_override", "apply_overrides", "TOP_KEYS"]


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
        if parts[0] not in TOP_KEYS:  # the user's typo, not the file's
            raise ScenarioError(f"--set {key}={value}: unknown key {parts[0]!r} "
                                f"(known: {', '.join(sorted(TOP_KEYS))})")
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
    raw = _with_sumocfg(dict(raw), cfg, name, base)
    if "net" not in raw or not isinstance(raw["net"], str):
        raise ScenarioError(f"{name}: missing key 'net' (a network name or .net.xml path) or 'sumocfg'")
    ego, automated = _ego_or_automated(raw, name)
    traffic = _take(raw.get("traffic", {}), TrafficSpec, f"{name}: traffic")
    vehicles = raw.get("vehicles", [])
    if not isinstance(vehicles, list):
        raise ScenarioError(f"{name}: vehicles must be an array of tables [[vehicles]]")
    scripted = tuple(_take(v, ScriptedVehicle, f"{name}: vehicles[{i}]", required=("id", "route"))
                     for i, v in enumerate(vehicles))
    planner = _planner(raw, name)
    net = raw["net"]
    if net.endswith((".net.xml", ".net.xml.gz")) and not os.path.isabs(net):
        net = str(base / net)
    scalars = _scalars(raw, name)
    lights = raw.get("lights", "auto")
    if lights not in LIGHTS_MODES:
        raise ScenarioError(f"{name}: lights must be one of {', '.join(LIGHTS_MODES)}, got {lights!r}")
    return Scenario(name=str(raw.get("name", Path(name).stem)), net=net, ego=ego, lights=lights,
                    description=str(raw.get("description", "")), traffic=traffic, vehicles=scripted,
                    planner=planner, source=name, sumo=sumo, begin_s=cfg.begin_s if cfg else 0.0, automated=automated,
                    **scalars)


def _with_sumocfg(raw: dict, cfg, name: str, base: Path) -> dict:
    """``raw`` (a copy) with the network, step length and duration the ``.sumocfg`` ``cfg`` gives, where
    the table does not give them (a ``net`` it gives must be the configuration's)."""
    if cfg is not None:
        if "net" in raw and isinstance(raw["net"], str) and raw["net"] and \
                Path(raw["net"] if os.path.isabs(raw["net"]) else base / raw["net"]).resolve() != cfg.net_path:
            raise ScenarioError(f"{name}: net {raw['net']!r} is not the net-file of sumocfg ({cfg.net_path})")
        raw["net"] = str(cfg.net_path)
        raw.setdefault("step_length_s", cfg.step_length_s)
        raw.setdefault("duration_s", cfg.end_s if cfg.end_s is not None else cfg.begin_s + 3600.0)
    return raw


def _ego_or_automated(raw: dict, name: str) -> tuple[EgoSpec | None, AutomatedSpec | None]:
    """The scenario's ``[ego]`` or its ``[automated]`` (exactly one of them)."""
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
    return ego, automated


def _planner(raw: dict, name: str) -> PlannerSpec:
    """The scenario's ``[planner]``, its ``[planner.ad_rrt_star]`` table as sorted (key, value) pairs."""
    planner_table = raw.get("planner", {})
    if isinstance(planner_table, dict) and "ad_rrt_star" in planner_table:
        planner_table = dict(planner_table)
        table = planner_table.pop("ad_rrt_star")
        if not isinstance(table, dict):
            raise ScenarioError(f"{name}: planner.ad_rrt_star must be a table, got {table!r:.60}")
        planner_table["ad_rrt_star"] = tuple(sorted(table.items()))
    return _take(planner_table, PlannerSpec, f"{name}: planner")


def _scalars(raw: dict, name: str) -> dict[str, Any]:
    """The top-level numbers the table gives (step length, duration, seed, demand scale), checked."""
    scalars = {}
    for key, kind in (("step_length_s", float), ("duration_s", float), ("seed", int), ("demand_scale", float)):
        if key in raw:
            v = raw[key]
            if isinstance(v, bool) or not isinstance(v, (int, float) if kind is float else int) or \
                    (kind is float and not math.isfinite(v)) or v <= 0:
                raise ScenarioError(f"{name}: {key} must be a positive {'number' if kind is float else 'integer'},"
                                    f" got {v!r}")
            scalars[key] = kind(v)
    return scalars
