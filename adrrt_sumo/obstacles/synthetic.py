"""Seeded synthetic worlds: random boxes in a corridor and the paper's six scenario layouts (each a
``PlanningProblem``; the same seed always gives the same world), and scripted traffic (an
``ObstacleSource`` of vehicles at constant speed) for the closed loop's stages without SUMO.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import replace
from types import MappingProxyType

import numpy as np
import shapely

from adrrt_sumo.geometry import box_corners
from adrrt_sumo.obstacles.drivable import DrivableArea
from adrrt_sumo.obstacles.obstacle_set import ObstacleSet, VehicleState
from adrrt_sumo.planning_problem import PlanningProblem

__all__ = ["corridor_world", "lane_change_problem", "PAPER_SCENARIOS", "paper_scenario", "ScriptedTraffic"]


def _place_boxes(rng, n, centres_fn, size_l, size_w, start, goal, clearance_m, rotate):
    boxes = []
    tries = 0
    while len(boxes) < n:
        tries += 1
        if tries > 200 * n:
            raise RuntimeError(f"could not place {n} boxes clear of start and goal")
        cx, cy = centres_fn()
        length, width = rng.uniform(*size_l), rng.uniform(*size_w)
        heading = rng.uniform(0, math.pi) if rotate else 0.0
        poly = box_corners(cx, cy, length, width, heading)
        shape = shapely.Polygon(poly)
        if shape.distance(shapely.Point(start)) <= clearance_m or shape.distance(shapely.Point(goal)) <= clearance_m:
            continue
        boxes.append(poly)
    return boxes


def corridor_world(n_boxes: int, seed: int, *, length_m: float = 200.0, width_m: float = 60.0,
                   robot_radius_m: float = 1.0) -> PlanningProblem:
    """A ``length_m`` x ``width_m`` corridor with ``n_boxes`` axis-aligned boxes of 4-12 m by 2-8 m
    (uniform centres), grown by ``robot_radius_m``; start and goal at the two ends, mid-width."""
    rng = np.random.default_rng(seed)
    start, goal = (2.0, width_m / 2), (length_m - 2.0, width_m / 2)
    boxes = _place_boxes(rng, n_boxes, lambda: (rng.uniform(0, length_m), rng.uniform(0, width_m)),
                         (4, 12), (2, 8), start, goal, robot_radius_m + 0.5, rotate=False)
    return PlanningProblem.create((0, 0, length_m, width_m), start, goal, boxes, robot_radius_m=robot_radius_m,
                                  name=f"corridor-{n_boxes}-seed{seed}")


# Paper scenarios (section 4): a 100 m x 100 m map, start at (5, 5), goal at (95, 95), square-ish
# obstacles of 2-6 m side (rotated at random), robot radius 0.5 m. Densities follow the text:
# (share of obstacles, centre of a Gaussian cluster along the start-goal diagonal in [0, 1], its spread).
MAP_M = 100.0
PAPER_SCENARIOS: dict[str, dict] = {
    "S1": {"n": 50, "text": "dense near the start", "clusters": [(0.8, 0.15, 0.08), (0.2, None, None)]},
    "S2": {"n": 50, "text": "sparse along the whole way", "clusters": [(1.0, None, None)]},
    "S3": {"n": 68, "text": "sparse", "clusters": [(1.0, None, None)]},
    "S4": {"n": 70, "text": "the whole region equally dense", "clusters": [(1.0, None, None)]},
    "S5": {"n": 80, "text": "dense in the middle", "clusters": [(0.8, 0.5, 0.09), (0.2, None, None)]},
    "S6": {"n": 85, "text": "dense near start, middle and destination",
           "clusters": [(0.3, 0.15, 0.07), (0.3, 0.5, 0.07), (0.3, 0.85, 0.07), (0.1, None, None)]},
    "S100": {"n": 100, "text": "100 obstacles, uniform (Table I's last row)", "clusters": [(1.0, None, None)]},
}


def paper_scenario(name: str, seed: int = 0) -> PlanningProblem:
    """One of the paper's scenario layouts (see ``PAPER_SCENARIOS``), seeded."""
    spec = PAPER_SCENARIOS[name]
    rng = np.random.default_rng(seed)
    start, goal = (5.0, 5.0), (95.0, 95.0)
    n = spec["n"]
    counts = [int(round(share * n)) for share, _, _ in spec["clusters"]]
    counts[-1] += n - sum(counts)
    boxes = []
    size = (2.0, 6.0)
    # S2/S3 are "sparse": smaller obstacles; S4 "equally dense": the standard size
    if name in ("S2", "S3"):
        size = (2.0, 4.0)
    for (share, centre, spread), count in zip(spec["clusters"], counts):
        if centre is None:
            fn = lambda: (rng.uniform(0, MAP_M), rng.uniform(0, MAP_M))  # noqa: E731
        else:
            def fn(c=centre, s=spread):
                t = rng.normal(c, s)
                base = np.array(start) + t * (np.array(goal) - np.array(start))
                off = rng.normal(0, s * MAP_M * 0.8, 2)
                return tuple(np.clip(base + off, 0, MAP_M))
        boxes += _place_boxes(rng, count, fn, size, size, start, goal, 1.5, rotate=True)
    return PlanningProblem.create((0, 0, MAP_M, MAP_M), start, goal, boxes, robot_radius_m=0.5,
                                  name=f"{name}: {spec['text']} (N={n})")


class ScriptedTraffic:
    """Vehicles that keep their heading and speed from their state at ``t0_s``; lights show fixed states.

    An ``ObstacleSource`` with no simulator behind it, for the maneuver and speed stages' tests.
    """

    def __init__(self, vehicles: list[VehicleState], *, drivable: DrivableArea | None = None,
                 signals: Mapping[str, str] | None = None, t0_s: float = 0.0) -> None:
        self._vehicles = tuple(vehicles)
        self._drivable = drivable
        self._signals = MappingProxyType(dict(signals or {}))
        self._t0 = t0_s

    def snapshot(self, time_s: float) -> ObstacleSet:
        dt = time_s - self._t0
        moved = tuple(replace(v, x_m=v.x_m + v.speed_mps * dt * math.cos(v.heading_rad),
                              y_m=v.y_m + v.speed_mps * dt * math.sin(v.heading_rad)) for v in self._vehicles)
        return ObstacleSet(time_s, moved, self._drivable, self._signals)


def lane_change_problem(seed: int, radius_m: float = 5.0) -> PlanningProblem:
    """A two-lane road (3.5 m lanes) with a stopped car in the start lane, drawn by ``seed``, for paths
    of turning radius ``radius_m`` or wider: move over, keep going (the kinematic tests and the planner
    regression use it)."""
    rng = np.random.default_rng(seed)
    car_x = rng.uniform(25.0, 35.0)
    car = [(car_x, -1.0), (car_x + 4.5, -1.0), (car_x + 4.5, 1.0), (car_x, 1.0)]
    road = [(-5.0, -1.75), (75.0, -1.75), (75.0, 5.25), (-5.0, 5.25)]
    return PlanningProblem.create((-5.0, -1.75, 75.0, 5.25), (0.0, 0.0), (65.0, 3.5), [car], robot_radius_m=1.2,
                                  guide=[(0.0, 0.0), (20.0, 0.0), (40.0, 3.5), (65.0, 3.5)], drivable=road,
                                  min_turn_radius_m=radius_m, start_heading_rad=0.0, goal_heading_rad=0.0)
