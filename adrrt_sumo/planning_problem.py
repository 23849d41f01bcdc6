"""A 2D planning problem (frozen) and its JSON file format.

JSON format
-----------
::

    {
      "bounds": [xmin, ymin, xmax, ymax],          # metres; the robot's centre stays inside
      "start": [x, y],
      "goal": [x, y],
      "obstacles": [[[x, y], [x, y], ...], ...],   # simple polygons (>= 3 vertices), any orientation
      "robot_radius_m": 1.0,                       # optional, default 0: obstacles are grown by it
      "goal_tolerance_m": 2.0,                     # optional, default 2: how near a tree node must come
      "guide": [[x, y], ...],                      # optional global path (e.g. the route's reference path)
      "drivable": [[x, y], ...],                   # optional outer ring of the drivable area
      "name": "S1",                                # optional
      "min_turn_radius_m": 5.0,                    # optional: plan curves of at least this radius
      "start_heading_rad": 0.0,                    # with min_turn_radius_m: headings (CCW from east)
      "goal_heading_rad": 1.57
    }

Without ``min_turn_radius_m`` a problem is a point robot's (a path is a polyline, as in the paper's
Table I); with it, planners connect poses by curves of bounded curvature (Dubins curves) that leave the
start at ``start_heading_rad`` and reach the goal at ``goal_heading_rad``.

Obstacles are grown by ``robot_radius_m`` with mitred corners (a box grows into a box), which contains the
exact Minkowski sum with the robot's disc; the grown polygons are *the* obstacles for every planner, the
collision checker and the optimum oracle alike. A drivable area shrinks by the radius.
"""

from __future__ import annotations

import json
import math
import numbers
import os
from dataclasses import dataclass, field, replace
from functools import cached_property
from typing import Any

import numpy as np
import shapely
from shapely.validation import explain_validity

from adrrt_sumo.files import write_text_atomic
from adrrt_sumo.errors import InvalidProblem, ProblemFileError

__all__ = ["PlanningProblem", "load_problem", "save_problem", "problem_from_dict", "problem_to_dict"]

DEFAULT_GOAL_TOLERANCE_M = 2.0


def _point(value: Any, what: str) -> tuple[float, float]:
    try:
        x, y = (_number(v, what) for v in value)
    except (TypeError, ValueError):
        raise InvalidProblem(f"{what} must be [x, y], got {value!r:.80}") from None
    if not (math.isfinite(x) and math.isfinite(y)):
        raise InvalidProblem(f"{what} has a non-finite coordinate: {value!r}")
    return (x, y)


def _number(value: Any, what: str) -> float:
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise InvalidProblem(f"{what} must be a number, got {value!r:.60}")
    try:
        return float(value)
    except OverflowError:
        raise InvalidProblem(f"{what} is too large: {str(value)[:20]}...") from None


def _ring(value: Any, what: str, min_points: int) -> tuple[tuple[float, float], ...]:
    if isinstance(value, np.ndarray) and value.dtype.kind == "f" and value.ndim == 2 and value.shape[1] == 2 \
            and len(value) >= min_points and np.isfinite(value).all():
        return tuple(map(tuple, value.tolist()))  # already numbers, finite: nothing to say about each point
    if not isinstance(value, (list, tuple)) or len(value) < min_points:
        raise InvalidProblem(f"{what} needs at least {min_points} [x, y] points, got {value!r:.80}")
    return tuple(_point(p, f"{what} point {i}") for i, p in enumerate(value))


MAX_EXTENT_M = 1.0e6  # the collision checker's limit: a side of the map (1,000 km)
MAX_COORDINATE_M = 1.0e9  # beyond this, metre-scale geometry loses its precision in doubles


