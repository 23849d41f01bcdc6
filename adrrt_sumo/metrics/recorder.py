"""Turns the facts of each step (where the ego is, its lane, gap and TTC, collisions, plans) into the
run's ``RunSummary`` and its ``trajectory.csv`` rows."""

from __future__ import annotations

import logging
import math
import time

import numpy as np

from adrrt_sumo.metrics.driven import driven_metrics
from adrrt_sumo.metrics.safety import CollisionLog
from adrrt_sumo.metrics.summary import RunSummary

__all__ = ["RunRecorder", "StageClock", "LANE_CHANGE_DWELL_S", "LaneChangeCounter", "lane_changes_at"]

log = logging.getLogger(__name__)

LANE_CHANGE_DWELL_S = 1.0  # a lane change counts once the ego has been this long in the new lane
COLLISION_MERGE_S = 1.0  # events with the same vehicle closer in time than this are one crash


def distinct_crashes(events: list[dict], merge_s: float = COLLISION_MERGE_S, key=lambda e: e["other"]) -> list[dict]:
    """One event per crash: events with the same ``key`` (the other vehicle; a fleet's: the pair) within
    ``merge_s`` of each other (SUMO's report and our overlap check of one crash, or a contact that
    flickers) count once, in time order.

    >>> len(distinct_crashes([{"time_s": 1.0, "other": "a"}, {"time_s": 1.1, "other": "a", "check": "own"},
    ...                       {"time_s": 5.0, "other": "a"}, {"time_s": 1.0, "other": "b"}]))
    3
    """
    out: list[dict] = []
    last: dict = {}
    for e in sorted(events, key=lambda e: (e["time_s"], key(e))):
        t0 = last.get(key(e))
        if t0 is None or e["time_s"] - t0 > merge_s:
            out.append(e)
        last[key(e)] = e["time_s"]
    return out


class LaneChangeCounter:
    """The run's definition of a lane change: the ego has been ``LANE_CHANGE_DWELL_S`` in another lane of
    the edge it was in (a swing into the next lane and back, or a lane change inside a junction, is
    not one). ``update`` takes each step's (edge, lane index), None inside a junction."""

    def __init__(self, step_length_s: float) -> None:
        self._dt = step_length_s
        self._step = -1
        self._lane: tuple[str, int] | None = None
        self._candidate: tuple[str, int] | None = None
        self._candidate_since = 0  # the step at which the ego entered the candidate lane
        self._candidate_steps = 0  # steps in it since (those inside a junction are not counted)
        self.count = 0

    def update(self, lane: tuple[str, int] | None) -> int | None:
        """This step's lane; the step number (0, 1, ... in calls) at which the ego entered the new lane
        when a lane change counts now, else None."""
        self._step += 1
        if lane is None:
            return None
        if lane == self._candidate:
            self._candidate_steps += 1
        else:
            self._candidate, self._candidate_since, self._candidate_steps = lane, self._step, 1
        if self._candidate_steps * self._dt < LANE_CHANGE_DWELL_S - 1e-9 or self._candidate == self._lane:
            return None
        changed = self._lane is not None and self._candidate[0] == self._lane[0]
        self._lane = self._candidate
        if changed:
            self.count += 1
            return self._candidate_since
        return None


def lane_changes_at(lanes, step_length_s: float) -> list[int]:
    """Indices of the steps at which the ego entered a lane it then changed into, as the summary counts
    lane changes (``LaneChangeCounter``), over a sequence of (edge, lane index) or None.

    >>> lane_changes_at([("a", 0)] * 10 + [("a", 1)] * 5 + [("a", 0)] * 10 + [("a", 1)] * 10, 0.1)
    [25]
    """
    counter = LaneChangeCounter(step_length_s)
    return [i for i in map(counter.update, lanes) if i is not None]


