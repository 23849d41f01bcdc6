"""AD-RRT* (Angle-based Directed RRT*): RRT* with samples bounded to a connectivity region that follows
the global path. Our reading of the paper's Algorithm 1 (its line numbers in brackets):

- [4] ``A_length`` is ``visibility_m`` when the caller gives one, else ``D_scale = E / m`` with E the
  map's larger side and m ``expansion_factor``. (The closed loop gives none: a local problem spans the
  lookahead, smaller than the perception range, so each replan uses its problem's ``D_scale``.)
- [3, 5] The region is a circular sector with its apex at the start, its axis pointing at the guide path
  ``A_length`` ahead of the apex, radius ``A_length``, half-angle ``initial_angle_deg`` (0: a ray, made
  usable by a lateral band of ``band_m``).
- [7] Bounded Sample draws uniformly in the region. With ``goal_bias_in_region`` the core's goal-bias
  samples stay in it too: the goal when the region holds it, else the region's tip.
- [8-14] Nearest, Steer, CollisionCheck, Near, ChooseParent, InsertNode and Rewire: the RRT* core
  shared with base RRT* (compiled, ``kernels/tree.py``).
- [17-20] "Time taken high" is read as ``stall_samples`` samples in a row without progress (a count, not
  the clock, so that a seed always gives the same path); then the angle grows by ``angle_increase_deg``
  on both sides, up to a full disc (plain RRT* within the radius).
- Section 3: when a tree node gets ``advance_fraction * A_length`` further along the guide, the apex
  moves to it and the angle drops back to its initial value.
- [15-16] Once a path exists the region is "between init and destination": the smallest sector at the
  start, on the start-goal axis, that holds the best path (and the current angle).
- [21] Prune Path drops every node whose cost-to-come plus straight line to the goal exceeds the best
  cost. Algorithm 1 runs it once, before [22] Return (``prune="at_return"``).
- The global path (the paper's first stage, before Algorithm 1 runs): the problem's guide (the closed
  loop's route); without one, A* over an occupancy grid of cells of ``guide_cell_m``: over the drivable
  area only with ``guide="roads"`` (the paper's global layer plans roads, not obstacles; on an open map,
  the straight line), or around the obstacles too with ``guide="obstacles"``. Its time counts in the
  planner's time.
- While searching, a batch holds at most ``stall_samples`` samples, so the region reacts as often as
  [17] asks; the core takes the region's samples in batches (one compiled call each).

Our additions, each a parameter that switches it off on its own (``VARIANTS["paper"]`` has them all off,
``VARIANTS["ours"]``, the default, all on; ``ADDITIONS`` names each with its off value):

- ``guide="obstacles"``: the obstacle-aware grid guide (it decides the way round each obstacle).
- ``guide_bias``: that share of the region's samples lies on the guide, within two steps ahead of the
  tree's front along it.
- ``informed``: after the first path, samples from the informed ellipse (the points that can still
  shorten the path, Gammell et al.) instead of the sector of [15-16];
- ``path_bias``: and that share of them near the best path (in the manner of RRT*-Smart).
- ``prune="every_improvement"``: Prune Path after every improvement, not once at the end.
- ``radius_doubling``: a full disc that still makes no progress for ``stall_samples`` doubles its
  radius, so the region can always grow to the whole map (the apex may sit in a pocket the disc cannot
  leave). Without it such a run stays stuck (Algorithm 1 as written).
- ``goal_bias_in_region=False``: goal-bias samples at the goal even outside the region.
"""

from __future__ import annotations

import bisect
import math
from dataclasses import dataclass

import numpy as np

from adrrt_sumo.planner.kernels import guide as kg
from adrrt_sumo.planner.kernels import tree as kt
from adrrt_sumo.planner.base import CoreParams, SamplingPlanner
from adrrt_sumo.planner.collision import PolygonCollisionChecker
from adrrt_sumo.planner.guide import grid_guide
from adrrt_sumo.planner.params import ADDITIONS, VARIANTS, ADRRTStarParams, variant_params
from adrrt_sumo.planner.sampling import informed_into, near_path_into, sample_box

