"""Per-call cost of the collision checker's compiled point test, with and without numba's reference
counting, side by side (the reason ``planner.kernels`` compiles its per-sample helpers as ``leaf``); and the
cost of calling the RRT* core from Python, through numba's dispatcher and through a ``BoundKernel``.

Usage: ``python analysis/bench_kernels.py [--points 200000] [--repeats 5] [--calls 2000]``

Both variants are the same Python function (``kernels.collision.point_free``), compiled twice and called once per
point from a compiled loop on a 100-box corridor world (seed 0); the figure is the best of the repeats. The call
cost: ``kernels.tree.extend_tree`` on an empty batch (so the kernel does nothing but return), ``--calls`` times
per repeat, the two ways interleaved; CPU time of this thread, best of the repeats.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import numpy as np  # noqa: E402
from numba import njit  # noqa: E402

from adrrt_sumo.obstacles.synthetic import corridor_world  # noqa: E402
from adrrt_sumo.planner.kernels import collision as _k  # noqa: E402
from adrrt_sumo.planner.kernels.calls import BoundKernel  # noqa: E402
from adrrt_sumo.planner.kernels.tree import extend_tree  # noqa: E402
from adrrt_sumo.planner.kernels.tree_arrays import best_goal  # noqa: E402
from adrrt_sumo.planner.tree import Tree  # noqa: E402
from adrrt_sumo.planner.collision import PolygonCollisionChecker  # noqa: E402
from analysis.machine import describe  # noqa: E402

counted = njit(_k.point_free.py_func)  # numba's default: array arguments reference-counted per call
leaf = _k.point_free  # as shipped: compiled with _nrt=False


@njit
def loop_counted(cd, pts):
    out = np.empty(pts.shape[0], dtype=np.bool_)
    for k in range(pts.shape[0]):
        out[k] = counted(cd, pts[k, 0], pts[k, 1])
    return out


@njit
def loop_leaf(cd, pts):
    out = np.empty(pts.shape[0], dtype=np.bool_)
    for k in range(pts.shape[0]):
        out[k] = leaf(cd, pts[k, 0], pts[k, 1])
    return out


def call_costs(world, cd, calls: int, repeats: int) -> dict[str, float]:
    """Microseconds per call of the core on an empty batch (and of the goal query), dispatcher vs bound."""
    tree = Tree(np.asarray(world.start, dtype=float), world.bounds, cell_m=2.5)
    empty, accepted = np.zeros((0, 2)), np.zeros(1, dtype=np.int64)
    gx, gy = (float(v) for v in world.goal)
    ways = {"extend_tree dispatcher": lambda f=extend_tree: f(tree.arrays, cd, empty, 2.5, 10.0, gx, gy, 1.0, 0.0, accepted),
            "extend_tree bound": lambda f=BoundKernel(extend_tree): f(tree.arrays, cd, empty, 2.5, 10.0, gx, gy, 1.0, 0.0,
                                                                      accepted),
            "best_goal dispatcher": lambda f=best_goal: f(tree.arrays, gx, gy),
            "best_goal bound": lambda f=BoundKernel(best_goal): f(tree.arrays, gx, gy)}
    best: dict[str, float] = {}
    for way in ways.values():
        way()  # compile / bind
    for _ in range(repeats):
        for name, way in ways.items():
            t = time.thread_time()
            for _ in range(calls):
                way()
            best[name] = min(best.get(name, np.inf), (time.thread_time() - t) / calls * 1e6)
    return best


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--points", type=int, default=200_000)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--calls", type=int, default=2000)
    args = parser.parse_args()
    print(f"# {describe('numpy', 'numba')}")
    print(f"# python analysis/bench_kernels.py --points {args.points} --repeats {args.repeats} --calls {args.calls}")
    world = corridor_world(100, 0)
    cd = PolygonCollisionChecker.for_problem(world).kernel_data()
    pts = np.random.default_rng(0).uniform(world.bounds[:2], world.bounds[2:], (args.points, 2))
    best = {}
    assert (loop_counted(cd, pts[:100]) == loop_leaf(cd, pts[:100])).all()
    for _ in range(args.repeats):  # interleaved, so a change in the machine's speed hits both
        for name, fn in (("reference-counted", loop_counted), ("leaf (_nrt=False)", loop_leaf)):
            t = time.perf_counter()
            fn(cd, pts)
            best[name] = min(best.get(name, np.inf), (time.perf_counter() - t) / args.points * 1e9)
    for name, ns in best.items():
        print(f"{name:<20} {ns:7.1f} ns per point test")
    a, b = best.values()
    print(f"leaf / reference-counted: {b / a:.2f}")
    for name, us in call_costs(world, cd, args.calls, args.repeats).items():
        print(f"{name:<24} {us:7.2f} us per call (CPU time)")


if __name__ == "__main__":
    main()
