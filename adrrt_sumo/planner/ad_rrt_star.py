"""AD-RRT* (Angle-based Directed RRT*): RRT* with samples bounded to a connectivity region that follows
the global path. Our reading of the paper's Algorithm 1 (step numbers in brackets):

- [4] ``A_length`` is ``visibility_m`` when the layer before gives one, else ``D_scale = E / m`` with E
  the map's larger side and m ``expansion_factor``. (The closed loop does not pass its perception range
  yet: its local problems use ``D_scale``.)
- [3, 5] The region is a circular sector with its apex at the start, its axis pointing at the guide path
  ``A_length`` ahead of the apex, radius ``A_length``, half-angle ``initial_angle_deg`` (0: a ray, made
  usable by a lateral band of ``band_m``).
- [5-6] The region is the sector plus the piece of the guide from the apex's projection to ``A_length``
  ahead; Bounded Sample puts ``guide_bias`` of the samples on that piece, within two steps ahead of the
  tree's front along it (the paper's "the angle uses the global path for the initial angle"), and the
  rest uniformly in the sector.
- [15-18] "Time taken high" is read as ``stall_samples`` samples in a row without progress (a count, not
  the clock, so that a seed always gives the same path); then the angle grows by ``angle_increase_deg``
  on both sides, up to a full disc (plain RRT* within the radius). A full disc that still makes no
  progress for ``stall_samples`` doubles the radius, so that the region can always grow to the whole map
  (the apex may have moved into a pocket the disc cannot leave).
- Section 3: when a tree node gets ``advance_fraction * A_length`` further along the guide, the apex
  moves to it and the angle drops back to its initial value.
- Ours, not Algorithm 1's: once a path exists the region becomes the one between init and destination,
  the informed ellipse of points that can still shorten the path (with ``path_bias`` of the samples drawn
  near the current best path, in the manner of RRT*-Smart); and Prune Path [21], which drops every node
  whose cost-to-come plus straight line to the goal exceeds the best cost, runs after every improvement,
  where Algorithm 1 has it in the no-path branch just before Return. (Steps [12-13] are ChooseParent and
  InsertNode, shared with RRT* in the compiled core.)
- [2, guide] Without a guide in the problem, A* over an occupancy grid (cells of ``guide_cell_m``,
  optionally weighted A* with ``guide_weight`` > 1: faster, but on the 100-box benchmark worlds 1.5 lost
  one world at 0.1 s, so the default stays exact) provides it; its time counts in the planner's time.
"""

from __future__ import annotations

import bisect
import math
from dataclasses import dataclass

import numpy as np

from adrrt_sumo.planner.kernels import guide as kg
from adrrt_sumo.planner.kernels import tree as kt
from adrrt_sumo.planner.base import CoreParams, SamplingPlanner
from adrrt_sumo.planner.guide import grid_guide
from adrrt_sumo.planner.sampling import sample_box, sample_informed, sample_near_path

__all__ = ["ADRRTStar", "ADRRTStarParams", "SectorRegion", "project_on_polyline"]


@dataclass(frozen=True)
class ADRRTStarParams:
    """AD-RRT*'s hyper-parameters (see the module docstring for where each enters Algorithm 1)."""

    visibility_m: float | None = None
    expansion_factor: float = 4.0
    initial_angle_deg: float = 0.0
    angle_increase_deg: float = 15.0
    band_m: float | None = None  # None: Steer's step
    stall_samples: int = 64
    advance_fraction: float = 0.3
    guide_bias: float = 0.3
    path_bias: float = 0.5
    path_sigma_m: float | None = None  # None: half the step
    prune: bool = True
    guide_cell_m: float | None = None  # None: 1/100 of the map's larger side
    guide_weight: float = 1.0  # weighted A* for the guide (> 1: faster, guide up to that factor longer)


@dataclass(frozen=True)
class SectorRegion:
    """The connectivity region at one moment: apex (x, y), axis (rad, CCW from east), radius, half-angle
    and lateral band, all in metres and radians."""

    apex: tuple[float, float]
    axis_rad: float
    length_m: float
    half_angle_rad: float
    band_m: float
    guide_piece: tuple[tuple[float, float], ...] = ()

    def contains(self, pts: np.ndarray, tol: float = 1e-9) -> np.ndarray:
        """Whether points lie in the region (the sector widened sideways by the band)."""
        pts = np.asarray(pts, dtype=float).reshape(-1, 2)
        c, s = math.cos(self.axis_rad), math.sin(self.axis_rad)
        rel = pts - np.asarray(self.apex)
        # undo the lateral shift: any shift within +-band along the normal is allowed
        normal = np.array([-s, c])
        lat = rel @ normal
        along = rel @ np.array([c, s])
        shifts = np.clip(lat, -self.band_m, self.band_m)
        core = rel - shifts[:, None] * normal
        r = np.hypot(core[:, 0], core[:, 1])
        ang = np.abs((np.arctan2(core[:, 1], core[:, 0]) - self.axis_rad + math.pi) % (2 * math.pi) - math.pi)
        in_sector = (r <= self.length_m + tol) & ((ang <= self.half_angle_rad + 1e-7) | (r <= tol))
        del along
        if len(self.guide_piece) >= 2:
            piece = np.asarray(self.guide_piece)
            cum = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(piece, axis=0).T))])
            s = project_on_polyline(piece, cum, pts)
            on = np.column_stack([np.interp(s, cum, piece[:, 0]), np.interp(s, cum, piece[:, 1])])
            in_sector |= np.hypot(*(on - pts).T) <= 1e-6
        return in_sector