__all__ = ["ADRRTStar", "ADRRTStarParams", "SectorRegion", "VARIANTS", "ADDITIONS", "variant_params",
           "project_on_polyline"]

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

    @property
    def tip(self) -> tuple[float, float]:
        """The point on the axis at full length (always in the region)."""
        return (self.apex[0] + self.length_m * math.cos(self.axis_rad),
                self.apex[1] + self.length_m * math.sin(self.axis_rad))

    def contains(self, pts: np.ndarray, tol: float = 1e-9) -> np.ndarray:
        """Whether points lie in the region (the sector widened sideways by the band)."""
        pts = np.ascontiguousarray(np.asarray(pts, dtype=np.float64).reshape(-1, 2))
        in_sector = kg.sector_contains(pts, float(self.apex[0]), float(self.apex[1]), float(self.axis_rad),
                                       float(self.length_m), float(self.half_angle_rad), float(self.band_m), tol)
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
    """AD-RRT* on the shared RRT* core. ``record_samples`` keeps every batch, goal-bias samples included,
    with the region it came from (for tests and figures): a ``SectorRegion`` while searching; after the
    first path ``("informed", c_best, n)`` or ``("sector", region, n)``, whose first n samples were drawn
    near the best path (``path_bias``)."""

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
        guide = self._global_path(problem, checker, size)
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
        self._best_cum = None
        self._c_best = math.inf
        self._history: list[tuple[int, SectorRegion]] = []
        self._samples_seen = 0
        self._label: object = None
        self._goal_region: SectorRegion | None = None
        self._goal_inside = False
        self.recorded: list[tuple[np.ndarray, object]] = []
        self.widenings = 0
        self.lengthenings = 0
        self.advances = 0
        self.pruned = 0
        self._region = self._make_region()

    def _global_path(self, problem, checker, size: float) -> np.ndarray:
        """The global path: the problem's guide, else a grid A* path (``params.guide`` says what it sees), else the
        straight line (the angle will widen)."""
        p = self.params
        if problem.guide is not None:
            self._guide_source = "problem"
            return np.asarray(problem.guide, dtype=float)
        straight = np.array([problem.start, problem.goal], dtype=float)
        if p.guide == "roads":
            if problem.drivable is None:  # an open map: every road is the straight line
                self._guide_source = "roads (straight line: no drivable area)"
                return straight
            checker = PolygonCollisionChecker(problem.bounds, (), problem.space)
        cell = p.guide_cell_m or size / 100.0
        for _ in range(3):  # a grid too coarse to see a narrow gap: halve the cells (twice at most)
            guide = grid_guide(problem.start, problem.goal, problem.bounds, checker, cell, p.guide_weight)
            if guide is not None:
                self._guide_source = f"{p.guide}: grid A* ({cell:g} m cells)"
                return guide
            cell /= 2
        self._guide_source = "straight line (grid A* found none)"
        return straight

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
        # the guide piece is part of the region only while guide-point samples are drawn on it
        piece = (self._guide_point(s0), *inner, self._guide_point(s1)) if self.params.guide_bias > 0 else ()
        region = SectorRegion(apex, axis, self.length_m, self._angle, self.band_m, piece)
        self._history.append((self._samples_seen, region))
        return region

    def _region_between_ends(self) -> SectorRegion:
        """[16]: the smallest sector at the start, on the start-goal axis, that holds the best path (and
        is at least as wide as the current angle)."""
        start = np.asarray(self._problem.start, dtype=float)
        gx, gy = self._problem.goal
        axis = math.atan2(gy - start[1], gx - start[0])
        rel = self._best_path - start
        r = np.hypot(rel[:, 0], rel[:, 1])
        far = r > 1e-9
        dev = np.abs((np.arctan2(rel[far, 1], rel[far, 0]) - axis + math.pi) % (2 * math.pi) - math.pi)
        half = min(math.pi, max(self._angle, float(dev.max()) if far.any() else 0.0))
        region = SectorRegion((float(start[0]), float(start[1])), axis, float(r.max()) * (1 + 1e-9), half,
                              self.band_m)
        self._history.append((self._samples_seen, region))
        return region

    @property
    def region(self):
        """The current sampling region: a ``SectorRegion``, or the string "informed" once the informed
        ellipse is sampled."""
        return "informed" if self._solved and self.params.informed else self._region

    # sampling ---------------------------------------------------------------------------------------------
    def _draw(self, rng, k: int) -> np.ndarray:
        p = self.params
        if self._solved:
            n_path = int(rng.binomial(k, p.path_bias)) if self._best_path is not None and p.path_bias > 0 else 0
            pts = np.empty((k, 2))
            if n_path:
                sigma = p.path_sigma_m or self._step / 2
                near_path_into(pts, n_path, rng, self._best_path, self._best_cum, sigma)
            if p.informed:
                informed_into(pts, n_path, rng, self._problem.start, self._problem.goal, self._c_best)
                self._label = ("informed", self._c_best, n_path)
            else:
                r = self._region
                kg.sector_points(pts, n_path, rng.random(3 * (k - n_path)), r.apex[0], r.apex[1], r.axis_rad,
                                 r.length_m, r.half_angle_rad, r.band_m)
                self._label = ("sector", r, n_path)
        else:
            r = self._region
            if r.half_angle_rad >= math.pi and r.length_m >= self._max_length:  # the whole map: plain RRT*
                pts = sample_box(rng, k, self._problem.bounds)
            else:
                n_guide = int(rng.binomial(k, p.guide_bias))
                pts = np.empty((k, 2))
                self._guide_samples(rng, pts, n_guide)
                kg.sector_points(pts, n_guide, rng.random(3 * (k - n_guide)), r.apex[0], r.apex[1], r.axis_rad,
                                 r.length_m, r.half_angle_rad, r.band_m)
            self._label = r
        self._samples_seen += k
        return pts

    def _place_goal_samples(self, samples: np.ndarray, mask: np.ndarray) -> np.ndarray:
        """[7] with ``goal_bias_in_region``: a goal-bias sample is the goal when the region holds it, else
        the region's tip (the axis at full length)."""
        if not self.params.goal_bias_in_region or not mask.any() or (self._solved and self.params.informed):
            return super()._place_goal_samples(samples, mask)
        r = self._region
        if self._goal_region is not r:  # whether the region holds the goal, once per region
            self._goal_region = r
            self._goal_inside = bool(r.contains(np.asarray(self._problem.goal, dtype=float))[0])
        if self._goal_inside:
            return super()._place_goal_samples(samples, mask)
        samples[mask] = r.tip
        return np.zeros(len(mask), dtype=bool)

    def _batch_cap(self) -> int | None:
        """While searching, a batch is no longer than ``stall_samples``: the region reacts to every
        ``stall_samples`` samples without progress, as [17] asks."""
        return None if self._solved else self.params.stall_samples

    def _drawn(self, samples: np.ndarray) -> None:
        if self.record_samples:
            self.recorded.append((samples.copy(), self._label))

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
            self._best_path = np.ascontiguousarray(self._goal_path(tree, self._best_node, self._problem))
            self._best_cum = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(self._best_path, axis=0).T))])
            if not p.informed:
                self._region = self._region_between_ends()
                self._goal_region, self._goal_inside = self._region, True  # the best path ends at the goal
            if p.prune == "every_improvement":
                self._prune(tree, best_cost)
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
            elif p.radius_doubling and self.length_m < self._max_length:
                self.length_m = min(2.0 * self.length_m, self._max_length)
                self.lengthenings += 1
            else:
                return
            self._region = self._make_region()

    def _prune(self, tree, best_cost: float) -> None:
        removed = kt.prune_tree(tree.arrays, self._problem.goal[0], self._problem.goal[1], best_cost)
        if removed:
            kt.rebuild_grid(tree.arrays)
            self.pruned += int(removed)

    def _before_return(self, tree, best_cost: float) -> None:
        if self.params.prune == "at_return" and math.isfinite(best_cost):  # [21] before [22] Return
            self._prune(tree, best_cost)

    def _extras(self) -> dict:
        return {"guide_source": self._guide_source, "widenings": self.widenings, "lengthenings": self.lengthenings,
                "advances": self.advances, "pruned": self.pruned, "A_length_m": self.length_m,
                "params": self.params, "guide": self.guide.round(4).tolist(), "regions": self._history}
