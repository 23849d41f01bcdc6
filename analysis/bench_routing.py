"""Routing benchmark: network read, lane-graph build and A* query times beside sumolib's router.

Usage: ``python analysis/bench_routing.py [--pairs 200] [--seed 1] [--nets grid drt]``

For each network: read time (sumolib, internal lanes), graph build time (excluding the read), and per-query
times over seeded random OD edge pairs of (a) our A* search alone, (b) the whole ``plan_route`` (search plus
turns, lane-change plan and reference geometry), and (c) sumolib's ``getShortestPath`` with internal lanes,
uncached (``maxcache=0``: every query is a first query from its origin). Both run with lane-change penalty 0
and U-turns allowed, where their costs must agree; costs are compared pair by pair.
"""

from __future__ import annotations

import argparse
import random
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import sumolib  # noqa: E402

from adrrt_sumo.errors import NoRoute  # noqa: E402
from adrrt_sumo.network.catalog import resolve_network  # noqa: E402
from adrrt_sumo.network.lane_graph import build_lane_graph  # noqa: E402
from adrrt_sumo.network.reading import read_network  # noqa: E402
from adrrt_sumo.route.astar import astar_multi  # noqa: E402
from adrrt_sumo.route.route import _weight, plan_route  # noqa: E402
from analysis.machine import describe  # noqa: E402


def pct(values: list[float], q: float) -> float:
    values = sorted(values)
    return values[min(len(values) - 1, int(round(q * (len(values) - 1))))]


def bench(name: str, pairs: int, seed: int) -> None:
    path = resolve_network(name)
    reads = []
    for _ in range(3):
        t = time.perf_counter()
        net = read_network(name)
        reads.append(time.perf_counter() - t)
    builds = []
    for _ in range(7):
        t = time.perf_counter()
        g = build_lane_graph(net, lane_change_penalty_m=0.0)
        builds.append(time.perf_counter() - t)
    ref_net = sumolib.net.readNet(str(path), withInternal=True, maxcache=0)
    rng = random.Random(seed)
    edges = sorted(g.edge_lanes)
    ours, full, theirs, mismatches, done = [], [], [], 0, 0
    while done < pairs:
        a, b = rng.choice(edges), rng.choice(edges)
        if a == b:
            continue
        t = time.perf_counter()
        p, cost = ref_net.getShortestPath(ref_net.getEdge(a), ref_net.getEdge(b), vClass="passenger",
                                          withInternal=True)
        t_sumo = time.perf_counter() - t
        if p is None:
            continue
        weight, _, heuristic = _weight(g, "distance", True, frozenset(), b)
        t = time.perf_counter()
        astar_multi(g.graph, dict.fromkeys(g.edge_lanes[a], 0.0), g.edge_lanes[b], weight=weight,
                    heuristic=heuristic)
        t_ours = time.perf_counter() - t
        t = time.perf_counter()
        try:
            route = plan_route(g, a, b, allow_u_turns=True)
        except NoRoute:
            mismatches += 1
            continue
        t_full = time.perf_counter() - t
        if abs(route.length_m - cost) > 1e-6 * cost:
            mismatches += 1
        ours.append(t_ours)
        full.append(t_full)
        theirs.append(t_sumo)
        done += 1
    ms = 1000.0
    med_sumo = statistics.median(theirs)
    print(f"{name:<6} lanes {g.graph.number_of_nodes():>5} arcs {g.graph.number_of_edges():>5} | "
          f"read {statistics.median(reads) * ms:6.1f} ms | build {statistics.median(builds) * ms:5.1f} ms "
          f"(min {min(builds) * ms:4.1f}) | A* median {statistics.median(ours) * ms:.3f} p95 {pct(ours, .95) * ms:.3f} ms"
          f" | plan_route median {statistics.median(full) * ms:.3f} p95 {pct(full, .95) * ms:.3f} ms"
          f" | sumolib median {med_sumo * ms:.3f} p95 {pct(theirs, .95) * ms:.3f} ms"
          f" | speed-up A* {med_sumo / statistics.median(ours):.1f}x, plan_route {med_sumo / statistics.median(full):.1f}x"
          f" | cost mismatches {mismatches}/{pairs}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--pairs", type=int, default=200)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--nets", nargs="+", default=["grid", "drt"])
    args = parser.parse_args()
    print(f"# {describe('sumolib', 'networkx', 'numpy')}")
    print(f"# python analysis/bench_routing.py --pairs {args.pairs} --seed {args.seed} --nets {' '.join(args.nets)}")
    for name in args.nets:
        bench(name, args.pairs, args.seed)


if __name__ == "__main__":
    main()
