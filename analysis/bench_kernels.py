"""Per-call cost of the collision checker's compiled point test, with and without numba's reference
counting, side by side (the reason ``planner.kernels`` compiles its per-sample helpers as ``leaf``).

Usage: ``python analysis/bench_kernels.py [--points 200000] [--repeats 5]``

Both variants are the same Python function (``kernels.collision.point_free``), compiled twice and called once per
point from a compiled loop on a 100-box corridor world (seed 0); the figure is the best of the repeats.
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


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--points", type=int, default=200_000)
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    print(f"# {describe('numpy', 'numba')}")
    print(f"# python analysis/bench_kernels.py --points {args.points} --repeats {args.repeats}")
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


if __name__ == "__main__":
    main()
