"""The closed loop's stages, each on its own and without a simulation: the path type's lane coordinates,
IDM and the speed controller, gap and TTC, the SUMO angle conversion, the drivable area of a hand-built
junction, the maneuver choice, the local problem and the run recorder."""

from __future__ import annotations

import math
import subprocess
import textwrap

import numpy as np
import pytest
import shapely

from adrrt_sumo.maneuver.corridor import RouteCorridor
from adrrt_sumo.maneuver.local_problem import NoLocalProblem, build_local_problem
from adrrt_sumo.maneuver.target import choose_target, local_guide
from adrrt_sumo.metrics.driven import driven_metrics
from adrrt_sumo.metrics.recorder import RunRecorder
from adrrt_sumo.metrics.safety import gap_and_ttc
from adrrt_sumo.metrics.summary import RunSummary
from adrrt_sumo.network.lane_graph import load_lane_graph
from adrrt_sumo.obstacles.drivable import DrivableArea
from adrrt_sumo.obstacles.obstacle_set import ObstacleSet, VehicleState
from adrrt_sumo.obstacles.synthetic import ScriptedTraffic
from adrrt_sumo.route.route import plan_route
from adrrt_sumo.route.snapping import parse_place
from adrrt_sumo.sim.ego import centre_to_sumo, sumo_to_centre
from adrrt_sumo.sumo_home import sumo_binary, sumo_environ
from adrrt_sumo.trajectory.track import PathTracker, TrackerParams
from adrrt_sumo.lane_path import LanePath, fillet
from adrrt_sumo.trajectory.speed import IDM, LongitudinalController
from adrrt_sumo.trajectory.stitch import stitch


def circle(radius_m: float, n: int = 400, turn_rad: float = math.pi) -> LanePath:
    """A counter-clockwise arc of ``radius_m`` around the origin, from (R, 0)."""
    a = np.linspace(0.0, turn_rad, n)
    return LanePath.from_points(np.column_stack([radius_m * np.cos(a), radius_m * np.sin(a)]))


# the path type ----------------------------------------------------------------------------------------------
def test_lane_coordinates_on_a_straight_line():
    p = LanePath.from_points([[0.0, 0.0], [50.0, 0.0], [100.0, 0.0]])
    assert p.length_m == 100.0
    assert p.position(30.0, 2.0) == pytest.approx((30.0, 2.0))
    assert p.position(30.0, -1.5) == pytest.approx((30.0, -1.5))
    assert p.local_coordinates(42.0, 3.0) == pytest.approx((42.0, 3.0))
    assert p.local_coordinates(42.0, -3.0) == pytest.approx((42.0, -3.0))
    assert p.heading_at(10.0) == pytest.approx(0.0)
    assert p.curvature_at(50.0) == pytest.approx(0.0)
    # beyond the ends: clamped
    assert p.position_at(-5.0) == (0.0, 0.0) and p.position_at(500.0) == (100.0, 0.0)


@pytest.mark.parametrize("radius", [8.0, 25.0, 120.0])
def test_lane_coordinates_on_a_circle(radius):
    p = circle(radius)
    assert p.length_m == pytest.approx(math.pi * radius, rel=1e-4)
    s = p.length_m / 2  # the top of the arc, heading west
    x, y = p.position_at(s)
    assert (x, y) == pytest.approx((0.0, radius), abs=1e-3 * radius)
    assert math.cos(p.heading_at(s) - math.pi) == pytest.approx(1.0, abs=1e-4)
    assert p.curvature_at(s) == pytest.approx(1.0 / radius, rel=0.01)
    # left of a counter-clockwise arc is towards the centre
    assert p.position(s, 1.0) == pytest.approx((0.0, radius - 1.0), abs=1e-3 * radius)
    for s_q, d_q in [(3.0, 0.7), (s, -2.0), (p.length_m - 4.0, 1.2)]:
        qx, qy = p.position(s_q, d_q)
        s_back, d_back = p.local_coordinates(qx, qy)
        assert s_back == pytest.approx(s_q, abs=0.02 * radius) and d_back == pytest.approx(d_q, abs=0.01)