def check_extent(bounds) -> None:
    """Raise ``InvalidProblem`` for bounds the collision checker cannot represent exactly."""
    xmin, ymin, xmax, ymax = bounds
    if max(abs(v) for v in bounds) > MAX_COORDINATE_M:
        raise InvalidProblem(f"bounds {list(bounds)} lie too far from the origin: the collision checker takes "
                             f"coordinates up to {MAX_COORDINATE_M:g} m")
    if xmax - xmin > MAX_EXTENT_M or ymax - ymin > MAX_EXTENT_M:
        raise InvalidProblem(f"bounds {list(bounds)} span {max(xmax - xmin, ymax - ymin):g} m: the collision "
                             f"checker takes at most {MAX_EXTENT_M:g} m a side")


@dataclass(frozen=True, eq=False)
class PlanningProblem:
    """Start, goal and free space of a 2D path-planning problem (metres).

    Construct with ``PlanningProblem.create`` (validates). ``grown_obstacles`` are the obstacles the
    planners must avoid (grown by the robot radius); ``free_space`` is the drivable region (bounds,
    intersected with the shrunken drivable area) minus them.
    """

    bounds: tuple[float, float, float, float]
    start: tuple[float, float]
    goal: tuple[float, float]
    obstacles: tuple[tuple[tuple[float, float], ...], ...] = ()
    robot_radius_m: float = 0.0
    goal_tolerance_m: float = DEFAULT_GOAL_TOLERANCE_M
    guide: tuple[tuple[float, float], ...] | None = None
    drivable: tuple[tuple[float, float], ...] | None = None
    name: str = ""
    min_turn_radius_m: float | None = None
    start_heading_rad: float | None = None
    goal_heading_rad: float | None = None
    _grown: tuple[shapely.Polygon, ...] = field(default=(), repr=False)

    @classmethod
    def create(
        cls,
        bounds,
        start,
        goal,
        obstacles=(),
        *,
        robot_radius_m: float = 0.0,
        goal_tolerance_m: float = DEFAULT_GOAL_TOLERANCE_M,
        guide=None,
        drivable=None,
        name: str = "",
        check_ends: bool = True,
        min_turn_radius_m: float | None = None,
        start_heading_rad: float | None = None,
        goal_heading_rad: float | None = None,
    ) -> PlanningProblem:
        """Validate and build. Raises ``InvalidProblem`` naming the bad value; with ``check_ends=False``
        start and goal may lie outside the free space (see ``ends_free`` and ``with_goal``)."""
        try:
            b = tuple(float(v) for v in bounds)
        except (TypeError, ValueError, OverflowError):
            raise InvalidProblem(f"bounds must be [xmin, ymin, xmax, ymax], got {bounds!r}") from None
        if len(b) != 4 or not all(math.isfinite(v) for v in b):
            raise InvalidProblem(f"bounds must be 4 finite numbers [xmin, ymin, xmax, ymax], got {bounds!r}")
        if not (b[0] < b[2] and b[1] < b[3]):
            raise InvalidProblem(f"bounds {list(b)} are empty: need xmin < xmax and ymin < ymax")
        check_extent(b)
        radius = _number(robot_radius_m, "robot_radius_m")
        tol = _number(goal_tolerance_m, "goal_tolerance_m")
        if not (math.isfinite(radius) and radius >= 0):
            raise InvalidProblem(f"robot_radius_m must be finite and >= 0, got {robot_radius_m!r}")
        if not (math.isfinite(tol) and tol >= 0):
            raise InvalidProblem(f"goal_tolerance_m must be finite and >= 0, got {goal_tolerance_m!r}")
        s = _point(start, "start")
        g = _point(goal, "goal")
        polys = []
        grown = []
        for i, ob in enumerate(obstacles):
            ring = _ring(ob, f"obstacle {i}", 3)
            poly = shapely.Polygon(ring)
            if poly.area <= 1e-6:  # a polygon with more area than this has points off any one line
                pts = np.asarray(ring)
                if np.linalg.matrix_rank(pts - pts.mean(axis=0), tol=1e-9) < 2:
                    raise InvalidProblem(f"obstacle {i} is degenerate (all its points on one line)")
            if not poly.is_valid:
                raise InvalidProblem(f"obstacle {i} is not a simple polygon: {explain_validity(poly)}")
            if poly.area <= 1e-12:
                raise InvalidProblem(f"obstacle {i} is degenerate (zero area)")
            polys.append(ring)
            grown.append(shapely.buffer(poly, radius, join_style="mitre", mitre_limit=2.0) if radius > 0
                         else shapely.orient_polygons(poly))
        gd = _ring(guide, "guide", 2) if guide is not None else None
        dr = None
        if drivable is not None:
            dr = _ring(drivable, "drivable", 3)
            dpoly = shapely.Polygon(dr)
            if not dpoly.is_valid or dpoly.area <= 0:
                raise InvalidProblem(f"drivable area is not a simple polygon: {explain_validity(dpoly)}")
        turn = None
        heads = [None, None]
        if min_turn_radius_m is not None:
            turn = _number(min_turn_radius_m, "min_turn_radius_m")
            if not (math.isfinite(turn) and turn > 0):
                raise InvalidProblem(f"min_turn_radius_m must be finite and > 0, got {min_turn_radius_m!r}")
            for i, (what, v) in enumerate((("start_heading_rad", start_heading_rad),
                                           ("goal_heading_rad", goal_heading_rad))):
                if v is None:
                    raise InvalidProblem(f"{what} is needed with min_turn_radius_m")
                heads[i] = _number(v, what)
                if not math.isfinite(heads[i]):
                    raise InvalidProblem(f"{what} must be finite, got {v!r}")
        elif start_heading_rad is not None or goal_heading_rad is not None:
            raise InvalidProblem("start_heading_rad and goal_heading_rad need min_turn_radius_m")
        problem = cls(b, s, g, tuple(polys), radius, tol, gd, dr, str(name), turn, heads[0], heads[1],
                      tuple(grown))
        if check_ends:
            problem._check_free("start", s)
            problem._check_free("goal", g)
        return problem

    def _check_free(self, what: str, p: tuple[float, float]) -> None:
        if not self.point_free(p):
            where = "outside the bounds or drivable area" if not self.point_in_space(p) else "inside an obstacle"
            raise InvalidProblem(f"{what} {list(p)} is {where}")

    def with_goal(self, goal, guide=None, goal_heading_rad: float | None = None) -> PlanningProblem:
        """The same problem towards another goal (and guide, and goal heading); the obstacles are not
        grown again. Raises ``InvalidProblem`` when the goal is not free."""
        g = _point(goal, "goal")
        gd = _ring(guide, "guide", 2) if guide is not None else None
        heading = self.goal_heading_rad if goal_heading_rad is None else float(goal_heading_rad)
        problem = replace(self, goal=g, guide=gd, goal_heading_rad=heading)
        for name in ("space", "free_space", "free_area_m2"):  # they do not depend on the goal
            if name in self.__dict__:
                problem.__dict__[name] = self.__dict__[name]
        problem._check_free("goal", g)
        return problem

    @property
    def grown_obstacles(self) -> tuple[shapely.Polygon, ...]:
        return self._grown

    @cached_property
    def space(self) -> shapely.Polygon:
        """The region the robot's centre may occupy, before obstacles: bounds, cut by the drivable area."""
        box = shapely.box(*self.bounds)
        if self.drivable is None:
            return box
        shrunk = shapely.Polygon(self.drivable).buffer(-self.robot_radius_m) if self.robot_radius_m else \
            shapely.Polygon(self.drivable)
        return shapely.intersection(box, shrunk)

    @cached_property
    def free_space(self) -> shapely.Geometry:
        if not self._grown:
            return self.space
        return shapely.difference(self.space, shapely.union_all(self._grown))

    @cached_property
    def free_area_m2(self) -> float:
        return float(self.free_space.area)

    def point_in_space(self, p) -> bool:
        return bool(shapely.covers(self.space, shapely.Point(p)))

    def point_free(self, p) -> bool:
        """True when ``p`` lies in the space and in no grown obstacle's interior or boundary."""
        pt = shapely.Point(p)
        return self.point_in_space(p) and not any(shapely.intersects(g, pt) for g in self._grown)

    @property
    def kinematic(self) -> bool:
        """Whether paths must be curves of bounded curvature between headed poses."""
        return self.min_turn_radius_m is not None

    @property
    def straight_line_m(self) -> float:
        return math.dist(self.start, self.goal)


