"""The compiled batch loop (``planner/fused.py``, ``kernels/search.py``) gives the Python loop's results,
seed for seed: every planner, both steerings, each AD-RRT* switch and every way a run can stop. A
difference in one draw would grow a different tree, so a whole result is compared (path, cost, counts,
the tree itself, and AD-RRT*'s regions in order)."""

from __future__ import annotations

import numpy as np
import pytest

from adrrt_sumo.obstacles.synthetic import corridor_world, paper_scenario
from adrrt_sumo.planner.ad_rrt_star import ADRRTStar, variant_params
from adrrt_sumo.planner.collision import PolygonCollisionChecker
from adrrt_sumo.planner.kernels.freshness import STAMP, clear_stale_caches, sources_digest
from adrrt_sumo.planner.params import CoreParams
from adrrt_sumo.planner.rrt_star import RRTStar
from adrrt_sumo.planning_problem import PlanningProblem
from adrrt_sumo.planner.result import StopReason, Termination

AFTER_FIRST = Termination(time_budget_s=600.0, samples_after_first=1500)


def _kinematic():
    return PlanningProblem.create((0, 0, 60, 30), (3, 15), (57, 15),
                                  [[(20, 8), (26, 8), (26, 22), (20, 22)], [(36, 0), (40, 0), (40, 12), (36, 12)]],
                                  min_turn_radius_m=4.0, start_heading_rad=0.0, goal_heading_rad=0.0)


PLANNERS = {
    "rrt-star": lambda fused, core: RRTStar(core, fused=fused),
    "ours": lambda fused, core: ADRRTStar(core, fused=fused),
    "paper": lambda fused, core: ADRRTStar(core, variant_params("paper"), fused=fused),
    "guide-region": lambda fused, core: ADRRTStar(core, variant_params("ours", goal_bias_in_region=True),
                                                  fused=fused),
    "sector-pruned": lambda fused, core: ADRRTStar(core, variant_params("paper", prune="every_improvement",
                                                                        path_bias=0.4), fused=fused),
    "no-doubling": lambda fused, core: ADRRTStar(core, variant_params("ours", radius_doubling=False,
                                                                      stall_samples=16), fused=fused),
}


def _same(a, b) -> list[str]:
    """The fields of two results that differ (timings aside)."""
    diff = [name for name in ("status", "cost_m", "nodes", "nodes_grown", "samples", "samples_to_first", "stopped_by")
            if getattr(a, name) != getattr(b, name)]
    if not np.array_equal(a.path, b.path):
        diff.append("path")
    if not (np.array_equal(a.tree.xy, b.tree.xy) and np.array_equal(a.tree.parent, b.tree.parent)):
        diff.append("tree")
    if len(a.cost_trace) != len(b.cost_trace) or [c for _, c in a.cost_trace] != [c for _, c in b.cost_trace]:
        diff.append("cost_trace")
    if (a.dubins is None) != (b.dubins is None) or (a.dubins and not np.array_equal(a.dubins.poses, b.dubins.poses)):
        diff.append("dubins poses")
    ra, rb = a.ad_rrt_star, b.ad_rrt_star
    if ra is not None:
        for name in ("widenings", "lengthenings", "advances", "pruned", "A_length_m"):
            if getattr(ra, name) != getattr(rb, name):
                diff.append(f"ad_rrt_star.{name}")
        if ra.regions != rb.regions:
            diff.append("ad_rrt_star.regions")
    return diff


@pytest.mark.parametrize("world", ["S4", "corridor", "kinematic"])
@pytest.mark.parametrize("planner", list(PLANNERS))
def test_the_compiled_loop_gives_the_python_loops_results(world, planner):
    problem = {"S4": lambda: paper_scenario("S4", 0), "corridor": lambda: corridor_world(50, 1),
               "kinematic": _kinematic}[world]()
    checker = PolygonCollisionChecker.for_problem(problem)
    core = CoreParams()
    for seed in (0, 3):
        python = PLANNERS[planner](False, core).solve(problem, checker, AFTER_FIRST, seed=seed)
        fused = PLANNERS[planner](True, core).solve(problem, checker, AFTER_FIRST, seed=seed)
        assert python.solved, (world, planner, seed)
        assert _same(python, fused) == [], (world, planner, seed)


@pytest.mark.parametrize("term, reason", [
    (Termination(time_budget_s=600.0, max_samples=700), StopReason.SAMPLES),
    (Termination(time_budget_s=600.0, max_nodes=300), StopReason.NODES),
    (Termination(time_budget_s=600.0, stop_at_first=True), StopReason.FIRST),
])
def test_every_limit_stops_both_loops_at_the_same_sample(term, reason):
    problem = paper_scenario("S6", 0)
    checker = PolygonCollisionChecker.for_problem(problem)
    for name in ("rrt-star", "ours", "paper"):
        for core in (CoreParams(), CoreParams(near_cap=1.0)):
            python = PLANNERS[name](False, core).solve(problem, checker, term, seed=2)
            fused = PLANNERS[name](True, core).solve(problem, checker, term, seed=2)
            assert python.stopped_by is reason and _same(python, fused) == [], (name, core)


def test_the_time_budget_stops_the_compiled_loop():
    """Between calls the loop reads the clock: a budget far below a run's length ends it by time, with
    the tree it had grown (the Python loop's results cannot be compared: the clock is not a seed)."""
    problem = paper_scenario("S6", 0)
    checker = PolygonCollisionChecker.for_problem(problem)
    planner = ADRRTStar()
    planner.solve(problem, checker, Termination(time_budget_s=600.0, max_samples=10), seed=1)  # the guide, once
    r = planner.solve(problem, checker, Termination(time_budget_s=0.02), seed=1)
    assert r.stopped_by is StopReason.TIME and r.samples > 0 and r.elapsed_s >= 0.02
    assert r.nodes == len(r.tree.xy)


def test_a_changed_kernel_source_clears_the_kernels_cache(tmp_path):
    """numba would serve a caller's machine code with an old callee inlined after the callee's file
    changed: the kernels' cache goes when any kernel source differs from the digest beside it."""
    kernel_files = [tmp_path / name for name in ("search.grow_batches-345.py311.nbi", "tree.extend_tree-261.py311.nbc")]
    other = tmp_path / "lane_path._nearest_on_segments-272.py311.nbi"  # not a kernel of this folder
    for p in (*kernel_files, other):
        p.write_bytes(b"cached")
    (tmp_path / STAMP).write_text("an older digest\n")
    assert clear_stale_caches(tmp_path)
    assert not any(p.exists() for p in kernel_files) and other.exists()
    assert (tmp_path / STAMP).read_text().strip() == sources_digest()
    kernel_files[0].write_bytes(b"compiled from these sources")
    assert not clear_stale_caches(tmp_path) and kernel_files[0].exists()


def test_the_planner_records_its_batches_in_python():
    """Recording every batch is the Python loop's alone: the planner takes it when asked to record."""
    problem = corridor_world(50, 1)
    checker = PolygonCollisionChecker.for_problem(problem)
    recorded = ADRRTStar(record_samples=True).solve(problem, checker, AFTER_FIRST, seed=0)
    plain = ADRRTStar().solve(problem, checker, AFTER_FIRST, seed=0)
    assert recorded.ad_rrt_star.recorded and _same(recorded, plain) == []
