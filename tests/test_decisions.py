"""The driver's decision seams without SUMO: right of way (crossing, merging, following, behind the ego,
beside it, the fleet's tie-break and its independence of the vehicles' order), the replan trigger, and the
step snapshot as a plain, small message."""

import dataclasses
import math
import pickle

import numpy as np
import pytest
import shapely

from adrrt_sumo.decision.replan import ClockOrBlocked, OnChange, ReplanReason
from adrrt_sumo.decision.right_of_way import EgoOnPath, FleetRightOfWay, GeometricRightOfWay, Yield, YieldLedger
from adrrt_sumo.lane_path import LanePath
from adrrt_sumo.trajectory.replanner import PlanRejection
from adrrt_sumo.metrics.summary import RunSummary
from adrrt_sumo.obstacles.obstacle_set import VehicleState
from adrrt_sumo.obstacles.snapshot import StepSnapshot

EAST = LanePath.from_points(np.array([(-50.0, 0.0), (100.0, 0.0)]))
NORTH_AT_15 = LanePath.from_points(np.array([(15.0, -60.0), (15.0, 60.0)]))


def ego_on(path: LanePath, xy=(0.0, 0.0), speed_mps=10.0, vid="ego") -> EgoOnPath:
    s, _ = path.local_coordinates(*xy)
    return EgoOnPath(vid, path, s, speed_mps, 4.5, 1.8, 3.0)


def car(vid, x, y, heading_rad, speed_mps) -> VehicleState:
    return VehicleState(vid, x, y, heading_rad, 4.5, 1.8, speed_mps)


RULE = GeometricRightOfWay(lanes=None)


def test_a_car_crossing_the_path_ahead_is_yielded_to_short_of_where_it_crosses():
    y = RULE.decide(ego_on(EAST), [car("c", 20.0, -10.0, math.pi / 2, 8.0)], set())
    assert y.to == {"c"}
    # it crosses at x = 20 (1.8 m wide, plus half the ego's width): the ego's front (x = 2.25) stops short
    assert 20.0 - 2.25 - 2.0 < y.gap_m < 20.0 - 2.25


def test_a_car_merging_into_the_path_ahead_is_yielded_to():
    y = RULE.decide(ego_on(EAST), [car("m", 15.0, 3.5, -0.3, 10.0)], set())
    assert y.to == {"m"} and y.gap_m is not None
    # it goes the ego's way: kept behind as a leader at its speed along the path, a crossing car at none
    assert y.gap_speed_mps == pytest.approx(10.0 * math.cos(0.3), abs=1e-6)
    crossing = RULE.decide(ego_on(EAST), [car("c", 20.0, -10.0, math.pi / 2, 8.0)], set())
    assert abs(crossing.gap_speed_mps) < 1e-6


def test_a_car_cutting_in_ahead_is_followed_not_braked_for_as_if_it_stood_at_the_point():
    """A10KW veh_mw406, seed 4: a truck in the next lane, 48 m ahead and at the ego's speed, was predicted
    to cut in; the ego braked at 8 m/s2 as if a car stood where the truck would enter its path."""
    from adrrt_sumo.trajectory.speed import LongitudinalController

    speed = LongitudinalController(length_m=4.5, width_m=1.8, max_accel_mps2=2.6, comfort_decel_mps2=4.5,
                                   max_lat_accel_mps2=2.5)
    ego = ego_on(EAST, speed_mps=23.4)
    y = RULE.decide(ego, [car("truck", 40.0, 3.0, -0.12, 22.0)], set())
    assert y.to == {"truck"} and y.gap_speed_mps > 20.0
    a = speed.accel(EAST, ego.s_m, 23.4, 27.8, [], math.inf, y.gap_m, None, conflict_speed_mps=y.gap_speed_mps)
    stood = speed.accel(EAST, ego.s_m, 23.4, 27.8, [], math.inf, y.gap_m, None)
    assert a > -1.0 and stood <= -7.9


def walker(vid, x, y, heading_rad, speed_mps=1.3) -> VehicleState:
    return VehicleState(vid, x, y, heading_rad, 0.215, 0.478, speed_mps, kind="pedestrian")


