"""A fleet run's summary: each automated vehicle's own summary, and the whole traffic's metrics from
SUMO's outputs (tripinfo, SSM on every vehicle, statistics) and the collisions seen in the run."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from adrrt_sumo.metrics.recorder import COLLISION_MERGE_S, distinct_crashes
from adrrt_sumo.metrics.summary import finite_dict
from adrrt_sumo.metrics.sumo_outputs import extreme, read_all_tripinfos, read_ssm_conflicts, read_teleports

__all__ = ["FleetSummary", "PairCollisions", "fleet_metrics"]


@dataclass
class FleetSummary:
    """What a fleet run reports (units in the names). ``outcome``: arrived (every automated vehicle
    arrived, none in a collision), collision, incomplete (one did not arrive), error. The SUMO-driven
    vehicles and the automated ones are compared on SUMO's own tripinfo (duration, timeLoss = delay)."""

    scenario: str
    driver: str
    seed: int
    share: float | None = None
    count: int | None = None
    kind: str = "fleet"
    outcome: str = "error"
    reason: str = ""
    arrived: bool = False  # every automated vehicle arrived
    eligible_listed: int = 0  # with share: vehicles the route files name that pass the filters
    eligible_departed: int = 0  # vehicles that departed and passed the filters
    automated: int = 0  # vehicles our planner drove (with driver "sumo": the control group SUMO drove)
    automated_arrived: int = 0
    not_automated: int = 0  # chosen, but left to SUMO's driver (no route for it: not_automated_reasons)
    not_automated_reasons: str = ""
    max_automated_at_once: int = 0
    # crashes with an automated vehicle in them: distinct (one seen by both checks counts once), and
    # what each check saw (SUMO's reports, our exact footprint overlap)
    collisions: int = 0
    collisions_sumo: int = 0
    collisions_own: int = 0
    # the whole traffic, from SUMO's outputs
    vehicles: list = field(default_factory=list)  # one dict per automated vehicle (vehicles.csv)
    vehicles_departed: int = 0  # tripinfo entries
    vehicles_arrived: int = 0
    vehicles_unfinished: int = 0  # still driving or vaporized at the end
    throughput_veh_per_h: float | None = None  # arrivals per hour of simulated time
    travel_time_mean_s: float | None = None  # tripinfo duration of the arrived vehicles
    delay_mean_s: float | None = None  # tripinfo timeLoss of the arrived vehicles
    travel_time_sumo_driven_mean_s: float | None = None
    delay_sumo_driven_mean_s: float | None = None
    travel_time_automated_mean_s: float | None = None
    delay_automated_mean_s: float | None = None
    teleports: int | None = None
    traffic_collisions_sumo: int = 0  # distinct crashes SUMO reported anywhere
    ssm_conflicts: int = 0  # conflicts of SUMO's SSM device (on every vehicle: a pair may be seen from both)
    ssm_conflicts_automated: int = 0  # those with an automated vehicle as ego or foe
    ssm_min_ttc_s: float | None = None
    # the automated vehicles, from their own summaries (worst over them)
    av_travel_time_mean_s: float | None = None  # our loop's travel time (departure to arrival)
    av_planning_time_p95_ms: float | None = None
    av_max_lat_accel_mps2: float | None = None
    av_min_turn_radius_m: float | None = None
    av_p95_abs_jerk_mps3: float | None = None
    av_replans: int = 0
    av_replans_failed: int = 0
    av_plans_time_capped: int = 0
    begin_s: float = 0.0  # SUMO's clock when the run began (a configuration's begin)
    sim_time_s: float = 0.0  # simulated since begin_s (a duration; updated every step, so also after Ctrl-C)
    steps: int = 0
    automated_steps: int = 0  # vehicle-steps our planner drove
    wall_time_s: float = 0.0
    wall_sumo_step_s: float = 0.0  # SUMO's steps (with its outputs and collision reports)
    wall_automated_s: float = 0.0  # every automated vehicle's perception, planning, control, write-back
    wall_per_sim_s_ms: float | None = None  # (SUMO + automated) wall ms per simulated second
    wall_per_automated_step_ms: float | None = None
    collision_events: list = field(default_factory=list)

    def to_dict(self) -> dict[str, Any]:
        return finite_dict(self)


class PairCollisions:
    """SUMO's collision reports of every step, one event per crash: a pair of vehicles that collide
    again within ``COLLISION_MERGE_S`` of their last report counts once."""

    def __init__(self) -> None:
        self.events: list[dict] = []
        self._last: dict[frozenset, float] = {}

    def record(self, time_s: float, collisions) -> None:
        for c in collisions:
            pair = frozenset((c.collider, c.victim))
            t0 = self._last.get(pair)
            if t0 is None or time_s - t0 > COLLISION_MERGE_S:
                self.events.append({"time_s": round(time_s, 3), "collider": c.collider, "victim": c.victim,
                                    "type": c.type, "lane": c.lane})
            self._last[pair] = time_s


def _distinct_pairs(events: list[dict]) -> list[dict]:
    return distinct_crashes(events, key=lambda e: tuple(sorted(e["pair"])))


def _mean(values) -> float | None:
    vals = [v for v in values if v is not None and math.isfinite(v)]
    return round(float(np.mean(vals)), 3) if vals else None


