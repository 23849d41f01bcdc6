"""Exact collision checking of states and straight motions against polygons, batched with numpy.

The seam: planners see only a ``CollisionChecker`` (state valid? motion valid? many motions valid?), never
the obstacles, so the same planners run against a synthetic scenario or live SUMO traffic.

A motion is tested as a segment against every polygon edge (closed segments: touching is a collision),
never by sampling points along it. Motion checks assume both endpoints are valid states (as OMPL's
``checkMotion`` does): then a segment that crosses no obstacle or boundary edge lies in free space.
"""

from __future__ import annotations

import math
from functools import cached_property
from typing import Protocol, runtime_checkable

import numpy as np
import shapely

from adrrt_sumo.planner.kernels import collision as _k
from adrrt_sumo.errors import InvalidProblem
from adrrt_sumo.planning_problem import PlanningProblem, check_extent

__all__ = ["CollisionChecker", "PolygonCollisionChecker", "MAX_CELLS_PER_SIDE"]

MAX_CELLS_PER_SIDE = 2000


@runtime_checkable
class CollisionChecker(Protocol):
    """What a planner may ask about the world. Points are (x, y) in metres.

    The compiled planners (``adrrt_sumo.planner.base``) run their inner loop on ``kernel_data()``, the
    arrays ``kernels.collision.CollisionData`` documents, and size their near radius by ``free_area_m2``;
    the other methods serve the Python side (validity of start and goal, shortcutting, smoothing, tests).
    """

    @property
    def free_area_m2(self) -> float:
        """The measure of the free space (where states are valid), m^2."""
        ...

    def kernel_data(self) -> _k.CollisionData: ...

    def state_valid(self, p: np.ndarray) -> bool: ...

    def states_valid(self, points: np.ndarray) -> np.ndarray: ...

    def motion_valid(self, a: np.ndarray, b: np.ndarray) -> bool: ...

    def motions_valid(self, a: np.ndarray, bs: np.ndarray) -> np.ndarray: ...

    def segments_valid(self, a: np.ndarray, b: np.ndarray) -> np.ndarray: ...

    def path_motions_valid(self, points: np.ndarray) -> np.ndarray: ...


def _rings(geom: shapely.Geometry) -> list[np.ndarray]:
    out = []
    for poly in getattr(geom, "geoms", [geom]):
        if poly.is_empty:
            continue
        out.append(np.asarray(poly.exterior.coords)[:, :2])
        out.extend(np.asarray(r.coords)[:, :2] for r in poly.interiors)
    return out