def test_a_pedestrian_stepping_towards_the_path_is_yielded_to_one_walking_beside_it_or_standing_is_not():
    # 4 m beside the path, walking towards it at 1.3 m/s: it is on the path within 3 s (a car's 1.5 s
    # horizon would not show it coming)
    towards = RULE.decide(ego_on(EAST), [walker("person:a", 25.0, 4.0, -math.pi / 2)], set())
    assert towards.to == {"person:a"} and 25.0 - 2.25 - 1.5 < towards.gap_m < 25.0 - 2.25
    along = RULE.decide(ego_on(EAST), [walker("person:b", 25.0, 2.5, 0.0), walker("person:c", 25.0, 2.0, -math.pi / 2, 0.0)], set())
    assert along.to == frozenset()
    # it walks straight on, whatever lane SUMO names (a walking area's outline is no path to follow)
    class Lanes:  # a walking area's "centre line" that turns away: a car on it would follow it
        @staticmethod
        def line_of(lane_id):
            return shapely.LineString([(-1.0, 0.0), (1.0, 0.0), (1.0, 5.0)])

    w = dataclasses.replace(walker("person:d", 0.0, 0.0, 0.0), lane_id=":C_w0_0")
    assert w.predicted(3.0, Lanes()).equals(w.predicted(3.0, None))
    assert not dataclasses.replace(w, kind="vehicle").predicted(3.0, Lanes()).equals(w.predicted(3.0, None))


def test_a_pedestrian_on_the_reference_ahead_is_waited_for_never_passed():
    from adrrt_sumo.maneuver.target import slow_leader

    class Straight:  # the corridor's reference and speed limit, all slow_leader reads
        reference = EAST
        speed_limit_at = staticmethod(lambda s: 13.9)

    start = 50.0  # the ego at x = 0
    assert slow_leader(Straight(), [car("c", 30.0, 0.0, 0.0, 0.0)], start)[1].id == "c"
    assert slow_leader(Straight(), [walker("person:a", 30.0, 0.0, math.pi / 2, 0.0)], start) is None


def test_a_leader_is_followed_not_yielded_to_but_the_same_car_unfollowed_is_a_conflict():
    ahead = car("l", 20.0, 0.0, 0.0, 5.0)
    assert RULE.decide(ego_on(EAST), [ahead], {"l"}) == Yield()
    assert RULE.decide(ego_on(EAST), [ahead], set()).to == {"l"}


def test_a_car_behind_the_ego_must_yield_to_it():
    assert RULE.decide(ego_on(EAST), [car("b", -10.0, 0.0, 0.0, 15.0)], set()) == Yield()


# the path moves from y = 0 into the lane at y = 3.2 between x = 10 and x = 30
INTO_LEFT_LANE = LanePath.from_points(np.array([(-50.0, 0.0), (10.0, 0.0), (30.0, 3.2), (100.0, 3.2)]))


def test_a_car_closing_in_from_behind_in_the_lane_the_path_moves_into_is_waited_for():
    """A lane change with a faster car 6 m behind in the target lane: it cannot follow the ego (its safe
    gap at 16 against 11 m/s is 31 m), so the ego yields to it (A10KW's veh_mw361 cut in ahead of such a
    car and was hit). With the gap it needs, or no faster than the ego far enough back, or behind the ego
    in its own lane, it lets the ego in."""
    ego = ego_on(INTO_LEFT_LANE, speed_mps=11.0)
    fast = car("f", -8.75, 3.2, 0.0, 16.0)  # its front 6 m behind the ego's rear
    y = RULE.decide(ego, [fast], set())
    assert y.to == {"f"} and y.gap_m is not None and y.gap_m < 25.0
    room = car("r", -35.0, 3.2, 0.0, 16.0)  # 32.25 m behind: room to follow
    slow = car("s", -18.0, 3.2, 0.0, 9.0)  # slower, 15 m behind
    follower = car("b", -8.75, 0.0, 0.0, 16.0)  # in the ego's own lane
    assert RULE.decide(ego, [room, slow, follower], set()) == Yield()
    assert RULE.decide(ego_on(EAST, speed_mps=11.0), [fast], set()) == Yield()  # a path staying in its lane


def test_a_car_beside_in_its_own_lane_or_far_away_is_no_conflict():
    beside = car("n", 10.0, 3.5, 0.0, 10.0)
    far = car("f", 90.0, -10.0, math.pi / 2, 8.0)  # crosses, but beyond the ego's reach
    assert RULE.decide(ego_on(EAST), [beside, far], set()) == Yield()


def test_an_empty_road_and_the_path_s_end_give_no_conflict():
    assert RULE.decide(ego_on(EAST), [], set()) == Yield()
    assert RULE.decide(ego_on(EAST, xy=(100.0, 0.0)), [car("c", 101.0, -5.0, math.pi / 2, 8.0)], set()) == Yield()


