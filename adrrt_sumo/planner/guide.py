"""The global path for a stand-alone 2D problem: A* over an occupancy grid of the map, then shortened.

The grid is implicit: a cell is free when its centre is a valid state, a move when its segment is a
valid motion, both asked of the collision checker, so the guide is itself a collision-free path.
"""

from __future__ import annotations

import weakref

import numpy as np

from adrrt_sumo.planner.kernels.guide import grid_astar
from adrrt_sumo.planner.collision import PolygonCollisionChecker
from adrrt_sumo.planner.smoothing import shortcut

__all__ = ["grid_guide", "reused_grid_guide"]

# per collision checker (one per problem, built once and handed to every solve): the guides found with it
_FOUND: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def reused_grid_guide(start, goal, bounds, checker: PolygonCollisionChecker, cell_m: float,
                      heuristic_weight: float = 1.0) -> np.ndarray | None:
    """``grid_guide``, searched once per checker and arguments: a later call with the same ones (another
    solve of the same problem: a seed of a benchmark, a replan of one local problem) gets the same path
    (a copy) without the search. The guide is a function of those arguments alone (the checker is
    immutable), so reusing it changes no result, only the time."""
    key = (tuple(map(float, start)), tuple(map(float, goal)), tuple(map(float, bounds)), float(cell_m),
           float(heuristic_weight))
    try:
        found = _FOUND.setdefault(checker, {})
    except TypeError:  # a checker that cannot be weakly referenced: search every time
        return grid_guide(start, goal, bounds, checker, cell_m, heuristic_weight)
    if key not in found:
        found[key] = grid_guide(start, goal, bounds, checker, cell_m, heuristic_weight)
    path = found[key]
    return None if path is None else path.copy()


def grid_guide(start, goal, bounds, checker: PolygonCollisionChecker, cell_m: float,
               heuristic_weight: float = 1.0) -> np.ndarray | None:
    """A collision-free polyline start -> goal through grid cell centres (shortened), or None.

    ``heuristic_weight`` > 1 runs weighted A* (the guide only steers sampling, so it need not be the
    grid's shortest path)."""
    xmin, ymin, xmax, ymax = bounds
    ncx = max(1, int(np.ceil((xmax - xmin) / cell_m)))
    ncy = max(1, int(np.ceil((ymax - ymin) / cell_m)))

    def cell(p):
        return (int(np.clip((p[0] - xmin) // cell_m, 0, ncx - 1)), int(np.clip((p[1] - ymin) // cell_m, 0, ncy - 1)))

    def centre(ij):
        return np.array([xmin + (ij[0] + 0.5) * cell_m, ymin + (ij[1] + 0.5) * cell_m])

    def attach(p):
        """A free cell near p whose centre p can see (the own cell first, then rings around it)."""
        ci, cj = cell(p)
        for ring in range(0, 4):
            for i in range(ci - ring, ci + ring + 1):
                for j in range(cj - ring, cj + ring + 1):
                    if max(abs(i - ci), abs(j - cj)) != ring or not (0 <= i < ncx and 0 <= j < ncy):
                        continue
                    c = centre((i, j))
                    if checker.state_valid(c) and checker.motion_valid(p, c):
                        return (i, j)
        return None

    s, g = attach(np.asarray(start, float)), attach(np.asarray(goal, float))
    if s is None or g is None:
        return None
    cells = grid_astar(checker.kernel_data(), float(xmin), float(ymin), float(cell_m), ncx, ncy, s[0], s[1], g[0],
                          g[1], float(heuristic_weight))
    if len(cells) == 0:
        return None
    pts = np.vstack([np.asarray(start, float)[None, :], xmin + (cells[:, 0:1] + 0.5) * cell_m * np.array([[1, 0]]) +
                     np.array([[0, ymin]]) + (cells[:, 1:2] + 0.5) * cell_m * np.array([[0, 1]]),
                     np.asarray(goal, float)[None, :]])
    return shortcut(pts, checker)
