"""The sweep file (TOML) and its run matrix.

Format::

    name = "density-sweep"
    scenarios = ["../scenarios/grid_three_turns.toml"]   # relative to the sweep file
    densities_veh_per_h_per_km = [10.0, 40.0]              # overrides each scenario's traffic density
    scales = [0.5, 1.0]                                    # or (and) SUMO's --scale on the user's demand
    shares = [0.0, 0.05, 0.2, 0.5]                         # scenarios with [automated]: its share
    seeds = 5                                              # seeds 1..5 (or a list: [1, 7, 9])
    planners = ["ad-rrt-star", "rrt-star", "sumo"]         # "sumo": SUMO's own driver (the baseline)
    timeout_s = 600.0                                      # per run

    [overrides]                                            # any scenario keys, dotted
    duration_s = 200.0
    "planner.lookahead_m" = 30.0

The matrix is the product scenarios x densities x scales x shares x seeds x planners, in that nesting order; each
run's id is a hash of its parameters, so a changed parameter is a different run. A sweep over scenarios
with their own demand (a ``sumocfg`` or ``route_files``) names ``scales`` and may leave out the densities
(each scenario then keeps its own background traffic, usually none); so may one over ``shares``.
"""

from __future__ import annotations

import hashlib
import json
import math
import os
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from adrrt_sumo.errors import SweepError
from adrrt_sumo.files import safe_name
from adrrt_sumo.planner.names import DRIVERS

__all__ = ["SweepSpec", "RunSpec", "load_sweep", "SweepError", "SEED_MAX"]

SEED_MAX = 2 ** 31 - 1


@dataclass(frozen=True)
class RunSpec:
    """One run of the matrix. ``params`` is everything that determines its result."""

    run_id: str
    scenario: str  # path of the scenario file
    scenario_name: str
    density_veh_per_h_per_km: float | None  # None: the scenario's own
    seed: int
    planner: str
    overrides: tuple[tuple[str, Any], ...]
    demand_scale: float | None = None  # None: the scenario's own
    share: float | None = None  # None: the scenario's own (or a scenario without [automated])

    @property
    def params(self) -> dict[str, Any]:
        return {"scenario": self.scenario_name, "density_veh_per_h_per_km": self.density_veh_per_h_per_km,
                "demand_scale": self.demand_scale, "share": self.share, "seed": self.seed, "planner": self.planner,
                "overrides": dict(self.overrides)}


@dataclass(frozen=True)
class SweepSpec:
    name: str
    scenarios: tuple[str, ...]
    densities_veh_per_h_per_km: tuple[float | None, ...]
    seeds: tuple[int, ...]
    planners: tuple[str, ...]
    overrides: tuple[tuple[str, Any], ...] = ()
    timeout_s: float = 600.0
    source: str = ""
    raw: dict = field(default_factory=dict, compare=False, repr=False)
    scales: tuple[float | None, ...] = (None,)
    shares: tuple[float | None, ...] = (None,)

    def runs(self) -> list[RunSpec]:
        """The run matrix, deterministic: scenarios x densities x seeds x planners."""
        from adrrt_sumo.scenario import load_scenario

        out = []
        for path in self.scenarios:
            name = load_scenario(path).name
            content = _file_digest(path)
            for density in self.densities_veh_per_h_per_km:
                for scale in self.scales:
                    for share in self.shares:
                        for seed in self.seeds:
                            for planner in self.planners:
                                out.append(self._run(path, name, content, density, scale, share, seed, planner))
        return out


    def _run(self, path, name, content, density, scale, share, seed, planner) -> RunSpec:
        # the scenario file's content, not its name or path: an edited file gets new ids
        params = {"scenario": name, "scenario_sha256": content, "density": density, "seed": seed,
                  "planner": planner, "overrides": [list(kv) for kv in self.overrides]}
        if scale is not None:  # (absent from the ids of density sweeps, which stay as they were)
            params["scale"] = scale
        if share is not None:
            params["share"] = share
        digest = hashlib.sha256(json.dumps(params, sort_keys=True).encode()).hexdigest()[:12]
        axis = (f"-d{density:g}" if density is not None else "") + (f"-x{scale:g}" if scale is not None else "") + \
            (f"-p{share:g}" if share is not None else "")
        run_id = safe_name(f"{name}{axis}-s{seed}-{planner}-{digest}")
        return RunSpec(run_id, path, name, density, seed, planner, self.overrides, scale, share)


def _file_digest(path: str | os.PathLike[str]) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def _no_repeats(source: str, key: str, values: list, shown: list | None = None) -> None:
    seen: dict = {}
    for i, v in enumerate(values):
        if v in seen:
            a, b = (shown or values)[seen[v]], (shown or values)[i]
            same = f"{a!r} twice" if a == b else f"{a!r} and {b!r} (the same file content)"
            raise SweepError(f"{source}: {key} lists {same}; every run must be distinct")
        seen[v] = i