def _fleet_step(ledger: YieldLedger, order: list[str]) -> dict[str, Yield]:
    """One fleet step: A drives east from (0, 0), B north on x = 15 from (15, -15); each sees the other."""
    a, b = ego_on(EAST, (0.0, 0.0), 8.0, "A"), ego_on(NORTH_AT_15, (15.0, -15.0), 8.0, "B")
    states = {"A": car("A", 0.0, 0.0, 0.0, 8.0), "B": car("B", 15.0, -15.0, math.pi / 2, 8.0)}
    egos = {"A": (a, [states["B"]]), "B": (b, [states["A"]])}
    rule = FleetRightOfWay(RULE, ledger)
    out = {}
    for vid in order:
        ego, others = egos[vid]
        out[vid] = rule.decide(ego, others, set())
        ledger.record(vid, out[vid].to)
    ledger.commit()
    return out


@pytest.mark.parametrize("order", [["A", "B"], ["B", "A"]])
def test_two_automated_vehicles_yielding_to_each_other_the_earlier_departed_goes_whatever_the_order(order):
    ledger = YieldLedger(rank={"A": 0, "B": 1})
    first = _fleet_step(ledger, order)
    assert first["A"].to == {"B"} and first["B"].to == {"A"}  # each sees the other on its path
    second = _fleet_step(ledger, order)
    assert second["A"] == Yield()  # B gave way to it, and A departed first
    assert second["B"].to == {"A"}  # B keeps yielding
    third = _fleet_step(ledger, order)
    assert third == second


def test_a_vehicle_that_left_the_fleet_no_longer_gives_way():
    ledger = YieldLedger(rank={"A": 0, "B": 1})
    ledger.record("B", frozenset({"A"}))
    ledger.commit()
    assert ledger.gives_way("B", "A") and not ledger.gives_way("A", "B")
    ledger.leave("B")
    assert ledger.gives_way("B", "A")  # until the step's end
    ledger.commit()
    assert not ledger.gives_way("B", "A")
    assert not ledger.gives_way("X", "A")  # not automated: never


TRIGGER = ClockOrBlocked(replan_hz=5.0, step_s=0.1, width_m=1.8)


def test_the_clock_replans_at_its_rate_and_never_twice_in_a_step():
    path = EAST
    assert TRIGGER.due(1.0, 0.8, path, 50.0, (0.0, 0.0), []) is ReplanReason.CLOCK
    assert TRIGGER.due(0.9, 0.8, path, 50.0, (0.0, 0.0), []) is None
    moving = car("m", 10.0, 0.0, math.pi, 5.0)
    assert TRIGGER.due(0.85, 0.8, path, 50.0, (0.0, 0.0), [moving]) is None  # within the step of the last plan


def test_a_moving_car_on_the_path_just_ahead_blocks_it_a_stopped_or_distant_one_does_not():
    s0 = 50.0  # the ego at x = 0 on EAST
    assert TRIGGER.due(0.95, 0.8, EAST, s0, (0.0, 0.0), [car("m", 10.0, 0.0, math.pi, 5.0)]) is ReplanReason.BLOCKED
    assert TRIGGER.due(0.95, 0.8, EAST, s0, (0.0, 0.0), [car("s", 10.0, 0.0, math.pi, 0.0)]) is None
    assert TRIGGER.due(0.95, 0.8, EAST, s0, (0.0, 0.0), [car("f", 10.0, 8.0, math.pi, 5.0)]) is None  # beside
    assert TRIGGER.due(0.95, 0.8, EAST, s0, (-40.0, 0.0), [car("d", 10.0, 0.0, math.pi, 5.0)]) is None  # 50 m off


def test_on_change_replans_at_once_for_a_vehicle_newly_in_the_way_a_parked_one_is_never_in_it():
    trig = OnChange(lookahead_m=35.0, step_s=0.1, width_m=1.8)
    s0, ego = 50.0, (0.0, 0.0)
    assert trig.due(0.1, 0.0, EAST, s0, ego, [], 10.0) is None  # nothing changed
    parked = car("p", 0.0, -6.0, math.pi / 2, 0.0)  # stands beside the path: never in the way
    assert trig.due(0.3, 0.0, EAST, s0, ego, [parked], 10.0) is None
    crossing = car("x", 12.0, -6.0, math.pi / 2, 8.0)  # beside the path now, on it within a second
    assert trig.due(0.4, 0.3, EAST, s0, ego, [crossing, parked], 10.0) is ReplanReason.NEW_CONFLICT
    assert trig.due(0.5, 0.4, EAST, s0 + 1.0, ego, [crossing, parked], 10.0) is None  # planned for a step ago
    assert trig.due(0.55, 0.5, EAST, s0 + 2.0, ego, [car("y", 8.0, 0.0, 0.0, 0.0)], 10.0) is None  # same step