def fleet_metrics(s: FleetSummary, out_dir: Path, vehicles, collisions: PairCollisions, chosen: set[str]) -> None:
    """Fill ``s`` from the automated vehicles' summaries (``vehicles``: (id, ``RunSummary``) pairs), the
    run's collisions and SUMO's outputs in ``out_dir``."""
    trips = read_all_tripinfos(out_dir / "tripinfo.xml")
    rows, own_crashes, av_ids = [], [], set()
    for vid, a in vehicles:
        av_ids.add(vid)
        trip = trips.get(vid)
        row = {"vehicle": vid, **{k: v for k, v in a.to_dict().items() if k not in ("collision_events", "scenario")}}
        row.update(sumo_duration_s=None if trip is None else trip.duration_s,
                   sumo_time_loss_s=None if trip is None else round(trip.time_loss_s, 2),
                   sumo_arrived=None if trip is None else trip.arrived)
        rows.append(row)
        own_crashes += [{"time_s": e["time_s"], "pair": frozenset((vid, e["other"]))} for e in a.collision_events
                        if e.get("check") == "own"]
    s.vehicles = rows
    s.automated = len(rows)
    s.automated_arrived = sum(1 for r in rows if r["arrived"])
    # crashes with an automated vehicle: SUMO's, our own check's (seen from both vehicles when both are
    # automated: one crash), and the two merged
    sumo_av = [dict(e, pair=frozenset((e["collider"], e["victim"]))) for e in collisions.events
               if e["collider"] in av_ids or e["victim"] in av_ids]
    s.collisions_sumo = len(sumo_av)
    s.collisions_own = len(_distinct_pairs(own_crashes))
    s.collisions = len(_distinct_pairs(sumo_av + own_crashes))
    s.traffic_collisions_sumo = len(collisions.events)
    s.collision_events = [{k: v for k, v in e.items() if k != "pair"} for e in sumo_av] + \
        [{"time_s": e["time_s"], "vehicles": sorted(e["pair"]), "check": "own"} for e in _distinct_pairs(own_crashes)]
    # the whole traffic, from tripinfo
    arrived = {vid: t for vid, t in trips.items() if t.arrived}
    s.vehicles_departed, s.vehicles_arrived = len(trips), len(arrived)
    s.vehicles_unfinished = len(trips) - len(arrived)
    if s.sim_time_s > 0:
        s.throughput_veh_per_h = round(len(arrived) * 3600.0 / s.sim_time_s, 1)
    group = chosen | av_ids
    for name, pick in (("", lambda v: True), ("_sumo_driven", lambda v: v not in group),
                       ("_automated", lambda v: v in group)):
        setattr(s, f"travel_time{name}_mean_s", _mean(t.duration_s for v, t in arrived.items() if pick(v)))
        setattr(s, f"delay{name}_mean_s", _mean(t.time_loss_s for v, t in arrived.items() if pick(v)))
    s.teleports = read_teleports(out_dir / "statistics.xml")
    conflicts = read_ssm_conflicts(out_dir / "ssm.xml")
    s.ssm_conflicts = len(conflicts)
    s.ssm_conflicts_automated = sum(1 for ego, foe, _ in conflicts if ego in group or foe in group)
    s.ssm_min_ttc_s = extreme((ttc for *_, ttc in conflicts), min)
    # the automated vehicles' own measures
    s.av_travel_time_mean_s = _mean(r["travel_time_s"] for r in rows)
    s.av_planning_time_p95_ms = extreme((r["planning_time_p95_ms"] for r in rows), max)
    s.av_max_lat_accel_mps2 = extreme((r["max_lat_accel_mps2"] for r in rows), max)
    s.av_min_turn_radius_m = extreme((r["min_turn_radius_m"] for r in rows), min)
    s.av_p95_abs_jerk_mps3 = extreme((r["p95_abs_jerk_mps3"] for r in rows), max)
    s.av_replans = sum(r["replans"] for r in rows)
    s.av_replans_failed = sum(r["replans_failed"] for r in rows)
    s.av_plans_time_capped = sum(r["plans_time_capped"] for r in rows)
    if s.sim_time_s > 0:
        s.wall_per_sim_s_ms = round((s.wall_sumo_step_s + s.wall_automated_s) * 1000.0 / s.sim_time_s, 3)
    if s.automated_steps:
        s.wall_per_automated_step_ms = round(s.wall_automated_s * 1000.0 / s.automated_steps, 4)
    _outcome(s, rows)


def _outcome(s: FleetSummary, rows: list[dict]) -> None:
    if s.outcome in ("error", "interrupted") and s.reason:
        return
    s.arrived = all(r["arrived"] for r in rows)
    failed = [r for r in rows if not r["arrived"]]
    if s.collisions:
        first = min(s.collision_events, key=lambda e: e["time_s"])
        who = first.get("vehicles") or [first.get("collider"), first.get("victim")]
        s.outcome = "collision"
        s.reason = f"{s.collisions} collision(s) with an automated vehicle, the first {' / '.join(who)} at " \
                   f"t={first['time_s']:g} s"
    elif failed:
        s.outcome = "incomplete"
        r = failed[0]
        s.reason = f"{len(failed)} of {len(rows)} automated vehicles did not arrive; {r['vehicle']}: {r['outcome']}" \
                   + (f" ({r['reason']})" if r["reason"] else "")
    else:
        s.outcome = "arrived"
        s.reason = "" if rows else "no vehicle was automated"