def load_sweep(path: str | os.PathLike[str]) -> SweepSpec:
    """Read and validate a sweep file; errors name the file and the key at fault."""
    name = os.fspath(path)
    raw = _read(name)
    known = {"name", "scenarios", "densities_veh_per_h_per_km", "scales", "shares", "seeds", "planners", "overrides",
             "timeout_s"}
    unknown = sorted(set(raw) - known)
    if unknown:
        raise SweepError(f"{name}: unknown key(s) {', '.join(unknown)}")
    paths, own_demand, fleets = _scenarios(raw, name)
    scales = _scales(raw, name, paths, own_demand)
    shares = _shares(raw, name, paths, fleets)
    dens = _densities(raw, name, scales, shares)
    seeds = _seeds(raw, name)
    _no_repeats(name, "densities_veh_per_h_per_km", [None if d is None else float(d) for d in dens])
    _no_repeats(name, "seeds", seeds)
    if any(x > SEED_MAX for x in seeds):
        raise SweepError(f"{name}: seeds must be at most {SEED_MAX} (SUMO's seed is a 32-bit integer), got {max(seeds)}")
    planners = _planners(raw, name)
    overrides = raw.get("overrides", {})
    if not isinstance(overrides, dict):
        raise SweepError(f"{name}: overrides must be a table")
    timeout = raw.get("timeout_s", 600.0)
    if not isinstance(timeout, (int, float)) or isinstance(timeout, bool) or not math.isfinite(timeout) \
            or timeout <= 0:
        raise SweepError(f"{name}: timeout_s must be a positive finite number of seconds, got {timeout!r}")
    return SweepSpec(str(raw.get("name", Path(name).stem)), tuple(paths),
                     tuple(None if d is None else float(d) for d in dens), tuple(seeds), tuple(planners),
                     tuple(sorted(overrides.items())), float(timeout), name, raw,
                     tuple(float(x) for x in scales) if scales is not None else (None,),
                     tuple(float(x) for x in shares) if shares is not None else (None,))


def _read(name: str) -> dict:
    try:
        with open(name, "rb") as f:
            return tomllib.load(f)
    except FileNotFoundError:
        raise SweepError(f"sweep file not found: {name}") from None
    except tomllib.TOMLDecodeError as exc:
        raise SweepError(f"{name} is not valid TOML: {exc}") from None


def _scenarios(raw: dict, name: str) -> tuple[list[str], dict[str, bool], dict[str, Any]]:
    """The scenario files (each read now, so validated), whether each has its own demand, and each one's
    ``[automated]`` (None without)."""
    from adrrt_sumo.scenario import load_scenario

    scen = raw.get("scenarios")
    if not isinstance(scen, list) or not scen or not all(isinstance(s, str) for s in scen):
        raise SweepError(f"{name}: scenarios must be a non-empty list of scenario file paths")
    base = Path(name).resolve().parent
    paths, own_demand, fleets = [], {}, {}
    for s in scen:
        p = Path(s) if os.path.isabs(s) else base / s
        if not p.is_file():
            raise SweepError(f"{name}: unknown scenario {s!r} (no file {p})")
        scenario = load_scenario(p)  # validates it now
        sumo = scenario.sumo
        paths.append(str(p))
        own_demand[str(p)] = bool(sumo.route_files or sumo.config)
        fleets[str(p)] = scenario.automated
    _no_repeats(name, "scenarios", [_file_digest(p) for p in paths], scen)
    return paths, own_demand, fleets


def _scales(raw: dict, name: str, paths: list[str], own_demand: dict[str, bool]) -> list | None:
    scales = raw.get("scales")
    if scales is not None:
        if not isinstance(scales, list) or not scales or not all(
                isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x) and x > 0 for x in scales):
            raise SweepError(f"{name}: scales must be a non-empty list of numbers > 0 (SUMO's --scale), got {scales!r}")
        _no_repeats(name, "scales", [float(x) for x in scales])
        for p in paths:
            if not own_demand[p]:
                raise SweepError(f"{name}: scales scale a scenario's own demand, and {p} has none (no sumocfg "
                                 "or route_files)")
    return scales


def _shares(raw: dict, name: str, paths: list[str], fleets: dict[str, Any]) -> list | None:
    shares = raw.get("shares")
    if shares is not None:
        if not isinstance(shares, list) or not shares or not all(
                isinstance(x, (int, float)) and not isinstance(x, bool) and 0.0 <= x <= 1.0 for x in shares):
            raise SweepError(f"{name}: shares must be a non-empty list of numbers in [0, 1], got {shares!r}")
        _no_repeats(name, "shares", [float(x) for x in shares])
        for p in paths:
            if fleets[p] is None:
                raise SweepError(f"{name}: shares set the share of automated vehicles, and {p} has no [automated]")
            if fleets[p].count is not None:
                raise SweepError(f"{name}: shares set the share of automated vehicles, and {p}'s [automated] gives a "
                                 "count instead")
    return shares


def _densities(raw: dict, name: str, scales: list | None, shares: list | None) -> list:
    """The densities (``[None]``, the scenarios' own, when left out of a sweep over scales or shares)."""
    dens = raw.get("densities_veh_per_h_per_km")
    if dens is None and (scales is not None or shares is not None):
        dens = [None]
    elif not isinstance(dens, list) or not dens:
        raise SweepError(f"{name}: densities_veh_per_h_per_km must be a non-empty list of numbers")
    elif not all(isinstance(d, (int, float)) and not isinstance(d, bool) and math.isfinite(d) and d >= 0
                 for d in dens):
        raise SweepError(f"{name}: densities_veh_per_h_per_km must hold numbers >= 0, got {dens!r}")
    return dens


def _seeds(raw: dict, name: str) -> list[int]:
    seeds = raw.get("seeds", 1)
    if isinstance(seeds, int) and not isinstance(seeds, bool) and seeds >= 1:
        seeds = list(range(1, seeds + 1))
    elif not (isinstance(seeds, list) and seeds and all(isinstance(x, int) and x >= 0 for x in seeds)):
        raise SweepError(f"{name}: seeds must be a count >= 1 or a list of seeds, got {seeds!r}")
    return seeds


def _planners(raw: dict, name: str) -> list[str]:
    planners = raw.get("planners", ["ad-rrt-star"])
    if not isinstance(planners, list) or not planners:
        raise SweepError(f"{name}: planners must be a non-empty list")
    _no_repeats(name, "planners", planners)
    for p in planners:
        if p not in DRIVERS:
            raise SweepError(f"{name}: unknown planner {p!r}; choose from {', '.join(DRIVERS)}")
    return planners
