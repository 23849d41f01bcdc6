"""A closed-loop run's summary: what ``adrrt run`` writes to ``summary.json`` and a sweep stores as
one row (units in the names)."""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field
from typing import Any

__all__ = ["RunSummary", "finite_dict"]


@dataclass
class RunSummary:
    """What a run reports (units in the names). ``outcome``: arrived, timeout, blocked, collision, error,
    interrupted (Ctrl-C: the outputs hold the run so far)."""

    scenario: str
    driver: str
    seed: int
    ego_id: str = ""  # the driven vehicle's SUMO id (a taken-over vehicle of the demand, or our own "ego")
    # AD-RRT*'s parameters where they differ from the ``ours`` variant ("name=value, ..."; "" for ours)
    planner_params: str = ""
    outcome: str = "error"
    reason: str = ""
    arrived: bool = False
    travel_time_s: float | None = None
    distance_m: float = 0.0
    route_length_m: float = 0.0
    route_entry_m: float = 0.0  # where along its route it entered (a taken-over vehicle: where SUMO inserted it)
    lane_changes: int = 0
    turns_made: int = 0
    turns_on_route: int = 0
    collisions: int = 0  # distinct crashes: one seen by both checks counts once
    collisions_sumo: int = 0
    collisions_own: int = 0
    # gap to the leader and time to collision: SUMO's SSM device on the ego (the same for every driver;
    # TTC is recorded below SSM_TTC_S), and beside it our own per-step measure (leader on the path). Two
    # measures, in general of two pairs at two times: the gap is to the leader in the ego's lane, the
    # TTC over every conflict (following, merging, crossing); each names its foe, time and (TTC) kind
    min_gap_m: float | None = None
    min_ttc_s: float | None = None
    min_gap_leader: str | None = None
    min_gap_time_s: float | None = None
    min_ttc_foe: str | None = None
    min_ttc_time_s: float | None = None
    min_ttc_encounter: str | None = None  # SSM's type of that conflict: following, merging, crossing ...
    own_min_gap_m: float | None = None
    own_min_ttc_s: float | None = None
    # the smallest distance between the ego's box and another's in any direction (a car beside it while
    # it passes has a clearance but no gap along the lane), measured each step on the poses SUMO has, to
    # the vehicles within metrics.safety.CLEARANCE_RANGE_M; that vehicle and when
    own_min_clearance_m: float | None = None
    min_clearance_vehicle: str | None = None
    min_clearance_time_s: float | None = None
    ssm_conflicts: int | None = None
    ssm_max_drac_mps2: float | None = None
    ssm_min_pet_s: float | None = None
    # SUMO's tripinfo of the ego: whether it arrived (not vaporized), its routeLength and timeLoss; SUMO
    # 1.28 adds a lane's whole length to routeLength each time moveToXY puts the ego on another lane, so
    # for our planners sumo_distance_m (SUMO's odometer of the ego) is the distance SUMO saw it drive
    sumo_arrived: bool | None = None
    sumo_route_length_m: float | None = None
    sumo_time_loss_s: float | None = None
    sumo_distance_m: float | None = None
    replans: int = 0
    replans_by_clock: int = 0  # why replans started (decision.replan.ReplanReason): the rate's interval passed
    replans_by_blocked: int = 0  # a moving vehicle touched the committed path just ahead
    replans_by_new_conflict: int = 0  # (replan = "on-change") a vehicle newly in the way of the path ahead
    replans_by_short_reach: int = 0  # (replan = "on-change") the planned stretch ahead ran short
    replans_by_not_free: int = 0  # (replan = "on-change") a vehicle not followed in the way, yielded to, or braking (5 Hz)
    replans_failed: int = 0  # replans that kept the previous path, the sum of the five below (trajectory.replanner.PlanRejection)
    replans_no_free_region: int = 0  # the ego's surroundings held no drivable region containing it
    replans_blocked_ends: int = 0  # no free start and goal (a vehicle right there)
    replans_no_solution: int = 0  # the planner found no path within its budget
    replans_too_sharp: int = 0  # the smoothed plan bends tighter than the ego's minimum turning radius
    replans_too_late: int = 0  # the plan curves too soon for the ego to slow down comfortably (the old does not)
    plans_time_capped: int = 0  # plans ended by their time ceiling, not their sample cap: these depend on load
    planning_time_p50_ms: float | None = None
    planning_time_p95_ms: float | None = None
    planning_time_max_ms: float | None = None
    nodes_per_plan_mean: float | None = None
    path_cost_mean_m: float | None = None
    # driven, measured on the poses written to SUMO (SUMO's driver: read from it), the same for every
    # driver (``metrics.driven``); None when unmeasured
    max_lat_accel_mps2: float | None = None
    p95_lat_accel_mps2: float | None = None
    max_curvature_per_m: float | None = None
    min_turn_radius_m: float | None = None
    max_accel_mps2: float | None = None
    max_decel_mps2: float | None = None
    p95_abs_jerk_mps3: float | None = None
    max_abs_jerk_mps3: float | None = None
    # our planners: the route's stretches that turn tighter than the ego's minimum radius (said at the
    # start; the ego drives them at its radius, off the lane's centre), and the tracker's largest offset
    # from the path it followed
    tight_turns_on_route: int = 0
    tightest_route_radius_m: float | None = None
    max_tracking_error_m: float | None = None
    # SUMO's clock when the run began (a configuration's begin: fokr_bs_demo's is 54,000 s), and the time
    # simulated since then (a duration, not a clock reading: the clock reached begin_s + sim_time_s)
    begin_s: float = 0.0
    sim_time_s: float = 0.0
    wall_time_s: float = 0.0
    steps: int = 0
    ego_sim_time_s: float = 0.0
    ego_wall_time_s: float = 0.0
    vehicles_mean: float = 0.0
    # where the loop's wall time went after the ego's departure (s): SUMO's steps, reading the traffic
    # around the ego, replanning (target, local problem, plan, smoothing, stitching), collision and
    # blocking checks, speed control, the pose write-back, and the rest (bookkeeping)
    wall_sumo_step_s: float = 0.0
    wall_perception_s: float = 0.0
    wall_planning_s: float = 0.0
    wall_collision_check_s: float = 0.0
    wall_speed_control_s: float = 0.0
    wall_write_back_s: float = 0.0
    wall_other_s: float = 0.0
    collision_events: list = field(default_factory=list)

    def to_dict(self) -> dict[str, Any]:
        return finite_dict(self)


def finite_dict(summary) -> dict[str, Any]:
    """A summary dataclass as a dict for JSON: non-finite floats as None."""
    d = asdict(summary)
    for k, v in d.items():
        if isinstance(v, float) and not math.isfinite(v):
            d[k] = None
    return d