class StageClock:
    """Wall time per stage of the loop: ``lap(stage)`` books the time since the previous lap to
    ``stage`` (a ``RunSummary.wall_<stage>_s`` field)."""

    STAGES = ("sumo_step", "perception", "planning", "collision_check", "speed_control", "write_back", "other")

    def __init__(self) -> None:
        self.restart()

    def restart(self) -> None:
        self.totals_s = dict.fromkeys(self.STAGES, 0.0)
        self._last = time.perf_counter()

    def resume(self) -> None:
        """Start timing again from now, the time since the last lap booked nowhere (a fleet's other
        vehicles' turns)."""
        self._last = time.perf_counter()

    def lap(self, stage: str) -> None:
        now = time.perf_counter()
        self.totals_s[stage] += now - self._last
        self._last = now


class RunRecorder:
    """Fills ``summary`` as the run goes; ``finish`` writes the aggregates."""

    def __init__(self, summary: RunSummary, ego_id: str, step_length_s: float) -> None:
        self.summary = summary
        self.rows: list[dict] = []
        self.collisions = CollisionLog(ego_id)
        self._dt = step_length_s
        self._plan_times_s: list[float] = []
        self._plan_nodes: list[int] = []
        self._plan_costs_m: list[float] = []
        self._vehicle_sum = 0
        self._vehicle_steps = 0
        self._odometer_m = 0.0
        self._prev_xy: tuple[float, float] | None = None
        self._lane_changes = LaneChangeCounter(step_length_s)
        self._lane_rows: list[int] = []  # per ego_step call: the index its step's row gets
        self._min_gap_m = math.inf
        self._min_ttc_s = math.inf
        self._clearance: tuple[float, str] | None = None  # this step's, for its row
        self._depart_s: float | None = None
        self._depart_wall: float | None = None
        self.clock = StageClock()
        self._poses: list[tuple[float, float, float, float]] = []

    # per step ----------------------------------------------------------------------------------------------
    def tick(self, time_s: float) -> None:
        """A step that ended at SUMO's clock ``time_s``: the summary's time simulated since its ``begin_s``."""
        self.summary.sim_time_s = round(time_s - self.summary.begin_s, 3)
        self.summary.steps += 1

    def departed(self, time_s: float) -> None:
        log.info("ego departed at %.1f s", time_s)
        self._depart_s = time_s
        self._depart_wall = time.perf_counter()
        self.clock.restart()

    def sumo_step(self, time_s: float, collisions, vehicle_count: int) -> None:
        """SUMO's collision reports of this step and the number of vehicles in the network."""
        self.collisions.record_sumo(time_s, collisions)
        self._vehicle_sum += vehicle_count
        self._vehicle_steps += 1

    def own_overlaps(self, time_s: float, other_ids: list[str]) -> None:
        self.collisions.record_own(time_s, other_ids)

    def ego_step(self, xy: tuple[float, float], lane: tuple[str, int] | None, gap_m: float, ttc_s: float) -> None:
        """Where the ego is (centre or front bumper, the same every step), the (edge, lane index) it is
        in (None inside a junction), and its gap and TTC to the leader."""
        if self._prev_xy is not None:
            self._odometer_m += math.dist(self._prev_xy, xy)
        self._prev_xy = xy
        self._lane_rows.append(len(self.rows))
        entered = self._lane_changes.update(lane)
        if entered is not None:  # the row of the step it entered that lane says so (path.png marks those)
            self.summary.lane_changes += 1
            row = self._lane_rows[entered]
            if row < len(self.rows):
                self.rows[row]["lane_change"] = True
        self._min_gap_m, self._min_ttc_s = min(self._min_gap_m, gap_m), min(self._min_ttc_s, ttc_s)

    def clearance(self, time_s: float, nearest: tuple[float, str] | None) -> None:
        """This step's clearance (``metrics.safety.nearest_clearance``: metres to the nearest box, and
        whose; None when none is near), kept for the step's row and the run's minimum."""
        self._clearance = nearest
        s = self.summary
        if nearest is not None and (s.own_min_clearance_m is None or nearest[0] < s.own_min_clearance_m):
            s.own_min_clearance_m, s.min_clearance_vehicle = nearest
            s.min_clearance_time_s = round(time_s, 3)

    def pose(self, time_s: float, x_m: float, y_m: float, heading_rad: float) -> None:
        """The ego's centre pose as written to SUMO this step (unrounded; ``metrics.driven`` reads them)."""
        self._poses.append((time_s, x_m, y_m, heading_rad))

    def row(self, **values) -> None:
        """The step's row of trajectory.csv, with its clearance (empty when no vehicle is near)."""
        near = self._clearance
        self.rows.append({**values, "clearance_m": None if near is None else near[0],
                          "clearance_to": None if near is None else near[1], "lane_change": False})
        self._clearance = None

    # plans -------------------------------------------------------------------------------------------------
    def replan_started(self, reason) -> int:
        """Count a replan and why it started (a ``decision.replan.ReplanReason``); its number (1, 2, ...)."""
        self.summary.replans += 1
        name = f"replans_by_{reason.value}"
        setattr(self.summary, name, getattr(self.summary, name) + 1)
        return self.summary.replans

    def replanned(self, out) -> None:
        """What a replan (``trajectory.replanner.Replan``) spent and gave; one that keeps the previous path
        is counted by its ``PlanRejection`` (a ``RunSummary.replans_<value>`` field)."""
        if out.planned:
            self._plan_times_s.append(out.planning_time_s)
            self._plan_nodes.append(out.nodes)
            self.summary.plans_time_capped += bool(out.time_capped)
        if out.cost_m is not None:
            self._plan_costs_m.append(out.cost_m)
        if out.rejected is not None:
            self.summary.replans_failed += 1
            log.debug("t=%.1f s: replan keeps the previous path (%s)", self.summary.begin_s + self.summary.sim_time_s,
                      out.rejected.value)
            name = f"replans_{out.rejected.value}"
            setattr(self.summary, name, getattr(self.summary, name) + 1)

    # the end -----------------------------------------------------------------------------------------------
    def finish(self, now_s: float) -> RunSummary:
        s = self.summary
        log.info("run ended at %.1f s: %s %s", now_s, s.outcome, s.reason or "")
        if self._depart_s is not None and self._depart_wall is not None:
            s.ego_sim_time_s = round(now_s - self._depart_s, 3)
            s.ego_wall_time_s = round(time.perf_counter() - self._depart_wall, 3)
        for stage, total in self.clock.totals_s.items():
            setattr(s, f"wall_{stage}_s", round(total, 3))
        s.vehicles_mean = round(self._vehicle_sum / self._vehicle_steps, 1) if self._vehicle_steps else 0.0
        s.distance_m = round(self._odometer_m, 3)
        events = self.collisions
        s.collisions_sumo = len(events.sumo_events)
        s.collisions_own = len(events.own_events)
        s.collision_events = events.sumo_events + [dict(e, check="own") for e in events.own_events]
        crashes = distinct_crashes(s.collision_events)
        s.collisions = len(crashes)
        if crashes and s.outcome in ("arrived", "timeout", "blocked"):
            first = crashes[0]
            then = {"arrived": ", then arrived", "timeout": ", then timed out", "blocked": ", then stood still"}
            s.reason = (f"{len(crashes)} collision(s), the first with {first['other']} at t={first['time_s']:g} s"
                        f"{then[s.outcome]}{' (' + s.reason + ')' if s.reason else ''}")
            s.outcome = "collision"
        if self._poses:
            for name, value in driven_metrics(*np.asarray(self._poses).T).as_dict().items():
                setattr(s, name, value)
        s.own_min_gap_m = None if math.isinf(self._min_gap_m) else round(self._min_gap_m, 3)
        s.own_min_ttc_s = None if math.isinf(self._min_ttc_s) else round(self._min_ttc_s, 3)
        s.min_gap_m, s.min_ttc_s = s.own_min_gap_m, s.own_min_ttc_s  # until SUMO's SSM output is read
        if self._plan_times_s:
            pt = np.asarray(self._plan_times_s) * 1000
            s.planning_time_p50_ms = round(float(np.percentile(pt, 50)), 3)
            s.planning_time_p95_ms = round(float(np.percentile(pt, 95)), 3)
            s.planning_time_max_ms = round(float(pt.max()), 3)
        if self._plan_nodes:
            s.nodes_per_plan_mean = round(float(np.mean(self._plan_nodes)), 1)
        if self._plan_costs_m:
            s.path_cost_mean_m = round(float(np.mean(self._plan_costs_m)), 3)
        return s