def problem_from_dict(data: Any, source: str = "problem") -> PlanningProblem:
    """Build from the JSON structure; errors name ``source`` and the key at fault."""
    if not isinstance(data, dict):
        raise ProblemFileError(f"{source}: the top level must be a JSON object")
    missing = [k for k in ("bounds", "start", "goal") if k not in data]
    if missing:
        raise ProblemFileError(f"{source}: missing key(s) {', '.join(missing)}")
    known = {"bounds", "start", "goal", "obstacles", "robot_radius_m", "goal_tolerance_m", "guide", "drivable",
             "name", "min_turn_radius_m", "start_heading_rad", "goal_heading_rad"}
    unknown = sorted(set(data) - known)
    if unknown:
        raise ProblemFileError(f"{source}: unknown key(s) {', '.join(unknown)}")
    obstacles = data.get("obstacles", [])
    if not isinstance(obstacles, list):
        raise ProblemFileError(f"{source}: obstacles must be a list of polygons")
    try:
        return PlanningProblem.create(
            data["bounds"], data["start"], data["goal"], obstacles,
            robot_radius_m=data.get("robot_radius_m", 0.0), goal_tolerance_m=data.get("goal_tolerance_m",
                                                                                     DEFAULT_GOAL_TOLERANCE_M),
            guide=data.get("guide"), drivable=data.get("drivable"), name=data.get("name", ""),
            min_turn_radius_m=data.get("min_turn_radius_m"), start_heading_rad=data.get("start_heading_rad"),
            goal_heading_rad=data.get("goal_heading_rad"),
        )
    except InvalidProblem as exc:
        raise InvalidProblem(f"{source}: {exc.message}") from None


