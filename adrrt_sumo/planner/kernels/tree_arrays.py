"""The tree's arrays made and read in one compiled call each (a dozen numpy calls otherwise): a new or
grown tree's per-node arrays, its buckets and scratch, the alive nodes as a snapshot, the cheapest goal
node and a node's path from the root."""

from __future__ import annotations

import math

import numpy as np
from numba import njit

__all__ = ["node_arrays", "grid_arrays", "alive_snapshot", "best_goal", "path_indices"]


@njit(cache=True)
def node_arrays(capacity, old_x, old_parent, old_cost, old_alive, old_first, old_next, old_cell_next, old_goal_ids,
                old_th, old_goal_len):
    """The tree's per-node arrays for ``capacity`` nodes (``Tree`` documents them), the old arrays'
    nodes copied in and the rest empty (no parent, infinite cost, not alive): one compiled call, not a
    dozen numpy ones."""
    n = old_x.shape[0]
    X = np.zeros((capacity, 2))
    X[:n] = old_x
    parent = np.full(capacity, -1, dtype=np.int64)
    parent[:n] = old_parent
    cost = np.full(capacity, np.inf)
    cost[:n] = old_cost
    alive = np.zeros(capacity, dtype=np.uint8)
    alive[:n] = old_alive
    first_child = np.full(capacity, -1, dtype=np.int64)
    first_child[:n] = old_first
    next_sibling = np.full(capacity, -1, dtype=np.int64)
    next_sibling[:n] = old_next
    cell_next = np.full(capacity, -1, dtype=np.int64)
    cell_next[:n] = old_cell_next
    goal_ids = np.zeros(capacity, dtype=np.int64)
    goal_ids[:n] = old_goal_ids
    th = np.zeros(capacity)
    th[:n] = old_th
    goal_len = np.full(capacity, np.inf)
    goal_len[:n] = old_goal_len
    return X, parent, cost, alive, first_child, next_sibling, cell_next, goal_ids, np.zeros(capacity, dtype=np.int64), th, goal_len


@njit(cache=True)
def grid_arrays(n_cells, near_buffer):
    """A new tree's buckets (``cell_head``, all empty), ``meta`` and the Near scratch buffers (left
    unfilled: Near writes each entry before it reads it)."""
    return (np.full(n_cells, -1, dtype=np.int64), np.zeros(4, dtype=np.int64), np.empty(near_buffer, dtype=np.int64),
            np.empty(near_buffer), np.empty(near_buffer), np.empty(near_buffer, dtype=np.int64))


@njit(cache=True)
def alive_snapshot(X, alive, parent, n):
    """(positions, parent indices into them, -1 for the root) of the first ``n`` nodes that are alive."""
    remap = np.full(n, -1, dtype=np.int64)
    m = 0
    for i in range(n):
        if alive[i]:
            remap[i] = m
            m += 1
    xy = np.empty((m, 2))
    par = np.empty(m, dtype=np.int64)
    for i in range(n):
        if alive[i]:
            j = remap[i]
            xy[j, 0] = X[i, 0]
            xy[j, 1] = X[i, 1]
            par[j] = remap[parent[i]] if parent[i] >= 0 else -1
    return xy, par


@njit(cache=True)
def best_goal(tree, gx, gy):
    """(node, cost to the exact goal point) of the cheapest alive goal-region node, or (-1, inf)."""
    X, cost, alive, meta, goal_ids = tree.X, tree.cost, tree.alive, tree.meta, tree.goal_ids
    best = -1
    bc = np.inf
    for k in range(meta[2]):
        n = goal_ids[k]
        if alive[n]:
            c = cost[n] + math.sqrt((X[n, 0] - gx) ** 2 + (X[n, 1] - gy) ** 2)
            if c < bc:
                bc = c
                best = n
    return best, bc


@njit(cache=True)
def path_indices(parent, node, stack):
    """The nodes from the root to ``node`` (``stack``: scratch of the tree's capacity)."""
    k = 0
    while node >= 0:
        stack[k] = node
        k += 1
        node = parent[node]
    return stack[:k][::-1].copy()
