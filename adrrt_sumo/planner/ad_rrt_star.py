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

import math
from dataclasses import dataclass, field

import numpy as np

from adrrt_sumo.planner.kernels import guide as kg
from adrrt_sumo.planner.kernels import tree as kt
from adrrt_sumo.planner.kernels.calls import BoundKernel
from adrrt_sumo.planner.base import Run, SamplingPlanner
from adrrt_sumo.planner.collision import PolygonCollisionChecker
from adrrt_sumo.planner.fused import FusedLoop, region_pull, region_setup
from adrrt_sumo.planner.guide import grid_guide, reused_grid_guide
from adrrt_sumo.planner.params import ADDITIONS, VARIANTS, ADRRTStarParams, CoreParams, variant_params
from adrrt_sumo.planner.region import GlobalPath, SectorRegion, project_on_polyline
from adrrt_sumo.planner.result import ADRRTStarReport
from adrrt_sumo.planner.sampling import informed_into, near_path_into, sample_box

__all__ = ["ADRRTStar", "ADRRTStarParams", "RegionSearch", "SectorRegion", "VARIANTS", "ADDITIONS", "variant_params",
           "project_on_polyline"]


class _RunKernels:
    """The kernels one run calls between batches, each bound to that run's argument types."""

    def __init__(self) -> None:
        self.sector_points, self.polyline_points = BoundKernel(kg.sector_points), BoundKernel(kg.polyline_points)
        self.advance_scan, self.polyline_cum = BoundKernel(kg.advance_scan), BoundKernel(kg.polyline_cum)
        self.ellipse_points, self.sector_contains = BoundKernel(kg.ellipse_points), BoundKernel(kg.sector_contains)
        self.prune_tree, self.rebuild_grid = BoundKernel(kt.prune_tree), BoundKernel(kt.rebuild_grid)
        self.sector_around = BoundKernel(kg.sector_around)


@dataclass(eq=False)
class RegionSearch:
    """AD-RRT*'s state in one run: the global path, the region's apex (its arc length ``s_apex`` along
    the path), angle and length (``length_m`` is A_length, doubled by ``radius_doubling``), the tree's
    front along the path, the stall count, and after the first path the best path and its cost. It also
    keeps the region at each change (``history``), the label of the last batch, and the counts that the
    result reports."""

    guide: GlobalPath
    length_m: float
    max_length_m: float
    band_m: float
    apex: np.ndarray
    angle_rad: float
    recorded: list[tuple[np.ndarray, object]] | None
    s_apex: float = 0.0
    s_front: float = 0.0
    stall: int = 0
    solved: bool = False
    best_path: np.ndarray | None = None
    best_cum: np.ndarray | None = None
    c_best: float = math.inf
    region: SectorRegion | None = None
    history: list[tuple[int, SectorRegion]] = field(default_factory=list)
    samples_seen: int = 0
    label: object = None
    goal_region: SectorRegion | None = None
    goal_inside: bool = False
    widenings: int = 0
    lengthenings: int = 0
    advances: int = 0
    pruned: int = 0
    kernels: _RunKernels = field(default_factory=_RunKernels)


