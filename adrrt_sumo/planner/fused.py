"""The batch loop run by the compiled ``kernels.search.grow_batches``: one call per many batches instead
of Python per batch. ``FusedLoop`` holds one run's constants and state as the kernel's flat arrays and
reads the run's counts back after each call; the planner's own state goes in before the first call
(``_fused_setup``) and comes back after the last (``_fused_pull``). The results are the Python loop's,
seed for seed."""

from __future__ import annotations

import math

import numpy as np

from adrrt_sumo.planner.kernels import loop_layout as kl
from adrrt_sumo.planner.kernels.search import grow_batches
from adrrt_sumo.planner.kernels.calls import BoundKernel
from adrrt_sumo.planner.region import SectorRegion
from adrrt_sumo.planner.result import StopReason, Termination
from adrrt_sumo.planner.steering import DubinsSteering

__all__ = ["FusedLoop", "region_setup", "region_pull"]

_STOPS = {1: StopReason.NODES, 2: StopReason.SAMPLES, 3: StopReason.SAMPLES_AFTER_FIRST, 4: StopReason.FIRST}
_EMPTY1 = np.zeros(1)
_EMPTY2 = np.zeros((2, 2))


class FusedLoop:
    """One run's arrays for ``grow_batches``: ``p``/``q`` the constants, ``f``/``i`` the state (fields
    named in ``kernels.search``), the region log, the best path's buffer and the kernel's scratch."""

    def __init__(self, run, term: Termination, gamma: float, cap_density: float, core) -> None:
        problem, steering = run.problem, run.steering
        p = np.zeros(kl.N_P)
        q = np.full(kl.N_Q, -1, dtype=np.int64)
        P, Q = kl.P, kl.Q
        xmin, ymin, xmax, ymax = problem.bounds
        p[[P["xmin"], P["ymin"], P["xmax"], P["ymax"]]] = float(xmin), float(ymin), float(xmax), float(ymax)
        (p[P["sx"]], p[P["sy"]]), (p[P["gx"]], p[P["gy"]]) = problem.start, problem.goal
        p[P["step"]], p[P["gamma"]], p[P["cap_density"]] = run.step_m, gamma, cap_density
        p[P["goal_tol"]], p[P["goal_bias"]], p[P["eta"]] = problem.goal_tolerance_m, core.goal_bias, steering.step_m
        q[Q["region"]] = 0
        q[Q["max_samples"]] = -1 if term.max_samples is None else term.max_samples
        q[Q["after_first"]] = -1 if term.samples_after_first is None else term.samples_after_first
        q[Q["max_nodes"]] = term.max_nodes
        q[Q["stop_at_first"]] = int(term.stop_at_first)
        kinematic = isinstance(steering, DubinsSteering)
        q[Q["kinematic"]] = int(kinematic)
        if kinematic:
            rho = steering.rho
            p[P["rho"]], p[P["chord"]], p[P["goal_heading"]] = rho, steering.chord_m, problem.goal_heading_rad
            p[P["goal_radius"]], p[P["max_detour"]] = steering.goal_radius_m, core.max_detour_turns * rho
            p[P["k_near"]], p[P["jitter"]] = core.near_k_factor, core.heading_jitter_rad
            self.dubins = (steering.hguide, steering.hcum, np.ascontiguousarray(steering.hheading))
        else:
            self.dubins = (_EMPTY2, _EMPTY1, _EMPTY1)
        self.p, self.q = p, q
        self.f = np.zeros(kl.N_F)
        self.i = np.zeros(kl.N_I, dtype=np.int64)
        self.f[kl.F["best_cost"]] = math.inf
        self.i[kl.I["samples_at_first"]] = -1
        self.i[kl.I["best_node"]] = -1
        self.i[kl.I["batch"]] = 32
        self.i[kl.I["goal_region_id"]] = -1
        self.guide = (_EMPTY2, _EMPTY1)
        self.log = np.zeros((16, kl.LOG_COLS))
        self.pts = np.zeros((kl.CALL_SAMPLES, 3 if kinematic else 2))
        self.accepted = np.zeros(kl.CALL_SAMPLES, dtype=np.int64)
        self.bpath, self.bcum = np.zeros((0, 2)), np.zeros(0)  # the best path (after the first)
        self.cd = run.checker.kernel_data()
        self._grow = BoundKernel(grow_batches)

    def call(self, run) -> int:
        """One kernel call on ``run``'s tree; returns why it stopped (``kernels.search``'s codes), with the
        run's samples, best node and cost, and first-path count read back."""
        i, f = self.i, self.f
        run.tree.ensure_capacity(self._most_nodes(run))
        tree = run.tree
        code, self.bpath, self.bcum = self._grow(tree.arrays, self.cd, run.rng, self.p, self.q, f, i, self.guide[0],
                          self.guide[1], self.bpath, self.bcum, self.log, self.pts, self.accepted, tree.TH,
                          tree.goal_len, *self.dubins)
        run.samples_done = int(i[0])
        run.best_node, run.best_cost = int(i[2]), float(f[0])
        if i[1] >= 0 and run.samples_at_first is None:
            run.samples_at_first = int(i[1])
        if code == kl.LOG_FULL:
            self.log = np.vstack([self.log, np.zeros_like(self.log)])
        return code

    def _most_nodes(self, run) -> int:
        """The most nodes a call can add: the samples it may draw (fewer than ``2 CALL_SAMPLES``, and no
        more than the sample limits leave), plus one."""
        q, Q = self.q, kl.Q
        most = 2 * kl.CALL_SAMPLES
        if q[Q["max_samples"]] >= 0:
            most = min(most, int(q[Q["max_samples"]]) - run.samples_done)
        if run.samples_at_first is not None and q[Q["after_first"]] >= 0:
            most = min(most, int(q[Q["after_first"]]) - (run.samples_done - run.samples_at_first))
        return max(most, 1) + 1

    def stop_reason(self) -> StopReason:
        return _STOPS[int(self.i[kl.I["stop"]])]