@pytest.mark.parametrize("seed", range(5))
def test_fillet_rounds_every_corner_within_its_offset(seed):
    """Random polylines (segments 0.5-40 m, turns up to 120 degrees): the rounded one keeps the ends,
    stays within the offset of the polyline, passes within it of every corner, has no kink left, and
    turns a lone small kink between long segments at a radius the offset allows (not Chaikin's 10-25 m)."""
    rng = np.random.default_rng(seed)
    h, pts = 0.0, [np.zeros(2)]
    for _ in range(30):
        h += rng.uniform(-1, 1) * (math.radians(120) if rng.random() < 0.2 else math.radians(12))
        pts.append(pts[-1] + rng.uniform(0.5, 40.0) * np.array([math.cos(h), math.sin(h)]))
    pts = np.array(pts)
    out = fillet(pts, 0.3, step_m=0.05)
    assert np.allclose(out[0], pts[0]) and np.allclose(out[-1], pts[-1])
    line, rounded = shapely.LineString(pts), shapely.LineString(out)
    assert max(line.distance(shapely.Point(p)) for p in out) <= 0.3 + 1e-6
    assert max(rounded.distance(shapely.Point(p)) for p in pts) <= 0.3 + 0.01  # + the chords' sagitta
    path = LanePath.from_points(out)
    turns = np.abs((np.diff(path.heading_rad[:-1]) + math.pi) % (2 * math.pi) - math.pi)
    assert turns.max() < math.radians(8)  # arcs in 5 cm chords: no kink left
    kink = fillet(np.array([[0.0, 0.0], [40.0, 0.0], [80.0, 40.0 * math.tan(math.radians(8))]]), 0.3)
    # the 8-degree kink: tangents of R tan(4 deg) fit, R = 0.3 cos(4) / (1 - cos(4)) = 123 m
    assert 1.0 / LanePath.from_points(kink).driven_curvature_per_m.max() == pytest.approx(123.0, rel=0.02)


def test_piece_and_offset():
    p = LanePath.from_points([[0.0, 0.0], [100.0, 0.0]])
    piece = p.piece(20.0, 30.0)
    assert piece[0] == pytest.approx([20.0, 0.0]) and piece[-1] == pytest.approx([30.0, 0.0])
    shifted = p.offset(40.0, 60.0, 3.2, 10.0)
    assert shifted[0] == pytest.approx([30.0, 0.0])  # the ramp starts on the path
    mid = shifted[np.argmin(np.abs(shifted[:, 0] - 50.0))]
    assert mid == pytest.approx([50.0, 3.2])


def test_stitch_keeps_the_committed_stretch_and_joins_the_target():
    ref = LanePath.from_points([[0.0, 0.0], [200.0, 0.0]])
    plan_xy = np.array([[10.0, 0.0], [20.0, 1.5], [30.0, 3.2], [40.0, 3.2]])
    target = LanePath.from_points([[0.0, 3.2], [60.0, 3.2]])
    new = stitch(ref, 5.0, 10.0, plan_xy, (40.0, 3.2), target, ref)
    assert new.position_at(0.0) == pytest.approx((5.0, 0.0))
    assert new.position_at(5.0) == pytest.approx((10.0, 0.0), abs=0.05)
    assert new.xy[-1] == pytest.approx([200.0, 0.0])  # back on the reference after the target's end
    assert np.all(np.diff(new.s_m) > 0)


# longitudinal control -----------------------------------------------------------------------------------------
def test_idm_known_cases():
    idm = IDM(max_accel_mps2=2.0, comfort_decel_mps2=3.0)
    assert idm.accel(0.0, 10.0) == pytest.approx(2.0)  # standstill, free road
    assert idm.accel(10.0, 10.0) == pytest.approx(0.0)  # at the desired speed
    # equilibrium behind a leader at the same speed: s* = s0 + v T
    v = 10.0
    s_star = idm.min_gap_m + v * idm.time_headway_s
    assert idm.accel(v, 1e9, s_star, v) == pytest.approx(0.0, abs=1e-6)
    assert idm.accel(v, 1e9, s_star / 2, v) == pytest.approx(2.0 * (1 - 4), abs=1e-6)
    assert idm.accel(v, 10.0, 0.5, 0.0) == -idm.max_decel_mps2  # far too close: hardest braking