def project_on_polyline(poly: np.ndarray, cum: np.ndarray, pts: np.ndarray, with_distance: bool = False):
    """Arc length along ``poly`` of each point's closest point on it (and the distance to it)."""
    s, dist = kg.project_polyline(np.ascontiguousarray(poly, dtype=np.float64),
                                  np.ascontiguousarray(cum, dtype=np.float64),
                                  np.ascontiguousarray(np.asarray(pts, dtype=np.float64).reshape(-1, 2)))
    return (s, dist) if with_distance else s


class ADRRTStar(SamplingPlanner):
    """AD-RRT* on the shared RRT* core. ``record_samples`` keeps every batch with the region it came from
    (for tests and figures)."""

    name = "ad-rrt-star"

    def __init__(self, core: CoreParams | None = None, params: ADRRTStarParams | None = None,
                 record_samples: bool = False) -> None:
        super().__init__(core)
        self.params = params or ADRRTStarParams()
        self.record_samples = record_samples

    # set-up ---------------------------------------------------------------------------------------------
    def _begin(self, problem, checker, rng, step_m) -> None:
        p = self.params
        xmin, ymin, xmax, ymax = problem.bounds
        size = max(xmax - xmin, ymax - ymin)
        self._problem = problem
        self._step = step_m
        guide = None
        if problem.guide is not None:
            guide = np.asarray(problem.guide, dtype=float)
            self._guide_source = "problem"
        else:
            cell = p.guide_cell_m or size / 100.0
            for _ in range(3):  # a grid too coarse to see a narrow gap: halve the cells (twice at most)
                guide = grid_guide(problem.start, problem.goal, problem.bounds, checker, cell, p.guide_weight)
                if guide is not None:
                    break
                cell /= 2
            self._guide_source = f"grid A* ({cell:g} m cells)"
        if guide is None:  # no grid path: fall back on the straight line (the angle will widen)
            guide = np.array([problem.start, problem.goal], dtype=float)
            self._guide_source = "straight line (grid A* found none)"
        if np.linalg.norm(guide[-1] - np.asarray(problem.goal)) > 1e-9:
            guide = np.vstack([guide, problem.goal])
        self.guide = np.ascontiguousarray(guide, dtype=np.float64)
        self._cum = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(guide, axis=0).T))])
        self._cum_list = self._cum.tolist()
        self._guide_list = [tuple(p) for p in guide.tolist()]
        self.length_m = p.visibility_m or size / p.expansion_factor
        self._max_length = 2.0 * math.hypot(xmax - xmin, ymax - ymin)
        self.band_m = p.band_m if p.band_m is not None else step_m
        self._apex = np.asarray(problem.start, dtype=float)
        self._s_apex = 0.0
        self._s_front = 0.0
        self._angle = math.radians(p.initial_angle_deg)
        self._stall = 0
        self._solved = False
        self._best_path = None
        self._c_best = math.inf
        self._history: list[tuple[int, SectorRegion]] = []
        self._samples_seen = 0
        self.recorded: list[tuple[np.ndarray, object]] = []
        self.widenings = 0
        self.lengthenings = 0
        self.advances = 0
        self.pruned = 0
        self._region = self._make_region()

    def _guide_point(self, s: float) -> tuple[float, float]:
        """The guide's point at arc length ``s`` (clamped to the guide), metres."""
        cum, pts = self._cum_list, self._guide_list
        s = min(max(s, 0.0), cum[-1])
        i = min(max(bisect.bisect_right(cum, s) - 1, 0), len(cum) - 2)
        span = cum[i + 1] - cum[i]
        t = (s - cum[i]) / span if span > 0 else 0.0
        (ax, ay), (bx, by) = pts[i], pts[i + 1]
        return (ax + t * (bx - ax), ay + t * (by - ay))

    def _make_region(self) -> SectorRegion:
        tx, ty = self._guide_point(self._s_apex + self.length_m)
        apex = (float(self._apex[0]), float(self._apex[1]))
        dx, dy = tx - apex[0], ty - apex[1]
        if math.hypot(dx, dy) < 1e-9:
            dx, dy = self._problem.goal[0] - apex[0], self._problem.goal[1] - apex[1]
        axis = math.atan2(dy, dx) if math.hypot(dx, dy) > 1e-12 else 0.0
        s0, s1 = self._s_apex, min(self._s_apex + self.length_m, self._cum_list[-1])
        inner = [p for c, p in zip(self._cum_list, self._guide_list) if s0 < c < s1]
        piece = (self._guide_point(s0), *inner, self._guide_point(s1))
        region = SectorRegion(apex, axis, self.length_m, self._angle, self.band_m, piece)
        self._history.append((self._samples_seen, region))
        return region

    @property
    def region(self):
        """The current sampling region: a ``SectorRegion`` while searching, the string "informed" after."""
        return "informed" if self._solved else self._region

    # sampling ---------------------------------------------------------------------------------------------
    def _draw(self, rng, k: int) -> np.ndarray:
        if self._solved:
            n_path = int(rng.binomial(k, self.params.path_bias)) if self._best_path is not None else 0
            sigma = self.params.path_sigma_m or self._step / 2
            pts = np.vstack([
                sample_near_path(rng, n_path, self._best_path, sigma) if n_path else np.zeros((0, 2)),
                sample_informed(rng, k - n_path, self._problem.start, self._problem.goal, self._c_best),
            ])
            region = ("informed", self._c_best)
        else:
            r = self._region
            if r.half_angle_rad >= math.pi and r.length_m >= self._max_length:  # the whole map: plain RRT*
                pts = sample_box(rng, k, self._problem.bounds)
            else:
                n_guide = int(rng.binomial(k, self.params.guide_bias))
                pts = np.empty((k, 2))
                self._guide_samples(rng, pts, n_guide)
                kg.sector_points(pts, n_guide, rng.random(3 * (k - n_guide)), r.apex[0], r.apex[1], r.axis_rad,
                                 r.length_m, r.half_angle_rad, r.band_m)
            region = r
        if self.record_samples:
            self.recorded.append((pts.copy(), region))
        self._samples_seen += k
        return pts

    def _guide_samples(self, rng, out: np.ndarray, k: int) -> None:
        """Fill ``out[:k]`` with points on the guide within two steps ahead of the tree's front (the
        farthest arc length a node near the guide has reached), so the tree follows the guide."""
        if k == 0:
            return
        end = min(self._s_apex + self.length_m, self._cum_list[-1])
        lo = min(max(self._s_front, self._s_apex), end)
        s = lo + rng.random(k) * (min(lo + 2 * self._step, end) - lo)
        kg.polyline_points(out, 0, self.guide, self._cum, s)

    # between batches -------------------------------------------------------------------------------------
    def _after_batch(self, tree, samples, accepted, best_cost, improved) -> None:
        p = self.params
        if improved:
            self._solved = True
            self._c_best = best_cost
            node, _ = self._best_goal(tree)
            self._best_path = self._goal_path(tree, node, self._problem)
            if p.prune:
                removed = kt.prune_tree(tree.arrays, self._problem.goal[0], self._problem.goal[1], best_cost)
                if removed:
                    kt.rebuild_grid(tree.arrays)
                    self.pruned += int(removed)
            return
        if self._solved:
            return
        new = accepted[accepted >= 0]
        if len(new):
            s, dist = kg.project_polyline(self.guide, self._cum, tree.X[new])
            near_guide = dist <= 0.25 * self._step
            if near_guide.any():
                self._s_front = max(self._s_front, float(s[near_guide].max()))
            best = int(np.argmax(s))
            if s[best] >= self._s_apex + p.advance_fraction * self.length_m:
                self._apex = tree.X[new[best]].copy()
                self._s_apex = float(s[best])
                self._angle = math.radians(p.initial_angle_deg)
                self._stall = 0
                self.advances += 1
                self._region = self._make_region()
                return
        self._stall += len(samples)
        if self._stall >= p.stall_samples:
            self._stall = 0
            if self._angle < math.pi:
                self._angle = min(math.pi, self._angle + math.radians(p.angle_increase_deg))
                self.widenings += 1
            elif self.length_m < self._max_length:
                self.length_m = min(2.0 * self.length_m, self._max_length)
                self.lengthenings += 1
            self._region = self._make_region()

    def _extras(self) -> dict:
        return {"guide_source": self._guide_source, "widenings": self.widenings, "lengthenings": self.lengthenings,
                "advances": self.advances,
                "pruned": self.pruned, "A_length_m": self.length_m,
                "guide": self.guide.round(4).tolist(), "regions": self._history}