def test_on_change_replans_when_the_planned_stretch_runs_short_or_the_interval_passed():
    trig = OnChange(lookahead_m=35.0, step_s=0.1, width_m=1.8)
    assert trig.due(0.1, 0.0, EAST, 10.0, (0.0, 0.0), [], 13.9) is None  # 35 m planned ahead
    # at 13.9 m/s it needs 13.9^2 / 9 + 5 = 26.5 m: 9 m on, 26 m are left
    assert trig.due(0.7, 0.0, EAST, 19.0, (0.0, 0.0), [], 13.9) is ReplanReason.SHORT_REACH
    slow = OnChange(lookahead_m=35.0, step_s=0.1, width_m=1.8)
    assert slow.due(0.1, 0.0, EAST, 10.0, (0.0, 0.0), [], 2.0) is None
    assert slow.due(0.9, 0.0, EAST, 12.0, (0.0, 0.0), [], 2.0) is None
    assert slow.due(1.0, 0.0, EAST, 12.0, (0.0, 0.0), [], 2.0) is ReplanReason.CLOCK


def test_on_change_replans_at_the_clocks_rate_while_the_path_is_not_free_or_the_ego_brakes():
    trig = OnChange(lookahead_m=35.0, step_s=0.1, width_m=1.8)
    merging = car("m", 14.0, -1.5, 0.3, 3.0)  # a slow car beside the path, moving onto it
    follow = car("f", 20.0, 0.0, 0.0, 10.0)  # a leader on the path ahead
    assert trig.due(0.1, 0.0, EAST, 50.0, (0.0, 0.0), [merging, follow], 10.0) is ReplanReason.NEW_CONFLICT
    # both stay in the way: the leader is followed (no replan for it), the other is not
    assert trig.due(0.2, 0.1, EAST, 51.0, (0.0, 0.0), [merging, follow], 10.0, leader_ids=frozenset({"f"})) is None
    assert trig.due(0.3, 0.1, EAST, 52.0, (0.0, 0.0), [merging, follow], 10.0,
                    leader_ids=frozenset({"f"})) is ReplanReason.NOT_FREE
    assert trig.due(0.4, 0.3, EAST, 53.0, (0.0, 0.0), [], 10.0, yielding_to=frozenset({"x"})) is None  # 0.1 s on
    assert trig.due(0.5, 0.3, EAST, 54.0, (0.0, 0.0), [], 10.0, yielding_to=frozenset({"x"})) is ReplanReason.NOT_FREE
    assert trig.due(0.7, 0.5, EAST, 55.0, (0.0, 0.0), [], 10.0, accel_mps2=-2.0) is ReplanReason.NOT_FREE
    assert trig.due(0.9, 0.7, EAST, 56.0, (0.0, 0.0), [], 10.0, accel_mps2=-0.2) is None


def test_every_reason_and_rejection_has_its_counter_in_the_summary():
    fields = RunSummary.__dataclass_fields__
    assert all(f"replans_by_{r.value}" in fields for r in ReplanReason)
    assert all(f"replans_{r.value}" in fields for r in PlanRejection)


def test_a_step_snapshot_is_a_small_plain_message():
    vehicles = {f"v{i}": VehicleState(f"v{i}", float(i), 2.0 * i, 0.1 * i, 4.5, 1.8, 10.0, f"e{i}_0", 3.0)
                for i in range(60)}
    for v in vehicles.values():  # a prediction caches the lanes it was asked about: not part of the message
        v.__dict__["_lane_cache"] = (object(), None, 0.0, 0.0)
    snap = StepSnapshot(12.5, vehicles, {"ego": ("v3", "v1")}, frozenset({"ego"}), {"J1": "GGrr"})
    data = pickle.dumps(snap)
    back = pickle.loads(data)
    assert [v.id for v in back.around("ego")] == ["v3", "v1"]
    assert back.around("v1") == ()
    assert back.vehicles["v7"] == vehicles["v7"] and "_lane_cache" not in back.vehicles["v7"].__dict__
    assert len(data) < 150 * 60  # ~100 bytes a vehicle
    obstacles = back.obstacles_for("ego", None, ("J1", "J9"))
    assert obstacles.signal("J1", 2) == "r" and obstacles.signal("J9", 0) == "G"  # unknown light: go
    assert [v.id for v in obstacles.vehicles] == ["v3", "v1"]