def _controller(**kw):
    args = dict(length_m=4.5, width_m=1.8, max_accel_mps2=2.0, comfort_decel_mps2=3.0, max_lat_accel_mps2=2.5)
    args.update(kw)
    return LongitudinalController(**args)


def test_curve_cap_on_a_circle():
    radius = 20.0
    p = circle(radius, turn_rad=2 * math.pi)
    cap = _controller().curve_cap(p, p.length_m / 2, 5.0)
    assert cap == pytest.approx(math.sqrt(2.5 * radius), rel=0.02)
    straight = LanePath.from_points([[0.0, 0.0], [300.0, 0.0]])
    assert _controller().curve_cap(straight, 10.0, 10.0) > 1000


def test_curve_ahead_is_braked_for():
    # 80 m straight, then a 15 m-radius bend: cap at the start is sqrt(v_curve^2 + 2 b d)
    bend = circle(15.0, turn_rad=math.pi / 2)
    pts = np.vstack([np.column_stack([np.linspace(15.0 + 0.0, 15.0, 2), np.linspace(-80.0, 0.0, 2)]), bend.xy[1:]])
    p = LanePath.from_points(pts)
    ctl = _controller()
    v_curve = math.sqrt(2.5 * 15.0)
    cap = ctl.curve_cap(p, 60.0, 13.0)  # 20 m before the bend
    assert cap < 13.0
    assert cap == pytest.approx(math.sqrt(v_curve ** 2 + 2 * 3.0 * 20.0), rel=0.08)


def test_red_light_and_leader():
    from adrrt_sumo.maneuver.corridor import StopLine

    p = LanePath.from_points([[0.0, 0.0], [300.0, 0.0]])
    ctl = _controller()
    stop = [StopLine(100.0, "J1", 2)]
    red = ObstacleSet(0.0, signals={"J1": "GGrG"})
    green = ObstacleSet(0.0, signals={"J1": "GGGG"})
    assert ctl.red_light_gap(stop, red, 50.0, 10.0) == pytest.approx(100.0 - 50.0 - 2.25)
    assert ctl.red_light_gap(stop, green, 50.0, 10.0) is None
    assert ctl.red_light_gap(stop, red, -100.0, 10.0) is None  # beyond the light range
    a_red = ctl.accel(p, 50.0, 10.0, 13.89, [], math.inf, None, ctl.red_light_gap(stop, red, 50.0, 10.0))
    assert a_red == pytest.approx(-10.0 ** 2 / (2 * (100.0 - 50.0 - 2.25 - 1.0)), rel=1e-6)
    # a slower leader 30 m ahead in the ego's lane, and one in the next lane (not a leader)
    vehicles = [VehicleState("lead", 80.0, 0.2, 0.0, 4.5, 1.8, 5.0), VehicleState("side", 70.0, 3.5, 0.0, 4.5, 1.8, 5.0)]
    leaders = ctl.leaders(p, 50.0, vehicles)
    assert [ld.id for ld in leaders] == ["lead"]
    gap, ttc = gap_and_ttc(50.0, 10.0, 4.5, leaders)
    assert gap == pytest.approx(30.0 - 4.5, abs=0.01) and ttc == pytest.approx(gap / 5.0, abs=0.01)
    assert ctl.accel(p, 50.0, 10.0, 13.89, leaders, gap, None, None) < 0


def test_gap_and_ttc_on_boxes_that_touch_and_that_open():
    from adrrt_sumo.trajectory.speed import Leader

    assert gap_and_ttc(0.0, 10.0, 4.0, []) == (math.inf, math.inf)
    touching = [Leader("a", 4.0, 4.0, 3.0)]
    assert gap_and_ttc(0.0, 10.0, 4.0, touching) == (0.0, 0.0)
    opening = [Leader("a", 20.0, 4.0, 12.0)]
    assert gap_and_ttc(0.0, 10.0, 4.0, opening) == (16.0, math.inf)


