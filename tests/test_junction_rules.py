"""SUMO's right of way at an unsignalised junction, rule by rule, without SUMO: plain ``VehicleState``
values and small link records (a cross of 3.2 m lanes: the major road W-E, the minor road S-N, each
approach 192.8 m to its line, the junction 14.4 m across)."""

import math

import numpy as np

from adrrt_sumo.decision.junction_links import FoeLink, JunctionLink
from adrrt_sumo.decision.junction_row import JunctionRightOfWay
from adrrt_sumo.decision.junction_rules import (JunctionParams, ego_clears_first, ego_times,
                                                gap_is_free, minor_command, yields_to_ego)
from adrrt_sumo.decision.right_of_way import ConflictParams, EgoOnPath, GeometricRightOfWay, Yield
from adrrt_sumo.lane_path import LanePath
from adrrt_sumo.obstacles.obstacle_set import VehicleState
from adrrt_sumo.trajectory.speed import LongitudinalController

P = JunctionParams()
LINE_M = 192.8  # every approach's stop line, on its lane and on the ego's reference
# the minor road's straight link, seen from the major road's straight one (it must yield) and back
MINOR_STRAIGHT = FoeLink("S_C_0", LINE_M, ((":C_7_0", 0.0),), 3.6, 7.6, 3.6, 7.6)
MAJOR_STRAIGHT = FoeLink("W_C_0", LINE_M, ((":C_10_0", 0.0),), 3.6, 7.6, 3.6, 7.6)
ON_MAJOR = JunctionLink("C", "M", LINE_M, LINE_M + 14.4, (MINOR_STRAIGHT,), ())
ON_MINOR = JunctionLink("C", "m", LINE_M, LINE_M + 14.4, (), (MAJOR_STRAIGHT,))
STOP_SIGN = JunctionLink("C", "s", LINE_M, LINE_M + 14.4, (), (MAJOR_STRAIGHT,))


def minor_car(to_line_m, speed_mps, accel_mps2=0.0, lane="S_C_0") -> VehicleState:
    """A car on the minor road going north (x = 1.6), its front ``to_line_m`` before the line at y = -7.2."""
    pos = LINE_M - to_line_m if lane == "S_C_0" else -to_line_m
    return VehicleState("minor", 1.6, -7.2 - to_line_m - 2.25, math.pi / 2, 4.5, 1.8, speed_mps, lane, pos, accel_mps2)


def major_car(to_line_m, speed_mps, accel_mps2=0.0) -> VehicleState:
    """A car on the major road going east (y = -1.6), its front ``to_line_m`` before its line at x = -7.2."""
    return VehicleState("major", -7.2 - to_line_m - 2.25, -1.6, 0.0, 4.5, 1.8, speed_mps, "W_C_0",
                        LINE_M - to_line_m, accel_mps2)


# the prioritized link: who yields to the ego ------------------------------------------------------------
def test_a_minor_car_that_can_still_stop_comfortably_for_its_line_yields():
    assert yields_to_ego(minor_car(40.0, 13.9), ON_MAJOR)  # needs 2.4 m/s^2
    assert yields_to_ego(minor_car(1.0, 0.0), ON_MAJOR)  # stands at its line


def test_a_minor_car_that_should_brake_by_now_yields_only_when_it_does():
    assert not yields_to_ego(minor_car(18.0, 13.9), ON_MAJOR)  # needs 5.4 m/s^2 and is not braking
    assert yields_to_ego(minor_car(18.0, 13.9, accel_mps2=-4.5), ON_MAJOR)  # SUMO's driver braking for it
    assert not yields_to_ego(minor_car(8.0, 13.9, accel_mps2=-4.5), ON_MAJOR)  # cannot stop any more
    # braking 1 m before its line at 4.8 m/s, it stops short of the ego's lane (SUMO's cars creep in)
    assert yields_to_ego(minor_car(1.0, 4.8, accel_mps2=-1.6), ON_MAJOR)
    assert not yields_to_ego(minor_car(1.0, 4.8), ON_MAJOR)