class ADRRTStar(SamplingPlanner[RegionSearch]):
    """AD-RRT* on the shared RRT* core. ``record_samples`` keeps every batch, goal-bias samples included,
    with the region it came from, in the result's ``ad_rrt_star.recorded`` (for tests and figures): a
    ``SectorRegion`` while searching; after the first path ``("informed", c_best, n)`` or
    ``("sector", region, n)``, whose first n samples were drawn near the best path (``path_bias``).
    ``reuse_guide`` (on by default; it changes no result, only the time) has a solve with the same
    collision checker, ends and grid as an earlier one reuse that solve's grid guide
    (``guide.reused_grid_guide``): the first solve of a problem pays for the search, later ones (seeds,
    replans of one problem) do not."""

    name = "ad-rrt-star"

    def __init__(self, core: CoreParams | None = None, params: ADRRTStarParams | None = None,
                 record_samples: bool = False, reuse_guide: bool = True, fused: bool = True) -> None:
        super().__init__(core, fused)
        self.params = params or ADRRTStarParams()
        self.record_samples = record_samples
        self.reuse_guide = reuse_guide

    # set-up ---------------------------------------------------------------------------------------------
    def _begin(self, run: Run) -> RegionSearch:
        p, problem = self.params, run.problem
        xmin, ymin, xmax, ymax = problem.bounds
        size = max(xmax - xmin, ymax - ymin)
        guide = self._global_path(problem, run.checker, size)
        st = RegionSearch(guide=guide, length_m=p.visibility_m or size / p.expansion_factor,
                          max_length_m=2.0 * math.hypot(xmax - xmin, ymax - ymin),
                          band_m=p.band_m if p.band_m is not None else run.step_m,
                          apex=np.asarray(problem.start, dtype=float), angle_rad=math.radians(p.initial_angle_deg),
                          recorded=[] if self.record_samples else None)
        st.region = self._make_region(run, st)
        return st

    def _global_path(self, problem, checker, size: float) -> GlobalPath:
        """The global path: the problem's guide, else a grid A* path (``params.guide`` says what it sees), else the
        straight line (the angle will widen)."""
        p = self.params
        if problem.guide is not None:
            return GlobalPath.through(np.asarray(problem.guide, dtype=float), problem.goal, "problem")
        straight = np.array([problem.start, problem.goal], dtype=float)
        if p.guide == "roads":
            if problem.drivable is None:  # an open map: every road is the straight line
                return GlobalPath.through(straight, problem.goal, "roads (straight line: no drivable area)")
            checker = PolygonCollisionChecker(problem.bounds, (), problem.space)
        cell = p.guide_cell_m or size / 100.0
        # with the problem's own checker (``guide="obstacles"``), a guide found in an earlier solve is reused
        search = reused_grid_guide if self.reuse_guide and p.guide == "obstacles" else grid_guide
        for _ in range(3):  # a grid too coarse to see a narrow gap: halve the cells (twice at most)
            guide = search(problem.start, problem.goal, problem.bounds, checker, cell, p.guide_weight)
            if guide is not None:
                return GlobalPath.through(guide, problem.goal, f"{p.guide}: grid A* ({cell:g} m cells)")
            cell /= 2
        return GlobalPath.through(straight, problem.goal, "straight line (grid A* found none)")

    def _make_region(self, run: Run, st: RegionSearch) -> SectorRegion:
        guide = st.guide
        tx, ty = guide.point_at(st.s_apex + st.length_m)
        apex = (float(st.apex[0]), float(st.apex[1]))
        dx, dy = tx - apex[0], ty - apex[1]
        if math.hypot(dx, dy) < 1e-9:
            dx, dy = run.problem.goal[0] - apex[0], run.problem.goal[1] - apex[1]
        axis = math.atan2(dy, dx) if math.hypot(dx, dy) > 1e-12 else 0.0
        s0, s1 = st.s_apex, min(st.s_apex + st.length_m, guide.length_m)
        region = SectorRegion(apex, axis, st.length_m, st.angle_rad, st.band_m, self._piece(guide, s0, s1))
        st.history.append((st.samples_seen, region))
        return region

    def _piece(self, guide: GlobalPath, s0: float, s1: float) -> tuple:
        """The guide from arc length ``s0`` to ``s1``: part of the region only while guide-point samples
        are drawn on it."""
        if self.params.guide_bias <= 0:
            return ()
        return (guide.point_at(s0), *guide.vertices_between(s0, s1), guide.point_at(s1))

    def _region_between_ends(self, run: Run, st: RegionSearch) -> SectorRegion:
        """[16]: the smallest sector at the start, on the start-goal axis, that holds the best path (and
        is at least as wide as the current angle)."""
        (sx, sy), (gx, gy) = run.problem.start, run.problem.goal
        axis, length, half = st.kernels.sector_around(st.best_path, float(sx), float(sy), float(gx), float(gy),
                                                      st.angle_rad)
        region = SectorRegion((float(sx), float(sy)), axis, length, half, st.band_m)
        st.history.append((st.samples_seen, region))
        return region

    # sampling ---------------------------------------------------------------------------------------------
    def _draw(self, run: Run, st: RegionSearch, k: int) -> np.ndarray:
        pts = self._draw_refining(run, st, k) if st.solved else self._draw_searching(run, st, k)
        st.samples_seen += k
        return pts

    def _draw_searching(self, run: Run, st: RegionSearch, k: int) -> np.ndarray:
        """[7] Bounded Sample in the region (a share on the guide), or the whole map once the region is
        a full disc that covers it."""
        rng, r = run.rng, st.region
        if r.half_angle_rad >= math.pi and r.length_m >= st.max_length_m:  # the whole map: plain RRT*
            pts = sample_box(rng, k, run.problem.bounds)
        else:
            # binomial(k, 0) is 0 and draws no number: skipping it leaves the stream as it was
            n_guide = int(rng.binomial(k, self.params.guide_bias)) if self.params.guide_bias > 0 else 0
            pts = np.empty((k, 2))
            self._guide_samples(run, st, pts, n_guide)
            st.kernels.sector_points(pts, n_guide, rng.random(3 * (k - n_guide)), r.apex[0], r.apex[1], r.axis_rad,
                             r.length_m, r.half_angle_rad, r.band_m)
        st.label = r
        return pts

    def _draw_refining(self, run: Run, st: RegionSearch, k: int) -> np.ndarray:
        """After the first path: a share near the best path, the rest in the informed ellipse or in the
        region between the ends."""
        p, rng = self.params, run.rng
        n_path = int(rng.binomial(k, p.path_bias)) if st.best_path is not None and p.path_bias > 0 else 0
        pts = np.empty((k, 2))
        if n_path:
            sigma = p.path_sigma_m or run.step_m / 2
            near_path_into(pts, n_path, rng, st.best_path, st.best_cum, sigma, st.kernels.polyline_points)
        if p.informed:
            informed_into(pts, n_path, rng, run.problem.start, run.problem.goal, st.c_best, st.kernels.ellipse_points)
            st.label = ("informed", st.c_best, n_path)
        else:
            r = st.region
            st.kernels.sector_points(pts, n_path, rng.random(3 * (k - n_path)), r.apex[0], r.apex[1], r.axis_rad,
                             r.length_m, r.half_angle_rad, r.band_m)
            st.label = ("sector", r, n_path)
        return pts

    def _place_goal_samples(self, run: Run, st: RegionSearch, samples: np.ndarray, mask: np.ndarray) -> np.ndarray:
        """[7] with ``goal_bias_in_region``: a goal-bias sample is the goal when the region holds it, else
        the region's tip (the axis at full length)."""
        if not self.params.goal_bias_in_region or not mask.any() or (st.solved and self.params.informed):
            return super()._place_goal_samples(run, st, samples, mask)
        r = st.region
        if st.goal_region is not r:  # whether the region holds the goal, once per region
            st.goal_region = r
            goal = np.array([run.problem.goal], dtype=float)
            st.goal_inside = bool(r.contains(goal)[0] if r.guide_piece else st.kernels.sector_contains(
                goal, float(r.apex[0]), float(r.apex[1]), float(r.axis_rad), float(r.length_m),
                float(r.half_angle_rad), float(r.band_m), 1e-9)[0])  # r.contains, without its conversions
        if st.goal_inside:
            return super()._place_goal_samples(run, st, samples, mask)
        tx, ty = r.tip
        run.place_points(samples, mask, tx, ty)
        return np.zeros(len(mask), dtype=bool)

    def _batch_cap(self, st: RegionSearch) -> int | None:
        """While searching, a batch is no longer than ``stall_samples``: the region reacts to every
        ``stall_samples`` samples without progress, as [17] asks."""
        return None if st.solved else self.params.stall_samples

    def _drawn(self, st: RegionSearch, samples: np.ndarray) -> None:
        if st.recorded is not None:
            st.recorded.append((samples.copy(), st.label))

    def _guide_samples(self, run: Run, st: RegionSearch, out: np.ndarray, k: int) -> None:
        """Fill ``out[:k]`` with points on the guide within two steps ahead of the tree's front (the
        farthest arc length a node near the guide has reached), so the tree follows the guide."""
        if k == 0:
            return
        end = min(st.s_apex + st.length_m, st.guide.length_m)
        lo = min(max(st.s_front, st.s_apex), end)
        s = lo + run.rng.random(k) * (min(lo + 2 * run.step_m, end) - lo)
        st.kernels.polyline_points(out, 0, st.guide.points, st.guide.cum, s)

    # the compiled loop (``fused.FusedLoop``): the same draws and region updates, batch for batch --------
    def _fused(self, st: RegionSearch) -> bool:
        return self.fused and st.recorded is None

    def _fused_setup(self, loop: FusedLoop, run: Run, st: RegionSearch) -> None:
        region_setup(loop, run, st, self.params)

    def _fused_pull(self, loop: FusedLoop, run: Run, st: RegionSearch) -> None:
        region_pull(loop, st, self._piece)

    # between batches -------------------------------------------------------------------------------------
    def _after_batch(self, run: Run, st: RegionSearch, samples, accepted, improved) -> None:
        if improved:
            self._on_improvement(run, st)
        elif not st.solved and not self._advance(run, st, accepted):
            self._on_stall(run, st, len(samples))

    def _on_improvement(self, run: Run, st: RegionSearch) -> None:
        """[15-16] after a better path: refine between the ends (or in the informed ellipse)."""
        st.solved = True
        st.c_best = run.best_cost
        st.best_path = np.ascontiguousarray(run.goal_path(run.best_node))
        st.best_cum = st.kernels.polyline_cum(st.best_path)
        if not self.params.informed:
            st.region = self._region_between_ends(run, st)
            st.goal_region, st.goal_inside = st.region, True  # the best path ends at the goal
        if self.params.prune == "every_improvement":
            self._prune(run, st)

    def _advance(self, run: Run, st: RegionSearch, accepted: np.ndarray) -> bool:
        """Section 3: move the apex to a new node far enough along the guide (and reset the angle);
        whether it moved. Also moves the tree's front along the guide."""
        tree = run.tree
        count, front, node, s_best = st.kernels.advance_scan(st.guide.points, st.guide.cum, tree.X, accepted,
                                                             0.25 * run.step_m)
        if not count:
            return False
        if front > -math.inf:
            st.s_front = max(st.s_front, front)
        if s_best < st.s_apex + self.params.advance_fraction * st.length_m:
            return False
        st.apex = tree.X[node].copy()
        st.s_apex = s_best
        st.angle_rad = math.radians(self.params.initial_angle_deg)
        st.stall = 0
        st.advances += 1
        st.region = self._make_region(run, st)
        return True

    def _on_stall(self, run: Run, st: RegionSearch, k: int) -> None:
        """[17-20] after ``stall_samples`` samples without progress: widen the angle, else (a full disc,
        with ``radius_doubling``) double the radius."""
        p = self.params
        st.stall += k
        if st.stall < p.stall_samples:
            return
        st.stall = 0
        if st.angle_rad < math.pi:
            st.angle_rad = min(math.pi, st.angle_rad + math.radians(p.angle_increase_deg))
            st.widenings += 1
        elif p.radius_doubling and st.length_m < st.max_length_m:
            st.length_m = min(2.0 * st.length_m, st.max_length_m)
            st.lengthenings += 1
        else:
            return
        st.region = self._make_region(run, st)

    def _prune(self, run: Run, st: RegionSearch) -> None:
        """[21] Prune Path: drop every node that cannot lie on a path cheaper than the best."""
        gx, gy = run.problem.goal
        removed = st.kernels.prune_tree(run.tree.arrays, gx, gy, run.best_cost)
        if removed:
            st.kernels.rebuild_grid(run.tree.arrays)
            st.pruned += int(removed)

    def _before_return(self, run: Run, st: RegionSearch) -> None:
        if self.params.prune == "at_return" and math.isfinite(run.best_cost):  # [21] before [22] Return
            self._prune(run, st)

    def _report(self, run: Run, st: RegionSearch) -> ADRRTStarReport:
        return ADRRTStarReport(
            guide_source=st.guide.source, widenings=st.widenings, lengthenings=st.lengthenings,
            advances=st.advances, pruned=st.pruned, A_length_m=st.length_m, params=self.params,
            guide=st.guide.points.round(4), regions=tuple(st.history),
            recorded=tuple(st.recorded) if st.recorded is not None else None)