def test_tracker_speed_keeps_its_limits_and_jerk_bound():
    p = TrackerParams(max_jerk_mps3=4.0)
    f = PathTracker(LanePath.from_points([[0.0, 0.0], [10.0, 0.0]]), (0.0, 0.0, 0.0), 5.0, p)
    accels = []
    for _ in range(20):
        f.advance(100.0, 0.1, 6.0)
        accels.append(f.accel_mps2)
    assert f.speed_mps == 6.0
    rising = np.diff([0.0, *accels])[:5]  # before the speed cap cuts the acceleration
    assert rising == pytest.approx([0.4] * 5)  # the jerk bound, never a jump to the asked 100 m/s2
    for _ in range(200):
        f.advance(-1.0, 0.1, 6.0)
    assert f.speed_mps == 0.0
    # past the path's end (the destination, reached at speed) it drives straight on, never stops short
    g = PathTracker(LanePath.from_points([[0.0, 0.0], [10.0, 0.0]]), (0.0, 0.0, 0.0), 8.0, p)
    for _ in range(30):
        g.advance(0.0, 0.1, 8.0)
    x, y, h = g.pose()
    assert x == pytest.approx(24.0) and abs(y) < 1e-9 and h == 0.0


@pytest.mark.parametrize("corner_deg", [30, 90, 135])
def test_tracker_poses_never_turn_tighter_than_the_ego_can(corner_deg):
    """A path with a kink (no car can drive it): the written poses turn at 1 / min_turn_radius_m at most,
    the heading never jumps, and the ego ends back on the path."""
    a = math.radians(corner_deg)
    path = LanePath.from_points([[0.0, 0.0], [30.0, 0.0], [30.0 + 100 * math.cos(a), 100 * math.sin(a)]])
    p = TrackerParams(min_turn_radius_m=5.0, max_lat_accel_mps2=2.5)
    f = PathTracker(path, (0.0, 0.0, 0.0), 3.0, p)
    poses = [f.pose()]
    for _ in range(330):  # 99 m: about 60 m past the corner, before the path's end
        f.advance(0.0, 0.1, 3.0)
        poses.append(f.pose())
    t = np.arange(len(poses)) * 0.1
    x, y, h = np.array(poses).T
    m = driven_metrics(t, x, y, h)
    assert m.max_curvature_per_m <= 1 / 5.0 * 1.001  # measured on chords: an arc reads a hair sharper
    assert np.abs(np.diff(np.unwrap(h))).max() <= 3.0 * 0.1 / 5.0 * 1.01  # v dt / R per step
    assert abs(f.lateral_error_m) < 0.05 and 80.0 < f.s_m < path.length_m


def test_tracker_closes_an_offset_without_exceeding_the_lateral_bound():
    path = LanePath.from_points([[0.0, 0.0], [200.0, 0.0]])
    f = PathTracker(path, (0.0, 1.5, 0.2), 10.0, TrackerParams(max_lat_accel_mps2=2.5))
    poses = [f.pose()]
    for _ in range(120):
        f.advance(0.0, 0.1, 10.0)
        poses.append(f.pose())
    x, y, h = np.array(poses).T
    m = driven_metrics(np.arange(len(poses)) * 0.1, x, y, h)
    assert m.max_lat_accel_mps2 <= 2.5 * 1.01
    assert abs(f.lateral_error_m) < 0.05


@pytest.mark.parametrize("speed", [3.0, 5.0])
def test_a_turn_replanned_every_step_is_driven_on_its_curvature_not_on_feedback_alone(speed):
    """A left turn of 15 m radius replanned every step as the loop does (``stitch``: the committed stretch
    from the ego on, then the plan, resampled at 1 m from the ego): the tracker turns by the curvature of
    the stretch each step drives. Sampled at the step's middle, it read 0 whenever that point fell
    between two vertices' spans, as it did on every new path here, and the ego ran wide on feedback
    alone (1.4 m in fkk_in's double left turn at gneJ21)."""
    radius, dt = 15.0, 0.2
    arc = circle(radius, n=300, turn_rad=math.pi / 2)
    f = PathTracker(arc, (radius, 0.0, math.pi / 2), speed)
    f.curvature_per_m = 1.0 / radius  # already turning (the steering rate would make its first metres wide)
    worst = 0.0
    s_on_arc = 0.0
    while s_on_arc < 0.8 * arc.length_m:
        s_on_arc, _ = arc.local_coordinates(f.x_m, f.y_m)
        plan = arc.piece(s_on_arc + speed * 0.3, s_on_arc + 25.0)
        f.commit(stitch(f.path, f.s_m, f.s_m + speed * 0.3, plan, plan[-1], arc, arc))
        f.advance(0.0, dt, speed)
        worst = max(worst, abs(math.hypot(f.x_m, f.y_m) - radius))
    assert worst < 0.25, worst