def test_a_minor_car_inside_the_junction_yields_only_short_of_the_conflict():
    creeping = minor_car(-0.2, 1.1, lane=":C_7_0")  # 0.2 m in, 3.4 m short of the ego's lane
    assert yields_to_ego(creeping, ON_MAJOR)
    assert not yields_to_ego(minor_car(-4.0, 5.0, lane=":C_7_0"), ON_MAJOR)  # in the conflict


def test_a_minor_car_that_goes_on_behind_the_ego_is_no_conflict_when_the_ego_clears_first():
    # SUMO's car stops braking 2.6 m before its line at 5.1 m/s: the ego, 2 m into the junction at
    # 13.9 m/s, leaves its path before it can get there; at 5 m/s it would not
    late = minor_car(2.6, 5.1)
    assert not yields_to_ego(late, ON_MAJOR)
    on_major = lambda v: EgoOnPath("ego", None, 0.0, v, 4.5, 1.8, 3.0)  # noqa: E731
    assert ego_clears_first(-2.0, on_major(13.9), late, ON_MAJOR)
    assert not ego_clears_first(-2.0, on_major(5.0), late, ON_MAJOR)


def test_a_minor_car_pulling_out_from_its_line_is_a_conflict():
    pulling_out = minor_car(0.5, 1.0, accel_mps2=2.0)
    assert not yields_to_ego(pulling_out, ON_MAJOR)
    on_major = EgoOnPath("ego", None, 0.0, 13.9, 4.5, 1.8, 3.0)
    assert not ego_clears_first(20.0, on_major, pulling_out, ON_MAJOR)  # it gets there in 2 s, the ego later


def test_a_car_on_a_lane_that_need_not_yield_is_not_exempt():
    assert not yields_to_ego(major_car(30.0, 13.9), ON_MAJOR)


# the minor link: when the ego may go -----------------------------------------------------------------
def test_the_ego_s_clearing_times_slow_to_the_approach_speed_then_accelerate():
    t_line, t_past = ego_times(100.0, 13.9, 13.9, (100.0 - P.visibility_m, 120.0))
    assert 100.0 / 13.9 < t_line < 100.0 / 3.0
    assert t_past - t_line < 20.0 / P.approach_speed_mps  # it accelerates after the visibility point
    assert ego_times(1.0, 0.0, 13.9, (1.0e4,)) == [math.inf]


def test_a_priority_foe_gap_needs_the_clearing_time_plus_the_margin():
    far, near = major_car(100.0, 13.9), major_car(30.0, 13.9)
    assert gap_is_free(100.0 + 3.6, far, 4.0, 1.0, 4.0)
    assert not gap_is_free(30.0 + 3.6, near, 4.0, 1.0, 4.0)
    # one that passes well before the ego arrives leaves the gap; slowing down, it might not
    assert gap_is_free(10.0, near, 4.0, 5.0, 8.0)
    assert not gap_is_free(10.0, major_car(10.0, 13.9, accel_mps2=-3.0), 4.0, 5.0, 8.0)


def ego(to_line_m, speed_mps) -> EgoOnPath:
    path = LanePath.from_points(np.array([(1.6, -200.0), (1.6, 200.0)]))
    s_route = LINE_M - to_line_m - 2.25
    return EgoOnPath("ego", path, s_route, speed_mps, 4.5, 1.8, 3.0, s_route)


def test_on_a_minor_link_the_ego_slows_towards_its_line_and_goes_when_clear():
    cmd, waits = minor_command(ON_MINOR, 60.0, ego(60.0, 13.9), 13.9, [], stopped=False)
    assert cmd.speed_mps == P.approach_speed_mps and math.isclose(cmd.gap_m, 60.0 - P.visibility_m)
    assert minor_command(ON_MINOR, 3.0, ego(3.0, 3.0), 13.9, [], stopped=False) == (None, frozenset())