class PolygonCollisionChecker:
    """Checks against fixed polygons (obstacles) inside an axis-aligned box, optionally within a
    drivable polygon.

    ``obstacles`` are closed regions to avoid; ``space`` (default: ``bounds`` as a box) is where states
    may lie. Both as shapely geometries in metres. A grid of cells is classified once (free, blocked,
    mixed) and lists the edges and polygons that touch each cell; point queries test only the polygons of
    a mixed cell, segment queries only the edges in the cells the segment's box covers. The tests run in
    compiled loops (``kernels.collision``); a batch of motions from one point is one call.
    """

    def __init__(self, bounds, obstacles=(), space: shapely.Geometry | None = None,
                 cell_m: float | None = None) -> None:
        self.bounds = tuple(float(v) for v in bounds)
        box = shapely.box(*self.bounds)
        self._space = space if space is not None and not space.equals(box) else None
        self.obstacles = tuple(obstacles)
        edges_a: list[np.ndarray] = []
        edges_b: list[np.ndarray] = []
        poly_edge_ptr = [0]
        for poly in self.obstacles:
            for ring in _rings(poly):
                edges_a.append(ring[:-1])
                edges_b.append(ring[1:])
            poly_edge_ptr.append(poly_edge_ptr[-1] + sum(len(r) - 1 for r in _rings(poly)))
        space_lo = poly_edge_ptr[-1]
        if self._space is not None:
            for ring in _rings(self._space):
                edges_a.append(ring[:-1])
                edges_b.append(ring[1:])
        a = np.vstack(edges_a) if edges_a else np.zeros((0, 2))
        b = np.vstack(edges_b) if edges_b else np.zeros((0, 2))
        space_hi = len(a)
        self._edges = (a, b)
        self._build(cell_m, a, b, np.asarray(poly_edge_ptr, dtype=np.int64), space_lo, space_hi)

    @classmethod
    def for_problem(cls, problem: PlanningProblem) -> PolygonCollisionChecker:
        return cls(problem.bounds, problem.grown_obstacles, problem.space)

    @cached_property
    def free_area_m2(self) -> float:
        """Area of the space (the drivable polygon, else the bounds) minus the obstacles, m^2."""
        space = self._space if self._space is not None else shapely.box(*self.bounds)
        if not self.obstacles:
            return float(space.area)
        return float(shapely.difference(space, shapely.union_all(self.obstacles)).area)

    def _build(self, cell_m, a, b, poly_edge_ptr, space_lo, space_hi) -> None:
        xmin, ymin, xmax, ymax = self.bounds
        if not all(math.isfinite(v) for v in self.bounds) or not (xmin < xmax and ymin < ymax):
            raise InvalidProblem(f"collision checker bounds {list(self.bounds)} must be finite and non-empty")
        check_extent(self.bounds)
        area = (xmax - xmin) * (ymax - ymin)
        h = float(cell_m or max(0.5, np.sqrt(area / 6000.0)))
        # at most MAX_CELLS_PER_SIDE cells a side, however long and thin the box
        h = max(h, (xmax - xmin) / MAX_CELLS_PER_SIDE, (ymax - ymin) / MAX_CELLS_PER_SIDE)
        ncx, ncy = max(1, int(np.ceil((xmax - xmin) / h))), max(1, int(np.ceil((ymax - ymin) / h)))
        def csr(lo_x, lo_y, hi_x, hi_y):
            """Cells covered by each box -> CSR (ptr, idx) of box indices per cell."""
            i0 = np.clip(((lo_x - xmin) / h).astype(np.int64), 0, ncx - 1)
            i1 = np.clip(((hi_x - xmin) / h).astype(np.int64), 0, ncx - 1)
            j0 = np.clip(((lo_y - ymin) / h).astype(np.int64), 0, ncy - 1)
            j1 = np.clip(((hi_y - ymin) / h).astype(np.int64), 0, ncy - 1)
            ni, nj = i1 - i0 + 1, j1 - j0 + 1
            cnt = ni * nj
            if len(cnt) == 0 or cnt.sum() == 0:
                return np.zeros(ncx * ncy + 1, dtype=np.int64), np.zeros(0, dtype=np.int64)
            items_a = np.repeat(np.arange(len(cnt)), cnt)
            offs = np.arange(cnt.sum()) - np.repeat(np.cumsum(cnt) - cnt, cnt)
            nj_r = np.repeat(nj, cnt)
            cells_a = (np.repeat(i0, cnt) + offs // nj_r) * ncy + np.repeat(j0, cnt) + offs % nj_r
            order = np.argsort(cells_a, kind="stable")
            counts = np.bincount(cells_a, minlength=ncx * ncy)
            ptr = np.concatenate([[0], np.cumsum(counts)]).astype(np.int64)
            return ptr, items_a[order].astype(np.int64)

        ex0, ex1 = np.minimum(a[:, 0], b[:, 0]), np.maximum(a[:, 0], b[:, 0])
        ey0, ey1 = np.minimum(a[:, 1], b[:, 1]), np.maximum(a[:, 1], b[:, 1])
        edge_ptr, edge_idx = csr(ex0, ey0, ex1, ey1)
        if self.obstacles:
            pb = shapely.bounds(np.asarray(self.obstacles, dtype=object))
            poly_ptr, poly_idx = csr(pb[:, 0], pb[:, 1], pb[:, 2], pb[:, 3])
        else:
            poly_ptr, poly_idx = np.zeros(ncx * ncy + 1, dtype=np.int64), np.zeros(0, dtype=np.int64)
        cell_space = np.zeros(ncx * ncy, dtype=np.bool_)
        if space_hi > space_lo:
            sp_ptr, sp_idx = csr(ex0[space_lo:], ey0[space_lo:], ex1[space_lo:], ey1[space_lo:])
            cell_space = np.diff(sp_ptr) > 0
        bounds = np.asarray(self.bounds, dtype=np.float64)
        space_edges = np.asarray([space_lo, space_hi], dtype=np.int64)
        a0, a1 = np.ascontiguousarray(a[:, 0]), np.ascontiguousarray(a[:, 1])
        b0, b1 = np.ascontiguousarray(b[:, 0]), np.ascontiguousarray(b[:, 1])
        state = _k.classify_cells(bounds, h, ncx, ncy, a0, a1, b0, b1, edge_ptr, poly_ptr, poly_idx, poly_edge_ptr,
                                  space_edges, cell_space)
        self._cd = _k.CollisionData(
            bounds,
            np.asarray([h, ncx, ncy], dtype=np.float64),
            state, a0, a1, b0, b1,
            edge_ptr, edge_idx, poly_ptr, poly_idx, poly_edge_ptr, space_edges,
            cell_space,
            np.zeros(len(a) + 1, dtype=np.int64),  # stamp[0] counter, stamp[1:] per-edge marks
        )

    def kernel_data(self) -> _k.CollisionData:
        """The arrays the compiled planner core reads (``kernels.collision.CollisionData``)."""
        return self._cd

    # the CollisionChecker interface ----------------------------------------------------------------------
    def state_valid(self, p) -> bool:
        """Inside the space and outside every obstacle."""
        return bool(_k.point_free(self._cd, float(p[0]), float(p[1])))

    def states_valid(self, points) -> np.ndarray:
        pts = np.ascontiguousarray(np.asarray(points, dtype=np.float64).reshape(-1, 2))
        return _k.points_free(self._cd, pts)

    def motion_valid(self, a, b) -> bool:
        """The closed segment a-b touches no obstacle or boundary edge (a and b valid states)."""
        return bool(_k.segment_free(self._cd, float(a[0]), float(a[1]), float(b[0]), float(b[1])))

    def motions_valid(self, a, bs) -> np.ndarray:
        """Segments from one valid point ``a`` to each valid point of ``bs`` (k, 2): one call."""
        qs = np.ascontiguousarray(np.asarray(bs, dtype=np.float64).reshape(-1, 2))
        return _k.segments_free_from(self._cd, float(a[0]), float(a[1]), qs)

    def segments_valid(self, a, b) -> np.ndarray:
        """Independent segments a[i]-b[i] ((k, 2) each, valid endpoints) -> (k,) bool: one call."""
        a = np.ascontiguousarray(np.asarray(a, dtype=np.float64).reshape(-1, 2))
        b = np.ascontiguousarray(np.asarray(b, dtype=np.float64).reshape(-1, 2))
        return _k.segments_free(self._cd, a, b)

    def path_motions_valid(self, points) -> np.ndarray:
        """Each segment of a polyline (n, 2), valid vertices -> (n - 1,) bool: one call."""
        pts = np.asarray(points, dtype=np.float64).reshape(-1, 2)
        return self.segments_valid(pts[:-1], pts[1:])
