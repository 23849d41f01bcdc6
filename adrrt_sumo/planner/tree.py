"""The RRT* tree as flat arrays (shared by every planner), grown by the compiled core."""

from __future__ import annotations

import numpy as np

from adrrt_sumo.planner.kernels.calls import BoundKernel
from adrrt_sumo.planner.kernels.tree import TreeArrays, path_indices
from adrrt_sumo.planner.result import TreeSnapshot

__all__ = ["Tree"]

NEAR_BUFFER = 4096


class Tree:
    """Nodes (x, y), parent, cost-to-come (m), alive flags, child lists and grid buckets of ``cell_m``
    over ``bounds``. Node 0 is the root. Arrays grow by doubling."""

    def __init__(self, root, bounds, cell_m: float, capacity: int = 4096) -> None:
        xmin, ymin, xmax, ymax = bounds
        ncx = max(1, int(np.ceil((xmax - xmin) / cell_m)))
        ncy = max(1, int(np.ceil((ymax - ymin) / cell_m)))
        self._tg = np.array([xmin, ymin, cell_m, ncx, ncy], dtype=np.float64)
        self._cell_head = np.full(ncx * ncy, -1, dtype=np.int64)
        self._meta = np.zeros(4, dtype=np.int64)
        self._buffers = (np.zeros(NEAR_BUFFER, dtype=np.int64), np.zeros(NEAR_BUFFER), np.zeros(NEAR_BUFFER),
                         np.zeros(NEAR_BUFFER, dtype=np.int64))
        self._path_indices = BoundKernel(path_indices)
        self._alloc(capacity)
        self.X[0] = root
        self.cost[0] = 0.0
        self.alive[0] = 1
        i, j = self._cell(root)
        self._cell_head[i * ncy + j] = 0
        self._meta[0] = 1
        self._meta[1] = 1

    def _cell(self, p):
        tg = self._tg
        i = int(np.clip((p[0] - tg[0]) // tg[2], 0, tg[3] - 1))
        j = int(np.clip((p[1] - tg[1]) // tg[2], 0, tg[4] - 1))
        return i, j

    def _alloc(self, capacity: int) -> None:
        self.X = np.zeros((capacity, 2))
        self.parent = np.full(capacity, -1, dtype=np.int64)
        self.cost = np.full(capacity, np.inf)
        self.alive = np.zeros(capacity, dtype=np.uint8)
        self.first_child = np.full(capacity, -1, dtype=np.int64)
        self.next_sibling = np.full(capacity, -1, dtype=np.int64)
        self.cell_next = np.full(capacity, -1, dtype=np.int64)
        self.goal_ids = np.zeros(capacity, dtype=np.int64)
        self.stack = np.zeros(capacity, dtype=np.int64)
        self.TH = np.zeros(capacity)  # headings (rad), used by curvature-bounded steering only
        self.goal_len = np.full(capacity, np.inf)  # each goal-list node's curve to the goal pose (m)
        self._arrays = TreeArrays(self.X, self.parent, self.cost, self.alive, self.first_child, self.next_sibling,
                                  self._cell_head, self.cell_next, self._tg, self._meta, self.goal_ids, *self._buffers,
                                  self.stack)

    def ensure_capacity(self, extra: int) -> None:
        n = int(self._meta[0])
        cap = len(self.X)
        if n + extra <= cap:
            return
        new_cap = max(2 * cap, n + extra)
        names = ("X", "parent", "cost", "alive", "first_child", "next_sibling", "cell_next", "goal_ids", "TH",
                 "goal_len")
        old = [getattr(self, n) for n in names]
        self._alloc(new_cap)
        for dst, src in zip((getattr(self, n) for n in names), old):
            dst[: len(src)] = src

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
        n = self.n_total
        alive = np.flatnonzero(self.alive[:n])
        remap = np.full(n, -1, dtype=np.int64)
        remap[alive] = np.arange(len(alive))
        par = self.parent[alive]
        par = np.where(par >= 0, remap[np.maximum(par, 0)], -1)
        return TreeSnapshot(self.X[alive].copy(), par)
