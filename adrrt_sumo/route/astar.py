"""A* over a directed graph with several sources and several targets.

``weight`` follows networkx: an arc attribute name, or a callable ``weight(u, v, data)`` that returns the
arc's cost, or None to hide the arc. Costs must be non-negative. With a consistent ``heuristic`` (one that
never drops by more than an arc's cost and is 0 at the targets) the first target popped is optimal.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Collection, Hashable, Mapping
from heapq import heappop, heappush
from itertools import count
from typing import Any

import networkx as nx

__all__ = ["astar_multi", "Weight"]

Weight = str | Callable[[Hashable, Hashable, dict[str, Any]], float | None]

def _weight_function(weight: Weight) -> Callable[[Hashable, Hashable, dict[str, Any]], float | None]:
    if callable(weight):
        return weight
    return lambda u, v, data: data.get(weight)


def astar_multi(
    graph: nx.DiGraph,
    sources: Mapping[Hashable, float],
    targets: Collection[Hashable],
    *,
    weight: Weight = "weight",
    heuristic: Callable[[Hashable], float] | None = None,
) -> tuple[list[Hashable], float]:
    """Cheapest path from any source (with its start cost) to any target.

    Returns ``(nodes, cost)``; raises ``networkx.NetworkXNoPath`` when no target is reachable.

    Examples
    --------
    >>> g = nx.DiGraph()
    >>> g.add_weighted_edges_from([("a", "b", 1.0), ("b", "c", 2.0), ("a", "c", 5.0)])
    >>> astar_multi(g, {"a": 0.0}, {"c"})
    (['a', 'b', 'c'], 3.0)
    """
    wfun = _weight_function(weight)
    h = heuristic or (lambda n: 0.0)
    succ = graph._succ
    targets = set(targets)
    tie = count()
    best: dict[Hashable, float] = {}
    pred: dict[Hashable, Any] = {}
    heap: list[tuple[float, int, Hashable]] = []
    for s, c0 in sources.items():
        if c0 < best.get(s, math.inf):
            best[s] = c0
            pred[s] = None
            heappush(heap, (c0 + h(s), next(tie), s))
    done: set[Hashable] = set()
    while heap:
        _, _, u = heappop(heap)
        if u in done:
            continue
        if u in targets:
            return _reconstruct(pred, u), best[u]
        done.add(u)
        cu = best[u]
        for v, data in succ[u].items():
            if v in done:
                continue
            w = wfun(u, v, data)
            if w is None:
                continue
            c = cu + w
            if c < best.get(v, math.inf):
                best[v] = c
                pred[v] = u
                heappush(heap, (c + h(v), next(tie), v))
    raise nx.NetworkXNoPath("no target is reachable from the sources")


def _reconstruct(pred: dict[Hashable, Any], node: Hashable) -> list[Hashable]:
    path = [node]
    p = pred[node]
    while p is not None:
        path.append(p)
        p = pred[p]
    path.reverse()
    return path