# the SUMO boundary --------------------------------------------------------------------------------------------
@pytest.mark.parametrize("seed", range(5))
def test_angle_conversion_both_ways(seed):
    rng = np.random.default_rng(seed)
    for _ in range(200):
        cx, cy = rng.uniform(-1e3, 1e3, 2)
        h = rng.uniform(-math.pi, math.pi)
        length = rng.uniform(2.0, 18.0)
        fx, fy, angle = centre_to_sumo(cx, cy, h, length)
        assert 0.0 <= angle < 360.0
        bx, by, bh = sumo_to_centre(fx, fy, angle, length)
        assert (bx, by) == pytest.approx((cx, cy), abs=1e-9)
        assert math.cos(bh - h) == pytest.approx(1.0, abs=1e-12)
    # SUMO's convention: 0 degrees is north, 90 east, clockwise
    assert centre_to_sumo(0.0, 0.0, math.pi / 2, 4.0) == pytest.approx((0.0, 2.0, 0.0))
    assert centre_to_sumo(0.0, 0.0, -math.pi / 2, 4.0)[2] == pytest.approx(180.0)
    assert centre_to_sumo(0.0, 0.0, math.pi, 4.0)[2] == pytest.approx(270.0)


# the drivable area of a hand-built junction ------------------------------------------------------------------
@pytest.fixture(scope="module")
def cross_net(tmp_path_factory):
    """A four-arm junction (two lanes each way), built with netconvert from plain XML."""
    d = tmp_path_factory.mktemp("cross")
    (d / "n.nod.xml").write_text(textwrap.dedent("""\
        <nodes>
          <node id="C" x="0" y="0" type="priority"/>
          <node id="W" x="-150" y="0"/><node id="E" x="150" y="0"/>
          <node id="S" x="0" y="-150"/><node id="N" x="0" y="150"/>
        </nodes>"""))
    edges = "".join(f'<edge id="{a}{b}" from="{a}" to="{b}" numLanes="2" speed="13.89"/>'
                    for a, b in [("W", "C"), ("C", "W"), ("E", "C"), ("C", "E"), ("S", "C"), ("C", "S"),
                                 ("N", "C"), ("C", "N")])
    (d / "n.edg.xml").write_text(f"<edges>{edges}</edges>")
    net = d / "cross.net.xml"
    subprocess.run([str(sumo_binary("netconvert")), "-n", str(d / "n.nod.xml"), "-e", str(d / "n.edg.xml"),
                    "-o", str(net), "--no-turnarounds", "true", "--offset.disable-normalization", "true"], check=True, capture_output=True, env=sumo_environ())
    return net


def test_drivable_area_of_a_left_turn(cross_net):
    g = load_lane_graph(cross_net)
    route = plan_route(g, parse_place("WC"), parse_place("CN"))
    assert route.edges == ("WC", "CN")
    area = DrivableArea(g, route.edges)
    assert area.contains(-100.0, -1.6) and area.contains(-100.0, -4.8)  # both lanes towards the junction
    assert area.contains(1.6, 100.0)  # the road it turns into
    assert area.contains(-1.0, 0.0)  # inside the junction, on the turn
    assert not area.contains(-100.0, 1.6)  # the oncoming lanes
    assert not area.contains(100.0, -1.6) and not area.contains(1.6, -100.0)  # the other arms
    assert not area.contains(-12.0, 12.0)  # the junction's corner, off every lane


# the maneuver choice ----------------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def arterial():
    g = load_lane_graph("arterial")
    route = plan_route(g, parse_place("W_J1_0"), parse_place("J1_J2"))
    return g, RouteCorridor.from_route(g, route), DrivableArea(g, route.edges)