def test_on_a_minor_link_the_ego_stops_at_its_line_for_a_priority_car_within_its_clearing_time():
    cmd, waits = minor_command(ON_MINOR, 20.0, ego(20.0, 8.0), 13.9, [major_car(60.0, 13.9)], stopped=False)
    assert cmd.speed_mps == 0.0 and math.isclose(cmd.gap_m, 20.0) and waits == {"major"}
    cmd, _ = minor_command(ON_MINOR, 20.0, ego(20.0, 8.0), 13.9, [major_car(150.0, 13.9)], stopped=False)
    assert cmd.speed_mps > 0.0  # far enough: only the approach


def test_past_its_line_or_too_fast_to_stop_the_ego_goes():
    near = [major_car(30.0, 13.9)]
    assert minor_command(ON_MINOR, -1.0, ego(-1.0, 5.0), 13.9, near, stopped=False) == (None, frozenset())
    assert minor_command(ON_MINOR, 5.0, ego(5.0, 13.9), 13.9, near, stopped=False)[0] is None


def test_at_a_stop_sign_the_ego_stops_first_even_on_an_empty_road():
    cmd, _ = minor_command(STOP_SIGN, 10.0, ego(10.0, 5.0), 13.9, [], stopped=False)
    assert cmd.speed_mps == 0.0
    assert minor_command(STOP_SIGN, 1.0, ego(1.0, 0.0), 13.9, [], stopped=True)[0] is None


# the policy: composition around the geometric rule ---------------------------------------------------
def test_the_policy_drops_a_yielding_minor_car_the_geometric_rule_would_brake_for():
    path = LanePath.from_points(np.array([(-200.0, -1.6), (200.0, -1.6)]))
    s = LINE_M - 10.0 - 2.25
    me = EgoOnPath("ego", path, s, 13.9, 4.5, 1.8, 3.0, s)
    minor = minor_car(12.0, 9.0, accel_mps2=-4.5)  # braking for its line, 12 m before it
    geometric = GeometricRightOfWay(lanes=None, params=ConflictParams(horizon_s=3.0))
    assert geometric.decide(me, [minor], set()).to == {"minor"}
    assert JunctionRightOfWay(geometric, (ON_MAJOR,)).decide(me, [minor], set()) == Yield()
    unseen = minor_car(12.0, 13.9)  # not braking: it may not have seen the ego
    assert JunctionRightOfWay(geometric, (ON_MAJOR,)).decide(me, [unseen], set()).to == {"minor"}


def test_the_policy_without_route_progress_or_links_is_the_geometric_rule():
    path = LanePath.from_points(np.array([(-200.0, -1.6), (200.0, -1.6)]))
    me = EgoOnPath("ego", path, 190.0, 13.9, 4.5, 1.8, 3.0)
    minor = minor_car(12.0, 9.0, accel_mps2=-4.5)
    geometric = GeometricRightOfWay(lanes=None)
    assert JunctionRightOfWay(geometric, (ON_MAJOR,)).decide(me, [minor], set()) == geometric.decide(me, [minor], set())


def test_the_speed_controller_slows_to_a_line_s_speed_late_and_stops_at_once():
    ctl = LongitudinalController(length_m=4.5, width_m=1.8, max_accel_mps2=2.0, comfort_decel_mps2=3.0,
                                 max_lat_accel_mps2=2.5)
    road = LanePath.from_points(np.array([(0.0, 0.0), (400.0, 0.0)]))
    free = ctl.accel(road, 10.0, 13.9, 13.9, [], math.inf, None, None)
    assert ctl.accel(road, 10.0, 13.9, 13.9, [], math.inf, None, None, line=(150.0, 3.0)) == free  # 0.6 m/s^2: not yet
    slow = ctl.accel(road, 10.0, 13.9, 13.9, [], math.inf, None, None, line=(40.0, 3.0))
    assert math.isclose(slow, (9.0 - 13.9 ** 2) / 80.0)
    stop = ctl.accel(road, 10.0, 13.9, 13.9, [], math.inf, None, None, line=(150.0, 0.0))
    assert math.isclose(stop, -13.9 ** 2 / (2 * 149.0))
