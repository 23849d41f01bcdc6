"""The RRT* tree as flat arrays (shared by every planner), grown by the compiled core."""

from __future__ import annotations

import math

import numpy as np

from adrrt_sumo.planner.kernels.calls import BoundKernel
from adrrt_sumo.planner.kernels.tree import TreeArrays
from adrrt_sumo.planner.kernels.tree_arrays import alive_snapshot, grid_arrays, node_arrays, path_indices
from adrrt_sumo.planner.result import TreeSnapshot

__all__ = ["Tree"]

NEAR_BUFFER = 4096
_EMPTY = (np.zeros((0, 2)), np.zeros(0, dtype=np.int64), np.zeros(0), np.zeros(0, dtype=np.uint8),
          np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64),
          np.zeros(0, dtype=np.int64), np.zeros(0), np.zeros(0))


class Tree:
    """Nodes (x, y), parent, cost-to-come (m), alive flags, child lists and grid buckets of ``cell_m``
    over ``bounds``. Node 0 is the root. Arrays grow by doubling."""

    def __init__(self, root, bounds, cell_m: float, capacity: int = 4096) -> None:
        xmin, ymin, xmax, ymax = bounds
        ncx = max(1, int(math.ceil((xmax - xmin) / cell_m)))
        ncy = max(1, int(math.ceil((ymax - ymin) / cell_m)))
        self._tg = np.array([xmin, ymin, cell_m, ncx, ncy], dtype=np.float64)
        self._cell_head, self._meta, *buffers = grid_arrays(ncx * ncy, NEAR_BUFFER)
        self._buffers = tuple(buffers)
        self._path_indices = BoundKernel(path_indices)
        self._set(node_arrays(capacity, *_EMPTY))
        self.X[0] = root
        self.cost[0] = 0.0
        self.alive[0] = 1
        i, j = self._cell(root)
        self._cell_head[i * ncy + j] = 0
        self._meta[0] = 1
        self._meta[1] = 1

    def _cell(self, p):
        x0, y0, h, ncx, ncy = self._tg.tolist()
        i = min(max(int((p[0] - x0) // h), 0), int(ncx) - 1)
        j = min(max(int((p[1] - y0) // h), 0), int(ncy) - 1)
        return i, j

    def _set(self, arrays) -> None:
        (self.X, self.parent, self.cost, self.alive, self.first_child, self.next_sibling, self.cell_next,
         self.goal_ids, self.stack, self.TH, self.goal_len) = arrays
        # TH: headings (rad), used by curvature-bounded steering only; goal_len: each goal-list node's
        # curve to the goal pose (m)
        self._arrays = TreeArrays(self.X, self.parent, self.cost, self.alive, self.first_child, self.next_sibling,
                                  self._cell_head, self.cell_next, self._tg, self._meta, self.goal_ids, *self._buffers,
                                  self.stack)

    def ensure_capacity(self, extra: int) -> None:
        n = int(self._meta[0])
        cap = len(self.X)
        if n + extra <= cap:
            return
        self._set(node_arrays(max(2 * cap, n + extra), self.X, self.parent, self.cost, self.alive, self.first_child,
                              self.next_sibling, self.cell_next, self.goal_ids, self.TH, self.goal_len))

    @property
    def arrays(self) -> TreeArrays:
        """The arrays the compiled core reads and updates (``kernels.tree.TreeArrays``)."""
        return self._arrays

    @property
    def n_total(self) -> int:
        return int(self._meta[0])

    @property
    def n_alive(self) -> int:
        return int(self._meta[1])

    def path_to(self, node: int, with_heading: bool = False) -> np.ndarray:
        """The nodes from the root to ``node``: (k, 2) positions, or (k, 3) poses ``with_heading``."""
        idx = self._path_indices(self.parent, int(node), self.stack)
        return np.column_stack([self.X[idx], self.TH[idx]]) if with_heading else self.X[idx]

    def snapshot(self) -> TreeSnapshot:
        return TreeSnapshot(*alive_snapshot(self.X, self.alive, self.parent, self.n_total))