def car(vid: str, x: float, y: float, speed: float, lane: str = "") -> VehicleState:
    return VehicleState(vid, x, y, 0.0, 4.5, 1.8, speed, lane)


def test_slow_leader_is_passed_when_the_next_lane_is_free(arterial):
    g, corridor, drivable = arterial
    # lane 0 of W_J1 lies at y = 242, lane 1 at 245.2 (both eastbound)
    stopped = car("stopped", 150.0, 242.0, 0.0, "W_J1_0")
    world = ScriptedTraffic([stopped], drivable=drivable).snapshot(0.0)
    target = choose_target(corridor, world, 110.0, 35.0, 4.5)
    assert target.passing and target.goal_s_m is None
    s, d = corridor.reference.local_coordinates(150.0, 245.2)
    assert abs(target.path.local_coordinates(150.0, 245.2)[1]) < 0.3  # the pass runs in lane 1 at the leader
    assert target.path.local_coordinates(150.0, 242.0)[1] < -2.5


def test_slow_leader_is_followed_when_the_next_lane_is_busy(arterial):
    g, corridor, drivable = arterial
    stopped = car("stopped", 150.0, 242.0, 0.0, "W_J1_0")
    busy = [stopped, car("beside", 150.0, 245.2, 12.0, "W_J1_1"), car("left", 150.0, 248.4, 12.0, "W_J1_2")]
    world = ObstacleSet(0.0, tuple(busy), drivable)
    target = choose_target(corridor, world, 110.0, 35.0, 4.5)
    assert not target.passing
    assert target.goal_s_m == pytest.approx(150.0 - 2.25 - 2.25 - 4.0, abs=0.5)  # short of the leader
    # a fast leader is no reason to pass
    fast = ObstacleSet(0.0, (car("fast", 150.0, 242.0, 13.0, "W_J1_0"),), drivable)
    assert choose_target(corridor, fast, 110.0, 35.0, 4.5).goal_s_m == pytest.approx(145.0)


def test_local_problem_around_traffic(arterial):
    g, corridor, drivable = arterial
    world = ObstacleSet(0.0, (car("stopped", 150.0, 242.0, 0.0, "W_J1_0"),), drivable)
    target = choose_target(corridor, world, 110.0, 35.0, 4.5)
    start = (*corridor.reference.position_at(110.0), 0.0)
    guide = local_guide(target, corridor, 110.0, start[:2], 35.0)
    problem = build_local_problem(start, guide, world, g, 4.5, 1.8)
    assert problem.start == pytest.approx(start[:2])
    assert problem.goal == pytest.approx(tuple(guide[-1]))
    assert len(problem.obstacles) >= 1
    assert not problem.point_free((150.0, 242.0))  # the stopped car
    assert not problem.point_free((150.0, 239.0))  # off the road (the kerb of lane 0)
    # a car sitting on the start: no free start, even with the goal pulled back
    blocked = ObstacleSet(0.0, (car("on-me", start[0], start[1], 0.0, "W_J1_0"),), drivable)
    with pytest.raises(NoLocalProblem) as err:
        build_local_problem(start, guide, blocked, g, 4.5, 1.8)
    assert err.value.reason == "blocked_ends"


def test_scripted_traffic_moves_at_constant_speed():
    src = ScriptedTraffic([car("a", 0.0, 0.0, 10.0)], signals={"J": "r"})
    later = src.snapshot(2.5)
    assert later.vehicles[0].x_m == pytest.approx(25.0) and later.signal("J", 0) == "r"
    assert later.signal("J", 5) == "G" and later.signal("unknown", 0) == "G"


# the recorder -----------------------------------------------------------------------------------------------
def test_recorder_counts_a_lane_change_after_its_dwell_time():
    rec = RunRecorder(RunSummary("s", "ad-rrt-star", 1), "ego", 0.1)
    for k in range(20):
        rec.ego_step((k * 1.0, 0.0), ("E", 0), 10.0, math.inf)
    for k in range(5):  # 0.5 s in lane 1: not yet a lane change
        rec.ego_step((20.0 + k, 3.0), ("E", 1), 5.0, 2.0)
    assert rec.summary.lane_changes == 0
    for k in range(10):
        rec.ego_step((25.0 + k, 3.0), ("E", 1), 8.0, math.inf)
    for k in range(20):  # a new edge's lane is no lane change
        rec.ego_step((35.0 + k, 3.0), ("F", 0), 8.0, math.inf)
    s = rec.finish(10.0)
    assert s.lane_changes == 1
    assert s.min_gap_m == 5.0 and s.min_ttc_s == 2.0
    assert s.distance_m == pytest.approx(19 + math.hypot(1, 3) + 4 + 1 + 9 + 1 + 19, abs=1e-3)


