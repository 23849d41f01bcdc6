"""The exact optimum: shortest path in the visibility graph of the grown obstacles' vertices.

Obstacles are closed (touching is a collision), so the true optimum is an infimum that hugs corners.
The graph's vertices are the obstacle (and drivable-area) corners pushed outward by ``eps_m`` (1e-6 m),
every candidate edge is tested with the exact segment check, and the result is a valid path whose
length exceeds the infimum by at most about ``eps_m`` per corner it passes.
"""

from __future__ import annotations

import heapq
import math
from dataclasses import dataclass

import numpy as np
import shapely

from adrrt_sumo.planner.collision import PolygonCollisionChecker
from adrrt_sumo.planning_problem import PlanningProblem

__all__ = ["Optimum", "optimal_path"]


@dataclass(frozen=True, eq=False)
class Optimum:
    cost_m: float
    path: np.ndarray  # (n, 2); empty when the goal is unreachable


def _corners(geom: shapely.Geometry, eps_m: float, outward: bool) -> list[np.ndarray]:
    out = []
    grown = shapely.buffer(geom, eps_m if outward else -eps_m, join_style="mitre", mitre_limit=10.0)
    for poly in getattr(grown, "geoms", [grown]):
        if poly.is_empty:
            continue
        out.append(np.asarray(poly.exterior.coords)[:-1, :2])
        out.extend(np.asarray(r.coords)[:-1, :2] for r in poly.interiors)
    return out


def optimal_path(problem: PlanningProblem, checker: PolygonCollisionChecker | None = None,
                 eps_m: float = 1e-6) -> Optimum:
    """Shortest collision-free path from start to goal (Dijkstra over the visibility graph)."""
    checker = checker or PolygonCollisionChecker.for_problem(problem)
    pts = [np.asarray(problem.start), np.asarray(problem.goal)]
    for poly in problem.grown_obstacles:
        for ring in _corners(poly, eps_m, outward=True):
            pts.extend(ring)
    if problem.drivable is not None:
        for ring in _corners(problem.space, eps_m, outward=False):
            pts.extend(ring)
    V = np.asarray(pts, dtype=float)
    valid = checker.states_valid(V)
    valid[:2] = True
    idx = np.flatnonzero(valid)
    V = V[idx]
    n = len(V)
    adj: list[list[tuple[int, float]]] = [[] for _ in range(n)]
    for i in range(n):
        if i + 1 >= n:
            break
        others = V[i + 1:]
        ok = checker.motions_valid(V[i], others)
        d = np.hypot(*(others - V[i]).T)
        for j in np.flatnonzero(ok):
            jj = i + 1 + int(j)
            adj[i].append((jj, float(d[j])))
            adj[jj].append((i, float(d[j])))
    dist = [math.inf] * n
    prev = [-1] * n
    dist[0] = 0.0
    heap = [(0.0, 0)]
    while heap:
        c, u = heapq.heappop(heap)
        if c > dist[u]:
            continue
        if u == 1:
            break
        for v, w in adj[u]:
            nc = c + w
            if nc < dist[v]:
                dist[v] = nc
                prev[v] = u
                heapq.heappush(heap, (nc, v))
    if math.isinf(dist[1]):
        return Optimum(math.inf, np.zeros((0, 2)))
    path = [1]
    while path[-1] != 0:
        path.append(prev[path[-1]])
    return Optimum(dist[1], V[path[::-1]])