def region_setup(loop: FusedLoop, run, st, params) -> None:
    """AD-RRT*'s constants and its state as ``_begin`` left it (``ad_rrt_star.RegionSearch`` ``st``) into
    ``loop``."""
    p, P, Q, F, I = params, kl.P, kl.Q, kl.F, kl.I
    (sx, sy), (gx, gy) = run.problem.start, run.problem.goal
    loop.q[Q["region"]] = 1
    loop.q[[Q["informed"], Q["radius_doubling"], Q["goal_in_region"], Q["stall_samples"], Q["has_piece"],
            Q["prune_every"]]] = (int(p.informed), int(p.radius_doubling), int(p.goal_bias_in_region),
                                  p.stall_samples, int(p.guide_bias > 0), int(p.prune == "every_improvement"))
    v = loop.p
    v[P["guide_bias"]], v[P["path_bias"]] = p.guide_bias, p.path_bias
    v[P["sigma"]] = p.path_sigma_m or run.step_m / 2
    v[P["near_m"]], v[P["advance_fraction"]] = 0.25 * run.step_m, p.advance_fraction
    v[P["initial_angle"]] = math.radians(p.initial_angle_deg)
    v[P["angle_increase"]] = math.radians(p.angle_increase_deg)
    v[P["max_length"]], v[P["guide_length"]] = st.max_length_m, st.guide.length_m
    v[P["c_min"]] = math.hypot(float(gx) - float(sx), float(gy) - float(sy))
    v[P["informed_axis"]] = math.atan2(float(gy) - float(sy), float(gx) - float(sx))
    loop.guide = (st.guide.points, np.ascontiguousarray(st.guide.cum))
    # the state as _begin left it: no path yet, the first region (already in the history)
    r, f = st.region, loop.f
    f[[F["apex_x"], F["apex_y"], F["s_apex"], F["s_front"], F["angle"], F["length"]]] = (
        st.apex[0], st.apex[1], st.s_apex, st.s_front, st.angle_rad, st.length_m)
    f[[F["r_apex_x"], F["r_apex_y"], F["r_axis"], F["r_length"], F["r_half"], F["r_band"]]] = (
        r.apex[0], r.apex[1], r.axis_rad, r.length_m, r.half_angle_rad, r.band_m)
    loop.i[I["region_id"]] = 0


def region_pull(loop: FusedLoop, st, guide_piece) -> None:
    """AD-RRT*'s state back from ``loop`` into ``st`` after the last call: its counts, best path and the
    regions the calls made (``guide_piece(guide, s0, s1)``: a region's guide piece)."""
    f, i, F, I = loop.f, loop.i, kl.F, kl.I
    st.apex = np.array([f[F["apex_x"]], f[F["apex_y"]]])
    st.s_apex, st.s_front = float(f[F["s_apex"]]), float(f[F["s_front"]])
    st.angle_rad, st.length_m = float(f[F["angle"]]), float(f[F["length"]])
    st.stall, st.samples_seen = int(i[I["stall"]]), int(i[I["samples_seen"]])
    st.widenings, st.lengthenings, st.advances = (int(i[I["widenings"]]), int(i[I["lengthenings"]]),
                                                  int(i[I["advances"]]))
    st.pruned += int(i[I["pruned"]])
    if i[I["solved"]]:
        st.solved, st.c_best = True, float(f[F["c_best"]])
        st.best_path, st.best_cum = loop.bpath, loop.bcum
    for row in loop.log[:int(i[I["n_log"]])].tolist():  # the regions the calls made, as Python makes them
        seen, ax, ay, axis, length, half, band, s0, s1, between = row
        piece = () if between else guide_piece(st.guide, s0, s1)
        st.region = SectorRegion((ax, ay), axis, length, half, band, piece)
        st.history.append((int(seen), st.region))
    if i[I["goal_region_id"]] == i[I["region_id"]]:
        st.goal_region, st.goal_inside = st.region, bool(i[I["goal_inside"]])