def test_scripted_routes_are_xml_whatever_the_ids(tmp_path):
    import xml.etree.ElementTree as ET

    from adrrt_sumo.scenario import EgoSpec, Scenario, ScriptedVehicle
    from adrrt_sumo.sim.routes_xml import write_scripted_routes

    odd = ScriptedVehicle('a&b"<c>', ("E1", "E2"), stop_pos_m=10.0, stop_lane=1)
    path = tmp_path / "r.rou.xml"
    write_scripted_routes(Scenario("s", "grid", EgoSpec("A", "B"), vehicles=(odd,)), path)
    root = ET.parse(path).getroot()
    veh = root.find("vehicle")
    assert veh.get("id") == 'a&b"<c>' and veh.get("type") == 'scripted_a&b"<c>'
    assert veh.find("route").get("edges") == "E1 E2" and veh.find("stop").get("lane") == "E1_1"
    assert [t.get("id") for t in root.findall("vType")] == ["ego_type", "ego_idm", 'scripted_a&b"<c>']
    idm = root.find("vType[@id='ego_idm']")  # the baseline's ego follows with our controller's IDM
    assert idm.get("carFollowModel") == "IDM" and float(idm.get("decel")) == EgoSpec("A", "B").comfort_decel_mps2


# metrics: how the ego was driven, from its poses ------------------------------------------------------------
def test_driven_metrics_on_a_circle_and_a_braking_straight():
    from adrrt_sumo.metrics.driven import driven_metrics

    t = np.arange(0, 20, 0.1)
    radius, v = 20.0, 8.0
    phi = v * t / radius
    m = driven_metrics(t, radius * np.cos(phi), radius * np.sin(phi), phi + np.pi / 2)
    assert m.max_lat_accel_mps2 == pytest.approx(v * v / radius, rel=0.01)
    assert m.p95_lat_accel_mps2 == pytest.approx(v * v / radius, rel=0.01)
    assert m.min_turn_radius_m == pytest.approx(radius, rel=0.01)
    assert m.max_abs_jerk_mps3 == pytest.approx(0.0, abs=1e-6) and m.max_decel_mps2 == pytest.approx(0.0, abs=1e-6)
    # braking at 3 m/s2 from 15 m/s on a straight, then standing
    s = np.where(t < 5, 15 * t - 1.5 * t * t, 15 * 5 - 1.5 * 25)
    m = driven_metrics(t, s, np.zeros_like(t), np.zeros_like(t))
    assert m.max_decel_mps2 == pytest.approx(3.0, rel=0.02) and m.max_accel_mps2 == pytest.approx(0.0, abs=1e-6)
    assert m.min_turn_radius_m is None and m.max_lat_accel_mps2 == pytest.approx(0.0, abs=1e-9)
    # the brake released at once: differences of step speeds spread the 3 m/s2 over two 0.1 s steps
    assert m.max_abs_jerk_mps3 == pytest.approx(3.0 / 0.2, rel=0.05)
    assert driven_metrics([0.0, 0.1], [0, 1], [0, 0], [0, 0]).max_lat_accel_mps2 is None  # too few poses