def problem_to_dict(problem: PlanningProblem) -> dict[str, Any]:
    out: dict[str, Any] = {
        "name": problem.name,
        "bounds": list(problem.bounds),
        "start": list(problem.start),
        "goal": list(problem.goal),
        "robot_radius_m": problem.robot_radius_m,
        "goal_tolerance_m": problem.goal_tolerance_m,
        "obstacles": [[list(p) for p in ring] for ring in problem.obstacles],
    }
    if problem.guide is not None:
        out["guide"] = [list(p) for p in problem.guide]
    if problem.drivable is not None:
        out["drivable"] = [list(p) for p in problem.drivable]
    if problem.kinematic:
        out.update(min_turn_radius_m=problem.min_turn_radius_m, start_heading_rad=problem.start_heading_rad,
                   goal_heading_rad=problem.goal_heading_rad)
    return out


def load_problem(path: str | os.PathLike[str]) -> PlanningProblem:
    """Read a problem file. Raises ``ProblemFileError`` (missing, not JSON, bad keys) or ``InvalidProblem``."""
    name = os.fspath(path)
    try:
        with open(name, encoding="utf-8") as f:
            data = json.load(f)
    except FileNotFoundError:
        raise ProblemFileError(f"problem file not found: {name}") from None
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise ProblemFileError(f"{name} is not valid JSON: {exc}") from None
    except RecursionError:
        raise ProblemFileError(f"{name}: JSON nested too deeply") from None
    except ValueError as exc:  # e.g. an integer of more digits than Python converts
        raise ProblemFileError(f"{name}: {str(exc).splitlines()[0][:120]}") from None
    except IsADirectoryError:
        raise ProblemFileError(f"{name} is a folder, not a problem file") from None
    except OSError as exc:
        raise ProblemFileError(f"{name}: {exc.strerror}") from None
    return problem_from_dict(data, name)


def save_problem(problem: PlanningProblem, path: str | os.PathLike[str]) -> None:
    """Write a problem file (atomically: a temporary file renamed into place)."""
    write_text_atomic(path, json.dumps(problem_to_dict(problem), indent=1) + "\n")
