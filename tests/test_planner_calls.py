"""The planners' speed-ups that must change no result: compiled kernels called through their bound entry
points, the grid guide reused across solves of one problem; and the near-set cap, which does change
results, bounded as its parameter says."""

from __future__ import annotations

import math

import numpy as np
import pytest
from numba import njit

from adrrt_sumo.obstacles.synthetic import paper_scenario
from adrrt_sumo.planner import guide as guide_module
from adrrt_sumo.planner.ad_rrt_star import ADRRTStar
from adrrt_sumo.planner.collision import PolygonCollisionChecker
from adrrt_sumo.planner.kernels.calls import BoundKernel
from adrrt_sumo.planner.kernels.tree import keep_nearest, near_cap
from adrrt_sumo.planner.params import CoreParams
from adrrt_sumo.planner.result import Termination
from adrrt_sumo.planner.rrt_star import RRTStar


@njit(cache=False)
def _weighted_sum(a, w):
    return a.sum() * w


def test_a_bound_kernel_answers_as_the_dispatcher_for_every_kind_of_argument():
    bound = BoundKernel(_weighted_sum)
    calls = [(np.arange(4.0), 2.0), (np.arange(4.0), 3.0), (np.arange(4, dtype=np.int64), 2.0),
             (np.ones((2, 3)), 2.0), (np.arange(8.0)[::2], 1.0), (np.arange(4.0), 2)]
    for a, w in calls * 2:  # every kind again, after the others were bound
        assert bound(a, w) == _weighted_sum(a, w)


def test_a_bound_kernel_sees_a_tuple_of_other_arrays_as_another_kind():
    @njit(cache=False)
    def first_sum(t):
        return t[0].sum()

    bound = BoundKernel(first_sum)
    floats = (np.arange(3.0), np.zeros(2))
    ints = (np.arange(3, dtype=np.int64), np.zeros(2))
    assert bound(floats) == 3.0
    assert bound(ints) == 3
    assert bound((np.arange(3.0) + 1, np.zeros(2))) == 6.0


def _s3():
    problem = paper_scenario("S3", seed=0)
    return problem, PolygonCollisionChecker.for_problem(problem)


def test_the_guide_is_searched_once_per_problem_and_changes_no_result(monkeypatch):
    problem, checker = _s3()
    searched = []
    real = guide_module.grid_guide

    def counting(*args, **kw):
        searched.append(1)
        return real(*args, **kw)

    monkeypatch.setattr(guide_module, "grid_guide", counting)
    term = Termination(time_budget_s=60.0, max_samples=800)
    reused = [ADRRTStar().solve(problem, checker, term, seed=s) for s in (1, 2, 1)]
    assert len(searched) == 1  # the first solve searched; the next two (same checker and ends) did not
    fresh = [ADRRTStar(reuse_guide=False).solve(problem, checker, term, seed=s) for s in (1, 2, 1)]
    for a, b in zip(reused, fresh):
        assert a.cost_m == b.cost_m and np.array_equal(a.path, b.path)
        assert np.array_equal(a.ad_rrt_star.guide, b.ad_rrt_star.guide)
    other = PolygonCollisionChecker.for_problem(problem)  # another checker: searched anew
    ADRRTStar().solve(problem, other, term, seed=1)
    assert len(searched) == 2


def test_keep_nearest_keeps_the_nearest_in_place():
    rng = np.random.default_rng(3)
    for k, m in ((1, 1), (5, 2), (40, 7), (40, 40), (64, 1), (30, 29)):
        d = rng.random(k).round(2)  # ties too
        buf = np.arange(k, dtype=np.int64)
        dd = d.copy()
        kept = keep_nearest(buf, dd, k, m)
        assert kept == min(k, m)
        assert sorted(dd[:kept]) == sorted(np.sort(d)[:kept])
        assert np.array_equal(d[buf[:k]], dd[:k])  # node and distance stay paired
        assert sorted(buf[:k]) == list(range(k))


def test_near_cap_is_the_radius_laws_expected_count():
    free_area, n, factor = 9000.0, 999, 1.0
    gamma = 1.1 * 2.0 * math.sqrt(1.5) * math.sqrt(free_area / math.pi)
    r = gamma * math.sqrt(math.log(n + 1.0) / (n + 1.0))
    expected = (n + 1) * math.pi * r * r / free_area  # = 6 * 1.1^2 * log(n + 1)
    assert expected == pytest.approx(6 * 1.21 * math.log(1000))
    assert near_cap(factor * math.pi / free_area, n, r) == math.ceil(expected)
    assert near_cap(0.0, n, r) > 10**9


@pytest.mark.parametrize("planner", [RRTStar, ADRRTStar])
def test_a_capped_near_set_still_finds_valid_paths(planner):
    problem, checker = _s3()
    term = Termination(time_budget_s=60.0, max_samples=3000)
    capped = planner(CoreParams(near_cap=1.0)).solve(problem, checker, term, seed=4)
    assert capped.solved
    assert checker.path_motions_valid(capped.path).all()
    assert capped.cost_m >= math.dist(problem.start, problem.goal)