def test_driven_curvature_is_what_the_follower_turns_through():
    radius = 12.0
    phi = np.linspace(0, np.pi / 2, 60)
    arc = LanePath.from_points(np.column_stack([radius * np.cos(phi), radius * np.sin(phi)]))
    assert np.median(arc.driven_curvature_per_m[1:-1]) == pytest.approx(1 / radius, rel=0.01)
    # a kink: 90 degrees between a 1 m and a 5 m segment is turned through within the shorter half-pair
    kink = LanePath.from_points([[0.0, 0.0], [5.0, 0.0], [6.0, 0.0], [6.0, 5.0]])
    assert kink.driven_curvature_per_m[2] == pytest.approx((np.pi / 2) / 1.0)
    assert kink.driven_curvature_per_m[2] > kink.curvature_per_m[2]
    # and the follower's poses turn at that rate
    s = np.linspace(5.0, 7.0, 2001)
    h = np.unwrap(kink.poses_at(s)[:, 2])
    assert np.max(np.abs(np.diff(h) / np.diff(s))) == pytest.approx(kink.driven_curvature_per_m[2], rel=0.01)


def test_a_swing_into_the_next_lane_and_back_is_not_a_lane_change():
    """The summary's definition (1 s in another lane of the same edge), which path.png marks: a swing
    into lane 1 for 0.5 s after a tight turn is not counted, nor a lane index inside a junction."""
    from adrrt_sumo.metrics.recorder import lane_changes_at

    lanes = [("a", 0)] * 20 + [("a", 1)] * 5 + [("a", 0)] * 20 + [None] * 10 + [("b", 1)] * 20 + [("b", 0)] * 10
    assert lane_changes_at(lanes, 0.1) == [75]
    assert lane_changes_at(lanes, 0.2) == [20, 25, 75]  # at 0.2 s a step, five steps are a second


@pytest.mark.parametrize("speed, command", [(10.0, -9.0), (5.0, -6.0), (3.0, -2.0), (13.0, -3.0)])
def test_a_stop_keeps_the_jerk_bound_on_the_poses(speed, command):
    """Braking to a standstill eases off the brake in time: the jerk stays within the emergency bound
    (20 m/s3) to the end, on the tracker's own acceleration and as measured on its poses (a stop used to
    end 4.7 m/s2 of braking within one step: 41 m/s3, 24 on the demo's poses)."""
    from adrrt_sumo.lane_path import LanePath
    from adrrt_sumo.metrics.driven import driven_metrics

    f = PathTracker(LanePath.from_points([[0.0, 0.0], [300.0, 0.0]]), (0.0, 0.0, 0.0), speed)
    poses, accel = [f.pose()], [f.accel_mps2]
    for _ in range(200):
        f.advance(command, 0.1, 20.0)
        poses.append(f.pose())
        accel.append(f.accel_mps2)
    assert f.speed_mps == pytest.approx(0.0, abs=1e-9)
    assert np.abs(np.diff(accel)).max() / 0.1 <= 20.0 + 1e-6
    x, y, _ = np.array(poses).T
    assert driven_metrics(np.arange(len(x)) * 0.1, x, y).max_abs_jerk_mps3 <= 20.0 + 1e-6


def test_an_emergency_brake_comes_off_as_fast_as_it_went_on():
    """Braking at 8 m/s2 from 14 m/s, then asked to speed up again at 3.5 m/s: the brake is released at
    the emergency jerk bound (20 m/s3), so the ego keeps moving. Released at the comfort bound (4 m/s3:
    2 s from -8 to 0) it stopped dead where the command had long asked for +2.5 m/s2 (fkk_in's 4_right.5,
    a lane jog in its first junction)."""
    from adrrt_sumo.lane_path import LanePath

    f = PathTracker(LanePath.from_points([[0.0, 0.0], [300.0, 0.0]]), (0.0, 0.0, 0.0), 14.0)
    while f.speed_mps > 4.0:  # to 3.6 m/s
        f.advance(-8.0, 0.2, 20.0)
    assert f.accel_mps2 == pytest.approx(-8.0)
    speeds, accel = [], [f.accel_mps2]
    for _ in range(15):
        f.advance(2.5, 0.2, 20.0)
        speeds.append(f.speed_mps)
        accel.append(f.accel_mps2)
    assert min(speeds) > 2.5 and speeds[-1] > speeds[0]  # at the comfort bound: 0 within 0.6 s
    assert np.abs(np.diff(accel)).max() / 0.2 <= 20.0 + 1e-6  # within the emergency bound
    assert np.diff(accel)[-5:].max() / 0.2 <= 4.0 + 1e-6  # speeding up again: the comfort bound
